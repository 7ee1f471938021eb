// Drives a robot to the goal on a MovingAI map with the GOSELO CNN, from the npm package.
// Usage: node drive.mjs [--pure] [--weights FILE.bin] path/to/map.map [policy] [path/to/file.scen [n]]
// (with a MovingAI scenario file, its n-th scenario, 1 by default, is the task; --weights: the
// CNN's weights from `goselo train`, with the card FILE.json beside them when there is one;
// --pure: the paper's pure mode, the policy driving for the goal, not between waypoints).
// In this folder, after `bash scripts/build-wasm.sh` and `npm install` (package.json takes the
// package from ../../pkg): node drive.mjs ../../www/maps/arena.map
import { readFileSync, existsSync } from 'node:fs';
import { Navigator } from 'goselo';

// A file that cannot be read, a bad map or a policy the package does not have: its reason.
process.on('uncaughtException', (e) => { console.error(`drive.mjs: ${e.message}`); process.exit(2); });

const args = process.argv.slice(2);
const p = args.indexOf('--pure');
if (p >= 0) args.splice(p, 1);
const w = args.indexOf('--weights');
const weightsFile = w >= 0 ? args.splice(w, 2)[1] : null;
const [file, policy = 'cnn', scenFile, n = '1'] = args;
if (!file || (w >= 0 && !weightsFile)) { console.error('usage: node drive.mjs [--pure] [--weights FILE.bin] map.map [cnn|vin|expert|greedy] [file.scen [n]]'); process.exit(2); }
const nav = Navigator.fromMovingAi(readFileSync(file, 'utf8'));
if (p >= 0) nav.setRoute(false);
let weights;
if (weightsFile) {
  const card = weightsFile.replace(/\.bin$/i, '.json');
  try {
    const parameters = nav.setWeights(readFileSync(weightsFile), existsSync(card) && card !== weightsFile ? readFileSync(card, 'utf8') : undefined);
    weights = `${weightsFile} (${parameters} parameters)`;
  } catch (e) {
    console.error(`${weightsFile}: ${e.message}`);
    process.exit(2);
  }
}
nav.setPolicy(policy);
let scenario = null;
if (scenFile) {
  const list = Navigator.parseScenarios(readFileSync(scenFile, 'utf8'));
  scenario = list[Number(n) - 1];
  if (!scenario) { console.error(`${scenFile} has ${list.length} scenarios, not a number ${n}`); process.exit(2); }
  nav.setTask(scenario.start.x, scenario.start.y, scenario.goal.x, scenario.goal.y);
}
const start = nav.state();
const optimal = nav.expertPath().length / 2 - 1;
const budget = 2 * Math.max(1, optimal);
let s = start;
for (let i = 0; i < budget && s.status !== 'arrived' && s.status !== 'boxed'; i++) {
  nav.step();
  s = nav.state();
}
console.log(JSON.stringify({
  map: file, policy, route: s.route, ...(weights && { weights }), start: start.agent, goal: s.goal, status: s.status,
  steps: s.steps, pathLength: Number(s.pathLength.toFixed(3)), optimalMoves: optimal,
  ...(scenario && { scenario: Number(n), optimalByFile: scenario.optimal }),
}));
process.exit(s.status === 'arrived' ? 0 : 1);
