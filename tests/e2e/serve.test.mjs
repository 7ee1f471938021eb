// The demo's server from the command line: a port that cannot be one, or one in use, is
// refused with the reason and exit code 2 (before: node's stack trace).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { serve, badPort, encodingFor } from '../../scripts/serve.mjs';

const script = new URL('../../scripts/serve.mjs', import.meta.url).pathname;

test('serve.mjs refuses a bad port or one in use, with the reason', async () => {
  assert.equal(badPort('8080'), null);
  assert.equal(badPort('0'), null);
  for (const bad of ['abc', '70000', '-1', '80.5', '']) {
    assert.match(badPort(bad), /^the port must be a whole number from 0 to 65535/, bad);
  }
  const r = spawnSync('node', [script, 'abc']);
  assert.equal(r.status, 2);
  assert.equal(r.stderr.toString(), "serve.mjs: the port must be a whole number from 0 to 65535, not 'abc'\n");
  const server = await serve(0);
  const { port } = server.address();
  try {
    // (spawnSync would block the server's own answers; the refusal needs none.)
    const busy = spawnSync('node', [script, String(port)]);
    assert.equal(busy.status, 2);
    assert.equal(busy.stderr.toString(), `serve.mjs: port ${port} is in use (another demo?); PORT=<another> bash scripts/demo.sh serves on another\n`);
    await assert.rejects(serve(port), { code: 'EADDRINUSE' });
  } finally {
    server.close();
  }
});

test('demo.sh refuses a PORT that cannot be one before it builds anything', () => {
  const r = spawnSync('bash', [new URL('../../scripts/demo.sh', import.meta.url).pathname], { env: { ...process.env, PORT: 'abc' } });
  assert.equal(r.status, 2);
  assert.equal(r.stderr.toString(), "demo.sh: PORT must be a whole number from 0 to 65535, not 'abc'\n");
  assert.equal(r.stdout.toString(), '', 'nothing built');
});

test('serve.mjs sends text and the module compressed, brotli where the browser takes it, else gzip', async () => {
  assert.equal(encodingFor('gzip, deflate, br, zstd'), 'br');
  assert.equal(encodingFor('gzip;q=1.0, deflate'), 'gzip');
  assert.equal(encodingFor(''), null);
  const server = await serve(0);
  const url = `http://127.0.0.1:${server.address().port}/`;
  try {
    const { gunzipSync, brotliDecompressSync } = await import('node:zlib');
    const { readFileSync } = await import('node:fs');
    const plain = readFileSync(new URL('../../index.html', import.meta.url));
    for (const [accept, decode] of [['br', brotliDecompressSync], ['gzip', gunzipSync]]) {
      const r = await fetch(url, { headers: { 'accept-encoding': accept } });
      assert.equal(r.headers.get('content-encoding'), accept);
      // (fetch decodes what it is sent; the raw bytes are read back through a second request.)
      assert.deepEqual(Buffer.from(await r.arrayBuffer()), plain);
      const raw = await new Promise((ok) => import('node:http').then(({ get }) => get(url, { headers: { 'accept-encoding': accept } }, (res) => {
        const parts = [];
        res.on('data', (d) => parts.push(d));
        res.on('end', () => ok(Buffer.concat(parts)));
      })));
      assert.deepEqual(decode(raw), plain);
      assert.ok(raw.length < plain.length / 2, `${accept}: ${raw.length} of ${plain.length}`);
    }
    const none = await new Promise((ok) => import('node:http').then(({ get }) => get(url, (res) => ok(res.headers))));
    assert.equal(none['content-encoding'], undefined, 'no encoding asked, none sent');
  } finally {
    server.close();
  }
});
