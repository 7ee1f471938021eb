/** A grid cell. */
export interface Cell { x: number; y: number }
/** Where the robot stands: moving, arrived, no_path (walled off; it keeps acting), boxed. */
export type Status = "moving" | "arrived" | "no_path" | "boxed";
/** A move: E, SE, S, SW, W, NW, N, NE (image coordinates, y down). */
export type Dir = "E" | "SE" | "S" | "SW" | "W" | "NW" | "N" | "NE";
/** What one step did. */
/** `blocked`: the moves not legal where the robot decided, one per direction in the order
 * E, SE, S, SW, W, NW, N, NE (on the map it knew then, under the corner rule). */
export interface StepReport { status: Status; dir: Dir | null; avoided: boolean; bumped: boolean; at: Cell; blocked: boolean[] }
/** The navigator's state. `heading` is a direction index (0 = E, 2 = S, 6 = N); `scores` are
 * the policy's last scores of the eight world directions (higher is better). */
export interface NavState {
  width: number; height: number; agent: Cell; goal: Cell; heading: number;
  status: Status; message: string; steps: number; pathLength: number; scores: number[];
  /** Changes when an episode begins (the path is replaced); until then `path()` only grows. */
  episode: number;
  policy: "cnn" | "vin" | "expert" | "greedy"; cornerRule: "cut" | "nocut"; mapVersion: number;
  /** Unknown terrain: the robot sees with its laser and plans on what it has seen. */
  unknownTerrain: boolean;
  /** The `cnn` policy drives with weights given to `setWeights`, not the shipped ones. */
  customWeights: boolean;
  /** Route-guided driving (`setRoute`): the waypoint spacing in cells; null in the paper's
   * pure mode, where the policy drives for the goal itself. */
  route: number | null;
  /** The cell the policy drives to: the current waypoint, else the goal. */
  target: Cell;
  /** The waypoints still ahead, the current one first and the goal last (empty in the pure
   * mode, or where the goal cannot be reached on the map the robot knows). */
  waypoints: Cell[];
}
/** One line of a MovingAI `.scen` file (`Navigator.parseScenarios`): the map it was made for
 * (its path as written and its size), start, goal and the optimal length with no corner
 * cutting, as the file gives it. */
export interface MovingAiScenario {
  bucket: number; map: string; width: number; height: number; start: Cell; goal: Cell;
  optimal: number;
}
/** One policy's run of the current task (`Navigator.compare`). */
export interface Comparison {
  policy: "cnn" | "vin" | "expert" | "greedy"; reached: boolean; steps: number;
  /** The most moves it had: the budget times the optimal number of moves. */
  budgetSteps: number; pathLength: number; optimal: number;
  /** Path length over the optimal length; null when the goal was not reached. */
  pathRatio: number | null; medianMsPerDecision: number;
  /** All its decisions together (a policy that plans once, as VIN, pays it here). */
  totalMs: number;
}
