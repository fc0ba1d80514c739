#include "fieldguide/numerics/ode.hpp"

namespace fieldguide {

const char* to_string(OdeStatus s) {
  switch (s) {
    case OdeStatus::Success: return "success";
    case OdeStatus::Event: return "event";
    case OdeStatus::StepLimit: return "step_limit";
    case OdeStatus::StepUnderflow: return "step_underflow";
    case OdeStatus::NonFinite: return "non_finite";
  }
  return "unknown";
}

}  // namespace fieldguide
