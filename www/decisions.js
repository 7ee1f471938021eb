// The page's link to its decision worker (worker.js): numbered calls answered in order, and a
// restart that drops a call still running. A worker cannot be interrupted inside a wasm call,
// and VIN's value iteration over a 512² map takes about 13 s in the page, so a restart is the
// only way to stop it.

/** Why the worker failed when its scripts did not load. */
const NOT_LOADED = 'its scripts did not load (is pkg/ built? bash scripts/demo.sh builds it and serves the page)';

/** The message of the error that a dropped call rejects with: the call a restart dropped, or
 * an edit aimed at a map that a load has replaced since (worker.js, `aimed`). */
export const INTERRUPTED = 'interrupted';

/** The robot's path put together from the snapshots' parts (`[x0, y0, …]`): a part from cell 0
 * starts a new path, any other extends it. A new path gets a new buffer, so a path handed out
 * before stays as it was: within an episode the buffer is only appended to. */
export class GrowingPath {
  constructor() { this.buf = new Uint32Array(0); this.length = 0; }

  /** Takes the part that starts at cell `from`; returns the whole path (a view of the buffer). */
  take(from, part) {
    if (from === 0) {
      this.buf = new Uint32Array(Math.max(1024, part.length));
      this.length = 0;
    } else if (2 * from !== this.length) {
      throw new Error(`a path part from cell ${from}, but the page holds ${this.length / 2} cells`);
    }
    if (this.length + part.length > this.buf.length) {
      const grown = new Uint32Array(Math.max(2 * this.buf.length, this.length + part.length));
      grown.set(this.buf.subarray(0, this.length));
      this.buf = grown;
    }
    this.buf.set(part, this.length);
    this.length += part.length;
    return this.buf.subarray(0, this.length);
  }
}

export class DecisionWorker {
  /** `onView(view)`: every answer's snapshot; `onError(message)`: the worker itself failed. */
  constructor({ onView, onError }) {
    this.onView = onView;
    this.onError = onError;
    this.seq = 0;
    this.pending = new Map();
    this.waiting = [];
    this.spawn();
  }

  spawn() {
    const early = globalThis.goseloEarlyWorker;
    globalThis.goseloEarlyWorker = undefined;
    const w = early ?? new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
    // A fresh worker sends its first path whole.
    const path = new GrowingPath();
    w.onmessage = ({ data }) => {
      const p = this.pending.get(data.id);
      this.pending.delete(data.id);
      if (data.view) {
        let whole = null;
        try { whole = path.take(data.view.pathFrom, data.view.path); } catch (e) { this.onError(e.message); }
        if (whole) this.onView({ ...data.view, path: whole });
      }
      if (data.ok) p?.ok(data.result); else p?.fail(new Error(data.stale ? INTERRUPTED : data.error));
    };
    // A module worker whose imports fail to load gets an error event with no message.
    w.onerror = (e) => this.onError(e.message ?? NOT_LOADED);
    if (early?.failed) queueMicrotask(() => w.onerror(early.failed));
    this.worker = w;
  }

  post(id, p) {
    this.pending.set(id, { ...p, at: performance.now() });
    this.worker.postMessage({ id, op: p.op, args: p.args });
  }

  /** Posts `op` and resolves to its result (rejects with the worker's error). After a
   * restart, the calls that were waiting are posted right behind this one. */
  call(op, args) {
    const id = ++this.seq;
    const done = new Promise((ok, fail) => this.post(id, { ok, fail, op, args }));
    const waiting = this.waiting;
    this.waiting = [];
    for (const [wid, p] of waiting) this.post(wid, p);
    return done;
  }

  /** The call the worker is on (the oldest unanswered one) and how long it has waited, in ms;
   * null when the worker is idle. */
  current() {
    const first = this.pending.values().next();
    return first.done ? null : { op: first.value.op, ms: performance.now() - first.value.at };
  }

  /** Whether a call of `op` waits behind the one the worker is on. */
  queued(op) {
    return [...this.pending.values()].slice(1).some((p) => p.op === op) || this.waiting.some(([, p]) => p.op === op);
  }

  /** After a restart: gives the waiting calls of `op` the arguments `amend(args)`. */
  amendWaiting(op, amend) {
    for (const [, p] of this.waiting) if (p.op === op) p.args = amend(p.args);
  }

  /** Drops the worker, and with it the call it is on, which rejects with INTERRUPTED, and
   * starts a fresh one. The fresh worker has no map: the next call must give it one (`load`);
   * the calls that were waiting behind the dropped one (edits, settings, even another load)
   * follow that call, in their order, and resolve as they would have. */
  restart() {
    this.worker.onmessage = null;
    this.worker.onerror = null;
    this.worker.terminate();
    const [running, ...waiting] = [...this.pending.entries()];
    this.pending = new Map();
    this.waiting = [...waiting, ...this.waiting];
    this.spawn();
    running?.[1].fail(new Error(INTERRUPTED));
  }
}
