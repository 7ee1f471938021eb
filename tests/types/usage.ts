// The npm package's TypeScript types as a user's code meets them: `tsc --strict` compiles this
// file against pkg/goselo.d.ts (tests/e2e/types.test.mjs). Each `@ts-expect-error` line must
// fail to type-check, so types that decayed to `any` fail the test.
import init, {
  Navigator, encodeState,
  type Cell, type Comparison, type Dir, type MovingAiScenario, type NavState, type StepReport,
} from '../../pkg/goselo.js';

export async function drive(mapText: string, scenText: string): Promise<number> {
  await init();
  const nav: Navigator = Navigator.fromMovingAi(mapText);
  nav.setPolicy('cnn');
  nav.setCornerRule('nocut');
  const tasks: MovingAiScenario[] = Navigator.parseScenarios(scenText);
  const first: MovingAiScenario | undefined = tasks[0];
  if (first) nav.setTask(first.start.x, first.start.y, first.goal.x, first.goal.y);
  const goal: Cell = nav.randomGoal(7);
  nav.setRoute(true, 16);
  nav.setRoute(false);
  nav.setRoute(true);
  const target: Cell = nav.updateRoute();
  const spacing: number | null = nav.state().route;
  const ahead: Cell[] = nav.state().waypoints;
  const budget: number | undefined = nav.budgetSteps(2);
  let s: NavState = nav.state();
  while (s.status === 'moving' && s.steps < (budget ?? 1000)) {
    const r: StepReport = nav.step();
    const dir: Dir | null = r.dir;
    const refused: boolean[] = r.blocked;
    if (dir === 'N' && (r.bumped || refused[6])) break;
    s = nav.state();
  }
  const parameters: number = nav.setWeights(new Uint8Array(0), '{"network": {}}');
  nav.useShippedWeights();
  const custom: boolean = s.customWeights;
  const runs: Comparison[] = nav.compare([], 2);
  const ratio: number | null = runs[0]?.pathRatio ?? null;
  const path: Uint32Array = nav.path();
  const fromCanvas: Navigator = Navigator.fromRgba(2, 1, new ImageData(2, 1).data);
  const enc: Float32Array = encodeState(4, 3, new Uint8Array(12), new Uint32Array(12), 0, 0, 3, 2, 8);
  nav.free();
  // @ts-expect-error: a status the navigator never reports
  if (s.status === 'flying') return -1;
  // @ts-expect-error: a cell has no z
  goal.z = 1;
  // @ts-expect-error: the budget is a number
  nav.budgetSteps('2');
  // @ts-expect-error: weights are bytes, not a path
  nav.setWeights('weights/goselo.bin');
  // @ts-expect-error: the route switch is a boolean
  nav.setRoute('on', 16);
  // @ts-expect-error: a waypoint is a cell, not a number
  const wrong: number = ahead[0];
  // @ts-expect-error: parseScenarios is static
  nav.parseScenarios(scenText);
  fromCanvas.free();
  return path.length + enc.length + (ratio ?? 0) + goal.x + parameters + (custom ? 1 : 0)
    + target.x + (spacing ?? 0) + ahead.length + wrong;
}
