// The joint values of a trajectory_msgs/JointTrajectory message at any time, as a ROS joint trajectory
// controller reads the message: cubic Hermite between neighbouring points where the points give
// velocities, linear where they do not; held at the first point before it and at the last after it.

// Seconds of a duration in ROS 2 ({sec, nanosec}) or ROS 1 ({secs, nsecs}) form.
export function seconds(duration) {
  if ('sec' in duration) return duration.sec + duration.nanosec * 1e-9;
  return duration.secs + duration.nsecs * 1e-9;
}

export class Trajectory {
  constructor(message) {
    this.jointNames = message.joint_names;
    this.points = message.points.map((point) => ({
      time: seconds(point.time_from_start),
      positions: point.positions,
      velocities: point.velocities && point.velocities.length ? point.velocities : null,
    }));
  }

  duration() {
    return this.points[this.points.length - 1].time;
  }

  timeOfPoint(index) {
    return this.points[Math.min(Math.max(index, 0), this.points.length - 1)].time;
  }

  // The index of the last point at or before t (0 before the first).
  pointBefore(t) {
    let low = 0;
    let high = this.points.length - 1;
    if (t <= this.points[0].time) return 0;
    if (t >= this.points[high].time) return high;
    while (high - low > 1) {
      const middle = (low + high) >> 1;
      if (this.points[middle].time <= t) low = middle;
      else high = middle;
    }
    return low;
  }

  // Joint values at time t, in the order of jointNames.
  positionsAt(t) {
    const last = this.points.length - 1;
    if (t <= this.points[0].time) return this.points[0].positions.slice();
    if (t >= this.points[last].time) return this.points[last].positions.slice();
    const k = this.pointBefore(t);
    const a = this.points[k];
    const b = this.points[k + 1];
    const h = b.time - a.time;
    if (h <= 0) return b.positions.slice();
    const s = (t - a.time) / h;
    if (!a.velocities || !b.velocities) return a.positions.map((p, j) => p + s * (b.positions[j] - p));
    const s2 = s * s;
    const s3 = s2 * s;
    const h00 = 2 * s3 - 3 * s2 + 1;
    const h10 = s3 - 2 * s2 + s;
    const h01 = -2 * s3 + 3 * s2;
    const h11 = s3 - s2;
    return a.positions.map(
      (p, j) => h00 * p + h10 * h * a.velocities[j] + h01 * b.positions[j] + h11 * h * b.velocities[j]);
  }

  // Joint values at time t by joint name.
  jointsAt(t) {
    const values = this.positionsAt(t);
    const joints = {};
    this.jointNames.forEach((name, j) => { joints[name] = values[j]; });
    return joints;
  }
}
