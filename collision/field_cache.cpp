// Cache files: magic, version, key, tile shape, occupied count, records (index + kind,
// values), checksum.
#include "collision/field_cache.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "core/errors.h"
#include "core/hash64.h"

namespace morphplan {
namespace {

constexpr char kMagic[8] = {'M', 'P', 'F', 'I', 'E', 'L', 'D', '\0'};
constexpr std::size_t kHeaderWords = 6;  // magic, version, key, tileFloats, tileCount, occupied
constexpr std::uint64_t kDataKind = 1ull << 32;

// Values of one tile padded to whole 8-byte words.
std::size_t tileWords(std::uint64_t tileFloats) {
  return static_cast<std::size_t>((tileFloats + 1) / 2);
}

void warnRebuild(const std::string& path, const std::string& why) {
  std::cerr << "warning: cache " << path << ": " << why << "; rebuilding\n";
}

}  // namespace

std::string fieldCachePath(const std::string& dir, std::uint64_t key) {
  char name[40];
  std::snprintf(name, sizeof(name), "field-%016llx.bin", static_cast<unsigned long long>(key));
  return (std::filesystem::path(dir) / name).string();
}

std::optional<CachedTiles> readFieldCache(const std::string& path, const FieldCacheShape& shape) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  struct stat st {};
  if (fd < 0 || ::fstat(fd, &st) != 0) {
    if (fd >= 0) ::close(fd);
    warnRebuild(path, "cannot be read");
    return std::nullopt;
  }
  const auto size = static_cast<std::size_t>(st.st_size);
  if (size % 8 != 0 || size < 8 * (kHeaderWords + 1)) {
    ::close(fd);
    warnRebuild(path, "truncated (" + std::to_string(size) + " bytes)");
    return std::nullopt;
  }
  // Mapped read-only, every page at once (MAP_POPULATE: one call instead of a fault per page);
  // the tiles point into the page cache, nothing is copied.
  void* p = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
  ::close(fd);  // the mapping keeps the file
  if (p == MAP_FAILED) {
    warnRebuild(path, "cannot be read");
    return std::nullopt;
  }
  const std::shared_ptr<const void> mapping(p,
                                            [size](const void* q) { ::munmap(const_cast<void*>(q), size); });
  CachedTiles out;
  out.bytes = size;
  out.mapping = mapping;
  const auto* w = static_cast<const std::uint64_t*>(mapping.get());
  const std::size_t words = size / 8;
  if (hash64(w, size - 8) != w[words - 1]) {
    warnRebuild(path, "checksum mismatch (truncated or corrupt)");
    return std::nullopt;
  }
  if (std::memcmp(w, kMagic, 8) != 0 || w[1] != kFieldCacheFormatVersion) {
    warnRebuild(path, "not a field cache file of format version " + std::to_string(kFieldCacheFormatVersion));
    return std::nullopt;
  }
  if (w[2] != shape.key || w[3] != shape.tileFloats || w[4] != shape.tileCount) {
    warnRebuild(path, "stale (made for another field)");
    return std::nullopt;
  }
  out.occupiedVoxels = w[5];
  const std::size_t dataWords = tileWords(shape.tileFloats);
  for (std::size_t i = kHeaderWords; i < words - 1;) {
    const std::uint64_t record = w[i++];
    const std::uint64_t index = record & 0xffffffffull, kind = record & ~0xffffffffull;
    if (index >= shape.tileCount || (kind != 0 && kind != kDataKind) ||
        (kind == kDataKind && i + dataWords > words - 1)) {
      warnRebuild(path, "bad tile record");
      return std::nullopt;
    }
    CachedTile tile;
    tile.index = static_cast<std::uint32_t>(index);
    if (kind == kDataKind) {
      tile.values = reinterpret_cast<const float*>(w + i);
      i += dataWords;
    }
    out.tiles.push_back(tile);
  }
  return out;
}

bool writeFieldCache(const std::string& path, const FieldCacheShape& shape,
                     const std::vector<CachedTile>& tiles) {
  const std::filesystem::path file(path);
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  // Streamed from the tiles (no copy of the file in memory), the checksum alongside.
  const std::size_t valueBytes = shape.tileFloats * sizeof(float),
                    padBytes = 8 * tileWords(shape.tileFloats) - valueBytes;
  std::uint64_t header[kHeaderWords] = {
      0, kFieldCacheFormatVersion, shape.key, shape.tileFloats, shape.tileCount, shape.occupiedVoxels};
  std::memcpy(header, kMagic, 8);
  const std::uint64_t pad = 0;
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    Hash64Stream sum;
    const auto put = [&](const void* data, std::size_t bytes) {
      sum.update(data, bytes);
      out.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
    };
    if (out) put(header, sizeof(header));
    for (const CachedTile& t : tiles) {
      if (!out) break;
      const std::uint64_t record = t.index | (t.values ? kDataKind : 0);
      put(&record, 8);
      if (!t.values) continue;
      put(t.values, valueBytes);
      put(&pad, padBytes);
    }
    const std::uint64_t checksum = sum.digest();
    if (out) out.write(reinterpret_cast<const char*>(&checksum), 8);
    if (out) out.close();
    if (!out) {
      std::cerr << "warning: cache " << file.parent_path().string() << ": cannot write " << tmp << " ("
                << std::strerror(errno) << "); field not cached\n";
      std::filesystem::remove(tmp, ec);
      return false;
    }
  }
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::cerr << "warning: cache " << path << ": cannot replace (" << ec.message() << "); field not cached\n";
    std::filesystem::remove(tmp, ec);
    return false;
  }
  return true;
}

std::optional<std::string> resolveCacheDir(const std::optional<std::string>& option) {
  std::string where = "--cache";
  std::optional<std::string> dir = option;
  if (!dir) {
    const char* env = std::getenv(kFieldCacheEnvVar);
    if (!env || !*env) return std::nullopt;
    dir = env;
    where = kFieldCacheEnvVar;
  }
  if (dir->empty()) throw InputError(where, "empty folder name");
  std::error_code ec;
  const auto status = std::filesystem::status(*dir, ec);
  if (std::filesystem::is_regular_file(status)) throw InputError(where, *dir + " is a file, not a folder");
  if (std::filesystem::exists(status) && !std::filesystem::is_directory(status))
    throw InputError(where, *dir + " is not a folder");
  return dir;
}

}  // namespace morphplan
