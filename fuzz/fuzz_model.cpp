// libFuzzer entry point: see fuzz_bodies.hpp.
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_bodies.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fieldguide::fuzz::model(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
