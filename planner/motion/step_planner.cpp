#include "planner/motion/step_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "planner/motion/place_spots.h"
#include "planner/motion/rest_pose.h"
#include "src/model/error.h"

namespace foonkb::motion {

double StepMotion::path_length() const {
  double length = 0;
  for (const MotionPhase& phase : phases)
    for (std::size_t i = 1; i < phase.path.size(); ++i) length += (phase.path[i] - phase.path[i - 1]).norm();
  return length;
}

namespace {

// What the attempt plans: candidate line targets and what happens between the line in and the line out.
struct ManipulationGoal {
  std::vector<LineTarget> targets;
  std::string target_description;  // "the grasp pose of knife", for "no IK solution for ..."
  std::string in_name, out_name;
  AllowedContacts allowed;
  std::string attach;            // object grasped after the line in
  bool release = false;          // the held object is let go after the line in
  bool release_into_container = false;  // ... and becomes a container's content, no body of its own
};

struct Candidate {
  int target = 0;
  StraightLineResult in, out;
};

std::string required(const task::PlanStep& step, const std::string& name, int index) {
  const std::string* value = step.argument(name);
  if (!value || value->empty())
    throw Error(ErrorKind::BadInput, step.motion + " step has no \"" + name + "\"", Location{"", step.line, name, index});
  return *value;
}

// Where a thing stands relative to the acting arm, so a "no IK solution" names how far out it is.
std::string where(const KitchenObject& object, const Eigen::Vector3d& base) {
  const Eigen::Vector3d bottom = object.bottom();
  char text[96];
  std::snprintf(text, sizeof text, " at [%.3f, %.3f], %.2f m from the arm's base", bottom.x(), bottom.y(),
                (bottom - base).head<2>().norm());
  return text;
}

// Into or out of a container, the line's far end keeps the object's bottom `clearance` above the
// rim: a container deeper than the approach distance would otherwise hold it there.
void clear_rim(std::vector<LineTarget>& targets, double bottom_z, const KitchenObject& container,
               const MotionPoseSettings& poses) {
  const double lift = container.top() + poses.rim_clearance - (bottom_z + poses.approach_distance);
  if (lift <= 0) return;
  for (LineTarget& target : targets) target.start.translation().z() += lift;
}

void set_allowed(CollisionScene& scene, const AllowedContacts& allowed) {
  scene.clear_allowed_contacts();
  for (const auto& [a, b] : allowed) scene.allow_contact(a, b);
}

class StepAttempt {
 public:
  StepAttempt(const RobotModel& robot, const StepPlannerSettings& settings, KitchenLayout& kitchen,
              std::vector<JointVector>& joints, int arm)
      : robot_(robot), settings_(settings), kitchen_(kitchen), joints_(joints), arm_(arm), scene_(robot) {
    kitchen.fill_scene(scene_, robot);
    for (int a = 0; a < scene_.arm_count(); ++a) scene_.set_joints(a, joints[a]);
  }

  CollisionScene& scene() { return scene_; }
  const Eigen::Vector3d base() const { return robot_.arms[arm_].base.translation(); }

  // Plans the manipulation into `motion`; returns false with motion.failure set.
  bool run(const ManipulationGoal& manipulation, StepMotion& motion) {
    const Arm& arm = scene_.arm(arm_);
    const JointVector start = joints_[arm_];
    std::vector<Candidate> viable;
    std::vector<JointVector> goals;
    bool any_inverse = false;
    std::optional<Contact> goal_contact;
    std::optional<StraightLineResult> best_line;
    for (std::size_t t = 0; t < manipulation.targets.size() && static_cast<int>(viable.size()) < settings_.max_goal_configurations; ++t) {
      const LineTarget& target = manipulation.targets[t];
      for (const JointVector& goal : arm.inverse(target.start, start)) {
        any_inverse = true;
        if (auto contact = scene_.collision(arm_, goal)) {
          if (!goal_contact) goal_contact = contact;
          continue;
        }
        Candidate candidate{static_cast<int>(t), {}, {}};
        set_allowed(scene_, manipulation.allowed);
        StraightLinePlanner line(scene_, arm_, settings_.line);
        candidate.in = line.plan(goal, target.end);
        if (candidate.in.complete()) {
          apply_event(manipulation, candidate.in.path.back());
          candidate.out = line.plan(candidate.in.path.back(), target.start);
          undo_event(manipulation);
        }
        scene_.clear_allowed_contacts();
        const StraightLineResult& failed = candidate.in.complete() ? candidate.out : candidate.in;
        if (!failed.complete()) {
          if (!best_line || failed.fraction > best_line->fraction) best_line = failed;
          continue;
        }
        viable.push_back(candidate);
        goals.push_back(goal);
        if (static_cast<int>(viable.size()) >= settings_.max_goal_configurations) break;
      }
    }
    scene_.set_joints(arm_, start);
    if (viable.empty()) {
      if (!any_inverse) {
        motion.failure = "no IK solution for " + manipulation.target_description + " (" + arm.model().hand + ")";
      } else if (best_line) {
        motion.failure = best_line->failure;
        motion.contact = best_line->contact;
      } else {
        motion.failure = "goal in collision: " + goal_contact->describe() + " touch at every IK solution of " +
                         manipulation.target_description;
        motion.contact = goal_contact;
      }
      return false;
    }

    TransferPlanner transfer(scene_, arm_, settings_.transfer);
    TransferResult reached = transfer.plan(start, goals);
    if (reached.status != TransferStatus::Solved) {
      motion.failure = reached.failure;
      motion.contact = reached.contact;
      return false;
    }
    const Candidate& chosen = viable[reached.goal];
    motion.phases.push_back({"transfer", false, reached.path, {}, "", false});
    MotionPhase in{manipulation.in_name, true, chosen.in.path, manipulation.allowed, manipulation.attach, manipulation.release};
    motion.phases.push_back(in);
    apply_event(manipulation, chosen.in.path.back());
    commit_event(manipulation, chosen.in.path.back());
    motion.phases.push_back({manipulation.out_name, true, chosen.out.path, manipulation.allowed, "", false});
    joints_[arm_] = chosen.out.path.back();
    scene_.set_joints(arm_, joints_[arm_]);

    if (settings_.return_home) {
      const bool holding = scene_.held(arm_).has_value();
      const std::vector<JointVector> rests = rest_joints(arm, joints_[arm_], holding);
      TransferResult rest = transfer.plan(joints_[arm_], rests);
      if (rest.status != TransferStatus::Solved) {
        const bool carrying = holding && robot_.arms[arm_].carry_point;
        motion.failure = (carrying ? "return to the carry pose: " : "return to home: ") + rest.failure;
        motion.contact = rest.contact;
        return false;
      }
      motion.phases.push_back({"return", false, rest.path, {}, "", false});
      joints_[arm_] = rest.path.back();
    }
    return true;
  }

 private:
  // The scene side of a grasp or release, at the arm's joints `at`.
  void apply_event(const ManipulationGoal& manipulation, const JointVector& at) {
    scene_.set_joints(arm_, at);
    if (!manipulation.attach.empty()) {
      const KitchenObject& object = kitchen_.solid(manipulation.attach);
      Eigen::Isometry3d tool = scene_.arm(arm_).tool_pose(at);
      scene_.attach(arm_, object.name, object.shape, tool.inverse(Eigen::Isometry) * object.pose);
    }
    if (manipulation.release) {
      std::optional<std::string> name = scene_.detach_to_fixed(arm_);
      if (name && manipulation.release_into_container) scene_.remove_fixed(*name);
    }
  }

  void undo_event(const ManipulationGoal& manipulation) {
    if (!manipulation.attach.empty()) {
      scene_.detach_to_fixed(arm_);
      scene_.remove_fixed(manipulation.attach);
      const KitchenObject& object = kitchen_.solid(manipulation.attach);
      scene_.add_fixed(object.name, object.shape, object.pose);
    }
    if (manipulation.release) {
      const KitchenObject* held = held_object();
      scene_.remove_fixed(held->name);
      scene_.attach(arm_, held->name, held->shape, held->tool_to_object);
    }
  }

  // The kitchen side: the object now hangs from the TCP, or stands where it was let go.
  void commit_event(const ManipulationGoal& manipulation, const JointVector& at) {
    Eigen::Isometry3d tool = scene_.arm(arm_).tool_pose(at);
    if (!manipulation.attach.empty()) {
      KitchenObject* object = kitchen_.find(manipulation.attach);
      object->tool_to_object = tool.inverse(Eigen::Isometry) * object->pose;
      object->place = robot_.arms[arm_].hand;
    }
    if (manipulation.release) {
      KitchenObject* held = const_cast<KitchenObject*>(held_object());
      kitchen_.move(held->name, tool * held->tool_to_object);
      held->place = released_to_;
    }
  }

 public:
  const KitchenObject* held_object() const {
    for (const KitchenObject& object : kitchen_.objects)
      if (object.place == robot_.arms[arm_].hand) return &object;
    return nullptr;
  }
  std::string released_to_;

 private:
  const RobotModel& robot_;
  const StepPlannerSettings& settings_;
  KitchenLayout& kitchen_;
  std::vector<JointVector>& joints_;
  int arm_;
  CollisionScene scene_;
};

}  // namespace

StepPlanner::StepPlanner(const RobotModel& robot, StepPlannerSettings settings) : robot_(robot), settings_(settings) {}

StepMotion StepPlanner::plan(const task::Motion& library_motion, const task::PlanStep& step, int index,
                             KitchenLayout& kitchen, std::vector<JointVector>& joints, const KitchenLayout& initial) {
  auto began = std::chrono::steady_clock::now();
  const task::Manipulation& roles = library_motion.manipulation;
  // The plan step names a role's thing by the variable's name without '?'.
  auto field = [&](int variable) { return library_motion.variables[variable].name.substr(1); };
  auto role = [&](int variable) { return required(step, field(variable), index); };
  StepMotion motion;
  motion.step = index;
  motion.motion = step.motion;
  motion.hand = role(roles.hand);
  motion.object = role(roles.object);
  motion.arm = robot_.arm_for_hand(motion.hand);
  motion.name = step.motion + " " + motion.object + " (" + motion.hand + ")";

  KitchenLayout before = kitchen;
  StepAttempt attempt(robot_, settings_, kitchen, joints, motion.arm);
  const std::string gripper = robot_.arms[motion.arm].joint_prefix + "gripper";
  const MotionPoseSettings& poses = settings_.poses;
  ManipulationGoal manipulation;
  std::string lower_name = step.motion;  // "the cut pose of knife ..." in failure texts
  std::transform(lower_name.begin(), lower_name.end(), lower_name.begin(), ::tolower);

  auto held = [&]() -> const KitchenObject& {
    const KitchenObject* object = attempt.held_object();
    if (!object)
      throw Error(ErrorKind::BadInput, motion.hand + " holds nothing to " + step.motion + " with",
                  Location{"", step.line, field(roles.hand), index});
    return *object;
  };

  switch (roles.kind) {
    case task::ManipulationKind::Grasp: {
      const KitchenObject& object = kitchen.solid(motion.object);
      manipulation.targets = grasp_targets(object, attempt.base(), poses);
      manipulation.target_description = "the grasp pose of " + object.name + where(object, attempt.base());
      manipulation.in_name = "approach";
      manipulation.out_name = "retreat";
      manipulation.allowed = {{gripper, object.name}};
      // Lifted out of a container it rests in, it slides along the container's walls and floor, and
      // the fingers reach in past the rim (a container is a solid body here).
      const KitchenObject* container = kitchen.find(object.place);
      if (container && container->kind == task::EntityKind::Container) {
        manipulation.allowed.push_back({object.name, container->name});
        manipulation.allowed.push_back({gripper, container->name});
        clear_rim(manipulation.targets, object.bottom().z(), *container, poses);
      }
      manipulation.attach = object.name;
      break;
    }
    case task::ManipulationKind::Release: {
      const KitchenObject& object = held();
      std::string location = role(roles.location);
      if (const KitchenRegion* region = kitchen.find_region(location)) {
        if (!region->has_geometry)
          throw Error(ErrorKind::BadInput, "region \"" + location + "\" has no geometry (center, size)", Location{kitchen.file, 0, "/regions"});
        PlaceSpotSettings spot_settings;
        spot_settings.spacing = settings_.place_spot_spacing;
        const std::vector<ReleaseSpot> spots = place_spots(kitchen, initial, *region, object, robot_, motion.arm, spot_settings, poses);
        if (spots.empty()) {
          motion.failure = "no free spot within reach for " + object.name + " on " + region->name + " (" + motion.hand + ")";
          motion.planning_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
          return motion;
        }
        manipulation.targets = place_targets(object, spots, poses);
        manipulation.target_description = "the place pose of " + object.name + " on " + location;
      } else {
        const KitchenObject& support = kitchen.solid(location);
        const double floor = kitchen.support_height(location);
        manipulation.targets = support_release_targets(object, support, floor, attempt.base(), poses);
        manipulation.release_into_container = support.kind == task::EntityKind::Container;
        if (manipulation.release_into_container) {
          manipulation.allowed.push_back({object.name, support.name});
          manipulation.allowed.push_back({gripper, support.name});
          clear_rim(manipulation.targets, floor, support, poses);
        }
        manipulation.target_description = "the place pose of " + object.name + " on " + location + where(support, attempt.base());
      }
      manipulation.in_name = "approach";
      manipulation.out_name = "retreat";
      manipulation.allowed.push_back({gripper, object.name});
      manipulation.release = true;
      attempt.released_to_ = location;
      break;
    }
    case task::ManipulationKind::Pour: {
      const KitchenObject& object = held();
      const KitchenObject& receiver = kitchen.solid(role(roles.location));
      manipulation.targets = pour_targets(object, receiver, attempt.base(), poses);
      manipulation.target_description = "the pour pose of " + object.name + " over " + receiver.name + where(receiver, attempt.base());
      manipulation.in_name = "tilt";
      manipulation.out_name = "untilt";
      break;
    }
    case task::ManipulationKind::Cut:
    case task::ManipulationKind::Stir: {
      const KitchenObject& tool = held();
      const KitchenObject& target = kitchen.solid(motion.object);
      double top = target.top() + poses.cut_start_height, bottom;
      if (roles.kind == task::ManipulationKind::Cut) {
        const KitchenObject& support = kitchen.solid(role(roles.location));
        bottom = support.top() + poses.stroke_floor;
        manipulation.allowed = {{tool.name, support.name}};
      } else {
        bottom = target.top() - poses.mix_floor;
        manipulation.allowed = {{tool.name, target.name}};
      }
      manipulation.targets = stroke_targets(tool, target.pose.translation(), top, bottom);
      manipulation.target_description = "the " + lower_name + " pose of " + tool.name + " over " + target.name + where(target, attempt.base());
      manipulation.in_name = "stroke down";
      manipulation.out_name = "stroke up";
      break;
    }
    case task::ManipulationKind::Press: {
      if (const KitchenObject* object = attempt.held_object())
        throw Error(ErrorKind::BadInput, motion.hand + " holds " + object->name + ": a press needs the empty gripper",
                    Location{"", step.line, field(roles.hand), index});
      const KitchenObject& target = kitchen.solid(motion.object);
      Eigen::Vector3d robot_centre = Eigen::Vector3d::Zero();
      for (const ArmModel& arm : robot_.arms) robot_centre += arm.base.translation() / static_cast<double>(robot_.arms.size());
      manipulation.targets = press_targets(target, robot_centre, poses);
      manipulation.target_description = "the " + lower_name + " pose over " + target.name + where(target, attempt.base());
      manipulation.in_name = "press";
      manipulation.out_name = "release";
      manipulation.allowed = {{gripper, target.name}};
      break;
    }
  }

  std::vector<JointVector> joints_before = joints;
  // The contents a motion moves, as its effects declare them ("contents_of": "?object", "set":
  // {"place": "?to"}): the poured container's, or the scooped or spread-from one's, which the hand
  // need not hold.
  std::vector<std::pair<std::string, std::string>> content_moves;  // from, to
  for (const task::Effect& effect : library_motion.effects)
    if (effect.on_contents && effect.attribute == "place" && effect.value.variable >= 0)
      content_moves.emplace_back(role(effect.variable), role(effect.value.variable));
  motion.solved = attempt.run(manipulation, motion);
  if (!motion.solved) {
    kitchen = before;
    joints = joints_before;
  } else if (!content_moves.empty()) {
    for (const auto& [from, to] : content_moves) {
      std::vector<std::string> contents;
      for (const KitchenObject& object : kitchen.objects)
        if (object.place == from) contents.push_back(object.name);
      for (const std::string& name : contents) kitchen.put_inside(name, to);
    }
  } else if (manipulation.release_into_container) {
    kitchen.put_inside(motion.object, attempt.released_to_);
    motion.released_into_container = true;
  }
  motion.planning_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return motion;
}

}  // namespace foonkb::motion
