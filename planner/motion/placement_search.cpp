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

  std::map<std::string, std::size_t> next_slot;
  std::map<std::string, std::vector<Eigen::Vector3d>> slot_cache;
  Kitchen& kitchen = result.kitchen;
  for (result.rounds = 1; result.rounds <= settings_.max_rounds; ++result.rounds) {
    PlanMotions motions = planner_.plan(plan, kitchen);
    if (motions.solved()) {
      result.found = true;
      break;
    }
    const StepMotion& failed = motions.steps.back();
    result.failure = "step " + std::to_string(failed.step + 1) + " (" + failed.name + "): " + failed.failure;
    std::vector<std::string> blamed{failed.object};
    if (failed.contact) blamed.insert(blamed.end(), {failed.contact->first, failed.contact->second});
    bool moved = false;
    for (const std::string& name : blamed) {
      const KitchenObject* object = kitchen.find(name);
      if (!object || !object->has_geometry || !initial.find_region(object->place)) continue;
      if (!slot_cache.count(name)) slot_cache[name] = slots(*object);
      const auto& candidates = slot_cache[name];
      std::size_t& next = next_slot[name];
      while (next < candidates.size() && !fits(kitchen, *object, candidates[next])) ++next;
      if (next >= candidates.size()) continue;
      Eigen::Isometry3d pose = object->pose;
      pose.translation() = candidates[next++] + Eigen::Vector3d(0, 0, object->shape.height() / 2);
      kitchen.move(name, pose);
      moved = true;
      break;
    }
    if (!moved) break;
  }
  if (result.rounds > settings_.max_rounds) result.rounds = settings_.max_rounds;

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
