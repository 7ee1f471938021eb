// Completes the package.json wasm-pack writes into pkg/: the node entry (npm/node.js, which
// compiles the module at import) beside the browser one, as conditional exports, and the
// module file itself as an export for those who load it by hand.
import { readFileSync, writeFileSync, copyFileSync } from 'node:fs';

const pkg = new URL('../pkg/', import.meta.url);
copyFileSync(new URL('../npm/node.js', import.meta.url), new URL('node.js', pkg));
const json = JSON.parse(readFileSync(new URL('package.json', pkg), 'utf8'));
json.files = [...new Set([...json.files, 'node.js'])];
json.exports = {
  '.': { types: './goselo.d.ts', node: './node.js', default: './goselo.js' },
  './goselo_bg.wasm': './goselo_bg.wasm',
  './package.json': './package.json',
};
json.engines = { node: '>=18' };
// (node.js compiles the module when imported.)
json.sideEffects = [...new Set([...(json.sideEffects ?? []), './node.js'])];
writeFileSync(new URL('package.json', pkg), `${JSON.stringify(json, null, 2)}\n`);
