// The npm package's entry points called from plain JavaScript with arguments of any type, in a
// seeded random order: every refusal is a JS Error with a message (never a WebAssembly
// RuntimeError, which a number where a string was due gave before), and the module still
// drives afterwards.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { initSync, Navigator } from '../../pkg/goselo.js';

initSync({ module: readFileSync(new URL('../../pkg/goselo_bg.wasm', import.meta.url)) });

/** A seeded generator of calls: [static?, method name, arguments]. */
function calls(seed) {
  let s = seed >>> 0;
  const rnd = () => { s = (Math.imul(s, 1664525) + 1013904223) >>> 0; return s / 2 ** 32; };
  const pick = (a) => a[Math.floor(rnd() * a.length)];
  const numbers = [0, 1, 2, 3, -1, 5, 47, 48, 63, 64, 1e9, -1e9, NaN, Infinity, -Infinity, 0.5, 2 ** 31,
    2 ** 32, -0, 7.9];
  const others = ['x', '', 'cnn', 'vin', 'expert', 'cut', 'nocut', 'default', null, undefined, true, {}, [],
    [1, 2], new Uint8Array(3), new Uint32Array([1, 2, 3])];
  const any = () => (rnd() < 0.5 ? pick(numbers) : pick(others));
  const num = () => (rnd() < 0.8 ? pick(numbers) : pick(others));
  const bytes = () => pick([new Uint8Array(10), [], 'x', null, 5, {}, [300, -1, 'a'], new Uint8Array(326144)]);
  const path = () => pick([new Uint32Array([0, 1, 2]), [1e9], [], [NaN], 'x', 5, {}, [-1, 2.5, 'a'],
    new Uint32Array(400).map((_, i) => 1 + (i % 40))]);
  const statics = {
    fromBuiltin: () => [any()],
    fromMovingAi: () => [pick(['', 'type octile\nheight 3\nwidth 3\nmap\n...\n...\n...\n',
      'type octile\nheight 99999\nwidth 99999\nmap\n', 1, null, true, {}])],
    fromRgba: () => [num(), num(), pick([new Uint8Array(16), [], null, 5, new Uint8Array(4 * 20 * 20)])],
    generate: () => [pick(['vin', 'maze', 'offices', 'bogus', 1, {}, null]), num(), num(), num()],
    parseScenarios: () => [pick(['', 'version 1\n', 'junk', null, 7, {}])],
  };
  const methods = {
    budgetSteps: () => [num()], compare: () => [pick([['expert'], ['bogus'], [], [1], 'cnn', null, 3]), num()],
    encoding: () => [], expertPath: () => [], newEpisode: () => [], optimalLength: () => [],
    paint: () => [num(), num(), num(), any()], randomGoal: () => [num()],
    resume: () => [path(), pick([null, undefined, new Uint8Array(5), 'x', 5])],
    setCell: () => [num(), num(), any()], setCornerRule: () => [any()], setGoal: () => [num(), num()],
    setPolicy: () => [any()], setRobot: () => [num(), num()], setTask: () => [num(), num(), num(), num()], setRoute: () => [any(), num()], updateRoute: () => [],
    setUnknownTerrain: () => [any()], setWeights: () => [bytes(), pick([null, undefined, '{}', 'nope', 4, {}])],
    state: () => [], step: () => [], toMovingAi: () => [], useShippedWeights: () => [],
  };
  return function* (n) {
    for (let i = 0; i < n; i++) {
      const isStatic = rnd() < 0.1;
      const table = isStatic ? statics : methods;
      const name = pick(Object.keys(table));
      yield [isStatic, name, table[name]()];
    }
  };
}

const show = (args) => args.map((a) => (ArrayBuffer.isView(a) && a.length > 8 ? `[${a.length} values]`
  : JSON.stringify(a) ?? String(a))).join(', ');

test('any arguments from plain JS give a result or an Error that says why, and the module goes on', () => {
  let refused = 0;
  let done = 0;
  for (const seed of [1, 2, 3]) {
    let nav = Navigator.generate('vin', 20, 20, seed);
    for (const [isStatic, name, args] of calls(seed)(700)) {
      try {
        const r = isStatic ? Navigator[name](...args) : nav[name](...args);
        if (r instanceof Navigator) { nav.free(); nav = r; }
        done++;
      } catch (e) {
        const what = `${isStatic ? 'Navigator.' : ''}${name}(${show(args)}) threw ${e?.constructor?.name}: ${e}`;
        // The binding's own Error, never a RuntimeError (a panic) nor a TypeError of the glue
        // (a null where bytes were due threw "Cannot read properties of null").
        assert.ok(e instanceof Error && e.constructor === Error, what);
        assert.ok(e.message.length > 0, what);
        refused++;
      }
    }
    nav.free();
  }
  assert.ok(refused > 300 && done > 300, `${done} calls answered, ${refused} refused`);
  // The module is sound after all that: a fresh robot reaches its goal.
  const nav = Navigator.fromBuiltin('vin16');
  nav.setPolicy('expert');
  let report;
  for (let i = 0; i < 200 && report?.status !== 'arrived'; i++) report = nav.step();
  assert.equal(report.status, 'arrived');
});

test('the page\'s copy of the widest waypoint spacing is the module\'s', async () => {
  const { MAX_SPACING } = await import('../../www/share.js');
  assert.equal(MAX_SPACING, Navigator.maxSpacing());
  const nav = Navigator.fromBuiltin('default');
  nav.setRoute(true, MAX_SPACING);
  assert.throws(() => nav.setRoute(true, MAX_SPACING + 1), /spacing/);
  nav.free();
});
