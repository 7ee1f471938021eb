// End-to-end tests of the demo page in headless Chromium: maps and tasks from files and links: .map uploads, .scen files, the sample maps, shared links.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import { start, open, state, path, cellPoint, waitFor, setSpeed, openMap, uploadText, drag, mapRows, OUT } from './helpers.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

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

test('while a big map\'s optimal length is computed the page shows none, not the last map\'s, nor its "goal reached"', async () => {
  const { page, errors } = await open(env);
  await setSpeed(page, 60);
  const first = await waitFor(page, (s) => s.status === 'arrived');
  // Every frame from here: the map, the optimal length and the status line as shown.
  await page.evaluate(() => {
    window.__frames = [];
    const row = (name) => [...document.querySelectorAll('#stats dt')].find((d) => d.textContent === name)?.nextElementSibling.textContent;
    const frame = () => {
      window.__frames.push({ map: row('map'), optimal: row('optimal'), status: document.getElementById('status').textContent });
      if (window.__frames.length < 3000) requestAnimationFrame(frame);
    };
    requestAnimationFrame(frame);
  });
  await page.waitForFunction(() => window.__frames.length > 0);
  const before = await page.evaluate(() => window.__frames.at(-1));
  assert.equal(before.status, 'goal reached', `${first.width}² map`);
  // 1024²: the page waits a few hundred ms for the optimal length, the budget and the path.
  await uploadText(page, 'open1024.map', openMap(1024));
  await page.waitForFunction((old) => ((f) => f.map === '1024×1024' && !['–', old].includes(f.optimal))(window.__frames.at(-1)), before.optimal, { timeout: 30000 });
  const frames = await page.evaluate(() => window.__frames.filter((f) => f.map === '1024×1024'));
  const final = frames.at(-1).optimal;
  assert.match(final, /^\d+\.\d$/);
  assert.notEqual(final, before.optimal);
  for (const f of frames) {
    assert.ok(f.optimal === '–' || f.optimal === final, `the last map's optimal length shown: ${JSON.stringify(f)}`);
    assert.notEqual(f.status, 'goal reached', `the last map's status shown: ${JSON.stringify(f)}`);
  }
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

test('a generated map\'s size and seed are refused as typed, with the field\'s range, and the map kept', async () => {
  const { page, errors } = await open(env);
  const mapId = () => page.evaluate(() => window.goselo.snap.map);
  const before = await mapId();
  const tries = [
    ['0', '1', /^The size "0" is not a whole number from 8 to 512 \(the map is unchanged\)$/],
    ['1.5', '1', /^The size "1\.5" is not a whole number from 8 to 512/],
    ['', '1', /^The size "" is not a whole number from 8 to 512/],
    ['600', '1', /^The size "600" is not a whole number from 8 to 512/],
    // (A blank seed was seed 0.)
    ['16', '', /^The seed "" is not a whole number from 0 to 4294967295 \(the map is unchanged\)$/],
    ['16', '-1', /^The seed "-1" is not a whole number from 0 to 4294967295/],
  ];
  for (const [size, seed, want] of tries) {
    await page.fill('#gen-size', size);
    await page.fill('#gen-seed', seed);
    await page.click('#generate');
    await page.waitForSelector('#error:not([hidden])', { timeout: 5000 });
    assert.match(await page.textContent('#error'), want);
    await page.click('#error'); // dismissed
  }
  await page.waitForTimeout(300);
  assert.equal(await mapId(), before, 'no map was loaded');
  await page.fill('#gen-size', '8');
  await page.fill('#gen-seed', '2');
  await page.click('#generate');
  await waitFor(page, (s) => s.width === 8 && s.height === 8);
  assert.equal(await page.isHidden('#error'), true);
  assert.deepEqual(errors, []);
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

test('a link cut short opens the page on its default map and says the link is damaged', async () => {
  const { page } = await open(env, '#s=eyJmb3JtYXQiOiJnb3NlbG8tc2NlbmFyaW8iLCJ2ZXJzaW9uIjoxLCJ3aWR0aCI6M');
  assert.equal(await page.isHidden('#error'), false);
  assert.match(await page.textContent('#error'), /^The link's scenario: the link is damaged: 65 base64 characters, which no scenario encodes to/);
  assert.ok((await state(page)).width > 0, 'the default map is loaded');
  await page.close();
});

test('a scenario JSON that names no policy of the page, too big a map or a robot on a wall is refused, and the policy and corner rule stay', async () => {
  const { page, errors } = await open(env);
  await uploadText(page, 'open.map', openMap(12));
  await waitFor(page, (s) => s.width === 12);
  await page.selectOption('#policy', 'expert');
  await waitFor(page, (s) => s.policy === 'expert');
  const scenario = { format: 'goselo-scenario', version: 1, width: 4, height: 3, cells: 'c', robot: { x: 0, y: 0 }, goal: { x: 3, y: 2 } };
  const cases = [
    [{ policy: 'telepathy' }, /policy must be one of cnn, vin, expert, greedy, got "telepathy"/],
    [{ corner: 'sideways' }, /corner must be one of nocut, cut, got "sideways"/],
    [{ width: 40000, height: 40000, cells: '0' }, /width must be a whole number from 1 to 2048, got 40000/],
    // A field left out is named (before: "width must be a whole number from 1 to 2048, got undefined").
    [{ width: undefined }, /the scenario has no width \(/],
    [{ goal: undefined }, /the scenario has no goal \(/],
    // Read, then refused by the map: the policy and corner the file named are taken back.
    [{ policy: 'vin', corner: 'cut', cells: '0,1,b', robot: { x: 0, y: 0 } }, /cell \(0, 0\) is an obstacle/],
  ];
  for (const [change, reason] of cases) {
    await uploadText(page, `s${cases.indexOf(change)}.json`, JSON.stringify({ ...scenario, ...change }));
    await page.waitForSelector('#error:not([hidden])', { timeout: 5000 });
    assert.match(await page.textContent('#error'), reason);
    assert.deepEqual(await page.evaluate(() => [document.getElementById('policy').value, document.getElementById('corner').value]), ['expert', 'nocut'], JSON.stringify(change));
    const s = await state(page);
    assert.deepEqual([s.width, s.policy, s.cornerRule], [12, 'expert', 'nocut'], JSON.stringify(change));
    await page.click('#error');
  }
  // Before, the page took the first two: its list showed no policy (or no corner rule) while
  // the robot drove with the worker's default.
  await uploadText(page, 'good.json', JSON.stringify({ ...scenario, policy: 'greedy', corner: 'cut' }));
  const s = await waitFor(page, (t) => t.width === 4 && t.policy === 'greedy' && t.cornerRule === 'cut');
  assert.deepEqual(s.goal, { x: 3, y: 2 });
  assert.deepEqual(errors, []);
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
  // (The stats are drawn on the next frame after the snapshot that says arrived.)
  await page.waitForFunction(() => /2× budget\d+ of 30: reached within/.test(document.getElementById('stats').textContent), null, { timeout: 5000 })
    .catch(() => {});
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
  // One step a second until the tour is on: task 1 must not end before it starts, or the tour
  // (rightly) skips it and tallies one episode.
  await setSpeed(page, 1);
  await page.fill('#scen-bucket', '0');
  await page.dispatchEvent('#scen-bucket', 'change');
  await waitFor(page, (s) => s.goal.x === 17 && s.goal.y === 17);
  // The tour goes through the file's tasks in turn: 1 is reached, then 2, and 3 (its start is
  // the border wall) ends the tour with the reason.
  await page.click('#error');
  await page.check('#tour');
  assert.notEqual((await state(page)).status, 'arrived', 'task 1 still under way when the tour starts');
  await setSpeed(page, 60);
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
  await drag(page, from, to, 5);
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

test('a map picked while the one picked before is still loading: the last pick wins, with its own scenario file', { skip: !existsSync(new URL('../../www/maps/8room_000.map.scen', import.meta.url)) && 'no sample maps in www/maps' }, async () => {
  const { page, errors } = await open(env);
  const info = () => page.evaluate(() => ({
    error: document.getElementById('error').hidden ? '' : document.getElementById('error').textContent,
    scen: document.getElementById('scen-row').hidden ? null : document.getElementById('scen-info').textContent,
  }));
  // A 512² map, then at once a built-in one: its scenario file arrived late and was checked
  // against the built-in map ("scenario 1 is for a 512×512 map … load that map first").
  await page.selectOption('#map', 'movingai:random512-10-0.map');
  await page.selectOption('#map', 'builtin:vin16');
  await page.waitForTimeout(3000);
  assert.equal((await state(page)).width, 16);
  assert.deepEqual(await info(), { error: '', scen: null });
  // Two maps of one size: the second one's map and scenarios, not the first one's.
  await page.selectOption('#map', 'movingai:maze512-32-0.map');
  await page.selectOption('#map', 'movingai:8room_000.map');
  await page.waitForFunction(() => /^8room_000/.test(document.getElementById('scen-info').textContent), null, { timeout: 10000 });
  await page.waitForTimeout(2000);
  const file = readFileSync(new URL('../../www/maps/8room_000.map', import.meta.url), 'utf8').trim().split('\n').slice(4);
  assert.deepEqual((await mapRows(page)).map((r) => r.replace(/[^@]/g, '.')), file.map((r) => r.replace(/[^.G S]/g, '@').replace(/[G S]/g, '.')));
  assert.match((await info()).scen, /^8room_000\.map\.scen: 1940 scenarios/);
  assert.deepEqual(errors, []);
  await page.close();
});

/** The tour's first `n` goals on an open 20² map, the robot driving from far_pair's start. */

/** Keeps the page's worker busy for a few seconds (a long scenario file to read), so that the
 * calls the page makes meanwhile wait behind it; resolves once the reading has begun, to
 * `{ took }`: a promise of how long it took, in ms. */
async function busyWorker(page) {
  const text = 'version 1\n' + '0\tx.map\t40\t40\t1\t1\t2\t2\t1.41421356\n'.repeat(150000);
  const took = page.evaluate((text) => {
    const t = performance.now();
    const read = window.goselo.call('scenarios', { text });
    window.busy = true;
    return read.then(() => performance.now() - t);
  }, text);
  await page.waitForFunction(() => window.busy);
  return { took };
}

test('a stroke and a goal drag made while a new map loads are dropped, not made on the new map', async () => {
  const { page, errors } = await open(env);
  await page.evaluate(() => { document.getElementById('brush').value = '0'; });
  const mapId = () => page.evaluate(() => window.goselo.snap.map);
  // The new map: a generated 40² world (seed 3), as it loads.
  const generate = async () => {
    await page.selectOption('#gen-kind', 'vin');
    await page.fill('#gen-size', '40');
    await page.fill('#gen-seed', '3');
    await page.click('#generate');
  };
  let before = await mapId();
  await generate();
  await page.waitForFunction((m) => window.goselo.snap.map !== m, before);
  const fresh = await state(page);
  const freshRows = await mapRows(page);
  // The map shown: an open 40² map of the same size, the robot paused.
  before = await mapId();
  await uploadText(page, 'open40.map', openMap(40));
  await page.waitForFunction((m) => window.goselo.snap.map !== m, before);
  await page.evaluate(() => window.goselo.setPlaying(false));
  const open40 = await state(page);
  before = await mapId();
  // The worker busy (a long scenario file to read), and the new map's load waiting behind it:
  // the page still shows the open map while the user paints and drags the goal on it.
  const { took: busyMs } = await busyWorker(page);
  await generate();
  // The goal dragged to (20, 10), and a stroke begun along row 20 from x 5 to 20 ...
  await drag(page, await cellPoint(page, open40.goal.x, open40.goal.y), await cellPoint(page, 20, 10), 5);
  await page.mouse.move(...Object.values(await cellPoint(page, 5, 20)));
  await page.mouse.down();
  await page.mouse.move(...Object.values(await cellPoint(page, 20, 20)), { steps: 4 });
  assert.equal(await mapId(), before, 'the drag and the stroke were begun while the open map was shown');
  console.log(`worker busy for ${Math.round(await busyMs)} ms`);
  // ... and ended to x 34 once the new map is shown.
  await page.waitForFunction((m) => window.goselo.snap.map !== m, before);
  await page.mouse.move(...Object.values(await cellPoint(page, 34, 20)), { steps: 4 });
  await page.mouse.up();
  await page.waitForTimeout(300);
  // Neither reached the new map: its walls and goal are its own, nothing is shown, and there
  // is no stroke to undo (not the difference between the two maps).
  assert.deepEqual(await mapRows(page), freshRows);
  assert.deepEqual((await state(page)).goal, fresh.goal);
  assert.equal(await page.isHidden('#error'), true, await page.textContent('#error'));
  assert.equal(await page.isDisabled('#undo'), true, 'nothing to undo on the new map');
  // Edits on the map shown are made as before (the robot paused away from the stroke).
  await page.evaluate(() => window.goselo.setPlaying(false));
  await page.waitForTimeout(200);
  const s = await state(page);
  const y = [5, 20, 35].find((r) => Math.abs(r - s.agent.y) > 2 && Math.abs(r - s.goal.y) > 2);
  await drag(page, await cellPoint(page, 3, y), await cellPoint(page, 12, y), 5);
  await page.waitForFunction(() => !document.getElementById('undo').disabled, null, { timeout: 5000 });
  assert.ok((await mapRows(page))[y].slice(3, 13).split('').every((c) => c === '@'), `row ${y}`);
  assert.deepEqual(errors, []);
  await page.close();
});

test('Compare pressed while a new map loads compares on the new map, with its robot and goal', async () => {
  const { page, errors } = await open(env);
  await uploadText(page, 'open40.map', openMap(40));
  const open40 = await waitFor(page, (s) => s.width === 40);
  await page.evaluate(() => window.goselo.setPlaying(false));
  const { took: busy } = await busyWorker(page);
  await page.selectOption('#map', 'builtin:vin16');
  await page.click('#compare');
  assert.equal((await state(page)).width, 40, 'Compare pressed while the open map was shown');
  await busy;
  await page.waitForFunction(() => document.querySelectorAll('#comparison tr').length >= 5, null, { timeout: 60000 });
  const s = await state(page);
  assert.equal(s.width, 16);
  assert.notDeepEqual(s.goal, open40.goal);
  // The table's caption names the task: the new map's episode start and goal.
  const [x, y] = await path(page);
  const caption = await page.textContent('#comparison caption');
  assert.ok(caption.startsWith(`(${x}, ${y}) → (${s.goal.x}, ${s.goal.y})`), caption);
  assert.equal(await page.isHidden('#error'), true, await page.textContent('#error'));
  assert.deepEqual(errors, []);
  await page.close();
});
