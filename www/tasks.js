// The robot's task from the page's task controls: a MovingAI scenario file's tasks (Scenario,
// bucket, Next), Random goal, and the tour that sets a new task each time an episode ends.
import { say, typedWhole } from './ui.js';
import { INTERRUPTED } from './decisions.js';
import { ScenarioSet } from './scen.js';
import { Tour, episodeEnd } from './tour.js';

const $ = (id) => document.getElementById(id);
/** How long the tour shows an ended episode before it sets the next task. */
const TOUR_PAUSE_MS = 700;
/** The largest seed the navigator takes (`Navigator.randomGoal`). */
export const MAX_SEED = 4294967295;

export class Tasks {
  /**
   * `page`: `call(op, args)` (the decision worker), `dropSlowDecision()`, `showError(text)`,
   * `snap()` (the worker's latest view), `budget()` (twice the optimal moves of the episode),
   * `started()` (after a new task is set: draws it afresh, refreshes the optimal length and
   * drives; a promise), `play()` and `stopAtGoal()`.
   */
  constructor(page) {
    this.page = page;
    this.scens = null;        // the MovingAI scenarios of the map on the page (a ScenarioSet)
    this.onScenario = false;  // whether the task on the map is one of them
    this.tour = new Tour();
    /** On the tour, between an episode's end and its next task: no step is to be taken. */
    this.waiting = false;
    $('scen-n').onchange = () => this.run($('scen-n').value);
    $('scen-bucket').onchange = () => this.scens && this.run(this.scens.firstOfBucket($('scen-bucket').value));
    $('scen-next').onclick = () => this.next();
    $('random-goal').onclick = () => this.randomGoal();
    $('goal-seed').onchange = () => this.seedTyped();
    $('tour').onchange = () => this.tourToggled();
  }

  /** Shows the scenario picker for `set` (a ScenarioSet), or hides it (null). */
  show(set) {
    this.scens = set;
    this.onScenario = false;
    $('scen-row').hidden = $('scen-info').hidden = !set;
    if (!set) return;
    $('scen-n').max = String(set.size);
    $('scen-n').value = '1';
    $('scen-bucket').max = String(set.lastBucket);
    $('scen-bucket').value = String(set.at(1).bucket);
    $('scen-total').textContent = `of ${set.size}`;
    say($('scen-info'), `${set.name}: ${set.size} scenarios; pick one`);
  }

  /** After the goal or the robot was moved: the task is no longer the file's. */
  left() {
    this.onScenario = false;
    const s = this.scens;
    if (s) say($('scen-info'), `${s.name}: ${s.size} scenarios; the task on the map is your own (robot or goal moved)`);
  }

  /** The scenarios of a `.scen` text for the map on the page; throws when they do not fit it. */
  async fromFile(name, text) {
    const list = await this.page.call('scenarios', { text });
    const { width, height } = this.page.snap().state;
    return new ScenarioSet(name, list, width, height);
  }

  /** Sets scenario `n` of the file as the task: the robot to its start, the goal to its goal.
   * Resolves to whether it did. */
  async run(n) {
    const set = this.scens;
    if (!set) return false;
    const k = set.clamp(n);
    $('scen-n').value = String(k);
    const { start, goal, bucket } = set.at(k);
    $('scen-bucket').value = String(bucket);
    // The file's map, which a load may replace before the task reaches the worker.
    const map = this.page.snap().map;
    await this.page.dropSlowDecision();
    try {
      await this.page.call('task', { start, goal, map });
    } catch (e) {
      if (e.message !== INTERRUPTED) this.page.showError(`Scenario ${k}: ${e.message} (the task is unchanged)`);
      return false;
    }
    this.onScenario = true;
    say($('scen-info'), set.describe(k));
    await this.begin();
    return true;
  }

  /** The file's next scenario (after the last, the first). */
  next() { return this.scens ? this.run((Number($('scen-n').value) % this.scens.size) + 1) : false; }

  /** The seed field: the next random goal's seed, a whole number as the navigator takes it. */
  seedTyped() {
    const field = $('goal-seed');
    const { value, error } = typedWhole(field, 'seed', 0, MAX_SEED);
    if (error == null) {
      this.tour.seed = value;
      return;
    }
    this.page.showError(`${error} (the next goal's seed stays ${this.tour.seed})`);
    field.value = String(this.tour.seed);
  }

  /** Draws a goal connected to the robot (from the seed field, which then moves on to the
   * next seed): a new episode. Resolves to whether it did. */
  async randomGoal() {
    if (!this.page.snap()) return false;  // before the first map
    await this.page.dropSlowDecision();
    try {
      const seed = this.tour.nextSeed();
      $('goal-seed').value = String(this.tour.seed);
      await this.page.call('randomGoal', { seed });
    } catch (e) {
      if (e.message !== INTERRUPTED) this.page.showError(`No random goal: ${e.message}`);
      return false;
    }
    this.left();
    await this.begin();
    return true;
  }

  async begin() {
    await this.page.started();
    this.showTour();
  }

  /** After each step: on the tour, scores the episode once it has ended and, a moment later,
   * sets the next task (unless the user has set one of their own meanwhile, or left the
   * tour): the scenario file's next one while its tasks are on the map, else a random goal.
   * Off the tour, the robot stops at the goal. */
  afterStep() {
    const s = this.page.snap().state;
    if (!$('tour').checked) {
      if (s.status === 'arrived') this.page.stopAtGoal();
      return;
    }
    if (this.waiting) return;
    const end = this.ended();
    if (!end) return;
    this.tour.record(end);
    this.showTour();
    this.waiting = true;
    setTimeout(async () => {
      if ($('tour').checked && this.ended()) await this.nextOnTour();
      else if (this.page.snap().state.status === 'arrived') this.page.stopAtGoal();
      this.waiting = false;
    }, TOUR_PAUSE_MS);
  }

  /** The tour's next task. When none can be set the tour ends, so that no episode is scored
   * twice. */
  async nextOnTour() {
    const ok = this.onScenario ? await this.next() : await this.randomGoal();
    if (!ok) $('tour').checked = false;
    this.showTour();
  }

  tourToggled() {
    if (!$('tour').checked || !this.page.snap()) return this.showTour();
    this.tour.clear();
    this.showTour();
    // An episode that has already ended is not scored: the tour starts with a new task.
    if (this.ended()) this.nextOnTour();
    else this.page.play();
  }

  /** How the episode on the map has ended (`ENDS` of tour.js), or null while it goes on. */
  ended() { return episodeEnd(this.page.snap().state, this.page.budget()); }

  showTour() {
    const el = $('tour-info');
    const t = this.tour;
    el.hidden = !$('tour').checked && t.episodes === 0;
    const from = this.onScenario ? `; scenario ${$('scen-n').value} of ${this.scens.name}`
      : t.lastSeed == null ? '' : `; this goal's seed ${t.lastSeed}`;
    say(el, t.describe() + from);
  }
}
