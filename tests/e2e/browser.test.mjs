// End-to-end tests of the demo page in headless Chromium.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import { start, open, state, path, cellPoint, waitFor, setSpeed, openMap, uploadText, OUT } from './helpers.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

test('the page loads with no console error; first interactive and bytes measured', async () => {
  const page = await env.browser.newPage({ viewport: { width: 1200, height: 900 } });
  const errors = [];
  let bytes = 0;
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('response', async (r) => { try { bytes += (await r.body()).length; } catch { /* redirects */ } });
  const t0 = Date.now();
  await page.goto(env.url);
  await page.waitForSelector('body[data-ready="1"]', { timeout: 20000 });
  const firstInteractive = Date.now() - t0;
  await page.waitForTimeout(1500);
  console.log(`first interactive: ${firstInteractive} ms; bytes transferred: ${bytes} (${(bytes / 1e6).toFixed(2)} MB)`);
  await page.screenshot({ path: `${OUT}/page-loaded.png` });
  assert.deepEqual(errors, []);
  const s = await state(page);
  assert.equal(s.policy, 'cnn', 'the CNN drives by default');
  assert.ok(s.steps > 0, 'the robot drives');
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

test('the robot reaches the goal on the default map', async () => {
  const { page, errors } = await open(env);
  await setSpeed(page, 60);
  const s = await waitFor(page, (s) => s.status === 'arrived', 40000);
  assert.deepEqual(s.agent, s.goal);
  await page.screenshot({ path: `${OUT}/default-arrived.png` });
  assert.deepEqual(errors, []);
  await page.close();
});

test('a wall painted across its route while it drives makes it go around', async () => {
  // With the expert: this tests that edits reach the running robot. (The shipped CNN gets
  // trapped behind this 30-cell wall: a known weakness, see the README.)
  const { page } = await open(env);
  await page.selectOption('#policy', 'expert');
  await uploadText(page, 'open.map', openMap(40));
  await waitFor(page, (s) => s.width === 40);
  await setSpeed(page, 10);
  await waitFor(page, (s) => s.steps >= 3);
  // A wall across the map at y = 20 from the left border to x = 30, drawn with the mouse,
  // the robot driving on at 1 step/s (at 10 it had passed row 19 once, on a loaded machine,
  // before the 60 mouse moves were done).
  await setSpeed(page, 1);
  const a = await cellPoint(page, 1, 20), b = await cellPoint(page, 30, 20);
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  await page.mouse.move(b.x, b.y, { steps: 60 });
  await page.mouse.up();
  const before = await state(page);
  assert.ok(before.agent.y < 19, 'the wall lies ahead of the robot');
  await setSpeed(page, 60);
  const s = await waitFor(page, (s) => s.status === 'arrived', 40000);
  const p = await path(page);
  await page.screenshot({ path: `${OUT}/wall-detour.png` });
  const crossings = [];
  for (let i = 0; i < p.length; i += 2) if (p[i + 1] === 20) crossings.push(p[i]);
  assert.ok(crossings.length > 0 && crossings.every((x) => x > 30), `crossed row 20 at ${crossings}`);
  assert.deepEqual(s.agent, s.goal);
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
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 20 });
  await page.mouse.up();
  const moved = await waitFor(page, (s) => s.goal.x === 37 && s.goal.y === 3, 5000);
  assert.notDeepEqual(moved.goal, s0.goal);
  await setSpeed(page, 60);
  const s = await waitFor(page, (s) => s.status === 'arrived', 40000);
  assert.deepEqual(s.agent, { x: 37, y: 3 });
  await page.screenshot({ path: `${OUT}/goal-dragged.png` });
  await page.close();
});

test('uploading a MovingAI .map works', async () => {
  const { page, errors } = await open(env);
  const sample = new URL('../../www/maps/arena.map', import.meta.url).pathname;
  const text = existsSync(sample) ? readFileSync(sample, 'utf8') : openMap(49);
  await uploadText(page, 'arena.map', text);
  const s = await waitFor(page, (s) => s.width === 49 && s.height === 49, 10000);
  assert.equal(s.width, 49);
  assert.match(await page.textContent('#status'), /loaded arena\.map|driving|goal reached/);
  await page.screenshot({ path: `${OUT}/upload-map.png` });
  assert.deepEqual(errors, []);
  await page.close();
});

test('a map uploaded after the robot reached the goal drives at once; one uploaded while paused waits', async () => {
  const { page, errors } = await open(env);
  await uploadText(page, 'open20.map', openMap(20));
  await waitFor(page, (s) => s.width === 20);
  await setSpeed(page, 60);
  await waitFor(page, (s) => s.status === 'arrived');
  assert.equal(await page.textContent('#play'), 'Play');
  await uploadText(page, 'open24.map', openMap(24));
  await waitFor(page, (s) => s.width === 24 && s.steps >= 3, 10000);
  assert.equal(await page.textContent('#play'), 'Pause');
  // Paused by the user: the next map waits for Play.
  await page.click('#play');
  await uploadText(page, 'open28.map', openMap(28));
  await waitFor(page, (s) => s.width === 28);
  await page.waitForTimeout(500);
  assert.equal((await state(page)).steps, 0);
  assert.equal(await page.textContent('#play'), 'Play');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a bad upload shows the line and reason and keeps the current map', async () => {
  const { page } = await open(env);
  const before = await state(page);
  await uploadText(page, 'bad.map', 'type octile\nheight 3\nwidth 3\nmap\n...\n.x.\n...\n');
  await page.waitForSelector('#error:not([hidden])', { timeout: 5000 });
  await page.waitForTimeout(500);
  const msg = await page.textContent('#error');
  assert.match(msg, /bad\.map: line 6: unknown terrain character 'x'/);
  assert.match(msg, /unchanged/);
  const after = await state(page);
  assert.equal(after.width, before.width);
  await page.screenshot({ path: `${OUT}/upload-bad.png` });
  await page.close();
});

test('a scenario exported as a link opens the same map, robot and goal', async () => {
  const { page } = await open(env);
  await uploadText(page, 'open.map', openMap(30));
  await waitFor(page, (s) => s.width === 30);
  await page.evaluate(() => window.goselo.setPlaying(false));
  await page.click('#share');
  const url = page.url();
  assert.match(url, /#s=/);
  const s0 = await state(page);
  const again = await env.browser.newPage();
  await again.goto(url);
  await again.waitForSelector('body[data-ready="1"]');
  const s1 = await state(again);
  assert.equal(s1.width, 30);
  assert.deepEqual(s1.goal, s0.goal);
  await again.close();
  await page.close();
});

test('a MovingAI .scen file sets its tasks on the map; one for another map or onto a wall is refused', async () => {
  const { page, errors } = await open(env);
  await uploadText(page, 'open20.map', openMap(20));
  await waitFor(page, (s) => s.width === 20);
  assert.equal(await page.isHidden('#scen-row'), true, 'no picker before a scenario file');
  const line = (b, sx, sy, gx, gy, opt, w = 20) => `${b}\tmaps/open20.map\t${w}\t${w}\t${sx}\t${sy}\t${gx}\t${gy}\t${opt}`;
  const scen = ['version 1', line(0, 2, 2, 17, 17, 21.21320344), line(1, 2, 17, 17, 2, 21.21320344), line(2, 0, 0, 5, 5, 7.1)].join('\n') + '\n';
  await uploadText(page, 'open20.map.scen', scen);
  await page.waitForSelector('#scen-row:not([hidden])', { timeout: 5000 });
  assert.equal(await page.textContent('#scen-total'), 'of 3');
  // Scenario 2 by number.
  await page.fill('#scen-n', '2');
  await page.dispatchEvent('#scen-n', 'change');
  let s = await waitFor(page, (s) => s.goal.x === 17 && s.goal.y === 2);
  assert.deepEqual((await path(page)).slice(0, 2), [2, 17], 'the episode starts at its start');
  assert.match(await page.textContent('#scen-info'), /scenario 2 of 3, bucket 1, optimal 21\.2 by the file/);
  s = await waitFor(page, (s) => s.status === 'arrived');
  assert.equal((await page.textContent('#stats')).includes('21.2'), true, 'the page\'s optimal is the file\'s');
  assert.match(await page.textContent('#stats'), /2× budget\d+ of 30: reached within/, 'twice the 15 moves');
  // Next goes to 3, whose start is the border wall: refused, the task stays.
  await page.click('#scen-next');
  await page.waitForSelector('#error:not([hidden])', { timeout: 5000 });
  assert.match(await page.textContent('#error'), /Scenario 3: the start: cell \(0, 0\) is an obstacle \(the task is unchanged\)/);
  s = await state(page);
  assert.deepEqual([s.goal, (await path(page)).slice(0, 2)], [{ x: 17, y: 2 }, [2, 17]]);
  // Next wraps round to 1.
  await page.click('#scen-next');
  await waitFor(page, (s) => s.goal.x === 17 && s.goal.y === 17);
  assert.equal(await page.inputValue('#scen-n'), '1');
  assert.equal(await page.inputValue('#scen-bucket'), '0');
  // A bucket picks its first scenario.
  await page.fill('#scen-bucket', '1');
  await page.dispatchEvent('#scen-bucket', 'change');
  await waitFor(page, (s) => s.goal.x === 17 && s.goal.y === 2);
  assert.equal(await page.inputValue('#scen-n'), '2');
  await page.fill('#scen-bucket', '0');
  await page.dispatchEvent('#scen-bucket', 'change');
  await waitFor(page, (s) => s.goal.x === 17 && s.goal.y === 17);
  // The tour goes through the file's tasks in turn: 1 is reached, then 2, and 3 (its start is
  // the border wall) ends the tour with the reason.
  await page.click('#error');
  await setSpeed(page, 60);
  await page.check('#tour');
  await waitFor(page, (s) => s.goal.x === 17 && s.goal.y === 2);
  await page.waitForSelector('#error:not([hidden])', { timeout: 20000 });
  assert.match(await page.textContent('#error'), /Scenario 3: the start: cell \(0, 0\) is an obstacle/);
  assert.equal(await page.isChecked('#tour'), false);
  assert.match(await page.textContent('#tour-info'), /tour: 2 episodes: 2 reached within 2× budget \(100\.0 %\), 0 over, 0 cut off; scenario 3 of open20\.map\.scen/);
  await page.fill('#scen-n', '1');
  await page.dispatchEvent('#scen-n', 'change');
  await waitFor(page, (s) => s.goal.x === 17 && s.goal.y === 17);
  // Dragging the goal makes the task the user's own.
  await page.evaluate(() => window.goselo.setPlaying(false));
  const from = await cellPoint(page, 17, 17), to = await cellPoint(page, 10, 15);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 5 });
  await page.mouse.up();
  await waitFor(page, (s) => s.goal.x === 10 && s.goal.y === 15);
  assert.match(await page.textContent('#scen-info'), /3 scenarios; the task on the map is your own/);
  // A file for another map size: refused, the picker keeps the first file.
  await uploadText(page, 'other.map.scen', ['version 1', line(0, 2, 2, 5, 5, 4.2, 30)].join('\n'));
  await page.waitForFunction(() => document.getElementById('error').textContent.includes('other.map.scen'));
  assert.match(await page.textContent('#error'), /other\.map\.scen: scenario 1 is for a 30×30 map \(maps\/open20\.map\), the current map is 20×20; load that map first \(the current map is unchanged\)/);
  assert.equal(await page.textContent('#scen-total'), 'of 3');
  // A bad line is named.
  await uploadText(page, 'bad.scen', 'version 1\n0\tm\t20\n');
  await page.waitForFunction(() => document.getElementById('error').textContent.includes('bad.scen'));
  assert.match(await page.textContent('#error'), /bad\.scen: line 2: expected 9 tab-separated fields, got 3/);
  // Clear keeps the file (the same map); a new map drops it.
  await page.click('#clear');
  await page.waitForTimeout(300);
  assert.equal(await page.isHidden('#scen-row'), false);
  await uploadText(page, 'open24.map', openMap(24));
  await waitFor(page, (s) => s.width === 24);
  assert.equal(await page.isHidden('#scen-row'), true);
  await page.screenshot({ path: `${OUT}/scenario-file.png` });
  assert.deepEqual(errors, []);
  await page.close();
});

test('a MovingAI sample map from the list brings its scenario file', { skip: !existsSync(new URL('../../www/maps/arena.map.scen', import.meta.url)) && 'no sample maps in www/maps' }, async () => {
  const { page, errors } = await open(env);
  await page.selectOption('#map', 'movingai:arena.map');
  await waitFor(page, (s) => s.width === 49);
  await page.waitForSelector('#scen-row:not([hidden])', { timeout: 5000 });
  const lines = readFileSync(new URL('../../www/maps/arena.map.scen', import.meta.url), 'utf8').trim().split('\n').slice(1);
  assert.equal(await page.textContent('#scen-total'), `of ${lines.length}`);
  const f = lines[lines.length - 1].split('\t');
  await page.fill('#scen-n', String(lines.length));
  await page.dispatchEvent('#scen-n', 'change');
  // The episode starts at the scenario's start with its goal (the map's own first goal may
  // be the same cell, so both are waited for).
  const [sx, sy, gx, gy] = [4, 5, 6, 7].map((i) => Number(f[i]));
  await page.waitForFunction(([sx, sy, gx, gy]) => {
    const v = window.goselo.snap;
    return v.path[0] === sx && v.path[1] === sy && v.state.goal.x === gx && v.state.goal.y === gy;
  }, [sx, sy, gx, gy], { timeout: 10000 });
  assert.equal((await state(page)).width, Number(f[2]));
  assert.deepEqual(errors, []);
  await page.close();
});

/** The tour's first `n` goals on an open 20² map, the robot driving from far_pair's start. */
async function tourGoals(n) {
  const { page, errors } = await open(env);
  await uploadText(page, 'open20.map', openMap(20));
  await waitFor(page, (s) => s.width === 20);
  await setSpeed(page, 60);
  assert.equal(await page.isHidden('#tour-info'), true, 'no tally before the tour');
  // The map's own goal, read before the tour starts: if the robot is already there, the
  // tour's first goal comes at once.
  let s = await state(page);
  await page.check('#tour');
  const goals = [];
  while (goals.length < n) {
    s = await waitFor(page, (t) => t.goal.x !== s.goal.x || t.goal.y !== s.goal.y, 20000);
    goals.push(s.goal);
    const from = await path(page);
    const start = { x: from[0], y: from[1] };
    assert.ok(Math.max(Math.abs(s.goal.x - start.x), Math.abs(s.goal.y - start.y)) >= 5, `goal ${JSON.stringify(s.goal)} at least a quarter of the side from ${JSON.stringify(start)}`);
  }
  return { page, errors, goals };
}

test('the tour draws a random goal each time one is reached, the same ones for the same page, and tallies them', async () => {
  const first = await tourGoals(3);
  const { page, errors, goals } = first;
  await page.waitForFunction(() => /tour: [3-9] episodes: [3-9] reached within 2× budget/.test(document.getElementById('tour-info').textContent));
  assert.match(await page.textContent('#tour-info'), /\(100\.0 %\), 0 over, 0 cut off; this goal's seed \d+/);
  const second = await tourGoals(3);
  assert.deepEqual(second.goals, goals, 'the goals come from seeds: the same on a fresh page');
  assert.deepEqual(second.errors, []);
  await second.page.close();
  // Off the tour the robot stops at its goal; g draws one more.
  await page.uncheck('#tour');
  await waitFor(page, (s) => s.status === 'arrived');
  await page.waitForTimeout(1000);
  let s = await state(page);
  assert.equal(s.status, 'arrived', 'no new goal off the tour');
  await page.keyboard.press('g');
  // Moving towards it: the new episode has been set up and is driven.
  s = await waitFor(page, (t) => (t.goal.x !== s.goal.x || t.goal.y !== s.goal.y) && t.steps > 0);
  // On the tour again, on a fresh map with the robot walled in at its start (1, 1) before its
  // first step: the episode is cut off, no goal can be drawn, and the tour ends with the reason.
  // Paused twice: a step still in flight at the first may reach the goal, and a map loaded
  // after a stop at the goal drives at once.
  await page.evaluate(() => window.goselo.setPlaying(false));
  await page.waitForTimeout(200);
  await page.evaluate(() => window.goselo.setPlaying(false));
  await uploadText(page, 'open20b.map', openMap(20));
  s = await waitFor(page, (t) => t.agent.x === 1 && t.agent.y === 1 && t.steps === 0);
  await page.evaluate(() => window.goselo.call('cells', { changes: [[2, 1, true], [1, 2, true], [2, 2, true]] }));
  await page.check('#tour');
  await page.waitForSelector('#error:not([hidden])', { timeout: 5000 });
  assert.match(await page.textContent('#error'), new RegExp(`No random goal: no free cell is connected to the robot's cell \\(${s.agent.x}, ${s.agent.y}\\)`));
  assert.equal(await page.isChecked('#tour'), false);
  assert.match(await page.textContent('#tour-info'), /tour: 1 episode: 0 reached within 2× budget \(0\.0 %\), 0 over, 1 cut off/);
  await page.screenshot({ path: `${OUT}/tour.png` });
  assert.deepEqual(errors, []);
  await page.close();
});

test('a random goal from a typed seed comes again from the same cell; a bad seed is refused and kept', async () => {
  const { page, errors } = await open(env);
  await page.evaluate(() => window.goselo.setPlaying(false));
  await uploadText(page, 'open20s.map', openMap(20));
  await waitFor(page, (t) => t.width === 20 && t.agent.x === 1 && t.agent.y === 1);
  const typeSeed = async (text) => {
    await page.fill('#goal-seed', text);
    await page.dispatchEvent('#goal-seed', 'change');
  };
  // The robot to `cell`, the goal first to `away` next to it (a drawn goal is at least a
  // quarter of the side away, so never there), then the goal drawn from `seed`.
  const drawFrom = async (cell, away, seed) => {
    await page.evaluate(() => window.goselo.setPlaying(false));
    await page.evaluate((c) => window.goselo.call('robot', c), cell);
    await page.evaluate((c) => window.goselo.call('goal', c), away);
    await page.evaluate(() => window.goselo.setPlaying(false));
    await typeSeed(String(seed));
    await page.click('#random-goal');
    return (await waitFor(page, (t) => t.goal.x !== away.x || t.goal.y !== away.y)).goal;
  };
  const a = await drawFrom({ x: 1, y: 1 }, { x: 2, y: 1 }, 5);
  assert.equal(await page.inputValue('#goal-seed'), '6', 'the field moves on to the next seed');
  assert.match(await page.textContent('#tour-info'), /this goal's seed 5/);
  assert.deepEqual(await drawFrom({ x: 1, y: 1 }, { x: 2, y: 1 }, 5), a, 'seed 5 from (1, 1) again');
  await typeSeed('-3');
  await page.waitForSelector('#error:not([hidden])', { timeout: 5000 });
  assert.match(await page.textContent('#error'), /The seed "-3" is not a whole number from 0 to 4294967295 \(the next goal's seed stays 6\)/);
  assert.equal(await page.inputValue('#goal-seed'), '6');
  assert.deepEqual(errors, []);
  await page.close();
});

test('VIN drives in the page and unknown terrain shows the known map against the true one', async () => {
  const { page, errors } = await open(env);
  await page.selectOption('#map', 'builtin:vin16');
  let s = await waitFor(page, (s) => s.width === 16);
  await page.evaluate(() => window.goselo.setPlaying(false));
  const start = s.agent; // the far-apart start, before the CNN drove on
  await page.selectOption('#policy', 'vin');
  await page.selectOption('#corner', 'cut'); // VIN's rule, as it was trained
  await waitFor(page, (s) => s.policy === 'vin' && s.cornerRule === 'cut');
  await page.evaluate((c) => window.goselo.call('robot', c), start);
  await page.evaluate(() => window.goselo.setPlaying(true));
  await setSpeed(page, 60);
  s = await waitFor(page, (s) => s.policy === 'vin' && s.steps >= 3, 30000);
  assert.ok(s.steps >= 3, 'VIN drives in the page');
  // Unknown terrain on the default map, driven by GOSELO.
  await page.selectOption('#map', 'builtin:default');
  await waitFor(page, (s) => s.width === 48);
  await page.selectOption('#policy', 'cnn');
  await page.check('#unknown');
  s = await waitFor(page, (s) => s.unknownTerrain === true && s.policy === 'cnn');
  const shown = await page.evaluate(() => window.goselo.known?.length ?? 0);
  assert.equal(shown, 48 * 48, 'the page has the known map to draw');
  // The laser's field of view: 201 ray ends, within 100 cells of the robot.
  const fan = await page.evaluate(() => {
    const v = window.goselo.snap;
    return { ends: Array.from(v.fan), at: v.state.agent };
  });
  assert.equal(fan.ends.length, 2 * 201);
  for (let i = 0; i < fan.ends.length; i += 2) {
    assert.ok(Math.hypot(fan.ends[i] - fan.at.x - 0.5, fan.ends[i + 1] - fan.at.y - 0.5) <= 100.01);
  }
  await page.screenshot({ path: `${OUT}/unknown-terrain.png` });
  await waitFor(page, (s) => s.steps >= 10, 20000);
  await page.uncheck('#unknown');
  await waitFor(page, (s) => s.unknownTerrain === false);
  assert.equal(await page.evaluate(() => window.goselo.snap.fan), null, 'no laser in known terrain');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a slow VIN plan is dropped when the policy changes and the episode goes on; a wall painted and a call made meanwhile go through', async () => {
  const { page, errors } = await open(env);
  // On a 512² map VIN's value iteration (640 iterations over 262 144 cells) takes about 13 s;
  // the policy changes about a second into it.
  await uploadText(page, 'open512.map', openMap(512));
  const s0 = await waitFor(page, (s) => s.width === 512 && s.steps >= 5);
  await page.selectOption('#policy', 'vin');
  await waitFor(page, (s) => s.policy === 'vin');
  await page.waitForFunction(() => /vin is deciding: \d+ s so far/.test(document.getElementById('status').textContent), null, { timeout: 10000 });
  // A wall painted while VIN plans, away from the robot and the goal.
  const far = (p) => Math.max(Math.abs(p.x - 192), Math.abs(p.y - 30)) > 20;
  const cell = far(s0.agent) && far(s0.goal) ? { x: 192, y: 30 } : { x: 192, y: 350 };
  const at = await cellPoint(page, cell.x, cell.y);
  await page.mouse.click(at.x, at.y);
  // A call made meanwhile waits behind the plan; it is answered by the fresh worker.
  await page.evaluate(() => { window.waited = window.goselo.call('movingai'); });
  // The episode as the page last saw it, before VIN's first decision.
  const way = await path(page), stepsBefore = (await state(page)).steps;
  assert.ok(stepsBefore >= 5);
  const t = Date.now();
  await page.selectOption('#policy', 'cnn');
  await page.waitForFunction(() => /^stopped vin's decision after \d+ s; the robot goes on from where it stood$/.test(document.getElementById('status').textContent), null, { timeout: 10000 });
  const s1 = await waitFor(page, (s) => s.policy === 'cnn' && s.steps >= stepsBefore + 3, 10000);
  assert.ok(Date.now() - t < 10000, 'GOSELO drives without waiting for the plan');
  assert.equal(s1.width, 512);
  assert.deepEqual(s1.goal, s0.goal);
  // The same episode: its path so far is kept, the visits drawn from it too.
  assert.deepEqual((await path(page)).slice(0, way.length), way);
  assert.equal(await page.evaluate(([x, y]) => window.goselo.view.visitsAt(x, y), way), 1, 'the start is still visited');
  const text = await page.evaluate(() => window.waited);
  const rows = text.trim().split('\n').slice(4);
  assert.equal(rows.length, 512);
  assert.equal(rows[cell.y][cell.x], '@', 'the wall painted during the plan is on the map');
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
    const rows = (await page.evaluate(() => window.goselo.call('movingai'))).trim().split('\n').slice(4);
    let n = 0;
    for (let x = 10; x <= 25; x++) n += rows[20][x] === '@' ? 1 : 0;
    return n;
  };
  const a = await cellPoint(page, 10, 20), b = await cellPoint(page, 25, 20);
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  await page.mouse.move(b.x, b.y, { steps: 30 });
  await page.mouse.up();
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

test('compare runs every policy from this episode\'s start, and an unreachable goal is reported', async () => {
  const { page, errors } = await open(env);
  await waitFor(page, (s) => s.steps >= 3);
  const start = (await path(page)).slice(0, 2);
  // A corner rule change mid-episode recomputes the optimal length: still from the start.
  await page.selectOption('#corner', 'cut');
  await page.selectOption('#corner', 'nocut');
  await page.waitForTimeout(300);
  const optimal = await page.evaluate(() => {
    const dt = [...document.querySelectorAll('#stats dt')].find((d) => d.textContent === 'optimal');
    return dt.nextElementSibling.textContent;
  });
  await page.click('#compare');
  await page.waitForFunction(() => document.querySelectorAll('#comparison tbody tr').length === 4
    && document.getElementById('compare-status').textContent === '', null, { timeout: 60000 });
  const rows = await page.$$eval('#comparison tbody tr', (trs) => trs.map((tr) => ({
    policy: tr.dataset.policy, cells: [...tr.querySelectorAll('td')].map((td) => td.textContent),
  })));
  assert.deepEqual(rows.map((r) => r.policy), ['cnn', 'expert', 'greedy', 'vin']);
  const [reached, length, ratio] = rows[1].cells;
  assert.match(reached, /^yes, \d+$/);
  assert.equal(length, optimal, 'the expert drives the optimal path of this episode');
  assert.equal(ratio, '1.000');
  for (const r of rows) {
    assert.match(r.cells[0], /^(yes, \d+|no)$/);
    assert.equal(r.cells[2] === '–', r.cells[0] === 'no');
    assert.ok(Number(r.cells[4]) >= Number(r.cells[3]), 'the total is at least the median');
  }
  assert.ok(Number(rows[0].cells[3]) > 0, 'the network\'s decisions are timed');
  const caption = await page.textContent('#comparison caption');
  assert.ok(caption.startsWith(`(${start[0]}, ${start[1]}) → `), caption);
  assert.match(caption, /optimal \d+\.\d, at most \d+ moves$/);
  await page.screenshot({ path: `${OUT}/comparison.png`, fullPage: true });
  assert.ok((await state(page)).steps > 3, 'the robot drove on');
  // A goal walled in: the comparison says why it cannot run; the page keeps going.
  await uploadText(page, 'open.map', openMap(20));
  await waitFor(page, (s) => s.width === 20);
  await page.evaluate(() => window.goselo.setPlaying(false));
  const g = (await state(page)).goal;
  for (let y = 1; y < 19; y++) await page.evaluate((a) => window.goselo.call('paint', a), { x: 10, y, radius: 0, wall: true });
  assert.ok(g.x > 10, 'the goal lies beyond the wall');
  await page.click('#compare');
  await page.waitForSelector('#error:not([hidden])');
  assert.equal(await page.textContent('#compare-status'), '');
  assert.match(await page.textContent('#error'), /Could not compare: the goal cannot be reached/);
  assert.equal(await page.textContent('#compare'), 'Compare policies');
  // On a 512² map VIN's plan takes tens of seconds: the button stops it, the rows so far stay.
  await page.evaluate(() => { document.getElementById('error').hidden = true; });
  await page.selectOption('#map', 'movingai:random512-10-0.map');
  await waitFor(page, (s) => s.width === 512);
  await page.click('#compare');
  await page.waitForFunction(() => document.getElementById('compare-status').textContent === 'running VIN…', null, { timeout: 60000 });
  assert.equal(await page.textContent('#compare'), 'Stop');
  await page.click('#compare');
  await page.waitForFunction(() => document.getElementById('compare-status').textContent === 'stopped');
  assert.deepEqual(await page.$$eval('#comparison tbody tr', (trs) => trs.map((tr) => tr.dataset.policy)), ['cnn', 'expert', 'greedy']);
  assert.equal(await page.textContent('#compare'), 'Compare policies');
  assert.equal(await page.isHidden('#error'), true);
  // A new comparison after a stop starts a new worker.
  await uploadText(page, 'open.map', openMap(20));
  await waitFor(page, (s) => s.width === 20);
  await page.keyboard.press('c');
  await page.waitForFunction(() => document.querySelectorAll('#comparison tbody tr').length === 4, null, { timeout: 60000 });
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
