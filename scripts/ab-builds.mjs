// What the A/B benchmarks (scripts/bench-ab.mjs, scripts/bench-edit.mjs) share: the package
// folders named on the command line, each loaded into this one node process, and the median.
import { readFile } from 'node:fs/promises';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

/** The folders named after the script and their loaded modules; exits with the usage line
 * when none is named. */
export async function loadBuilds(script) {
  const dirs = process.argv.slice(2);
  if (dirs.length === 0) {
    console.error(`usage: node scripts/${script} DIR [DIR...]`);
    process.exit(2);
  }
  const builds = [];
  for (const d of dirs) {
    const m = await import(pathToFileURL(resolve(d, 'goselo.js')).href);
    m.initSync({ module: await readFile(resolve(d, 'goselo_bg.wasm')) });
    builds.push(m);
  }
  return { dirs, builds };
}

export const median = (xs) => [...xs].sort((a, b) => a - b)[xs.length >> 1];
