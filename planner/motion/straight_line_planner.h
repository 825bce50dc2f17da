// StraightLinePlanner: a Cartesian straight-line move of one arm's TCP (approach, retreat, a cut
// stroke, a pour tilt): the pose is interpolated (position linearly, orientation by slerp) in small
// steps, each step's inverse kinematics is seeded from the previous joints and takes the nearest
// solution, and the move stops at the first step that has no solution, jumps in joint space (a
// branch switch near a singularity) or collides, checked along the joint motion between steps too.
// The result says how much of the line was reached.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "planner/motion/collision_scene.h"

namespace foonkb::motion {

struct StraightLineSettings {
  double position_step = 0.005;        // metres between interpolated poses
  double rotation_step = 0.05;         // radians between interpolated orientations
  double max_joint_jump = 0.25;        // radians any joint may change between two steps
  double collision_resolution = 0.02;  // radians between checked states along a step
};

struct StraightLineResult {
  std::vector<JointVector> path;   // start, then one joint vector per reached step
  double fraction = 0;             // of the line reached, 0..1
  std::optional<Contact> contact;  // set when a collision stopped the move
  std::string failure;             // why it stopped short, in robot terms; empty when complete
  bool complete() const { return failure.empty(); }
};

class StraightLinePlanner {
 public:
  StraightLinePlanner(CollisionScene& scene, int arm, StraightLineSettings settings);
  StraightLineResult plan(const JointVector& start, const Eigen::Isometry3d& goal_tool_pose);

 private:
  CollisionScene& scene_;
  int arm_;
  StraightLineSettings settings_;
};

// Poses between a and b: position linear, orientation slerp; t in [0, 1].
Eigen::Isometry3d interpolate_pose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double t);

// The first contact on the joint-space segment a..b checked every `resolution` radians (b included,
// a not); nullopt when free. Leaves the arm's joints at b or at the colliding state.
std::optional<Contact> segment_collision(CollisionScene& scene, int arm, const JointVector& a, const JointVector& b,
                                         double resolution);

}  // namespace foonkb::motion
