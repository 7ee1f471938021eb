// A/B timing of wasm builds under node: a step right after a paint (the navigator floods the
// map again to know whether the goal can still be reached) against a step without one, on
// VIN-style maps of 128², 512² and 1024² (corner cutting, the CNN policy). Each build is loaded
// in the same process and the builds run in turn per size, as in scripts/bench-ab.mjs.
// Usage: node scripts/bench-edit.mjs DIR [DIR...] (package folders, e.g. pkg and an older copy).
import { performance } from 'node:perf_hooks';
import { loadBuilds, median } from './ab-builds.mjs';

const { dirs, builds } = await loadBuilds('bench-edit.mjs');
const EDITS = 60;
console.log(`median ms over ${EDITS} edits (a disc of radius 2 painted or erased, in turn), VIN-style map of seed 42`);
for (const n of [128, 512, 1024]) {
  const row = builds.map((m) => {
    const nav = m.Navigator.generate('vin', n, n, 42);
    nav.setCornerRule('cut');
    nav.setPolicy('cnn');
    const start = nav.state().agent;
    const plain = [], after = [];
    const timedStep = (into) => {
      const t = performance.now();
      const r = nav.step();
      into.push(performance.now() - t);
      if (r.status === 'arrived' || r.status === 'boxed') nav.setRobot(start.x, start.y);
    };
    for (let i = 0; i < EDITS; i++) {
      timedStep(plain);
      nav.paint(3 + (i * 7) % (n - 6), 3 + (i * 13) % (n - 6), 2, i % 2 === 0);
      timedStep(after);
    }
    nav.free();
    return `step ${median(plain).toFixed(3)}, after a paint ${median(after).toFixed(3)}`;
  });
  console.log(`${String(n).padStart(5)}²  ${dirs.map((d, k) => `${d}: ${row[k]}`).join(' | ')}`);
}
