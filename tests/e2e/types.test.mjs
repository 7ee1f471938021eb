// The npm package's TypeScript types: tests/types/usage.ts, a user's code with the package's
// types (and lines that must not type-check), compiled by `tsc --strict` against pkg/goselo.d.ts.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';

const root = new URL('../../', import.meta.url).pathname;

test('the package\'s TypeScript types compile a user\'s code under --strict and refuse misuse', () => {
  const tsc = spawnSync(`${root}node_modules/.bin/tsc`, ['-p', 'tests/types'], { cwd: root, encoding: 'utf8' });
  assert.equal(tsc.status, 0, `tsc failed:\n${tsc.stdout}${tsc.stderr}`);
});
