// A/B timing of wasm builds under node: one decision (`Navigator.step()` with the CNN) and one
// encoding, every build loaded in the same process and run in alternating blocks, so that a
// change of the machine's speed (here it varies by 2-3 times from minute to minute) hits each
// build alike. Usage: node scripts/bench-ab.mjs DIR [DIR...] (each a package folder as
// scripts/build-wasm.sh writes it, e.g. pkg and a copy of an older pkg).
import { performance } from 'node:perf_hooks';
import { loadBuilds, median } from './ab-builds.mjs';

const { dirs, builds } = await loadBuilds('bench-ab.mjs');
const ROUNDS = 30, STEPS = 12, ENCODINGS = 6;
console.log(`median ms over ${(ROUNDS - 1) * STEPS} decisions and ${(ROUNDS - 1) * ENCODINGS} encodings, VIN-style map of seed 42`);
for (const n of [32, 128, 512]) {
  const navs = builds.map((m) => {
    const nav = m.Navigator.generate('vin', n, n, 42);
    nav.setCornerRule('cut');
    nav.setPolicy('cnn');
    return nav;
  });
  const starts = navs.map((nav) => nav.state().agent);
  const steps = navs.map(() => []), encodings = navs.map(() => []);
  for (let round = 0; round < ROUNDS; round++) {
    navs.forEach((nav, k) => {
      for (let i = 0; i < STEPS; i++) {
        const t = performance.now();
        const r = nav.step();
        if (round > 0) steps[k].push(performance.now() - t);
        if (r.status === 'arrived' || r.status === 'boxed') nav.setRobot(starts[k].x, starts[k].y);
      }
      for (let i = 0; i < ENCODINGS; i++) {
        const t = performance.now();
        nav.encoding();
        if (round > 0) encodings[k].push(performance.now() - t);
      }
    });
  }
  const row = dirs.map((d, k) => `${d}: decision ${median(steps[k]).toFixed(3)}, encoding ${median(encodings[k]).toFixed(3)}`);
  console.log(`${String(n).padStart(5)}²  ${row.join(' | ')}`);
  navs.forEach((nav) => nav.free());
}
