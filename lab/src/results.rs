//! The results table (`goselo results`, written to docs/results.md): every policy on the same
//! scenarios — generated VIN-style worlds of 16², 28², 64² (corner cutting, VIN's rule) and
//! the MovingAI sample maps (no corner cutting) — in known and in unknown terrain.

use crate::bench::DecisionRow;
use crate::evalcli::{
    generated_outcomes, movingai_outcomes, policy_maker_with, CnnOptions, Settings,
};
use crate::plots::{line_chart, Series, YAxis};
use crate::summary::{by_detour, by_length, summarise, Band, Summary};
use goselo::eval::Outcome;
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
            // The 95 % Wilson intervals of 1 000 episodes at 98 % and 99 % are 1.8 and 1.3
            // points wide (200 episodes: 4.2 and 3.3).
            count: 1000,
            per_map: 50,
            // VIN runs the same sets as the others since its recurrence became a plain loop
            // (docs/experiments/log.md: 2 and 50 before).
            vin_per_map: 50,
            unknown_per_map: 20,
            vin_unknown_count: 1000,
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
pub const ROWS: [RowSpec; 11] = [
    routed(PolicyKind::Cnn, "Route + GOSELO"),
    RowSpec {
        options: CnnOptions::PAPER,
        ..routed(
            PolicyKind::Cnn,
            "Route + GOSELO, paper's rollout (no mirror averaging, no loop escape)",
        )
    },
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

/// One policy's figures: `[known, unknown]` x `[16², 28², 64², MovingAI]`, and every
/// known-terrain episode of the row by optimal length and by detour.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    pub policy: PolicyKind,
    pub name: &'static str,
    pub cells: [[Entry; 4]; 2],
    pub by_length: Vec<Band>,
    pub by_detour: Vec<Band>,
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
    let mut known: Vec<Outcome> = Vec::new();
    // A cell's figures, its outcomes kept for the bands when in known terrain.
    let mut cell = |r: Result<Vec<Outcome>, crate::evalcli::EvalError>, unknown: bool| match r {
        Ok(mut o) => {
            let s = summarise(&o);
            if !unknown {
                known.append(&mut o);
            }
            Entry::Ran(s)
        }
        Err(e) => Entry::Skipped(e.to_string()),
    };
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
                    cell(
                        generated_outcomes(n, count, cfg.seed, &settings, &**make),
                        unknown,
                    )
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
                cell(
                    movingai_outcomes(dir, None, per_map, &settings, &**make),
                    unknown,
                )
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
        by_length: by_length(&known),
        by_detour: by_detour(&known),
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

/// The rows each plot of success by band draws: the paper's comparison in the pure mode, and
/// the route with the network and with the greedy step (the route's other rows lack a set or
/// reach everything).
const BAND_ROWS: [&str; 8] = [
    "Route + GOSELO",
    "Route + greedy",
    "GOSELO",
    "GOSELO, paper's rollout (no mirror averaging, no loop escape)",
    "VIN",
    "Reactive CNN",
    "GOSELO without visits",
    "Expert (Dijkstra)",
];

/// A band's point is drawn when it holds at least this many episodes.
pub const MIN_BAND_EPISODES: usize = 10;

/// A shorter name for a legend.
fn legend(name: &str) -> String {
    name.replace(" (no mirror averaging, no loop escape)", "")
        .replace(" (Dijkstra)", "")
}

/// Success by band for [`BAND_ROWS`]: `bands` picks a row's bands, whose lower edges are
/// `first` and then `edges`.
fn band_chart(
    rows: &[Row],
    first: f64,
    edges: &[f64],
    bands: impl Fn(&Row) -> &Vec<Band>,
    x_title: &str,
) -> String {
    let lows: Vec<f64> = std::iter::once(first)
        .chain(edges.iter().copied())
        .collect();
    let labels: Vec<String> = lows
        .iter()
        .enumerate()
        .map(|(i, lo)| match edges.get(i) {
            Some(hi) => format!("{lo}–{hi}"),
            None => format!("{lo}+"),
        })
        .collect();
    let series: Vec<Series> = BAND_ROWS
        .iter()
        .filter_map(|name| rows.iter().find(|r| r.name == *name))
        .map(|r| Series {
            name: legend(r.name),
            values: lows
                .iter()
                .map(|lo| {
                    bands(r)
                        .iter()
                        .find(|b| b.min == *lo && b.summary.episodes >= MIN_BAND_EPISODES)
                        .map(|b| b.summary.success_rate)
                })
                .collect(),
        })
        .collect();
    line_chart(&labels, x_title, "success", YAxis::Percent, &series)
}

/// The sides [`svgs`]' plot of decision time takes ([`crate::bench::decisions`]).
pub const TIME_SIDES: [u32; 6] = [16, 32, 64, 128, 256, 512];

/// One decision's median time against the map's side, GOSELO's against VIN's and the
/// expert's right after an edit (when they must plan again over the whole map).
fn time_chart(decisions: &[DecisionRow]) -> String {
    let series = |name: &str, f: fn(&DecisionRow) -> f64| Series {
        name: name.into(),
        values: decisions
            .iter()
            .map(|d| Some(f(d)).filter(|v| *v > 0.0))
            .collect(),
    };
    let series = [
        series("GOSELO", |d| d.goselo_ms),
        series("GOSELO, unknown terrain", |d| d.goselo_unknown_ms),
        series("VIN, after an edit", |d| d.vin_ms),
        series("Expert, after an edit", |d| d.expert_ms),
    ];
    let all: Vec<f64> = series
        .iter()
        .flat_map(|s| s.values.iter().flatten().copied())
        .collect();
    let lo = all.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = all.iter().copied().fold(0.0, f64::max);
    let (min, max) = if all.is_empty() {
        (0.01, 1.0)
    } else {
        let (a, b) = (lo.log10().floor(), hi.log10().ceil());
        (10f64.powf(a), 10f64.powf(b.max(a + 1.0)))
    };
    let labels: Vec<String> = decisions.iter().map(|d| format!("{}²", d.size)).collect();
    line_chart(
        &labels,
        "map side (VIN-style worlds)",
        "median ms per decision",
        YAxis::LogMs { min, max },
        &series,
    )
}

/// The plots `goselo results` writes beside the table, as (file name, SVG): success by
/// detour band and by optimal length (every known-terrain episode of a row), and one
/// decision's time against the map's side (`decisions`, from [`crate::bench::decisions`]).
pub fn svgs(rows: &[Row], decisions: &[DecisionRow]) -> Vec<(&'static str, String)> {
    use crate::summary::{DETOUR_BAND_EDGES, LENGTH_BAND_EDGES};
    let detour = band_chart(
        rows,
        1.0,
        &DETOUR_BAND_EDGES,
        |r| &r.by_detour,
        "detour: optimal length over straight-line distance",
    );
    let length = band_chart(
        rows,
        0.0,
        &LENGTH_BAND_EDGES,
        |r| &r.by_length,
        "optimal path length, cells",
    );
    let time = time_chart(decisions);
    vec![
        ("results-detour.svg", detour),
        ("results-length.svg", length),
        ("results-time.svg", time),
    ]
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
                let (lo, hi) = s.wilson().unwrap_or((f64::NAN, f64::NAN));
                format!(
                    "{:.1} % <sub>{:.1}–{:.1}</sub> · {ratio} <sub>({})</sub>",
                    100.0 * s.success_rate,
                    100.0 * lo,
                    100.0 * hi,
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
        "Written by `{command}`. Each cell: success rate <sub>its 95 % Wilson interval</sub> · \
         mean path-length ratio to the optimum over the successful episodes \
         <sub>(episodes)</sub>; two policies differ beyond chance where their intervals do \
         not overlap. Step budget {}× the \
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
    out.push_str(&format!(
        "## Plots\n\nSuccess by detour band and by optimal length, every known-terrain episode \
         of a row pooled (the generated worlds and MovingAI); a band's point where it holds at \
         least {MIN_BAND_EPISODES} episodes. Decision time: one decision's median on a VIN-style \
         world of each side, VIN's and the expert's right after an edit (they plan again over \
         the whole map), measured after the table by the same command (`goselo bench \
         --decisions`).\n\n\
         ![success by detour](results-detour.svg)\n\n\
         ![success by optimal length](results-length.svg)\n\n\
         ![decision time against the map](results-time.svg)\n\n"
    ));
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
