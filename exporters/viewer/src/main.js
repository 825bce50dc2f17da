// The page foonkb view writes: the data it shows is the JSON in <script id="foonkb-data">
// (exporters/viewer_page.h); each part present gets a tab. window.foonkbViewer answers questions
// about what is drawn, for scripts and tests (docs/viewer.md).
import { ArmScene } from './arm_scene.js';
import { GraphView } from './graph_view.js';
import { Timeline } from './timeline.js';

function panel(tabs, panels, name, build) {
  const button = document.createElement('button');
  button.textContent = name;
  button.className = 'tab';
  const section = document.createElement('section');
  section.className = 'panel';
  section.hidden = true;
  tabs.append(button);
  panels.append(section);
  let built = null;
  const show = () => {
    for (const other of panels.children) other.hidden = other !== section;
    for (const other of tabs.children) other.classList.toggle('active', other === button);
    if (!built) built = build(section);
    return built;
  };
  button.addEventListener('click', show);
  return show;
}

function start() {
  const data = JSON.parse(document.getElementById('foonkb-data').textContent);
  const header = document.createElement('header');
  const title = document.createElement('h1');
  title.textContent = data.title;
  const tabs = document.createElement('nav');
  header.append(title, tabs);
  const panels = document.createElement('main');
  document.body.append(header, panels);

  const parts = {};
  const shows = [];
  if (data.graph) shows.push(panel(tabs, panels, data.graph.neighbourhoods ? 'Universe' : 'FOON graph', (section) => (parts.graph = new GraphView(section, data.graph))));
  if (data.plan) shows.push(panel(tabs, panels, 'Plan timeline', (section) => (parts.timeline = new Timeline(section, data.plan))));
  if (data.trajectory) shows.push(panel(tabs, panels, 'Arms in 3D', (section) => (parts.arms = new ArmScene(section, data.trajectory))));
  // Every part is built at once, the first one shown: the API answers about all of them.
  for (const show of shows.slice().reverse()) show();

  const need = (part, name) => {
    if (!parts[part]) throw new Error(`this page has no ${name}`);
    return parts[part];
  };
  window.foonkbViewer = {
    title: data.title,
    parts: () => Object.keys(parts),
    nodeCount: () => need('graph', 'graph').nodeCount(),
    objectNodeCount: () => need('graph', 'graph').objectNodeCount(),
    motionNodeCount: () => need('graph', 'graph').motionNodeCount(),
    edgeCount: () => need('graph', 'graph').edgeCount(),
    universeNodeCount: () => need('graph', 'graph').model.nodes.size,
    findNodes: (text) => need('graph', 'graph').findNodes(text),
    search: (text) => need('graph', 'graph').search(text),
    showNeighbourhood: (id, depth) => need('graph', 'graph').showNeighbourhood(id, depth),
    timeline: () => need('timeline', 'plan').byLane(),
    duration: () => need('arms', 'trajectory').trajectory.duration(),
    jointNames: () => need('arms', 'trajectory').trajectory.jointNames.slice(),
    jointsAt: (t) => need('arms', 'trajectory').trajectory.jointsAt(t),
    toolPositionAt: (arm, t) => need('arms', 'trajectory').toolPositionAt(arm, t),
    setTime: (t) => need('arms', 'trajectory').setTime(t),
    time: () => need('arms', 'trajectory').time,
    webgl: () => Boolean(need('arms', 'trajectory').renderer),
  };
}

start();
