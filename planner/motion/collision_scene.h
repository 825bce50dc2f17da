// CollisionScene: the collision world of one moment of a plan, checked with FCL. Fixed bodies are the table
// and every object that is not held (box or cylinder). Each arm is a capsule per link plus its
// gripper box, and the object it holds, attached to the gripper so it moves with it; a detached
// object becomes a fixed body again. A query sets one arm's joints and names the first two bodies in
// contact. Not reported: neighbouring bodies of one arm's chain (link i and i+1, last link and
// gripper, gripper and held object), which always touch at their joint, and pairs explicitly allowed
// for a motion (the gripper and the object it closes on, a knife and what it cuts).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "planner/motion/arm.h"

namespace foonkb::motion {

// A solid's shape, centred on its pose's origin with its axis (cylinder, capsule) along local z.
struct Shape {
  enum class Kind { Box, Cylinder, Capsule };
  Kind kind = Kind::Box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box extents
  double radius = 0, length = 0;                   // cylinder height / capsule segment length
  double height() const { return kind == Kind::Box ? size.z() : length + (kind == Kind::Capsule ? 2 * radius : 0); }
  static Shape box(const Eigen::Vector3d& size);
  static Shape cylinder(double radius, double height);
};

struct Contact {
  std::string first, second;
  std::string describe() const { return first + " and " + second; }
};

class CollisionScene {
 public:
  explicit CollisionScene(const RobotModel& robot);
  ~CollisionScene();
  CollisionScene(const CollisionScene&) = delete;
  CollisionScene& operator=(const CollisionScene&) = delete;

  int arm_count() const { return static_cast<int>(arms_.size()); }
  const Arm& arm(int index) const;

  void add_fixed(const std::string& name, const Shape& shape, const Eigen::Isometry3d& pose);
  void remove_fixed(const std::string& name);  // no-op when absent
  bool has_fixed(const std::string& name) const;

  void set_joints(int arm, const JointVector& joints);
  const JointVector& joints(int arm) const;

  // Attaches `name` to the arm's TCP at `tool_to_object`; the arm must hold nothing.
  void attach(int arm, const std::string& name, const Shape& shape, const Eigen::Isometry3d& tool_to_object);
  // Releases the held object and returns it as a fixed body where it is now; nullopt when empty.
  std::optional<std::string> detach_to_fixed(int arm);
  std::optional<std::string> held(int arm) const;

  void allow_contact(const std::string& first, const std::string& second);
  void clear_allowed_contacts();

  // Sets the arm's joints, then the first contact of that arm's bodies with the fixed bodies, the
  // other arms and its own non-neighbouring bodies; nullopt when free.
  std::optional<Contact> collision(int arm, const JointVector& joints);
  // Every reportable contact in the scene as it is (all arms), for diagnostics and re-checks.
  std::vector<Contact> all_contacts() const;
  // The same test for two named bodies regardless of neighbour or allowed rules (tests use it to show
  // that a skipped pair really touches).
  bool bodies_touch(const std::string& first, const std::string& second) const;

 private:
  struct Body;
  struct ArmBodies;
  int body_id(const std::string& name);
  void place_arm(ArmBodies& arm);
  bool reportable(const Body& a, const Body& b) const;
  const Body* find_body(const std::string& name) const;

  std::vector<std::string> names_;  // body id -> name
  std::vector<std::unique_ptr<Body>> fixed_;
  std::vector<std::unique_ptr<ArmBodies>> arms_;
  std::vector<std::pair<int, int>> allowed_;  // (smaller id, larger id)
};

}  // namespace foonkb::motion
