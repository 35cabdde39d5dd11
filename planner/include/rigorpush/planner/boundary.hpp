#pragma once
// The one place the planner converts samples to core types and back: every
// request it takes goes through here, so the fuzzers (fuzz/) can feed it
// arbitrary bytes through the generated types. No middleware.

#include "rigorpush/common/scenario.hpp"
#include "rigorpush/planner/planner.hpp"

#include <rigorpush.h>

#include <cstdint>
#include <string>

namespace rp::planner {

/// The smallest grid spacing (px) and angle step (rad, 1 degree) a plan
/// request may ask for: a spacing of 1e-9 px would ask for a grid no
/// machine holds.
inline constexpr double kMinGridSpacing = 1.0;
inline constexpr double kMinAngleStep = 3.14159265358979323846 / 180.0;

/// What is wrong with a request's overrides of the scenario's planning
/// parameters, in one line; empty when nothing is.
std::string override_problem(const scenario::Scenario& s, const msg::PlanRequest& q);

/// Plans `q` for `scenario`, or says why not (unknown scenario, a
/// non-finite pose or parameter, ...) in the result. Budgets in ms.
PlanResult answer(const scenario::Scenario& scenario, const msg::PlanRequest& q, int grid_budget_ms,
                  int sampling_budget_ms);
msg::PlanReply to_reply(std::uint32_t id, const PlanResult& r);

}  // namespace rp::planner
