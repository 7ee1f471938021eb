// The tour: a new random goal each time an episode is decided, and a tally of how the episodes
// ended, scored as VIN's benchmark and `goselo eval` score them (reached within twice the
// optimal number of moves from the episode's start).

/** How an episode of the tour ended, once it has: the robot on the goal within the budget,
 * past the budget still on its way, or cut off (walled in, or the goal walled off). */
export const ENDS = ['within', 'over', 'cut off'];

/**
 * How the episode in `s` (the navigator's state) stands against `budget` (twice the optimal
 * number of moves, null when no path was known at its start): one of `ENDS`, or null while
 * it is undecided. A robot that reaches the goal on the last move of the budget is within.
 */
export function episodeEnd(s, budget) {
  if (s.status === 'arrived') return budget == null || s.steps <= budget ? 'within' : 'over';
  if (budget != null && s.steps > budget) return 'over';
  if (s.status === 'boxed' || s.status === 'no_path') return 'cut off';
  return null;
}

export class Tour {
  /** Goals are drawn from seeds `firstSeed`, `firstSeed + 1`, … in turn. */
  constructor(firstSeed = 1) {
    this.seed = firstSeed;
    this.clear();
  }

  /** A new tally (the seeds go on). */
  clear() {
    this.counts = Object.fromEntries(ENDS.map((e) => [e, 0]));
    this.lastSeed = null;
  }

  /** The seed of the next goal. */
  nextSeed() {
    this.lastSeed = this.seed;
    return this.seed++;
  }

  record(end) {
    if (!(end in this.counts)) throw new Error(`not an end of an episode: ${end}`);
    this.counts[end] += 1;
  }

  get episodes() { return ENDS.reduce((n, e) => n + this.counts[e], 0); }

  /** One line: "3 episodes: 2 reached within 2× budget (66.7 %), 1 over, 0 cut off". */
  describe() {
    const n = this.episodes;
    if (!n) return 'tour: no episode decided yet';
    const { within, over } = this.counts;
    const share = ((100 * within) / n).toFixed(1);
    return `tour: ${n} episode${n === 1 ? '' : 's'}: ${within} reached within 2× budget (${share} %), ${over} over, ${this.counts['cut off']} cut off`;
  }
}
