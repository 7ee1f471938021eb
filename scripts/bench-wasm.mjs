// Benchmark of the wasm build under node: median time of one GOSELO encoding and one expert
// replan (Dijkstra over the whole map + path) on generated maps; `--decisions`: one decision of
// each policy against the map's side; `--route`: route-guided GOSELO on the 512² sample maps,
// the route's upkeep and a re-route after an edit timed apart. Needs pkg/ (scripts/build-wasm.sh).
import { readFile } from 'node:fs/promises';
import { performance } from 'node:perf_hooks';
import { initSync, Navigator } from '../pkg/goselo.js';

initSync({ module: await readFile(new URL('../pkg/goselo_bg.wasm', import.meta.url)) });

const decisionsOnly = process.argv.includes('--decisions');
const routeOnly = process.argv.includes('--route');
const sizes = (process.argv.slice(2).find((a) => !a.startsWith('--')) ?? '32,128,512,1024').split(',').map(Number);
const median = (xs) => xs.sort((a, b) => a - b)[xs.length >> 1];
const time = (f) => { const t = performance.now(); f(); return performance.now() - t; };
/** The times of `n` steps after `warm` untimed ones, the robot back to `start` on arrival. */
function stepTimes(nav, start, warm, n) {
  const times = [];
  for (let i = 0; i < warm + n; i++) {
    const t = performance.now();
    const r = nav.step();
    if (i >= warm) times.push(performance.now() - t);
    if (r.status === 'arrived' || r.status === 'boxed') nav.setRobot(start.x, start.y);
  }
  return times;
}

if (routeOnly) {
  // Route-guided GOSELO (the default mode) on the 512² sample maps: one decision, and the
  // route's upkeep before it timed apart (updateRoute, which the step would do first), over
  // 300 steps of the file's longest task; then one route laid again after an edit that cuts it
  // (a wall on the next waypoint), 10 times.
  // Every map is measured twice and the second pass printed: V8 runs a wasm function first
  // as baseline code and compiles it optimised once it is hot, so a first pass times that.
  const dir = new URL('../www/maps/', import.meta.url);
  const names = ['8room_000.map', 'AR0011SR.map', 'maze512-32-0.map', 'random512-10-0.map'];
  const max = (xs) => Math.max(...xs);
  const measure = async (name) => {
    const nav = Navigator.fromMovingAi(await readFile(new URL(name, dir), 'utf8'));
    const tasks = Navigator.parseScenarios(await readFile(new URL(`${name}.scen`, dir), 'utf8'));
    const task = tasks.reduce((a, b) => (b.optimal > a.optimal ? b : a));
    nav.setTask(task.start.x, task.start.y, task.goal.x, task.goal.y);
    const decision = [], upkeep = [];
    for (let i = 0; i < 300; i++) {
      upkeep.push(time(() => nav.updateRoute()));
      let r;
      decision.push(time(() => { r = nav.step(); }));
      if (r.status === 'arrived' || r.status === 'boxed') nav.setRobot(task.start.x, task.start.y);
    }
    const reroute = [];
    // From the task's start again, the whole route ahead.
    nav.setRobot(task.start.x, task.start.y);
    nav.updateRoute();
    for (let k = 0; k < 10; k++) {
      const w = nav.state().waypoints;
      if (w.length < 2) break;
      nav.setCell(w[0].x, w[0].y, true);
      reroute.push(time(() => nav.updateRoute()));
    }
    nav.free();
    const mean = upkeep.reduce((a, b) => a + b, 0) / upkeep.length;
    return `${name.padStart(17)}  ${median(decision).toFixed(3).padStart(17)}  ${mean.toFixed(3).padStart(20)}  ${upkeep[0].toFixed(2).padStart(11)}  ${median(reroute).toFixed(2).padStart(30)}, ${max(reroute).toFixed(2)}`;
  };
  for (const name of names) await measure(name);
  console.log('wasm in node', process.version, ': route + GOSELO on 512² maps, ms (the second pass)');
  console.log('              map  decision (median)  upkeep (mean of 300)  first route  re-route after an edit (median, max)');
  for (const name of names) console.log(await measure(name));
  process.exit(0);
}

if (decisionsOnly) {
  // The scalability table: one decision of GOSELO (over 200 steps), and of VIN and the
  // expert right after a map edit (which makes them plan again), on VIN-style maps.
  console.log('wasm in node', process.version, ': one decision, median ms (VIN and expert: right after a map edit)');
  console.log('   map     GOSELO    unknown        VIN      K     expert');
  for (const n of sizes) {
    const nav = Navigator.generate('vin', n, n, 42);
    nav.setCornerRule('cut');
    nav.setRoute(false); // the paper's pure mode: the route's figures are --route's
    const start = nav.state().agent;
    // GOSELO over 200 steps (after 10 to warm up), back to the start on arrival; then the same
    // in unknown terrain (a laser scan first, what it finds into the known map).
    const goselo = stepTimes(nav, start, 10, 200);
    nav.setRobot(start.x, start.y);
    nav.setUnknownTerrain(true);
    const unknown = stepTimes(nav, start, 10, 200);
    nav.setRobot(start.x, start.y);
    nav.setUnknownTerrain(false);
    // A free cell far from the robot and the goal, toggled before each timed decision.
    const cells = nav.cells(), goal = nav.state().goal;
    let spare = null, best = -1;
    for (let i = 0; i < cells.length; i++) {
      if (cells[i]) continue;
      const x = i % n, y = Math.floor(i / n);
      const d = Math.min(Math.max(Math.abs(x - start.x), Math.abs(y - start.y)), Math.max(Math.abs(x - goal.x), Math.abs(y - goal.y)));
      if (d > best) { best = d; spare = { x, y }; }
    }
    const afterEdit = (policy, reps) => {
      nav.setPolicy(policy);
      return median(Array.from({ length: reps }, (_, k) => {
        nav.setCell(spare.x, spare.y, k % 2 === 0);
        return time(() => nav.step());
      }));
    };
    const [vinReps, expertReps] = n <= 128 ? [5, 30] : n <= 512 ? [2, 5] : [1, 3];
    const vin = afterEdit('vin', vinReps);
    const expert = afterEdit('expert', expertReps);
    const k = Math.max(10, Math.ceil((5 * n) / 4));
    console.log(`${String(n).padStart(5)}² ${median(goselo).toFixed(3).padStart(10)} ${median(unknown).toFixed(3).padStart(10)} ${vin.toFixed(1).padStart(10)} ${String(k).padStart(6)} ${expert.toFixed(2).padStart(10)}`);
    nav.free();
  }
  process.exit(0);
}

console.log('wasm in node', process.version, '(encoding side', Navigator.fromBuiltin('vin16').encodingSize() + ')');
console.log('   map   encode µs   replan µs');
for (const n of sizes) {
  const nav = Navigator.generate('vin', n, n, 42);
  for (let i = 0; i < 20; i++) nav.encoding(); // warm up
  const enc = median(Array.from({ length: 200 }, () => time(() => nav.encoding())));
  const reps = n >= 512 ? 5 : 30;
  // The navigator keeps the cost-to-go field until the map or the goal changes, so each
  // replan is timed right after a goal move.
  const replan = median(Array.from({ length: reps }, (_, r) => {
    nav.randomGoal(100 + r);
    return time(() => nav.expertPath());
  }));
  console.log(`${String(n).padStart(5)}² ${(enc * 1000).toFixed(1).padStart(11)} ${(replan * 1000).toFixed(0).padStart(11)}`);
  nav.free();
}

// One decision (encode + CNN + forced avoidance + move) with the shipped network.
console.log('\ndecision with the GOSELO CNN, pure mode (median of 300 steps)');
for (const n of sizes) {
  const nav = Navigator.generate('vin', n, n, 42);
  nav.setPolicy('cnn');
  nav.setRoute(false);
  const times = stepTimes(nav, nav.state().agent, 20, 300);
  console.log(`${String(n).padStart(5)}²   ${median(times).toFixed(3)} ms`);
  nav.free();
}
