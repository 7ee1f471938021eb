// The JavaScript fuzz target's committed corpus (fuzz/js/corpus/share) and the crashes kept
// (fuzz/js/regressions/share), run through the function the fuzzer runs (fuzz/js/share.cjs)
// on the page's own module, www/share.js. The fuzzer itself runs in scripts/fuzz.sh.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import { readdirSync, readFileSync, existsSync } from 'node:fs';
import * as share from '../../www/share.js';

const require = createRequire(import.meta.url);
const { check } = require('../../fuzz/js/share.cjs');

const files = (dir) => {
  const url = new URL(`../../fuzz/js/${dir}/share/`, import.meta.url);
  return existsSync(url) ? readdirSync(url).sort().map((f) => new URL(f, url)) : [];
};

test('every corpus input and every crash kept passes the share target', () => {
  const corpus = files('corpus');
  assert.ok(corpus.length > 0, 'the corpus holds inputs');
  for (const f of [...corpus, ...files('regressions')]) {
    assert.doesNotThrow(() => check(share, readFileSync(f)), f.pathname);
  }
});

test('the target fails on a parse that breaks its rules', () => {
  const broken = { ...share, parseScenario: () => { throw 'no reason'; } };
  assert.throws(() => check(broken, Buffer.from('{}')), /a refusal without a reason/);
});
