// A small static file server for the demo: serves the repository root on 127.0.0.1.
import { createServer } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { extname, join, normalize, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import zlib, { brotliCompressSync, gzipSync } from 'node:zlib';

const root = resolve(fileURLToPath(new URL('..', import.meta.url)));
const types = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8', '.css': 'text/css; charset=utf-8',
  '.json': 'application/json', '.wasm': 'application/wasm', '.map': 'text/plain; charset=utf-8',
  '.png': 'image/png', '.svg': 'image/svg+xml', '.ts': 'text/plain; charset=utf-8',
  '.bpk': 'application/octet-stream', '.bin': 'application/octet-stream',
};

/** Text and the wasm module, sent compressed as a static host sends them; images and weights
 * (already dense) as they are. */
const COMPRESSIBLE = new Set(['.html', '.js', '.mjs', '.css', '.json', '.wasm', '.map', '.scen', '.svg', '.ts']);
/** Compressed bodies made here, by file: { mtimeMs, br, gzip }. */
const compressed = new Map();

/** The encoding to send for an Accept-Encoding header: brotli, gzip or none. */
export function encodingFor(accept = '') {
  const offered = accept.split(',').map((e) => e.trim().split(';')[0]);
  return offered.includes('br') ? 'br' : offered.includes('gzip') ? 'gzip' : null;
}

/** `body` of `file` in `encoding`: the sibling `file.br` / `file.gz` the build wrote where it
 * is newer than the file (the build compresses the module at brotli's best), else compressed
 * here once (brotli quality 5, gzip 6: fast enough for a first request) and kept. */
async function encode(file, body, mtimeMs, encoding) {
  const sibling = `${file}.${encoding === 'br' ? 'br' : 'gz'}`;
  const s = await stat(sibling).catch(() => null);
  if (s && s.mtimeMs >= mtimeMs) return readFile(sibling);
  let kept = compressed.get(file);
  if (!kept || kept.mtimeMs !== mtimeMs) compressed.set(file, (kept = { mtimeMs }));
  if (!kept[encoding]) {
    kept[encoding] = encoding === 'br'
      ? brotliCompressSync(body, { params: { [zlib.constants.BROTLI_PARAM_QUALITY]: 5, [zlib.constants.BROTLI_PARAM_SIZE_HINT]: body.length } })
      : gzipSync(body, { level: 6 });
  }
  return kept[encoding];
}

export function serve(port = 8080, host = '127.0.0.1') {
  const server = createServer(async (req, res) => {
    try {
      const url = new URL(req.url, 'http://localhost');
      let path = normalize(decodeURIComponent(url.pathname)).replace(/^([/\\])+/, '');
      let file = join(root, path);
      if (!file.startsWith(root)) { res.writeHead(403).end('forbidden'); return; }
      let info = await stat(file).catch(() => null);
      if (info?.isDirectory()) { file = join(file, 'index.html'); info = await stat(file); }
      let body = await readFile(file);
      const headers = { 'content-type': types[extname(file)] ?? 'application/octet-stream', 'cache-control': 'no-cache' };
      const encoding = COMPRESSIBLE.has(extname(file)) ? encodingFor(req.headers['accept-encoding']) : null;
      if (encoding) {
        body = await encode(file, body, info.mtimeMs, encoding);
        Object.assign(headers, { 'content-encoding': encoding, vary: 'accept-encoding' });
      }
      res.writeHead(200, { ...headers, 'content-length': body.length });
      res.end(body);
    } catch {
      res.writeHead(404, { 'content-type': 'text/plain' }).end('not found');
    }
  });
  return new Promise((ok, fail) => {
    server.once('error', fail);
    server.listen(port, host, () => ok(server));
  });
}

/** Why `text` is no port to serve on (a whole number from 0, any free port, to 65535), or null. */
export function badPort(text) {
  return /^\d{1,5}$/.test(text) && Number(text) <= 65535 ? null : `the port must be a whole number from 0 to 65535, not '${text}'`;
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const arg = process.argv[2] ?? '8080';
  const why = badPort(arg);
  if (why) { console.error(`serve.mjs: ${why}`); process.exit(2); }
  try {
    const server = await serve(Number(arg));
    console.log(`GOSELO demo: http://127.0.0.1:${server.address().port}/`);
  } catch (e) {
    console.error(e.code === 'EADDRINUSE'
      ? `serve.mjs: port ${arg} is in use (another demo?); PORT=<another> bash scripts/demo.sh serves on another`
      : `serve.mjs: cannot serve on port ${arg}: ${e.message}`);
    process.exit(2);
  }
}
