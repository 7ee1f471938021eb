// Small UI helpers: typed numbers, status line, stats, the ms-per-decision plot.

/** The whole number typed in the input `field` (the page's `name` for it) if it is one from
 * `lo` to `hi`: `{ value }`, else `{ error }`, the refusal in words. */
export function typedWhole(field, name, lo, hi) {
  const v = Number(field.value);
  if (field.value.trim() !== '' && Number.isInteger(v) && v >= lo && v <= hi) return { value: v };
  return { error: `The ${name} "${field.value}" is not a whole number from ${lo} to ${hi}` };
}

export function say(el, text, kind = 'info') {
  if (el.textContent !== text) el.textContent = text;
  if (el.dataset.kind !== kind) el.dataset.kind = kind;
}

/** The stats each element shows (its HTML): set again only when it changes, since the page
 * calls `showStats` every frame. */
const shown = new WeakMap();

export function showStats(el, s, extra) {
  const ratio = extra.optimal > 0 && s.status === 'arrived' ? (s.pathLength / extra.optimal).toFixed(3) : '–';
  const rows = [
    ['steps', s.steps], ['path length', s.pathLength.toFixed(1)],
    ['optimal', extra.optimal > 0 ? extra.optimal.toFixed(1) : '–'], ['ratio to optimal', ratio],
    ['2× budget', budgetUse(s, extra.budget)],
    ['ms / decision', extra.medianMs == null ? '–' : `${extra.medianMs.toFixed(2)} median`],
    ['last decision', extra.ms == null ? '–' : `${extra.ms.toFixed(2)} ms`], ['policy', s.policy], ['map', `${s.width}×${s.height}`],
    ['terrain', s.unknownTerrain ? 'unknown (laser)' : 'known'],
  ];
  const html = rows.map(([k, v]) => `<dt>${k}</dt><dd>${v}</dd>`).join('');
  if (shown.get(el) !== html) { el.innerHTML = html; shown.set(el, html); }
}

/**
 * The moves so far against the benchmarks' budget (twice the optimal number of moves from the
 * episode's start): "12 of 40", with "reached within" or "over" once that is decided.
 */
export function budgetUse(s, budget) {
  if (budget == null) return '–';
  const used = `${s.steps} of ${budget}`;
  if (s.steps > budget) return `${used}: over`;
  return s.status === 'arrived' ? `${used}: reached within` : used;
}

export class Plot {
  constructor(canvas, n = 120) { this.canvas = canvas; this.n = n; this.clear(); }
  push(v) {
    this.values.push(v);
    if (this.values.length > this.n) this.values.shift();
    this.sorted = [...this.values].sort((a, b) => a - b);
    this.draw();
  }
  /** The median of the values shown (the last `n` decisions), or null before the first. */
  median() { return this.sorted.length ? this.sorted[this.sorted.length >> 1] : null; }
  clear() { this.values = []; this.sorted = []; this.draw(); }
  draw() {
    const { canvas: c, values, sorted } = this;
    const ctx = c.getContext('2d');
    ctx.clearRect(0, 0, c.width, c.height);
    if (!values.length) return;
    // Scaled to the 95th percentile, higher values clipped: the first decision of a map (the
    // network's first run, tens of ms) would otherwise flatten the rest.
    const hi = Math.max(1, 1.25 * sorted[Math.floor(0.95 * (sorted.length - 1))]);
    ctx.strokeStyle = '#1d4ed8';
    ctx.beginPath();
    values.forEach((v, i) => {
      const x = (i / (this.n - 1)) * c.width, y = c.height - (Math.min(v, hi) / hi) * (c.height - 4) - 2;
      if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
    });
    ctx.stroke();
    ctx.fillStyle = '#555';
    ctx.font = '10px sans-serif';
    ctx.fillText(`${hi.toFixed(1)} ms`, 2, 10);
  }
}

/**
 * The step clock: given when the next step is due, the time now and the period (ms), whether
 * a step is due and when the one after it is. Steps keep the period on average whatever the
 * frame rate and the worker's answer time (the next is due a period after the last was due,
 * not after its answer came); more than a period behind (a slow decision, a hidden tab), the
 * clock starts afresh instead of catching up.
 */
export function pace(dueAt, now, period) {
  if (now < dueAt) return { due: false, dueAt };
  const next = dueAt + period;
  return { due: true, dueAt: next <= now ? now + period : next };
}
