// End-to-end tests of the demo page in headless Chromium: the other policies in the page: VIN (and its slow plans), unknown terrain, compare.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import { start, open, state, path, cellPoint, waitFor, setSpeed, openMap, uploadText, OUT } from './helpers.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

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

/** A 512² open map driven by VIN, and a wait into its first plan (its first step is due
 * within 1/15 s of the policy change, and takes about 13 s): a call made now waits behind it
 * while it is still under the second after which the page drops a slow decision. */
async function inVinsFirstSecond(page) {
  await uploadText(page, 'open512.map', openMap(512));
  await waitFor(page, (s) => s.width === 512 && s.steps >= 3);
  await page.selectOption('#policy', 'vin');
  await waitFor(page, (s) => s.policy === 'vin');
  await page.waitForTimeout(300);
}

test('a map loaded in a slow VIN plan\'s first second stops it once it has run a second, with a new episode there', async () => {
  const { page, errors } = await open(env);
  await inVinsFirstSecond(page);
  const t = Date.now();
  await uploadText(page, 'open30.map', openMap(30));
  // The 512² episode was taken up on the 30² map before ("the episode could not be taken up:
  // the robot's cell … is an obstacle"); and before that the map waited out the plan.
  await page.waitForFunction(() => /^stopped vin's decision after \d+ s; a new episode starts on the map loaded meanwhile$/.test(document.getElementById('status').textContent), null, { timeout: 20000 });
  const s = await waitFor(page, (s) => s.width === 30 && s.policy === 'vin' && s.steps >= 3, 20000);
  const took = Date.now() - t;
  console.log(`the 30² map drove ${took} ms after it was loaded`);
  assert.ok(took < 8000, `the map waited out VIN's plan: ${took} ms`);
  assert.equal(s.status === 'moving' || s.status === 'arrived', true, s.message);
  assert.equal(await page.isHidden('#error'), true);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a policy chosen in a slow VIN plan\'s first second stops it once it has run a second, and the episode goes on', async () => {
  const { page, errors } = await open(env);
  await inVinsFirstSecond(page);
  const before = await state(page);
  const t = Date.now();
  await page.selectOption('#policy', 'cnn');
  await page.waitForFunction(() => /^stopped vin's decision after \d+ s; the robot goes on from where it stood$/.test(document.getElementById('status').textContent), null, { timeout: 20000 });
  const s = await waitFor(page, (s) => s.policy === 'cnn' && s.steps >= before.steps + 3, 20000);
  const took = Date.now() - t;
  console.log(`the CNN drove ${took} ms after it was chosen`);
  assert.ok(took < 8000, `the policy waited out VIN's plan: ${took} ms`);
  assert.deepEqual(s.goal, before.goal);
  assert.equal(s.width, 512);
  assert.deepEqual(errors, []);
  await page.close();
});

test('Reset pressed in a slow VIN plan\'s first second stops it once it has run a second, with a new episode where the robot stands', async () => {
  const { page, errors } = await open(env);
  await inVinsFirstSecond(page);
  const before = await state(page);
  await page.click('#reset');
  await page.waitForFunction(() => /^stopped vin's decision after \d+ s; a new episode starts where the robot stood$/.test(document.getElementById('status').textContent), null, { timeout: 20000 });
  // Not the old episode taken up again: its path is gone, the new one starts where it ended.
  await waitFor(page, (s) => s.policy === 'vin' && s.steps < before.steps, 20000);
  const way = await path(page);
  assert.deepEqual(way.slice(0, 2), [before.agent.x, before.agent.y]);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a map loaded while the page rebuilds its worker after a slow VIN plan is a new map: a map id of its own, and no scenario file of the old map', async () => {
  const { page, errors } = await open(env);
  await uploadText(page, 'open512.map', openMap(512));
  await waitFor(page, (s) => s.width === 512 && s.steps >= 3);
  await page.setInputFiles('#upload', { name: 'open512.map.scen', mimeType: 'text/plain', buffer: Buffer.from('version 1\n0\topen512.map\t512\t512\t1\t1\t400\t400\t565.7\n') });
  await page.waitForSelector('#scen-row:not([hidden])');
  await page.selectOption('#policy', 'vin');
  await page.waitForFunction(() => /vin is deciding: \d+ s so far/.test(document.getElementById('status').textContent), null, { timeout: 20000 });
  const old = await page.evaluate(() => window.goselo.snap.map);
  // Reset drops the plan, and the page rebuilds its worker (a fresh worker, the 512² map
  // loaded again): the map uploaded now comes while it does.
  await page.click('#reset');
  await uploadText(page, 'open30.map', openMap(30));
  const s = await waitFor(page, (s) => s.width === 30 && s.steps >= 1, 20000);
  assert.equal(s.policy, 'vin');
  const now = await page.evaluate(() => window.goselo.snap.map);
  // (It took the 512² map's id, so that edits aimed at that map were made on it: "cell (155,
  // 175) is outside the 30x30 map"; and it kept that map's scenarios.)
  assert.notEqual(now, old, 'the 30² map has an id of its own');
  assert.equal(await page.isHidden('#scen-row'), true, 'the 512² map\'s scenarios are gone');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a MovingAI map picked from the list while a slow VIN plan runs comes with its scenario file', { skip: !existsSync(new URL('../../www/maps/arena.map.scen', import.meta.url)) && 'no sample maps in www/maps' }, async () => {
  const { page, errors } = await open(env);
  await uploadText(page, 'open512.map', openMap(512));
  await waitFor(page, (s) => s.width === 512 && s.steps >= 3);
  await page.selectOption('#policy', 'vin');
  await page.waitForFunction(() => /vin is deciding: \d+ s so far/.test(document.getElementById('status').textContent), null, { timeout: 20000 });
  // The pick drops the plan (the page rebuilds its worker with a load of its own first).
  await page.selectOption('#map', 'movingai:arena.map');
  await page.waitForSelector('#scen-row:not([hidden])', { timeout: 20000 });
  assert.match(await page.textContent('#scen-info'), /^arena\.map\.scen: \d+ scenarios/);
  assert.equal((await state(page)).width, 49);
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
  // The default mode: every policy route-guided, and the caption says so.
  assert.match(caption, /optimal \d+\.\d, at most \d+ moves, route-guided \(waypoints every 16 cells\)$/);
  await page.screenshot({ path: `${OUT}/comparison.png`, fullPage: true });
  assert.ok((await state(page)).steps > 3, 'the robot drove on');
  // A goal walled in: the comparison says why it cannot run; the page keeps going.
  await uploadText(page, 'open.map', openMap(20));
  await waitFor(page, (s) => s.width === 20);
  await page.evaluate(() => window.goselo.setPlaying(false));
  const g = (await state(page)).goal;
  const column = Array.from({ length: 18 }, (_, i) => ({ x: 10, y: i + 1 }));
  await page.evaluate((a) => window.goselo.call('paint', a), { cells: column, radius: 0, wall: true });
  assert.ok(g.x > 10, 'the goal lies beyond the wall');
  await page.click('#compare');
  await page.waitForSelector('#error:not([hidden])');
  assert.equal(await page.textContent('#compare-status'), '');
  assert.match(await page.textContent('#error'), /Could not compare: the goal cannot be reached/);
  assert.equal(await page.textContent('#compare'), 'Compare policies');
  // The episode's start painted over once the robot has left it: said so.
  await uploadText(page, 'open.map', openMap(20));
  await waitFor(page, (s) => s.width === 20 && s.steps === 0 && s.mapVersion === 0);
  await page.evaluate(() => window.goselo.setPlaying(true));
  await waitFor(page, (s) => s.steps >= 2);
  await page.evaluate(() => window.goselo.setPlaying(false));
  const [sx, sy] = await path(page);
  await page.evaluate((a) => window.goselo.call('paint', a), { cells: [{ x: sx, y: sy }], radius: 0, wall: true });
  await page.click('#compare');
  await page.waitForFunction(() => /start/.test(document.getElementById('error').textContent));
  assert.equal(await page.textContent('#error'), `Could not compare: this episode's start (${sx}, ${sy}) has been painted over since; Reset starts an episode where the robot stands`);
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

test('the CNN drives with weights the user loads, on every map after; bad files are refused and the weights kept', async () => {
  const { page, errors } = await open(env);
  // Paused while the bad files are refused, then three steps a second: the robot must still be
  // under way when the good weights come (at 30 steps a second a slow moment let it reach the
  // goal of the 48² map first, in CI on 31eaff9).
  await setSpeed(page, 3);
  await page.evaluate(() => window.goselo.setPlaying(false));
  const weights = (name) => ({ name, mimeType: 'application/octet-stream', buffer: readFileSync(new URL(`../../weights/${name}`, import.meta.url)) });
  const refused = async (files, why) => {
    await page.evaluate(() => { document.getElementById('error').hidden = true; });
    await page.setInputFiles('#weights-file', files);
    await page.waitForSelector('#error:not([hidden])');
    const text = await page.textContent('#error');
    assert.match(text, why);
    assert.match(text, /\(the CNN keeps the weights it had\)$/);
    assert.equal(await page.textContent('#weights-name'), 'shipped');
    assert.equal((await state(page)).customWeights, false);
  };
  await refused([{ name: 'junk.bin', mimeType: 'application/octet-stream', buffer: Buffer.from('not weights') }], /^junk\.bin: cannot read the weights: not a burn binary record of this network/);
  await refused([{ name: 'notes.txt', mimeType: 'text/plain', buffer: Buffer.from('x') }], /notes\.txt: choose a weights file \(\.bin or \.q8\)/);
  await refused([weights('novisits.bin'), weights('novisits.json')], /trained on the 'novisits' input; here the network sees the GOSELO map/);
  // VIN's record is not a GOSELO network's.
  await refused([weights('vin.bin')], /^vin\.bin: cannot read the weights: /);

  await page.evaluate(() => window.goselo.setPlaying(true));
  const before = await waitFor(page, (s) => s.steps >= 2 && s.status === 'moving');
  await page.setInputFiles('#weights-file', [weights('goselo.bin'), weights('goselo.json')]);
  await page.waitForFunction(() => document.getElementById('weights-name').textContent === 'goselo.bin + goselo.json (162,992 parameters)');
  assert.equal(await page.isHidden('#weights-shipped'), false);
  let s = await waitFor(page, (s) => s.customWeights && s.steps > before.steps + 2);
  assert.equal(s.policy, 'cnn');
  assert.equal(await page.isHidden('#error'), true);
  // A new map keeps them.
  await page.selectOption('#map', 'builtin:vin16');
  s = await waitFor(page, (s) => s.width === 16);
  assert.equal(s.customWeights, true);
  await page.click('#weights-shipped');
  await waitFor(page, (s) => !s.customWeights);
  assert.equal(await page.textContent('#weights-name'), 'shipped');
  assert.equal(await page.isHidden('#weights-shipped'), true);
  // The packed file `goselo pack` writes (the shipped weights themselves), no card needed.
  await page.setInputFiles('#weights-file', [weights('goselo.q8')]);
  await page.waitForFunction(() => document.getElementById('weights-name').textContent === 'goselo.q8 (162,992 parameters)');
  await page.click('#weights-shipped');
  await waitFor(page, (s) => !s.customWeights);
  assert.deepEqual(errors, []);
  await page.close();
});
