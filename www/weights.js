// Other weights for the GOSELO CNN: the files `goselo train` writes (FILE.bin and its card
// FILE.json) or `goselo pack` packs (FILE.q8), read in the page and handed to the decision
// workers.
import { INTERRUPTED } from './decisions.js';

/** Largest weights file read (the shipped one is 326 KB; the library loads networks of up to
 * 4 M parameters, 8 MB in half precision). */
export const MAX_WEIGHTS_BYTES = 16 << 20;

/**
 * The weights in the files chosen: exactly one `.bin` (or packed `.q8`) file and at most one
 * `.json` card.
 * Resolves to { name, bytes: Uint8Array, card: string | null }; rejects with an Error that
 * says what is missing or too many.
 */
export async function readWeights(files) {
  const list = Array.from(files);
  const bins = list.filter((f) => /\.(bin|q8)$/i.test(f.name));
  const cards = list.filter((f) => /\.json$/i.test(f.name));
  const other = list.find((f) => !bins.includes(f) && !cards.includes(f));
  if (other) throw new Error(`${other.name}: choose a weights file (.bin or .q8) and, for another network shape than the shipped one, its card (.json)`);
  if (bins.length !== 1) throw new Error(bins.length ? `${bins.length} weights files chosen; choose one` : 'no weights file (.bin or .q8) chosen');
  if (cards.length > 1) throw new Error(`${cards.length} cards chosen; choose the one beside ${bins[0].name}`);
  const [bin] = bins;
  if (bin.size > MAX_WEIGHTS_BYTES) throw new Error(`${bin.name} is ${(bin.size / 1e6).toFixed(1)} MB; weights files of up to ${MAX_WEIGHTS_BYTES / (1 << 20)} MiB are read`);
  const bytes = new Uint8Array(await bin.arrayBuffer());
  const card = cards.length ? await cards[0].text() : null;
  return { name: cards.length ? `${bin.name} + ${cards[0].name}` : bin.name, bytes, card };
}

const $ = (id) => document.getElementById(id);

/**
 * The weights the GOSELO CNN drives with on the page: the shipped ones, or files the user
 * chose (kept for every map and comparison after). `call(op, args)` sends to the decision
 * worker; `beforeChange()` drops a slow decision first; `changed(message)` runs once the
 * worker has taken the new weights; `failed(message)` says why it has not.
 */
export class WeightsControl {
  constructor({ call, beforeChange, changed, failed }) {
    Object.assign(this, { call, beforeChange, changed, failed });
    /** { name, bytes, card, parameters }; null: the shipped ones. */
    this.chosen = null;
  }

  /** The user's weights as the workers take them, or null. */
  forWorker() {
    return this.chosen && { bytes: this.chosen.bytes, card: this.chosen.card };
  }

  show() {
    const w = this.chosen;
    $('weights-name').textContent = w ? `${w.name} (${w.parameters.toLocaleString('en')} parameters)` : 'shipped';
    $('weights-shipped').hidden = !w;
  }

  /** Weights files chosen by the user: the CNN drives with them from here on, or the page
   * says why not and keeps the ones it has. */
  async load(files) {
    let name = 'the weights';
    try {
      const w = await readWeights(files);
      name = w.name;
      await this.beforeChange();
      const parameters = await this.call('weights', { bytes: w.bytes, card: w.card });
      this.chosen = { ...w, parameters };
      this.show();
      this.changed($('policy').value === 'cnn' ? `the GOSELO CNN drives with ${w.name}` : `loaded ${w.name}: the GOSELO CNN drives with them once chosen`);
    } catch (e) {
      if (e.message !== INTERRUPTED) this.failed(`${name}: ${e.message} (the CNN keeps the weights it had)`);
    }
  }

  /** Back to the shipped weights. */
  async useShipped() {
    try {
      await this.beforeChange();
      await this.call('shippedWeights');
      this.chosen = null;
      this.show();
      this.changed(null);
    } catch (e) {
      if (e.message !== INTERRUPTED) this.failed(e.message);
    }
  }
}
