// Other weights for the GOSELO CNN: the files `goselo train` writes (FILE.bin and its card
// FILE.json), read in the page and handed to the decision workers.

/** Largest weights file read (the shipped one is 326 KB; the library loads networks of up to
 * 4 M parameters, 8 MB in half precision). */
export const MAX_WEIGHTS_BYTES = 16 << 20;

/**
 * The weights in the files chosen: exactly one `.bin` file and at most one `.json` card.
 * Resolves to { name, bytes: Uint8Array, card: string | null }; rejects with an Error that
 * says what is missing or too many.
 */
export async function readWeights(files) {
  const list = Array.from(files);
  const bins = list.filter((f) => /\.bin$/i.test(f.name));
  const cards = list.filter((f) => /\.json$/i.test(f.name));
  const other = list.find((f) => !bins.includes(f) && !cards.includes(f));
  if (other) throw new Error(`${other.name}: choose a weights file (.bin) and, for another network shape than the shipped one, its card (.json)`);
  if (bins.length !== 1) throw new Error(bins.length ? `${bins.length} weights files chosen; choose one` : 'no weights file (.bin) chosen');
  if (cards.length > 1) throw new Error(`${cards.length} cards chosen; choose the one beside ${bins[0].name}`);
  const [bin] = bins;
  if (bin.size > MAX_WEIGHTS_BYTES) throw new Error(`${bin.name} is ${(bin.size / 1e6).toFixed(1)} MB; weights files of up to ${MAX_WEIGHTS_BYTES / (1 << 20)} MiB are read`);
  const bytes = new Uint8Array(await bin.arrayBuffer());
  const card = cards.length ? await cards[0].text() : null;
  return { name: cards.length ? `${bin.name} + ${cards[0].name}` : bin.name, bytes, card };
}
