// Cache files: magic, version, key, tile shape, records (index + kind, values), checksum.
#include "collision/field_cache.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "collision/tiled_occupancy.h"
#include "core/errors.h"

namespace morphplan {
namespace {

constexpr char kMagic[8] = {'M', 'P', 'F', 'I', 'E', 'L', 'D', '\0'};
constexpr std::size_t kHeaderWords = 5;  // magic, version, key, tileFloats, tileCount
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
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) {
    warnRebuild(path, "cannot be read");
    return std::nullopt;
  }
  const auto size = static_cast<std::size_t>(in.tellg());
  if (size % 8 != 0 || size < 8 * (kHeaderWords + 1)) {
    warnRebuild(path, "truncated (" + std::to_string(size) + " bytes)");
    return std::nullopt;
  }
  CachedTiles out;
  out.bytes = size;
  out.buffer.reset(new std::uint64_t[size / 8]);  // no zeroing: every byte is read over
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(out.buffer.get()), static_cast<std::streamsize>(size))) {
    warnRebuild(path, "cannot be read");
    return std::nullopt;
  }
  const std::uint64_t* w = out.buffer.get();
  const std::size_t words = size / 8;
  if (fnv1a64(w, size - 8) != w[words - 1]) {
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
  const std::size_t dataWords = tileWords(shape.tileFloats);
  std::size_t words = kHeaderWords + 1;
  for (const CachedTile& t : tiles) words += 1 + (t.values ? dataWords : 0);
  std::vector<std::uint64_t> buf(words, 0);
  std::memcpy(buf.data(), kMagic, 8);
  buf[1] = kFieldCacheFormatVersion;
  buf[2] = shape.key;
  buf[3] = shape.tileFloats;
  buf[4] = shape.tileCount;
  std::size_t i = kHeaderWords;
  for (const CachedTile& t : tiles) {
    buf[i++] = t.index | (t.values ? kDataKind : 0);
    if (!t.values) continue;
    std::memcpy(buf.data() + i, t.values, shape.tileFloats * sizeof(float));
    i += dataWords;
  }
  buf[words - 1] = fnv1a64(buf.data(), 8 * (words - 1));
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (out) out.write(reinterpret_cast<const char*>(buf.data()), static_cast<std::streamsize>(8 * words));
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
