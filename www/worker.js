// The decision worker: owns the wasm Navigator, applies edits, steps, and posts snapshots.
import init, { Navigator } from '../pkg/goselo.js';

let nav = null;
let cellsVersion = -1;
/** The path the page holds: its episode and how many cells (decisions.js puts it together). */
let sentEpisode = -1, sentCells = 0;
/** The page's id of the map this worker holds (`load`'s `map`, in every snapshot). */
let mapId = null;
let wasmMemory = null;
const ready = init().then((exports) => { wasmMemory = exports.memory; });

/** Thrown by an edit aimed at another map than the one held: the page acted on a map that a
 * load has replaced since (its answer still on the way). The edit is dropped. */
class Stale extends Error {}

/** Refuses an edit whose `map` (the id of the map the page showed) is not the one held. */
function aimed(map) {
  if (map !== undefined && map !== mapId) throw new Stale(`an edit of map ${map} reached map ${mapId}`);
}

function make(source) {
  switch (source.kind) {
    case 'builtin': return Navigator.fromBuiltin(source.name);
    case 'movingai': return Navigator.fromMovingAi(source.text);
    case 'rgba': return Navigator.fromRgba(source.width, source.height, source.rgba);
    case 'generate': return Navigator.generate(source.map, source.width, source.height, source.seed);
    default: throw new Error(`unknown map source '${source.kind}'`);
  }
}

const ops = {
  load({ source, robot, goal, policy, corner, unknown, route, weights, map }) {
    const next = make(source);
    try {
      if (weights) next.setWeights(weights.bytes, weights.card ?? undefined);
      if (policy) next.setPolicy(policy);
      if (corner) next.setCornerRule(corner);
      if (route) next.setRoute(route.on, route.spacing);
      if (goal) next.setGoal(goal.x, goal.y);
      if (robot) next.setRobot(robot.x, robot.y);
      if (unknown) next.setUnknownTerrain(true);
    } catch (e) { next.free(); throw e; }
    if (nav) nav.free();
    nav = next;
    mapId = map ?? null;
    cellsVersion = -1;
    sentEpisode = -1;
  },
  step({ n = 1 }) {
    const t = performance.now();
    let last = null;
    for (let i = 0; i < n; i++) {
      last = nav.step();
      if (last.status === 'arrived') break;
    }
    return { ms: (performance.now() - t) / n, dir: last?.dir ?? null, avoided: last?.avoided ?? false, bumped: last?.bumped ?? false, blocked: last?.blocked ?? [] };
  },
  // The edits name the map they were aimed at (`map`, see `aimed`).
  // Paints (or erases) discs of `radius` around each of `cells` ([{x, y}, ...], a stroke's
  // cells from one pointer event); returns how many cells changed.
  paint({ cells, radius, wall, map }) { aimed(map); return cells.reduce((n, c) => n + nav.paint(c.x, c.y, radius, wall), 0); },
  // Cells set one by one ([x, y, blocked] each; undo and redo). The robot's and the goal's
  // cells stay free, as when painting. Returns how many changed.
  cells({ changes, map }) { aimed(map); return changes.reduce((n, [x, y, wall]) => n + (nav.setCell(x, y, wall) ? 1 : 0), 0); },
  goal({ x, y, map }) { aimed(map); nav.setGoal(x, y); },
  robot({ x, y, map }) { aimed(map); nav.setRobot(x, y); },
  policy({ name }) { nav.setPolicy(name); },
  // Other weights for the cnn policy (a goselo train file and its card): their parameter count.
  weights({ bytes, card }) { return nav.setWeights(bytes, card ?? undefined); },
  shippedWeights() { nav.useShippedWeights(); },
  corner({ name }) { nav.setCornerRule(name); },
  unknown({ on }) { nav.setUnknownTerrain(on); },
  // Route-guided driving with waypoints `spacing` cells apart, or the paper's pure mode; the
  // episode goes on.
  route({ on, spacing }) { nav.setRoute(on, spacing); },
  reset() { nav.newEpisode(); },
  // A new task (a MovingAI scenario): robot and goal at once, or neither.
  task({ start, goal, map }) { aimed(map); nav.setTask(start.x, start.y, goal.x, goal.y); },
  // A random goal connected to the robot, from a seed (the tour, Random goal); a new episode.
  randomGoal({ seed }) { return nav.randomGoal(seed); },
  scenarios({ text }) { return Navigator.parseScenarios(text); },
  // The names `load` takes for a built-in map (the map list offers them).
  builtinNames() { return Navigator.builtinNames(); },
  // The map kinds `generate` takes (the generator's list offers them).
  mapKinds() { return Navigator.mapKinds(); },
  // Takes up an episode from its path ([x0, y0, ...]) and, in unknown terrain, what was seen.
  resume({ path, known }) { nav.resume(path, known ?? undefined); },
  // The whole path (snapshots carry only the cells the page lacks).
  path() { return nav.path(); },
  expertPath() { return nav.expertPath(); },
  optimal() { return nav.optimalLength() ?? 0; },
  budget({ times = 2 }) { return nav.budgetSteps(times) ?? null; },
  movingai() { return nav.toMovingAi(); },
  compare({ policies = [], budget = 2 }) { return nav.compare(policies, budget); },
  // The bytes of this worker's wasm memory (the soak, scripts/soak-page.mjs, watches it).
  memory() { return wasmMemory.buffer.byteLength; },
};

function snapshot() {
  if (!nav) return null;
  // The route as of this map, robot and goal (the next step would lay it first anyway), so
  // that the waypoints drawn follow an edit or a new task at once.
  nav.updateRoute();
  const state = nav.state();
  // The path: whole on a new map or episode, otherwise its cells from `pathFrom` on.
  const pathFrom = state.episode === sentEpisode ? sentCells : 0;
  const path = nav.pathFrom(pathFrom);
  sentEpisode = state.episode;
  sentCells = pathFrom + path.length / 2;
  const view = { state, map: mapId, path, pathFrom, encoding: nav.encoding(), encodingSize: nav.encodingSize() };
  // Unknown terrain: where the laser's rays from the robot end (the field of view drawn).
  view.fan = state.unknownTerrain ? nav.laserFan() : null;
  if (state.mapVersion !== cellsVersion) {
    view.cells = nav.cells();
    view.known = nav.known();
    cellsVersion = state.mapVersion;
  }
  return view;
}

self.onmessage = async ({ data: { id, op, args } }) => {
  try {
    await ready;
    const result = ops[op](args ?? {});
    self.postMessage({ id, ok: true, result, view: snapshot() });
  } catch (e) {
    self.postMessage({ id, ok: false, stale: e instanceof Stale, error: String(e?.message ?? e), view: snapshot() });
  }
};
