// OfflineTaskPlanner: the offline A* search (offline_planner.h) as a TaskPlanner. Its notes give
// the states expanded and whether the plan is proven shortest.
#pragma once

#include "planner/task/offline_planner.h"
#include "planner/task/task_planner.h"

namespace foonkb::task {

class OfflineTaskPlanner final : public TaskPlanner {
 public:
  explicit OfflineTaskPlanner(PlannerSettings settings = {}) : settings_(settings) {}
  const char* name() const override { return "offline"; }
  PlannerOutcome plan(const World& world, const Targets& targets) override;

 private:
  PlannerSettings settings_;
};

}  // namespace foonkb::task
