// The demo page: wires the controls to the decision worker and draws what it sends back.
import { WorldView, channelCanvases, drawChannels, drawRose } from './render.js';
import { attachInput } from './input.js';
import { say, showStats, Plot, pace, typedWhole } from './ui.js';
import { comparePolicies, episodeTask } from './compare.js';
import { scenarioJson, parseScenario, toMovingAi, toUrlHash, fromUrlHash } from './share.js';
import { RouteControls } from './route.js';
import { DecisionWorker, INTERRUPTED } from './decisions.js';
import { EditHistory } from './history.js';
import { Tasks, MAX_SEED } from './tasks.js';
import { unsupported } from './support.js';
import { WeightsControl } from './weights.js';
import { attachKeys } from './keys.js';
import { MapPicker } from './maps.js';
import { readUpload, download } from './upload.js';
import { WorldKeeper, offer } from './keep.js';

const $ = (id) => document.getElementById(id);
const DIRS = ['E', 'SE', 'S', 'SW', 'W', 'NW', 'N', 'NE'];
const view = new WorldView($('world'));
const plot = new Plot($('plot'));
const route = new RouteControls();
/** The canvases of the encoding's channels (made once the page starts). */
let channels = [];
/** A decision running longer than this (VIN on a big map) is dropped when the user changes the
 * policy, the map, the corner rule or the terrain, or resets, instead of being waited for: at
 * once if it has run this long already, else as soon as it has (see `STOPPING`). */
const SLOW_MS = 1000;
/** The calls that stop a slow decision when they wait behind it (made while it was still
 * under SLOW_MS): each replaces what the decision was for. Those in `RESUMING` go on with
 * the episode (a policy, corner rule or weights changed); the others start a new one. */
const STOPPING = ['policy', 'corner', 'route', 'weights', 'shippedWeights', 'unknown', 'reset', 'load', 'task', 'randomGoal'];
const RESUMING = new Set(['policy', 'corner', 'route', 'weights', 'shippedWeights']);

let snap = null;          // the worker's latest view
let cells = null, known = null;
let prev = null, cur = null, lastStepAt = 0, stepDueAt = 0, lastDir = null, lastMs = null, blockedAt = null;
let playing = true, inFlight = false, optimal = 0, expertPath = null;
/** Twice the optimal number of moves from the episode's start (the benchmarks' budget). */
let budget = null;
let source = { kind: 'builtin', name: 'default' };
let lastLoadError = '';
let rebuilding = false;
let stoppedAtGoal = false;
const edits = new EditHistory();
let stroke = null;        // the stroke being painted: the cells before it and its paint calls
/** A notice the status line keeps for a few seconds over "driving to the goal". */
let notice = null;
const NOTICE_MS = 4000;
/** What each part of the page was last drawn from: a part is drawn again only when one of
 * its inputs changed, so that a page at rest (arrived, paused) does no work each frame. */
const drawn = { world: null, rose: null, encoding: null };
/** Whether the inputs `now` differ from those a part was last drawn from (`last`). */
const changed = (now, last) => !last || now.some((v, i) => v !== last[i]);

const worker = new DecisionWorker({ onView: accept, onError: (m) => { workerFailed(m); } });
const call = (op, args) => worker.call(op, args);
const weights = new WeightsControl({
  call, beforeChange: () => dropSlowDecision({ resume: true }), failed: showError,
  changed: (message) => {
    resetTiming();
    if (message) { $('error').hidden = true; say($('status'), message, 'ok'); }
  },
});
const workerWeights = () => weights.forWorker();
/** The world kept in the browser's storage, and the offer of one a previous visit kept. */
const keeper = new WorldKeeper();
let kept = null;
const tasks = new Tasks({
  call, dropSlowDecision, showError, snap: () => snap, budget: () => budget,
  started: async () => { prev = null; view.resetVisits(); await refreshOptimal(); setPlaying(true); },
  play: () => setPlaying(true), stopAtGoal,
});
const maps = new MapPicker({ load, tasks, showError, play: () => setPlaying(true) });

function accept(v) {
  snap = v;
  if (v.cells) { cells = v.cells; known = v.known; view.setMap(v.state.width, v.state.height, cells, known); }
  view.setPath(v.path);
  const s = v.state;
  cur = { x: s.agent.x, y: s.agent.y, angle: (s.heading * Math.PI) / 4 };
  if (!prev) prev = { ...cur };
}

/** A message that stays until the next successful load or a click on it. */
function showError(text) {
  const el = $('error');
  el.textContent = text;
  el.hidden = false;
}

/** The decision the worker is on, if it has run past SLOW_MS: { policy, seconds }. */
function slowDecision() {
  const c = worker.current();
  return c && c.op === 'step' && c.ms > SLOW_MS ? { policy: snap.state.policy, seconds: c.ms / 1000 } : null;
}

/**
 * If a decision has run past SLOW_MS, drops it (`rebuild`). With `resume` (a change of policy
 * or corner rule) the episode goes on; otherwise a new episode starts where the robot stands
 * (as Reset does). Resolves to whether it dropped one.
 */
async function dropSlowDecision({ resume = false } = {}) {
  const slow = slowDecision();
  if (!slow || rebuilding) return false;
  return rebuild(resume, `stopped ${slow.policy}'s decision after ${slow.seconds.toFixed(0)} s`);
}

/** A fresh decision worker, given the map as it is now, the robot where it stands and the
 * page's policy, corner rule and terrain, and then the calls that were waiting behind the
 * dropped one (the walls painted meanwhile, say). With `resume` it takes up the robot's path
 * so far and, in unknown terrain, what it had seen. `why` opens the notice. */
async function rebuild(resume, why) {
  rebuilding = true;
  try {
    const s = snap.state;
    const memory = { path: snap.path, known: s.unknownTerrain ? known : null };
    // A map loaded meanwhile (waiting behind the decision) replaces this one: no episode to
    // take up there.
    const mapComing = worker.queued('load');
    worker.restart();
    // That map takes the page's settings as they are now, not as they were when it was called
    // (the policy change that dropped the decision would be undone).
    worker.amendWaiting('load', (args) => ({ ...args, ...settings() }));
    const text = toMovingAi(s.width, s.height, cells);
    if (!(await load({ kind: 'movingai', text }, { robot: s.agent, goal: s.goal }, { rebuild: true }))) return false;
    let outcome = mapComing ? 'a new episode starts on the map loaded meanwhile' : 'a new episode starts where the robot stood';
    if (resume && !mapComing) {
      try {
        await call('resume', memory);
        await refreshOptimal();
        outcome = 'the robot goes on from where it stood';
      } catch (e) {
        outcome += ` (the episode could not be taken up: ${e.message})`;
      }
    }
    notice = { text: `${why}; ${outcome}`, until: performance.now() + NOTICE_MS };
    statusLine();
    return true;
  } finally {
    rebuilding = false;
  }
}

/** The decision worker died (`message`): a fresh one takes the world up where it was, at most
 * MAX_RESTARTS times a minute (a world that kills every worker is said, not retried). */
const MAX_RESTARTS = 3;
let restarts = [];
async function workerFailed(message) {
  const now = performance.now();
  restarts = restarts.filter((t) => now - t < 60000);
  if (!snap || rebuilding || restarts.length >= MAX_RESTARTS) return showError(`The decision worker failed: ${message}`);
  restarts.push(now);
  if (!(await rebuild(true, `the decision worker stopped (${message}); a fresh one took over`))) showError(`The decision worker failed: ${message}`);
}

function statusLine() {
  const s = snap.state;
  if (notice && s.status === 'moving' && performance.now() < notice.until) return say($('status'), notice.text, 'warn');
  notice = null;
  const looping = s.status === 'moving' && view.visitsAt(s.agent.x, s.agent.y) >= 6;
  if (looping) return say($('status'), 'stuck? the robot keeps coming back to the same cells', 'warn');
  say($('status'), s.message, { arrived: 'ok', no_path: 'warn', boxed: 'error' }[s.status] ?? 'info');
}

/** Redraws the expert's path after edits (at most every 200 ms) without changing `optimal`. */
let expertTimer = null;
function refreshExpertPath() {
  if (!$('show-expert').checked || expertTimer) return;
  expertTimer = setTimeout(async () => {
    expertTimer = null;
    try { expertPath = await call('expertPath'); } catch { /* map replaced meanwhile */ }
  }, 200);
}

/** The episode's optimal length (from where it started: the robot may have stepped since). */
async function refreshOptimal() {
  // Unknown until the worker answers (a Dijkstra over the map, about a second at 2048²), not
  // the last map's or goal's figures.
  [optimal, budget, expertPath] = [0, null, null];
  // Posted at once: the worker answers them in turn, without a round trip between.
  [optimal, budget, expertPath] = await Promise.all([call('optimal'), call('budget', { times: 2 }), call('expertPath')]);
}

/** Calls `move(cell)` with the last free cell of `cs` on the map, if any (a refusal, a map
 * changed meanwhile, is dropped: the goal or the robot stays). */
function onFree(cs, move) {
  const w = snap.state.width;
  const c = cs.findLast((c) => c.x < w && c.y < snap.state.height && !cells[c.y * w + c.x]);
  if (c) { kept?.decline(); move(c).catch(() => {}); }
}

/** The page's policy, corner rule, route, terrain and weights, as a map load gives them the
 * worker. */
function settings() {
  return { policy: $('policy').value, corner: $('corner').value, route: route.setting(), unknown: $('unknown').checked, weights: workerWeights() };
}

/** The spacing as typed: sent to the worker, or refused with its range and put back. */
function setSpacing() {
  const refused = route.take();
  if (refused) return showError(refused);
  if ($('route').checked) setting('route', route.setting());
}

/** The last id given to a map (`load`'s `map`; the worker's snapshots say which it holds).
 * The edits name the map the page showed when the user made them: one that reaches the
 * worker after a load has replaced that map is dropped there (worker.js, `aimed`). */
let mapIds = 0;

/** Loads a map (`extra`: robot and goal). A new map forgets the scenario file unless
 * `keepScenarios` (the same map, cleared or rebuilt). `rebuild`: the load of a fresh worker
 * after a dropped decision (`dropSlowDecision`), the same map again. (Not "while
 * `rebuilding`": a map the user loads during a rebuild is a new map.) */
async function load(src, extra = {}, { rebuild = false, keepScenarios = rebuild } = {}) {
  if (!rebuild) { maps.began(); kept?.decline(); } // (a dropped decision's rebuild is no new map)
  try {
    if (!rebuild) await dropSlowDecision();
    // A rebuild after a dropped decision is the same map: the edits aimed at it still apply.
    await call('load', { source: src, ...settings(), ...extra, map: rebuild ? snap.map : ++mapIds });
    if (!keepScenarios) tasks.show(null);
    source = src;
    prev = null;
    resetTiming();
    accept(snap);
    view.resetVisits();
    view.resize();
    statusLine(); // the new map's, not the last one's "goal reached" while the figures come
    await refreshOptimal();
    if (!rebuild) { edits.clear(); showHistory(); }
    if (stoppedAtGoal) setPlaying(true);
    $('error').hidden = true;
    statusLine();
    return true;
  } catch (e) {
    lastLoadError = e.message;
    showError(`Could not load the map: ${e.message} (the current map is unchanged)`);
    return false;
  }
}

async function step(n = 1) {
  if (inFlight || rebuilding || !snap) return;
  inFlight = true;
  try {
    const r = await call('step', { n });
    // The moves the navigator found blocked where it decided (one step's only).
    blockedAt = n === 1 ? r.blocked : null;
    prev = prev ? { ...prev, ...cur } : null;
    lastMs = r.ms;
    lastDir = r.dir == null ? null : DIRS.indexOf(r.dir);
    lastStepAt = performance.now();
    plot.push(r.ms);
    statusLine();
    tasks.afterStep();
  } catch (e) {
    if (e.message !== INTERRUPTED) showError(e.message);
  } finally {
    inFlight = false;
  }
}

function stopAtGoal() { setPlaying(false); stoppedAtGoal = true; }

/** A new map or policy starts a new series of decision times. */
function resetTiming() { plot.clear(); lastMs = null; }


/** Plays or pauses. A pause that came from reaching the goal (`stoppedAtGoal`) ends with the
 * next map: a new map drives at once unless the user paused. */
function setPlaying(on) { playing = on; stoppedAtGoal = false; $('play').textContent = on ? 'Pause' : 'Play'; }

function frame(now) {
  if (snap) {
    const rate = Number($('speed').value);
    const period = 1000 / rate;
    if (playing && !inFlight && !rebuilding && !tasks.waiting) {
      const p = pace(stepDueAt, now, period);
      stepDueAt = p.dueAt;
      if (p.due) step();
    }
    const slow = slowDecision();
    const stopping = slow && !rebuilding ? STOPPING.filter((op) => worker.queued(op)) : [];
    // (The calls that waited follow the fresh worker's load and resolve as they would have.)
    if (stopping.length) dropSlowDecision({ resume: stopping.every((op) => RESUMING.has(op)) });
    else if (slow) {
      const why = slow.policy === 'vin' ? ` (VIN plans over the whole ${snap.state.width}×${snap.state.height} map)` : '';
      say($('status'), `${slow.policy} is deciding: ${slow.seconds.toFixed(0)} s so far${why}; another policy, map, corner rule or Reset stops it`, 'warn');
    }
    const t = prev ? Math.min(1, (now - lastStepAt) / period) : 1;
    const p = prev ?? cur;
    let da = cur.angle - p.angle;
    da = Math.atan2(Math.sin(da), Math.cos(da));
    const pose = { x: p.x + (cur.x - p.x) * t, y: p.y + (cur.y - p.y) * t, angle: p.angle + da * t };
    if (t >= 1) prev = { ...cur };
    const showVisits = $('show-visits').checked, showExpert = $('show-expert').checked;
    // (The view's version counts the changes to its map, visit and trail layers and size.)
    const world = [snap, view.version, expertPath, showVisits, showExpert, pose.x, pose.y, pose.angle];
    if (changed(world, drawn.world)) {
      view.draw({ pose, goal: snap.state.goal, waypoints: snap.state.waypoints, expertPath, showVisits, showExpert, fan: snap.fan, from: snap.state.agent });
      drawn.world = world;
    }
    if (!rebuilding) keeper.watch(snap, () => ({ scenario: currentScenario(), unknown: snap.state.unknownTerrain }));
    if (snap.encoding !== drawn.encoding) {
      drawChannels(channels, snap.encoding, snap.encodingSize);
      drawn.encoding = snap.encoding;
    }
    const rose = [snap, lastDir, blockedAt];
    if (changed(rose, drawn.rose)) {
      // Before the first step of an episode there are no scores to show.
      const stepped = snap.state.steps > 0;
      drawRose($('rose').getContext('2d'), stepped ? snap.state.scores : Array(8).fill(-Infinity), stepped ? lastDir : null, { probabilities: ['cnn', 'vin'].includes(snap.state.policy), blocked: stepped && blockedAt ? blockedAt : [] });
      drawn.rose = rose;
    }
    showStats($('stats'), snap.state, { optimal, budget, ms: lastMs, medianMs: plot.median() });
  }
  requestAnimationFrame(frame);
}

/** Sends an edit; `after` runs once it is made, its error is shown. Returns the call. */
function edit(op, args, after) {
  kept?.decline();
  const done = call(op, args);
  done.then(after).catch((e) => { if (e.message !== INTERRUPTED) showError(e.message); });
  return done;
}

function showHistory() {
  $('undo').disabled = !edits.canUndo;
  $('redo').disabled = !edits.canRedo;
}

/** Once a stroke's paint calls are answered, keeps the cells it changed for undo. */
function endStroke() {
  const done = stroke;
  stroke = null;
  if (!done) return;
  Promise.allSettled(done.calls).then(() => {
    // (Not if a load replaced the map meanwhile: the stroke was dropped, and the cells the
    // page holds are the new map's.)
    if (cells && snap.map === done.map) edits.record(snap.state.width, done.before, cells);
    showHistory();
  });
}

/** Undo (or redo) of the last stroke: its cells set back one by one. */
function undoRedo(redo) {
  if (stroke) return;
  const changes = redo ? edits.redo() : edits.undo();
  showHistory();
  if (changes) edit('cells', { changes, map: snap.map }, refreshExpertPath);
}

/** A change of policy, corner rule or terrain, or Reset: made at once on a fresh worker if a
 * slow decision is running (the fresh worker takes the page's settings), else sent to the
 * worker behind what it is doing. */
async function setting(op, args, after) {
  // A new policy, corner rule or route goes on with the episode; new terrain and Reset start
  // afresh.
  if (await dropSlowDecision({ resume: RESUMING.has(op) })) after?.();
  else edit(op, args, after);
}

async function upload(file) {
  try {
    const got = await readUpload(file);
    if (got.scen !== undefined) {
      tasks.show(await tasks.fromFile(file.name, got.scen));
      say($('status'), `loaded ${file.name}`, 'ok');
    } else if (got.scenario !== undefined) await importScenario(got.scenario);
    else await loadOrThrow(got.source, file.name);
  } catch (e) {
    showError(`${file.name}: ${e.message} (the current map is unchanged)`);
  }
}

async function loadOrThrow(src, name) {
  if (!(await load(src))) throw new Error(lastLoadError);
  say($('status'), `loaded ${name}`, 'ok');
}

function currentScenario() {
  const s = snap.state;
  return scenarioJson({ width: s.width, height: s.height, cells, robot: s.agent, goal: s.goal, policy: $('policy').value, corner: $('corner').value, route: route.shared() });
}

async function importScenario(text) {
  const o = parseScenario(text);
  // The load takes the policy, corner rule and route from the page; they stay as they were if
  // it fails.
  const before = [$('policy').value, $('corner').value, $('route').checked, $('spacing').value];
  const restore = () => { [$('policy').value, $('corner').value, $('route').checked, $('spacing').value] = before; route.showMode(); };
  if (o.policy) $('policy').value = o.policy;
  if (o.corner) $('corner').value = o.corner;
  if (o.route !== undefined) {
    $('route').checked = o.route !== null;
    if (o.route !== null) $('spacing').value = o.route;
    route.showMode();
  }
  if (!(await load({ kind: 'movingai', text: toMovingAi(o.width, o.height, o.cells) }, { robot: o.robot, goal: o.goal }))) {
    restore();
    throw new Error(lastLoadError);
  }
  route.keep();
  say($('status'), 'scenario imported', 'ok');
}

async function main() {
  const missing = unsupported();
  if (missing) throw new Error(missing);
  channels = channelCanvases($('channels'));
  await maps.fill(call);
  $('map').onchange = () => maps.pick();
  // The size and seed as typed, refused with the field's range (the size field's min and max).
  $('generate').onclick = async () => {
    const size = $('gen-size');
    const n = typedWhole(size, 'size', Number(size.min), Number(size.max)), seed = typedWhole($('gen-seed'), 'seed', 0, MAX_SEED);
    const error = n.error ?? seed.error;
    if (error) return showError(`${error} (the map is unchanged)`);
    if (await load({ kind: 'generate', map: $('gen-kind').value, width: n.value, height: n.value, seed: seed.value })) setPlaying(true);
  };
  // (Clear, Export and Copy link wait for the first map: before it there is nothing to take.)
  $('clear').onclick = () => {
    if (!snap) return;
    const s = snap.state;
    load({ kind: 'movingai', text: toMovingAi(s.width, s.height, new Uint8Array(s.width * s.height)) }, { robot: s.agent, goal: s.goal }, { keepScenarios: true });
  };
  $('upload').onchange = (e) => { const f = e.target.files[0]; if (f) upload(f); e.target.value = ''; };
  $('policy').onchange = () => setting('policy', { name: $('policy').value }, resetTiming);
  $('weights-file').onchange = (e) => { const f = Array.from(e.target.files); e.target.value = ''; if (f.length) weights.load(f); };
  $('weights-shipped').onclick = () => weights.useShipped();
  $('show-expert').onchange = refreshExpertPath;
  $('unknown').onchange = () => setting('unknown', { on: $('unknown').checked }, () => { view.resetVisits(); refreshOptimal(); setPlaying(true); });
  $('corner').onchange = () => setting('corner', { name: $('corner').value }, refreshOptimal);
  $('route').onchange = () => { route.showMode(); setting('route', route.setting()); };
  $('spacing').onchange = setSpacing;
  const taskSettings = () => ({ corner: $('corner').value, route: route.setting(), unknown: $('unknown').checked, weights: workerWeights() });
  $('compare').onclick = () => { if (snap) comparePolicies(() => episodeTask(() => call('movingai'), () => [snap, cells], taskSettings()), showError); };
  $('play').onclick = () => setPlaying(!playing);
  $('step').onclick = () => { setPlaying(false); step(); };
  $('reset').onclick = () => setting('reset', {}, () => { view.resetVisits(); refreshOptimal(); setPlaying(true); });
  $('speed').oninput = () => { $('speed-v').textContent = $('speed').value; };
  $('export').onclick = () => { if (snap) download('goselo-scenario.json', currentScenario()); };
  $('share').onclick = async () => {
    if (!snap) return;
    const url = location.href.split('#')[0] + toUrlHash(currentScenario());
    history.replaceState(null, '', url);
    try { await navigator.clipboard.writeText(url); say($('status'), 'link copied', 'ok'); } catch { say($('status'), 'link in the address bar', 'ok'); }
  };
  $('undo').onclick = () => undoRedo(false);
  $('redo').onclick = () => undoRedo(true);
  showHistory();
  attachKeys({ undoRedo, hasScenarios: () => Boolean(tasks.scens) });
  window.addEventListener('resize', () => view.resize());
  $('error').onclick = () => { $('error').hidden = true; };
  attachInput($('world'), {
    cellAt: (e) => view.cellAt(e),
    hit: (c) => {
      const s = snap?.state;
      if (!s) return null;
      const near = (p) => Math.max(Math.abs(c.x - p.x), Math.abs(c.y - p.y)) <= Math.max(1, Math.round(s.width / 64));
      return near(s.goal) ? 'goal' : near(s.agent) ? 'robot' : null;
    },
    paint: (cs, r, wall) => {
      if (!snap) return; // (before the first map)
      // A stroke is aimed at the map it began on: all of it is dropped if a load replaced it.
      const done = edit('paint', { cells: cs, radius: r, wall, map: stroke?.map ?? snap.map }, refreshExpertPath);
      stroke?.calls.push(done);
    },
    strokeStart: () => { stroke = cells ? { before: cells.slice(), calls: [], map: snap.map } : null; },
    strokeEnd: endStroke,
    // The goal or the robot to the last free cell the pointer passed (none: it stays).
    moveGoal: (cs) => onFree(cs, (c) => call('goal', { ...c, map: snap.map }).then(() => { view.resetVisits(); tasks.left(); refreshOptimal(); setPlaying(true); })),
    moveRobot: (cs) => onFree(cs, (c) => call('robot', { ...c, map: snap.map }).then(() => { prev = null; view.resetVisits(); tasks.left(); refreshOptimal(); })),
    brush: () => Number($('brush').value),
    tool: () => document.querySelector('input[name=tool]:checked').value,
  });
  let shared = null, damaged = null;
  try { shared = fromUrlHash(location.hash); } catch (e) { damaged = e; }
  if (shared) {
    try { await importScenario(shared); } catch (e) { await load(source); showError(`The link's scenario: ${e.message}`); }
  } else {
    await load(source);
    const record = keeper.saved();
    const was = $('unknown').checked;
    const restore = (r) => { $('unknown').checked = r.unknown; return importScenario(r.scenario).catch((e) => { $('unknown').checked = was; showError(`The kept world: ${e.message}`); }); };
    if (record) kept = offer(keeper, record, restore);
    if (damaged) showError(`The link's scenario: ${damaged.message}`);
  }
  document.body.dataset.ready = '1';
  window.goselo = { call, get snap() { return snap; }, get known() { return known; }, view, setPlaying, worker, keeper };
  requestAnimationFrame(frame);
}

main().catch((e) => showError(`Failed to start: ${e.message ?? e}`));
