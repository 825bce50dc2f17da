#include "planner/motion/kitchen_layout.h"

#include <algorithm>
#include <cmath>

#include "planner/motion/arm.h"
#include "planner/motion/region_grid.h"
#include "src/model/error.h"

namespace foonkb::motion {

namespace {

// Contents rest this far above a container's bottom face, inside it.
constexpr double kContainerFloor = 0.005;
constexpr double kPi = 3.14159265358979323846;
// Footprints of fixed bodies are kept this far apart; ones exactly that far apart (to the grid's
// rounding, kFitSlack) do not overlap.
constexpr double kSlotMargin = 0.01, kFitSlack = 1e-9;
// A default slot keeps its footprint clear of every arm's base (region_grid.h), and lies, where it
// can, at a distance from the base of an arm working the region that the arm reaches down to
// comfortably.
constexpr double kComfortNearest = 0.2, kComfortFarthest = 0.45;

Eigen::Vector3d vector(const task::Vector3& value) { return {value[0], value[1], value[2]}; }

Eigen::Vector2d half_footprint(const KitchenObject& object) { return half_footprint(object.shape, object.pose); }

bool overlaps(const Eigen::Vector2d& a, const Eigen::Vector2d& half_a, const Eigen::Vector2d& b,
              const Eigen::Vector2d& half_b) {
  return std::abs(a.x() - b.x()) < half_a.x() + half_b.x() + kSlotMargin - kFitSlack &&
         std::abs(a.y() - b.y()) < half_a.y() + half_b.y() + kSlotMargin - kFitSlack;
}

}  // namespace

Eigen::Vector3d KitchenObject::bottom() const {
  return pose.translation() - pose.linear().col(2) * shape.height() / 2;
}

double KitchenObject::top() const { return pose.translation().z() + shape.height() / 2; }

KitchenObject* KitchenLayout::find(const std::string& name) {
  for (auto& object : objects)
    if (object.name == name) return &object;
  return nullptr;
}

const KitchenObject* KitchenLayout::find(const std::string& name) const { return const_cast<KitchenLayout*>(this)->find(name); }

const KitchenRegion* KitchenLayout::find_region(const std::string& name) const {
  for (const auto& region : regions)
    if (region.name == name) return &region;
  return nullptr;
}

const KitchenObject& KitchenLayout::solid(const std::string& name) const {
  const KitchenObject* object = find(name);
  if (!object) throw Error(ErrorKind::BadInput, "the environment has no object \"" + name + "\"", Location{file});
  if (!object->has_geometry)
    throw Error(ErrorKind::BadInput, "object \"" + name + "\" has no pose: give it \"geometry\" (and a \"position\" or a region with geometry)",
                Location{file, 0, "/objects/" + name});
  return *object;
}

double KitchenLayout::support_height(const std::string& place) const {
  if (const KitchenRegion* region = find_region(place)) return region->center.z() + region->size.z() / 2;
  const KitchenObject& object = solid(place);
  if (object.kind == task::EntityKind::Container) return object.bottom().z() + kContainerFloor;
  return object.top();
}

bool KitchenLayout::is_fixed_body(const KitchenObject& object) const {
  if (!object.has_geometry) return false;
  if (find_region(object.place)) return true;
  const KitchenObject* support = find(object.place);
  return support && support->kind == task::EntityKind::Machine;
}

void KitchenLayout::move(const std::string& name, const Eigen::Isometry3d& new_pose) {
  KitchenObject* object = find(name);
  Eigen::Isometry3d change = new_pose * object->pose.inverse(Eigen::Isometry);
  object->pose = new_pose;
  for (auto& inside : objects)
    if (inside.place == name) move(inside.name, change * inside.pose);
}

void KitchenLayout::put_inside(const std::string& name, const std::string& container) {
  KitchenObject* object = find(name);
  const KitchenObject& holder = solid(container);
  object->place = container;
  Eigen::Isometry3d pose = holder.pose;
  pose.translation() = holder.bottom() + holder.pose.linear().col(2) * (kContainerFloor + object->shape.height() / 2);
  move(name, pose);
}

KitchenLayout KitchenLayout::from_environment(const task::Environment& environment, const RobotModel& robot,
                                              const KitchenLayoutSettings& settings) {
  KitchenLayout kitchen;
  kitchen.file = environment.file;
  for (const task::Region& region : environment.regions) {
    KitchenRegion entry{region.name, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), false, {}};
    if (region.center && region.size) {
      entry.center = vector(*region.center);
      entry.size = vector(*region.size);
      entry.has_geometry = true;
    }
    for (std::size_t a = 0; a < robot.arms.size(); ++a) {
      const task::Hand* hand = environment.find_hand(robot.arms[a].hand);
      if (hand && (!hand->reaches || std::find(hand->reaches->begin(), hand->reaches->end(), region.name) != hand->reaches->end()))
        entry.arms.push_back(static_cast<int>(a));
    }
    kitchen.regions.push_back(entry);
  }
  for (const task::EnvironmentObject& source : environment.objects) {
    KitchenObject object;
    object.name = source.name;
    object.kind = source.kind;
    object.place = source.place;
    if (source.geometry.shape == task::Geometry::Shape::Box) {
      object.shape = Shape::box(vector(source.geometry.size));
      object.has_geometry = true;
    } else if (source.geometry.shape == task::Geometry::Shape::Cylinder) {
      object.shape = Shape::cylinder(source.geometry.radius, source.geometry.height);
      object.has_geometry = true;
    }
    if (source.position) object.pose.translation() = vector(*source.position) + Eigen::Vector3d(0, 0, object.shape.height() / 2);
    kitchen.objects.push_back(object);
  }

  // Default slots for solids on a region without a position, in file order.
  for (std::size_t i = 0; i < kitchen.objects.size(); ++i) {
    KitchenObject& object = kitchen.objects[i];
    const KitchenRegion* region = kitchen.find_region(object.place);
    if (!object.has_geometry || environment.objects[i].position || !region) continue;
    if (!region->has_geometry) {
      object.has_geometry = false;  // no pose: reported if a step needs it
      continue;
    }
    const Eigen::Vector2d half = half_footprint(object);
    std::vector<Eigen::Vector2d> working;  // the bases of the arms working the region
    for (int arm : region->arms) working.push_back(robot.arms[static_cast<std::size_t>(arm)].base.translation().head<2>());
    const auto comfortable = [&](const Eigen::Vector2d& centre, const Eigen::Vector2d& base) {
      const double distance = (centre - base).norm();
      return distance >= kComfortNearest && distance <= kComfortFarthest;
    };
    // Pass 0: every arm working the region reaches it comfortably (either hand may be given the
    // thing); pass 1: one of them does; both clear of the bases.
    const auto suitable = [&](const Eigen::Vector2d& centre, int pass) {
      if (!clear_of_arm_bases(robot, centre, half)) return false;
      const auto reaches = [&](const Eigen::Vector2d& base) { return comfortable(centre, base); };
      if (pass == 0) return std::all_of(working.begin(), working.end(), reaches);
      return working.empty() || std::any_of(working.begin(), working.end(), reaches);
    };
    bool placed = false;
    const std::vector<Eigen::Vector2d> grid = region_grid(*region, half, settings.slot_spacing);
    // A suitable free spot, else any free one.
    for (int pass = working.size() > 1 ? 0 : 1; pass < 3 && !placed; ++pass) {
      for (const Eigen::Vector2d& centre : grid) {
        if (pass < 2 && !suitable(centre, pass)) continue;
        bool free = true;
        for (std::size_t j = 0; j < kitchen.objects.size() && free; ++j) {
          const KitchenObject& other = kitchen.objects[j];
          bool has_pose = environment.objects[j].position.has_value() || j < i;
          if (j == i || !other.has_geometry || !has_pose || !kitchen.is_fixed_body(other)) continue;
          free = !overlaps(centre, half, other.pose.translation().head<2>(), half_footprint(other));
        }
        if (free) {
          object.pose.translation() << centre.x(), centre.y(), region->center.z() + region->size.z() / 2 + object.shape.height() / 2;
          placed = true;
          break;
        }
      }
    }
    if (!placed)
      throw Error(ErrorKind::BadInput, "no free slot for \"" + object.name + "\" in region \"" + region->name + "\"",
                  Location{kitchen.file, 0, "/objects/" + std::to_string(i)});
  }
  // Objects on machines without a position stand centred on them; contents rest on their floor.
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < kitchen.objects.size(); ++i) {
      KitchenObject& object = kitchen.objects[i];
      const KitchenObject* support = kitchen.find(object.place);
      if (!object.has_geometry || environment.objects[i].position || !support || !support->has_geometry) continue;
      if (support->kind == task::EntityKind::Container) {
        kitchen.put_inside(object.name, support->name);
      } else {
        object.pose = support->pose;
        object.pose.translation().z() = support->top() + object.shape.height() / 2;
      }
    }
  }
  // Objects in a hand hang upright and centred below its TCP (which points down, as in a top grasp),
  // the arm at home, so a held thing is put down or poured as one the arm picked up.
  for (const ArmModel& arm : robot.arms)
    for (auto& object : kitchen.objects) {
      if (object.place != arm.hand || !object.has_geometry) continue;
      object.tool_to_object = Eigen::Isometry3d::Identity();
      object.tool_to_object.linear() = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
      object.tool_to_object.translation() = Eigen::Vector3d(0, 0, object.shape.height() / 2);
      kitchen.move(object.name, Arm(arm).tool_pose(arm.home) * object.tool_to_object);
    }
  return kitchen;
}

KitchenLayout KitchenLayout::carried_into(const task::Environment& next, const RobotModel& robot,
                                         const KitchenLayoutSettings& settings) const {
  // What stands where it stood on a region keeps its spot, so the default slots go around it.
  task::Environment pinned = next;
  for (task::EnvironmentObject& object : pinned.objects) {
    const KitchenObject* carried = find(object.name);
    if (!carried || !carried->has_geometry || carried->place != object.place || !find_region(object.place)) continue;
    const Eigen::Vector3d bottom = carried->bottom();
    object.position = task::Vector3{bottom.x(), bottom.y(), bottom.z()};
  }
  KitchenLayout kitchen = from_environment(pinned, robot, settings);
  kitchen.file = next.file;
  // Unmoved things as they were (turned, held at their grasp), then every content on its
  // container's floor, holders first.
  std::vector<std::string> contents;
  for (KitchenObject& object : kitchen.objects) {
    const KitchenObject* holder = kitchen.find(object.place);
    if (object.has_geometry && holder && holder->has_geometry && holder->kind == task::EntityKind::Container) {
      contents.push_back(object.name);
      continue;
    }
    const KitchenObject* carried = find(object.name);
    if (!carried || !carried->has_geometry || !object.has_geometry || carried->place != object.place) continue;
    object.pose = carried->pose;
    object.tool_to_object = carried->tool_to_object;
  }
  std::vector<std::string> pending = contents;
  while (!pending.empty()) {
    std::vector<std::string> later;
    for (const std::string& name : pending) {
      const std::string& holder = kitchen.find(name)->place;
      if (std::find(pending.begin(), pending.end(), holder) != pending.end()) later.push_back(name);
      else kitchen.put_inside(name, holder);
    }
    if (later.size() == pending.size()) break;  // a loop of containers: left as from_environment put them
    pending = std::move(later);
  }
  return kitchen;
}

bool KitchenLayout::footprint_free(const KitchenObject& object, const Eigen::Vector2d& centre) const {
  return footprint_blockers(object, centre).empty();
}

std::vector<std::string> KitchenLayout::footprint_blockers(const KitchenObject& object, const Eigen::Vector2d& centre) const {
  std::vector<std::string> blockers;
  for (const KitchenObject& other : objects) {
    if (other.name == object.name || !is_fixed_body(other)) continue;
    if (overlaps(centre, half_footprint(object), other.pose.translation().head<2>(), half_footprint(other)))
      blockers.push_back(other.name);
  }
  return blockers;
}

void KitchenLayout::fill_scene(CollisionScene& scene, const RobotModel& robot) const {
  Eigen::Isometry3d table = Eigen::Isometry3d::Identity();
  table.translation() = table_center;
  // In parentheses, as no kitchen object is named so: a FOON kitchen may have an object "table".
  scene.add_fixed("(table)", Shape::box(table_size), table);
  for (const auto& object : objects)
    if (is_fixed_body(object)) scene.add_fixed(object.name, object.shape, object.pose);
  for (std::size_t a = 0; a < robot.arms.size(); ++a)
    for (const auto& object : objects)
      if (object.place == robot.arms[a].hand && object.has_geometry)
        scene.attach(static_cast<int>(a), object.name, object.shape, object.tool_to_object);
}

}  // namespace foonkb::motion
