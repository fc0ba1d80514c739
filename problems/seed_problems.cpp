#include "problems/seed_problems.hpp"

namespace seed {

std::vector<Entry> seed_problems() {
  // Titles are read from each problem's info() so there is one source of truth.
  std::vector<std::function<fieldguide::Problem()>> makers = {
      [] { return make_ackley(); },
      make_ackley_constrained,
      make_max_energy_orbit,
      make_solar_sail,
      [] { return make_b727_climb(); },
      [] { return make_multiburn_transfer(); },
      make_two_link_arm,
      make_orbit_insertion,
      make_orbit_transfer,
      make_hcv_no_fly,
      make_ballistic_pursuit,
      make_orbital_pursuit,
      [] { return make_aotv(); }};
  std::vector<Entry> entries;
  for (auto& m : makers) {
    const fieldguide::Problem p = m();
    entries.push_back({p.id(), p.info().title, m});
  }
  return entries;
}

fieldguide::Problem make_seed_problem(const std::string& id) {
  std::string known;
  for (const auto& e : seed_problems()) {
    if (e.id == id) return e.make();
    known += (known.empty() ? "" : ", ") + e.id;
  }
  throw fieldguide::Error("unknown problem id '" + id + "'", "known ids: " + known);
}

}  // namespace seed
