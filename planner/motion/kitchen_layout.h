// KitchenLayout: the solid kitchen for motion planning, from an environment's optional geometry (world frame,
// metres, table top z = 0; an object's position is the centre of its bottom face). Each object has
// a shape and a pose; an object without a position gets a default slot in its region (the first
// point of the region grid, see region_grid.h, where no other object takes its footprint, clear of
// the arms' bases and within easy reach of every arm working the region, else of one of them; else
// the first free one); an
// object inside a container rests on the container's floor and is no collision body of its own; an
// object in a hand is attached to that hand's gripper. Fixed bodies: the table and every object that
// stands on a region or a machine.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "planner/motion/collision_scene.h"
#include "planner/task/environment.h"

namespace foonkb::motion {

struct KitchenObject {
  std::string name;
  task::EntityKind kind = task::EntityKind::Ingredient;
  Shape shape;
  bool has_geometry = false;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // of the shape's centre
  std::string place;                                       // region, container, machine or hand
  Eigen::Isometry3d tool_to_object = Eigen::Isometry3d::Identity();  // while held
  Eigen::Vector3d bottom() const;  // centre of the bottom face
  double top() const;              // height of the top face
};

struct KitchenRegion {
  std::string name;
  Eigen::Vector3d center, size;  // an axis-aligned box; objects stand on its top face
  bool has_geometry = false;
  std::vector<int> arms;  // the robot's arms whose hands work in the region (the environment's reaches)
};

struct KitchenLayoutSettings {
  double slot_spacing = 0.01;  // of the grid default slots are taken from, metres
};

class KitchenLayout {
 public:
  // `file` names the environment in errors (an object without a pose, a region without geometry).
  static KitchenLayout from_environment(const task::Environment& environment, const RobotModel& robot,
                                        const KitchenLayoutSettings& settings = {});
  // This solid kitchen where `next` says things are (the kitchen after another agent's steps): an
  // object whose place is unchanged keeps its pose, its grasp and its contents' poses; one that moved
  // is laid out as from_environment lays out an object without a position, around the ones that stayed.
  KitchenLayout carried_into(const task::Environment& next, const RobotModel& robot,
                             const KitchenLayoutSettings& settings = {}) const;

  std::vector<KitchenObject> objects;
  std::vector<KitchenRegion> regions;
  Eigen::Vector3d table_center{0, 0.4, -0.02}, table_size{1.5, 0.8, 0.04};
  std::string file;

  KitchenObject* find(const std::string& name);
  const KitchenObject* find(const std::string& name) const;
  const KitchenRegion* find_region(const std::string& name) const;
  // The object, or Error(BadInput) naming the environment file when it is unknown or has no geometry.
  const KitchenObject& solid(const std::string& name) const;
  // Height things stand on at `place`: a region's top, a machine's top, a container's floor.
  double support_height(const std::string& place) const;
  // A solid takes part in collision when it stands on a region or a machine (not inside a container,
  // not in a hand).
  bool is_fixed_body(const KitchenObject& object) const;
  // Moves an object's centre to `new_pose`, carrying everything inside it along.
  void move(const std::string& name, const Eigen::Isometry3d& new_pose);
  // Puts `name` into `container`: it now rests on the container's floor, centred.
  void put_inside(const std::string& name, const std::string& container);

  // Whether `object` (as it is turned now) fits with its footprint (region_grid.h) centred at
  // `centre` without overlapping the footprint of another fixed body (1 cm apart).
  bool footprint_free(const KitchenObject& object, const Eigen::Vector2d& centre) const;
  // The fixed bodies in the way of that footprint, in kitchen order.
  std::vector<std::string> footprint_blockers(const KitchenObject& object, const Eigen::Vector2d& centre) const;

  // The table and the fixed bodies into the scene; held objects attached to their arms.
  void fill_scene(CollisionScene& scene, const RobotModel& robot) const;
};

}  // namespace foonkb::motion
