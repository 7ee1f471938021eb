// Shared set-up of the browser tests: a local server, Debian's Chromium through playwright-core.
import { chromium } from 'playwright-core';
import { mkdirSync } from 'node:fs';
import { serve } from '../../scripts/serve.mjs';

export const OUT = new URL('../../test-output/', import.meta.url).pathname;
mkdirSync(OUT, { recursive: true });

export const CHROMIUM_ARGS = ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage',
  '--disable-background-networking', '--disable-component-update', '--no-first-run', '--disable-sync'];

export async function start() {
  const server = await serve(0);
  const url = `http://127.0.0.1:${server.address().port}/`;
  const browser = await chromium.launch({ executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', args: CHROMIUM_ARGS });
  return { server, url, browser, async close() { await browser.close(); server.close(); } };
}

/** Opens the page and waits until it is interactive; collects console errors. */
export async function open(env, hash = '') {
  const page = await env.browser.newPage({ viewport: { width: 1200, height: 900 } });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(env.url + hash);
  await page.waitForSelector('body[data-ready="1"]', { timeout: 20000 });
  return { page, errors };
}

export const state = (page) => page.evaluate(() => window.goselo.snap.state);
export const path = (page) => page.evaluate(() => Array.from(window.goselo.snap.path));

/** Screen point of the centre of map cell (x, y). */
export async function cellPoint(page, x, y) {
  const box = await page.locator('#world').boundingBox();
  const s = await state(page);
  return { x: box.x + ((x + 0.5) / s.width) * box.width, y: box.y + ((y + 0.5) / s.height) * box.height };
}

export async function waitFor(page, pred, timeout = 30000) {
  const t = Date.now();
  for (;;) {
    const s = await state(page);
    if (pred(s)) return s;
    if (Date.now() - t > timeout) throw new Error(`timed out; last state ${JSON.stringify(s)}`);
    await page.waitForTimeout(100);
  }
}

export async function setSpeed(page, v) {
  await page.evaluate((v) => { const e = document.getElementById('speed'); e.value = String(v); e.dispatchEvent(new Event('input')); }, v);
}

export function openMap(n) {
  const rows = [];
  for (let y = 0; y < n; y++) {
    let r = '';
    for (let x = 0; x < n; x++) r += x === 0 || y === 0 || x === n - 1 || y === n - 1 ? '@' : '.';
    rows.push(r);
  }
  return `type octile\nheight ${n}\nwidth ${n}\nmap\n${rows.join('\n')}\n`;
}

export async function uploadText(page, name, text) {
  await page.setInputFiles('#upload', { name, mimeType: 'text/plain', buffer: Buffer.from(text) });
}

/** A mouse drag with the left button from screen point `a` to `b` in `steps` moves. */
export async function drag(page, a, b, steps) {
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  await page.mouse.move(b.x, b.y, { steps });
  await page.mouse.up();
}

/** The map's rows as the page exports them (`@` a wall), from the top. */
export async function mapRows(page) {
  return (await page.evaluate(() => window.goselo.call('movingai'))).trim().split('\n').slice(4);
}
