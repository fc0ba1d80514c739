// Fuzzes the CSV reader and the trajectory / control-history builders on it.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fieldguide/core/error.hpp"
#include "fieldguide/core/io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const fieldguide::CsvTable t =
        fieldguide::parse_csv(std::string(reinterpret_cast<const char*>(data), size), "fuzz.csv");
    try {
      const fieldguide::Trajectory tr =
          fieldguide::trajectory_from_csv(t, {"r", "theta", "v_r", "v_t"}, {"beta"});
      if (!tr.empty()) {
        const double mid = 0.5 * (tr.initial_time() + tr.final_time());
        (void)tr.state_at(mid);
        (void)tr.control_at(mid);
      }
    } catch (const fieldguide::Error&) {
    }
    const fieldguide::Trajectory u = fieldguide::controls_from_csv(t, {"beta"});
    if (!u.empty()) (void)u.control_at(u.final_time());
  } catch (const fieldguide::Error&) {
  }
  return 0;
}
