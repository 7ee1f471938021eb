//! The `goselo` command line: its subcommands and their arguments, each checked as it is
//! parsed (clap), so that a bad one is refused before anything runs.

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "goselo",
    version,
    about = "GOSELO robot navigation: benchmarks, training, evaluation"
)]
pub struct Args {
    #[command(subcommand)]
    pub command: Command,
}

/// A count that must be at least 1 (no episodes, epochs or steps would make figures of
/// nothing, or weights trained on nothing written over the shipped ones).
fn at_least_one() -> clap::builder::RangedU64ValueParser<usize> {
    clap::builder::RangedU64ValueParser::new().range(1..)
}

/// A side of the GOSELO map in pixels: a multiple of 8 (the network's three stride-2
/// convolutions) up to the encoder's largest.
fn input_side(s: &str) -> Result<usize, String> {
    let max = goselo::encoder::MAX_SIZE;
    match s.parse::<usize>() {
        Ok(n) if n % 8 == 0 && (8..=max).contains(&n) => Ok(n),
        _ => Err(format!(
            "the input side must be a multiple of 8 from 8 to {max}, not '{s}'"
        )),
    }
}

/// A waypoint spacing in cells, as the wasm binding takes it.
fn spacing(s: &str) -> Result<u32, String> {
    let max = goselo::route::MAX_SPACING;
    s.parse::<f64>()
        .ok()
        .and_then(|n| goselo::route::Route::check_spacing(n).ok())
        .ok_or_else(|| {
            format!(
                "the waypoint spacing must be a whole number of cells from 1 to {max}, not '{s}'"
            )
        })
}

/// A step budget in times the optimal number of moves, as the wasm binding takes it.
fn budget_times(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(b) if (0.1..=100.0).contains(&b) => Ok(b),
        _ => Err(format!(
            "the budget must be a number from 0.1 to 100, not '{s}'"
        )),
    }
}

#[derive(Subcommand)]
pub enum Command {
    /// Train the GOSELO CNN from nothing and write the weights and their card.
    Train {
        #[arg(long, default_value_t = goselo_lab::train::TrainConfig::default().seed)]
        seed: u64,
        #[arg(long, default_value_t = goselo_lab::train::TrainConfig::default().expert_episodes, value_parser = clap::value_parser!(u64).range(1..))]
        expert_episodes: u64,
        /// DAgger rounds after the expert round.
        #[arg(long, default_value_t = goselo_lab::train::TrainConfig::default().dagger_rounds)]
        dagger_rounds: u32,
        #[arg(long, default_value_t = goselo_lab::train::TrainConfig::default().dagger_episodes, value_parser = clap::value_parser!(u64).range(1..))]
        dagger_episodes: u64,
        #[arg(long, default_value_t = goselo_lab::train::TrainConfig::default().epochs_per_round, value_parser = clap::value_parser!(u32).range(1..))]
        epochs: u32,
        #[arg(long, default_value_t = goselo_lab::train::TrainConfig::default().validation_episodes, value_parser = at_least_one())]
        validation_episodes: usize,
        /// Let the last round's learning rate fall linearly towards zero.
        #[arg(long, default_value_t = goselo_lab::train::TrainConfig::default().anneal)]
        anneal: bool,
        /// DAgger rounds roll out the policy as eval and the page drive it (mirror
        /// averaging and loop escape), not the paper's rollout (tried, not shipped).
        #[arg(long, default_value_t = goselo_lab::train::TrainConfig::default().full_rollout)]
        full_rollout: bool,
        /// Write the moving average of the weights over the last round's batches instead of
        /// the last weights: `--average` or `--average true` on, `--average false` off.
        #[arg(long, default_value_t = goselo_lab::train::TrainConfig::default().average,
              action = clap::ArgAction::Set, num_args = 0..=1, default_missing_value = "true")]
        average: bool,
        /// The network's input: goselo-rule (the shipped weights': GOSELO plus a plane that
        /// tells the corner rule), goselo (the six GOSELO channels, shipped until
        /// 2026-12-20), a baseline's (novisits, reactive), or one tried and not shipped:
        /// goselo-local (GOSELO plus a local view), goselo-sqrt (the obstacle means' square
        /// roots), goselo-near (the crops of a goal at most 64 cells away on the way to the
        /// real one).
        #[arg(long, default_value_t = goselo_lab::train::TrainConfig::default().input)]
        input: goselo::encoder::InputKind,
        /// The training maps: caves (the shipped weights': small plus one cellular-automaton cave
        /// of each of 48², 64², 96², 128² and 192²), small (the baselines' and the weights' before
        /// the caves: standard with VIN-style worlds of 12²–28² four times as often), standard (the
        /// weights' before it), large (standard plus caves and MovingAI-sized maps), offices (small
        /// plus office grids of small rooms with one-cell doors; tried), detours (small's maps,
        /// every other task the one of 8 with the longest way round against the straight line;
        /// tried), squeezes (small's maps, every other task on a VIN-style world the one of 4 whose
        /// optimal path squeezes most often diagonally between two walls; tried), small8 (standard
        /// with VIN-style worlds of 12²–28² eight times as often; tried) or rules (small's maps,
        /// every other episode on a VIN-style world larger than 28² without corner cutting, for
        /// --input goselo-rule; tried).
        #[arg(long, default_value_t = goselo_lab::train::TrainConfig::default().mix)]
        mix: goselo_lab::dataset::MixKind,
        /// Channels of the three convolutions (default: the shipped network's).
        #[arg(long, value_delimiter = ',', value_parser = at_least_one())]
        channels: Option<Vec<usize>>,
        /// Width of the hidden layer (default: the shipped network's).
        #[arg(long, value_parser = at_least_one())]
        hidden: Option<usize>,
        /// Side of the GOSELO map the network takes, in pixels, a multiple of 8 (default: the
        /// shipped network's, 32; the demo's page encodes only that side).
        #[arg(long, value_parser = input_side)]
        input_side: Option<usize>,
        /// Route-guided expert episodes in round 0 on maps of real-map structure (rooms with
        /// one-cell doors, one-cell corridors, dense clutter, caves, mazes), each step labelled
        /// toward the waypoint driven to (0: none).
        #[arg(long, default_value_t = goselo_lab::train::TrainConfig::default().route_episodes)]
        route_episodes: u64,
        /// Route-guided episodes each DAgger round adds, the network driving with the route on.
        #[arg(long, default_value_t = goselo_lab::train::TrainConfig::default().route_dagger_episodes)]
        route_dagger_episodes: u64,
        /// Route-guided expert episodes in round 0 in unknown terrain, on the same maps: the
        /// robot sees with its laser, each step labelled by the expert on what it has seen.
        #[arg(long, default_value_t = goselo_lab::train::TrainConfig::default().unknown_route_episodes)]
        unknown_route_episodes: u64,
        /// The same each DAgger round adds, the network driving.
        #[arg(long, default_value_t = goselo_lab::train::TrainConfig::default().unknown_route_dagger_episodes)]
        unknown_route_dagger_episodes: u64,
        /// The waypoint spacing of the route-guided episodes (1 to 4096 cells).
        #[arg(long, default_value_t = goselo_lab::train::TrainConfig::default().route_spacing,
              value_parser = spacing)]
        route_spacing: u32,
        /// Where to write the weights (the card goes beside them, `.json`); default
        /// `weights/<input>.bin`.
        #[arg(long)]
        out: Option<std::path::PathBuf>,
    },
    /// Train the VIN baseline (from nothing, or on from `--init`) and write `weights/vin.bin` and its card.
    TrainVin {
        #[arg(long, default_value_t = goselo_lab::vintrain::VinTrainConfig::default().seed)]
        seed: u64,
        #[arg(long, default_value_t = goselo_lab::vintrain::VinTrainConfig::default().steps, value_parser = at_least_one())]
        steps: usize,
        #[arg(long, default_value_t = goselo_lab::vintrain::VinTrainConfig::default().learning_rate)]
        learning_rate: f64,
        #[arg(long, default_value_t = goselo_lab::vintrain::VinTrainConfig::default().validation_episodes, value_parser = at_least_one())]
        validation_episodes: usize,
        /// Worlds per side on which each checkpoint is driven to choose the one kept (0: the
        /// lowest loss is kept).
        #[arg(long, default_value_t = goselo_lab::vintrain::VinTrainConfig::default().select_episodes)]
        select_episodes: usize,
        /// The loss's weight at cells whose optimal moves squeeze diagonally between two walls
        /// (tried at 5: no gain, docs/experiments/weights-log.md).
        #[arg(long, default_value_t = goselo_lab::vintrain::VinTrainConfig::default().squeeze_weight)]
        squeeze_weight: f64,
        /// Start from these VIN weights instead of from nothing (training in stages).
        #[arg(long)]
        init: Option<std::path::PathBuf>,
        #[arg(long, default_value = "weights/vin.bin")]
        out: std::path::PathBuf,
    },
    /// Run a policy on MovingAI scenarios or generated worlds and print the figures.
    Eval(EvalArgs),
    /// Every policy (GOSELO, VIN, reactive CNN, GOSELO without visits, expert) on the same
    /// scenarios, known and unknown terrain; writes a Markdown table.
    Results {
        #[arg(long, default_value_t = goselo_lab::results::ResultsConfig::default().count, value_parser = at_least_one())]
        count: usize,
        #[arg(long, default_value_t = goselo_lab::results::ResultsConfig::default().per_map)]
        per_map: usize,
        #[arg(long, default_value_t = goselo_lab::results::ResultsConfig::default().vin_per_map)]
        vin_per_map: usize,
        #[arg(long, default_value_t = goselo_lab::results::ResultsConfig::default().unknown_per_map)]
        unknown_per_map: usize,
        #[arg(long, default_value_t = goselo_lab::results::ResultsConfig::default().vin_unknown_count, value_parser = at_least_one())]
        vin_unknown_count: usize,
        /// Seed of the generated worlds (not used in training or tuning).
        #[arg(long, default_value_t = goselo_lab::results::ResultsConfig::default().seed)]
        seed: u64,
        /// MovingAI maps folder (default data/movingai, the sample maps the project carries).
        #[arg(long)]
        maps: Option<std::path::PathBuf>,
        #[arg(long, default_value = "docs/results.md")]
        out: std::path::PathBuf,
        /// Episodes run at once, as for `eval` (the table's decision times share the cores).
        #[arg(long, default_value_t = 1)]
        jobs: usize,
    },
    /// The horizon curve: success on the MovingAI sample maps against the waypoint spacing,
    /// route + GOSELO beside route + greedy, and the pure mode; writes a Markdown table and an
    /// SVG plot beside it.
    Horizon {
        /// Waypoint spacings in cells (the pure mode is measured after them).
        #[arg(long, value_delimiter = ',', default_values_t = goselo_lab::horizon::SPACINGS, value_parser = spacing)]
        spacings: Vec<u32>,
        #[arg(long, default_value_t = 200)]
        per_map: usize,
        /// MovingAI maps folder (default data/movingai, the sample maps the project carries).
        #[arg(long)]
        maps: Option<std::path::PathBuf>,
        /// The table; the plot goes beside it (`.svg`).
        #[arg(long, default_value = "docs/horizon.md")]
        out: std::path::PathBuf,
        /// Episodes run at once, as for `eval`.
        #[arg(long, default_value_t = 1)]
        jobs: usize,
    },
    /// Compare two GOSELO weight files value by value, to the bit (the record files of two
    /// trainings that computed the same weights differ in random parameter ids); exit status
    /// 1 where any value differs.
    Compare {
        /// The first weights file (its card `.json` beside it gives the network's shape; the
        /// shipped shape where there is none).
        first: std::path::PathBuf,
        /// The second weights file, for a network of the same shape.
        second: std::path::PathBuf,
    },
    /// Pack GOSELO weights for the download (the large matrices as 8-bit integers with a
    /// scale per output, the rest as it was): what the page, the package and every command
    /// run as the shipped weights is `weights/goselo.bin` packed into `weights/goselo.q8`.
    Pack {
        /// The half-precision weights, as `train` writes them.
        #[arg(default_value = "weights/goselo.bin")]
        input: std::path::PathBuf,
        /// Where to write them packed.
        #[arg(long, default_value = "weights/goselo.q8")]
        out: std::path::PathBuf,
    },
    /// Median time of one encoding and one expert replan on generated maps.
    Bench {
        /// Map sides (8 or more: a VIN-style world needs room for its tasks).
        #[arg(long, value_delimiter = ',', default_value = "32,128,512,1024",
              value_parser = clap::value_parser!(u32).range(8..=goselo::grid::MAX_SIDE as i64))]
        sizes: Vec<u32>,
        /// Encoding side.
        #[arg(long, default_value_t = goselo::encoder::DEFAULT_SIZE)]
        encoding_size: usize,
        /// Encodings timed per map.
        #[arg(long, default_value_t = 200, value_parser = at_least_one())]
        reps: usize,
        /// Also time `pathfinding::dijkstra_all` for the replan.
        #[arg(long)]
        with_crate: bool,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
        /// Time one decision instead: GOSELO, VIN and expert replanning.
        #[arg(long, conflicts_with = "routes")]
        decisions: bool,
        /// Time the route planners instead, on an office grid and a cave of each size: the
        /// project's cost field, pathfinding's A* and HPA* (hierarchical_pathfinding), a first
        /// route and a route again after one cell of it is blocked, and each route's length
        /// against the optimum.
        #[arg(long)]
        routes: bool,
    },
}

/// `goselo eval`'s arguments.
#[derive(clap::Args)]
pub struct EvalArgs {
    #[arg(long, default_value = "cnn")]
    pub policy: goselo::PolicyKind,
    /// A MovingAI `.map` file or a folder of them.
    #[arg(long)]
    pub maps: Option<std::path::PathBuf>,
    /// A `.scen` file whose lines name maps in the `--maps` folder (default: every
    /// `<map>.scen` beside the maps).
    #[arg(long)]
    pub scen: Option<std::path::PathBuf>,
    /// Scenarios per map, spread evenly across the buckets (0 = all).
    #[arg(long, default_value_t = 200)]
    pub per_map: usize,
    /// Generated VIN-style worlds of this side instead of MovingAI files (8 or more: a
    /// world needs room for its tasks).
    #[arg(long, conflicts_with_all = ["maps", "scen"],
          value_parser = clap::value_parser!(u32).range(8..=goselo::grid::MAX_SIDE as i64))]
    pub size: Option<u32>,
    #[arg(long, default_value_t = 100, value_parser = at_least_one())]
    pub count: usize,
    #[arg(long, default_value_t = 1000)]
    pub seed: u64,
    #[arg(long, default_value = "nocut")]
    pub corner: goselo::CornerRule,
    /// Step budget, in multiples of the optimal number of moves (0.1 to 100).
    #[arg(long, default_value_t = 2.0, value_parser = budget_times, allow_negative_numbers = true)]
    pub budget: f64,
    /// Unknown terrain: the robot starts knowing nothing and sees with its laser
    /// (±50°, 100 cells); every policy plans on what it has seen.
    #[arg(long)]
    pub unknown: bool,
    /// Route-guided: the policy drives to waypoints along a shortest route on the map the
    /// robot knows (every --spacing cells), the next one taken within a cell of the
    /// current; without it, the paper's pure mode (the policy drives for the goal).
    #[arg(long)]
    pub route: bool,
    /// Cells along the route between waypoints (1 to 4096), with --route.
    #[arg(long, requires = "route", default_value_t = goselo::route::DEFAULT_SPACING,
          value_parser = spacing)]
    pub spacing: u32,
    /// Weights to load instead of the shipped ones (the network's shape is read from
    /// the card beside them, `FILE.json`, when there is one).
    #[arg(long)]
    pub weights: Option<std::path::PathBuf>,
    /// The input the CNN weights were trained on (default: the policy's own).
    #[arg(long)]
    pub input: Option<goselo::encoder::InputKind>,
    /// The CNN without mirror averaging (one forward pass per decision, as in the paper).
    #[arg(long)]
    pub no_mirror: bool,
    /// The CNN without loop escape (the paper's rollout).
    #[arg(long)]
    pub no_escape: bool,
    /// Also give the figures by optimal path length (bands 0–32, 32–64, … 1024+ cells;
    /// JSON key `by_length`).
    #[arg(long)]
    pub by_length: bool,
    /// Also give the figures by detour, the optimal length over the straight-line
    /// distance (bands 1–1.05, 1.05–1.25, 1.25–1.5, 1.5–2, 2–4, 4+; JSON key `by_detour`).
    #[arg(long)]
    pub by_detour: bool,
    /// Also give the figures by the number of the expert path's diagonal squeezes between
    /// two blocked cells, which only corner cutting allows (bands 0, 1, 2+; JSON key
    /// `by_squeezes`).
    #[arg(long)]
    pub by_squeezes: bool,
    /// Episodes run at once, one thread each (0 = one per core). The outcomes are the
    /// same for any value; the decision times are not when the threads share cores.
    #[arg(long, default_value_t = 1)]
    pub jobs: usize,
    #[arg(long)]
    pub json: bool,
}
