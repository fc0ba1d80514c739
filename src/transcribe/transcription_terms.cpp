#include "fieldguide/transcribe/transcription_terms.hpp"

#include <cmath>

#include "fieldguide/core/error.hpp"
#include "fieldguide/core/problem.hpp"

namespace fieldguide {
namespace {

void check_function(const std::string& kind, const std::string& name, const GenericFunction& f) {
  if (f.empty()) throw Error(kind + " '" + name + "' has no function");
  if (f.outputs() < 1) throw Error(kind + " '" + name + "' has no outputs");
}

void check_bounds(const std::string& kind, const std::string& name, int outputs,
                  const std::vector<double>& lower, const std::vector<double>& upper) {
  if (static_cast<int>(lower.size()) != outputs || static_cast<int>(upper.size()) != outputs)
    throw Error(kind + " '" + name + "' has " + std::to_string(outputs) + " outputs but " +
                    std::to_string(lower.size()) + " lower and " + std::to_string(upper.size()) +
                    " upper bounds",
                "give one lower and one upper bound per output (-kInf / kInf for none)");
  for (int r = 0; r < outputs; ++r)
    if (std::isnan(lower[r]) || std::isnan(upper[r]) || lower[r] > upper[r])
      throw Error(kind + " '" + name + "': output " + std::to_string(r) + " has bounds [" +
                      std::to_string(lower[r]) + ", " + std::to_string(upper[r]) + "]",
                  "lower must not exceed upper; equal bounds make an equality");
}

}  // namespace

void TranscriptionAdditions::validate(const Problem& problem) const {
  const int phases = static_cast<int>(problem.info().phases.size());
  for (const NodeConstraint& c : node_constraints) {
    check_function("node constraint", c.name, c.function);
    check_bounds("node constraint", c.name, c.function.outputs(), c.lower, c.upper);
    for (int p : c.phases)
      if (p < 0 || p >= phases)
        throw Error("node constraint '" + c.name + "' names phase " + std::to_string(p) + ", '" +
                        problem.id() + "' has " + std::to_string(phases),
                    "phases are numbered from 0; leave the list empty for every phase");
  }
  for (const EndpointConstraint& c : endpoint_constraints) {
    check_function("endpoint constraint", c.name, c.function);
    check_bounds("endpoint constraint", c.name, c.function.outputs(), c.lower, c.upper);
  }
  for (const EndpointCost& c : endpoint_costs) {
    check_function("endpoint cost", c.name, c.function);
    if (c.function.outputs() != 1)
      throw Error("endpoint cost '" + c.name + "' has " + std::to_string(c.function.outputs()) +
                  " outputs; a cost has one");
  }
}

}  // namespace fieldguide
