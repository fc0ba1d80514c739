// Fuzzes the kriging model loader and the feedback-law loader: a model that
// loads must also predict without crashing.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fieldguide/core/error.hpp"
#include "fieldguide/guidance/feedback_law.hpp"
#include "fieldguide/surrogate/kriging.hpp"
#include "problems/seed_problems.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const fieldguide::KrigingModel m = fieldguide::KrigingModel::from_json(text, "fuzz.json");
    std::vector<double> x(m.dims(), 0.1), y(m.responses());
    auto ws = m.workspace();
    m.predict(x, y, ws);
  } catch (const fieldguide::Error&) {
  }
  try {
    static const fieldguide::Problem problem = seed::make_orbit_insertion();
    const fieldguide::FeedbackLaw law =
        fieldguide::FeedbackLaw::from_json(problem, text, "law.json");
    std::vector<double> u(1);
    double t_go = 0;
    const std::vector<double> x = {0.1, 0.05, 0.5, 0.1};
    law.evaluate(0.0, x, u, t_go);
  } catch (const fieldguide::Error&) {
  }
  return 0;
}
