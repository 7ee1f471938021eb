// Export and import a scenario (map, robot, goal, settings) as JSON and as a URL.

const FORMAT = 'goselo-scenario';
/** The largest map side (the crate's `grid::MAX_SIDE`). */
export const MAX_SIDE = 2048;
/** The policies and corner rules a scenario may name: the page's choices. */
export const POLICIES = ['cnn', 'vin', 'expert', 'greedy'];
export const CORNERS = ['nocut', 'cut'];
/** The widest waypoint spacing: the page's one copy of the module's `Navigator.maxSpacing()`
 * (tests/e2e/api.test.mjs holds the two equal). */
export const MAX_SPACING = 4096;

/** The encodings made, by cells array: the page replaces its cells with each map version
 * and never writes into them, so an array's encoding holds; the world kept twice a second
 * (keep.js) then costs a lookup while only the robot moves (a 512² map took 36 ms to encode
 * here, a 2048² one 325). */
const encoded = new WeakMap();

/** Run-length encoding of row-major 0/1 cells: base-36 run lengths, free run first. */
export function encodeCells(cells) {
  if (typeof cells === 'object' && encoded.has(cells)) return encoded.get(cells);
  const text = runLengths(cells);
  if (typeof cells === 'object') encoded.set(cells, text);
  return text;
}

function runLengths(cells) {
  const runs = [];
  let cur = 0, n = 0;
  for (const c of cells) {
    const v = c ? 1 : 0;
    if (v === cur) n++; else { runs.push(n.toString(36)); cur = v; n = 1; }
  }
  runs.push(n.toString(36));
  return runs.join(',');
}

export function decodeCells(text, count) {
  const out = new Uint8Array(count);
  let i = 0, v = 0;
  for (const part of String(text).split(',')) {
    const n = parseInt(part, 36);
    if (!Number.isFinite(n) || n < 0 || i + n > count) throw new Error('the map data is damaged');
    out.fill(v, i, i + n);
    i += n; v ^= 1;
  }
  if (i !== count) throw new Error('the map data has the wrong number of cells');
  return out;
}

export function toMovingAi(width, height, cells) {
  let s = `type octile\nheight ${height}\nwidth ${width}\nmap\n`;
  for (let y = 0; y < height; y++) {
    let row = '';
    for (let x = 0; x < width; x++) row += cells[y * width + x] ? '@' : '.';
    s += row + '\n';
  }
  return s;
}

/** `route`: the waypoint spacing when route-guided, null in the paper's pure mode. */
export function scenarioJson({ width, height, cells, robot, goal, policy, corner, route }) {
  return JSON.stringify({ format: FORMAT, version: 1, width, height, cells: encodeCells(cells), robot, goal, policy, corner, route });
}

/** Parses scenario JSON; throws an Error that says what is wrong. */
export function parseScenario(text) {
  let o;
  try { o = JSON.parse(text); } catch (e) { throw new Error(`not JSON: ${e.message}`); }
  if (o?.format !== FORMAT) throw new Error(`not a GOSELO scenario (format must be '${FORMAT}')`);
  const whole = (v, name) => { if (!Number.isInteger(v) || v < 0) throw new Error(`${name} must be a whole number`); return v; };
  for (const k of ['width', 'height', 'cells', 'robot', 'goal']) {
    if (o[k] === undefined) throw new Error(`the scenario has no ${k}`);
  }
  for (const k of ['width', 'height']) {
    if (!Number.isInteger(o[k]) || o[k] < 1 || o[k] > MAX_SIDE) throw new Error(`${k} must be a whole number from 1 to ${MAX_SIDE}, got ${JSON.stringify(o[k])}`);
  }
  for (const k of ['robot', 'goal']) { whole(o[k]?.x, `${k}.x`); whole(o[k]?.y, `${k}.y`); }
  for (const [k, names] of [['policy', POLICIES], ['corner', CORNERS]]) {
    if (o[k] !== undefined && !names.includes(o[k])) throw new Error(`${k} must be one of ${names.join(', ')}, got ${JSON.stringify(o[k])}`);
  }
  const r = o.route;
  if (r !== undefined && r !== null && !(Number.isInteger(r) && r >= 1 && r <= MAX_SPACING)) {
    throw new Error(`route must be a waypoint spacing from 1 to ${MAX_SPACING} or null (the paper's pure mode), got ${JSON.stringify(r)}`);
  }
  const cells = decodeCells(o.cells, o.width * o.height);
  return { ...o, cells };
}

export function toUrlHash(json) {
  const b64 = btoa(json).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
  return `#s=${b64}`;
}

/** The scenario JSON of a share link's hash (`#s=…`); null for a hash that is no such link.
 * Throws an Error for a link whose scenario is damaged (cut short, say): base64 of a length
 * no encoder writes (found by fuzzing: atob threw a DOMException and the page did not
 * start). */
export function fromUrlHash(hash) {
  const m = /^#s=([A-Za-z0-9_-]+)$/.exec(hash);
  if (!m) return null;
  const b64 = m[1].replace(/-/g, '+').replace(/_/g, '/');
  if (b64.length % 4 === 1) throw new Error(`the link is damaged: ${b64.length} base64 characters, which no scenario encodes to`);
  return atob(b64 + '='.repeat((4 - (b64.length % 4)) % 4));
}
