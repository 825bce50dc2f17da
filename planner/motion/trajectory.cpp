#include "planner/motion/trajectory.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "planner/motion/json_fields.h"
#include "src/model/error.h"

namespace foonkb::motion {

namespace {

// A rest-to-rest trapezoidal (or triangular) profile over a path length with speed and acceleration
// limits along the path.
struct Trapezoid {
  double length, speed, acceleration, accelerate_time, cruise_time, duration;
  Trapezoid(double length, double max_speed, double max_acceleration) : length(length), acceleration(max_acceleration) {
    speed = max_speed;
    if (length < speed * speed / acceleration) speed = std::sqrt(length * acceleration);  // triangular
    accelerate_time = speed / acceleration;
    cruise_time = length / speed - accelerate_time;
    duration = 2 * accelerate_time + cruise_time;
  }
  // Distance and speed along the path at time t.
  std::pair<double, double> at(double t) const {
    if (t <= 0) return {0, 0};
    if (t >= duration) return {length, 0};
    if (t < accelerate_time) return {0.5 * acceleration * t * t, acceleration * t};
    double ramp = 0.5 * acceleration * accelerate_time * accelerate_time;
    if (t < accelerate_time + cruise_time) return {ramp + speed * (t - accelerate_time), speed};
    double left = duration - t;
    return {length - 0.5 * acceleration * left * left, acceleration * left};
  }
  // Time at which the distance s is reached.
  double time_of(double s) const {
    double ramp = 0.5 * acceleration * accelerate_time * accelerate_time;
    if (s <= ramp) return std::sqrt(2 * s / acceleration);
    if (s <= length - ramp) return accelerate_time + (s - ramp) / speed;
    return duration - std::sqrt(std::max(0.0, 2 * (length - s) / acceleration));
  }
};

// A point of one arm's profile, its time from the profile's start.
struct Sample {
  double time = 0;
  JointVector positions, velocities;
};

// The largest |velocity change| / time between neighbouring samples, as a share of the joint's limit.
double acceleration_ratio(const std::vector<Sample>& samples, const ArmModel& model) {
  double worst = 0;
  for (std::size_t k = 1; k < samples.size(); ++k)
    for (int j = 0; j < kArmJoints; ++j)
      worst = std::max(worst, std::abs(samples[k].velocities[j] - samples[k - 1].velocities[j]) /
                                  (samples[k].time - samples[k - 1].time) / model.max_acceleration[j]);
  return worst;
}

class Builder {
 public:
  Builder(const RobotModel& robot, const std::vector<JointVector>& initial, const TrajectorySettings& settings)
      : robot_(robot), joints_(initial), settings_(settings) {
    for (const ArmModel& arm : robot.arms)
      for (const std::string& joint : arm.joint_names) trajectory_.joint_names.push_back(arm.joint_prefix + joint);
  }

  void add_point(int arm, const JointVector& positions, const JointVector& velocities, double time) {
    joints_[arm] = positions;
    TrajectoryPoint point;
    point.time = time;
    for (std::size_t a = 0; a < joints_.size(); ++a)
      for (int j = 0; j < kArmJoints; ++j) {
        point.positions.push_back(joints_[a][j]);
        point.velocities.push_back(static_cast<int>(a) == arm ? velocities[j] : 0.0);
      }
    trajectory_.points.push_back(std::move(point));
  }

  // One synchronised trapezoid through all of `path`, sampled as sample() says, slowed down (the
  // whole profile time-scaled) until the velocity change between any two neighbouring points is
  // within each joint's acceleration limit: a straight line turns at its waypoints, and a point next
  // to a waypoint sees that turn as a step in velocity.
  void profile(int arm, const std::vector<JointVector>& path) {
    const ArmModel& model = robot_.arms[arm];
    std::vector<double> along{0};
    double speed = INFINITY, acceleration = INFINITY;
    for (std::size_t i = 1; i < path.size(); ++i) {
      Eigen::Matrix<double, kArmJoints, 1> step = path[i] - path[i - 1];
      double length = step.norm();
      along.push_back(along.back() + length);
      if (length <= 0) continue;
      for (int j = 0; j < kArmJoints; ++j) {
        double share = std::abs(step[j]) / length;
        if (share <= 0) continue;
        speed = std::min(speed, model.max_velocity[j] / share);
        acceleration = std::min(acceleration, model.max_acceleration[j] / share);
      }
    }
    if (along.back() <= 0) return;
    // Through a waypoint the direction turns; at path speed v the joints' velocity changes by v * turn
    // within the corner's share of the path, (h_before + h_after) / 2 long. Half of each joint's
    // acceleration limit goes to these turns (speed capped), half to speeding up along the path.
    if (path.size() > 2) {
      acceleration /= 2;
      for (std::size_t i = 1; i + 1 < path.size(); ++i) {
        double before = along[i] - along[i - 1], after = along[i + 1] - along[i];
        if (before <= 0 || after <= 0) continue;
        JointVector turn = (path[i + 1] - path[i]) / after - (path[i] - path[i - 1]) / before;
        for (int j = 0; j < kArmJoints; ++j)
          if (std::abs(turn[j]) > 1e-12)
            speed = std::min(speed, std::sqrt(model.max_acceleration[j] / 2 * (before + after) / 2 / std::abs(turn[j])));
      }
    }
    Trapezoid trapezoid(along.back(), speed, acceleration);
    // Slowing by a factor k divides speeds by k and accelerations by k squared, and stretches time by k.
    auto slowed = [&](double k) { return Trapezoid(along.back(), trapezoid.speed / k, trapezoid.acceleration / (k * k)); };
    if (trapezoid.duration < settings_.min_point_spacing) trapezoid = slowed(settings_.min_point_spacing / trapezoid.duration * (1 + 1e-9));
    std::vector<Sample> samples = sample(trapezoid, along, path);
    for (int round = 0; round < 40; ++round) {
      const double ratio = acceleration_ratio(samples, model);
      if (ratio <= 1) break;
      trapezoid = slowed(std::sqrt(ratio) * 1.01);
      samples = sample(trapezoid, along, path);
    }
    const double start = trajectory_.points.empty() ? 0 : trajectory_.points.back().time;
    for (std::size_t k = 1; k < samples.size(); ++k) add_point(arm, samples[k].positions, samples[k].velocities, start + samples[k].time);
  }

  // The profile's points: its start (at rest), every waypoint and every sample period, then its
  // end; a point closer than the minimum spacing to the one before it (or to the end) is left out.
  std::vector<Sample> sample(const Trapezoid& trapezoid, const std::vector<double>& along,
                             const std::vector<JointVector>& path) const {
    std::vector<double> candidates;
    for (std::size_t i = 1; i + 1 < along.size(); ++i) candidates.push_back(trapezoid.time_of(along[i]));
    for (double t = settings_.sample_period; t < trapezoid.duration; t += settings_.sample_period) candidates.push_back(t);
    std::sort(candidates.begin(), candidates.end());
    std::vector<double> times{0};
    for (double t : candidates)
      if (t - times.back() >= settings_.min_point_spacing && trapezoid.duration - t >= settings_.min_point_spacing) times.push_back(t);
    times.push_back(trapezoid.duration);
    std::vector<Sample> samples{{0, path.front(), JointVector::Zero()}};
    std::size_t segment = 0;
    for (std::size_t k = 1; k < times.size(); ++k) {
      auto [s, rate] = trapezoid.at(times[k]);
      const bool last = k + 1 == times.size();
      if (last) s = along.back();
      while (segment + 2 < along.size() && s > along[segment + 1]) ++segment;
      double length = along[segment + 1] - along[segment];
      JointVector direction = length > 0 ? JointVector((path[segment + 1] - path[segment]) / length) : JointVector::Zero();
      JointVector positions = last ? path.back() : JointVector(path[segment] + direction * (s - along[segment]));
      samples.push_back({times[k], positions, last ? JointVector::Zero() : JointVector(direction * rate)});
    }
    return samples;
  }

  void step(const StepMotion& motion) {
    if (trajectory_.points.empty()) add_point(motion.arm, joints_[motion.arm], JointVector::Zero(), 0);
    TrajectorySegment segment;
    segment.name = "step " + std::to_string(motion.step + 1) + ": " + motion.name;
    segment.motion = motion.motion;
    segment.object = motion.object;
    segment.hand = motion.hand;
    segment.step = motion.step + 1;
    segment.arm = motion.arm;
    segment.first_point = trajectory_.points.size() - 1;
    for (const MotionPhase& phase : motion.phases) {
      TrajectoryPhase record;
      record.name = phase.name;
      record.first_point = trajectory_.points.size() - 1;
      if (phase.straight_line) {
        profile(motion.arm, phase.path);
      } else {
        for (std::size_t i = 1; i < phase.path.size(); ++i) profile(motion.arm, {phase.path[i - 1], phase.path[i]});
      }
      record.last_point = trajectory_.points.size() - 1;
      record.allowed_contacts = phase.allowed_contacts;
      record.attach = phase.attach_after;
      if (phase.release_after) record.release = release_kind_;
      segment.phases.push_back(record);
    }
    segment.last_point = trajectory_.points.size() - 1;
    trajectory_.segments.push_back(segment);
  }

  std::string release_kind_;
  JointTrajectory trajectory_;

 private:
  const RobotModel& robot_;
  std::vector<JointVector> joints_;
  const TrajectorySettings& settings_;
};

}  // namespace

JointTrajectory build_trajectory(const RobotModel& robot, const std::vector<JointVector>& initial,
                                 const std::vector<StepMotion>& steps, const TrajectorySettings& settings) {
  Builder builder(robot, initial, settings);
  for (const StepMotion& motion : steps) {
    builder.release_kind_ = motion.released_into_container ? "content" : "fixed";
    builder.step(motion);
  }
  return builder.trajectory_;
}

namespace {

// The names of a time's two fields: builtin_interfaces (ROS 2) or the genpy built-ins (ROS 1).
std::pair<const char*, const char*> time_fields(RosVersion ros) {
  return ros == RosVersion::Ros2 ? std::pair{"sec", "nanosec"} : std::pair{"secs", "nsecs"};
}

// Whole seconds and nanoseconds, the nanoseconds rounded.
nlohmann::json ros_time(double seconds, RosVersion ros) {
  auto nanoseconds = static_cast<int64_t>(std::llround(seconds * 1e9));
  const auto [sec, nanosec] = time_fields(ros);
  return {{sec, nanoseconds / 1'000'000'000}, {nanosec, nanoseconds % 1'000'000'000}};
}

double seconds_of(const JsonField& duration) {
  const auto [sec_key, nanosec_key] = time_fields(duration.has("secs") ? RosVersion::Ros1 : RosVersion::Ros2);
  const double sec = duration.at(sec_key).number(), nanosec = duration.at(nanosec_key).number();
  if (sec < 0 || sec != std::floor(sec)) duration.at(sec_key).fail("expected whole seconds from 0");
  if (nanosec < 0 || nanosec >= 1e9 || nanosec != std::floor(nanosec))
    duration.at(nanosec_key).fail("expected nanoseconds, 0 to 999999999");
  return sec + nanosec * 1e-9;
}

}  // namespace

nlohmann::json trajectory_to_json(const JointTrajectory& trajectory, const std::string& joint_prefix, RosVersion ros) {
  std::vector<std::size_t> columns;
  for (std::size_t j = 0; j < trajectory.joint_names.size(); ++j)
    if (trajectory.joint_names[j].rfind(joint_prefix, 0) == 0) columns.push_back(j);
  if (columns.empty()) throw Error(ErrorKind::NotFound, "no joint of the trajectory is named " + joint_prefix + "...");
  nlohmann::json names = nlohmann::json::array(), points = nlohmann::json::array();
  for (std::size_t j : columns) names.push_back(trajectory.joint_names[j]);
  for (const TrajectoryPoint& point : trajectory.points) {
    nlohmann::json positions = nlohmann::json::array(), velocities = nlohmann::json::array();
    for (std::size_t j : columns) {
      positions.push_back(point.positions[j]);
      velocities.push_back(point.velocities[j]);
    }
    points.push_back({{"positions", positions},
                      {"velocities", velocities},
                      {"accelerations", nlohmann::json::array()},
                      {"effort", nlohmann::json::array()},
                      {"time_from_start", ros_time(point.time, ros)}});
  }
  return {{"header", {{"stamp", ros_time(0, ros)}, {"frame_id", "world"}}},
          {"joint_names", names},
          {"points", points}};
}

nlohmann::json trajectory_segments_to_json(const JointTrajectory& trajectory) {
  nlohmann::json segments = nlohmann::json::array();
  for (const TrajectorySegment& segment : trajectory.segments) {
    nlohmann::json phases = nlohmann::json::array();
    for (const TrajectoryPhase& phase : segment.phases) {
      nlohmann::json allowed = nlohmann::json::array();
      for (const auto& [a, b] : phase.allowed_contacts) allowed.push_back({a, b});
      phases.push_back({{"name", phase.name},
                        {"first_point", phase.first_point},
                        {"last_point", phase.last_point},
                        {"allowed_contacts", allowed},
                        {"attach", phase.attach},
                        {"release", phase.release}});
    }
    segments.push_back({{"name", segment.name},
                        {"step", segment.step},
                        {"motion", segment.motion},
                        {"object", segment.object},
                        {"hand", segment.hand},
                        {"first_point", segment.first_point},
                        {"last_point", segment.last_point},
                        {"start_time", trajectory.points[segment.first_point].time},
                        {"end_time", trajectory.points[segment.last_point].time},
                        {"phases", phases}});
  }
  return {{"segments", segments}};
}

JointTrajectory trajectory_from_json(const nlohmann::json& message, const std::string& file) {
  JsonField root{message, file, ""};
  JointTrajectory trajectory;
  JsonField names = root.at("joint_names");
  for (std::size_t i = 0; i < names.size(); ++i) trajectory.joint_names.push_back(names.at(i).text());
  JsonField points = root.at("points");
  for (std::size_t i = 0; i < points.size(); ++i) {
    JsonField entry = points.at(i);
    TrajectoryPoint point;
    point.time = seconds_of(entry.at("time_from_start"));
    for (const char* key : {"positions", "velocities"}) {
      JsonField values = entry.at(key);
      if (values.size() != trajectory.joint_names.size()) values.fail("expected one value per joint name");
      auto& target = std::string(key) == "positions" ? point.positions : point.velocities;
      for (std::size_t j = 0; j < values.size(); ++j) target.push_back(values.at(j).number());
    }
    trajectory.points.push_back(std::move(point));
  }
  return trajectory;
}

void read_trajectory_segments(const nlohmann::json& document, const std::string& file, JointTrajectory& trajectory) {
  JsonField root{document, file, ""};
  auto index = [&](const JsonField& field) {
    double value = field.number();
    if (value < 0 || value >= static_cast<double>(trajectory.points.size()) || value != std::floor(value))
      field.fail("expected a point index");
    return static_cast<std::size_t>(value);
  };
  JsonField segments = root.at("segments");
  for (std::size_t i = 0; i < segments.size(); ++i) {
    JsonField entry = segments.at(i);
    TrajectorySegment segment;
    segment.name = entry.at("name").text();
    segment.motion = entry.at("motion").text();
    segment.object = entry.at("object").text();
    segment.hand = entry.at("hand").text();
    segment.step = static_cast<int>(entry.at("step").number());
    segment.first_point = index(entry.at("first_point"));
    segment.last_point = index(entry.at("last_point"));
    JsonField phases = entry.at("phases");
    for (std::size_t p = 0; p < phases.size(); ++p) {
      JsonField phase_entry = phases.at(p);
      TrajectoryPhase phase;
      phase.name = phase_entry.at("name").text();
      phase.first_point = index(phase_entry.at("first_point"));
      phase.last_point = index(phase_entry.at("last_point"));
      JsonField allowed = phase_entry.at("allowed_contacts");
      for (std::size_t k = 0; k < allowed.size(); ++k)
        phase.allowed_contacts.push_back({allowed.at(k).at(std::size_t{0}).text(), allowed.at(k).at(1).text()});
      phase.attach = phase_entry.at("attach").text();
      phase.release = phase_entry.at("release").text();
      segment.phases.push_back(phase);
    }
    trajectory.segments.push_back(segment);
  }
}

std::filesystem::path trajectory_segments_path(const std::filesystem::path& trajectory_file) {
  std::filesystem::path path = trajectory_file;
  return path.replace_extension(".segments.json");
}

std::filesystem::path trajectory_arm_path(const std::filesystem::path& trajectory_file, const std::string& arm) {
  std::filesystem::path path = trajectory_file;
  return path.replace_extension("." + arm + ".json");
}

std::string trajectory_to_csv(const JointTrajectory& trajectory) {
  std::string text = "segment,phase,time_from_start";
  for (const std::string& name : trajectory.joint_names) text += "," + name;
  for (const std::string& name : trajectory.joint_names) text += "," + name + "_velocity";
  text += "\n";
  // Label each point with the segment and phase that end at it (point 0: the first segment's start).
  std::vector<std::pair<std::string, std::string>> labels(trajectory.points.size(), {"start", "start"});
  for (const TrajectorySegment& segment : trajectory.segments)
    for (const TrajectoryPhase& phase : segment.phases)
      for (std::size_t i = phase.first_point + 1; i <= phase.last_point; ++i) labels[i] = {segment.name, phase.name};
  char number[40];
  for (std::size_t i = 0; i < trajectory.points.size(); ++i) {
    const TrajectoryPoint& point = trajectory.points[i];
    text += "\"" + labels[i].first + "\"," + labels[i].second;
    std::snprintf(number, sizeof number, ",%.6f", point.time);
    text += number;
    for (double value : point.positions) {
      std::snprintf(number, sizeof number, ",%.9f", value);
      text += number;
    }
    for (double value : point.velocities) {
      std::snprintf(number, sizeof number, ",%.9f", value);
      text += number;
    }
    text += "\n";
  }
  return text;
}

}  // namespace foonkb::motion
