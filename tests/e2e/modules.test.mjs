// The page's pure modules under node, no browser: the undo history, the step clock, the
// scenario files, the tour's scoring, the browser check, the cells of a fast stroke and the
// robot's path put together from the worker's parts.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { EditHistory } from '../../www/history.js';
import { pace, budgetUse } from '../../www/ui.js';
import { ScenarioSet } from '../../www/scen.js';
import { Tour, episodeEnd } from '../../www/tour.js';
import { unsupported } from '../../www/support.js';
import { cellsAfter } from '../../www/input.js';
import { POLICIES, CORNERS } from '../../www/share.js';
import { GrowingPath } from '../../www/decisions.js';
import { readFileSync } from 'node:fs';

test('a stroke is kept as the cells it changed, undone, redone, and dropped by a new stroke', () => {
  const h = new EditHistory();
  assert.equal(h.canUndo, false);
  // A 3-wide map: the stroke blocks (1, 0) and frees (2, 1).
  assert.equal(h.record(3, [0, 0, 0, 0, 0, 1], [0, 1, 0, 0, 0, 0]), true);
  assert.equal(h.record(3, [0, 1, 0], [0, 1, 0]), false, 'nothing changed, nothing kept');
  assert.deepEqual(h.undo(), [[1, 0, false], [2, 1, true]]);
  assert.equal(h.canUndo, false);
  assert.equal(h.undo(), null);
  assert.deepEqual(h.redo(), [[1, 0, true], [2, 1, false]]);
  assert.equal(h.redo(), null);
  h.undo();
  h.record(3, [0, 0, 0], [1, 0, 0]);
  assert.equal(h.canRedo, false, 'a new stroke drops what was undone');
  assert.deepEqual(h.undo(), [[0, 0, false]]);
  h.clear();
  assert.equal(h.canUndo || h.canRedo, false);
});

test('the history keeps at most its limit of strokes, the newest', () => {
  const h = new EditHistory(2);
  for (let i = 0; i < 3; i++) h.record(3, [0, 0, 0], [0, 0, 0].map((_, j) => (j === i ? 1 : 0)));
  assert.deepEqual(h.undo(), [[2, 0, false]]);
  assert.deepEqual(h.undo(), [[1, 0, false]]);
  assert.equal(h.undo(), null);
});

/** Steps the clock over frames every `frame` ms for `ms` ms; returns how many steps were due. */
function stepsOver(period, frame, ms, answer = 0) {
  let dueAt = 0, steps = 0, busyUntil = -1;
  for (let now = 0; now < ms; now += frame) {
    if (now < busyUntil) continue; // the worker has not answered yet
    const p = pace(dueAt, now, period);
    dueAt = p.dueAt;
    if (p.due) { steps++; busyUntil = now + answer; }
  }
  return steps;
}

test('the step clock keeps the speed at 60 frames a second, with a worker that answers in 5 ms', () => {
  // Before it, a step was due a period after the last answer, which came a frame later:
  // 60 steps/s gave 30, 30 gave 20 in the page.
  for (const rate of [10, 15, 30, 60]) {
    const steps = stepsOver(1000 / rate, 1000 / 60, 10_000, 5);
    assert.ok(Math.abs(steps - rate * 10) <= 1, `${rate} steps/s: ${steps} in 10 s`);
  }
});

test('after a stall the step clock starts afresh instead of catching up', () => {
  let p = pace(0, 0, 100);
  assert.deepEqual(p, { due: true, dueAt: 100 });
  p = pace(p.dueAt, 5_000, 100); // five seconds late
  assert.deepEqual(p, { due: true, dueAt: 5_100 });
  assert.equal(pace(p.dueAt, 5_050, 100).due, false);
});

test('a scenario file is checked against the map and read one scenario at a time', () => {
  const sc = (bucket, w, h, optimal) => ({ bucket, map: 'maps/x.map', width: w, height: h, start: { x: 0, y: 0 }, goal: { x: bucket, y: 1 }, optimal });
  assert.throws(() => new ScenarioSet('x.scen', [], 8, 8), /no scenario/);
  assert.throws(() => new ScenarioSet('x.scen', [sc(0, 8, 8, 1), sc(1, 9, 8, 2)], 8, 8),
    /scenario 2 is for a 9×8 map \(maps\/x\.map\), the current map is 8×8; load that map first/);
  const set = new ScenarioSet('x.scen', [sc(0, 8, 6, 1), sc(1, 8, 6, 2.25), sc(2, 8, 6, 3)], 8, 6);
  assert.equal(set.size, 3);
  assert.deepEqual([set.clamp(0), set.clamp(2.4), set.clamp(7), set.clamp('x')], [1, 2, 3, 1]);
  assert.deepEqual(set.at(2).goal, { x: 1, y: 1 });
  assert.equal(set.describe(2), 'x.scen: scenario 2 of 3, bucket 1, optimal 2.3 by the file (no corner cutting)');
  // Buckets 0, 0, 2, 5: a bucket the file lacks gives the next one above it.
  const gaps = new ScenarioSet('y.scen', [0, 0, 2, 5].map((b) => sc(b, 8, 6, b + 1)), 8, 6);
  assert.equal(gaps.lastBucket, 5);
  assert.deepEqual([0, 1, 2, 3, 5, 9].map((b) => gaps.firstOfBucket(b)), [1, 3, 3, 4, 4, 4]);
});

test('the moves are shown against the 2x budget, with the verdict once it is known', () => {
  assert.equal(budgetUse({ steps: 3, status: 'moving' }, null), '–');
  assert.equal(budgetUse({ steps: 3, status: 'moving' }, 40), '3 of 40');
  assert.equal(budgetUse({ steps: 40, status: 'arrived' }, 40), '40 of 40: reached within');
  assert.equal(budgetUse({ steps: 41, status: 'moving' }, 40), '41 of 40: over');
  assert.equal(budgetUse({ steps: 41, status: 'arrived' }, 40), '41 of 40: over');
});

test('a tour episode ends on the goal, past the 2x budget or cut off, and is tallied', () => {
  const at = (status, steps) => ({ status, steps });
  assert.equal(episodeEnd(at('moving', 40), 40), null, 'the last move of the budget is still to come');
  assert.equal(episodeEnd(at('arrived', 40), 40), 'within');
  assert.equal(episodeEnd(at('moving', 41), 40), 'over');
  assert.equal(episodeEnd(at('arrived', 41), 40), 'over');
  assert.equal(episodeEnd(at('no_path', 3), 40), 'cut off');
  assert.equal(episodeEnd(at('boxed', 0), null), 'cut off');
  assert.equal(episodeEnd(at('moving', 999), null), null, 'no budget without a path at the start');
  const t = new Tour(5);
  assert.equal(t.describe(), 'tour: no episode decided yet');
  assert.deepEqual([t.nextSeed(), t.nextSeed()], [5, 6]);
  assert.equal(t.lastSeed, 6);
  for (const e of ['within', 'within', 'over']) t.record(e);
  assert.equal(t.episodes, 3);
  assert.equal(t.describe(), 'tour: 3 episodes: 2 reached within 2× budget (66.7 %), 1 over, 0 cut off');
  assert.throws(() => t.record('late'), /not an end of an episode: late/);
  t.clear();
  assert.equal(t.episodes, 0);
  assert.equal(t.nextSeed(), 7, 'a new tally, the seeds go on');
});

test('node 20 passes the browser check: its WebAssembly has SIMD', () => {
  assert.equal(unsupported(), null);
});

test('a stroke that jumps cells fills the line between them, each cell touching the last', () => {
  assert.deepEqual(cellsAfter({ x: 2, y: 3 }, { x: 2, y: 3 }), []);
  assert.deepEqual(cellsAfter({ x: 2, y: 3 }, { x: 5, y: 3 }), [{ x: 3, y: 3 }, { x: 4, y: 3 }, { x: 5, y: 3 }]);
  assert.deepEqual(cellsAfter({ x: 4, y: 4 }, { x: 2, y: 2 }), [{ x: 3, y: 3 }, { x: 2, y: 2 }]);
  for (const [a, b] of [[{ x: 0, y: 0 }, { x: 30, y: 7 }], [{ x: 40, y: 5 }, { x: 3, y: 60 }], [{ x: 9, y: 9 }, { x: 8, y: 1 }]]) {
    const cells = cellsAfter(a, b);
    assert.equal(cells.length, Math.max(Math.abs(b.x - a.x), Math.abs(b.y - a.y)));
    assert.deepEqual(cells.at(-1), b);
    let prev = a;
    for (const c of cells) {
      assert.equal(Math.max(Math.abs(c.x - prev.x), Math.abs(c.y - prev.y)), 1, `${JSON.stringify(prev)} to ${JSON.stringify(c)}`);
      prev = c;
    }
  }
});

test('a scenario file may name the policies and corner rules the page offers, no others', () => {
  const html = readFileSync(new URL('../../index.html', import.meta.url), 'utf8');
  const options = (id) => {
    const select = new RegExp(`<select id="${id}">([\\s\\S]*?)</select>`).exec(html)[1];
    return [...select.matchAll(/<option value="([^"]+)"/g)].map((m) => m[1]);
  };
  assert.deepEqual(POLICIES, options('policy'));
  assert.deepEqual(CORNERS, options('corner'));
});

test('every module main.js imports is preloaded by index.html, and nothing else', () => {
  const html = readFileSync(new URL('../../index.html', import.meta.url), 'utf8');
  const preloaded = [...html.matchAll(/<link rel="modulepreload" href="www\/([^"]+)">/g)].map((m) => m[1]);
  // The static imports from main.js on (the worker's are fetched by the worker).
  const seen = new Set();
  const visit = (name) => {
    if (seen.has(name)) return;
    seen.add(name);
    const text = readFileSync(new URL(`../../www/${name}`, import.meta.url), 'utf8');
    for (const m of text.matchAll(/^import .* from '\.\/([^']+)';$/gm)) visit(m[1]);
  };
  visit('main.js');
  assert.ok(seen.size > 5, `main.js's imports were read: ${[...seen]}`);
  assert.deepEqual([...preloaded].sort(), [...seen].sort());
  assert.equal(new Set(preloaded).size, preloaded.length, 'each once');
});

test('the path is put together from its parts; a path handed out stays as it was', () => {
  const p = new GrowingPath();
  const first = p.take(0, Uint32Array.of(0, 0, 1, 1));
  assert.deepEqual(Array.from(first), [0, 0, 1, 1]);
  // Past the first buffer's 1 024 numbers: it grows, the cells kept.
  let whole = first;
  for (let k = 2; k < 800; k++) whole = p.take(k, Uint32Array.of(k, k));
  assert.equal(whole.length, 1600);
  assert.deepEqual(Array.from(whole.subarray(0, 6)), [0, 0, 1, 1, 2, 2]);
  assert.deepEqual(Array.from(whole.subarray(1596)), [798, 798, 799, 799]);
  assert.deepEqual(Array.from(p.take(800, new Uint32Array(0))), Array.from(whole), 'no new cells');
  // A new episode: a new path, and the one handed out before is unchanged.
  const next = p.take(0, Uint32Array.of(5, 5));
  assert.deepEqual(Array.from(next), [5, 5]);
  assert.equal(whole.length, 1600);
  assert.deepEqual(Array.from(whole.subarray(0, 4)), [0, 0, 1, 1]);
  // A part that does not follow the cells held is refused, and the path held stays.
  assert.throws(() => p.take(3, Uint32Array.of(9, 9)), /a path part from cell 3, but the page holds 1 cells/);
  assert.deepEqual(Array.from(p.take(1, Uint32Array.of(6, 6))), [5, 5, 6, 6]);
});
