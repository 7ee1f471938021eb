// End-to-end tests of the demo page in headless Chromium: the page: loading, driving, painting, dragging, undo, and what it shows.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import { start, open, state, path, cellPoint, waitFor, setSpeed, openMap, uploadText, drag, mapRows, OUT } from './helpers.mjs';
import { cellsAfter } from '../../www/input.js';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

test('the page loads with no console error; first interactive and bytes measured', async () => {
  const page = await env.browser.newPage({ viewport: { width: 1200, height: 900 } });
  const errors = [];
  // Bytes as sent (the server compresses as a static host does) and as decoded, of every
  // response finished before the robot's first step.
  let sent = 0, decoded = 0, first = false;
  const compressed = new Set();
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('requestfinished', async (r) => {
    if (first) return;
    const [sizes, response] = [await r.sizes(), await r.response()];
    sent += sizes.responseBodySize + sizes.responseHeadersSize;
    decoded += (await response.body()).length;
    if (response.headers()['content-encoding']) compressed.add(new URL(r.url()).pathname.split('/').pop());
  });
  const t0 = Date.now();
  await page.goto(env.url);
  await page.waitForSelector('body[data-ready="1"]', { timeout: 20000 });
  const firstInteractive = Date.now() - t0;
  await page.waitForFunction(() => window.goselo.snap.state.steps > 0, null, { timeout: 20000 });
  first = true;
  const firstStep = Date.now() - t0;
  console.log(`first interactive: ${firstInteractive} ms, first step ${firstStep} ms; before it: ${sent} bytes sent (${(sent / 1024).toFixed(0)} KiB), ${decoded} decoded`);
  assert.ok(compressed.has('goselo_bg.wasm') && compressed.has('main.js'), `sent compressed: ${[...compressed]}`);
  assert.ok(sent <= 600_000, `at most 600 KB before the first step, not ${sent} bytes`);
  await page.waitForTimeout(1500);
  await page.screenshot({ path: `${OUT}/page-loaded.png` });
  assert.deepEqual(errors, []);
  const s = await state(page);
  assert.equal(s.policy, 'cnn', 'the CNN drives by default');
  assert.ok(s.steps > 0, 'the robot drives');
  assert.equal(page.workers().length, 1, 'one decision worker: the one index.html started early');
  await page.close();
});

test('a click on the map, a button or a key before the first map has loaded does nothing', async () => {
  const page = await env.browser.newPage({ viewport: { width: 1200, height: 900 } });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  // The module held back for a second: the page is up, its map not yet.
  await page.route('**/pkg/goselo_bg.wasm', async (r) => { await new Promise((ok) => setTimeout(ok, 1000)); await r.continue(); });
  await page.goto(env.url);
  await page.waitForSelector('#world');
  const box = await page.locator('#world').boundingBox();
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.click(box.x + 10, box.y + 10, { button: 'right' });
  // And every button and key (the buttons work as soon as the page's script has run).
  for (const id of ['play', 'step', 'reset', 'random-goal', 'clear', 'export', 'share', 'compare']) {
    await page.evaluate((id) => document.getElementById(id).click(), id);
  }
  for (const key of [' ', 's', 'r', 'g', 'n', 'Control+z', 'Control+y']) await page.locator('h1').press(key);
  assert.equal(await page.evaluate(() => document.body.dataset.ready), undefined, 'clicked before the map');
  await page.waitForSelector('body[data-ready="1"]', { timeout: 20000 });
  await page.waitForTimeout(300);
  assert.equal(await page.isHidden('#error'), true, await page.textContent('#error'));
  assert.equal((await state(page)).mapVersion, 0, 'the map as it loaded');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a browser without WebAssembly SIMD is told so and nothing starts', async () => {
  const page = await env.browser.newPage();
  // This Chromium has SIMD: make the probe fail, as an older browser's would.
  await page.addInitScript(() => {
    const validate = WebAssembly.validate;
    WebAssembly.validate = (bytes) => (bytes.length < 40 ? false : validate(bytes));
  });
  await page.goto(env.url);
  await page.waitForSelector('#error:not([hidden])', { timeout: 20000 });
  assert.match(await page.textContent('#error'), /does not run WebAssembly SIMD.*Firefox 89/);
  assert.equal(await page.evaluate(() => document.body.dataset.ready), undefined, 'the page did not start');
  await page.close();
});

test('a page whose scripts cannot load says why: pkg/ or a module missing, or opened from a file', async () => {
  const page = await env.browser.newPage();
  await page.route('**/pkg/goselo.js', (r) => r.fulfill({ status: 404, body: 'not found' }));
  await page.goto(env.url);
  await page.waitForSelector('#error:not([hidden])', { timeout: 20000 });
  assert.equal(await page.textContent('#error'),
    'The decision worker failed: its scripts did not load (is pkg/ built? bash scripts/demo.sh builds it and serves the page)');
  await page.unroute('**/pkg/goselo.js');
  await page.route('**/www/ui.js', (r) => r.fulfill({ status: 404, body: 'not found' }));
  await page.goto(env.url);
  await page.waitForSelector('#error:not([hidden])', { timeout: 20000 });
  assert.equal(await page.textContent('#error'), "The page's scripts did not load: bash scripts/demo.sh builds and serves the page.");
  assert.equal(await page.textContent('#status'), 'not started');
  await page.goto(new URL('../../index.html', import.meta.url).href);
  await page.waitForSelector('#error:not([hidden])', { timeout: 20000 });
  assert.match(await page.textContent('#error'), /opened from a file.*only over HTTP: run bash scripts\/demo\.sh/);
  assert.equal(await page.textContent('#status'), 'not started');
  await page.close();
});

test('the robot reaches the goal on the default map', async () => {
  const { page, errors } = await open(env);
  await setSpeed(page, 60);
  const s = await waitFor(page, (s) => s.status === 'arrived', 40000);
  assert.deepEqual(s.agent, s.goal);
  await page.screenshot({ path: `${OUT}/default-arrived.png` });
  assert.deepEqual(errors, []);
  await page.close();
});

/** Paints, with the mouse, a wall of `half` cells either side of the route's next waypoint,
 * across the way from the robot to it, the robot paused meanwhile; returns the state before. */
async function wallAcrossRoute(page, half) {
  await page.evaluate(() => window.goselo.setPlaying(false));
  await page.waitForTimeout(300);
  const s = await state(page);
  const w = s.waypoints[0];
  // Across the robot's heading to the waypoint: along x when the way runs more up or down.
  const across = Math.abs(w.y - s.agent.y) >= Math.abs(w.x - s.agent.x);
  const clamp = (v, n) => Math.min(Math.max(v, 1), n - 2);
  const a = across ? [clamp(w.x - half, s.width), w.y] : [w.x, clamp(w.y - half, s.height)];
  const b = across ? [clamp(w.x + half, s.width), w.y] : [w.x, clamp(w.y + half, s.height)];
  await drag(page, await cellPoint(page, ...a), await cellPoint(page, ...b), 4 * half);
  await page.waitForFunction((v) => window.goselo.snap.state.mapVersion > v, s.mapVersion, { timeout: 5000 });
  return s;
}

test('a wall painted across the way on the default map is driven round in the default mode: GOSELO between waypoints', async () => {
  const { page, errors } = await open(env);
  const s0 = await waitFor(page, (s) => s.steps >= 2 && s.waypoints.length >= 2);
  assert.equal(s0.policy, 'cnn');
  assert.equal(s0.route, 16, 'route-guided by default');
  assert.equal(await page.textContent('#route-mode'), 'route-guided: the policy drives between waypoints');
  const walls = async () => (await mapRows(page)).join('').split('@').length;
  const unpainted = await walls();
  const before = await wallAcrossRoute(page, 4);
  const cut = await waitFor(page, (s) => s.mapVersion > before.mapVersion);
  assert.ok((await walls()) - unpainted >= 9, 'a wall of nine cells or more');
  assert.equal(cut.status, 'moving', 'the goal is still reachable');
  assert.notDeepEqual(cut.waypoints[0], before.waypoints[0], 'the route laid again round the wall');
  await page.screenshot({ path: `${OUT}/wall-route.png` });
  await page.evaluate(() => window.goselo.setPlaying(true));
  await setSpeed(page, 60);
  const s = await waitFor(page, (s) => s.status === 'arrived', 60000);
  assert.deepEqual(s.agent, s.goal);
  assert.equal(s.policy, 'cnn');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a wall painted across the way on a 512² sample map is driven round in the default mode', { skip: !existsSync(new URL('../../www/maps/AR0011SR.map', import.meta.url)) && 'no sample maps in www/maps' }, async () => {
  const { page, errors } = await open(env);
  await page.selectOption('#map', 'movingai:AR0011SR.map');
  await page.waitForSelector('#scen-row:not([hidden])', { timeout: 20000 });
  const first = (await waitFor(page, (s) => s.width === 512)).goal;
  // A task of the map's scenario file some 200 cells long (bucket 50).
  await page.fill('#scen-bucket', '50');
  await page.dispatchEvent('#scen-bucket', 'change');
  const moved = (s) => s.goal.x !== first.x || s.goal.y !== first.y;
  const s0 = await waitFor(page, (s) => moved(s) && s.steps >= 2 && s.waypoints.length >= 3, 20000);
  const before = await wallAcrossRoute(page, 6);
  const cut = await waitFor(page, (s) => s.mapVersion > before.mapVersion);
  assert.equal(cut.status, 'moving', 'the goal is still reachable');
  assert.notDeepEqual(cut.waypoints[0], before.waypoints[0], 'the route laid again round the wall');
  await page.evaluate(() => window.goselo.setPlaying(true));
  await setSpeed(page, 60);
  const s = await waitFor(page, (s) => s.status === 'arrived', 90000);
  await page.screenshot({ path: `${OUT}/wall-route-512.png` });
  assert.deepEqual(s.agent, s0.goal);
  assert.equal(s.policy, 'cnn');
  assert.deepEqual(errors, []);
  await page.close();
});

test('the goal dragged behind a wall is reached in the default mode, round the wall\'s end', async () => {
  const { page, errors } = await open(env);
  await uploadText(page, 'open.map', openMap(40));
  await waitFor(page, (s) => s.width === 40);
  await page.evaluate(() => window.goselo.setPlaying(false));
  // A wall across the map at y = 20 from the left border to x = 30.
  await drag(page, await cellPoint(page, 1, 20), await cellPoint(page, 30, 20), 60);
  await waitFor(page, (s) => s.mapVersion > 0);
  const s0 = await state(page);
  assert.ok(s0.agent.y < 19, 'the robot starts above the wall');
  // The goal dragged below the wall, at its left end.
  await drag(page, await cellPoint(page, s0.goal.x, s0.goal.y), await cellPoint(page, 4, 34), 20);
  await waitFor(page, (s) => s.goal.x === 4 && s.goal.y === 34, 5000);
  await page.evaluate(() => window.goselo.setPlaying(true));
  await setSpeed(page, 60);
  const s = await waitFor(page, (s) => s.status === 'arrived', 40000);
  assert.deepEqual(s.agent, { x: 4, y: 34 });
  const p = await path(page);
  const crossings = [];
  for (let i = 0; i < p.length; i += 2) if (p[i + 1] === 20) crossings.push(p[i]);
  assert.ok(crossings.length > 0 && crossings.every((x) => x > 30), `crossed row 20 at ${crossings}`);
  assert.equal(s.policy, 'cnn');
  await page.screenshot({ path: `${OUT}/goal-behind-wall.png` });
  assert.deepEqual(errors, []);
  await page.close();
});

test('the route switch: the paper\'s pure mode one click away and named, the spacing checked as typed, kept by a new map and a link', async () => {
  const { page, errors } = await open(env);
  await waitFor(page, (s) => s.steps >= 1 && s.waypoints.length >= 1);
  await page.click('#route');
  let s = await waitFor(page, (s) => s.route === null);
  assert.deepEqual(s.waypoints, []);
  assert.equal(await page.textContent('#route-mode'), "the paper's pure mode: the policy drives for the goal");
  await page.click('#route');
  await waitFor(page, (s) => s.route === 16 && s.waypoints.length >= 1);
  await page.fill('#spacing', '2.5');
  await page.dispatchEvent('#spacing', 'change');
  await page.waitForSelector('#error:not([hidden])');
  assert.match(await page.textContent('#error'), /waypoint spacing "2\.5" is not a whole number from 1 to 4096.*stays 16/);
  assert.equal(await page.inputValue('#spacing'), '16');
  await page.click('#error');
  await page.fill('#spacing', '8');
  await page.dispatchEvent('#spacing', 'change');
  await waitFor(page, (s) => s.route === 8);
  // A new map keeps the page's route setting; a link carries it.
  await uploadText(page, 'open.map', openMap(40));
  s = await waitFor(page, (s) => s.width === 40 && s.route === 8);
  await page.click('#share');
  const hash = await page.evaluate(() => location.hash);
  const other = await open(env, hash);
  assert.equal((await waitFor(other.page, (s) => s.width === 40)).route, 8);
  assert.equal(await other.page.inputValue('#spacing'), '8');
  await other.page.close();
  assert.deepEqual(errors, []);
  await page.close();
});

test('dragging the goal mid-run redirects the robot', async () => {
  const { page } = await open(env);
  await uploadText(page, 'open.map', openMap(40));
  await waitFor(page, (s) => s.width === 40);
  await setSpeed(page, 10);
  await waitFor(page, (s) => s.steps >= 3);
  const s0 = await state(page);
  const from = await cellPoint(page, s0.goal.x, s0.goal.y), to = await cellPoint(page, 37, 3);
  await drag(page, from, to, 20);
  const moved = await waitFor(page, (s) => s.goal.x === 37 && s.goal.y === 3, 5000);
  assert.notDeepEqual(moved.goal, s0.goal);
  await setSpeed(page, 60);
  const s = await waitFor(page, (s) => s.status === 'arrived', 40000);
  assert.deepEqual(s.agent, { x: 37, y: 3 });
  await page.screenshot({ path: `${OUT}/goal-dragged.png` });
  await page.close();
});

test('the goal dropped on a wall in one quick move stops at the last free cell on its way', async () => {
  const { page, errors } = await open(env);
  // An open 40² map with a wall down column 30, rows 1 to 37 (the text's first 4 lines are
  // the header).
  const rows = openMap(40).trim().split('\n');
  for (let y = 1; y <= 37; y++) rows[4 + y] = `${rows[4 + y].slice(0, 30)}@${rows[4 + y].slice(31)}`;
  await uploadText(page, 'wall.map', `${rows.join('\n')}\n`);
  await waitFor(page, (s) => s.width === 40);
  await page.evaluate(() => window.goselo.setPlaying(false)); // the goal not reached meanwhile
  const s0 = await state(page);
  const onWall = { x: 30, y: s0.goal.y === 20 ? 21 : 20 };
  // Where the drag goes, cell by cell (as the page fills a quick move), and its last free cell.
  const blocked = (c) => c.x === 0 || c.y === 0 || c.x === 39 || c.y === 39 || (c.x === 30 && c.y <= 37);
  const want = [s0.goal, ...cellsAfter(s0.goal, onWall)].filter((c) => !blocked(c)).at(-1);
  assert.ok(want.x !== 30);
  await drag(page, await cellPoint(page, s0.goal.x, s0.goal.y), await cellPoint(page, onWall.x, onWall.y), 1);
  // Before, the one event's cell was the wall: the goal stayed where it was.
  const s = await waitFor(page, (s) => s.goal.x === want.x && s.goal.y === want.y, 5000);
  assert.notDeepEqual(s.goal, s0.goal);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a painted stroke is undone and redone (buttons and Ctrl+Z), and a new map forgets it', async () => {
  const { page, errors } = await open(env);
  await uploadText(page, 'open40.map', openMap(40));
  const s0 = await waitFor(page, (s) => s.width === 40);
  await page.evaluate(() => window.goselo.setPlaying(false));
  assert.equal(await page.isDisabled('#undo'), true);
  // A stroke along row 20, x 10..25, away from the robot and the goal (the far corners).
  assert.ok(Math.abs(s0.agent.y - 20) > 8 && Math.abs(s0.goal.y - 20) > 8);
  await page.evaluate(() => { document.getElementById('brush').value = '0'; });
  const walls = async () => {
    const rows = await mapRows(page);
    let n = 0;
    for (let x = 10; x <= 25; x++) n += rows[20][x] === '@' ? 1 : 0;
    return n;
  };
  const a = await cellPoint(page, 10, 20), b = await cellPoint(page, 25, 20);
  await drag(page, a, b, 30);
  await page.waitForFunction(() => !document.getElementById('undo').disabled, null, { timeout: 5000 });
  assert.equal(await walls(), 16);
  await page.click('#undo');
  await page.waitForFunction(() => !document.getElementById('redo').disabled);
  assert.equal(await walls(), 0);
  assert.equal(await page.isDisabled('#undo'), true);
  await page.click('#redo');
  assert.equal(await walls(), 16);
  await page.locator('#world').focus().catch(() => {});
  await page.keyboard.press('Control+z');
  assert.equal(await walls(), 0);
  await page.keyboard.press('Control+Shift+z');
  assert.equal(await walls(), 16);
  // A new map starts with nothing to undo.
  await uploadText(page, 'open30.map', openMap(30));
  await waitFor(page, (s) => s.width === 30);
  // (The history is cleared once the load is done, a moment after the new map's first view.)
  await page.waitForFunction(() => document.getElementById('undo').disabled && document.getElementById('redo').disabled, null, { timeout: 5000 });
  assert.deepEqual(errors, []);
  await page.close();
});

test('a fast stroke leaves no gap: the cells between two pointer events are painted too', async () => {
  const { page, errors } = await open(env);
  // One step a second, so that the robot is still in its corner when the test pauses it (at
  // 15 steps a second a slow moment between the load and the pause let it leave the corner).
  await setSpeed(page, 1);
  await uploadText(page, 'open40.map', openMap(40));
  await waitFor(page, (s) => s.width === 40);
  await page.evaluate(() => window.goselo.setPlaying(false));
  const s0 = await state(page);
  await page.evaluate(() => { document.getElementById('brush').value = '0'; });
  // A diagonal from (8, 30) to (31, 12) in three mouse moves, eight cells or more apart; the
  // robot and the goal stand in far corners.
  assert.ok([s0.agent, s0.goal].every((p) => Math.min(p.x, p.y) < 4 || Math.max(p.x, p.y) > 35));
  const a = await cellPoint(page, 8, 30), b = await cellPoint(page, 31, 12);
  await drag(page, a, b, 3);
  await page.waitForFunction(() => !document.getElementById('undo').disabled, null, { timeout: 5000 });
  const rows = await mapRows(page);
  const walls = [];
  for (let y = 0; y < 40; y++) for (let x = 0; x < 40; x++) if (rows[y][x] === '@' && x > 0 && y > 0 && x < 39 && y < 39) walls.push([x, y]);
  // One wall cell in each column from 8 to 31 (the longer axis), the ends included.
  assert.equal(walls.length, 24, JSON.stringify(walls));
  for (let x = 8; x <= 31; x++) assert.equal(walls.filter(([wx]) => wx === x).length, 1, `column ${x}`);
  assert.ok(walls.some(([x, y]) => x === 8 && y === 30) && walls.some(([x, y]) => x === 31 && y === 12));
  // One stroke, undone at once.
  await page.click('#undo');
  await page.waitForFunction(() => !document.getElementById('redo').disabled);
  const after = (await mapRows(page)).slice(1, 39);
  assert.ok(after.every((r) => !r.slice(1, 39).includes('@')));
  assert.deepEqual(errors, []);
  await page.close();
});

test('a page at rest draws nothing and lays nothing out each frame; a change is drawn; main-thread time printed', async () => {
  const page = await env.browser.newPage({ viewport: { width: 1200, height: 900 } });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  // Counts the canvas calls that draw the world (drawImage) and the network's view (putImageData).
  await page.addInitScript(() => {
    window.draws = { drawImage: 0, putImageData: 0 };
    for (const name of Object.keys(window.draws)) {
      const f = CanvasRenderingContext2D.prototype[name];
      CanvasRenderingContext2D.prototype[name] = function (...a) { window.draws[name]++; return f.apply(this, a); };
    }
  });
  await page.goto(env.url);
  await page.waitForSelector('body[data-ready="1"]', { timeout: 20000 });
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Performance.enable');
  const metrics = async () => Object.fromEntries((await cdp.send('Performance.getMetrics')).metrics.map((m) => [m.name, m.value]));
  const counts = () => page.evaluate(() => ({ ...window.draws }));
  /** Canvas calls, layouts and main-thread task time over `ms` of the page as it is. */
  const over = async (ms) => {
    const [c0, m0] = [await counts(), await metrics()];
    await page.waitForTimeout(ms);
    const [c1, m1] = [await counts(), await metrics()];
    return { drawImage: c1.drawImage - c0.drawImage, putImageData: c1.putImageData - c0.putImageData,
      layouts: m1.LayoutCount - m0.LayoutCount, taskMsPerS: ((m1.TaskDuration - m0.TaskDuration) * 1000) / (ms / 1000) };
  };
  const driving = await over(2000);
  await waitFor(page, (s) => s.status === 'arrived', 30000);
  await page.waitForTimeout(500);
  const rest = await over(2000);
  console.log(`main-thread task time: driving ${driving.taskMsPerS.toFixed(0)} ms/s (${driving.layouts} layouts in 2 s), at rest ${rest.taskMsPerS.toFixed(0)} ms/s (${rest.layouts} layouts)`);
  assert.ok(driving.drawImage > 0 && driving.putImageData > 0, JSON.stringify(driving));
  assert.deepEqual([rest.drawImage, rest.putImageData], [0, 0], 'nothing drawn at rest');
  assert.ok(rest.layouts <= 1, `${rest.layouts} layouts at rest`);
  // What changes at rest is drawn: the heat map turned off, then a wall painted.
  await page.click('#show-visits');
  await page.waitForTimeout(100);
  assert.ok((await counts()).drawImage > 0);
  const before = await counts();
  const s = await state(page);
  await page.evaluate(() => { document.getElementById('brush').value = '0'; });
  const x = s.agent.x > s.width / 2 ? 5 : s.width - 6;
  const p = await cellPoint(page, x, 5);
  await page.mouse.click(p.x, p.y);
  await waitFor(page, (st) => st.mapVersion > s.mapVersion, 5000);
  await page.waitForTimeout(100);
  const after = await counts();
  assert.ok(after.drawImage > before.drawImage && after.putImageData > before.putImageData, JSON.stringify([before, after]));
  assert.ok((await over(1000)).drawImage === 0, 'at rest again');
  // A narrower window resizes (and so clears) the canvas: drawn again.
  const width = await page.evaluate(() => document.getElementById('world').width);
  const resized = await counts();
  await page.setViewportSize({ width: 900, height: 900 });
  await page.waitForTimeout(300);
  assert.notEqual(await page.evaluate(() => document.getElementById('world').width), width);
  assert.ok((await counts()).drawImage > resized.drawImage, 'drawn after the resize');
  assert.deepEqual(errors, []);
  await page.close();
});

test('the stats show the median ms per decision, cleared with a new map', async () => {
  const { page, errors } = await open(env);
  await uploadText(page, 'open.map', openMap(40));
  await waitFor(page, (s) => s.width === 40);
  const stat = (name) => page.evaluate((n) => {
    const dts = [...document.querySelectorAll('#stats dt')];
    return dts.find((d) => d.textContent === n)?.nextElementSibling.textContent;
  }, name);
  // The robot drives at 15 steps/s: after a few steps the median is a number of milliseconds.
  await waitFor(page, (s) => s.steps >= 5);
  await page.waitForTimeout(200);
  const shown = await stat('ms / decision');
  assert.match(shown, /^\d+\.\d\d median$/);
  assert.ok(Number(shown.split(' ')[0]) > 0);
  assert.match(await stat('last decision'), /^\d+\.\d\d ms$/);
  // A new map starts a new series: nothing to show until its first step.
  await page.evaluate(() => window.goselo.setPlaying(false));
  await uploadText(page, 'open30.map', openMap(30));
  await waitFor(page, (s) => s.width === 30);
  await page.waitForTimeout(200);
  assert.equal(await stat('ms / decision'), '–');
  assert.equal(await stat('last decision'), '–');
  assert.deepEqual(errors, []);
  await page.close();
});

test('the rose shows the network\'s move probabilities and the move taken', async () => {
  const { page, errors } = await open(env);
  const r = await page.evaluate(async () => {
    const { roseRays } = await import(new URL('www/render.js', location.href).href);
    return {
      p: roseRays([2, 0, 0, 0, -Infinity, 0, 0, 1], true),
      s: roseRays([-3, -1, -2, -Infinity, -3, -3, -3, -3], false),
      none: roseRays(Array(8).fill(-Infinity), true),
    };
  });
  const sum = r.p.reduce((a, x) => a + x.share, 0);
  assert.ok(Math.abs(sum - 1) < 1e-9, `softmax shares sum to ${sum}`);
  // e² / (e² + e + 5): 49 %, e / (…): 18 %, 1 / (…): 7 %; a ruled-out move 0.
  assert.deepEqual(r.p.map((x) => x.label), ['49', '7', '7', '7', '0', '7', '7', '18']);
  assert.equal(r.p[4].share, 0);
  assert.deepEqual(r.s.map((x) => x.share), [0, 1, 0.5, 0, 0, 0, 0, 0]);
  assert.ok(r.s.every((x) => x.label === ''));
  assert.ok(r.none.every((x) => x.share === 0));
  // The page draws it: after a few steps the move taken is a red ray on the canvas.
  const count = (rgb) => page.evaluate((rgb) => {
    const c = document.getElementById('rose');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (rgb.every((v, j) => Math.abs(d[i + j] - v) < 8) && d[i + 3] === 255) n++;
    return n;
  }, rgb);
  await waitFor(page, (s) => s.steps >= 3);
  await page.waitForTimeout(200);
  const red = await count([0xd6, 0x28, 0x28]);
  assert.ok(red > 20, `${red} red pixels`);
  // In the corner of an open map (start (1, 1)) five moves are blocked: five 8×8 grey squares.
  await page.evaluate(() => window.goselo.setPlaying(false));
  await uploadText(page, 'open12.map', openMap(12));
  await waitFor(page, (s) => s.width === 12);
  await page.waitForTimeout(200);
  assert.equal(await count([0xd6, 0x28, 0x28]), 0, 'a new episode has no move taken yet');
  await page.click('#step');
  await waitFor(page, (s) => s.steps === 1);
  await page.waitForTimeout(200);
  assert.equal(await count([0x88, 0x88, 0x88]), 5 * 64);
  await page.locator('#rose').screenshot({ path: `${OUT}/rose.png` });
  assert.deepEqual(errors, []);
  await page.close();
});

test('what the network sees stands between the map and the controls in a wide window, below them in a narrower one', async () => {
  const { page, errors } = await open(env);
  const boxes = () => page.evaluate(() => Object.fromEntries(['world', 'channels', 'rose', 'play'].map((id) => {
    const r = document.getElementById(id).getBoundingClientRect();
    return [id, { left: r.left, right: r.right, top: r.top, bottom: r.bottom }];
  })));
  await page.setViewportSize({ width: 1400, height: 900 });
  let b = await boxes();
  assert.ok(b.world.right <= b.channels.left && b.channels.right <= b.play.left, JSON.stringify(b));
  assert.ok(b.rose.bottom <= b.world.bottom, `the move scores beside the map: ${JSON.stringify(b)}`);
  // Narrower: the controls keep their place beside the map, the network's view goes below.
  await page.setViewportSize({ width: 900, height: 900 });
  b = await boxes();
  assert.ok(b.world.right <= b.play.left && b.play.top < b.world.bottom, JSON.stringify(b));
  assert.ok(b.channels.top >= b.world.bottom, JSON.stringify(b));
  await page.setViewportSize({ width: 1400, height: 900 });
  await page.waitForTimeout(300);
  await page.screenshot({ path: `${OUT}/page-wide.png` });
  assert.deepEqual(errors, []);
  await page.close();
});

test('the goal and the robot are drawn whole at the edges of a big map', async () => {
  const { page, errors } = await open(env);
  const counts = await page.evaluate(async () => {
    const { WorldView } = await import('./www/render.js');
    const canvas = document.createElement('canvas');
    canvas.style.width = '512px';
    document.body.append(canvas);
    const view = new WorldView(canvas);
    view.setMap(512, 512, new Uint8Array(512 * 512));
    // The map is all free (white): every other pixel belongs to the one marker drawn.
    const drawn = () => {
      const d = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) if (Math.min(d[i], d[i + 1], d[i + 2]) < 250) n++;
      return n;
    };
    const at = (goal, robot) => {
      view.draw({ goal });
      const g = drawn();
      view.draw({ pose: { ...robot, angle: 0.3 } });
      return { goal: g, robot: drawn() };
    };
    const out = { cell: view.cell, middle: at({ x: 200, y: 200 }, { x: 300, y: 300 }), corners: at({ x: 0, y: 0 }, { x: 511, y: 511 }), edges: at({ x: 511, y: 100 }, { x: 100, y: 0 }) };
    canvas.remove();
    return out;
  });
  assert.equal(counts.cell, 1, 'one pixel per cell: the markers are larger than a cell');
  assert.ok(counts.middle.goal > 30 && counts.middle.robot > 30, JSON.stringify(counts));
  for (const at of ['corners', 'edges']) {
    for (const m of ['goal', 'robot']) {
      const ratio = counts[at][m] / counts.middle[m];
      assert.ok(ratio > 0.85 && ratio < 1.15, `${m} at the ${at}: ${counts[at][m]} pixels against ${counts.middle[m]} in the middle`);
    }
  }
  assert.deepEqual(errors, []);
  await page.close();
});

test('a path of 20 000 moves is drawn, kept through a resize and gone in a new episode; the path the page holds is the worker\'s; frame and one-step call times printed', async () => {
  const { page, errors } = await open(env);
  // The goal walled off in a corner: the robot keeps moving and its path crosses itself.
  const n = 64;
  const rows = [];
  for (let y = 0; y < n; y++) {
    let r = '';
    for (let x = 0; x < n; x++) r += (x === 60 && y >= 58) || (y === 58 && x >= 60) ? '@' : '.';
    rows.push(r);
  }
  await uploadText(page, 'box.map', `type octile\nheight ${n}\nwidth ${n}\nmap\n${rows.join('\n')}\n`);
  await waitFor(page, (s) => s.width === n);
  await page.evaluate(() => window.goselo.setPlaying(false));
  await page.uncheck('#show-visits');
  await page.evaluate(() => window.goselo.call('policy', { name: 'greedy' }));
  await page.evaluate(() => window.goselo.call('goal', { x: 62, y: 62 }));
  for (let k = 0; k < 4; k++) await page.evaluate(() => window.goselo.call('step', { n: 5000 }));
  // One step's round trip from the page (the worker's decision, its snapshot, the page's
  // taking it in), median of 21.
  const callMs = await page.evaluate(async () => {
    const t = [];
    for (let k = 0; k < 21; k++) {
      const t0 = performance.now();
      await window.goselo.call('step', { n: 1 });
      t.push(performance.now() - t0);
    }
    return t.sort((a, b) => a - b)[10];
  });
  const s = await state(page);
  assert.equal(s.status, 'no_path');
  assert.ok(s.steps >= 20000, `${s.steps} steps`);
  const frameMs = await page.evaluate(() => new Promise((done) => {
    const t = [];
    const tick = (now) => { t.push(now); if (t.length < 11) requestAnimationFrame(tick); else done((t[10] - t[0]) / 10); };
    requestAnimationFrame(tick);
  }));
  console.log(`a path of ${s.steps} moves: ${frameMs.toFixed(1)} ms a frame, ${callMs.toFixed(2)} ms a one-step call`);
  // The share of `cells` whose centre pixel on the map canvas is the path's blue.
  const blue = (cells) => page.evaluate((cells) => {
    const { view } = window.goselo;
    const ctx = document.getElementById('world').getContext('2d');
    return cells.filter(([x, y]) => {
      const [r, g, b] = ctx.getImageData(Math.floor((x + 0.5) * view.cell), Math.floor((y + 0.5) * view.cell), 1, 1).data;
      return b > 150 && r < 90 && g < 140;
    }).length / cells.length;
  }, cells);
  const flat = await path(page);
  // The page puts the path together from the snapshots' new cells: it is the worker's.
  const whole = () => page.evaluate(async () => Array.from(await window.goselo.call('path')));
  assert.equal(flat.length, 2 * (s.steps + 1));
  assert.deepEqual(flat, await whole());
  const seen = new Map();
  for (let i = 0; i < flat.length - 2; i += 2) seen.set(`${flat[i]},${flat[i + 1]}`, [flat[i], flat[i + 1]]);
  // Away from the robot and the goal, whose markers cover the path.
  const far = (c) => Math.max(Math.abs(c[0] - s.agent.x), Math.abs(c[1] - s.agent.y)) > 2 && Math.max(Math.abs(c[0] - 62), Math.abs(c[1] - 62)) > 2;
  const cells = [...seen.values()].filter(far);
  assert.ok(cells.length > 40, `${cells.length} cells visited`);
  assert.ok(await blue(cells) > 0.99, `drawn: ${await blue(cells)}`);
  await page.setViewportSize({ width: 1000, height: 900 });
  await page.waitForTimeout(300);
  assert.ok(await blue(cells) > 0.99, `after a resize: ${await blue(cells)}`);
  // A new episode in the map's other corner, the goal one move away: the old path is gone.
  // (Reset plays once the worker has answered, so the robot may take that move before the
  // check; it then stops at the goal, and its new path stays in that corner.)
  await page.evaluate(() => window.goselo.call('robot', { x: 3, y: 3 }));
  await page.evaluate(() => window.goselo.call('goal', { x: 2, y: 2 }));
  await page.click('#reset');
  await waitFor(page, (t) => t.steps <= 1 && t.agent.x <= 3 && t.agent.y <= 3 && t.goal.x === 2);
  await page.waitForTimeout(100);
  const old = cells.filter((c) => c[0] > 8 || c[1] > 8);
  assert.ok(old.length > 40 && await blue(old) < 0.01, `after Reset: ${await blue(old)} of ${old.length}`);
  // At the goal the robot stops, so the page's path and the worker's stay still to compare.
  await waitFor(page, (t) => t.status === 'arrived');
  const fresh = await path(page);
  assert.ok(fresh.length <= 4, `${fresh.length / 2} cells after Reset`);
  assert.deepEqual(fresh, await whole());
  assert.deepEqual(errors, []);
  await page.close();
});

test('the package\'s minimal browser example (examples/browser/) drives its robot to the goal', async () => {
  const page = await env.browser.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${env.url}examples/browser/`);
  await page.waitForFunction(() => /^goal reached, \d+ steps$/.test(document.getElementById('s').textContent), null, { timeout: 20000 });
  assert.deepEqual(errors, []);
  await page.close();
});
