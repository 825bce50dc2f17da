#include "app/pipeline/kitchen_for_tree.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "app/pipeline/work_files.h"
#include "planner/motion/kitchen_layout.h"
#include "planner/motion/place_spots.h"
#include "planner/task/json_input.h"
#include "planner/task/physical_form.h"
#include "src/model/error.h"
#include "src/model/identity.h"
#include "src/model/input_file.h"

namespace foonkb::pipeline {
namespace {

using task::EntityKind;
using task::Vector3;

// Between footprints: half the gripper's width (data/robot/dual_ur3e.json, 8 cm), so that the fingers
// closing on one thing from above clear its neighbours.
constexpr double kGap = 0.04;
constexpr double kStep = 0.01;  // the scan step
// No footprint comes nearer an arm's base than this: the base link's radius (6.5 cm) and a margin for
// the shoulder turning over it.
constexpr double kBaseClearance = 0.12;
constexpr double kEpsilon = 1e-9;
// A UR3e grasps from above between these distances of its base, in the table's plane: nearer, the
// wrist folds into the shoulder; farther, the arm (0.5 m) is stretched out.
constexpr double kNearestReach = 0.25, kFarthestReach = 0.45;
constexpr const char* kCounterName = "Back counter";

// Where an arm stands on the table and the hand it ends in.
struct ArmBase {
  std::string hand;
  double x = 0, y = 0;
};

std::vector<ArmBase> arm_bases(const motion::RobotModel& robot) {
  std::vector<ArmBase> bases;
  for (const motion::ArmModel& arm : robot.arms) bases.push_back({arm.hand, arm.base.translation().x(), arm.base.translation().y()});
  return bases;
}

struct Rectangle {
  double x0, y0, x1, y1;
  bool overlaps(const Rectangle& other) const {
    return x0 < other.x1 + kGap - kEpsilon && other.x0 < x1 + kGap - kEpsilon && y0 < other.y1 + kGap - kEpsilon &&
           other.y0 < y1 + kGap - kEpsilon;
  }
};

Rectangle rectangle_at(const Vector3& position, const task::Geometry& geometry) {
  const auto [width, depth] = task::footprint(geometry);
  return {position[0] - width / 2, position[1] - depth / 2, position[0] + width / 2, position[1] + depth / 2};
}

// Regions by the hands that reach them: a storage region is reached by one hand, the shared one by all.
struct RegionRoles {
  std::string ingredients, utensils, shared;
};

RegionRoles region_roles(const task::Environment& base) {
  RegionRoles roles;
  std::vector<std::string> storage;
  for (const task::Region& region : base.regions) {
    size_t reached_by = 0;
    for (const task::Hand& hand : base.hands)
      if (!hand.reaches || std::find(hand.reaches->begin(), hand.reaches->end(), region.name) != hand.reaches->end())
        ++reached_by;
    if (reached_by == base.hands.size() && roles.shared.empty()) roles.shared = region.name;
    else if (reached_by > 0) storage.push_back(region.name);
  }
  // In hand order: the first hand's storage takes the ingredients, the last one's the utensils.
  const auto storage_of = [&](const task::Hand& hand) -> std::string {
    for (const std::string& region : storage)
      if (!hand.reaches || std::find(hand.reaches->begin(), hand.reaches->end(), region) != hand.reaches->end())
        return region;
    return "";
  };
  if (!base.hands.empty()) {
    roles.ingredients = storage_of(base.hands.front());
    roles.utensils = storage_of(base.hands.back());
  }
  if (roles.shared.empty() && !base.regions.empty()) roles.shared = base.regions.front().name;
  if (roles.ingredients.empty()) roles.ingredients = roles.shared;
  if (roles.utensils.empty()) roles.utensils = roles.ingredients;
  return roles;
}


enum class Reach { AnyArm, EveryArm };

// Is the spot within the reach band of an arm whose hand works in the region (or of each of them)?
bool within_reach(const Vector3& position, const std::vector<const ArmBase*>& arms, Reach reach) {
  const auto reaches = [&](const ArmBase* arm) {
    const double distance = std::hypot(position[0] - arm->x, position[1] - arm->y);
    return distance >= kNearestReach && distance <= kFarthestReach;
  };
  return reach == Reach::EveryArm ? std::all_of(arms.begin(), arms.end(), reaches)
                                  : arms.empty() || std::any_of(arms.begin(), arms.end(), reaches);
}

// Does the footprint keep clear of every arm's base?
bool clear_of_bases(const Rectangle& footprint, const std::vector<ArmBase>& bases) {
  for (const ArmBase& arm : bases) {
    const double dx = std::max({footprint.x0 - arm.x, 0.0, arm.x - footprint.x1});
    const double dy = std::max({footprint.y0 - arm.y, 0.0, arm.y - footprint.y1});
    if (std::hypot(dx, dy) < kBaseClearance) return false;
  }
  return true;
}

// The first free spot for `object` in `region` within reach (scanned from the robot-side, left
// corner) that `acceptable` takes, or none. In a region several arms work, a spot every one of them
// reaches comes first: the task planner may give the thing to either hand.
std::optional<Vector3> free_spot(const task::Region& region, const task::Geometry& geometry,
                                 const std::vector<Rectangle>& taken, const std::vector<const ArmBase*>& arms,
                                 const std::vector<ArmBase>& bases,
                                 const std::function<bool(const Vector3&)>& acceptable = [](const Vector3&) { return true; }) {
  if (!region.center || !region.size) return std::nullopt;
  const Vector3& center = *region.center;
  const Vector3& size = *region.size;
  const auto [width, depth] = task::footprint(geometry);
  const double top = center[2] + size[2] / 2;
  for (Reach reach : {Reach::EveryArm, Reach::AnyArm}) {
    if (reach == Reach::EveryArm && arms.size() < 2) continue;
    for (double y = center[1] - size[1] / 2 + depth / 2; y + depth / 2 <= center[1] + size[1] / 2 + kEpsilon; y += kStep)
      for (double x = center[0] - size[0] / 2 + width / 2; x + width / 2 <= center[0] + size[0] / 2 + kEpsilon; x += kStep) {
        const Vector3 position{std::round(x * 1000) / 1000, std::round(y * 1000) / 1000, top};
        const Rectangle spot = rectangle_at(position, geometry);
        if (within_reach(position, arms, reach) && clear_of_bases(spot, bases) &&
            std::none_of(taken.begin(), taken.end(), [&](const Rectangle& other) { return spot.overlaps(other); }) &&
            acceptable(position))
          return position;
      }
  }
  return std::nullopt;
}

// A counter behind the regions (beyond their far edge, as wide as they are together, 0.5 m deep),
// for what finds no spot on them.
task::Region counter_behind(const std::vector<task::Region>& regions) {
  double x0 = 0, x1 = 0, far = 0, top = 0;
  bool first = true;
  for (const task::Region& region : regions) {
    if (!region.center || !region.size) continue;
    const Vector3& center = *region.center;
    const Vector3& size = *region.size;
    x0 = first ? center[0] - size[0] / 2 : std::min(x0, center[0] - size[0] / 2);
    x1 = first ? center[0] + size[0] / 2 : std::max(x1, center[0] + size[0] / 2);
    far = first ? center[1] + size[1] / 2 : std::max(far, center[1] + size[1] / 2);
    top = first ? center[2] : std::max(top, center[2]);
    first = false;
  }
  if (first) x1 = 1.0;
  constexpr double kDepth = 0.5, kApart = 0.1;
  const auto mm = [](double metres) { return std::round(metres * 1000) / 1000; };
  return task::Region{kCounterName, Vector3{mm((x0 + x1) / 2), mm(far + kApart + kDepth / 2), top}, Vector3{mm(x1 - x0), kDepth, 0.01}};
}

// Which hands reach each thing standing on a region where it stands, by the motion layer's test (a
// top grasp the arm's inverse kinematics solves, motion::reaches): written as the object's
// reached_by when fewer hands reach it than reach its region, so that the task planner gives it to a
// hand whose arm gets there.
void record_reach(task::Environment& kitchen, const motion::RobotModel& robot) {
  const motion::KitchenLayout layout = motion::KitchenLayout::from_environment(kitchen, robot);
  for (task::EnvironmentObject& object : kitchen.objects) {
    const task::Region* region = kitchen.find_region(object.place);
    const motion::KitchenObject* solid = layout.find(object.name);
    if (!region || !solid || !solid->has_geometry) continue;
    std::vector<std::string> region_hands, spot_hands;
    for (const task::Hand& hand : kitchen.hands) {
      if (hand.reaches && std::none_of(hand.reaches->begin(), hand.reaches->end(), [&](const std::string& reached) {
            return normalize_label(reached) == normalize_label(region->name);
          }))
        continue;
      region_hands.push_back(hand.name);
      const auto arm = std::find_if(robot.arms.begin(), robot.arms.end(), [&](const motion::ArmModel& model) {
        return normalize_label(model.hand) == normalize_label(hand.name);
      });
      if (arm != robot.arms.end() && motion::reaches(robot, static_cast<int>(arm - robot.arms.begin()), *solid, solid->bottom()))
        spot_hands.push_back(hand.name);
    }
    if (spot_hands.size() < region_hands.size()) object.reached_by = spot_hands;
  }
}

// One leaf object of the tree: the canonical label and what its nodes' states say.
struct Leaf {
  std::string name;
  std::string place;                   // a related container's name, from "in"/"on"
  std::vector<std::string> contents;   // from "contains"
  std::vector<std::pair<std::string, std::string>> attributes;  // declared attributes, first value wins
};

std::vector<Leaf> leaves_of(const Universe& universe, const TaskTree& tree, const task::MotionLibrary& library,
                            const task::GroundingMap& grounding) {
  std::vector<Leaf> leaves;
  std::map<std::string, size_t> by_name;
  for (size_t index : tree.from_kitchen) {
    const ObjectNode& node = universe.objects[index];
    const std::string name = grounding.canonical_object(node.label);
    auto [at, inserted] = by_name.emplace(name, leaves.size());
    if (inserted) leaves.push_back(Leaf{name, "", {}, {}});
    Leaf& leaf = leaves[at->second];
    for (const State& state : node.states) {
      const std::optional<task::StateGrounding> grounded = grounding.ground_state(state);
      if (!grounded || grounded->ignored() || grounded->values.empty()) continue;
      if (grounded->attribute == "place") {
        if (leaf.place.empty() && grounded->values.front() != name) leaf.place = grounded->values.front();
      } else if (grounded->attribute == "contents") {
        for (const std::string& item : grounded->values)
          if (item != "empty" && item != name &&
              std::find(leaf.contents.begin(), leaf.contents.end(), item) == leaf.contents.end())
            leaf.contents.push_back(item);
      } else if (const task::AttributeSpec* spec = library.find_attribute(grounded->attribute)) {
        const std::string& value = grounded->values.front();
        const bool declared = std::find(spec->values.begin(), spec->values.end(), value) != spec->values.end();
        const bool known = std::any_of(leaf.attributes.begin(), leaf.attributes.end(),
                                       [&](const auto& attribute) { return attribute.first == spec->name; });
        // A cut starting item is one graspable portion: the library's Pick takes only whole things.
        if (declared && !known && !(spec->name == "status" && value == "cut")) leaf.attributes.emplace_back(spec->name, value);
      }
    }
  }
  return leaves;
}

}  // namespace

std::filesystem::path default_base_environment_path() { return task::default_data_file("environments/dual_ur3e.json"); }

GeneratedKitchen kitchen_for_tree(const Universe& universe, const TaskTree& tree, const task::Environment& base,
                                  const task::MotionLibrary& library, const task::GroundingMap& grounding,
                                  const task::ObjectClassTable& classes, const motion::RobotModel& robot,
                                  const std::string& name, const KitchenSettings& settings) {
  const std::vector<ArmBase> bases = arm_bases(robot);
  GeneratedKitchen result;
  task::Environment& kitchen = result.environment;
  kitchen.name = name;
  kitchen.description = "Generated by foonkb kitchen from the task tree of " + name + ": its leaf objects laid out in " +
                        (base.name.empty() ? base.file : base.name) + "'s storage regions, with that kitchen's fixtures.";
  kitchen.regions = base.regions;
  kitchen.hands = base.hands;
  const RegionRoles roles = region_roles(base);

  // Fixtures: what stands directly on the shared region of the base kitchen, kept as it is.
  std::vector<Rectangle> taken;
  for (const task::EnvironmentObject& object : base.objects) {
    if (normalize_label(object.place) != normalize_label(roles.shared)) continue;
    kitchen.objects.push_back(object);
    if (object.position) taken.push_back(rectangle_at(*object.position, object.geometry));
  }

  const std::vector<Leaf> leaves = leaves_of(universe, tree, library, grounding);
  std::map<std::string, size_t> index_of;  // normalised object name -> index in kitchen.objects
  for (size_t i = 0; i < kitchen.objects.size(); ++i) index_of.emplace(normalize_label(kitchen.objects[i].name), i);
  const size_t first_leaf = kitchen.objects.size();
  for (const Leaf& leaf : leaves) {
    if (index_of.count(leaf.name)) continue;  // a fixture of that name serves
    const task::ObjectClass& object_class = classes.classify(leaf.name);
    task::EnvironmentObject object;
    object.name = leaf.name;
    object.kind = object_class.kind;
    object.use = object_class.use;
    object.geometry = object_class.geometry;
    object.form_inferred = true;  // Environment::parse infers it from the forms table
    object.attributes = leaf.attributes;
    index_of.emplace(normalize_label(leaf.name), kitchen.objects.size());
    kitchen.objects.push_back(std::move(object));
  }

  // Places: a leaf's own "in"/"on" first, then the containers' contents; never into itself or a loop.
  const auto holder = [&](const std::string& holder_name) -> task::EnvironmentObject* {
    auto found = index_of.find(normalize_label(holder_name));
    if (found == index_of.end()) return nullptr;
    task::EnvironmentObject& object = kitchen.objects[found->second];
    return object.holds_things() ? &object : nullptr;
  };
  const auto would_loop = [&](const task::EnvironmentObject& object, const std::string& into) {
    for (std::string at = into; !at.empty();) {
      if (normalize_label(at) == normalize_label(object.name)) return true;
      auto found = index_of.find(normalize_label(at));
      at = found == index_of.end() ? std::string() : kitchen.objects[found->second].place;
    }
    return false;
  };
  const auto put_into = [&](task::EnvironmentObject& object, const std::string& into) {
    const task::EnvironmentObject* container = holder(into);
    if (object.place.empty() && object.kind != EntityKind::Machine && container && !would_loop(object, container->name))
      object.place = container->name;
  };
  for (const Leaf& leaf : leaves)
    if (size_t at = index_of[normalize_label(leaf.name)]; at >= first_leaf && !leaf.place.empty())
      put_into(kitchen.objects[at], leaf.place);
  for (const Leaf& leaf : leaves)
    for (const std::string& item : leaf.contents)
      if (auto found = index_of.find(normalize_label(item)); found != index_of.end() && found->second >= first_leaf)
        put_into(kitchen.objects[found->second], leaf.name);

  // A loose liquid, powder or paste gets a vessel; everything else not inside something goes to its region.
  const task::FormTable forms = task::FormTable::load(task::default_forms_path());
  const size_t leaf_end = kitchen.objects.size();
  for (size_t i = first_leaf; i < leaf_end; ++i) {
    task::EnvironmentObject& object = kitchen.objects[i];
    if (!object.place.empty()) continue;
    if (object.kind == EntityKind::Ingredient && forms.form(object.name) != task::PhysicalForm::Solid) {
      std::string vessel_name = object.name + " container";
      if (!index_of.count(normalize_label(vessel_name))) {
        const task::ObjectClass& vessel_class = classes.classify("container");
        task::EnvironmentObject vessel;
        vessel.name = vessel_name;
        vessel.kind = EntityKind::Container;
        vessel.geometry = vessel_class.geometry;
        vessel.place = roles.ingredients;
        object.place = vessel_name;
        result.notes.push_back(object.name + " is a " + std::string(task::form_name(forms.form(object.name))) +
                               ": it stands in a container of its own, " + vessel_name);
        index_of.emplace(normalize_label(vessel_name), kitchen.objects.size());
        kitchen.objects.push_back(std::move(vessel));  // invalidates `object`; nothing uses it below
        continue;
      }
    }
    object.place = object.kind == EntityKind::Machine    ? roles.shared
                   : object.kind == EntityKind::Ingredient ? roles.ingredients
                                                           : roles.utensils;
  }

  // Positions: the first free spot of each object's region, in order; else of the shared region,
  // else of another region a hand works in. What fits in none stands on a counter behind them that no
  // hand reaches, so the task planner sees it out of reach instead of the motion planner finding no
  // room for it.
  const auto arms_for = [&](const task::Region& region) {
    std::vector<const ArmBase*> arms;
    for (const ArmBase& arm : bases)
      if (const task::Hand* hand = kitchen.find_hand(arm.hand);
          hand && (!hand->reaches || std::any_of(hand->reaches->begin(), hand->reaches->end(), [&](const std::string& reached) {
                     return normalize_label(reached) == normalize_label(region.name);
                   })))
        arms.push_back(&arm);
    return arms;
  };
  // Footprint area taken per region, gaps counted, against the share each keeps free.
  std::map<std::string, double> taken_area;
  const auto area_of = [](const task::Geometry& geometry) {
    const auto [width, depth] = task::footprint(geometry);
    return (width + kGap) * (depth + kGap);
  };
  const auto has_room = [&](const task::Region& region, const task::Geometry& geometry) {
    if (!region.size) return true;
    const double area = (*region.size)[0] * (*region.size)[1];
    return taken_area[normalize_label(region.name)] + area_of(geometry) <= (1 - settings.free_share) * area + kEpsilon;
  };
  for (size_t i = 0; i < first_leaf; ++i) taken_area[normalize_label(kitchen.objects[i].place)] += area_of(kitchen.objects[i].geometry);
  // Each region also keeps one spot free for the largest other thing whose home it is (the region its
  // kind goes to, also for what starts inside a container or on a machine), so that a hand can put it
  // down there while cooking: free area alone may lie in strips too narrow for it. Machines are not
  // carried.
  std::vector<std::pair<std::string, size_t>> by_size;  // home region, object; largest first
  for (size_t i = first_leaf; i < kitchen.objects.size(); ++i) {
    const task::EnvironmentObject& object = kitchen.objects[i];
    if (object.kind == EntityKind::Machine || object.geometry.shape == task::Geometry::Shape::None) continue;
    const std::string home = base.find_region(object.place) ? object.place
                             : object.kind == EntityKind::Ingredient ? roles.ingredients
                                                                     : roles.utensils;
    by_size.emplace_back(normalize_label(home), i);
  }
  std::stable_sort(by_size.begin(), by_size.end(), [&](const auto& a, const auto& b) {
    return area_of(kitchen.objects[a.second].geometry) > area_of(kitchen.objects[b.second].geometry);
  });
  // The footprints the largest other thing at home in `region` could take there now; none when there
  // is no such thing or it fits nowhere there.
  const auto room_for_largest = [&](const task::Region& region, size_t placing) {
    std::vector<Rectangle> room;
    const auto largest = std::find_if(by_size.begin(), by_size.end(), [&](const auto& entry) {
      return entry.second != placing && entry.first == normalize_label(region.name);
    });
    if (largest == by_size.end()) return room;
    const task::Geometry& geometry = kitchen.objects[largest->second].geometry;
    free_spot(region, geometry, taken, arms_for(region), bases, [&](const Vector3& position) {
      room.push_back(rectangle_at(position, geometry));
      return false;  // collects every spot
    });
    return room;
  };
  std::optional<task::Region> counter;
  for (size_t i = first_leaf; i < kitchen.objects.size(); ++i) {
    task::EnvironmentObject& object = kitchen.objects[i];
    const task::Region* own = base.find_region(object.place);
    if (!own) continue;  // inside a container
    std::vector<const task::Region*> candidates{own};
    if (const task::Region* shared = base.find_region(roles.shared); shared && shared != own) candidates.push_back(shared);
    for (const task::Region& region : base.regions)
      if (std::find(candidates.begin(), candidates.end(), &region) == candidates.end() && !arms_for(region).empty())
        candidates.push_back(&region);
    for (const task::Region* region : candidates) {
      if (!has_room(*region, object.geometry)) continue;
      const std::vector<Rectangle> room = room_for_largest(*region, i);
      const auto keeps_room = [&](const Vector3& position) {
        const Rectangle footprint = rectangle_at(position, object.geometry);
        return room.empty() ||
               std::any_of(room.begin(), room.end(), [&](const Rectangle& spot) { return !footprint.overlaps(spot); });
      };
      if ((object.position = free_spot(*region, object.geometry, taken, arms_for(*region), bases, keeps_room))) {
        object.place = region->name;
        break;
      }
    }
    if (!object.position) {
      if (!counter) counter = counter_behind(base.regions);
      object.position = free_spot(*counter, object.geometry, taken, {}, bases);
      object.place = counter->name;
    }
    if (object.place != own->name)
      result.notes.push_back(object.name + " has no free spot on " + own->name + ": it stands on " + object.place +
                             (counter && object.place == counter->name ? ", which no hand reaches" : ""));
    if (object.position) taken.push_back(rectangle_at(*object.position, object.geometry));
    taken_area[normalize_label(object.place)] += area_of(object.geometry);
  }
  if (counter) {
    // Every hand keeps the regions it had: the counter is reached by none.
    for (task::Hand& hand : kitchen.hands)
      if (!hand.reaches) {
        hand.reaches.emplace();
        for (const task::Region& region : base.regions) hand.reaches->push_back(region.name);
      }
    kitchen.regions.push_back(*counter);
  }

  record_reach(kitchen, robot);

  // Checked as any kitchen file is: loads, places exist, attribute values are the library's.
  result.environment = task::Environment::parse(kitchen.to_json(), name, library);
  return result;
}

KitchenReport generate_kitchen(const KitchenRequest& request, const std::filesystem::path& database, Progress& progress) {
  const task::MotionLibrary library =
      task::MotionLibrary::load(request.library.empty() ? task::default_motion_library_path() : request.library);
  const task::GroundingMap grounding =
      task::GroundingMap::load(request.grounding.empty() ? task::default_grounding_path() : request.grounding, library);
  const task::ObjectClassTable classes =
      task::ObjectClassTable::load(request.classes.empty() ? task::default_object_geometry_path() : request.classes);
  const task::Environment base =
      task::Environment::load(request.base.empty() ? default_base_environment_path() : request.base, library);

  const UniverseView view = UniverseView::read(database);
  progress.update("retrieving the task tree");
  KitchenReport report;
  std::vector<ObjectNode> starts;
  const std::vector<size_t> goals = resolve_goal(view.graph(), dish_goal(request.dish));
  for (size_t object : foon_recipe_starts(view.universe(), goals)) starts.push_back(view.universe().objects[object]);
  report.tree = retrieve_dish_tree(view.graph(), AvailableObjects(view.graph(), starts), request.dish);
  progress.done("task tree: " + std::to_string(report.tree.units.size()) + " units, " +
                std::to_string(report.tree.from_kitchen.size()) + " object nodes from the kitchen");
  const motion::RobotModel robot =
      motion::load_robot_model(request.robot.empty() ? motion::default_robot_model_path() : request.robot);
  report.kitchen = kitchen_for_tree(view.universe(), report.tree, base, library, grounding, classes, robot,
                                    normalize_label(request.dish.goal) + " kitchen", request.settings);
  report.kitchen.environment.file = request.out.string();
  for (const std::string& note : report.kitchen.notes) progress.done("note: " + note);
  write_text_file(request.out, report.kitchen.environment.to_json().dump(2) + "\n");
  return report;
}

}  // namespace foonkb::pipeline
