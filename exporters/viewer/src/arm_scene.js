// The trajectory as a 3D animation: the table, the kitchen's regions and objects, the two arms drawn
// from the robot model's link capsules and gripper box on their DH frames, and a time slider. A
// thing an arm grasps (a segment phase's `attach`) rides on its tool until the arm releases it.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { armFrames, basePose } from './kinematics.js';
import { Trajectory, seconds } from './trajectory.js';

const kColours = { ingredient: 0xe69138, container: 0x76a5af, tool: 0x999999, machine: 0x674ea7 };

// A cylinder mesh from `from` to `to` (both Vector3) of `radius`.
function capsuleMesh(from, to, radius, material) {
  const axis = new THREE.Vector3().subVectors(to, from);
  const length = Math.max(axis.length(), 1e-4);
  const mesh = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, length, 20), material);
  mesh.position.copy(from).addScaledVector(axis, 0.5);
  mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), axis.clone().normalize());
  return mesh;
}

// A kitchen object standing with its bottom face's centre at `position`.
function objectMesh(object) {
  const geometry = object.geometry || { shape: 'box', size: [0.05, 0.05, 0.05] };
  const material = new THREE.MeshStandardMaterial({ color: kColours[object.type] || 0xbbbbbb });
  let mesh;
  if (geometry.shape === 'cylinder') {
    mesh = new THREE.Mesh(new THREE.CylinderGeometry(geometry.radius, geometry.radius, geometry.height, 24), material);
    mesh.geometry.rotateX(Math.PI / 2);
    mesh.geometry.translate(0, 0, geometry.height / 2);
  } else {
    const size = geometry.size || [0.05, 0.05, 0.05];
    mesh = new THREE.Mesh(new THREE.BoxGeometry(...size), material);
    mesh.geometry.translate(0, 0, size[2] / 2);
  }
  mesh.name = object.name;
  mesh.matrixAutoUpdate = false;
  const pose = new THREE.Matrix4();
  if (object.position) pose.setPosition(new THREE.Vector3(...object.position));
  return { mesh, initial: pose };
}

class Arm {
  constructor(model, arm, trajectory) {
    this.name = arm.name;
    this.hand = arm.hand;
    this.kinematics = model.arm_model.kinematics;
    this.base = basePose(arm.base);
    this.home = arm.home || [0, 0, 0, 0, 0, 0];
    this.tool = new THREE.Matrix4().makeTranslation(...(model.arm_model.gripper?.tool_center_point || [0, 0, 0]));
    this.jointNames = model.arm_model.joints.map((joint) => arm.joint_prefix + joint.name);
    this.indices = this.jointNames.map((name) => trajectory.jointNames.indexOf(name));
    const material = new THREE.MeshStandardMaterial({ color: arm.name === 'left' ? 0x3d85c6 : 0xcc4125 });
    this.frames = [];
    this.group = new THREE.Group();
    for (let frame = 0; frame <= 6; ++frame) {
      const group = new THREE.Group();
      group.matrixAutoUpdate = false;
      this.frames.push(group);
      this.group.add(group);
    }
    for (const link of model.arm_model.links)
      this.frames[link.frame].add(capsuleMesh(new THREE.Vector3(...link.from), new THREE.Vector3(...link.to), link.radius, material));
    const gripper = model.arm_model.gripper;
    if (gripper) {
      const box = new THREE.Mesh(new THREE.BoxGeometry(...gripper.box_size), new THREE.MeshStandardMaterial({ color: 0x444444 }));
      box.position.set(...gripper.box_center);
      this.frames[6].add(box);
    }
  }

  // This arm's six joint values among all of `positions` (its home where the message lacks a joint).
  joints(positions) {
    return this.indices.map((index, j) => (index >= 0 ? positions[index] : this.home[j]));
  }

  toolPose(positions) {
    return armFrames(this.kinematics, this.base, this.joints(positions))[6].multiply(this.tool);
  }

  pose(positions) {
    armFrames(this.kinematics, this.base, this.joints(positions)).forEach((frame, i) => {
      this.frames[i].matrix.copy(frame);
      this.frames[i].matrixWorldNeedsUpdate = true;
    });
  }
}

export class ArmScene {
  constructor(container, data) {
    this.trajectory = new Trajectory(data.message);
    this.arms = data.robot.arms.map((arm) => new Arm(data.robot, arm, this.trajectory));
    this.time = 0;
    this.playing = false;
    container.classList.add('arm-panel');
    this.view = document.createElement('div');
    this.view.className = 'arm-view';
    const bar = document.createElement('div');
    bar.className = 'arm-bar';
    this.playButton = document.createElement('button');
    this.playButton.textContent = 'Play';
    this.slider = document.createElement('input');
    this.slider.type = 'range';
    this.slider.min = '0';
    this.slider.max = String(this.trajectory.duration());
    this.slider.step = '0.01';
    this.slider.value = '0';
    this.clock = document.createElement('span');
    this.clock.className = 'arm-clock';
    this.stepLabel = document.createElement('span');
    this.stepLabel.className = 'arm-step';
    bar.append(this.playButton, this.slider, this.clock, this.stepLabel);
    container.append(this.view, bar);

    this.segments = data.segments?.segments || [];
    this.objects = new Map();
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xf4f4f4);
    this.buildKitchen(data.kitchen);
    for (const arm of this.arms) this.scene.add(arm.group);
    this.events = this.graspEvents();
    this.startRenderer();

    this.slider.addEventListener('input', () => this.setTime(Number(this.slider.value)));
    this.playButton.addEventListener('click', () => this.togglePlay());
    this.setTime(0);
  }

  buildKitchen(kitchen) {
    const table = new THREE.Mesh(new THREE.BoxGeometry(1.5, 0.8, 0.02), new THREE.MeshStandardMaterial({ color: 0xd9c9a3 }));
    table.position.set(0, 0.4, -0.01);
    this.scene.add(table);
    for (const region of kitchen?.regions || []) {
      if (!region.center || !region.size) continue;
      const mesh = new THREE.Mesh(new THREE.BoxGeometry(...region.size),
                                  new THREE.MeshStandardMaterial({ color: 0xb7b7b7, transparent: true, opacity: 0.5 }));
      mesh.position.set(...region.center);
      this.scene.add(mesh);
    }
    for (const object of kitchen?.objects || []) {
      if (!object.position) continue;
      const built = objectMesh(object);
      this.objects.set(object.name, built);
      this.scene.add(built.mesh);
    }
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x888888, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.5);
    sun.position.set(0.5, -1, 2);
    this.scene.add(sun);
  }

  // Grasps and releases in time order: an arm takes `attach` at its phase's last point and lets its
  // thing go at the last point of a phase with a `release` ("content": it is inside a container now).
  graspEvents() {
    const events = [];
    const timeOf = (point) => this.trajectory.timeOfPoint(point);
    for (const segment of this.segments) {
      const arm = this.arms.find((candidate) => candidate.hand === segment.hand);
      if (!arm) continue;
      for (const phase of segment.phases || []) {
        if (phase.release) events.push({ time: timeOf(phase.last_point), arm, release: phase.release });
        if (phase.attach) events.push({ time: timeOf(phase.last_point), arm, attach: phase.attach });
      }
    }
    return events.sort((a, b) => a.time - b.time);
  }

  // Every object's pose and visibility at time t, replaying the grasps up to t.
  objectStates(t) {
    const states = new Map();
    for (const [name, object] of this.objects) states.set(name, { pose: object.initial.clone(), visible: true });
    const held = new Map();  // arm -> {name, offset: tool -> object}
    for (const event of this.events) {
      if (event.time > t) break;
      const tool = event.arm.toolPose(this.trajectory.positionsAt(event.time));
      const holding = held.get(event.arm);
      if (event.release && holding) {
        const state = states.get(holding.name);
        state.pose = tool.clone().multiply(holding.offset);
        if (event.release === 'content') state.visible = false;
        held.delete(event.arm);
      }
      if (event.attach && states.has(event.attach)) {
        const offset = tool.clone().invert().multiply(states.get(event.attach).pose);
        held.set(event.arm, { name: event.attach, offset });
      }
    }
    const positions = this.trajectory.positionsAt(t);
    for (const [arm, holding] of held) states.get(holding.name).pose = arm.toolPose(positions).multiply(holding.offset);
    return states;
  }

  startRenderer() {
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.01, 20);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(0, -1.3, 1.1);
    try {
      this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    } catch (error) {
      this.renderer = null;
      this.view.textContent = 'This browser gives the page no WebGL, so the 3D view is not drawn; the slider and the joint values still work.';
      return;
    }
    this.view.append(this.renderer.domElement);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.set(0, 0.35, 0.1);
    this.controls.update();
    this.controls.addEventListener('change', () => this.render());
    new ResizeObserver(() => this.resize()).observe(this.view);
    this.resize();
  }

  resize() {
    if (!this.renderer) return;
    const width = Math.max(this.view.clientWidth, 100);
    const height = Math.max(this.view.clientHeight, 100);
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() {
    if (this.renderer) this.renderer.render(this.scene, this.camera);
  }

  setTime(t) {
    this.time = Math.min(Math.max(t, 0), this.trajectory.duration());
    const positions = this.trajectory.positionsAt(this.time);
    for (const arm of this.arms) arm.pose(positions);
    for (const [name, state] of this.objectStates(this.time)) {
      const mesh = this.objects.get(name).mesh;
      mesh.matrix.copy(state.pose);
      mesh.matrixWorldNeedsUpdate = true;
      mesh.visible = state.visible;
    }
    this.slider.value = String(this.time);
    this.clock.textContent = `${this.time.toFixed(2)} s of ${this.trajectory.duration().toFixed(2)} s`;
    const segment = this.segments.find((s) => this.time >= this.trajectory.timeOfPoint(s.first_point) &&
                                              this.time <= this.trajectory.timeOfPoint(s.last_point));
    this.stepLabel.textContent = segment ? segment.name : '';
    this.render();
  }

  togglePlay() {
    this.playing = !this.playing;
    this.playButton.textContent = this.playing ? 'Pause' : 'Play';
    if (!this.playing) return;
    if (this.time >= this.trajectory.duration()) this.setTime(0);
    let last = performance.now();
    const tick = (now) => {
      if (!this.playing) return;
      this.setTime(this.time + (now - last) / 1000);
      last = now;
      if (this.time >= this.trajectory.duration()) this.togglePlay();
      else requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  }

  // The tool centre point of an arm ("left", "right") at time t, in metres in the world frame.
  toolPositionAt(armName, t) {
    const arm = this.arms.find((candidate) => candidate.name === armName);
    const position = new THREE.Vector3().setFromMatrixPosition(arm.toolPose(this.trajectory.positionsAt(t)));
    return [position.x, position.y, position.z];
  }
}

export { seconds };
