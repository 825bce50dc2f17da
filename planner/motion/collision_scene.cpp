#include "planner/motion/collision_scene.h"

#include <algorithm>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include "src/model/error.h"

namespace foonkb::motion {

Shape Shape::box(const Eigen::Vector3d& size) {
  Shape shape;
  shape.kind = Kind::Box;
  shape.size = size;
  return shape;
}

Shape Shape::cylinder(double radius, double height) {
  Shape shape;
  shape.kind = Kind::Cylinder;
  shape.radius = radius;
  shape.length = height;
  return shape;
}

namespace {

std::shared_ptr<fcl::CollisionGeometryd> geometry(const Shape& shape) {
  switch (shape.kind) {
    case Shape::Kind::Box: return std::make_shared<fcl::Boxd>(shape.size.x(), shape.size.y(), shape.size.z());
    case Shape::Kind::Cylinder: return std::make_shared<fcl::Cylinderd>(shape.radius, shape.length);
    case Shape::Kind::Capsule: return std::make_shared<fcl::Capsuled>(shape.radius, shape.length);
  }
  return nullptr;
}

// The pose of a capsule along from..to: origin at the midpoint, z along the segment.
Eigen::Isometry3d segment_pose(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = (from + to) / 2;
  Eigen::Vector3d axis = to - from;
  if (axis.norm() > 1e-12)
    pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis.normalized()).toRotationMatrix();
  return pose;
}

}  // namespace

struct CollisionScene::Body {
  int id = 0;
  int chain = -1;  // position in an arm's chain (links, gripper, held object); -1 for fixed bodies
  int arm = -1;
  int frame = 0;  // DH frame the body rides on (6 for gripper and held object)
  Eigen::Isometry3d local = Eigen::Isometry3d::Identity();  // frame -> body (TCP -> object when held)
  Shape shape;
  std::unique_ptr<fcl::CollisionObjectd> object;

  Body(int id, const Shape& shape) : id(id), shape(shape), object(std::make_unique<fcl::CollisionObjectd>(geometry(shape))) {}
  void set_pose(const Eigen::Isometry3d& pose) {
    object->setTransform(pose);
    object->computeAABB();
  }
  Eigen::Isometry3d pose() const { return object->getTransform(); }
};

struct CollisionScene::ArmBodies {
  Arm arm;
  JointVector joints;
  std::vector<std::unique_ptr<Body>> chain;  // links, gripper, then the held object if any
  std::array<Eigen::Isometry3d, kArmJoints + 1> frames;
  bool holding = false;
  explicit ArmBodies(const ArmModel& model) : arm(model), joints(model.home) {}
};

CollisionScene::CollisionScene(const RobotModel& robot) {
  for (std::size_t a = 0; a < robot.arms.size(); ++a) {
    const ArmModel& model = robot.arms[a];
    auto bodies = std::make_unique<ArmBodies>(model);
    for (const LinkCapsule& link : model.links) {
      Shape capsule;
      capsule.kind = Shape::Kind::Capsule;
      capsule.radius = link.radius;
      capsule.length = (link.to - link.from).norm();
      auto body = std::make_unique<Body>(body_id(model.joint_prefix + link.name), capsule);
      body->frame = link.frame;
      body->local = segment_pose(link.from, link.to);
      bodies->chain.push_back(std::move(body));
    }
    auto gripper = std::make_unique<Body>(body_id(model.joint_prefix + "gripper"), Shape::box(model.gripper.box_size));
    gripper->frame = kArmJoints;
    gripper->local.translation() = model.gripper.box_center;
    bodies->chain.push_back(std::move(gripper));
    for (std::size_t i = 0; i < bodies->chain.size(); ++i) {
      bodies->chain[i]->chain = static_cast<int>(i);
      bodies->chain[i]->arm = static_cast<int>(a);
    }
    place_arm(*bodies);
    arms_.push_back(std::move(bodies));
  }
}

CollisionScene::~CollisionScene() = default;

const Arm& CollisionScene::arm(int index) const { return arms_.at(index)->arm; }

int CollisionScene::body_id(const std::string& name) {
  auto found = std::find(names_.begin(), names_.end(), name);
  if (found != names_.end()) return static_cast<int>(found - names_.begin());
  names_.push_back(name);
  return static_cast<int>(names_.size() - 1);
}

void CollisionScene::add_fixed(const std::string& name, const Shape& shape, const Eigen::Isometry3d& pose) {
  if (has_fixed(name)) throw Error(ErrorKind::BadInput, "the scene already has a body named \"" + name + "\"");
  auto body = std::make_unique<Body>(body_id(name), shape);
  body->set_pose(pose);
  fixed_.push_back(std::move(body));
}

void CollisionScene::remove_fixed(const std::string& name) {
  std::erase_if(fixed_, [&](const auto& body) { return names_[body->id] == name; });
}

bool CollisionScene::has_fixed(const std::string& name) const {
  return std::any_of(fixed_.begin(), fixed_.end(), [&](const auto& body) { return names_[body->id] == name; });
}

void CollisionScene::place_arm(ArmBodies& bodies) {
  bodies.arm.frames(bodies.joints, bodies.frames);
  const Eigen::Isometry3d tool = bodies.frames[kArmJoints] * bodies.arm.model().gripper.tool_center_point;
  for (std::size_t i = 0; i < bodies.chain.size(); ++i) {
    Body& body = *bodies.chain[i];
    bool held_object = bodies.holding && i + 1 == bodies.chain.size();
    body.set_pose((held_object ? tool : bodies.frames[body.frame]) * body.local);
  }
}

void CollisionScene::set_joints(int arm, const JointVector& joints) {
  ArmBodies& bodies = *arms_.at(arm);
  bodies.joints = joints;
  place_arm(bodies);
}

const JointVector& CollisionScene::joints(int arm) const { return arms_.at(arm)->joints; }

void CollisionScene::attach(int arm, const std::string& name, const Shape& shape, const Eigen::Isometry3d& tool_to_object) {
  ArmBodies& bodies = *arms_.at(arm);
  if (bodies.holding)
    throw Error(ErrorKind::BadInput, bodies.arm.model().hand + " already holds " + names_[bodies.chain.back()->id]);
  remove_fixed(name);
  auto body = std::make_unique<Body>(body_id(name), shape);
  body->frame = kArmJoints;
  body->local = tool_to_object;
  body->arm = arm;
  body->chain = static_cast<int>(bodies.chain.size());
  bodies.chain.push_back(std::move(body));
  bodies.holding = true;
  place_arm(bodies);
}

std::optional<std::string> CollisionScene::detach_to_fixed(int arm) {
  ArmBodies& bodies = *arms_.at(arm);
  if (!bodies.holding) return std::nullopt;
  std::unique_ptr<Body> body = std::move(bodies.chain.back());
  bodies.chain.pop_back();
  bodies.holding = false;
  body->arm = -1;
  body->chain = -1;
  std::string name = names_[body->id];
  fixed_.push_back(std::move(body));
  return name;
}

std::optional<std::string> CollisionScene::held(int arm) const {
  const ArmBodies& bodies = *arms_.at(arm);
  if (!bodies.holding) return std::nullopt;
  return names_[bodies.chain.back()->id];
}

void CollisionScene::allow_contact(const std::string& first, const std::string& second) {
  int a = body_id(first), b = body_id(second);
  allowed_.emplace_back(std::min(a, b), std::max(a, b));
}

void CollisionScene::clear_allowed_contacts() { allowed_.clear(); }

bool CollisionScene::reportable(const Body& a, const Body& b) const {
  if (a.arm >= 0 && a.arm == b.arm && std::abs(a.chain - b.chain) <= 1) return false;
  std::pair<int, int> key(std::min(a.id, b.id), std::max(a.id, b.id));
  return std::find(allowed_.begin(), allowed_.end(), key) == allowed_.end();
}

namespace {

bool touch(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  if (!a.getAABB().overlap(b.getAABB())) return false;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fcl::collide(&a, &b, request, result) > 0;
}

}  // namespace

std::optional<Contact> CollisionScene::collision(int arm, const JointVector& joints) {
  set_joints(arm, joints);
  const ArmBodies& moving = *arms_[arm];
  auto contact = [&](const Body& a, const Body& b) -> std::optional<Contact> {
    if (!touch(*a.object, *b.object) || !reportable(a, b)) return std::nullopt;
    return Contact{names_[a.id], names_[b.id]};
  };
  for (const auto& body : moving.chain) {
    for (const auto& fixed : fixed_)
      if (auto found = contact(*body, *fixed)) return found;
    for (std::size_t other = 0; other < arms_.size(); ++other) {
      if (static_cast<int>(other) == arm) continue;
      for (const auto& theirs : arms_[other]->chain)
        if (auto found = contact(*body, *theirs)) return found;
    }
  }
  for (std::size_t i = 0; i < moving.chain.size(); ++i)
    for (std::size_t j = i + 2; j < moving.chain.size(); ++j)
      if (auto found = contact(*moving.chain[i], *moving.chain[j])) return found;
  return std::nullopt;
}

std::vector<Contact> CollisionScene::all_contacts() const {
  std::vector<const Body*> bodies;
  for (const auto& arm : arms_)
    for (const auto& body : arm->chain) bodies.push_back(body.get());
  std::size_t arm_bodies = bodies.size();
  for (const auto& fixed : fixed_) bodies.push_back(fixed.get());
  std::vector<Contact> result;
  for (std::size_t i = 0; i < arm_bodies; ++i)
    for (std::size_t j = i + 1; j < bodies.size(); ++j)
      if (reportable(*bodies[i], *bodies[j]) && touch(*bodies[i]->object, *bodies[j]->object))
        result.push_back({names_[bodies[i]->id], names_[bodies[j]->id]});
  return result;
}

const CollisionScene::Body* CollisionScene::find_body(const std::string& name) const {
  for (const auto& arm : arms_)
    for (const auto& body : arm->chain)
      if (names_[body->id] == name) return body.get();
  for (const auto& body : fixed_)
    if (names_[body->id] == name) return body.get();
  return nullptr;
}

bool CollisionScene::bodies_touch(const std::string& first, const std::string& second) const {
  const Body* a = find_body(first);
  const Body* b = find_body(second);
  if (!a || !b) throw Error(ErrorKind::NotFound, "no body named \"" + std::string(a ? second : first) + "\" in the scene");
  return touch(*a->object, *b->object);
}

}  // namespace foonkb::motion
