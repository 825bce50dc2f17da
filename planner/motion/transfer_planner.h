// TransferPlanner: a collision-free joint-space path for one arm from its current joints to any of
// several goal joint vectors (all inverse-kinematics solutions of a goal pose): the straight
// joint-space motion to the nearest goal it can reach freely, else OMPL's RRT-Connect, then
// simplified (vertex reduction and shortcutting). The other arms and everything
// attached stay as the scene has them. Deterministic: the sampler and the simplifier are seeded from
// the settings, the nearest-neighbour structure is linear (no hidden randomness), planning is
// single-threaded, and the iteration budget normally ends a failing search before the time limit.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "planner/motion/collision_scene.h"

namespace foonkb::motion {

struct TransferSettings {
  double time_limit_seconds = 2.0;
  unsigned max_iterations = 20000;    // RRT-Connect iterations before giving up
  double collision_resolution = 0.02; // radians: no joint moves more than this between checked states
  double range = 0.0;                 // RRT-Connect extension step in radians; 0 = OMPL's default
  std::uint32_t seed = 1;
  bool check_collisions = true;       // false: every state is valid (the benchmark's planning floor)
  bool direct_first = true;           // try the straight joint-space motion to each goal before RRT-Connect
};

enum class TransferStatus { Solved, StartInCollision, GoalInCollision, NoPath };

struct TransferResult {
  TransferStatus status = TransferStatus::NoPath;
  std::vector<JointVector> path;    // start .. reached goal, simplified; empty unless solved
  int goal = -1;                    // index of the goal reached
  std::optional<Contact> contact;   // the bodies touching at the start, or at the first goal
  double seconds = 0;               // planning and simplification time
  std::string failure;              // in robot terms, empty when solved
};

class TransferPlanner {
 public:
  TransferPlanner(CollisionScene& scene, int arm, TransferSettings settings);
  TransferResult plan(const JointVector& start, const std::vector<JointVector>& goals);

 private:
  CollisionScene& scene_;
  int arm_;
  TransferSettings settings_;
};

}  // namespace foonkb::motion
