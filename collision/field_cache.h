#pragma once
// Content-addressed cache of distance-field tiles: one file per field, named by a 64-bit key
// (XXH64 of the map's content -- the map file's bytes when the octree is that file, else the
// rasterised occupancy -- with the grid, the field parameters and the format version), holding
// the tiles some run computed. A file is trusted only when its size, magic, version, key, tile
// shape and checksum (XXH64 of every other byte) agree; otherwise it is ignored with a one-line
// warning and rebuilt. Files are written atomically (temporary file + rename), so concurrent
// runs never see a half-written file, and read by mapping them (no copy: the tiles point into
// the page cache; a file is never changed in place, only replaced, so a mapping stays valid).
// A run writes every tile it holds, the ones it read included, so tiles accumulate over runs.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace morphplan {

/** Version of the cache file layout (and of the field values it stores); part of every key. */
inline constexpr std::uint64_t kFieldCacheFormatVersion = 2;

/** Environment variable naming the cache folder when no --cache option is given. */
inline constexpr const char* kFieldCacheEnvVar = "MORPHPLAN_CACHE_DIR";

/** One tile in a cache file: its index, and its values (null: the constant far tile). */
struct CachedTile {
  /** Tile index in the grid. */
  std::uint32_t index = 0;
  /** tileFloats values, or null for a tile at the saturation distance everywhere. */
  const float* values = nullptr;
};

/** Tiles read from a cache file; `values` point into `mapping`. */
struct CachedTiles {
  /** The file's bytes, mapped read-only (unmapped when the last owner goes). */
  std::shared_ptr<const void> mapping;
  /** Bytes mapped. */
  std::size_t bytes = 0;
  /** Occupied voxels of the field the file was written for. */
  std::uint64_t occupiedVoxels = 0;
  /** The tiles. */
  std::vector<CachedTile> tiles;
};

/** What a cache file must match. */
struct FieldCacheShape {
  /** Content key of the field. */
  std::uint64_t key = 0;
  /** Values per tile. */
  std::uint64_t tileFloats = 0;
  /** Tiles in the grid. */
  std::uint64_t tileCount = 0;
  /** Occupied voxels (written to the file; not compared when reading). */
  std::uint64_t occupiedVoxels = 0;
};

/** Path of the cache file of `key` in `dir`. */
std::string fieldCachePath(const std::string& dir, std::uint64_t key);

/** Reads the cache file at `path`: nullopt when there is none, or (with the one-line warning
 *  `warning: cache <file>: <why>; rebuilding` on stderr) when it is truncated, corrupt or does
 *  not match `shape`. */
std::optional<CachedTiles> readFieldCache(const std::string& path, const FieldCacheShape& shape);

/** Writes `tiles` to `path` atomically, creating its folder; a failure is a one-line warning on
 *  stderr and returns false. */
bool writeFieldCache(const std::string& path, const FieldCacheShape& shape,
                     const std::vector<CachedTile>& tiles);

/** The cache folder in force: `option` if given (named "--cache" in errors), else the
 *  environment variable MORPHPLAN_CACHE_DIR if set and non-empty, else none. InputError when
 *  the folder named is an existing regular file (or anything but a folder). */
std::optional<std::string> resolveCacheDir(const std::optional<std::string>& option);

}  // namespace morphplan
