// The npm package where JavaScript developers use it, each from the packed tarball installed
// in a fresh folder: node as an ES module and through CommonJS `require`, a plain browser page,
// and a Vite build (Vite from the npm registry, its build run for real). Each drives a robot
// to its goal.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, writeFileSync, readFileSync, existsSync, readdirSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { tmpdir } from 'node:os';
import { join, extname, normalize } from 'node:path';
import { chromium } from 'playwright-core';
import { CHROMIUM_ARGS } from './helpers.mjs';

const root = new URL('../../', import.meta.url).pathname;
let tarball, browser;

before(async () => {
  const dir = mkdtempSync(join(tmpdir(), 'goselo-pack-'));
  const out = execFileSync('npm', ['pack', '--pack-destination', dir, '--json'], { cwd: join(root, 'pkg') }).toString();
  tarball = join(dir, JSON.parse(out)[0].filename);
  browser = await chromium.launch({ executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', args: CHROMIUM_ARGS });
});
after(async () => { await browser?.close(); });

/** A fresh folder with the tarball (and `extra` packages from the registry) installed. */
function project(extra = [], offline = true) {
  const dir = mkdtempSync(join(tmpdir(), 'goselo-use-'));
  writeFileSync(join(dir, 'package.json'), '{"name":"t","private":true,"type":"module"}');
  execFileSync('npm', ['install', '--no-audit', '--no-fund', ...(offline ? ['--offline'] : []), tarball, ...extra], { cwd: dir, stdio: 'pipe' });
  return dir;
}

/** Drives the built-in map's robot to its goal: the code every setting runs. */
const DRIVE = `
const nav = Navigator.fromBuiltin('default');
let s = nav.state();
for (let i = 0; i < 5000 && s.status !== 'arrived'; i++) { nav.step(); s = nav.state(); }
const result = { status: s.status, steps: s.steps };`;

const TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.wasm': 'application/wasm', '.json': 'application/json' };

/** Serves `dir` over HTTP (the wasm with its type, as browsers require for streaming). */
function serveDir(dir) {
  const server = createServer((req, res) => {
    const path = normalize(decodeURIComponent(new URL(req.url, 'http://x').pathname)).replace(/^(\.\.[/\\])+/, '');
    const file = join(dir, path.endsWith('/') ? `${path}index.html` : path);
    if (!existsSync(file)) { res.writeHead(404); res.end(); return; }
    res.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream' });
    res.end(readFileSync(file));
  });
  return new Promise((ok) => server.listen(0, '127.0.0.1', () => ok(server)));
}

/** Opens `url` and resolves to the result the page writes into `data-result`. */
async function resultOf(url) {
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.goto(url);
  await page.waitForSelector('body[data-result]', { state: 'attached', timeout: 30000 });
  const result = JSON.parse(await page.getAttribute('body', 'data-result'));
  await page.close();
  assert.deepEqual(errors, []);
  return result;
}

test('node: import { Navigator } from "goselo" with nothing to initialise, and require("goselo")', () => {
  const dir = project();
  writeFileSync(join(dir, 'esm.mjs'), `import { Navigator } from 'goselo';${DRIVE}\nconsole.log(JSON.stringify(result));`);
  const esm = JSON.parse(execFileSync('node', ['esm.mjs'], { cwd: dir }).toString());
  assert.equal(esm.status, 'arrived');
  // Code written for the browser runs too: init() returns the module compiled at import.
  writeFileSync(join(dir, 'init.mjs'), `import init, { Navigator } from 'goselo';\nawait init();${DRIVE}\nconsole.log(JSON.stringify(result));`);
  assert.deepEqual(JSON.parse(execFileSync('node', ['init.mjs'], { cwd: dir }).toString()), esm);
  // CommonJS, where node can require an ES module (20.19, 22.12 or newer).
  const [major, minor] = process.versions.node.split('.').map(Number);
  if (major > 22 || (major === 22 && minor >= 12) || (major === 20 && minor >= 19)) {
    writeFileSync(join(dir, 'cjs.cjs'), `const { Navigator } = require('goselo');${DRIVE}\nconsole.log(JSON.stringify(result));`);
    assert.deepEqual(JSON.parse(execFileSync('node', ['cjs.cjs'], { cwd: dir, stdio: ['ignore', 'pipe', 'ignore'] }).toString()), esm);
  }
});

test('a plain browser page: import init from the installed package, await init(), drive', async () => {
  const dir = project();
  writeFileSync(join(dir, 'index.html'), `<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,"><script type="module">
import init, { Navigator } from './node_modules/goselo/goselo.js';
await init();${DRIVE}
document.body.dataset.result = JSON.stringify(result);
</script>`);
  const server = await serveDir(dir);
  const result = await resultOf(`http://127.0.0.1:${server.address().port}/`);
  server.close();
  assert.equal(result.status, 'arrived');
});

test('a Vite build (Vite from the npm registry, no configuration) drives the robot in the browser', async () => {
  const dir = project(['vite@6'], false);
  writeFileSync(join(dir, 'index.html'), '<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,"><script type="module" src="/main.js"></script>');
  // (init() then the rest, not a top-level await: Vite's default targets predate it.)
  writeFileSync(join(dir, 'main.js'), `import init, { Navigator } from 'goselo';\ninit().then(() => {${DRIVE}\ndocument.body.dataset.result = JSON.stringify(result);\n});\n`);
  // The emitted files are read from dist/, not from the log: Vite colours its log
  // whenever the environment asks for colour (FORCE_COLOR), even into a pipe.
  const log = execFileSync('npx', ['vite', 'build'], { cwd: dir, stdio: 'pipe' }).toString();
  const assets = join(dir, 'dist', 'assets');
  const wasm = existsSync(assets) && readdirSync(assets).find((f) => /^goselo_bg-[\w-]+\.wasm$/.test(f));
  assert.ok(wasm, `the build emits the module as an asset:\n${log}`);
  console.log(`vite build: the module ${wasm}, ${statSync(join(assets, wasm)).size} bytes`);
  const server = await serveDir(join(dir, 'dist'));
  const result = await resultOf(`http://127.0.0.1:${server.address().port}/`);
  server.close();
  assert.equal(result.status, 'arrived');
});
