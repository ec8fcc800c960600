// hash64 (libxxhash) is XXH64 bit for bit (vectors from `xxhsum -H1`, xxHash 0.8), and the streamed form
// equals the one-shot form however the bytes are split.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "core/hash64.h"

namespace morphplan {
namespace {

std::vector<unsigned char> pattern(std::size_t n, unsigned mul, unsigned add) {
  std::vector<unsigned char> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<unsigned char>((i * mul + add) & 255u);
  return v;
}

TEST(Hash64, MatchesXxh64ReferenceVectors) {
  EXPECT_EQ(hash64("", 0), 0xef46db3751d8e999ull);
  EXPECT_EQ(hash64("a", 1), 0xd24ec4f1a98c6e5bull);
  EXPECT_EQ(hash64("abc", 3), 0x44bc2cf5ad770999ull);
  const auto p37 = pattern(37, 7, 3), p1000 = pattern(1000, 31, 11);  // both paths and every tail
  EXPECT_EQ(hash64(p37.data(), p37.size()), 0xe32ef63802f5a3fdull);
  EXPECT_EQ(hash64(p1000.data(), p1000.size()), 0xb05eec64938fb893ull);
}

TEST(Hash64, StreamEqualsOneShotForAnySplit) {
  std::mt19937 rng(5);
  for (std::size_t n : {0u, 1u, 7u, 31u, 32u, 33u, 64u, 100u, 257u, 100000u}) {
    const auto bytes = pattern(n, 13, static_cast<unsigned>(n));
    for (std::uint64_t seed : {0ull, 1ull, 0x9e3779b97f4a7c15ull}) {
      for (int trial = 0; trial < 5; ++trial) {
        Hash64Stream s(seed);
        std::size_t at = 0;
        while (at < n) {
          const std::size_t take = std::min<std::size_t>(n - at, rng() % 70);
          s.update(bytes.data() + at, take);
          at += take;
        }
        ASSERT_EQ(s.digest(), hash64(bytes.data(), n, seed)) << "n " << n << " seed " << seed;
      }
    }
  }
  // A seed changes the hash.
  EXPECT_NE(hash64("abc", 3, 1), hash64("abc", 3, 0));
}

}  // namespace
}  // namespace morphplan
