// The page's link to its decision worker (worker.js): numbered calls answered in order, and a
// restart that drops a call still running. A worker cannot be interrupted inside a wasm call,
// and VIN's value iteration over a 512² map takes about 50 s, so a restart is the only way
// to stop it.

/** The message of the error that every call dropped by a restart rejects with. */
export const INTERRUPTED = 'interrupted';

/** The calls that change the world; a restart hands the dropped ones back to be made again. */
const EDITS = new Set(['paint', 'goal', 'robot']);

export class DecisionWorker {
  /** `onView(view)`: every answer's snapshot; `onError(message)`: the worker itself failed. */
  constructor({ onView, onError }) {
    this.onView = onView;
    this.onError = onError;
    this.seq = 0;
    this.pending = new Map();
    this.spawn();
  }

  spawn() {
    const w = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
    w.onmessage = ({ data }) => {
      const p = this.pending.get(data.id);
      this.pending.delete(data.id);
      if (data.view) this.onView(data.view);
      if (data.ok) p?.ok(data.result); else p?.fail(new Error(data.error));
    };
    w.onerror = (e) => this.onError(e.message);
    this.worker = w;
  }

  /** Posts `op` and resolves to its result (rejects with the worker's error). */
  call(op, args) {
    const id = ++this.seq;
    this.worker.postMessage({ id, op, args });
    return new Promise((ok, fail) => this.pending.set(id, { ok, fail, op, args, at: performance.now() }));
  }

  /** The call the worker is on (the oldest unanswered one) and how long it has run, in ms;
   * null when the worker is idle. */
  current() {
    const first = this.pending.values().next();
    return first.done ? null : { op: first.value.op, ms: performance.now() - first.value.at };
  }

  /** Drops the worker and starts a fresh one, which has no map until the next `load`. Every
   * unanswered call rejects with INTERRUPTED; the edits among them are returned in order,
   * `[{ op, args }]`, to be made again on the new worker. */
  restart() {
    this.worker.onmessage = null;
    this.worker.onerror = null;
    this.worker.terminate();
    const dropped = [...this.pending.values()];
    this.pending = new Map();
    this.spawn();
    for (const p of dropped) p.fail(new Error(INTERRUPTED));
    return dropped.filter((p) => EDITS.has(p.op)).map(({ op, args }) => ({ op, args }));
  }
}
