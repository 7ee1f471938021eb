// Side-by-side comparison of the page's policies on the current task. It runs in a worker of
// its own (a second instance of worker.js), so the robot keeps driving meanwhile.

import { say } from './ui.js';

const LABELS = { cnn: 'GOSELO', vin: 'VIN', expert: 'Expert', greedy: 'Greedy' };
const ms = (v) => v.toFixed(v < 0.1 ? 3 : v < 100 ? 2 : 0);

let worker = null, seq = 0;
const pending = new Map();

function call(op, args) {
  if (!worker) {
    worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
    worker.onmessage = ({ data }) => {
      const p = pending.get(data.id);
      pending.delete(data.id);
      if (data.ok) p?.ok(data.result); else p?.fail(new Error(data.error));
    };
    worker.onerror = (e) => {
      for (const p of pending.values()) p.fail(new Error(`the comparison worker failed: ${e.message}`));
      pending.clear();
      worker = null;
    };
  }
  const id = ++seq;
  worker.postMessage({ id, op, args });
  return new Promise((ok, fail) => pending.set(id, { ok, fail }));
}

/** Stops a running comparison: its worker is dropped (the next comparison starts another);
 * the pending call rejects with "stopped". */
export function stopComparison() {
  if (!worker) return;
  worker.terminate();
  worker = null;
  for (const p of pending.values()) p.fail(new Error('stopped'));
  pending.clear();
}

/** The policies compared, fastest first: VIN plans over the whole map (about 13 s at 512²). */
export const POLICIES = ['cnn', 'expert', 'greedy', 'vin'];

/**
 * Runs every policy of POLICIES on `task` ({ text: MovingAI map, robot, goal, corner, route:
 * { on, spacing }, unknown, budget, weights: the CNN's when not the shipped ones }), a fresh robot each from
 * `task.robot`, one after another; calls `progress(runs, next)` before each (`next`: the
 * label of the policy about to run) and after the last (`next` null). Resolves to the
 * Navigator.compare records.
 */
export async function compareTask(task, progress = () => {}) {
  await call('load', {
    source: { kind: 'movingai', text: task.text }, policy: 'expert',
    robot: task.robot, goal: task.goal, corner: task.corner, route: task.route, unknown: task.unknown, weights: task.weights,
  });
  const runs = [];
  for (const p of POLICIES) {
    progress(runs, LABELS[p]);
    runs.push(...(await call('compare', { policies: [p], budget: task.budget ?? 2 })));
  }
  progress(runs, null);
  return runs;
}

/** The comparison as a table: one row per policy. */
export function showComparison(table, runs, task) {
  const cell = (v) => `<td>${v}</td>`;
  const rows = runs.map((r) => `<tr data-policy="${r.policy}"><th scope="row">${LABELS[r.policy] ?? r.policy}</th>${[
    r.reached ? `yes, ${r.steps}` : 'no',
    r.pathLength.toFixed(1),
    r.pathRatio == null ? '–' : r.pathRatio.toFixed(3),
    ms(r.medianMsPerDecision),
    ms(r.totalMs),
  ].map(cell).join('')}</tr>`);
  const [optimal, budget] = runs.length ? [runs[0].optimal.toFixed(1), runs[0].budgetSteps] : ['–', '–'];
  const route = task.route?.on ? `, route-guided (waypoints every ${task.route.spacing} cells)` : task.route ? ", the paper's pure mode" : '';
  table.innerHTML = `<caption>(${task.robot.x}, ${task.robot.y}) → (${task.goal.x}, ${task.goal.y}): optimal ${optimal}, at most ${budget} moves${route}${task.unknown ? ', unknown terrain' : ''}</caption>`
    + '<thead><tr><th>policy</th><th>reached</th><th>length</th><th>ratio</th><th title="median per decision">ms/step</th><th title="all decisions together">ms total</th></tr></thead>'
    + `<tbody>${rows.join('')}</tbody>`;
  table.hidden = false;
}

const $ = (id) => document.getElementById(id);
let comparing = false;

/** This episode's task, from where it started, as the comparison runs it: the map's text
 * from `text()`, then the robot's start and the goal from the snapshot that came with it
 * (`now()` gives [snapshot, cells]: the same map, even when a load waited in the worker
 * ahead of the call), with the page's `settings`. */
export async function episodeTask(text, now, settings) {
  const mapText = await text();
  const [snap, cells] = now();
  const s = snap.state;
  const task = { text: mapText, robot: { x: snap.path[0], y: snap.path[1] }, goal: s.goal, ...settings };
  if (cells[task.robot.y * s.width + task.robot.x]) {
    throw new Error(`this episode's start (${task.robot.x}, ${task.robot.y}) has been painted over since; Reset starts an episode where the robot stands`);
  }
  return task;
}

/** Runs every policy on the task `taskNow()` resolves to and shows the table; while it runs,
 * the Compare button stops it. `showError(text)` says why it could not run. */
export async function comparePolicies(taskNow, showError) {
  const button = $('compare');
  if (comparing) { stopComparison(); return; }
  comparing = true;
  button.textContent = 'Stop';
  $('comparison').hidden = true;
  $('comparison').replaceChildren();
  say($('compare-status'), 'running…');
  try {
    const task = await taskNow();
    await compareTask(task, (runs, next) => {
      if (runs.length) showComparison($('comparison'), runs, task);
      say($('compare-status'), next ? `running ${next}…` : '');
    });
  } catch (e) {
    if (e.message === 'stopped') say($('compare-status'), 'stopped');
    else { say($('compare-status'), ''); showError(`Could not compare: ${e.message}`); }
  } finally {
    comparing = false;
    button.textContent = 'Compare policies';
  }
}
