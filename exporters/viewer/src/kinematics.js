// The arms' forward kinematics from the robot model file (data/robot/dual_ur3e.json), as
// planner/motion/kinematics.cpp computes them: each arm's base pose (position, roll-pitch-yaw as
// Rz Ry Rx), then per joint standard Denavit-Hartenberg, T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i).
import { Euler, Matrix4, Vector3 } from 'three';

export function basePose(base) {
  const [roll, pitch, yaw] = base.rpy || [0, 0, 0];
  const pose = new Matrix4().makeRotationFromEuler(new Euler(roll, pitch, yaw, 'ZYX'));
  pose.setPosition(new Vector3(...base.position));
  return pose;
}

export function dhTransform(theta, d, a, alpha) {
  const c = Math.cos(theta);
  const s = Math.sin(theta);
  const ca = Math.cos(alpha);
  const sa = Math.sin(alpha);
  return new Matrix4().set(
    c, -s * ca, s * sa, a * c,
    s, c * ca, -c * sa, a * s,
    0, sa, ca, d,
    0, 0, 0, 1);
}

// The world poses of an arm's frames 0 (the base) to 6 (the flange) for its six joint values.
export function armFrames(kinematics, base, joints) {
  const frames = [base.clone()];
  for (let i = 0; i < 6; ++i)
    frames.push(frames[i].clone().multiply(
      dhTransform(joints[i], kinematics.d[i], kinematics.a[i], kinematics.alpha[i])));
  return frames;
}
