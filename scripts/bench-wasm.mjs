// Benchmark of the wasm build under node: median time of one GOSELO encoding and one expert
// replan (Dijkstra over the whole map + path) on generated maps. Needs pkg/ (scripts/build-wasm.sh).
import { readFile } from 'node:fs/promises';
import { performance } from 'node:perf_hooks';
import { initSync, Navigator } from '../pkg/goselo.js';

initSync({ module: await readFile(new URL('../pkg/goselo_bg.wasm', import.meta.url)) });

const sizes = (process.argv[2] ?? '32,128,512,1024').split(',').map(Number);
const median = (xs) => xs.sort((a, b) => a - b)[xs.length >> 1];
const time = (f) => { const t = performance.now(); f(); return performance.now() - t; };

console.log('wasm in node', process.version, '(encoding side', Navigator.fromBuiltin('vin16').encodingSize() + ')');
console.log('   map   encode µs   replan µs');
for (const n of sizes) {
  const nav = Navigator.generate('vin', n, n, 42);
  for (let i = 0; i < 20; i++) nav.encoding(); // warm up
  const enc = median(Array.from({ length: 200 }, () => time(() => nav.encoding())));
  const reps = n >= 512 ? 5 : 30;
  const replan = median(Array.from({ length: reps }, () => time(() => nav.expertPath())));
  console.log(`${String(n).padStart(5)}² ${(enc * 1000).toFixed(1).padStart(11)} ${(replan * 1000).toFixed(0).padStart(11)}`);
  nav.free();
}

// One decision (encode + CNN + forced avoidance + move) with the shipped network.
console.log('\ndecision with the GOSELO CNN (median of 300 steps)');
for (const n of sizes) {
  const nav = Navigator.generate('vin', n, n, 42);
  nav.setPolicy('cnn');
  const start = nav.state().agent;
  const times = [];
  for (let i = 0; i < 320; i++) {
    const t = performance.now();
    const r = nav.step();
    if (i >= 20) times.push(performance.now() - t);
    if (r.status === 'arrived' || r.status === 'boxed') nav.setRobot(start.x, start.y);
  }
  console.log(`${String(n).padStart(5)}²   ${median(times).toFixed(3)} ms`);
  nav.free();
}
