// The npm package: `npm pack`, install the tarball into a fresh folder, drive a robot on a
// MovingAI map from node.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, copyFileSync, writeFileSync, existsSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const root = new URL('../../', import.meta.url).pathname;

test('npm pack, install into a fresh folder, drive to the goal on a MovingAI map', () => {
  const dir = mkdtempSync(join(tmpdir(), 'goselo-npm-'));
  const out = execFileSync('npm', ['pack', '--pack-destination', dir, '--json'], { cwd: join(root, 'pkg') }).toString();
  const tarball = join(dir, JSON.parse(out)[0].filename);
  const pkg = JSON.parse(readFileSync(join(root, 'pkg/package.json'), 'utf8'));
  assert.equal(pkg.name, 'goselo');
  assert.ok(pkg.types, 'TypeScript types are declared');
  assert.match(readFileSync(join(root, 'pkg', pkg.types), 'utf8'), /interface NavState/);
  writeFileSync(join(dir, 'package.json'), '{"name":"t","private":true,"type":"module"}');
  execFileSync('npm', ['install', '--no-audit', '--no-fund', '--offline', tarball], { cwd: dir });
  copyFileSync(join(root, 'examples/node/drive.mjs'), join(dir, 'drive.mjs'));
  const sample = join(root, 'www/maps/arena.map');
  const map = existsSync(sample) ? sample : join(dir, 'open.map');
  if (!existsSync(sample)) {
    writeFileSync(map, `type octile\nheight 20\nwidth 20\nmap\n${'....................\n'.repeat(20)}`);
  }
  const res = JSON.parse(execFileSync('node', ['drive.mjs', map, 'cnn'], { cwd: dir }).toString());
  console.log(JSON.stringify(res));
  assert.equal(res.status, 'arrived');
  assert.equal(res.route, 16, 'route-guided by default');
  const pure = JSON.parse(execFileSync('node', ['drive.mjs', '--pure', map, 'cnn'], { cwd: dir }).toString());
  assert.equal(pure.route, null, "--pure: the paper's pure mode");
  assert.ok(existsSync(join(dir, 'node_modules/goselo/LICENSE')), 'the licence ships');
  // Weights from goselo train and goselo pack (here the shipped files), and a file that is not one.
  const own = JSON.parse(execFileSync('node', ['drive.mjs', '--weights', join(root, 'weights/goselo.bin'), map, 'cnn'], { cwd: dir }).toString());
  assert.equal(own.weights, `${join(root, 'weights/goselo.bin')} (162992 parameters)`);
  assert.equal(own.status, 'arrived');
  const packed = JSON.parse(execFileSync('node', ['drive.mjs', '--weights', join(root, 'weights/goselo.q8'), map, 'cnn'], { cwd: dir }).toString());
  assert.deepEqual([packed.status, packed.steps], [res.status, res.steps], 'the shipped weights as a file drive as the built-in ones');
  writeFileSync(join(dir, 'junk.bin'), 'not weights');
  const junk = spawnSync('node', ['drive.mjs', '--weights', 'junk.bin', map], { cwd: dir });
  assert.equal(junk.status, 2);
  assert.match(junk.stderr.toString(), /^junk\.bin: cannot read the weights: not a burn binary record of this network/);
  // A MovingAI scenario as the task (the sample's own file, else one written for the open map).
  const scen = existsSync(`${sample}.scen`) ? `${sample}.scen` : join(dir, 'open.map.scen');
  if (!existsSync(`${sample}.scen`)) writeFileSync(scen, 'version 1\n0\topen.map\t20\t20\t2\t3\t17\t15\t19.97056275\n');
  const [, , , , sx, sy, gx, gy, opt] = readFileSync(scen, 'utf8').split('\n')[1].split('\t');
  const byScen = JSON.parse(execFileSync('node', ['drive.mjs', map, 'expert', scen, '1'], { cwd: dir }).toString());
  assert.deepEqual([byScen.start, byScen.goal], [{ x: Number(sx), y: Number(sy) }, { x: Number(gx), y: Number(gy) }]);
  assert.equal(byScen.status, 'arrived');
  assert.ok(Math.abs(byScen.pathLength - Number(opt)) < 1e-3, `the expert's ${byScen.pathLength} against the file's ${opt}`);
  // The comparison from node: every web policy on the same task, timed by performance.now().
  copyFileSync(join(root, 'examples/node/compare.mjs'), join(dir, 'compare.mjs'));
  const runs = execFileSync('node', ['compare.mjs', map], { cwd: dir }).toString().trim().split('\n').map((l) => JSON.parse(l));
  console.log(runs.map((r) => `${r.policy}: ${r.reached ? 'reached' : 'not reached'}, ratio ${r.pathRatio}, ${r.medianMsPerDecision.toFixed(3)} ms`).join('; '));
  assert.deepEqual(runs.map((r) => r.policy), ['cnn', 'vin', 'expert', 'greedy']);
  assert.equal(runs[2].reached, true);
  assert.ok(Math.abs(runs[2].pathRatio - 1) < 1e-9);
  assert.ok(runs[0].medianMsPerDecision > 0);
});

test('the node examples run where they are, after npm install in examples/node; a bad map is refused in words', () => {
  const here = join(root, 'examples/node');
  // package.json takes the package from ../../pkg (a link, nothing fetched).
  execFileSync('npm', ['install', '--no-audit', '--no-fund', '--offline'], { cwd: here });
  const dir = mkdtempSync(join(tmpdir(), 'goselo-example-'));
  const map = join(dir, 'open.map');
  writeFileSync(map, `type octile\nheight 20\nwidth 20\nmap\n${'....................\n'.repeat(20)}`);
  const res = JSON.parse(execFileSync('node', ['drive.mjs', map, 'expert'], { cwd: here }).toString());
  assert.equal(res.status, 'arrived');
  writeFileSync(join(dir, 'bad.map'), 'type octile\nheight 2\nwidth 2\nmap\n.x\n..\n');
  // Before, a stack trace; and the usage said nothing of where the package comes from.
  for (const [args, says] of [
    [[join(dir, 'bad.map')], /^drive\.mjs: line 5: unknown terrain character 'x' at column 2\n$/],
    [[join(dir, 'gone.map')], /^drive\.mjs: ENOENT: no such file or directory/],
    [[map, 'astar'], /^drive\.mjs: unknown policy 'astar' \(expected cnn, vin, expert or greedy\)\n$/],
  ]) {
    const r = spawnSync('node', ['drive.mjs', ...args], { cwd: here });
    assert.equal(r.status, 2, String(args));
    assert.match(r.stderr.toString(), says);
  }
  const bad = spawnSync('node', ['compare.mjs', map, '0'], { cwd: here });
  assert.equal(bad.status, 2);
  assert.match(bad.stderr.toString(), /^compare\.mjs: budget must be a number between 0\.1 and 100/);
});
