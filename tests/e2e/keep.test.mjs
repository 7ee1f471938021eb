// End-to-end tests of what the page keeps: the world being edited survives a reload (kept in
// the browser's storage and offered back), a world too large for the storage is said, and a
// decision worker that dies is replaced on the same world, the robot driving on.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, state, path, cellPoint, waitFor, openMap, uploadText, drag, mapRows } from './helpers.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

/** The world the page has kept in the browser's storage, parsed, or null. */
const keptWorld = (page) => page.evaluate(() => {
  const text = localStorage.getItem('goselo.world');
  return text ? { ...JSON.parse(text), scenario: JSON.parse(JSON.parse(text).scenario) } : null;
});

test('a reload mid-edit offers the painted world back, and Restore brings it with its robot, goal and settings', async () => {
  const { page, errors } = await open(env);
  await uploadText(page, 'open40.map', openMap(40));
  const s0 = await waitFor(page, (s) => s.width === 40);
  await page.evaluate(() => window.goselo.setPlaying(false));
  await page.evaluate(() => { document.getElementById('brush').value = '0'; });
  // A wall along row 20, x 10..25, away from the robot and the goal (the far corners).
  assert.ok(Math.abs(s0.agent.y - 20) > 8 && Math.abs(s0.goal.y - 20) > 8);
  await drag(page, await cellPoint(page, 10, 20), await cellPoint(page, 25, 20), 30);
  await page.waitForFunction(() => !document.getElementById('undo').disabled, null, { timeout: 5000 });
  await page.selectOption('#corner', 'cut');
  await page.selectOption('#policy', 'greedy');
  await waitFor(page, (s) => s.policy === 'greedy' && s.cornerRule === 'cut');
  const rows = await mapRows(page);
  assert.equal(rows[20].slice(10, 26), '@'.repeat(16));
  // Kept within the keeper's half second, with the wall, the robot, the goal and the settings.
  let kept = null;
  for (let t = Date.now(); Date.now() - t < 5000; await page.waitForTimeout(100)) {
    kept = await keptWorld(page);
    if (kept?.scenario.policy === 'greedy' && kept.scenario.corner === 'cut') break;
  }
  assert.equal(kept?.scenario.width, 40, JSON.stringify(kept));
  assert.deepEqual([kept.scenario.policy, kept.scenario.corner, kept.unknown], ['greedy', 'cut', false]);
  const s1 = await state(page);

  await page.reload();
  await page.waitForSelector('body[data-ready="1"]', { timeout: 20000 });
  // The page opens on its default map and offers the kept world back.
  await page.waitForSelector('#restore:not([hidden])', { timeout: 5000 });
  assert.match(await page.textContent('#restore-text'), /40×40 world you were editing/);
  assert.notEqual((await state(page)).width, 40);
  // While offered, the kept world is not written over by the default map the page drives on.
  await page.waitForTimeout(800);
  assert.equal((await keptWorld(page))?.scenario.width, 40);
  await page.click('#restore-yes');
  const s2 = await waitFor(page, (s) => s.width === 40);
  assert.deepEqual(await mapRows(page), rows);
  // The restored episode starts where the robot stood (it may have stepped since).
  assert.deepEqual((await path(page)).slice(0, 2), [s1.agent.x, s1.agent.y]);
  assert.deepEqual([s2.goal, s2.policy, s2.cornerRule], [s1.goal, 'greedy', 'cut']);
  assert.equal(await page.inputValue('#policy'), 'greedy');
  assert.equal(await page.isHidden('#restore'), true);

  // Discard: the offer goes, and the next reload offers the world on the screen, not the old one.
  await page.reload();
  await page.waitForSelector('#restore:not([hidden])', { timeout: 20000 });
  await page.click('#restore-no');
  assert.equal(await page.isHidden('#restore'), true);
  const fresh = await state(page);
  let after = null;
  for (let t = Date.now(); Date.now() - t < 5000; await page.waitForTimeout(100)) {
    after = await keptWorld(page);
    if (after?.scenario.width === fresh.width) break;
  }
  assert.equal(after?.scenario.width, fresh.width);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a world the browser\'s storage refuses is said, not lost in silence', async () => {
  const { page } = await open(env);
  await page.evaluate(() => {
    window.realSetItem = Storage.prototype.setItem;
    Storage.prototype.setItem = function setItem() { throw new DOMException('the quota is spent', 'QuotaExceededError'); };
  });
  await uploadText(page, 'open30.map', openMap(30));
  await waitFor(page, (s) => s.width === 30);
  await page.waitForFunction(() => !document.getElementById('keep-warning').hidden, null, { timeout: 5000 });
  const text = await page.textContent('#keep-warning');
  assert.match(text, /^this world \(1 KB\) is too large for the browser's storage, so a reload will not bring it back; Export JSON keeps it \(QuotaExceededError\)$/);
  // Once the storage takes the world again, the warning goes.
  await page.evaluate(() => { Storage.prototype.setItem = window.realSetItem; });
  await page.evaluate(() => window.goselo.call('paint', { cells: [{ x: 15, y: 15 }], radius: 0, wall: true, map: window.goselo.snap.map }));
  await page.waitForFunction(() => document.getElementById('keep-warning').hidden, null, { timeout: 5000 });
  await page.close();
});

test('a decision worker that dies is replaced on the same world and the robot drives on from where it was', async () => {
  const { page, errors } = await open(env);
  await uploadText(page, 'open60.map', openMap(60));
  await waitFor(page, (s) => s.width === 60 && s.steps >= 5);
  await page.evaluate(() => window.goselo.setPlaying(false));
  // A wall painted just before, so that the world the fresh worker gets is the edited one.
  await page.evaluate(() => window.goselo.call('paint', { cells: [{ x: 30, y: 5 }], radius: 1, wall: true, map: window.goselo.snap.map }));
  const rows = await mapRows(page);
  const before = await state(page);
  const trail = await path(page);
  await page.evaluate(() => {
    const w = window.goselo.worker.worker;
    w.terminate();
    w.onerror(new ErrorEvent('error', { message: 'killed by the test' }));
  });
  await page.waitForFunction(() => document.getElementById('status').textContent.includes('a fresh one took over'), null, { timeout: 10000 });
  assert.match(await page.textContent('#status'), /the decision worker stopped \(killed by the test\); a fresh one took over; the robot goes on from where it stood/);
  const taken = await state(page);
  assert.deepEqual([taken.agent, taken.goal, taken.steps], [before.agent, before.goal, before.steps]);
  assert.deepEqual((await path(page)).slice(0, trail.length), trail);
  assert.deepEqual(await mapRows(page), rows);
  await page.evaluate(() => window.goselo.setPlaying(true));
  await waitFor(page, (s) => s.steps > before.steps + 3);
  assert.deepEqual((await path(page)).slice(0, trail.length), trail, 'the same episode, driven on');
  assert.equal(await page.isHidden('#error'), true, await page.textContent('#error'));
  assert.deepEqual(errors, []);
  await page.close();
});

test('a kept world that cannot be read is refused with the reason, and the map on the screen stays', async () => {
  const { page } = await open(env);
  // (The keeper paused, so that the world on the screen is not kept over it before the reload.)
  await page.evaluate(() => { window.goselo.keeper.paused = true; });
  await page.evaluate(() => localStorage.setItem('goselo.world', JSON.stringify({ scenario: '{"format":"goselo-scenario","version":1,"width":0,"height":3,"cells":"0","robot":{"x":0,"y":0},"goal":{"x":1,"y":1}}', unknown: false })));
  await page.reload();
  await page.waitForSelector('#restore:not([hidden])', { timeout: 20000 });
  const before = await state(page);
  await page.click('#restore-yes');
  await page.waitForFunction(() => !document.getElementById('error').hidden, null, { timeout: 5000 });
  assert.match(await page.textContent('#error'), /^The kept world: .*width must be a whole number from 1 to 2048/);
  assert.equal((await state(page)).width, before.width);
  await page.close();
});
