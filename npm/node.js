// The package's entry in node ("exports" condition "node"): the module is compiled from the
// goselo_bg.wasm beside this file when it is imported, so that `import { Navigator } from
// 'goselo'` works with no bytes read by hand. init() and initSync() stay callable: the module
// is there already, and they return it.
import { readFileSync } from 'node:fs';
import { initSync } from './goselo.js';

initSync({ module: readFileSync(new URL('./goselo_bg.wasm', import.meta.url)) });

export * from './goselo.js';
export { default } from './goselo.js';
