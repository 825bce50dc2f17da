#include "planner/motion/placement_search.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

#include "planner/motion/place_spots.h"
#include "planner/motion/region_grid.h"

namespace foonkb::motion {

namespace {

// The step's thing for a role of its motion's manipulation; nullptr for a role the kind does not
// take (variable -1) or a step without it.
const std::string* role_value(const task::Motion& motion, const task::PlanStep& step, int variable) {
  return variable < 0 ? nullptr : step.argument(motion.variables[variable].name.substr(1));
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
  const KitchenLayout& initial = planner_.initial_kitchen();
  PlacementResult result;
  result.kitchen = initial;

  // The arms that act on each object where it starts, before it is first picked up: they grasp it,
  // pour into it, release onto it or cut on it there (the object and the location of a step's
  // manipulation), so its slots must be within their reach.
  std::map<std::string, std::set<int>> arms_of;
  std::set<std::string> picked;
  for (const task::PlanStep& step : plan.steps) {
    const task::Motion* motion = planner_.library().find_motion(step.motion);
    if (!motion) continue;  // the motion planner refuses the plan
    const std::string* hand = role_value(*motion, step, motion->manipulation.hand);
    if (!hand) continue;
    const std::string* object = role_value(*motion, step, motion->manipulation.object);
    for (const std::string* thing : {object, role_value(*motion, step, motion->manipulation.location)}) {
      if (!thing || picked.count(*thing)) continue;
      for (std::size_t a = 0; a < robot.arms.size(); ++a)
        if (robot.arms[a].hand == *hand) arms_of[*thing].insert(static_cast<int>(a));
    }
    if (object && motion->manipulation.kind == task::ManipulationKind::Grasp) picked.insert(*object);
  }

  // Slots of an object: grid points of its region where it fits and every arm handling it can grasp it.
  auto slots = [&](const KitchenObject& object) {
    std::vector<Eigen::Vector3d> found;
    const KitchenRegion* region = initial.find_region(object.place);
    if (!region || !region->has_geometry) return found;
    std::vector<std::pair<double, Eigen::Vector3d>> ranked;
    const std::set<int>& arms = arms_of[object.name];
    for (const Eigen::Vector2d& centre : region_grid(*region, half_footprint(object.shape, object.pose), settings_.slot_spacing)) {
      KitchenObject moved = object;
      moved.pose.translation().head<2>() = centre;
      bool reachable = true;
      double distance = 0;
      for (int a : arms) {
        reachable = reachable && reaches(robot, a, moved, moved.bottom());
        distance += (centre - robot.arms[a].base.translation().head<2>()).norm();
      }
      if (reachable) ranked.push_back({distance, Eigen::Vector3d(centre.x(), centre.y(), object.bottom().z())});
    }
    std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& entry : ranked) found.push_back(entry.second);
    return found;
  };

  auto movable = [&](const KitchenLayout& kitchen, const std::string& name) {
    const KitchenObject* object = kitchen.find(name);
    return object && object->has_geometry && initial.find_region(object->place);
  };
  // Objects the failed step may be blamed on, in this order: the one it handles, the location of its
  // manipulation (where a grasped object stands, a pour's receiver, a release's or cut's support),
  // the bodies the failure names as touching, and, when the location is a region (a release finding
  // no free spot there), the objects that stand on it. Only objects standing on a region can move.
  auto blamed = [&](const KitchenLayout& kitchen, const StepMotion& failed) {
    std::vector<std::string> names{failed.object};
    const task::PlanStep& step = plan.steps[static_cast<std::size_t>(failed.step)];
    const std::string* location = nullptr;
    if (const task::Motion* motion = planner_.library().find_motion(step.motion))
      if ((location = role_value(*motion, step, motion->manipulation.location))) names.push_back(*location);
    if (failed.contact) names.insert(names.end(), {failed.contact->first, failed.contact->second});
    if (location && kitchen.find_region(*location))
      for (const KitchenObject& object : kitchen.objects)
        if (object.place == *location) names.push_back(object.name);
    std::vector<std::string> result;
    for (const std::string& name : names)
      if (movable(kitchen, name) && std::find(result.begin(), result.end(), name) == result.end()) result.push_back(name);
    return result;
  };
  std::map<std::string, std::vector<Eigen::Vector3d>> slot_cache;
  auto slots_of = [&](const KitchenLayout& kitchen, const std::string& name) -> const std::vector<Eigen::Vector3d>& {
    if (!slot_cache.count(name)) slot_cache[name] = slots(*kitchen.find(name));
    return slot_cache[name];
  };
  // A relocation moves one object and the bodies that were in its way (bottom centres), together.
  using Relocation = std::vector<std::pair<std::string, Eigen::Vector3d>>;
  auto relocated = [](KitchenLayout kitchen, const Relocation& relocation) {
    for (const auto& [name, bottom] : relocation) {
      const KitchenObject& object = *kitchen.find(name);
      Eigen::Isometry3d pose = object.pose;
      pose.translation() = bottom + Eigen::Vector3d(0, 0, object.shape.height() / 2);
      kitchen.move(name, pose);
    }
    return kitchen;
  };
  // Up to `slots_per_object` relocations of `name`: into a free slot, or into a slot that at most
  // `max_blockers` movable bodies block, each of them moved in turn to its first slot where it then
  // fits (so a packed region is re-laid several objects at a time).
  auto relocations = [&](const KitchenLayout& kitchen, const std::string& name) {
    std::vector<Relocation> found;
    const KitchenObject& object = *kitchen.find(name);
    for (const Eigen::Vector3d& slot : slots_of(kitchen, name)) {
      if (static_cast<int>(found.size()) >= settings_.slots_per_object) break;
      if ((slot - object.bottom()).norm() < 1e-9) continue;
      const std::vector<std::string> blockers = kitchen.footprint_blockers(object, slot.head<2>());
      if (static_cast<int>(blockers.size()) > settings_.max_blockers) continue;
      Relocation relocation{{name, slot}};
      KitchenLayout cleared = relocated(kitchen, relocation);
      bool cleared_all = true;
      for (const std::string& blocker : blockers) {
        if (!movable(kitchen, blocker)) {
          cleared_all = false;
          break;
        }
        const KitchenObject& body = *cleared.find(blocker);
        const std::vector<Eigen::Vector3d>& options = slots_of(kitchen, blocker);
        auto free = std::find_if(options.begin(), options.end(),
                                 [&](const Eigen::Vector3d& other) { return cleared.footprint_free(body, other.head<2>()); });
        if (free == options.end()) {
          cleared_all = false;
          break;
        }
        relocation.push_back({blocker, *free});
        cleared = relocated(cleared, {{blocker, *free}});
      }
      if (cleared_all) found.push_back(relocation);
    }
    return found;
  };
  // Progress of a placement: the steps that have a motion before the first that has none.
  auto progress = [](const PlanMotions& motions) {
    return static_cast<long>(motions.steps.size()) - (motions.solved() ? 0 : 1);
  };

  KitchenLayout& kitchen = result.kitchen;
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
      for (const Relocation& relocation : relocations(kitchen, name)) {
        if (result.rounds >= settings_.max_rounds) break;
        KitchenLayout trial = relocated(kitchen, relocation);
        PlanMotions trial_motions = planner_.plan(plan, trial);
        ++result.rounds;
        if (progress(trial_motions) > best) {
          best = progress(trial_motions);
          kitchen = std::move(trial);
          motions = std::move(trial_motions);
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
