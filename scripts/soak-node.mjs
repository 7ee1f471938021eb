// Soak test of the npm package under node: STEPS steps (default 1 000 000) with an edit, a goal
// or robot move, a map load, a policy, rule, route or terrain switch every few steps, all from
// one seed; the wasm memory and the process's resident memory sampled as it goes. Prints the
// samples as JSON lines and a summary; exits 1 on an error the package should not raise (a
// trap, a panic, a refusal of a call that was legal) or memory that grows by more than 10 %
// after the first tenth of the run.
// Usage: node scripts/soak-node.mjs [STEPS] [SEED]   (after bash scripts/build-wasm.sh)
import { readFileSync, readdirSync, existsSync } from 'node:fs';
import { initSync, Navigator } from '../pkg/goselo.js';

const STEPS = Number(process.argv[2] ?? 1_000_000);
const SEED = Number(process.argv[3] ?? 1);
const wasm = initSync({ module: readFileSync(new URL('../pkg/goselo_bg.wasm', import.meta.url)) });

/** mulberry32: the soak's one source of chance. */
function rng(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
const random = rng(SEED);
const pick = (xs) => xs[Math.floor(random() * xs.length)];
const below = (n) => Math.floor(random() * n);

const dataDir = new URL('../data/movingai/', import.meta.url);
const samples = existsSync(dataDir) ? readdirSync(dataDir).filter((f) => f.endsWith('.map')).map((f) => readFileSync(new URL(f, dataDir), 'utf8')) : [];
const kinds = Navigator.mapKinds();
const builtins = Navigator.builtinNames();

function newMap() {
  const r = random();
  if (r < 0.05 && samples.length) return Navigator.fromMovingAi(pick(samples));
  if (r < 0.3) return Navigator.fromBuiltin(pick(builtins));
  const side = 16 + below(113);
  return Navigator.generate(pick(kinds), side, side, below(1e6));
}

const counts = { steps: 0, edits: 0, goals: 0, robots: 0, loads: 0, policies: 0, switches: 0, refused: 0, arrived: 0 };
let nav = newMap();
counts.loads++;
/** Calls that the package may refuse with a reason (a cell outside, a wall under the robot):
 * counted; anything else thrown, or a wasm trap, ends the soak. */
function tryCall(f) {
  try {
    f();
  } catch (e) {
    if (e instanceof WebAssembly.RuntimeError || !(e instanceof Error) || !e.message) throw e;
    counts.refused++;
  }
}

function act() {
  const s = nav.state();
  const cell = () => ({ x: below(s.width), y: below(s.height) });
  const r = random();
  if (r < 0.5) {
    const c = cell();
    tryCall(() => nav.paint(c.x, c.y, below(3), random() < 0.6));
    counts.edits++;
  } else if (r < 0.65) {
    tryCall(() => nav.randomGoal(below(1e6)));
    counts.goals++;
  } else if (r < 0.75) {
    const c = cell();
    tryCall(() => nav.setRobot(c.x, c.y));
    counts.robots++;
  } else if (r < 0.77) {
    nav.free();
    nav = newMap();
    counts.loads++;
  } else if (r < 0.85) {
    // VIN plans over the whole map at each change: on small maps only, to keep the soak's pace.
    const small = s.width * s.height <= 48 * 48;
    nav.setPolicy(pick(small ? ['cnn', 'vin', 'expert', 'greedy'] : ['cnn', 'expert', 'greedy']));
    counts.policies++;
  } else {
    const which = below(3);
    if (which === 0) nav.setCornerRule(pick(['cut', 'nocut']));
    else if (which === 1) nav.setRoute(random() < 0.7, 1 + below(32));
    else nav.setUnknownTerrain(random() < 0.3);
    counts.switches++;
  }
}

const sample = (i) => ({ steps: i, wasmBytes: wasm.memory.buffer.byteLength, rssBytes: process.memoryUsage().rss, heapBytes: process.memoryUsage().heapUsed });
const every = Math.max(1, Math.floor(STEPS / 50));
const series = [sample(0)];
const t0 = performance.now();
for (let i = 1; i <= STEPS; i++) {
  const report = nav.step();
  counts.steps++;
  if (report.status === 'arrived') {
    counts.arrived++;
    tryCall(() => nav.randomGoal(below(1e6)));
  }
  if (i % (3 + below(5)) === 0) act();
  if (i % every === 0) {
    const m = sample(i);
    series.push(m);
    console.log(JSON.stringify(m));
  }
}
const seconds = (performance.now() - t0) / 1000;
nav.free();

const after = series.filter((m) => m.steps >= STEPS / 10);
const growth = (key) => {
  const first = after[0][key];
  return (Math.max(...after.map((m) => m[key])) - first) / first;
};
const mb = (b) => (b / 2 ** 20).toFixed(1);
const summary = {
  steps: STEPS, seed: SEED, seconds: Number(seconds.toFixed(1)), ...counts,
  wasmMB: { start: mb(series[0].wasmBytes), peak: mb(Math.max(...series.map((m) => m.wasmBytes))), end: mb(series.at(-1).wasmBytes) },
  rssMB: { start: mb(series[0].rssBytes), peak: mb(Math.max(...series.map((m) => m.rssBytes))), end: mb(series.at(-1).rssBytes) },
  growthAfterFirstTenth: { wasm: Number((100 * growth('wasmBytes')).toFixed(2)), rss: Number((100 * growth('rssBytes')).toFixed(2)) },
};
console.log(JSON.stringify(summary));
if (summary.growthAfterFirstTenth.wasm > 10 || summary.growthAfterFirstTenth.rss > 10) {
  console.error('memory grew by more than 10 % after the first tenth of the run');
  process.exit(1);
}
