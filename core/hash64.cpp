// XXH64 as specified in xxHash's doc/xxhash_spec.md (little-endian reads).
#include "core/hash64.h"

#include <algorithm>
#include <cstring>

namespace morphplan {
namespace {

constexpr std::uint64_t kP1 = 11400714785074694791ull, kP2 = 14029467366897019727ull,
                        kP3 = 1609587929392839161ull, kP4 = 9650029242287828579ull,
                        kP5 = 2870177450012600261ull;

std::uint64_t rotl(std::uint64_t x, int r) {
  return (x << r) | (x >> (64 - r));
}

std::uint64_t read64(const unsigned char* p) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}

std::uint32_t read32(const unsigned char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

std::uint64_t round64(std::uint64_t acc, std::uint64_t input) {
  acc += input * kP2;
  return rotl(acc, 31) * kP1;
}

std::uint64_t merge(std::uint64_t acc, std::uint64_t v) {
  acc ^= round64(0, v);
  return acc * kP1 + kP4;
}

// The 32-byte stripes of the long-input path.
void stripes(std::uint64_t v[4], const unsigned char* p, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i, p += 32)
    for (int l = 0; l < 4; ++l) v[l] = round64(v[l], read64(p + 8 * l));
}

// The tail (fewer than 32 bytes) and the avalanche, from the accumulated h.
std::uint64_t finish(std::uint64_t h, const unsigned char* p, const unsigned char* end) {
  for (; p + 8 <= end; p += 8) h = rotl(h ^ round64(0, read64(p)), 27) * kP1 + kP4;
  if (p + 4 <= end) {
    h = rotl(h ^ (static_cast<std::uint64_t>(read32(p)) * kP1), 23) * kP2 + kP3;
    p += 4;
  }
  for (; p < end; ++p) h = rotl(h ^ (*p * kP5), 11) * kP1;
  h ^= h >> 33;
  h *= kP2;
  h ^= h >> 29;
  h *= kP3;
  h ^= h >> 32;
  return h;
}

std::uint64_t converge(const std::uint64_t v[4]) {
  std::uint64_t h = rotl(v[0], 1) + rotl(v[1], 7) + rotl(v[2], 12) + rotl(v[3], 18);
  for (int l = 0; l < 4; ++l) h = merge(h, v[l]);
  return h;
}

}  // namespace

std::uint64_t hash64(const void* data, std::size_t bytes, std::uint64_t seed) {
  const auto* p = static_cast<const unsigned char*>(data);
  std::uint64_t h = seed + kP5;
  if (bytes >= 32) {
    std::uint64_t v[4] = {seed + kP1 + kP2, seed + kP2, seed, seed - kP1};
    stripes(v, p, bytes / 32);
    h = converge(v);
  }
  h += static_cast<std::uint64_t>(bytes);
  return finish(h, p + bytes / 32 * 32, p + bytes);
}

Hash64Stream::Hash64Stream(std::uint64_t seed)
    : seed_(seed), v_{seed + kP1 + kP2, seed + kP2, seed, seed - kP1} {}

void Hash64Stream::update(const void* data, std::size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  total_ += bytes;
  if (buffered_ > 0) {
    const std::size_t take = std::min(bytes, 32 - buffered_);
    std::memcpy(buf_ + buffered_, p, take);
    buffered_ += take;
    p += take;
    bytes -= take;
    if (buffered_ < 32) return;
    stripes(v_, buf_, 1);
    buffered_ = 0;
  }
  stripes(v_, p, bytes / 32);
  p += bytes / 32 * 32;
  bytes %= 32;
  std::memcpy(buf_, p, bytes);
  buffered_ = bytes;
}

std::uint64_t Hash64Stream::digest() const {
  std::uint64_t h = total_ >= 32 ? converge(v_) : seed_ + kP5;
  h += static_cast<std::uint64_t>(total_);
  return finish(h, buf_, buf_ + buffered_);
}

}  // namespace morphplan
