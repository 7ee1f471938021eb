// A/B timing of wasm builds under node: what the page asks after the goal is dragged (the
// optimal length, the step budget and the expert's path, which share one cost-to-go field of
// the whole map, made anew for each goal) on VIN-style maps of 128², 512², 1024² and 2048².
// Each build is loaded in the same process and the builds run in turn per size, as in
// scripts/bench-ab.mjs.
// Usage: node scripts/bench-goal.mjs DIR [DIR...] (package folders, e.g. pkg and an older copy).
import { performance } from 'node:perf_hooks';
import { loadBuilds, median } from './ab-builds.mjs';

const { dirs, builds } = await loadBuilds('bench-goal.mjs');
console.log('median ms of the three calls after a goal move, VIN-style map of seed 42, corner cutting');
for (const n of [128, 512, 1024, 2048]) {
  const moves = n >= 1024 ? 5 : 15;
  const row = builds.map((m) => {
    const nav = m.Navigator.generate('vin', n, n, 42);
    nav.setCornerRule('cut');
    const times = [];
    for (let i = 0; i < moves; i++) {
      nav.randomGoal(1000 + i); // the same goals in every build
      const t = performance.now();
      nav.optimalLength();
      nav.budgetSteps(2);
      nav.expertPath();
      times.push(performance.now() - t);
    }
    nav.free();
    return median(times).toFixed(2);
  });
  console.log(`${String(n).padStart(5)}²  ${dirs.map((d, k) => `${d}: ${row[k]}`).join(' | ')}`);
}
