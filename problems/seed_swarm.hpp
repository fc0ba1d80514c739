// What the seed's chapter-3 swarms share, so that each problem states only
// what is its own (its structure's genes and search ranges).
#pragma once

#include <array>

#include "fieldguide/transcribe/swarm_solver.hpp"

namespace fieldguide::seed {

/// A swarm over `control` of `swarm_size` particles for `iterations`, with the
/// random inertia weight and the four-stage exterior penalty that chapter 3
/// uses throughout; the stages default to those of §3.2-3.5 ({10, 20, 100, 300}).
inline SwarmSolveOptions chapter3_swarm(ControlKind control, int swarm_size, int iterations,
                                        std::array<double, 4> penalty_stages = {10, 20, 100, 300}) {
  SwarmSolveOptions o;
  o.shooting.parameterization.control = control;
  o.swarm.swarm_size = swarm_size;
  o.swarm.iterations = iterations;
  o.swarm.inertia = InertiaKind::Random;
  o.shooting.penalty.stages = penalty_stages;
  return o;
}

}  // namespace fieldguide::seed
