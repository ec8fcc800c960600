#include "core/hash64.h"

#include <xxhash.h>

#include <new>

namespace morphplan {

std::uint64_t hash64(const void* data, std::size_t bytes, std::uint64_t seed) {
  return XXH64(data, bytes, seed);
}

void Hash64Stream::StateDeleter::operator()(XXH64_state_s* s) const {
  XXH64_freeState(s);
}

Hash64Stream::Hash64Stream(std::uint64_t seed) : state_(XXH64_createState()) {
  if (!state_) throw std::bad_alloc();
  XXH64_reset(state_.get(), seed);
}

Hash64Stream::~Hash64Stream() = default;

void Hash64Stream::update(const void* data, std::size_t bytes) {
  // XXH64_update rejects a null pointer even for zero bytes.
  if (bytes > 0) XXH64_update(state_.get(), data, bytes);
}

std::uint64_t Hash64Stream::digest() const {
  return XXH64_digest(state_.get());
}

}  // namespace morphplan
