// Runs every policy of the npm package on one MovingAI map's far-apart task and prints the
// comparison (reached, path length, ratio to optimal, ms per decision) as JSON lines.
// Usage: node compare.mjs path/to/map.map [budget] (in this folder after `npm install`, as
// drive.mjs)
import { readFileSync } from 'node:fs';
import { Navigator } from 'goselo';

process.on('uncaughtException', (e) => { console.error(`compare.mjs: ${e.message}`); process.exit(2); });

const [file, budget = '2'] = process.argv.slice(2);
if (!file) { console.error('usage: node compare.mjs map.map [budget]'); process.exit(2); }
const nav = Navigator.fromMovingAi(readFileSync(file, 'utf8'));
for (const r of nav.compare([], Number(budget))) console.log(JSON.stringify(r));
