// Soak test of the page in headless Chromium: MINUTES (default 30) on the tour at full speed,
// a stroke painted or erased with the mouse every few seconds, a generated map every minute
// and a policy switch now and then, all from one seed. The JS heap (after a garbage
// collection) and the decision worker's wasm memory are sampled every 20 s. Prints the samples
// as JSON lines and a summary; exits 1 on a console error or memory that grows by more than
// 10 % after the first tenth of the run.
// Usage: node scripts/soak-page.mjs [MINUTES] [SEED]   (after bash scripts/build-wasm.sh)
import { chromium } from 'playwright-core';
import { serve } from './serve.mjs';

const MINUTES = Number(process.argv[2] ?? 30);
const SEED = Number(process.argv[3] ?? 1);
const ARGS = ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--disable-background-networking', '--no-first-run'];

let a = SEED >>> 0;
function random() {
  a = (a + 0x6d2b79f5) >>> 0;
  let t = Math.imul(a ^ (a >>> 15), 1 | a);
  t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
  return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
}
const pick = (xs) => xs[Math.floor(random() * xs.length)];

const server = await serve(0);
const browser = await chromium.launch({ executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', args: ARGS });
const page = await browser.newPage({ viewport: { width: 1200, height: 900 } });
const errors = [];
page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
page.on('pageerror', (e) => errors.push(String(e)));
await page.goto(`http://127.0.0.1:${server.address().port}/`);
await page.waitForSelector('body[data-ready="1"]', { timeout: 30000 });
const cdp = await page.context().newCDPSession(page);
await cdp.send('Performance.enable');
await page.evaluate(() => { const e = document.getElementById('speed'); e.value = e.max; e.dispatchEvent(new Event('input')); });
await page.check('#tour');

async function sample(t) {
  await cdp.send('HeapProfiler.collectGarbage');
  const { metrics } = await cdp.send('Performance.getMetrics');
  const heap = metrics.find((m) => m.name === 'JSHeapUsedSize').value;
  const wasm = await page.evaluate(() => window.goselo.call('memory'));
  const s = await page.evaluate(() => window.goselo.snap.state);
  return { minutes: Number((t / 60000).toFixed(2)), heapBytes: heap, wasmBytes: wasm, map: `${s.width}x${s.height}`, steps: s.steps };
}

const counts = { strokes: 0, maps: 0, policies: 0 };
const t0 = Date.now();
const series = [await sample(0)];
let nextSample = 20000, nextMap = Math.min(60000, MINUTES * 6000);
while (Date.now() - t0 < MINUTES * 60000) {
  await page.waitForTimeout(1000 + Math.floor(random() * 3000));
  const box = await page.locator('#world').boundingBox();
  const at = () => ({ x: box.x + box.width * (0.1 + 0.8 * random()), y: box.y + box.height * (0.1 + 0.8 * random()) });
  await page.check(`input[name=tool][value=${random() < 0.6 ? 'wall' : 'erase'}]`);
  const [p, q] = [at(), at()];
  await page.mouse.move(p.x, p.y);
  await page.mouse.down();
  await page.mouse.move(q.x, q.y, { steps: 10 });
  await page.mouse.up();
  counts.strokes++;
  if (random() < 0.1) {
    await page.selectOption('#policy', pick(['cnn', 'expert', 'greedy', 'cnn']));
    counts.policies++;
  }
  const t = Date.now() - t0;
  if (t >= nextMap) {
    nextMap += 60000;
    await page.selectOption('#gen-kind', pick(await page.$$eval('#gen-kind option', (os) => os.map((o) => o.value))));
    // The largest first, inside the first tenth: the wasm memory grows to the largest map
    // once, and what comes after must stay level.
    await page.fill('#gen-size', String(counts.maps === 0 ? 256 : pick([32, 64, 128, 256])));
    await page.fill('#gen-seed', String(Math.floor(random() * 1e6)));
    await page.click('#generate');
    counts.maps++;
  }
  if (t >= nextSample) {
    nextSample += 20000;
    const m = await sample(t);
    series.push(m);
    console.log(JSON.stringify(m));
  }
}
const tour = await page.textContent('#tour-info');
series.push(await sample(Date.now() - t0));
await browser.close();
server.close();

const after = series.filter((m) => m.minutes >= MINUTES / 10);
const growth = (key) => (Math.max(...after.map((m) => m[key])) - after[0][key]) / after[0][key];
const mb = (b) => (b / 2 ** 20).toFixed(1);
const range = (key) => ({ start: mb(series[0][key]), peak: mb(Math.max(...series.map((m) => m[key]))), end: mb(series.at(-1)[key]) });
const summary = {
  minutes: MINUTES, seed: SEED, ...counts, tour, consoleErrors: errors.length,
  heapMB: range('heapBytes'), wasmMB: range('wasmBytes'),
  growthAfterFirstTenth: { heap: Number((100 * growth('heapBytes')).toFixed(2)), wasm: Number((100 * growth('wasmBytes')).toFixed(2)) },
};
console.log(JSON.stringify(summary));
for (const e of errors.slice(0, 5)) console.error(`console error: ${e}`);
if (errors.length || summary.growthAfterFirstTenth.heap > 10 || summary.growthAfterFirstTenth.wasm > 10) process.exit(1);
