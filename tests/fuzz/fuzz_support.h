#pragma once
// Shared pieces of the fuzz targets: loaders take paths, so inputs go through a scratch file.
#include <cstddef>
#include <cstdint>
#include <string>

namespace morphplan::fuzz {

/** Writes the bytes to a per-process scratch file with the given extension; returns its path. */
std::string writeScratch(const std::uint8_t* data, std::size_t size, const std::string& extension);

}  // namespace morphplan::fuzz

// In the replay build every target keeps its own name; under libFuzzer each is the entry point.
#ifdef MORPHPLAN_FUZZ_REPLAY
#define MORPHPLAN_FUZZ_ENTRY(name) \
  extern "C" int morphplan_fuzz_##name(const std::uint8_t* data, std::size_t size)
#else
#define MORPHPLAN_FUZZ_ENTRY(name) \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
#endif
