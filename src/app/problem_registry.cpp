#include "fieldguide/app/problem_registry.hpp"

#include "fieldguide/core/error.hpp"
#include "fieldguide/problems/classic_problems.hpp"
#include "fieldguide/problems/seed_problems.hpp"

namespace fieldguide::app {

ProblemRegistry& ProblemRegistry::add(std::string id, std::function<Problem()> make,
                                      std::string title, std::string group) {
  if (!make) throw Error("problem '" + id + "' is registered without a factory");
  RegisteredProblem entry;
  entry.id = std::move(id);
  entry.title = std::move(title);
  entry.group = std::move(group);
  entry.make = [make = std::move(make)](const ProblemVariants&) { return make(); };
  return add(std::move(entry));
}

ProblemRegistry& ProblemRegistry::add(RegisteredProblem entry) {
  if (entry.id.empty()) throw Error("a problem is registered without an id");
  if (entry.swarm_by_default && !entry.swarm)
    throw Error("problem '" + entry.id + "' is registered to be solved by its swarm, but has none",
                "give the entry a swarm (RegisteredProblem::swarm)");
  if (!entry.make) throw Error("problem '" + entry.id + "' is registered without a factory");
  if (contains(entry.id))
    throw Error("problem id '" + entry.id + "' is registered twice",
                "give each problem its own info().id");
  try {
    entry.field.validate();
    entry.law.validate();
  } catch (const Error& e) {
    throw Error("problem '" + entry.id + "': " + e.what(), e.hint());
  }
  entries_.push_back(std::move(entry));
  return *this;
}

const RegisteredProblem* ProblemRegistry::find(const std::string& id) const {
  for (const RegisteredProblem& e : entries_)
    if (e.id == id) return &e;
  return nullptr;
}

Problem ProblemRegistry::make(const std::string& id, const ProblemVariants& variants) const {
  const RegisteredProblem* entry = find(id);
  if (!entry) {
    std::string known;
    for (const RegisteredProblem& e : entries_) known += (known.empty() ? "" : ", ") + e.id;
    throw Error("unknown problem id '" + id + "'",
                known.empty() ? "no problem is registered" : "known ids: " + known);
  }
  if (entry->variants.empty() && !variants.empty())
    throw Error("problem '" + id + "' has no variant '" + variants.begin()->first + "'",
                "it takes no variants; " + variants_help());
  Problem problem = entry->make(variants);
  if (problem.id() != id)
    throw Error("problem registered as '" + id + "' reports info().id '" + problem.id() + "'",
                "register it under its own id: field and law files are bound to it");
  return problem;
}

std::string ProblemRegistry::variants_help() const {
  std::string text;
  for (const RegisteredProblem& e : entries_)
    if (!e.variants.empty()) text += (text.empty() ? "variants: " : "; ") + e.id + " " + e.variants;
  return text.empty() ? "no registered problem takes variants" : text;
}

ProblemRegistry builtin_problems() {
  ProblemRegistry registry;
  for (const seed::Entry& e : seed::seed_problems()) {
    RegisteredProblem entry;
    entry.id = e.id;
    entry.title = e.title;
    entry.variants = seed::variants_help(e.id);
    entry.group = "seed";
    entry.field = e.field;
    entry.law = e.law;
    entry.swarm = e.swarm;
    entry.swarm_by_default = e.swarm.has_value();
    entry.collocation_start = e.collocation_start;
    entry.make = [id = e.id](const ProblemVariants& v) { return seed::make_seed_problem(id, v); };
    if (seed::derived_semi_direct_form(e.id))
      entry.semi_direct = [id = e.id](const SemiDirectOptions& o) {
        return *seed::derived_semi_direct_form(id, o);
      };
    registry.add(std::move(entry));
  }
  for (const classic::ClassicEntry& e : classic::classic_suite()) {
    RegisteredProblem entry;
    entry.id = e.id;
    entry.group = "classic";
    entry.swarm = e.swarm;
    entry.collocation_start = e.collocation_start;
    entry.field.collocation_start = e.collocation_start;
    entry.make = [make = e.make](const ProblemVariants&) { return make(); };
    registry.add(std::move(entry));
  }
  return registry;
}

namespace {
// The parsing is the seed library's, but its hint lists the dissertation's
// variants, which mean nothing to a user's registry.
template <class Parse>
ProblemVariants parse_variants(const Parse& parse) {
  try {
    return parse();
  } catch (const Error& e) {
    throw Error(e.what(), "write each variant as KEY=VALUE (--help lists each problem's keys)");
  }
}
}  // namespace

ProblemVariants variants_from_text(const std::string& text) {
  return parse_variants([&] { return seed::parse_variant_text(text); });
}

ProblemVariants variants_from_list(const std::vector<std::string>& items) {
  return parse_variants([&] { return seed::parse_variant_list(items); });
}

}  // namespace fieldguide::app
