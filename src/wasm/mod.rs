//! The WebAssembly binding: the only code that knows about JavaScript. Every entry point checks
//! its arguments and returns a JS `Error` with a message instead of panicking; the core below
//! is plain Rust that tests natively.

use crate::builtin;
use crate::encoder::InputKind;
use crate::formats;
use crate::generate::{generate, MapKind};
use crate::grid::{Cell, CornerRule, Grid, MAX_SIDE};
use crate::model::{Cpu, GoseloNet};
use crate::navigator::Navigator;
use crate::policy::PolicyKind;
use crate::scenarios::far_pair;
use serde::Serialize;
use wasm_bindgen::prelude::*;

mod args;
mod measure;
mod policies;
use args::{
    cell, js_bytes, js_coordinates, js_err, js_string, named_cell, optional_js_bytes, to_js, whole,
};
use policies::{default_policy, make_policy};

/// The types of the JS values the entry points return, in `pkg/goselo.d.ts`.
#[wasm_bindgen(typescript_custom_section)]
const TS_TYPES: &str = include_str!("types.d.ts");

/// Installs the panic hook so that a bug shows as a readable console message.
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

/// Encoding side used by the page.
const PAGE_ENCODING_SIZE: usize = crate::encoder::DEFAULT_SIZE;

/// A robot on a map, driven by a policy.
#[wasm_bindgen(js_name = Navigator)]
pub struct WasmNavigator {
    nav: Navigator,
    policy: PolicyKind,
    /// The network of the `cnn` policy when not the shipped one ([`WasmNavigator::set_weights`]).
    weights: Option<(GoseloNet<Cpu>, InputKind)>,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct State {
    width: u32,
    height: u32,
    agent: Cell,
    goal: Cell,
    heading: u8,
    status: crate::navigator::Status,
    message: &'static str,
    steps: u64,
    episode: u64,
    path_length: f64,
    scores: [f32; 8],
    policy: PolicyKind,
    corner_rule: CornerRule,
    map_version: u64,
    unknown_terrain: bool,
    custom_weights: bool,
    /// The waypoint spacing when route-guided, `None` in the paper's pure mode.
    route: Option<u32>,
    /// The cell the policy drives to: the current waypoint, else the goal.
    target: Cell,
    /// The waypoints still ahead, the current one first and the goal last.
    waypoints: Vec<Cell>,
}

impl WasmNavigator {
    fn on(grid: Grid, start: Cell, goal: Cell) -> Result<WasmNavigator, JsError> {
        let policy = default_policy();
        let mut nav = Navigator::new(
            grid,
            start,
            goal,
            CornerRule::NoCut,
            make_policy(policy, None)?,
            PAGE_ENCODING_SIZE,
        )
        .map_err(js_err)?;
        nav.keep_encoding(true);
        nav.set_route(Some(crate::route::DEFAULT_SPACING))
            .map_err(js_err)?;
        Ok(WasmNavigator {
            nav,
            policy,
            weights: None,
        })
    }

    fn on_grid(grid: Grid) -> Result<WasmNavigator, JsError> {
        let (s, g) = far_pair(&grid, CornerRule::NoCut)
            .ok_or_else(|| JsError::new("the map has no two connected free cells"))?;
        Self::on(grid, s, g)
    }
}

#[wasm_bindgen(js_class = Navigator)]
impl WasmNavigator {
    /// Names of the built-in maps, the default first.
    #[wasm_bindgen(js_name = builtinNames)]
    pub fn builtin_names() -> Vec<String> {
        builtin::NAMES.iter().map(|s| s.to_string()).collect()
    }

    /// The widest waypoint spacing `setRoute` takes (the narrowest is 1).
    #[wasm_bindgen(js_name = maxSpacing)]
    pub fn max_spacing() -> u32 {
        crate::route::MAX_SPACING
    }

    /// Names of the map kinds `generate` takes, in the generator's order.
    #[wasm_bindgen(js_name = mapKinds)]
    pub fn map_kinds() -> Vec<String> {
        MapKind::ALL.iter().map(|k| k.name().to_string()).collect()
    }

    /// A navigator on a built-in map.
    #[wasm_bindgen(js_name = fromBuiltin)]
    pub fn from_builtin(
        #[wasm_bindgen(unchecked_param_type = "string")] name: JsValue,
    ) -> Result<WasmNavigator, JsError> {
        let name = js_string("name", &name)?;
        let (g, s, t) = builtin::builtin(&name).ok_or_else(|| {
            JsError::new(&format!(
                "unknown built-in map '{name}' (expected {})",
                crate::names::or_list(builtin::NAMES.iter().copied())
            ))
        })?;
        Self::on(g, s, t)
    }

    /// A navigator on a MovingAI `.map` text; start and goal far apart.
    #[wasm_bindgen(js_name = fromMovingAi)]
    pub fn from_movingai(
        #[wasm_bindgen(unchecked_param_type = "string")] text: JsValue,
    ) -> Result<WasmNavigator, JsError> {
        let map = js_string("text", &text)?;
        Self::on_grid(formats::parse_movingai_map(&map).map_err(js_err)?)
    }

    /// A navigator on RGBA pixels (dark opaque pixels are obstacles), such as a canvas's
    /// `ImageData.data`.
    #[wasm_bindgen(js_name = fromRgba)]
    pub fn from_rgba(
        width: f64,
        height: f64,
        #[wasm_bindgen(unchecked_param_type = "Uint8Array | Uint8ClampedArray | number[]")]
        rgba: JsValue,
    ) -> Result<WasmNavigator, JsError> {
        let m = MAX_SIDE as f64;
        let w = whole("width", width, 1.0, m)?;
        let h = whole("height", height, 1.0, m)?;
        let rgba = js_bytes("rgba", &rgba)?;
        Self::on_grid(formats::grid_from_rgba(w, h, &rgba).map_err(js_err)?)
    }

    /// A navigator on a generated map of a kind `mapKinds` names.
    #[wasm_bindgen(js_name = generate)]
    pub fn generate_map(
        #[wasm_bindgen(unchecked_param_type = "string")] kind: JsValue,
        width: f64,
        height: f64,
        seed: f64,
    ) -> Result<WasmNavigator, JsError> {
        let kind: MapKind = js_string("kind", &kind)?.parse().map_err(js_err)?;
        let m = MAX_SIDE as f64;
        let w = whole("width", width, 1.0, m)?;
        let h = whole("height", height, 1.0, m)?;
        let seed = whole("seed", seed, 0.0, u32::MAX as f64)?;
        Self::on_grid(generate(kind, w, h, seed as u64).map_err(js_err)?)
    }

    #[wasm_bindgen(getter)]
    pub fn width(&self) -> u32 {
        self.nav.grid().width()
    }

    #[wasm_bindgen(getter)]
    pub fn height(&self) -> u32 {
        self.nav.grid().height()
    }

    /// Blocks or frees one cell; returns whether the map changed.
    #[wasm_bindgen(js_name = setCell)]
    pub fn set_cell(&mut self, x: f64, y: f64, blocked: bool) -> Result<bool, JsError> {
        self.nav.set_cell(cell(x, y)?, blocked).map_err(js_err)
    }

    /// Blocks or frees a disc of cells; returns how many changed.
    pub fn paint(&mut self, x: f64, y: f64, radius: f64, blocked: bool) -> Result<u32, JsError> {
        let r = whole("radius", radius, 0.0, 64.0)?;
        self.nav.paint(cell(x, y)?, r, blocked).map_err(js_err)
    }

    /// Moves the goal to a free cell (a new episode starts).
    #[wasm_bindgen(js_name = setGoal)]
    pub fn set_goal(&mut self, x: f64, y: f64) -> Result<(), JsError> {
        self.nav.set_goal(cell(x, y)?).map_err(js_err)
    }

    /// Moves the robot to a free cell (a new episode starts).
    #[wasm_bindgen(js_name = setRobot)]
    pub fn set_robot(&mut self, x: f64, y: f64) -> Result<(), JsError> {
        self.nav.set_robot(cell(x, y)?).map_err(js_err)
    }

    /// Unknown terrain on (the robot forgets the map and sees it with its laser: ±50°, 100
    /// cells) or off (it knows the true map). Starts a new episode.
    #[wasm_bindgen(js_name = setUnknownTerrain)]
    pub fn set_unknown_terrain(&mut self, on: bool) {
        self.nav.set_unknown_terrain(on);
    }

    /// Route-guided driving (on, the default: the policy drives to waypoints `spacing` cells
    /// apart along a shortest route on the map the robot knows, 16 when omitted) or the
    /// paper's pure mode (off: the policy drives for the goal itself). The episode goes on. A
    /// spacing that is not a whole number from 1 to 4096 is refused and nothing changes.
    #[wasm_bindgen(js_name = setRoute)]
    pub fn set_route(&mut self, on: bool, spacing: Option<f64>) -> Result<(), JsError> {
        let spacing = match spacing {
            Some(s) => crate::route::Route::check_spacing(s).map_err(js_err)?,
            None => crate::route::DEFAULT_SPACING,
        };
        self.nav.set_route(on.then_some(spacing)).map_err(js_err)
    }

    /// Brings the route up to date with the map, robot and goal and returns the cell the
    /// policy drives to (the next step does this first anyway: calling it after an edit shows
    /// the new waypoints at once, and times the route's upkeep apart from the decision).
    #[wasm_bindgen(js_name = updateRoute, unchecked_return_type = "Cell")]
    pub fn update_route(&mut self) -> Result<JsValue, JsError> {
        to_js(&self.nav.update_route())
    }

    /// In unknown terrain, what the robot knows of each cell, row-major: 0 unseen, 1 seen
    /// free, 2 seen obstacle; empty when the terrain is known.
    pub fn known(&self) -> Vec<u8> {
        self.nav.known().unwrap_or_default()
    }

    /// In unknown terrain, where the laser's rays from the robot end, `[x0, y0, x1, y1, ...]`
    /// in cells (a cell's centre at + 0.5; 201 rays over ±50° of the heading, each to the
    /// first obstacle, the map's edge or 100 cells); empty when the terrain is known.
    #[wasm_bindgen(js_name = laserFan)]
    pub fn laser_fan(&self) -> Vec<f32> {
        let ends = self.nav.laser_fan().unwrap_or_default();
        ends.iter().flat_map(|p| [p.x as f32, p.y as f32]).collect()
    }

    /// Chooses the corner rule: `cut` or `nocut`.
    #[wasm_bindgen(js_name = setCornerRule)]
    pub fn set_corner_rule(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "string")] name: JsValue,
    ) -> Result<(), JsError> {
        self.nav
            .set_rule(js_string("name", &name)?.parse().map_err(js_err)?);
        Ok(())
    }

    /// A new task: the robot to (`start_x`, `start_y`) and the goal to (`goal_x`, `goal_y`),
    /// both free cells, one new episode. On an error (which of the two, and why) nothing
    /// changes.
    #[wasm_bindgen(js_name = setTask)]
    pub fn set_task(
        &mut self,
        start_x: f64,
        start_y: f64,
        goal_x: f64,
        goal_y: f64,
    ) -> Result<(), JsError> {
        let start = named_cell(["start x", "start y"], start_x, start_y)?;
        let goal = named_cell(["goal x", "goal y"], goal_x, goal_y)?;
        self.nav.set_task(start, goal).map_err(js_err)
    }

    /// A new random goal from `seed`, connected to the robot's cell on the true map and at
    /// least a quarter of the map's shorter side away where the map allows; one new episode.
    /// Returns the goal; an error when no other cell is connected (nothing changes then).
    #[wasm_bindgen(js_name = randomGoal, unchecked_return_type = "Cell")]
    pub fn random_goal(&mut self, seed: f64) -> Result<JsValue, JsError> {
        let seed = whole("seed", seed, 0.0, u32::MAX as f64)?;
        let goal = self.nav.random_goal(seed as u64).ok_or_else(|| {
            let at = self.nav.agent();
            js_err(format!(
                "no free cell is connected to the robot's cell ({}, {})",
                at.x, at.y
            ))
        })?;
        to_js(&goal)
    }

    /// The scenarios of a MovingAI `.scen` text, in file order; an error names the line and
    /// the reason. Which map they fit is the caller's to check (their `width` and `height`).
    #[wasm_bindgen(js_name = parseScenarios, unchecked_return_type = "MovingAiScenario[]")]
    pub fn parse_scenarios(
        #[wasm_bindgen(unchecked_param_type = "string")] text: JsValue,
    ) -> Result<JsValue, JsError> {
        let scen = js_string("text", &text)?;
        to_js(&formats::parse_movingai_scen(&scen).map_err(js_err)?)
    }

    /// Takes up an episode where it was: `path` is the robot's way so far as `[x0, y0, x1, y1,
    /// ...]` (each cell one move from the one before or, for a bump, that cell again; the last
    /// where the robot stands), as `path()` gave it; in unknown terrain `known` is what it had
    /// seen, as `known()` gave it (omit it to keep what this navigator has seen). Visits,
    /// steps, path length and heading follow from the path. On an error nothing changes.
    pub fn resume(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "Uint32Array | number[]")] path: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "Uint8Array | number[] | null")]
        known: JsValue,
    ) -> Result<(), JsError> {
        let path = js_coordinates("path", &path)?;
        let known = optional_js_bytes("known", &known)?;
        if path.len() % 2 != 0 {
            return Err(JsError::new(&format!(
                "the path has {} numbers; it needs x, y pairs",
                path.len()
            )));
        }
        let cells: Vec<Cell> = path.chunks(2).map(|p| Cell::new(p[0], p[1])).collect();
        self.nav.resume(&cells, known.as_deref()).map_err(js_err)
    }

    /// Clears visits and the path; the robot stays.
    #[wasm_bindgen(js_name = newEpisode)]
    pub fn new_episode(&mut self) {
        self.nav.new_episode();
    }

    /// One step; returns `{ status, dir, avoided, bumped, at }`.
    #[wasm_bindgen(unchecked_return_type = "StepReport")]
    pub fn step(&mut self) -> Result<JsValue, JsError> {
        let r = self.nav.step();
        to_js(&r)
    }

    /// The whole state: robot, goal, heading, status, scores, counters.
    #[wasm_bindgen(unchecked_return_type = "NavState")]
    pub fn state(&self) -> Result<JsValue, JsError> {
        let n = &self.nav;
        to_js(&State {
            width: n.grid().width(),
            height: n.grid().height(),
            agent: n.agent(),
            goal: n.goal(),
            heading: n.heading() as u8,
            status: n.status(),
            message: n.status().message(),
            steps: n.steps(),
            episode: n.episode(),
            path_length: n.path_length(),
            scores: n.last_scores(),
            policy: self.policy,
            corner_rule: n.rule(),
            // Changes when either the true or the known map does.
            map_version: n.map_version() + n.truth_version(),
            unknown_terrain: n.unknown_terrain(),
            custom_weights: self.weights.is_some(),
            route: n.route().map(|r| r.spacing()),
            target: n.target(),
            waypoints: n.waypoints(),
        })
    }

    /// Where the robot stood after each step, the start first, as `[x0, y0, x1, y1, ...]` (a
    /// bump into an unseen wall, in unknown terrain, repeats the cell).
    pub fn path(&self) -> Vec<u32> {
        self.path_from(0)
    }

    /// The path from its cell `start` on (`path()` without its first `start` cells; empty when
    /// `start` is past its end): within one `episode` (see `state()`) the path only grows, so a
    /// caller holding its first cells fetches just the new ones.
    #[wasm_bindgen(js_name = pathFrom)]
    pub fn path_from(&self, start: usize) -> Vec<u32> {
        let path = self.nav.path();
        path[start.min(path.len())..]
            .iter()
            .flat_map(|c| [c.x, c.y])
            .collect()
    }

    /// Visit counts, row-major.
    pub fn visits(&self) -> Vec<u32> {
        self.nav.visits().to_vec()
    }

    /// Obstacles of the true map, row-major (1 blocked, 0 free).
    pub fn cells(&self) -> Vec<u8> {
        self.nav.truth().cells().iter().map(|&b| b as u8).collect()
    }

    /// Side of the encoding.
    #[wasm_bindgen(js_name = encodingSize)]
    pub fn encoding_size(&self) -> usize {
        self.nav.encoder().size()
    }

    /// The encoding of the current state the policy sees, channel-planar: the six GOSELO
    /// channels (`6 x S x S` values), then, for weights trained on `goselo-rule`, the corner
    /// rule's plane (`7 x S x S`); the GOSELO map for the policies without a network.
    pub fn encoding(&self) -> Vec<f32> {
        self.nav.encode_now().data
    }

    /// The map as MovingAI `.map` text.
    #[wasm_bindgen(js_name = toMovingAi)]
    pub fn to_movingai(&self) -> String {
        formats::write_movingai_map(self.nav.truth())
    }
}

/// The GOSELO encoding of one state, for tests and tools: `cells` row-major obstacle flags,
/// `visits` row-major counts.
#[wasm_bindgen(js_name = encodeState)]
#[allow(clippy::too_many_arguments)]
pub fn encode_state(
    width: f64,
    height: f64,
    cells: &[u8],
    visits: &[u32],
    agent_x: f64,
    agent_y: f64,
    goal_x: f64,
    goal_y: f64,
    size: f64,
) -> Result<Vec<f32>, JsError> {
    let m = MAX_SIDE as f64;
    let w = whole("width", width, 1.0, m)?;
    let h = whole("height", height, 1.0, m)?;
    let grid = Grid::from_cells(w, h, cells.iter().map(|&c| c != 0).collect()).map_err(js_err)?;
    if visits.len() != grid.len() {
        return Err(JsError::new(&format!(
            "expected {} visit counts, got {}",
            grid.len(),
            visits.len()
        )));
    }
    let size = whole("size", size, 4.0, crate::encoder::MAX_SIZE as f64)? as usize;
    let agent = cell(agent_x, agent_y)?;
    let goal = cell(goal_x, goal_y)?;
    for (what, c) in [("agent", agent), ("goal", goal)] {
        if !grid.contains(c) {
            return Err(JsError::new(&format!("{what} lies outside the map")));
        }
    }
    let enc = crate::encoder::Encoder::new(&grid, visits, size).map_err(js_err)?;
    Ok(enc.encode(agent, goal, crate::grid::Dir::E).data)
}
