// Takes the README's screenshot (docs/screenshot.png): the demo on the 8room_000 sample map, a
// scenario of bucket 60, the robot driving route-guided, stopped part of the way.
// Needs the package built (scripts/build-wasm.sh) and Debian's Chromium (scripts/setup.sh).
// Usage: node scripts/screenshot.mjs [out.png] [steps]
import { start, open, waitFor, setSpeed } from '../tests/e2e/helpers.mjs';

const out = process.argv[2] ?? new URL('../docs/screenshot.png', import.meta.url).pathname;
const steps = Number(process.argv[3] ?? 120);
const env = await start();
try {
  const { page, errors } = await open(env);
  await page.setViewportSize({ width: 1400, height: 900 });
  await page.selectOption('#map', 'movingai:8room_000.map');
  await page.waitForSelector('#scen-row:not([hidden])', { timeout: 20000 });
  const first = (await waitFor(page, (s) => s.width === 512)).goal;
  await page.fill('#scen-bucket', '60');
  await page.dispatchEvent('#scen-bucket', 'change');
  await waitFor(page, (s) => s.goal.x !== first.x || s.goal.y !== first.y);
  await page.evaluate(() => window.goselo.setPlaying(true));
  await setSpeed(page, 60);
  await waitFor(page, (s) => s.steps >= steps || s.status !== 'moving', 60000);
  await page.evaluate(() => window.goselo.setPlaying(false));
  await page.waitForTimeout(300);
  await page.screenshot({ path: out });
  if (errors.length) throw new Error(`the page logged errors: ${errors.join('; ')}`);
  console.log(`wrote ${out}`);
} finally {
  await env.close();
}
