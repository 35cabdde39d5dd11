#pragma once
// The one place the planner converts samples to core types and back: every
// request it takes goes through here, so the fuzzers (fuzz/) can feed it
// arbitrary bytes through the generated types. No middleware.

#include "rigorpush/common/scenario.hpp"
#include "rigorpush/planner/planner.hpp"

#include <rigorpush.h>

#include <cstdint>

namespace rp::planner {

/// Plans `q` for `scenario`, or says why not (unknown scenario, a
/// non-finite pose or parameter, ...) in the result. Budgets in ms.
PlanResult answer(const scenario::Scenario& scenario, const msg::PlanRequest& q, int grid_budget_ms,
                  int sampling_budget_ms);
msg::PlanReply to_reply(std::uint32_t id, const PlanResult& r);

}  // namespace rp::planner
