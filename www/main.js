// The demo page: loads the wasm core, drives the robot, wires the controls.
import init, { Navigator } from '../pkg/goselo.js';
import { fitCanvas, drawWorld, drawChannels, drawRose } from './render.js';
import { attachInput } from './input.js';

const $ = (id) => document.getElementById(id);
const canvas = $('world');
const ctx = canvas.getContext('2d');
const statusEl = $('status');

let nav, cell = 8, playing = true, lastStepAt = 0, prev = null, cur = null, lastDir = null;
let lastStepMs = 0;
const channelCanvases = [];

function say(text, error = false) {
  statusEl.textContent = text;
  statusEl.classList.toggle('error', error);
}

function load(make) {
  try {
    const next = make();
    if (nav) nav.free();
    nav = next;
    applySettings();
    cell = fitCanvas(canvas, nav.width, nav.height);
    snapshot(true);
    say(nav.state().message);
  } catch (e) {
    say(`Could not load the map: ${e.message ?? e}`, true);
  }
}

function applySettings() {
  for (const [sel, set] of [[$('policy'), (v) => nav.setPolicy(v)], [$('corner'), (v) => nav.setCornerRule(v)]]) {
    try { set(sel.value); } catch (e) {
      say(`${e.message ?? e}; using the expert`, true);
      if (sel.id === 'policy') { sel.value = 'expert'; nav.setPolicy('expert'); }
    }
  }
}

function snapshot(reset = false) {
  const s = nav.state();
  cur = { x: s.agent.x, y: s.agent.y, angle: (s.heading * Math.PI) / 4 };
  if (reset || !prev) prev = { ...cur };
  return s;
}

function step(now) {
  const t0 = performance.now();
  const r = nav.step();
  lastStepMs = performance.now() - t0;
  prev = { ...cur };
  const s = snapshot();
  lastDir = r.dir == null ? null : ['E', 'SE', 'S', 'SW', 'W', 'NW', 'N', 'NE'].indexOf(r.dir);
  lastStepAt = now;
  say(s.message, s.status === 'boxed');
  if (s.status === 'arrived') playing = false, $('play').textContent = 'Play';
  return s;
}

function frame(now) {
  if (nav) {
    const rate = Number($('speed').value);
    if (playing && now - lastStepAt >= 1000 / rate) step(now);
    const t = Math.min(1, (now - lastStepAt) / (1000 / rate));
    let da = cur.angle - prev.angle;
    da = Math.atan2(Math.sin(da), Math.cos(da));
    const pose = { x: prev.x + (cur.x - prev.x) * t, y: prev.y + (cur.y - prev.y) * t, angle: prev.angle + da * t };
    const s = nav.state();
    drawWorld(ctx, {
      width: nav.width, height: nav.height, cells: nav.cells(), visits: nav.visits(),
      path: nav.path(), goal: s.goal, pose,
    }, cell);
    drawChannels(channelCanvases, nav.encoding(), nav.encodingSize());
    drawRose($('rose').getContext('2d'), s.scores, lastDir);
    $('stats').innerHTML = `<dt>steps</dt><dd>${s.steps}</dd><dt>path length</dt><dd>${s.pathLength.toFixed(1)}</dd>` +
      `<dt>policy</dt><dd>${s.policy}</dd><dt>ms / step</dt><dd>${lastStepMs.toFixed(2)}</dd>`;
  }
  requestAnimationFrame(frame);
}

function cellAt(e) {
  const r = canvas.getBoundingClientRect();
  const x = Math.floor(((e.clientX - r.left) / r.width) * nav.width);
  const y = Math.floor(((e.clientY - r.top) / r.height) * nav.height);
  return x >= 0 && y >= 0 && x < nav.width && y < nav.height ? { x, y } : null;
}

function guard(f) {
  try { f(); } catch (e) { say(e.message ?? String(e), true); }
}

async function main() {
  await init();
  for (let c = 0; c < 6; c++) {
    const cv = document.createElement('canvas');
    cv.title = ['obstacles L+4', 'obstacles 4L', 'obstacles 8L', 'visits L+4', 'visits 4L', 'visits 8L'][c];
    $('channels').append(cv);
    channelCanvases.push(cv);
  }
  for (const name of Navigator.builtinNames()) $('map').append(new Option(name, name));
  $('map').onchange = () => load(() => Navigator.fromBuiltin($('map').value));
  $('policy').onchange = () => guard(applySettings);
  $('corner').onchange = () => guard(applySettings);
  $('play').onclick = () => { playing = !playing; $('play').textContent = playing ? 'Pause' : 'Play'; };
  $('step').onclick = () => { playing = false; $('play').textContent = 'Play'; step(performance.now()); };
  $('reset').onclick = () => load(() => Navigator.fromBuiltin($('map').value));
  $('speed').oninput = () => { $('speed-v').textContent = $('speed').value; };
  window.addEventListener('keydown', (e) => {
    if (e.target.tagName === 'INPUT' || e.target.tagName === 'SELECT') return;
    if (e.key === ' ') { $('play').click(); e.preventDefault(); }
    if (e.key === 's') $('step').click();
    if (e.key === 'r') $('reset').click();
  });
  window.addEventListener('resize', () => { if (nav) cell = fitCanvas(canvas, nav.width, nav.height); });
  attachInput(canvas, {
    cellAt,
    hit: (c) => {
      const s = nav.state();
      if (Math.max(Math.abs(c.x - s.goal.x), Math.abs(c.y - s.goal.y)) <= 1) return 'goal';
      if (Math.max(Math.abs(c.x - s.agent.x), Math.abs(c.y - s.agent.y)) <= 1) return 'robot';
      return null;
    },
    paint: (c, r, wall) => guard(() => nav.paint(c.x, c.y, r, wall)),
    moveGoal: (c) => { try { nav.setGoal(c.x, c.y); } catch { /* obstacle under the pointer */ } },
    moveRobot: (c) => { try { nav.setRobot(c.x, c.y); snapshot(true); } catch { /* obstacle */ } },
    brush: () => Number($('brush').value),
    tool: () => document.querySelector('input[name=tool]:checked').value,
  });
  load(() => Navigator.fromBuiltin('default'));
  window.goselo = { get nav() { return nav; } };
  requestAnimationFrame(frame);
}

main().catch((e) => say(`Failed to start: ${e.message ?? e}`, true));
