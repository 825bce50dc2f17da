#include "planner/motion/placement_search.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

namespace foonkb::motion {

namespace {

Eigen::Vector2d half_footprint(const Shape& shape) {
  if (shape.kind == Shape::Kind::Box) return shape.size.head<2>() / 2;
  return {shape.radius, shape.radius};
}

std::string point_text(const Eigen::Vector3d& point) {
  char text[80];
  std::snprintf(text, sizeof text, "[%.3f, %.3f, %.3f]", point.x(), point.y(), point.z());
  return text;
}

}  // namespace

PlacementSearch::PlacementSearch(const MotionPlanner& planner, PlacementSettings settings)
    : planner_(planner), settings_(settings) {}

PlacementResult PlacementSearch::find(const task::Plan& plan) const {
  const RobotModel& robot = planner_.robot();
  const Kitchen& initial = planner_.initial_kitchen();
  PlacementResult result;
  result.kitchen = initial;

  // The arms that handle each object somewhere in the plan.
  std::map<std::string, std::set<int>> arms_of;
  for (const task::PlanStep& step : plan.steps) {
    const std::string* object = step.argument("object");
    const std::string* hand = step.argument("hand");
    if (!object || !hand) continue;
    for (std::size_t a = 0; a < robot.arms.size(); ++a)
      if (robot.arms[a].hand == *hand) arms_of[*object].insert(static_cast<int>(a));
  }

  // Slots of an object: grid points of its region where it fits and every arm handling it can grasp it.
  auto slots = [&](const KitchenObject& object) {
    std::vector<Eigen::Vector3d> found;
    const KitchenRegion* region = initial.find_region(object.place);
    if (!region || !region->has_geometry) return found;
    Eigen::Vector2d half = half_footprint(object.shape);
    Eigen::Vector2d low = region->center.head<2>() - region->size.head<2>() / 2 + half;
    Eigen::Vector2d high = region->center.head<2>() + region->size.head<2>() / 2 - half;
    std::vector<std::pair<double, Eigen::Vector3d>> ranked;
    const std::set<int>& arms = arms_of[object.name];
    for (double y = low.y(); y <= high.y() + 1e-9; y += settings_.grid)
      for (double x = low.x(); x <= high.x() + 1e-9; x += settings_.grid) {
        KitchenObject moved = object;
        moved.pose.translation().head<2>() = Eigen::Vector2d(x, y);
        bool reachable = true;
        double distance = 0;
        for (int a : arms) {
          Arm arm(robot.arms[a]);
          bool any = false;
          for (const LineTarget& target : grasp_targets(moved, robot.arms[a].base.translation(), MotionPoseSettings{}))
            any = any || (!arm.inverse(target.start, robot.arms[a].home).empty() && !arm.inverse(target.end, robot.arms[a].home).empty());
          reachable = reachable && any;
          distance += (Eigen::Vector2d(x, y) - robot.arms[a].base.translation().head<2>()).norm();
        }
        if (reachable) ranked.push_back({distance, Eigen::Vector3d(x, y, object.bottom().z())});
      }
    std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& entry : ranked) found.push_back(entry.second);
    return found;
  };
  auto fits = [&](const Kitchen& kitchen, const KitchenObject& object, const Eigen::Vector3d& bottom) {
    return kitchen.footprint_free(object, bottom.head<2>());
  };

  // Objects the failed step may be blamed on, in this order: the one it handles, the receiver or
  // support it names (a pour's "to", a place's or cut's "location"), the bodies the failure names as
  // touching. Only objects standing on a region can move.
  auto blamed = [&](const Kitchen& kitchen, const StepMotion& failed) {
    std::vector<std::string> names{failed.object};
    const task::PlanStep& step = plan.steps[static_cast<std::size_t>(failed.step)];
    for (const char* argument : {"to", "location"})
      if (const std::string* value = step.argument(argument)) names.push_back(*value);
    if (failed.contact) names.insert(names.end(), {failed.contact->first, failed.contact->second});
    std::vector<std::string> movable;
    for (const std::string& name : names) {
      const KitchenObject* object = kitchen.find(name);
      if (!object || !object->has_geometry || !initial.find_region(object->place)) continue;
      if (std::find(movable.begin(), movable.end(), name) == movable.end()) movable.push_back(name);
    }
    return movable;
  };
  // Progress of a placement: the steps that have a motion before the first that has none.
  auto progress = [](const PlanMotions& motions) {
    return static_cast<long>(motions.steps.size()) - (motions.solved() ? 0 : 1);
  };

  std::map<std::string, std::vector<Eigen::Vector3d>> slot_cache;
  Kitchen& kitchen = result.kitchen;
  PlanMotions motions = planner_.plan(plan, kitchen);
  result.rounds = 1;
  long best = progress(motions);
  // First-improvement hill climbing over placements: a relocation is kept only when more steps get a
  // motion, so an object moved for one step stays put while a later step's object moves; ties are
  // not taken, so the search cannot cycle. Deterministic: slots in a fixed order, the planner seeded.
  while (!motions.solved() && result.rounds < settings_.max_rounds) {
    const StepMotion failed = motions.steps.back();  // a copy: `motions` changes when a relocation is kept
    bool improved = false;
    for (const std::string& name : blamed(kitchen, failed)) {
      const KitchenObject& object = *kitchen.find(name);
      if (!slot_cache.count(name)) slot_cache[name] = slots(object);
      int tried = 0;
      for (const Eigen::Vector3d& slot : slot_cache[name]) {
        if (tried >= settings_.slots_per_object || result.rounds >= settings_.max_rounds) break;
        if ((slot - object.bottom()).norm() < 1e-9 || !fits(kitchen, object, slot)) continue;
        ++tried;
        Kitchen trial = kitchen;
        Eigen::Isometry3d pose = object.pose;
        pose.translation() = slot + Eigen::Vector3d(0, 0, object.shape.height() / 2);
        trial.move(name, pose);
        PlanMotions trial_motions = planner_.plan(plan, trial);
        ++result.rounds;
        if (progress(trial_motions) > best) {
          best = progress(trial_motions);
          kitchen = trial;
          motions = trial_motions;
          improved = true;
          break;
        }
      }
      if (improved) break;
    }
    if (!improved) break;
  }
  result.found = motions.solved();
  if (!result.found) {
    const StepMotion& failed = motions.steps.back();
    result.failure = "step " + std::to_string(failed.step + 1) + " (" + failed.name + "): " + failed.failure;
  }

  std::string& report = result.report;
  for (const KitchenObject& object : kitchen.objects) {
    const KitchenObject* before = initial.find(object.name);
    if (!object.has_geometry || !before || (object.bottom() - before->bottom()).norm() < 1e-9) continue;
    result.moves.push_back({object.name, before->bottom(), object.bottom()});
  }
  report += std::string("placement search: ") + (result.found ? "every step has a motion" : "no placement found") + " after " +
            std::to_string(result.rounds) + " motion-planning round(s)\n";
  for (const PlacementMove& move : result.moves)
    report += "  moved " + move.object + " from " + point_text(move.from) + " to " + point_text(move.to) + "\n";
  report += "placement (bottom centres, world frame):\n";
  for (const KitchenObject& object : kitchen.objects)
    if (object.has_geometry && kitchen.is_fixed_body(object))
      report += "  " + object.name + " on " + object.place + ": " + point_text(object.bottom()) + "\n";
  if (!result.found && !result.failure.empty()) report += "  unsolved: " + result.failure + "\n";
  return result;
}

}  // namespace foonkb::motion
