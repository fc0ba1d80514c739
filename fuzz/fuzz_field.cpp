// Fuzzes the field-of-extremals file loader (JSON lines).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fieldguide/core/error.hpp"
#include "fieldguide/guidance/extremal_field.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const fieldguide::ExtremalField f = fieldguide::parse_field(
        std::string(reinterpret_cast<const char*>(data), size), "fuzz.jsonl");
    for (const auto& e : f.extremals)
      if (!e.trajectory.empty()) (void)e.trajectory.state_at(e.trajectory.final_time());
  } catch (const fieldguide::Error&) {
  }
  return 0;
}
