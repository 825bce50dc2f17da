// A plan as a timeline per hand: one lane per hand (and one for the human's steps of a cook
// script), one column per step in plan order. A plan's steps each name their hand; a cook script's
// robot units give their plan steps, its human units one entry in the human's lane.
const kHumanLane = 'human';
const kNoHand = 'no hand';

// "Pour meat tray, frying pan": the motion, the object it acts on, its other arguments.
function stepLabel(step) {
  const things = Object.entries(step)
    .filter(([key]) => !['motion', 'hand', 'scene', 'object'].includes(key))
    .map(([, value]) => String(value));
  if ('object' in step) things.unshift(String(step.object));
  return `${step.motion}${things.length ? ' ' + things.join(', ') : ''}`;
}

// The entries of a plan or cook script in order: {lane, column, label, detail}.
export function timelineEntries(plan) {
  const entries = [];
  const add = (lane, label, detail) => entries.push({ lane, column: entries.length, label, detail });
  for (const step of plan.steps) {
    if (step.by === 'human') add(kHumanLane, step.motion, step.reason || step.foon || '');
    else if (step.by === 'robot') for (const action of step.actions || []) add(action.hand || kNoHand, stepLabel(action), step.foon || '');
    else add(step.hand || kNoHand, stepLabel(step), step.scene ? `scene ${step.scene}` : '');
  }
  return entries;
}

export class Timeline {
  constructor(container, plan) {
    this.entries = timelineEntries(plan);
    const lanes = [...new Set(this.entries.map((entry) => entry.lane))].sort((a, b) => laneOrder(a) - laneOrder(b) || a.localeCompare(b));
    this.lanes = lanes;
    container.classList.add('timeline-panel');
    const heading = document.createElement('p');
    heading.className = 'timeline-heading';
    heading.textContent = `${plan.recipe || plan.goal || 'plan'}: ${this.entries.length} steps in ${lanes.length} lanes`;
    const grid = document.createElement('div');
    grid.className = 'timeline';
    grid.style.gridTemplateColumns = `9em repeat(${this.entries.length}, minmax(7em, max-content))`;
    lanes.forEach((lane, row) => {
      const name = document.createElement('div');
      name.className = 'lane-name';
      name.textContent = lane;
      name.style.gridRow = String(row + 1);
      name.style.gridColumn = '1';
      grid.append(name);
    });
    for (const entry of this.entries) {
      const box = document.createElement('div');
      box.className = `timeline-entry${entry.lane === kHumanLane ? ' human' : ''}`;
      box.dataset.lane = entry.lane;
      box.style.gridRow = String(lanes.indexOf(entry.lane) + 1);
      box.style.gridColumn = String(entry.column + 2);
      box.textContent = `${entry.column + 1}. ${entry.label}`;
      if (entry.detail) box.title = entry.detail;
      grid.append(box);
    }
    container.append(heading, grid);
  }

  // The entries of each lane, in order: {lane: [label, ...]}.
  byLane() {
    const lanes = {};
    for (const lane of this.lanes) lanes[lane] = [];
    for (const entry of this.entries) lanes[entry.lane].push(entry.label);
    return lanes;
  }
}

function laneOrder(lane) {
  if (lane === kHumanLane) return 2;
  if (lane === kNoHand) return 3;
  return lane.toLowerCase().startsWith('left') ? 0 : 1;
}
