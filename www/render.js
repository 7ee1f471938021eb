// Drawing the world: a cached 1-pixel-per-cell map layer scaled without smoothing (crisp at any
// size and pixel ratio), the visit heat map, paths, the robot and the goal. The robot's own path
// is drawn onto a layer of its own as it grows, a few segments a step: stroked whole every
// frame, a path that crosses itself thousands of times took the frame from 17 ms at 5 000
// steps to 1.4 s at 60 000.

export class WorldView {
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.mapLayer = document.createElement('canvas');
    this.visitLayer = document.createElement('canvas');
    this.trailLayer = document.createElement('canvas');
    this.width = 1; this.height = 1; this.cell = 1;
    this.counts = new Uint32Array(1);
    this.pathSeen = 0;
    this.path = [];
    /** Counts the changes to the map, visit and trail layers and the canvas size: the page
     * draws the world again only when this, the pose or what it shows changed. */
    this.version = 0;
  }

  /** New map contents (row-major 0/1); in unknown terrain `known` (0 unseen, 1 seen free,
   * 2 seen obstacle) shows what the robot knows against the true map: unseen cells are tinted
   * and unseen walls faint. */
  setMap(width, height, cells, known) {
    this.version++;
    if (width !== this.width || height !== this.height) {
      this.width = width; this.height = height;
      this.resetVisits();
      this.resize();
    }
    const m = this.mapLayer;
    m.width = width; m.height = height;
    const img = new ImageData(width, height);
    const partial = known?.length === cells.length;
    for (let i = 0; i < cells.length; i++) {
      let [r, g, b] = cells[i] ? [34, 34, 34] : [255, 255, 255];
      if (partial && known[i] === 0) [r, g, b] = cells[i] ? [150, 150, 165] : [214, 222, 236];
      img.data[i * 4] = r; img.data[i * 4 + 1] = g; img.data[i * 4 + 2] = b; img.data[i * 4 + 3] = 255;
    }
    m.getContext('2d').putImageData(img, 0, 0);
  }

  resetVisits() {
    this.version++;
    this.counts = new Uint32Array(this.width * this.height);
    this.pathSeen = 0;
    this.visitLayer.width = this.width; this.visitLayer.height = this.height;
    this.trailLayer.width = this.canvas.width; this.trailLayer.height = this.canvas.height;
  }

  /** Counts visits from the path (flat x, y pairs) and draws its moves; only the new part. */
  setPath(path) {
    this.version++;
    const n = path.length / 2;
    if (n < this.pathSeen) this.resetVisits();
    this.path = path;
    const ctx = this.visitLayer.getContext('2d');
    // The path's last cell is where the robot stands: it is counted when it leaves, and the
    // move from cell k to k + 1 is drawn once k + 1 is on the path.
    for (let k = this.pathSeen; k < n - 1; k++) {
      const i = path[2 * k + 1] * this.width + path[2 * k];
      const v = ++this.counts[i];
      ctx.clearRect(path[2 * k], path[2 * k + 1], 1, 1);
      ctx.fillStyle = `rgba(230, 80, 40, ${Math.min(0.2 + 0.15 * v, 0.85)})`;
      ctx.fillRect(path[2 * k], path[2 * k + 1], 1, 1);
    }
    this.drawTrail(this.pathSeen, n - 1);
    this.pathSeen = Math.max(n - 1, 0);
  }

  /** Draws the path's moves from cell `from` to cell `to` onto the trail layer, a few hundred
   * a stroke (opaque, so the strokes' overlaps look as one line does). */
  drawTrail(from, to) {
    const ctx = this.trailLayer.getContext('2d');
    for (let a = from; a < to; a += TRAIL_CHUNK) {
      polyline(ctx, this.path.slice(2 * a, 2 * (Math.min(a + TRAIL_CHUNK, to) + 1)), this.cell, PATH_COLOR, [], 'round');
    }
  }

  visitsAt(x, y) { return this.counts[y * this.width + x] ?? 0; }

  resize() {
    this.version++;
    const dpr = window.devicePixelRatio || 1;
    const css = this.canvas.clientWidth || 600;
    this.canvas.style.aspectRatio = `${this.width} / ${this.height}`;
    const cssH = (css * this.height) / this.width;
    this.canvas.width = Math.round(css * dpr);
    this.canvas.height = Math.round(cssH * dpr);
    this.cell = this.canvas.width / this.width;
    this.trailLayer.width = this.canvas.width; this.trailLayer.height = this.canvas.height;
    this.drawTrail(0, this.pathSeen);
  }

  /** Map cell under a pointer event, or null. */
  cellAt(e) {
    const r = this.canvas.getBoundingClientRect();
    const x = Math.floor(((e.clientX - r.left) / r.width) * this.width);
    const y = Math.floor(((e.clientY - r.top) / r.height) * this.height);
    return x >= 0 && y >= 0 && x < this.width && y < this.height ? { x, y } : null;
  }

  /** `fan`: in unknown terrain, the ends of the laser's rays from cell `from` ([x0, y0, …],
   * cells), drawn as its field of view. */
  draw({ pose, goal, waypoints, expertPath, showVisits, showExpert, fan, from }) {
    const { ctx, cell } = this;
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(this.mapLayer, 0, 0, this.width * cell, this.height * cell);
    if (showVisits) ctx.drawImage(this.visitLayer, 0, 0, this.width * cell, this.height * cell);
    if (fan?.length && from) drawFan(ctx, from, fan, cell);
    if (showExpert && expertPath?.length > 2) polyline(ctx, expertPath, cell, '#2a9d8f', [cell * 0.8, cell * 0.5]);
    ctx.drawImage(this.trailLayer, 0, 0);
    if (waypoints?.length > 1 && pose) drawWaypoints(ctx, pose, waypoints, cell);
    if (goal) drawGoal(ctx, goal, cell, this.canvas);
    if (pose) drawRobot(ctx, pose, cell, this.canvas);
  }
}

/** The route's waypoints ahead (the goal last, drawn as the goal): a thin dashed line from the
 * robot through them and a dot on each, the one driven to ringed. */
function drawWaypoints(ctx, pose, waypoints, cell) {
  const at = (c) => [(c.x + 0.5) * cell, (c.y + 0.5) * cell];
  const r = Math.max(cell * 0.45, 3);
  ctx.save();
  ctx.strokeStyle = 'rgba(234, 88, 12, 0.7)';
  ctx.lineWidth = Math.max(1, cell * 0.12);
  ctx.setLineDash([Math.max(3, cell * 0.6), Math.max(3, cell * 0.6)]);
  ctx.beginPath();
  ctx.moveTo(...at(pose));
  for (const w of waypoints) ctx.lineTo(...at(w));
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.fillStyle = '#ea580c';
  waypoints.slice(0, -1).forEach((w, i) => {
    const [x, y] = at(w);
    ctx.beginPath(); ctx.arc(x, y, r, 0, Math.PI * 2); ctx.fill();
    if (i === 0) { ctx.beginPath(); ctx.arc(x, y, r * 1.9, 0, Math.PI * 2); ctx.stroke(); }
  });
  ctx.restore();
}

function drawFan(ctx, from, fan, cell) {
  ctx.save();
  ctx.fillStyle = 'rgba(255, 209, 102, 0.28)';
  ctx.strokeStyle = 'rgba(214, 150, 0, 0.6)';
  ctx.lineWidth = Math.max(1, cell * 0.08);
  ctx.beginPath();
  ctx.moveTo((from.x + 0.5) * cell, (from.y + 0.5) * cell);
  for (let i = 0; i < fan.length; i += 2) ctx.lineTo(fan[i] * cell, fan[i + 1] * cell);
  ctx.closePath();
  ctx.fill();
  ctx.stroke();
  ctx.restore();
}

/** The robot's path: its colour, and how many moves one stroke of the trail layer draws. */
const PATH_COLOR = '#1d4ed8';
const TRAIL_CHUNK = 256;

function polyline(ctx, flat, cell, color, dash = [], cap = 'butt') {
  ctx.save();
  ctx.strokeStyle = color;
  ctx.lineWidth = Math.max(1.5, cell * 0.25);
  ctx.setLineDash(dash);
  ctx.lineJoin = 'round';
  ctx.lineCap = cap;
  ctx.beginPath();
  for (let i = 0; i < flat.length; i += 2) {
    const x = (flat[i] + 0.5) * cell, y = (flat[i + 1] + 0.5) * cell;
    if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
  }
  ctx.stroke();
  ctx.restore();
}

/** Where a marker reaching `reach` pixels from its centre goes on a canvas `extent` pixels
 * long, drawn for map position `v` (pixels): at `v`, or moved in just far enough to be seen
 * whole (on a big map a cell is a pixel or two, the markers at least 6). */
const onCanvas = (v, reach, extent) => Math.min(Math.max(v, reach), Math.max(reach, extent - reach));

function drawGoal(ctx, goal, cell, canvas) {
  const r = Math.max(cell * 0.9, 6), lw = Math.max(2, cell * 0.2);
  const x = onCanvas((goal.x + 0.5) * cell, r + lw / 2, canvas.width);
  const y = onCanvas((goal.y + 0.5) * cell, r + lw / 2, canvas.height);
  ctx.save();
  ctx.strokeStyle = '#16a34a';
  ctx.fillStyle = 'rgba(22, 163, 74, 0.25)';
  ctx.lineWidth = lw;
  ctx.beginPath(); ctx.arc(x, y, r, 0, Math.PI * 2); ctx.fill(); ctx.stroke();
  ctx.beginPath(); ctx.moveTo(x - r, y); ctx.lineTo(x + r, y); ctx.moveTo(x, y - r); ctx.lineTo(x, y + r); ctx.stroke();
  ctx.restore();
}

/** A Pioneer-style robot: rounded red body, two wheels, a heading wedge. pose = {x, y, angle}
 * in cells; with `canvas`, kept whole on it (`onCanvas`). */
export function drawRobot(ctx, pose, cell, canvas) {
  const r = Math.max(cell * 0.8, 6), reach = r * 1.25; // the wheels' outer corners lie within 1.21 r
  let x = (pose.x + 0.5) * cell, y = (pose.y + 0.5) * cell;
  if (canvas) { x = onCanvas(x, reach, canvas.width); y = onCanvas(y, reach, canvas.height); }
  ctx.save();
  ctx.translate(x, y);
  ctx.rotate(pose.angle);
  ctx.fillStyle = '#333';
  ctx.fillRect(-r * 0.6, -r * 1.05, r * 1.2, r * 0.3);
  ctx.fillRect(-r * 0.6, r * 0.75, r * 1.2, r * 0.3);
  ctx.fillStyle = '#d62828';
  ctx.beginPath();
  ctx.moveTo(-r * 0.8, -r * 0.8); ctx.lineTo(r * 0.5, -r * 0.8);
  ctx.quadraticCurveTo(r, -r * 0.8, r, 0); ctx.quadraticCurveTo(r, r * 0.8, r * 0.5, r * 0.8);
  ctx.lineTo(-r * 0.8, r * 0.8); ctx.closePath(); ctx.fill();
  ctx.fillStyle = '#ffd166';
  ctx.beginPath(); ctx.moveTo(r * 0.9, 0); ctx.lineTo(r * 0.1, -r * 0.4); ctx.lineTo(r * 0.1, r * 0.4); ctx.closePath(); ctx.fill();
  ctx.restore();
}

/** Whether channel `c` holds obstacles: the three GOSELO obstacle crops and the local view's first. */
const isObstacle = (c) => c < 3 || c === 6;

/** What the encoding's channels show, one canvas each, in the encoding's order. */
const CHANNEL_TITLES = ['obstacles, L+4', 'obstacles, 4L', 'obstacles, 8L', 'visits, L+4', 'visits, 4L', 'visits, 8L',
  'corner rule (white: corners may be cut)'];

/** One titled canvas per channel, appended to `parent`; returns them for drawChannels. */
export function channelCanvases(parent) {
  return CHANNEL_TITLES.map((title) => {
    const cv = document.createElement('canvas');
    cv.title = title;
    parent.append(cv);
    return cv;
  });
}

/**
 * The encoding's channels (channel-planar Float32Array: six GOSELO channels and, for weights
 * trained on goselo-rule, the corner rule's plane) into small canvases; canvases beyond the
 * channels are hidden.
 */
export function drawChannels(canvases, data, size) {
  const channels = Math.floor(data.length / (size * size));
  canvases.forEach((cv, c) => { cv.hidden = c >= channels; });
  for (let c = 0; c < Math.min(channels, canvases.length); c++) {
    const cv = canvases[c];
    if (cv.width !== size) { cv.width = size; cv.height = size; }
    const ctx = cv.getContext('2d');
    const img = ctx.createImageData(size, size);
    const obstacle = isObstacle(c);
    // Walls as they are (0..1); visits stretched to the tile's highest value, since a trail
    // one cell wide averages to a few percent of a coarse pixel.
    let scale = 1;
    if (!obstacle) {
      let hi = 0;
      for (let i = 0; i < size * size; i++) hi = Math.max(hi, data[c * size * size + i]);
      scale = hi > 0 ? 1 / hi : 0;
    }
    for (let i = 0; i < size * size; i++) {
      const v = Math.min(1, data[c * size * size + i] * scale);
      const o = i * 4;
      if (obstacle) { const g = 255 - v * 255; img.data[o] = g; img.data[o + 1] = g; img.data[o + 2] = g; }
      else { img.data[o] = 255; img.data[o + 1] = 255 - v * 200; img.data[o + 2] = 255 - v * 230; }
      img.data[o + 3] = 255;
    }
    ctx.putImageData(img, 0, 0);
  }
}

/**
 * What the rose shows for each of the eight world directions (index 0 = east, clockwise on
 * screen): `share` in [0, 1] and a `label`. With `probabilities` (the networks' scores are
 * logits) the share is the softmax, labelled in whole percent; otherwise the score scaled
 * from the lowest (0) to the highest (1), unlabelled. A score of -Infinity (a move the
 * policy rules out) gets 0.
 */
export function roseRays(scores, probabilities) {
  const finite = scores.filter(Number.isFinite);
  if (!finite.length) return scores.map(() => ({ share: 0, label: '' }));
  const hi = Math.max(...finite), lo = Math.min(...finite);
  if (probabilities) {
    const e = scores.map((s) => (Number.isFinite(s) ? Math.exp(s - hi) : 0));
    const z = e.reduce((a, b) => a + b, 0);
    return e.map((v) => ({ share: v / z, label: `${Math.round((100 * v) / z)}` }));
  }
  return scores.map((s) => ({ share: Number.isFinite(s) ? (hi > lo ? (s - lo) / (hi - lo) : 1) : 0, label: '' }));
}

/** The rose: one ray per move, as long as its share; red the move taken, a grey square at
 * the rim for each blocked move (`blocked[k]`), the percentages around it when `probabilities`. */
export function drawRose(ctx, scores, chosen, { probabilities = false, blocked = [] } = {}) {
  const w = ctx.canvas.width, c = w / 2, r = c - 20;
  ctx.clearRect(0, 0, w, w);
  if (probabilities) {
    ctx.strokeStyle = '#e5e5e5'; ctx.lineWidth = 1;
    ctx.beginPath(); ctx.arc(c, c, r, 0, 2 * Math.PI); ctx.stroke();
  }
  ctx.font = '10px sans-serif'; ctx.textAlign = 'center'; ctx.textBaseline = 'middle';
  roseRays(scores, probabilities).forEach(({ share, label }, k) => {
    const a = (k * Math.PI) / 4, len = 6 + share * (r - 6), dx = Math.cos(a), dy = Math.sin(a);
    ctx.strokeStyle = k === chosen ? '#d62828' : '#555';
    ctx.lineWidth = k === chosen ? 5 : 3;
    ctx.beginPath(); ctx.moveTo(c, c); ctx.lineTo(c + dx * len, c + dy * len); ctx.stroke();
    if (blocked[k]) { ctx.fillStyle = '#888'; ctx.fillRect(Math.round(c + dx * r) - 4, Math.round(c + dy * r) - 4, 8, 8); }
    if (label) { ctx.fillStyle = '#333'; ctx.fillText(label, c + dx * (r + 11), c + dy * (r + 11)); }
  });
}
