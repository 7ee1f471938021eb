// Fuzz target `share` (the page's scenario JSON and share links, www/share.js): what it does
// with one input, given the module. scripts/fuzz.sh runs it under jsfuzz (coverage-guided,
// istanbul's counters); tests/e2e/fuzz-corpus.test.mjs runs the committed corpus through it.
// It throws exactly when an input breaks a rule: a parse that fails without an Error that
// says why, or a scenario read that is not written and read back the same.

/** The input as text: a scenario JSON, and the same bytes as a share link's hash. */
function check(share, buf) {
  const text = buf.toString('utf8');
  const link = (hash) => {
    try {
      return share.fromUrlHash(hash);
    } catch (e) {
      if (!(e instanceof Error) || e.constructor !== Error || !e.message) throw new Error(`a link refused without a reason: ${String(e)}`);
      return null;
    }
  };
  for (const candidate of [text, link(`#s=${buf.toString('base64url')}`), link(text)]) {
    if (candidate === null) continue;
    let o;
    try {
      o = share.parseScenario(candidate);
    } catch (e) {
      if (!(e instanceof Error) || !e.message) throw new Error(`a refusal without a reason: ${String(e)}`);
      continue;
    }
    if (!(o.cells instanceof Uint8Array) || o.cells.length !== o.width * o.height) throw new Error('cells of the wrong size');
    // Written and read back: the same map, robot, goal and settings.
    const json = share.scenarioJson({ width: o.width, height: o.height, cells: o.cells, robot: o.robot, goal: o.goal, policy: o.policy, corner: o.corner, route: o.route });
    const again = share.parseScenario(share.fromUrlHash(share.toUrlHash(json)));
    if (again.width !== o.width || again.height !== o.height || !again.cells.every((c, i) => c === o.cells[i])) throw new Error('not read back the same');
    if (JSON.stringify([again.robot, again.goal, again.policy, again.corner, again.route]) !== JSON.stringify([o.robot, o.goal, o.policy, o.corner, o.route])) throw new Error('settings not read back the same');
  }
}

module.exports = { check };
