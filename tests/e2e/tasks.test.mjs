// End-to-end tests of the demo page in headless Chromium: random goals, their seeds, and the tour.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, state, path, waitFor, setSpeed, openMap, uploadText, OUT } from './helpers.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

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
