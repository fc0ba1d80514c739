#include "fieldguide/core/problem.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fieldguide {
namespace {

void check_names(std::vector<std::string>& names, int n, const char* field, const char* prefix,
                 const std::string& id) {
  if (names.empty()) {
    for (int i = 0; i < n; ++i) names.push_back(prefix + std::to_string(i + 1));
    return;
  }
  if (static_cast<int>(names.size()) != n) {
    std::ostringstream os;
    os << "problem '" << id << "': info()." << field << " has " << names.size()
       << " entries but the problem declares " << n;
    throw Error(os.str(), "make the names match the size constants (kStates, kControls, ...)");
  }
}

void check_bounds(const std::vector<Interval>& b, int n, const std::string& where) {
  if (!b.empty() && static_cast<int>(b.size()) != n)
    throw Error(where + " has " + std::to_string(b.size()) + " entries, expected " +
                std::to_string(n) + " (or none for unbounded)");
  for (std::size_t i = 0; i < b.size(); ++i)
    if (std::isnan(b[i].lower) || std::isnan(b[i].upper) || b[i].lower > b[i].upper)
      throw Error(where + "[" + std::to_string(i) + "] is not an interval (lower > upper or NaN)");
}

// Player roles of a game: 0 (the pursuer, minimizing) or 1 (the evader,
// maximizing), and both players must own a control, or it is no game.
void check_players(const ProblemInfo& info, const std::string& id) {
  auto valid = [](int p) { return p == 0 || p == 1; };
  for (std::size_t c = 0; c < info.control_player.size(); ++c)
    if (!valid(info.control_player[c]))
      throw Error("problem '" + id + "': control_player[" + std::to_string(c) + "] is " +
                      std::to_string(info.control_player[c]),
                  "players are 0 (pursuer, minimizes) and 1 (evader, maximizes)");
  for (std::size_t r = 0; r < info.state_player.size(); ++r)
    if (!valid(info.state_player[r]))
      throw Error("problem '" + id + "': state_player[" + std::to_string(r) + "] is " +
                      std::to_string(info.state_player[r]),
                  "players are 0 (pursuer) and 1 (evader)");
  if (info.control_player.empty()) {
    if (!info.state_player.empty())
      throw Error("problem '" + id + "': state_player without control_player",
                  "a game names the owner of every control in control_player");
    return;
  }
  for (int p : {0, 1})
    if (std::count(info.control_player.begin(), info.control_player.end(), p) == 0)
      throw Error("problem '" + id + "': player " + std::to_string(p) + " owns no control",
                  "a game needs a control for each player; otherwise leave control_player empty");
}

void validate_impl(const ProblemInfo& info, const ProblemSizes& s) {
  const std::string id = info.id.empty() ? std::string("<no id>") : info.id;
  if (info.id.empty()) throw Error("problem info has an empty id", "set info().id");
  if (s.states < 0 || s.controls < 0 || s.parameters < 0 || s.terminal < 0 ||
      s.terminal_inequality < 0 || s.path < 0 || s.junction < 0 || s.junction_inequality < 0)
    throw Error("problem '" + id + "': a size is negative");
  if ((s.junction > 0 || s.junction_inequality > 0) && info.phases.size() < 2)
    throw Error("problem '" + id + "' declares junction conditions but has " +
                    std::to_string(info.phases.size()) + " phase(s)",
                "junction conditions hold at the end of each phase but the last: give "
                "info().phases two or more phases, or write the condition as a terminal one");
  if (s.states > 0) {
    if (info.phases.empty())
      throw Error("problem '" + id + "' has states but no phases",
                  "add at least one PhaseInfo to info().phases");
    if (static_cast<int>(info.initial_state.size()) != s.states)
      throw Error("problem '" + id + "': initial_state has " +
                  std::to_string(info.initial_state.size()) + " entries, expected " +
                  std::to_string(s.states));
    for (double v : info.initial_state)
      if (!std::isfinite(v)) throw Error("problem '" + id + "': initial_state is not finite");
  }
  for (std::size_t k = 0; k < info.phases.size(); ++k) {
    const auto& ph = info.phases[k];
    const std::string where = "problem '" + id + "': phases[" + std::to_string(k) + "]";
    check_bounds(ph.control_bounds, s.controls, where + ".control_bounds");
    check_bounds(ph.state_bounds, s.states, where + ".state_bounds");
    if (ph.duration.lower < 0 || ph.duration.lower > ph.duration.upper)
      throw Error(where + ".duration must satisfy 0 <= lower <= upper");
  }
  check_bounds(info.parameter_bounds, s.parameters, "problem '" + id + "': parameter_bounds");
  if (!info.field.box_names.empty() && info.field.box_names.size() != info.field.box.size())
    throw Error("problem '" + id + "': field.box_names and field.box differ in length");
  check_bounds(info.field.box, static_cast<int>(info.field.box.size()),
               "problem '" + id + "': field.box");
  if (!info.control_player.empty() && static_cast<int>(info.control_player.size()) != s.controls)
    throw Error("problem '" + id + "': control_player needs one entry per control");
  if (!info.state_player.empty() && static_cast<int>(info.state_player.size()) != s.states)
    throw Error("problem '" + id + "': state_player needs one entry per state");
  check_players(info, id);
  const TerminalEvent& ev = info.terminal_event;
  if (ev.defined() && (ev.constraint >= s.terminal || (ev.direction != 1 && ev.direction != -1)))
    throw Error("problem '" + id + "': terminal_event needs a terminal constraint index below " +
                std::to_string(s.terminal) + " and a direction of +1 or -1");
}

void fill_default_names(ProblemInfo& info, const ProblemSizes& s) {
  const std::string& id = info.id;
  check_names(info.state_names, s.states, "state_names", "x", id);
  check_names(info.control_names, s.controls, "control_names", "u", id);
  check_names(info.parameter_names, s.parameters, "parameter_names", "p", id);
  check_names(info.terminal_names, s.terminal, "terminal_names", "psi", id);
  check_names(info.terminal_inequality_names, s.terminal_inequality, "terminal_inequality_names",
              "g", id);
  check_names(info.path_names, s.path, "path_names", "c", id);
  check_names(info.junction_names, s.junction, "junction_names", "j", id);
  check_names(info.junction_inequality_names, s.junction_inequality, "junction_inequality_names",
              "h", id);
}

}  // namespace

void validate(const ProblemInfo& info, const ProblemSizes& sizes) {
  validate_impl(info, sizes);
}

void Problem::finish() {
  info_ = impl_->info();
  sizes_ = impl_->sizes();
  has_lagrange_ = impl_->has_lagrange();
  has_mayer_ = impl_->has_mayer();
  has_optimal_control_ = impl_->has_optimal_control();
  fill_default_names(info_, sizes_);
  validate(info_, sizes_);
  if (!impl_->has_initial_state_map() && !info_.field.box.empty() &&
      static_cast<int>(info_.field.box.size()) != sizes_.states)
    throw Error("problem '" + info_.id + "': field.box has " +
                    std::to_string(info_.field.box.size()) + " intervals but there are " +
                    std::to_string(sizes_.states) + " states",
                "give one interval per state, or define initial_state_from(sample)");
}

Problem Problem::with_info(ProblemInfo info) const {
  fill_default_names(info, sizes_);
  validate(info, sizes_);
  Problem copy = *this;
  copy.info_ = std::move(info);
  return copy;
}

std::vector<double> Problem::initial_state_from(std::span<const double> sample) const {
  if (sample.size() != info_.field.box.size())
    throw Error("problem '" + info_.id + "': a box sample needs " +
                std::to_string(info_.field.box.size()) + " values, got " +
                std::to_string(sample.size()));
  std::vector<double> x0 = impl_->initial_state_from(sample);
  if (static_cast<int>(x0.size()) != sizes_.states)
    throw Error("problem '" + info_.id + "': initial_state_from returned " +
                std::to_string(x0.size()) + " values, expected " + std::to_string(sizes_.states));
  return x0;
}

int Problem::outputs(NodeFunction f) const {
  switch (f) {
    case NodeFunction::Dynamics: return sizes_.states;
    case NodeFunction::Lagrange: return 1;
    case NodeFunction::Path: return sizes_.path;
  }
  return 0;
}

int Problem::outputs(EndpointFunction f) const {
  switch (f) {
    case EndpointFunction::Mayer: return 1;
    case EndpointFunction::Terminal: return sizes_.terminal;
    case EndpointFunction::TerminalInequality: return sizes_.terminal_inequality;
  }
  return 0;
}

}  // namespace fieldguide
