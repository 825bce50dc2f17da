#include "planner/motion/motion_poses.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace foonkb::motion {

namespace {

constexpr double kPi = 3.14159265358979323846;
// A TCP nearer the held object's axis than this holds it at its centre.
constexpr double kCentredGrasp = 0.005;

Eigen::Isometry3d pose(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& position) {
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  result.linear() = rotation;
  result.translation() = position;
  return result;
}

Eigen::Isometry3d raised(Eigen::Isometry3d pose, double height) {
  pose.translation().z() += height;
  return pose;
}

double yaw_of(const Eigen::Matrix3d& rotation) { return std::atan2(rotation(1, 0), rotation(0, 0)); }

// The held object's pose rotated about the world z axis through its centre by `yaw`, and moved so
// its bottom centre is at `bottom`; returns the TCP pose that achieves it.
Eigen::Isometry3d tool_for_object(const KitchenObject& held, double yaw, const Eigen::Vector3d& bottom) {
  Eigen::Isometry3d object = held.pose;
  object.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * held.pose.linear();
  object.translation() = bottom + Eigen::Vector3d(0, 0, held.shape.height() / 2);
  return object * held.tool_to_object.inverse(Eigen::Isometry);
}

// The point of the rim (or edge) opposite the grasp, at the bottom, in the held object's frame: the
// lowest point of a container held by its rim and tilted to pour; none for one held at its centre.
std::optional<Eigen::Vector3d> far_rim(const KitchenObject& held) {
  // The TCP in the object's frame; off the object's axis it holds the rim or an edge.
  const Eigen::Vector3d grasp = held.tool_to_object.inverse(Eigen::Isometry).translation();
  const Eigen::Vector2d off_axis = grasp.head<2>();
  if (off_axis.norm() < kCentredGrasp) return std::nullopt;
  const Eigen::Vector2d across = -off_axis.normalized();
  double reach;  // from the axis along `across` to the side of the footprint
  if (held.shape.kind == Shape::Kind::Box) {
    reach = std::numeric_limits<double>::infinity();
    for (int axis = 0; axis < 2; ++axis)
      if (std::abs(across[axis]) > 1e-9) reach = std::min(reach, held.shape.size[axis] / 2 / std::abs(across[axis]));
  } else {
    reach = held.shape.radius;
  }
  return Eigen::Vector3d(across.x() * reach, across.y() * reach, -held.shape.height() / 2);
}

// Whether `held`, turned by `yaw` about the vertical (as tool_for_object turns it) with its bottom
// centre over `centre`, lies with its whole footprint within `inner` half extents (a box support) or
// `inner` radius (x; a round one) of the support's axis.
bool footprint_within(const KitchenObject& held, double yaw, const Eigen::Vector2d& centre, const KitchenObject& support,
                      const Eigen::Vector2d& inner) {
  const Eigen::Matrix2d support_axes = support.pose.linear().topLeftCorner<2, 2>();
  const Eigen::Vector2d support_centre = support.pose.translation().head<2>();
  // A point of the held footprint, in the support's frame, with the room it needs around it.
  const auto inside = [&](const Eigen::Vector2d& point, double margin) {
    const Eigen::Vector2d local = support_axes.transpose() * (point - support_centre);
    if (support.shape.kind == Shape::Kind::Box)
      return std::abs(local.x()) + margin <= inner.x() + 1e-9 && std::abs(local.y()) + margin <= inner.y() + 1e-9;
    return local.norm() + margin <= inner.x() + 1e-9;
  };
  if (held.shape.kind != Shape::Kind::Box) return inside(centre, held.shape.radius);
  const Eigen::Matrix2d axes =
      (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * held.pose.linear()).topLeftCorner<2, 2>();
  for (double x : {-1.0, 1.0})
    for (double y : {-1.0, 1.0})
      if (!inside(centre + axes * Eigen::Vector2d(x * held.shape.size.x() / 2, y * held.shape.size.y() / 2), 0)) return false;
  return true;
}

}  // namespace

Eigen::Matrix3d top_down(double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX())).toRotationMatrix();
}

std::vector<LineTarget> grasp_targets(const KitchenObject& object, const Eigen::Vector3d& arm_base,
                                      const MotionPoseSettings& settings) {
  const Eigen::Vector3d centre = object.pose.translation();
  const double object_yaw = yaw_of(object.pose.linear());
  const double height = object.top() - std::min(settings.grasp_depth, object.shape.height() / 2);
  std::vector<std::pair<Eigen::Vector3d, double>> grasps;  // TCP position, yaw of the closing axis (TCP x)
  Eigen::Vector2d towards_arm = (arm_base - centre).head<2>();
  towards_arm = towards_arm.norm() > 1e-9 ? towards_arm.normalized() : Eigen::Vector2d(0, -1);
  if (object.shape.kind == Shape::Kind::Cylinder) {
    if (2 * object.shape.radius <= settings.gripper_stroke) {
      for (int k = 0; k < 8; ++k) grasps.push_back({{centre.x(), centre.y(), height}, k * kPi / 4});
    } else {
      // Rim grasp: fingers close across the wall, the closing axis radial; nearest the arm first,
      // then round the rim both ways (near the arm's own base, its far side is the one it reaches).
      for (int turn : {0, 1, -1, 2, -2, 3, -3, 4}) {
        const Eigen::Vector2d outward = Eigen::Rotation2Dd(turn * kPi / 4) * towards_arm;
        const Eigen::Vector2d rim = centre.head<2>() + outward * (object.shape.radius - 0.01);
        const double radial = std::atan2(outward.y(), outward.x());
        for (double yaw : {radial, radial + kPi}) grasps.push_back({{rim.x(), rim.y(), height}, yaw});
      }
    }
  } else {
    // Box: close across the shorter side at the centre when it fits, else on the edge nearest the arm.
    Eigen::Vector2d half = object.shape.size.head<2>() / 2;
    Eigen::Matrix2d axes = object.pose.linear().topLeftCorner<2, 2>();
    int narrow = half.x() <= half.y() ? 0 : 1;
    double across = object_yaw + (narrow == 0 ? 0 : kPi / 2);
    if (2 * half[narrow] <= settings.gripper_stroke) {
      for (double yaw : {across, across + kPi}) grasps.push_back({{centre.x(), centre.y(), height}, yaw});
    } else {
      // Grip an edge: the four edge midpoints, nearest the arm first.
      std::vector<std::pair<double, std::pair<Eigen::Vector2d, double>>> edges;
      for (int axis = 0; axis < 2; ++axis)
        for (double sign : {1.0, -1.0}) {
          Eigen::Vector2d outward = sign * axes.col(axis);
          Eigen::Vector2d point = centre.head<2>() + outward * (half[axis] - 0.01);
          edges.push_back({-outward.dot(towards_arm), {point, std::atan2(outward.y(), outward.x())}});
        }
      std::stable_sort(edges.begin(), edges.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      for (std::size_t e = 0; e < edges.size(); ++e)
        for (double flip : {0.0, kPi})
          grasps.push_back({{edges[e].second.first.x(), edges[e].second.first.y(), height}, edges[e].second.second + flip});
    }
  }
  std::vector<LineTarget> targets;
  for (const auto& [position, yaw] : grasps) {
    Eigen::Isometry3d grasp = pose(top_down(yaw), position);
    targets.push_back({raised(grasp, settings.approach_distance), grasp});
  }
  return targets;
}

std::vector<double> quarter_turns() { return {0, kPi / 2, kPi, 3 * kPi / 2}; }

std::vector<LineTarget> place_targets(const KitchenObject& held, const std::vector<ReleaseSpot>& spots,
                                      const MotionPoseSettings& settings) {
  std::vector<LineTarget> targets;
  for (const ReleaseSpot& spot : spots)
    for (double turn : spot.turns) {
      Eigen::Isometry3d release = tool_for_object(held, turn, spot.bottom + Eigen::Vector3d(0, 0, settings.place_clearance));
      targets.push_back({raised(release, settings.approach_distance), release});
    }
  return targets;
}

std::vector<LineTarget> support_release_targets(const KitchenObject& held, const KitchenObject& support, double support_height,
                                                const Eigen::Vector3d& arm_base, const MotionPoseSettings& settings) {
  const int yaw_count = held.shape.kind == Shape::Kind::Cylinder ? 4 : 8;
  const auto yaw = [&](int k) { return k * 2 * kPi / yaw_count; };
  // The room inside a container's walls; a machine's whole top.
  const double wall = support.kind == task::EntityKind::Container ? settings.container_wall : 0;
  const Eigen::Vector2d inner = support.shape.kind == Shape::Kind::Box
                                    ? Eigen::Vector2d(support.shape.size.x() / 2 - wall, support.shape.size.y() / 2 - wall)
                                    : Eigen::Vector2d(support.shape.radius - wall, support.shape.radius - wall);
  const Eigen::Vector2d centre = support.pose.translation().head<2>();
  Eigen::Vector2d towards_arm = (arm_base.head<2>() - centre);
  towards_arm = towards_arm.norm() > 1e-9 ? towards_arm.normalized() : Eigen::Vector2d(0, -1);

  struct Release {
    Eigen::Vector2d centre;
    double yaw;
  };
  // The centre in every yaw, as the support's content sits there whether or not it fits inside.
  std::vector<Release> releases;
  for (int k = 0; k < yaw_count; ++k) releases.push_back({centre, yaw(k)});
  std::vector<Release> off_centre;
  for (int step = 1; step * settings.release_spot_spacing <= inner.maxCoeff() + 1e-9; ++step)
    for (double side : {0.0, kPi / 4, -kPi / 4, kPi / 2, -kPi / 2}) {
      const Eigen::Vector2d spot = centre + Eigen::Rotation2Dd(side) * towards_arm * (step * settings.release_spot_spacing);
      for (int k = 0; k < yaw_count; ++k)
        if (footprint_within(held, yaw(k), spot, support, inner)) off_centre.push_back({spot, yaw(k)});
    }
  std::stable_sort(off_centre.begin(), off_centre.end(), [&](const Release& a, const Release& b) {
    return (a.centre - arm_base.head<2>()).norm() < (b.centre - arm_base.head<2>()).norm();
  });
  releases.insert(releases.end(), off_centre.begin(), off_centre.end());

  std::vector<LineTarget> targets;
  for (const Release& spot : releases) {
    const Eigen::Vector3d bottom(spot.centre.x(), spot.centre.y(), support_height + settings.place_clearance);
    const Eigen::Isometry3d release = tool_for_object(held, spot.yaw, bottom);
    targets.push_back({raised(release, settings.approach_distance), release});
  }
  // Food need not stand as it was held: let go of it tilted, the wrist leaning back towards the arm
  // (which reaches further that way), its lowest point where the upright one's bottom was.
  if (held.kind != task::EntityKind::Ingredient) return targets;
  const double reach = held.shape.kind == Shape::Kind::Box ? held.shape.size.head<2>().norm() / 2 : held.shape.radius;
  for (int step = 1; step * settings.release_tilt_step <= settings.max_release_tilt + 1e-9; ++step) {
    const double tilt = step * settings.release_tilt_step;
    for (const Release& spot : releases) {
      Eigen::Vector2d to_arm = arm_base.head<2>() - spot.centre;
      to_arm = to_arm.norm() > 1e-9 ? to_arm.normalized() : Eigen::Vector2d(0, -1);
      const Eigen::Vector3d axis = Eigen::Vector3d::UnitZ().cross(Eigen::Vector3d(to_arm.x(), to_arm.y(), 0));
      Eigen::Isometry3d object = held.pose;
      object.linear() = Eigen::AngleAxisd(tilt, axis).toRotationMatrix() *
                        Eigen::AngleAxisd(spot.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * held.pose.linear();
      const double lowest = held.shape.height() / 2 * std::cos(tilt) + reach * std::sin(tilt);
      object.translation() = Eigen::Vector3d(spot.centre.x(), spot.centre.y(), support_height + settings.place_clearance + lowest);
      const Eigen::Isometry3d release = object * held.tool_to_object.inverse(Eigen::Isometry);
      targets.push_back({raised(release, settings.approach_distance), release});
    }
  }
  return targets;
}

std::vector<LineTarget> pour_targets(const KitchenObject& held, const KitchenObject& receiver,
                                     const Eigen::Vector3d& arm_base, const MotionPoseSettings& settings) {
  Eigen::Vector3d over = receiver.pose.translation();
  Eigen::Vector2d towards_arm = (arm_base - over).head<2>();
  towards_arm = towards_arm.norm() > 1e-9 ? towards_arm.normalized() : Eigen::Vector2d(0, -1);
  std::vector<LineTarget> targets;
  // Held by its rim or an edge: turned about the horizontal axis through the TCP, the far side
  // down, until the far rim's bottom is over the receiver's centre (pour_height, then
  // low_pour_height above its top), so the contents slide off over that rim. The far rim points
  // away from the arm first, then round both ways.
  if (const std::optional<Eigen::Vector3d> rim = far_rim(held)) {
    const Eigen::Isometry3d to_tool = held.tool_to_object.inverse(Eigen::Isometry);
    const Eigen::Vector3d rim_direction = held.pose.linear() * Eigen::Vector3d(rim->x(), rim->y(), 0);
    const double rim_yaw = std::atan2(rim_direction.y(), rim_direction.x());
    const double away = std::atan2(-towards_arm.y(), -towards_arm.x());
    for (double height : {settings.pour_height, settings.low_pour_height})
      for (int turn : {0, 1, -1, 2, -2, 3, -3, 4}) {
        const double yaw = away + turn * kPi / 4;
        const Eigen::Vector3d direction(std::cos(yaw), std::sin(yaw), 0);
        Eigen::Isometry3d object = held.pose;
        object.linear() = Eigen::AngleAxisd(yaw - rim_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * held.pose.linear();
        object.translation() = Eigen::Vector3d::Zero();
        Eigen::Isometry3d upright = object * to_tool;  // the TCP, for now at the origin
        const Eigen::Matrix3d tilt = Eigen::AngleAxisd(settings.rim_pour_angle, Eigen::Vector3d::UnitZ().cross(direction)).toRotationMatrix();
        const Eigen::Vector3d tcp_to_rim = tilt * (object * *rim - upright.translation());
        const Eigen::Vector3d tcp = Eigen::Vector3d(over.x(), over.y(), receiver.top() + height) - tcp_to_rim;
        upright.translation() = tcp;
        Eigen::Isometry3d tilted = upright;
        tilted.linear() = tilt * upright.linear();
        targets.push_back({upright, tilted});
      }
  }
  const auto half_width = [](const KitchenObject& object) {
    return object.shape.kind == Shape::Kind::Cylinder ? object.shape.radius : object.shape.size.head<2>().minCoeff() / 2;
  };
  const double radius = held.shape.kind == Shape::Kind::Cylinder ? held.shape.radius : held.shape.size.head<2>().maxCoeff() / 2;
  // Farther out, the arm stretches: a wide receiver is also poured into over its near half, and
  // from lower down.
  struct Placement {
    double offset, height;
  };
  std::vector<Placement> placements{{radius, settings.pour_height}};
  const double near_half = half_width(receiver) - radius / 2;
  if (near_half > radius + 1e-9) placements.push_back({near_half, settings.pour_height});
  placements.push_back({radius, settings.low_pour_height});
  if (near_half > radius + 1e-9) placements.push_back({near_half, settings.low_pour_height});
  for (const Placement& placement : placements)
    for (double side : {0.0, 0.6, -0.6}) {
      Eigen::Vector2d direction = Eigen::Rotation2Dd(side) * towards_arm;
      Eigen::Vector3d bottom(over.x() + direction.x() * placement.offset, over.y() + direction.y() * placement.offset,
                             receiver.top() + placement.height);
      // Tilt about a horizontal axis through the TCP (so the gripper stays high), across the offset or
      // along it, either way round.
      const Eigen::Vector3d across(-direction.y(), direction.x(), 0), along(direction.x(), direction.y(), 0);
      for (int k = 0; k < 4; ++k) {
        Eigen::Isometry3d upright = tool_for_object(held, k * kPi / 2, bottom);
        for (const Eigen::Vector3d& axis : {across, along})
          for (double sign : {1.0, -1.0}) {
            Eigen::Isometry3d tilted = upright;
            tilted.linear() = Eigen::AngleAxisd(sign * settings.pour_angle, axis).toRotationMatrix() * upright.linear();
            targets.push_back({upright, tilted});
          }
      }
    }
  return targets;
}

std::vector<LineTarget> stroke_targets(const KitchenObject& tool, const Eigen::Vector3d& point, double top_height,
                                       double bottom_height) {
  std::vector<LineTarget> targets;
  for (int k = 0; k < 4; ++k) {
    targets.push_back({tool_for_object(tool, k * kPi / 2, {point.x(), point.y(), top_height}),
                       tool_for_object(tool, k * kPi / 2, {point.x(), point.y(), bottom_height})});
  }
  return targets;
}

std::vector<LineTarget> press_targets(const KitchenObject& object, const Eigen::Vector3d& robot_centre,
                                      const MotionPoseSettings& settings) {
  const Eigen::Vector3d centre = object.pose.translation();
  std::vector<LineTarget> targets;
  if (object.kind == task::EntityKind::Machine) {
    Eigen::Vector2d towards_robot = (robot_centre - centre).head<2>();
    towards_robot = towards_robot.norm() > 1e-9 ? towards_robot.normalized() : Eigen::Vector2d(0, -1);
    // The front: a cylinder's wall on the robot's side; of a box, its side faces towards the robot,
    // the most squarely facing first (at a corner of the robot's table, two faces do). Each with the
    // distance from the axis to it.
    std::vector<std::pair<Eigen::Vector2d, double>> fronts;
    if (object.shape.kind == Shape::Kind::Box) {
      const Eigen::Matrix2d axes = object.pose.linear().topLeftCorner<2, 2>();
      for (int axis = 0; axis < 2; ++axis)
        for (double sign : {1.0, -1.0}) {
          const Eigen::Vector2d normal = sign * axes.col(axis).normalized();
          if (normal.dot(towards_robot) > 1e-9) fronts.push_back({normal, object.shape.size[axis] / 2});
        }
      std::stable_sort(fronts.begin(), fronts.end(),
                       [&](const auto& a, const auto& b) { return a.first.dot(towards_robot) > b.first.dot(towards_robot); });
    } else {
      fronts.push_back({towards_robot, object.shape.radius});
    }
    const double below_top = std::min(settings.switch_below_top, object.shape.height() / 2);
    for (const auto& [front, depth] : fronts) {
      const Eigen::Vector3d outward(front.x(), front.y(), 0);
      const Eigen::Vector3d face(centre.x() + outward.x() * depth, centre.y() + outward.y() * depth, object.top() - below_top);
      // Straight in, then from above at 45 degrees, which keeps the wrist clear of what lies before the machine.
      for (double down : {0.0, kPi / 4}) {
        const Eigen::Vector3d in = -std::cos(down) * outward - std::sin(down) * Eigen::Vector3d::UnitZ();
        const Eigen::Vector3d up = -std::sin(down) * outward + std::cos(down) * Eigen::Vector3d::UnitZ();
        for (int k = 0; k < 4; ++k) {
          // TCP z into the face; x turned about it from `up`.
          Eigen::Matrix3d rotation;
          rotation.col(2) = in;
          rotation.col(0) = Eigen::AngleAxisd(k * kPi / 2, in) * up;
          rotation.col(1) = rotation.col(2).cross(rotation.col(0));
          targets.push_back({pose(rotation, face - in * settings.press_start_height), pose(rotation, face + in * settings.press_depth)});
        }
      }
    }
  }
  for (int k = 0; k < 4; ++k) {
    const Eigen::Matrix3d rotation = top_down(k * kPi / 2);
    targets.push_back({pose(rotation, {centre.x(), centre.y(), object.top() + settings.press_start_height}),
                       pose(rotation, {centre.x(), centre.y(), object.top() - settings.press_depth})});
  }
  return targets;
}

}  // namespace foonkb::motion
