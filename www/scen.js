// MovingAI scenario files (.scen) in the page: the benchmark's tasks on the map they were made
// for, one at a time.

/** The scenarios of one `.scen` file (as `Navigator.parseScenarios` gives them), all for the
 * map on the page. */
export class ScenarioSet {
  /**
   * Throws an Error that says why when the file has no scenario or one of them was made for a
   * map of another size than `width`×`height`.
   */
  constructor(name, list, width, height) {
    if (!list.length) throw new Error('the file has no scenario');
    const other = list.findIndex((s) => s.width !== width || s.height !== height);
    if (other >= 0) {
      const s = list[other];
      throw new Error(`scenario ${other + 1} is for a ${s.width}×${s.height} map (${s.map}), the current map is ${width}×${height}; load that map first`);
    }
    this.name = name;
    this.list = list;
  }

  get size() { return this.list.length; }

  /** The 1-based number `n` brought into 1..size (whole). */
  clamp(n) { return Math.min(this.size, Math.max(1, Math.round(Number(n) || 1))); }

  /** Scenario `n` (1-based). */
  at(n) { return this.list[this.clamp(n) - 1]; }

  /** The highest bucket of the file. */
  get lastBucket() { return this.list.reduce((m, s) => Math.max(m, s.bucket), 0); }

  /** The number of the first scenario of bucket `b` or, where the file has none, of the
   * next bucket above it (the last scenario past the last bucket). */
  firstOfBucket(b) {
    const i = this.list.findIndex((s) => s.bucket >= Number(b));
    return i < 0 ? this.size : i + 1;
  }

  /** What the page says of scenario `n`. */
  describe(n) {
    const s = this.at(n);
    return `${this.name}: scenario ${this.clamp(n)} of ${this.size}, bucket ${s.bucket}, optimal ${s.optimal.toFixed(1)} by the file (no corner cutting)`;
  }
}
