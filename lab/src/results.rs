//! The results table (`goselo results`, written to docs/results.md): every policy on the same
//! scenarios — generated VIN-style worlds of 16², 28², 64² (corner cutting, VIN's rule) and
//! the MovingAI sample maps (no corner cutting) — in known and in unknown terrain.

use crate::evalcli::{generated, movingai, policy_maker_with, CnnOptions, Settings};
use crate::summary::Summary;
use goselo::grid::CornerRule;
use goselo::policy::PolicyKind;
use serde::Serialize;
use std::path::PathBuf;

/// What to run.
#[derive(Clone, Debug, Serialize)]
pub struct ResultsConfig {
    /// Generated worlds per size.
    pub count: usize,
    /// MovingAI scenarios per map, spread across the buckets.
    pub per_map: usize,
    /// VIN's MovingAI scenarios per map in known terrain (one value iteration over a 512² map
    /// per episode).
    pub vin_per_map: usize,
    /// MovingAI scenarios per map in unknown terrain (the expert plans again over the whole
    /// 512² map at almost every step).
    pub unknown_per_map: usize,
    /// VIN's generated worlds per size in unknown terrain (a value iteration at almost every
    /// step).
    pub vin_unknown_count: usize,
    pub seed: u64,
    pub budget: f64,
    pub maps: Option<PathBuf>,
    /// Episodes run at once ([`Settings::jobs`]).
    pub jobs: usize,
}

impl Default for ResultsConfig {
    fn default() -> Self {
        ResultsConfig {
            count: 200,
            per_map: 20,
            // VIN runs the same sets as the others since its recurrence became a plain loop
            // (docs/experiments/log.md: 2 and 50 before).
            vin_per_map: 20,
            unknown_per_map: 4,
            vin_unknown_count: 200,
            seed: 11000,
            budget: 2.0,
            maps: None,
            jobs: 1,
        }
    }
}

/// The header's sentence on VIN's smaller sets, if it has any.
fn vin_sets(cfg: &ResultsConfig) -> String {
    if cfg.vin_per_map == cfg.per_map && cfg.vin_unknown_count >= cfg.count {
        return String::new();
    }
    format!(
        " VIN, whose value iteration covers the whole map, runs {} scenarios per MovingAI map \
         and {} worlds per size in unknown terrain.",
        cfg.vin_per_map,
        cfg.vin_unknown_count.min(cfg.count)
    )
}

/// One row of the table: a policy, its name there, the CNN policies' options (ignored by
/// the others) and whether it drives route-guided ([`goselo::route`], the default spacing).
#[derive(Clone, Copy, Debug)]
pub struct RowSpec {
    pub policy: PolicyKind,
    pub name: &'static str,
    pub options: CnnOptions,
    pub route: Option<u32>,
}

const fn row(policy: PolicyKind, name: &'static str, options: CnnOptions) -> RowSpec {
    RowSpec {
        policy,
        name,
        options,
        route: None,
    }
}

const fn routed(policy: PolicyKind, name: &'static str) -> RowSpec {
    RowSpec {
        policy,
        name,
        options: CnnOptions::FULL,
        route: Some(goselo::route::DEFAULT_SPACING),
    }
}

/// The rows, in order: the route-guided policies, then the paper's pure mode.
pub const ROWS: [RowSpec; 10] = [
    routed(PolicyKind::Cnn, "Route + GOSELO"),
    routed(PolicyKind::Greedy, "Route + greedy"),
    routed(PolicyKind::Vin, "Route + VIN"),
    routed(PolicyKind::Expert, "Route + expert"),
    row(PolicyKind::Cnn, "GOSELO", CnnOptions::FULL),
    row(
        PolicyKind::Cnn,
        "GOSELO, paper's rollout (no mirror averaging, no loop escape)",
        CnnOptions::PAPER,
    ),
    row(PolicyKind::Vin, "VIN", CnnOptions::FULL),
    row(PolicyKind::Reactive, "Reactive CNN", CnnOptions::FULL),
    row(
        PolicyKind::NoVisits,
        "GOSELO without visits",
        CnnOptions::FULL,
    ),
    row(PolicyKind::Expert, "Expert (Dijkstra)", CnnOptions::FULL),
];

/// The generated sizes (the columns before MovingAI).
pub const SIZES: [u32; 3] = [16, 28, 64];

/// One cell of the table.
#[derive(Clone, Debug, Serialize)]
#[serde(untagged)]
pub enum Entry {
    Ran(Summary),
    Skipped(String),
}

/// One policy's figures: `[known, unknown]` x `[16², 28², 64², MovingAI]`.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    pub policy: PolicyKind,
    pub name: &'static str,
    pub cells: [[Entry; 4]; 2],
}

fn run_row(spec: RowSpec, cfg: &ResultsConfig) -> Row {
    let RowSpec {
        policy: kind,
        name,
        options,
        route,
    } = spec;
    let make = policy_maker_with(kind, None, None, options, None);
    let mut cells: [[Entry; 4]; 2] = Default::default();
    for (t, unknown) in [false, true].into_iter().enumerate() {
        for (s, &n) in SIZES.iter().enumerate() {
            cells[t][s] = match &make {
                Err(e) => Entry::Skipped(e.to_string()),
                Ok(make) => {
                    let count = if kind == PolicyKind::Vin && unknown {
                        cfg.vin_unknown_count.min(cfg.count)
                    } else {
                        cfg.count
                    };
                    let settings = Settings {
                        rule: CornerRule::Cut,
                        budget: cfg.budget,
                        unknown,
                        route,
                        jobs: cfg.jobs,
                    };
                    match generated(n, count, cfg.seed, &settings, &**make) {
                        Ok(s) => Entry::Ran(s),
                        Err(e) => Entry::Skipped(e.to_string()),
                    }
                }
            };
            eprintln!(
                "{name}: {n}² {} done",
                if unknown { "unknown" } else { "known" }
            );
        }
        cells[t][3] = match (&make, &cfg.maps) {
            (Err(e), _) => Entry::Skipped(e.to_string()),
            (_, None) => Entry::Skipped("MovingAI maps not found".into()),
            (Ok(_), Some(_)) if kind == PolicyKind::Vin && unknown => Entry::Skipped(
                "not run: the value iteration over the whole map runs again at almost every \
                 step (its time against the side: docs/benchmarks.md)"
                    .into(),
            ),
            (Ok(_), Some(_)) if kind == PolicyKind::Vin && route.is_some() => Entry::Skipped(
                "not run: the value iteration over the whole 512² map runs again at every \
                 waypoint (its time against the side: docs/benchmarks.md)"
                    .into(),
            ),
            (Ok(make), Some(dir)) => {
                let per_map = if unknown {
                    cfg.unknown_per_map
                } else if kind == PolicyKind::Vin {
                    cfg.vin_per_map
                } else {
                    cfg.per_map
                };
                let settings = Settings {
                    rule: CornerRule::NoCut,
                    budget: cfg.budget,
                    unknown,
                    route,
                    jobs: cfg.jobs,
                };
                match movingai(dir, None, per_map, &settings, &**make) {
                    Ok(s) => Entry::Ran(s),
                    Err(e) => Entry::Skipped(e.to_string()),
                }
            }
        };
        eprintln!(
            "{name}: MovingAI {} done",
            if unknown { "unknown" } else { "known" }
        );
    }
    Row {
        policy: kind,
        name,
        cells,
    }
}

impl Default for Entry {
    fn default() -> Self {
        Entry::Skipped(String::new())
    }
}

/// Runs every row (one thread per row).
pub fn run(cfg: &ResultsConfig) -> Vec<Row> {
    std::thread::scope(|s| {
        let handles: Vec<_> = ROWS
            .iter()
            .map(|&spec| s.spawn(move || run_row(spec, cfg)))
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("a results row panicked"))
            .collect()
    })
}

/// The table as Markdown.
pub fn markdown(rows: &[Row], cfg: &ResultsConfig, command: &str) -> String {
    let mut notes: Vec<String> = Vec::new();
    let mut cell = |e: &Entry| -> String {
        match e {
            Entry::Ran(s) if s.episodes == 0 => "–".into(),
            Entry::Ran(s) => {
                let ratio = if s.mean_path_ratio.is_nan() {
                    "–".into()
                } else {
                    format!("{:.3}", s.mean_path_ratio)
                };
                format!(
                    "{:.1} % · {ratio} <sub>({})</sub>",
                    100.0 * s.success_rate,
                    s.episodes
                )
            }
            Entry::Skipped(why) => {
                let k = match notes.iter().position(|n| n == why) {
                    Some(k) => k,
                    None => {
                        notes.push(why.clone());
                        notes.len() - 1
                    }
                };
                format!("– <sup>{}</sup>", k + 1)
            }
        }
    };
    let mut out = String::new();
    out.push_str("# Results\n\n");
    out.push_str(&format!(
        "Written by `{command}`. Each cell: success rate · mean path-length ratio to the \
         optimum over the successful episodes <sub>(episodes)</sub>. Step budget {}× the \
         optimal number of moves. Generated worlds: VIN-style, seed {} (not used in \
         training), {} per size, corner cutting (VIN's rule). MovingAI: the sample maps of \
         `data/movingai`, {} scenarios per map spread across the buckets, no corner \
         cutting. Unknown terrain: the robot starts knowing nothing (unknown = free), a laser \
         (±50° around the heading, 100 cells) reveals the map, every policy plans on what it \
         has seen; a move into an unseen obstacle is a bump (the step is spent, the cell \
         learned); there every policy runs {} scenarios per MovingAI map (the expert plans \
         again over the whole map at almost every step).{} Route + …: the policy drives to \
         waypoints every {} cells along a shortest route on the map the robot knows, re-laid \
         when an edit or a newly seen wall cuts it; the other rows are the paper's pure mode, \
         the policy driving for the goal itself.\n\n",
        cfg.budget,
        cfg.seed,
        cfg.count,
        cfg.per_map,
        cfg.unknown_per_map,
        vin_sets(cfg),
        goselo::route::DEFAULT_SPACING,
    ));
    for (t, title) in ["Known terrain", "Unknown terrain"].iter().enumerate() {
        out.push_str(&format!("## {title}\n\n"));
        out.push_str("| policy | 16² | 28² | 64² | MovingAI |\n|---|---|---|---|---|\n");
        for r in rows {
            let cells: Vec<String> = r.cells[t].iter().map(&mut cell).collect();
            out.push_str(&format!("| {} | {} |\n", r.name, cells.join(" | ")));
        }
        out.push('\n');
    }
    if !notes.is_empty() {
        out.push_str("Notes:\n\n");
        for (k, n) in notes.iter().enumerate() {
            out.push_str(&format!("{}. {n}\n", k + 1));
        }
        out.push('\n');
    }
    out
}

/// The MovingAI folder: `$GOSELO_MOVINGAI`, else the sample maps the project carries,
/// `data/movingai`, from the current folder or from the repository this crate is in.
pub fn default_maps() -> Option<PathBuf> {
    let rel = PathBuf::from("data/movingai");
    let here = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join(&rel);
    let env = std::env::var_os("GOSELO_MOVINGAI").map(PathBuf::from);
    env.into_iter().chain([rel, here]).find(|p| p.is_dir())
}
