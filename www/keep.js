// The world being edited (map, robot, goal, policy, corner rule, route, terrain), kept in the
// browser's storage as it changes and offered back after a reload or a crash of the tab.

const $ = (id) => document.getElementById(id);

/** The storage key of the kept world. */
export const KEY = 'goselo.world';
/** The shortest time between two saves, in ms: a robot on its way changes the world at every
 * step, and a big map's scenario JSON takes a few milliseconds to write. */
export const SAVE_EVERY_MS = 500;

/**
 * Keeps the world: `save(record)` writes `record()` at most every SAVE_EVERY_MS (the last one
 * waits for its turn, so nothing is left unsaved); `saved()` reads back what a previous visit
 * kept. A record is `{ scenario, unknown }`: the scenario JSON (share.js) and the terrain
 * switch; it is made only when written.
 */
export class WorldKeeper {
  constructor(storage = globalThis.localStorage) {
    this.storage = storage;
    this.lastSaveAt = -Infinity;
    this.latest = null;
    this.seen = null;
    this.timer = null;
    /** Whether writing is paused: while the kept world is offered back it must not be
     * replaced by the page's default map. */
    this.paused = false;
    /** Why the last save failed (null: it did not), shown in #keep-warning until a save
     * succeeds. */
    this.failure = null;
    // A tab closed or reloaded within the half second still leaves its last world kept.
    globalThis.addEventListener?.('pagehide', () => {
      clearTimeout(this.timer);
      this.timer = null;
      this.flush();
    });
  }

  /** Saves the world `record()` makes when the snapshot `snap` shows it changed: the map,
   * robot, goal, policy, corner rule, route or terrain. */
  watch(snap, record) {
    const s = snap.state;
    const now = [snap.map, s.mapVersion, s.agent.x, s.agent.y, s.goal.x, s.goal.y, s.policy, s.cornerRule, s.route, s.unknownTerrain];
    if (this.seen && now.every((v, i) => v === this.seen[i])) return;
    this.seen = now;
    this.save(record);
  }

  /** The world a previous visit kept, or null (none, or storage that cannot be read). */
  saved() {
    try {
      const text = this.storage?.getItem(KEY);
      if (!text) return null;
      const record = JSON.parse(text);
      return typeof record?.scenario === 'string' ? record : null;
    } catch {
      return null;
    }
  }

  /** Keeps the world `record()` makes (now, or when SAVE_EVERY_MS has passed since the last
   * write). */
  save(record) {
    this.latest = record;
    if (this.paused || this.timer) return;
    const wait = this.lastSaveAt + SAVE_EVERY_MS - performance.now();
    if (wait > 0) this.timer = setTimeout(() => { this.timer = null; this.flush(); }, wait);
    else this.flush();
  }

  /** Writes the latest record now. A refusal (a map too large for the browser's storage)
   * is said in #keep-warning until a save succeeds, and the older record is dropped, so that
   * a reload never offers a world older than the one on the screen. */
  flush() {
    if (this.paused || !this.latest || !this.storage) return;
    const text = JSON.stringify(this.latest());
    this.lastSaveAt = performance.now();
    try {
      this.storage.setItem(KEY, text);
      this.failure = null;
    } catch (e) {
      try { this.storage.removeItem(KEY); } catch { /* storage gone altogether */ }
      this.failure = `this world (${Math.ceil(text.length / 1024)} KB) is too large for the browser's storage, so a reload will not bring it back; Export JSON keeps it (${e.name ?? e.message})`;
    }
    const warning = $('keep-warning');
    if (warning) {
      warning.textContent = this.failure ?? '';
      warning.hidden = !this.failure;
    }
  }

  /** Forgets the kept world. */
  forget() {
    this.latest = null;
    try { this.storage?.removeItem(KEY); } catch { /* nothing to forget */ }
  }
}

/**
 * Offers `record` back in the banner #restore: "Restore" calls `restore(record)`, "Discard"
 * forgets it. Until the user chooses, the keeper is paused; an edit of the map on the screen
 * counts as "Discard" (`decline()`), as the banner says.
 */
export function offer(keeper, record, restore) {
  const banner = $('restore');
  let scenario = null;
  try { scenario = JSON.parse(record.scenario); } catch { /* said below */ }
  const size = scenario ? `${scenario.width}×${scenario.height}` : 'a';
  $('restore-text').textContent = `The ${size} world you were editing is kept in this browser.`;
  banner.hidden = false;
  keeper.paused = true;
  const close = () => { banner.hidden = true; keeper.paused = false; };
  $('restore-yes').onclick = async () => { close(); await restore(record); };
  $('restore-no').onclick = () => { close(); keeper.forget(); };
  return { open: () => !banner.hidden, decline: () => { if (!banner.hidden) close(); } };
}
