// Motion poses: where the TCP goes for each manipulation kind (task::ManipulationKind), derived from
// the objects' poses. The TCP's z axis points down (a top grasp) for every kind except while
// pouring; candidates differ in yaw (and for releasing, in the spot), nearest-to-the-arm first, and
// the step planner takes the first that works.
//
//   Grasp    from above. Narrow objects (footprint within the gripper's 85 mm stroke) are grasped
//            at their centre, wide ones (pan, tray, board) at the rim or edge nearest the arm, then
//            round the rim in 45-degree steps, or at the other edges; the TCP
//            sits 20 mm (at most half the height) below the top. Approach and retreat: straight down
//            and up by the approach distance. The gripper may touch the object; then it is attached.
//   Release  the held object keeps its grasp; its bottom goes 5 mm above the support: the top of a
//            region (at the spots of place_spots.h, each in the quarter turns its footprint is free
//            in there) or of a machine, or the floor of a container (it becomes the container's
//            content). Onto a container or a machine: over its centre first, then over spots towards
//            the arm and to its sides, nearest the arm first, wherever the held thing's footprint stays
//            within the container's walls (or on the machine's top), in four yaws, eight when it is not
//            round. Food is then also let go of tilted by 15 and 30 degrees, the wrist leaning back
//            towards the arm, its lowest point where the upright bottom was. Straight down, release,
//            straight up.
//   Pour     a container held by its rim or an edge (a pan, a tray, a board) is first placed so that,
//            tilted by rim_pour_angle about the horizontal axis through the TCP, the far side down,
//            the bottom of its far rim (opposite the grasp) is over the receiver's centre, 100 mm
//            and then 50 mm above its top; the far rim points away from the arm first, then round
//            both ways in 45-degree steps. Then, and for a container held at its centre, it is
//            brought upright above the receiving one (its bottom 100 mm above the receiver's top,
//            offset towards the arm by its own radius), tilted 90 degrees (either way) about a
//            horizontal axis through the TCP, across or along that offset, as a straight-line
//            rotation of the TCP, and turned back. Then the same over a wide receiver's near half
//            (offset by the receiver's half-width less half the held one's), and both from 50 mm
//            above the receiver's top.
//   Cut      the held tool, upright above the object (its bottom 40 mm above the object's top),
//            strokes straight down until it is 5 mm above the support, and back up; the tool may
//            touch the support.
//   Stir     the held tool, from the same height, goes straight down until its bottom is 10 mm below
//            the container's top, and back up; it may touch the container.
//   Press    the empty gripper, 40 mm before the switch, goes straight in until its TCP is 5 mm into
//            it, and back out; it may touch the object. A machine's switch is on its front (the face
//            towards the robot), 20 mm below its top (at most half its height): the gripper points
//            into that face horizontally, then from above at 45 degrees, so whatever stands on the
//            machine is not in the way; then, and for other things (a lid's knob), top-down 40 mm
//            above the middle of the object's top.
#pragma once

#include <vector>

#include "planner/motion/kitchen_layout.h"

namespace foonkb::motion {

struct MotionPoseSettings {
  double approach_distance = 0.08;  // straight-line approach and retreat, metres
  double place_clearance = 0.005;   // gap under a placed object
  double container_wall = 0.005;    // a container's wall, inside its outer footprint
  double release_spot_spacing = 0.02;  // between the spots tried off a support's centre
  double release_tilt_step = 0.2617993877991494;  // 15 degrees: food let go of tilted, in steps of this
  double max_release_tilt = 0.5235987755982988;   // 30 degrees
  double rim_clearance = 0.01;      // object's bottom above a container's rim at the far end of a line into it
  double gripper_stroke = 0.085;    // widest thing grasped across its middle
  double grasp_depth = 0.02;        // TCP below the object's top
  double pour_height = 0.10;        // poured container's bottom above the receiver's top
  double low_pour_height = 0.05;    // ... for the candidates tried after those
  double pour_angle = 1.5707963267948966;  // 90 degrees
  // A container held by its rim or edge tilts this far: steeper than the angle at which food slides
  // off a board or a pan's floor (about 35 degrees), short of upright.
  double rim_pour_angle = 1.0471975511965976;  // 60 degrees
  double cut_start_height = 0.04;   // tool bottom above the object before a cut or stir stroke
  double stroke_floor = 0.005;      // tool bottom above the support at the end of a cut
  double mix_floor = 0.01;          // tool bottom below the container's top at the end of a stir
  double press_start_height = 0.04; // TCP above the object's top before a press
  double press_depth = 0.005;       // TCP into the object at the end of a press
  double switch_below_top = 0.02;   // a machine's switch on its front face, below its top
};

// A straight-line move to do after the transfer: from `start` (the transfer's goal) to `end`.
struct LineTarget {
  Eigen::Isometry3d start, end;
};

// Top-down TCP orientation with the given yaw (z down, x along the yaw direction).
Eigen::Matrix3d top_down(double yaw);

// 0, 90, 180 and 270 degrees, in radians: the turns a thing is released in.
std::vector<double> quarter_turns();

std::vector<LineTarget> grasp_targets(const KitchenObject& object, const Eigen::Vector3d& arm_base,
                                      const MotionPoseSettings& settings);
// Where a held thing is put down: the bottom centre, and the turns about the vertical (radians, from
// the way it hangs now) it may be released in there; by default every quarter turn.
struct ReleaseSpot {
  Eigen::Vector3d bottom;
  std::vector<double> turns = quarter_turns();
};

// `spots`: candidate spots of the placed object, best first; one target per spot and turn.
std::vector<LineTarget> place_targets(const KitchenObject& held, const std::vector<ReleaseSpot>& spots,
                                      const MotionPoseSettings& settings);
// Releases of `held` onto the container or machine `support` (its bottom at `support_height`), by the
// Release rule above; `arm_base` orders the spots off the centre.
std::vector<LineTarget> support_release_targets(const KitchenObject& held, const KitchenObject& support, double support_height,
                                                const Eigen::Vector3d& arm_base, const MotionPoseSettings& settings);
// start: the poured container upright over the receiver; end: tilted.
std::vector<LineTarget> pour_targets(const KitchenObject& held, const KitchenObject& receiver,
                                     const Eigen::Vector3d& arm_base, const MotionPoseSettings& settings);
// A vertical stroke of the held tool's bottom from `top_height` down to `bottom_height` over `point`.
std::vector<LineTarget> stroke_targets(const KitchenObject& tool, const Eigen::Vector3d& point, double top_height,
                                       double bottom_height);

// Presses of the empty gripper's TCP onto `object` by the Press rule above, each in four turns about
// the pressing direction; `robot_centre` (between the arms' bases) says where a machine's front is.
std::vector<LineTarget> press_targets(const KitchenObject& object, const Eigen::Vector3d& robot_centre,
                                      const MotionPoseSettings& settings);

}  // namespace foonkb::motion
