// The FOON graph: object nodes as ellipses labelled with their states (a goal with a double border),
// functional units as square motion nodes, edges input -> motion -> output (bold where the object
// is in motion), laid out in layers by dagre. A recipe or task tree is drawn whole; the universe is
// searched, and only the neighbourhood of the chosen node is drawn.
import cytoscape from 'cytoscape';
import dagre from 'cytoscape-dagre';

cytoscape.use(dagre);

const kLineHeight = 13;
const kCharWidth = 6.2;
const kMostDrawn = 400;  // a neighbourhood past this is cut (hubs such as "hand empty")
const kMostResults = 100;

function objectText(object) {
  return [object.label, ...object.states].join('\n');
}

function nodeSize(text) {
  const lines = text.split('\n');
  const longest = Math.max(...lines.map((line) => line.length));
  return { w: Math.max(40, longest * kCharWidth + 18), h: Math.max(26, lines.length * kLineHeight + 12) };
}

// Every node of the graph as cytoscape data, and who touches whom (for neighbourhoods).
function graphModel(graph) {
  const nodes = new Map();
  const neighbours = new Map();
  const edges = [];
  graph.objects.forEach((object, i) => {
    const text = objectText(object);
    nodes.set(`o${i}`, { id: `o${i}`, kind: 'object', label: text, search: text.toLowerCase(), goal: object.goal,
                         ...nodeSize(text) });
    neighbours.set(`o${i}`, []);
  });
  graph.units.forEach((unit, j) => {
    const side = Math.max(34, unit.motion.length * kCharWidth + 14);
    nodes.set(`u${j}`, { id: `u${j}`, kind: 'motion', label: unit.motion, search: unit.motion.toLowerCase(),
                         w: side, h: Math.min(side, 34) });
    neighbours.set(`u${j}`, []);
    const link = (from, to, edge) => {
      edges.push({ id: `${from}-${to}`, source: from, target: to, moving: edge.in_motion });
      neighbours.get(from).push(to);
      neighbours.get(to).push(from);
    };
    unit.inputs.forEach((edge) => link(`o${edge.object}`, `u${j}`, edge));
    unit.outputs.forEach((edge) => link(`u${j}`, `o${edge.object}`, edge));
  });
  return { nodes, neighbours, edges };
}

const kStyle = [
  { selector: 'node', style: {
    label: 'data(label)', 'text-wrap': 'wrap', 'text-valign': 'center', 'text-halign': 'center',
    'font-size': 10, 'font-family': 'sans-serif', width: 'data(w)', height: 'data(h)', 'border-width': 1,
    'border-color': '#555' } },
  { selector: 'node[kind = "object"]', style: { shape: 'ellipse', 'background-color': '#d9ead3' } },
  { selector: 'node[?goal]', style: { 'border-style': 'double', 'border-width': 4, 'border-color': '#38761d' } },
  { selector: 'node[kind = "motion"]', style: { shape: 'rectangle', 'background-color': '#f4cccc',
                                                'border-color': '#990000' } },
  { selector: 'edge', style: { width: 1, 'line-color': '#888', 'target-arrow-color': '#888',
                               'target-arrow-shape': 'triangle', 'curve-style': 'bezier', 'arrow-scale': 0.8 } },
  { selector: 'edge[?moving]', style: { width: 2.5, 'line-color': '#444', 'target-arrow-color': '#444' } },
  { selector: '.match', style: { 'border-color': '#1155cc', 'border-width': 4 } },
  { selector: '.faded', style: { opacity: 0.25 } },
  { selector: '.focus', style: { 'border-color': '#1155cc', 'border-width': 5 } },
];

export class GraphView {
  constructor(container, graph) {
    this.model = graphModel(graph);
    this.neighbourhoods = graph.neighbourhoods;
    this.depth = 2;
    this.focusId = null;
    this.cut = false;
    container.classList.add('graph-panel');
    const bar = document.createElement('div');
    bar.className = 'graph-bar';
    this.searchBox = document.createElement('input');
    this.searchBox.type = 'search';
    this.searchBox.placeholder = this.neighbourhoods ? 'Search the universe: an object, a state, a motion'
                                                     : 'Search: an object, a state, a motion';
    bar.append(this.searchBox);
    if (this.neighbourhoods) {
      const depth = document.createElement('select');
      for (const k of [1, 2, 3, 4]) depth.add(new Option(`${k}-step neighbourhood`, k, k === this.depth, k === this.depth));
      depth.addEventListener('change', () => this.showNeighbourhood(this.focusId, Number(depth.value)));
      this.depthSelect = depth;
      bar.append(depth);
    }
    const fit = document.createElement('button');
    fit.textContent = 'Fit';
    fit.addEventListener('click', () => this.cy.fit(undefined, 20));
    bar.append(fit);
    this.status = document.createElement('span');
    this.status.className = 'graph-status';
    bar.append(this.status);
    this.results = document.createElement('ul');
    this.results.className = 'search-results';
    const canvas = document.createElement('div');
    canvas.className = 'graph-canvas';
    container.append(bar, this.results, canvas, this.legend());
    this.cy = cytoscape({ container: canvas, style: kStyle, wheelSensitivity: 0.3, minZoom: 0.05, maxZoom: 2 });
    this.searchBox.addEventListener('input', () => this.search(this.searchBox.value));
    this.searchBox.addEventListener('keydown', (event) => {
      if (event.key === 'Enter' && this.neighbourhoods) {
        const first = this.findNodes(this.searchBox.value)[0];
        if (first) this.showNeighbourhood(first.id, this.depth);
      }
    });
    this.cy.on('tap', 'node', (event) => {
      if (this.neighbourhoods) this.showNeighbourhood(event.target.id(), this.depth);
    });
    if (this.neighbourhoods) this.showNeighbourhood(this.startNode(), this.depth);
    else this.draw([...this.model.nodes.keys()]);
  }

  legend() {
    const legend = document.createElement('div');
    legend.className = 'legend';
    legend.innerHTML = '<span class="key object">object node and its states</span>' +
      '<span class="key goal">goal</span><span class="key motion">motion node (functional unit)</span>' +
      '<span class="key moving">object in motion</span>';
    return legend;
  }

  // The universe opens on the goal most recipes make, else on the first object node.
  startNode() {
    for (const [id, node] of this.model.nodes) if (node.goal) return id;
    return this.model.nodes.keys().next().value;
  }

  draw(ids) {
    const drawn = new Set(ids);
    const elements = ids.map((id) => ({ group: 'nodes', data: this.model.nodes.get(id) }));
    for (const edge of this.model.edges)
      if (drawn.has(edge.source) && drawn.has(edge.target)) elements.push({ group: 'edges', data: edge });
    this.cy.elements().remove();
    this.cy.add(elements);
    this.cy.layout({ name: 'dagre', rankDir: 'TB', nodeSep: 18, rankSep: 36, edgeSep: 8, fit: true, padding: 20,
                     animate: false }).run();
    const objects = ids.filter((id) => id[0] === 'o').length;
    this.status.textContent = `${objects} object nodes, ${ids.length - objects} motion nodes` +
      (this.neighbourhoods ? ` of ${this.model.nodes.size} in the universe${this.cut ? ' (cut at ' + kMostDrawn + ')' : ''}` : '');
  }

  // The nodes within `depth` steps of `id` (an object and its units are one step apart), nearest first.
  neighbourhood(id, depth) {
    const seen = new Set([id]);
    let frontier = [id];
    this.cut = false;
    for (let step = 0; step < depth && frontier.length; ++step) {
      const next = [];
      for (const node of frontier)
        for (const neighbour of this.model.neighbours.get(node)) {
          if (seen.has(neighbour)) continue;
          if (seen.size >= kMostDrawn) { this.cut = true; return [...seen]; }
          seen.add(neighbour);
          next.push(neighbour);
        }
      frontier = next;
    }
    return [...seen];
  }

  showNeighbourhood(id, depth) {
    if (!this.model.nodes.has(id)) throw new Error(`no node ${id}`);
    this.focusId = id;
    this.depth = depth;
    if (this.depthSelect) this.depthSelect.value = String(depth);
    this.draw(this.neighbourhood(id, depth));
    this.cy.getElementById(id).addClass('focus');
    return this.cy.nodes().length;
  }

  // The nodes whose text (label, states, motion) holds `text`, at most kMostResults.
  findNodes(text) {
    const wanted = text.trim().toLowerCase();
    if (!wanted) return [];
    const found = [];
    for (const node of this.model.nodes.values()) {
      if (node.search.includes(wanted)) found.push({ id: node.id, kind: node.kind, text: node.label });
      if (found.length >= kMostResults) break;
    }
    return found;
  }

  // Marks the drawn nodes that match; the universe also lists every match to choose from.
  search(text) {
    this.cy.elements().removeClass('match faded');
    this.results.replaceChildren();
    const found = this.findNodes(text);
    if (this.neighbourhoods) {
      for (const node of found) {
        const item = document.createElement('li');
        item.textContent = node.text.replace(/\n/g, ' ');
        item.className = node.kind;
        item.addEventListener('click', () => this.showNeighbourhood(node.id, this.depth));
        this.results.append(item);
      }
    }
    if (!found.length) return 0;
    const matches = this.cy.collection(found.map((node) => this.cy.getElementById(node.id)).filter((n) => n.length));
    if (matches.length) {
      this.cy.elements().addClass('faded');
      matches.removeClass('faded').addClass('match');
      matches.connectedEdges().removeClass('faded');
      this.cy.fit(matches, 40);
    }
    return found.length;
  }

  nodeCount() { return this.cy.nodes().length; }
  objectNodeCount() { return this.cy.nodes('[kind = "object"]').length; }
  motionNodeCount() { return this.cy.nodes('[kind = "motion"]').length; }
  edgeCount() { return this.cy.edges().length; }
}
