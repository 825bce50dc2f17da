// Where an arm rests between its steps: at home with its hand empty; holding something, at its carry
// point (robot_model.h), the TCP pointing down so that the held thing stays upright as it was
// grasped, turned about the vertical in one of eight yaws, so that a tool or a board held off its
// centre can point where it touches nothing.
#pragma once

#include <vector>

#include "planner/motion/collision_scene.h"

namespace foonkb::motion {

// The joint vectors the arm may rest at, by the rule above: home alone when the hand is empty or the
// arm has no carry point; else every inverse-kinematics solution of the carry poses within the joint
// limits, nearest `from` first (some may collide: the transfer planner skips those).
std::vector<JointVector> rest_joints(const Arm& arm, const JointVector& from, bool holding);

// The first of rest_joints(arm, home) that is collision-free in `scene`, for an arm that starts
// out holding something; home when none is. The scene's arm is left there.
JointVector starting_rest(CollisionScene& scene, int arm, bool holding);

}  // namespace foonkb::motion
