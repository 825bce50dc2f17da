#include "planner/task/offline_planner.h"

#include <algorithm>

#include "planner/task/offline/explanations.h"
#include "planner/task/offline/modes.h"
#include "planner/task/offline/problem.h"

namespace foonkb::task {

struct OfflinePlanner::Impl {
  Impl(const World& world, const Targets& targets, PlannerSettings settings) : problem(world, targets, settings) {}
  offline::Problem problem;
};

OfflinePlanner::OfflinePlanner(const World& world, const Targets& targets, PlannerSettings settings)
    : impl_(std::make_shared<const Impl>(world, targets, settings)) {}

PlanResult OfflinePlanner::plan() const { return plan(impl_->problem.world.initial_state(), 0); }

PlanResult OfflinePlanner::plan(const WorldState& start, size_t first_scene) const {
  return offline::plan_in_mode(impl_->problem, start, first_scene);
}

bool OfflinePlanner::satisfied(const WorldState& state, size_t scene) const {
  const offline::Problem& problem = impl_->problem;
  const auto compiled = std::find_if(problem.scenes.begin(), problem.scenes.end(),
                                     [&](const offline::CompiledScene& item) { return item.index == scene; });
  return compiled == problem.scenes.end() || offline::all_hold(problem.world, state, *compiled);
}

std::vector<std::string> OfflinePlanner::unmet(const WorldState& state, size_t scene) const {
  return offline::unmet(impl_->problem, state, scene);
}

const PlannerSettings& OfflinePlanner::settings() const { return impl_->problem.settings; }

}  // namespace foonkb::task
