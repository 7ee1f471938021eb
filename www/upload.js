// A file the user drops or chooses, read by its kind: a MovingAI scenario file (.scen), a
// scenario JSON (.json, share.js), a PNG whose dark opaque pixels are walls, or a MovingAI map.

/** Resolves to { scen: text } | { scenario: text } | { source } with `source` a map source
 * as the worker's `load` takes it (`rgba` or `movingai`). */
export async function readUpload(file) {
  if (/\.scen$/i.test(file.name)) return { scen: await file.text() };
  if (/\.json$/i.test(file.name)) return { scenario: await file.text() };
  if (/\.png$/i.test(file.name) || file.type === 'image/png') {
    const bmp = await createImageBitmap(file);
    const c = document.createElement('canvas');
    c.width = bmp.width; c.height = bmp.height;
    const g = c.getContext('2d');
    g.drawImage(bmp, 0, 0);
    const rgba = new Uint8Array(g.getImageData(0, 0, c.width, c.height).data.buffer);
    return { source: { kind: 'rgba', width: c.width, height: c.height, rgba } };
  }
  return { source: { kind: 'movingai', text: await file.text() } };
}

/** Offers `text` to the user as a download named `name`. */
export function download(name, text, type = 'application/json') {
  const blob = new Blob([text], { type });
  Object.assign(document.createElement('a'), { href: URL.createObjectURL(blob), download: name }).click();
}
