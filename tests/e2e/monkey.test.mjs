// The page under a seeded random user: clicks, choices, typed values, strokes, drags of the
// goal and the robot, keys and files of every kind, some bad, at random moments while the
// robot drives. Whatever the order, the page throws nothing, its settings and the worker's
// agree once it is quiet, and it still drives a robot to its goal. (A scratch version of this
// user, reading the status lines too, found the two races that maps.test.mjs and
// policies.test.mjs now test: a map picked while another still loaded, and a map loaded during
// a slow VIN plan; this one, on seeds 1–6, does not hit them.)
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, state, cellPoint, waitFor, openMap } from './helpers.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env.close(); });

const FILES = [
  ['open.map', openMap(30)],
  ['bad.map', 'type octile\nheight 3\nwidth 3\nmap\n.x.\n'],
  ['short.json', '{"format":"goselo-scenario"}'],
  ['open.scen', 'version 1\n0\topen.map\t30\t30\t1\t1\t20\t20\t27.0\n'],
  ['other.scen', 'version 1\n0\topen.map\t31\t30\t1\t1\t20\t20\t27.0\n'],
  ['fake.png', 'not a png'],
  ['junk.json', 'nope'],
];

/** The random user's actions on `page`, drawing from `rnd`. */
function actions(page, rnd) {
  const pick = (a) => a[Math.floor(rnd() * a.length)];
  const anyCell = async () => {
    const s = await state(page);
    return cellPoint(page, Math.floor(rnd() * s.width), Math.floor(rnd() * s.height));
  };
  const slider = (id, values) => async () => page.evaluate(([id, v]) => {
    const e = document.getElementById(id);
    e.value = v;
    e.dispatchEvent(new Event('input'));
  }, [id, pick(values)]);
  return [
    async () => page.click(`#${pick(['play', 'step', 'reset', 'random-goal', 'undo', 'redo', 'clear', 'export', 'share', 'compare', 'generate', 'scen-next', 'weights-shipped'])}`, { timeout: 300 }).catch(() => {}),
    async () => {
      const id = pick(['policy', 'corner', 'map', 'gen-kind']);
      const values = await page.evaluate((id) => [...document.getElementById(id).options].map((o) => o.value), id);
      await page.selectOption(`#${id}`, pick(values));
    },
    async () => page.click(`#${pick(['unknown', 'route', 'tour', 'show-visits', 'show-expert'])}`, { timeout: 300 }).catch(() => {}),
    async () => {
      const id = pick(['gen-size', 'gen-seed', 'goal-seed', 'scen-n', 'scen-bucket', 'spacing']);
      if (!(await page.isVisible(`#${id}`))) return;
      await page.fill(`#${id}`, pick(['0', '-3', '8', '16', '40', '99999', '1.5', '', '1e9']), { timeout: 300 }).catch(() => {});
      await page.press(`#${id}`, 'Enter').catch(() => {});
      await page.locator('h1').click();
    },
    async () => {
      const [a, b, button] = [await anyCell(), await anyCell(), pick(['left', 'right'])];
      await page.mouse.move(a.x, a.y);
      await page.mouse.down({ button });
      await page.mouse.move(b.x, b.y, { steps: 3 });
      await page.mouse.up({ button });
    },
    async () => {
      const s = await state(page);
      const from = rnd() < 0.5 ? s.goal : s.agent;
      const [a, b] = [await cellPoint(page, from.x, from.y), await anyCell()];
      await page.mouse.move(a.x, a.y);
      await page.mouse.down();
      await page.mouse.move(b.x, b.y, { steps: 4 });
      await page.mouse.up();
    },
    async () => page.locator('h1').press(pick([' ', 's', 'r', 'c', 'n', 'g', 'e', 'w', 'Control+z', 'Control+Shift+z', 'Control+y'])),
    async () => {
      const [name, text] = pick(FILES);
      await page.setInputFiles('#upload', { name, mimeType: 'text/plain', buffer: Buffer.from(text) });
    },
    slider('speed', ['1', '30', '60']),
    slider('brush', ['0', '3', '6']),
    async () => page.waitForTimeout(Math.floor(rnd() * 400)),
  ];
}

test('a random user (seeded) breaks nothing: no page error, the settings agree with the worker, the robot still drives', async () => {
  const { page, errors } = await open(env);
  page.on('dialog', (d) => d.dismiss());
  let s = Number(process.env.MONKEY_SEED ?? 1); // another seed: another random user
  const rnd = () => { s = (Math.imul(s, 1664525) + 1013904223) >>> 0; return s / 2 ** 32; };
  const all = actions(page, rnd);
  for (let i = 0; i < 120 && errors.length === 0; i++) {
    await all[Math.floor(rnd() * all.length)]();
    await page.waitForTimeout(30);
  }
  assert.deepEqual(errors, []);
  // Once quiet, the page's settings are the worker's. (A VIN plan over a 512² map takes about
  // 13 s; a setting made in its first second waits until it has run a second, then drops it.)
  const agree = () => {
    const st = window.goselo.snap.state;
    return document.getElementById('policy').value === st.policy && document.getElementById('corner').value === st.cornerRule
      && document.getElementById('unknown').checked === st.unknownTerrain;
  };
  await page.waitForFunction(agree, null, { timeout: 30000 }).catch(() => {});
  const seen = await page.evaluate(() => ({
    page: [document.getElementById('policy').value, document.getElementById('corner').value, document.getElementById('unknown').checked],
    worker: ((st) => [st.policy, st.cornerRule, st.unknownTerrain])(window.goselo.snap.state),
  }));
  assert.deepEqual(seen.worker, seen.page);
  // And it still drives: the expert on a fresh built-in map reaches the goal.
  await page.selectOption('#policy', 'expert');
  await page.selectOption('#map', 'builtin:default');
  await page.selectOption('#map', 'builtin:vin16');
  await page.evaluate(() => { window.goselo.setPlaying(true); });
  const end = await waitFor(page, (st) => st.width === 16 && st.status === 'arrived', 30000);
  assert.equal(end.policy, 'expert');
  assert.deepEqual(errors, []);
  await page.close();
});
