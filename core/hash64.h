#pragma once
// XXH64 from Debian's libxxhash: the content keys and checksums of caches. Several GB/s, so
// hashing a map file or a cache file is bounded by reading it, and its 64-bit output disperses
// well (unlike FNV over words), so two different inputs share a key with probability about
// 2^-64 per pair.
#include <cstddef>
#include <cstdint>
#include <memory>

struct XXH64_state_s;

namespace morphplan {

/** XXH64 of `bytes` bytes at `data` with `seed`; chain calls by passing the previous result. */
std::uint64_t hash64(const void* data, std::size_t bytes, std::uint64_t seed = 0);

/** XXH64 of bytes given in pieces: the same value as hash64 over their concatenation (a file
 *  written piece by piece is checksummed without assembling it in memory). */
class Hash64Stream {
 public:
  explicit Hash64Stream(std::uint64_t seed = 0);
  ~Hash64Stream();
  Hash64Stream(const Hash64Stream&) = delete;
  Hash64Stream& operator=(const Hash64Stream&) = delete;
  /** Appends `bytes` bytes. */
  void update(const void* data, std::size_t bytes);
  /** Hash of everything appended so far. */
  std::uint64_t digest() const;

 private:
  struct StateDeleter {
    void operator()(XXH64_state_s* s) const;
  };
  std::unique_ptr<XXH64_state_s, StateDeleter> state_;
};

}  // namespace morphplan
