// A small static file server for the demo: serves the repository root on 127.0.0.1.
import { createServer } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { extname, join, normalize, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(fileURLToPath(new URL('..', import.meta.url)));
const types = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8', '.css': 'text/css; charset=utf-8',
  '.json': 'application/json', '.wasm': 'application/wasm', '.map': 'text/plain; charset=utf-8',
  '.png': 'image/png', '.svg': 'image/svg+xml', '.ts': 'text/plain; charset=utf-8',
  '.bpk': 'application/octet-stream', '.bin': 'application/octet-stream',
};

export function serve(port = 8080, host = '127.0.0.1') {
  const server = createServer(async (req, res) => {
    try {
      const url = new URL(req.url, 'http://localhost');
      let path = normalize(decodeURIComponent(url.pathname)).replace(/^([/\\])+/, '');
      let file = join(root, path);
      if (!file.startsWith(root)) { res.writeHead(403).end('forbidden'); return; }
      if ((await stat(file).catch(() => null))?.isDirectory()) file = join(file, 'index.html');
      const body = await readFile(file);
      res.writeHead(200, { 'content-type': types[extname(file)] ?? 'application/octet-stream',
        'cache-control': 'no-cache' });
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
