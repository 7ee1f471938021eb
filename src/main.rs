//! The `goselo` command: benchmarks (and, as they land, training and evaluation).

#[cfg(target_arch = "wasm32")]
fn main() {}

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    cli::main()
}

#[cfg(not(target_arch = "wasm32"))]
mod cli {
    use clap::{Parser, Subcommand};

    #[derive(Parser)]
    #[command(
        name = "goselo",
        version,
        about = "GOSELO robot navigation: benchmarks, training, evaluation"
    )]
    struct Args {
        #[command(subcommand)]
        command: Command,
    }

    /// A count that must be at least 1 (no episodes, epochs or steps would make figures of
    /// nothing, or weights trained on nothing written over the shipped ones).
    fn at_least_one() -> clap::builder::RangedU64ValueParser<usize> {
        clap::builder::RangedU64ValueParser::new().range(1..)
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
    enum Command {
        /// Train the GOSELO CNN from nothing and write the weights and their card.
        Train {
            #[arg(long, default_value_t = goselo::train::TrainConfig::default().seed)]
            seed: u64,
            #[arg(long, default_value_t = goselo::train::TrainConfig::default().expert_episodes, value_parser = clap::value_parser!(u64).range(1..))]
            expert_episodes: u64,
            /// DAgger rounds after the expert round.
            #[arg(long, default_value_t = goselo::train::TrainConfig::default().dagger_rounds)]
            dagger_rounds: u32,
            #[arg(long, default_value_t = goselo::train::TrainConfig::default().dagger_episodes, value_parser = clap::value_parser!(u64).range(1..))]
            dagger_episodes: u64,
            #[arg(long, default_value_t = goselo::train::TrainConfig::default().epochs_per_round, value_parser = clap::value_parser!(u32).range(1..))]
            epochs: u32,
            #[arg(long, default_value_t = goselo::train::TrainConfig::default().validation_episodes, value_parser = at_least_one())]
            validation_episodes: usize,
            /// Let the last round's learning rate fall linearly towards zero.
            #[arg(long, default_value_t = goselo::train::TrainConfig::default().anneal)]
            anneal: bool,
            /// DAgger rounds roll out the policy as eval and the page drive it (mirror
            /// averaging and loop escape), not the paper's rollout (tried, not shipped).
            #[arg(long, default_value_t = goselo::train::TrainConfig::default().full_rollout)]
            full_rollout: bool,
            /// The network's input: goselo, a baseline's (novisits, reactive), goselo-local
            /// (GOSELO plus a local view), goselo-sqrt (the obstacle means' square roots) or
            /// goselo-near (the crops of a goal at most 64 cells away on the way to the real
            /// one); the last three tried, not shipped.
            #[arg(long, default_value = "goselo")]
            input: goselo::encoder::InputKind,
            /// The training maps: small (the shipped weights' and the baselines': standard with
            /// VIN-style worlds of 12²–28² four times as often), standard (the weights' before
            /// it), large (standard plus caves and MovingAI-sized maps), offices (small plus
            /// office grids of small rooms with one-cell doors; tried) or detours (small's maps,
            /// every other task the one of 8 with the longest way round against the straight
            /// line; tried).
            #[arg(long, default_value_t = goselo::train::TrainConfig::default().mix)]
            mix: goselo::dataset::MixKind,
            /// Channels of the three convolutions (default: the shipped network's).
            #[arg(long, value_delimiter = ',', value_parser = at_least_one())]
            channels: Option<Vec<usize>>,
            /// Width of the hidden layer (default: the shipped network's).
            #[arg(long, value_parser = at_least_one())]
            hidden: Option<usize>,
            /// Where to write the weights (the card goes beside them, `.json`); default
            /// `weights/<input>.bin`.
            #[arg(long)]
            out: Option<std::path::PathBuf>,
        },
        /// Train the VIN baseline from nothing and write `weights/vin.bin` and its card.
        TrainVin {
            #[arg(long, default_value_t = 1)]
            seed: u64,
            #[arg(long, default_value_t = 5000, value_parser = at_least_one())]
            steps: usize,
            #[arg(long, default_value_t = 3e-3)]
            learning_rate: f64,
            #[arg(long, default_value_t = 100, value_parser = at_least_one())]
            validation_episodes: usize,
            #[arg(long, default_value = "weights/vin.bin")]
            out: std::path::PathBuf,
        },
        /// Run a policy on MovingAI scenarios or generated worlds and print the figures.
        Eval {
            #[arg(long, default_value = "cnn")]
            policy: goselo::PolicyKind,
            /// A MovingAI `.map` file or a folder of them.
            #[arg(long)]
            maps: Option<std::path::PathBuf>,
            /// A `.scen` file whose lines name maps in the `--maps` folder (default: every
            /// `<map>.scen` beside the maps).
            #[arg(long)]
            scen: Option<std::path::PathBuf>,
            /// Scenarios per map, spread evenly across the buckets (0 = all).
            #[arg(long, default_value_t = 200)]
            per_map: usize,
            /// Generated VIN-style worlds of this side instead of MovingAI files (8 or more: a
            /// world needs room for its tasks).
            #[arg(long, conflicts_with_all = ["maps", "scen"],
                  value_parser = clap::value_parser!(u32).range(8..=goselo::grid::MAX_SIDE as i64))]
            size: Option<u32>,
            #[arg(long, default_value_t = 100, value_parser = at_least_one())]
            count: usize,
            #[arg(long, default_value_t = 1000)]
            seed: u64,
            #[arg(long, default_value = "nocut")]
            corner: goselo::CornerRule,
            /// Step budget, in multiples of the optimal number of moves (0.1 to 100).
            #[arg(long, default_value_t = 2.0, value_parser = budget_times, allow_negative_numbers = true)]
            budget: f64,
            /// Unknown terrain: the robot starts knowing nothing and sees with its laser
            /// (±50°, 100 cells); every policy plans on what it has seen.
            #[arg(long)]
            unknown: bool,
            /// Weights to load instead of the shipped ones (the network's shape is read from
            /// the card beside them, `FILE.json`, when there is one).
            #[arg(long)]
            weights: Option<std::path::PathBuf>,
            /// The input the CNN weights were trained on (default: the policy's own).
            #[arg(long)]
            input: Option<goselo::encoder::InputKind>,
            /// The CNN without mirror averaging (one forward pass per decision, as in the paper).
            #[arg(long)]
            no_mirror: bool,
            /// The CNN without loop escape (the paper's rollout).
            #[arg(long)]
            no_escape: bool,
            /// Also give the figures by optimal path length (bands 0–32, 32–64, … 1024+ cells;
            /// JSON key `by_length`).
            #[arg(long)]
            by_length: bool,
            /// Also give the figures by detour, the optimal length over the straight-line
            /// distance (bands 1–1.05, 1.05–1.25, 1.25–1.5, 1.5–2, 2–4, 4+; JSON key `by_detour`).
            #[arg(long)]
            by_detour: bool,
            /// Episodes run at once, one thread each (0 = one per core). The outcomes are the
            /// same for any value; the decision times are not when the threads share cores.
            #[arg(long, default_value_t = 1)]
            jobs: usize,
            #[arg(long)]
            json: bool,
        },
        /// Every policy (GOSELO, VIN, reactive CNN, GOSELO without visits, expert) on the same
        /// scenarios, known and unknown terrain; writes a Markdown table.
        Results {
            #[arg(long, default_value_t = goselo::results::ResultsConfig::default().count, value_parser = at_least_one())]
            count: usize,
            #[arg(long, default_value_t = goselo::results::ResultsConfig::default().per_map)]
            per_map: usize,
            #[arg(long, default_value_t = goselo::results::ResultsConfig::default().vin_per_map)]
            vin_per_map: usize,
            #[arg(long, default_value_t = goselo::results::ResultsConfig::default().unknown_per_map)]
            unknown_per_map: usize,
            #[arg(long, default_value_t = goselo::results::ResultsConfig::default().vin_unknown_count, value_parser = at_least_one())]
            vin_unknown_count: usize,
            /// Seed of the generated worlds (not used in training or tuning).
            #[arg(long, default_value_t = goselo::results::ResultsConfig::default().seed)]
            seed: u64,
            /// MovingAI maps folder (default ../shared/data/movingai).
            #[arg(long)]
            maps: Option<std::path::PathBuf>,
            #[arg(long, default_value = "docs/results.md")]
            out: std::path::PathBuf,
            /// Episodes run at once, as for `eval` (the table's decision times share the cores).
            #[arg(long, default_value_t = 1)]
            jobs: usize,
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
            #[arg(long)]
            decisions: bool,
        },
    }

    fn fail(msg: impl std::fmt::Display) -> ! {
        eprintln!("error: {msg}");
        std::process::exit(2)
    }

    /// `--jobs`: 0 is one per core.
    fn threads(jobs: usize) -> usize {
        match jobs {
            0 => std::thread::available_parallelism().map_or(1, |n| n.get()),
            n => n,
        }
    }

    /// Refuses an output path that cannot be written before the work that fills it (a
    /// training runs for most of an hour): its folder is made if missing, and a file is
    /// created there and removed. (Before, `train --out README.md/x.bin` trained, then failed.)
    fn check_writable(out: &std::path::Path) {
        let cannot = |why: String| -> ! { fail(format!("cannot write {}: {why}", out.display())) };
        let dir = match out.parent() {
            Some(d) if !d.as_os_str().is_empty() => d,
            _ => std::path::Path::new("."),
        };
        if dir.exists() && !dir.is_dir() {
            cannot(format!("{} is not a folder", dir.display()));
        }
        std::fs::create_dir_all(dir).unwrap_or_else(|e| cannot(e.to_string()));
        if out.is_dir() {
            cannot("it is a folder".into());
        }
        let probe = dir.join(format!(".goselo-probe-{}", std::process::id()));
        std::fs::File::create(&probe).unwrap_or_else(|e| cannot(e.to_string()));
        let _ = std::fs::remove_file(&probe);
    }

    fn write_weights(out: &std::path::Path, bytes: &[u8], card: &serde_json::Value) {
        if let Some(dir) = out.parent() {
            let _ = std::fs::create_dir_all(dir);
        }
        std::fs::write(out, bytes)
            .unwrap_or_else(|e| fail(format!("cannot write {}: {e}", out.display())));
        let card_path = out.with_extension("json");
        std::fs::write(
            &card_path,
            serde_json::to_string_pretty(card).expect("serialisable"),
        )
        .unwrap_or_else(|e| fail(format!("cannot write {}: {e}", card_path.display())));
    }

    /// Decisions one at a time (eval, results, bench): matrixmultiply's own threads, which
    /// split the hidden layer's product of a batch of two, cost more than they save there
    /// (README, "Decision time"), so they are turned off unless `MATMUL_NUM_THREADS` says
    /// otherwise. Training, whose batches they do speed up, keeps them. Call before any
    /// tensor work: matrixmultiply reads the variable once.
    fn one_matmul_thread() {
        if std::env::var_os("MATMUL_NUM_THREADS").is_none() {
            std::env::set_var("MATMUL_NUM_THREADS", "1");
        }
    }

    pub fn main() {
        let args = Args::parse();
        if matches!(
            args.command,
            Command::Eval { .. } | Command::Results { .. } | Command::Bench { .. }
        ) {
            one_matmul_thread();
        }
        match args.command {
            Command::Train {
                seed,
                expert_episodes,
                dagger_rounds,
                dagger_episodes,
                epochs,
                validation_episodes,
                anneal,
                full_rollout,
                input,
                mix,
                channels,
                hidden,
                out,
            } => {
                let out = out.unwrap_or_else(|| goselo::model::weights_path(input));
                check_writable(&out);
                let cfg = goselo::train::TrainConfig {
                    seed,
                    input,
                    mix,
                    expert_episodes,
                    dagger_rounds,
                    dagger_episodes,
                    epochs_per_round: epochs,
                    validation_episodes,
                    anneal,
                    full_rollout,
                    ..Default::default()
                };
                let mut net_cfg = goselo::model::config_for(input);
                if let Some(c) = channels {
                    net_cfg.channels = c.try_into().unwrap_or_else(|c: Vec<usize>| {
                        fail(format!("--channels takes three numbers, not {}", c.len()))
                    });
                }
                if let Some(h) = hidden {
                    net_cfg.hidden = h;
                }
                let (net, report) = goselo::train::train(&cfg, &net_cfg, false);
                let bytes = net.to_bytes();
                let card = serde_json::json!({
                    "command": std::env::args().collect::<Vec<_>>().join(" "),
                    "config": cfg,
                    "network": net_cfg,
                    "bytes": bytes.len(),
                    "report": report,
                });
                write_weights(&out, &bytes, &card);
                println!(
                    "wrote {} ({} bytes) and its card in {:.0} s",
                    out.display(),
                    bytes.len(),
                    report.seconds
                );
            }
            Command::TrainVin {
                seed,
                steps,
                learning_rate,
                validation_episodes,
                out,
            } => {
                check_writable(&out);
                let cfg = goselo::vintrain::VinTrainConfig {
                    seed,
                    steps,
                    learning_rate,
                    validation_episodes,
                    ..Default::default()
                };
                let net_cfg = goselo::vin::VinConfig::new();
                let (net, report) = goselo::vintrain::train(&cfg, &net_cfg, false);
                let bytes = net.to_bytes();
                let card = serde_json::json!({
                    "command": std::env::args().collect::<Vec<_>>().join(" "),
                    "config": cfg,
                    "network": net_cfg,
                    "bytes": bytes.len(),
                    "report": report,
                });
                write_weights(&out, &bytes, &card);
                println!(
                    "wrote {} ({} bytes) in {:.0} s",
                    out.display(),
                    bytes.len(),
                    report.seconds
                );
            }
            Command::Eval {
                policy,
                maps,
                scen,
                per_map,
                size,
                count,
                seed,
                corner,
                budget,
                unknown,
                weights,
                input,
                no_mirror,
                no_escape,
                by_length,
                by_detour,
                jobs,
                json,
            } => {
                let options = goselo::evalcli::CnnOptions {
                    mirror: !no_mirror,
                    escape: !no_escape,
                };
                // The card beside CNN weights: their shape and the input they were trained on
                // (VIN's card is of another network, its shape fixed).
                let cnn = matches!(
                    policy,
                    goselo::PolicyKind::Cnn
                        | goselo::PolicyKind::NoVisits
                        | goselo::PolicyKind::Reactive
                );
                let card = weights
                    .as_ref()
                    .filter(|_| cnn)
                    .and_then(|p| goselo::card::trained_on(&p.with_extension("json")))
                    .transpose()
                    .unwrap_or_else(|e| fail(e));
                let input = match (&weights, &card) {
                    (Some(p), Some((_, trained))) => goselo::evalcli::cnn_input(
                        policy,
                        input,
                        Some(*trained),
                        &p.display().to_string(),
                    )
                    .unwrap_or_else(|e| fail(e)),
                    _ => input,
                };
                let network = card.map(|(net, _)| net);
                let weights = weights.map(|p| {
                    std::fs::read(&p)
                        .unwrap_or_else(|e| fail(format!("cannot read {}: {e}", p.display())))
                });
                let make = goselo::evalcli::policy_maker_with(
                    policy,
                    weights.as_deref(),
                    input,
                    options,
                    network,
                )
                .unwrap_or_else(|e| fail(e));
                let settings = goselo::evalcli::Settings {
                    rule: corner,
                    budget,
                    unknown,
                    jobs: threads(jobs),
                };
                let outcomes = if let Some(n) = size {
                    goselo::evalcli::generated_outcomes(n, count, seed, &settings, &*make)
                        .unwrap_or_else(|e| fail(e))
                } else {
                    let maps = maps
                        .unwrap_or_else(|| fail("give --maps (a .map file or folder) or --size"));
                    goselo::evalcli::movingai_outcomes(
                        &maps,
                        scen.as_deref(),
                        per_map,
                        &settings,
                        &*make,
                    )
                    .unwrap_or_else(|e| fail(e))
                };
                let summary = goselo::eval::summarise(&outcomes);
                // (JSON key, table column, bands)
                let mut groups = Vec::new();
                if by_length {
                    groups.push(("by_length", "optimal", goselo::eval::by_length(&outcomes)));
                }
                if by_detour {
                    groups.push(("by_detour", "detour", goselo::eval::by_detour(&outcomes)));
                }
                if json {
                    let mut v = serde_json::to_value(&summary).expect("serialisable");
                    for (key, _, bands) in &groups {
                        v[*key] = serde_json::to_value(bands).expect("serialisable");
                    }
                    println!("{v}");
                } else {
                    let row = |first: &str, s: &goselo::eval::Summary| {
                        println!(
                            "{first}{:>9} {:>12.1}% {:>16.3} {:>22.3}",
                            s.episodes,
                            100.0 * s.success_rate,
                            s.mean_path_ratio,
                            s.median_ms_per_decision
                        )
                    };
                    let header = |first: &str| {
                        println!(
                            "{first}{:>9} {:>13} {:>16} {:>22}",
                            "episodes", "success rate", "mean path ratio", "median ms / decision"
                        )
                    };
                    if groups.is_empty() {
                        header("");
                        row("", &summary);
                    }
                    // One table per breakdown, its bands in the first column, then the whole.
                    for (i, (_, column, bands)) in groups.iter().enumerate() {
                        if i > 0 {
                            println!();
                        }
                        header(&format!("{column:>13} "));
                        for b in bands {
                            let label = match b.max {
                                Some(m) => format!("{}–{}", b.min, m),
                                None => format!("{}+", b.min),
                            };
                            row(&format!("{label:>13} "), &b.summary);
                        }
                        row(&format!("{:>13} ", "all"), &summary);
                    }
                }
            }
            Command::Results {
                count,
                per_map,
                vin_per_map,
                unknown_per_map,
                vin_unknown_count,
                seed,
                maps,
                out,
                jobs,
            } => {
                check_writable(&out);
                if let Some(m) = maps.as_ref().filter(|m| !m.is_dir()) {
                    fail(format!(
                        "--maps {} is not a folder of MovingAI maps",
                        m.display()
                    ));
                }
                let maps = maps.or_else(goselo::results::default_maps);
                let cfg = goselo::results::ResultsConfig {
                    count,
                    per_map,
                    vin_per_map,
                    unknown_per_map,
                    vin_unknown_count,
                    seed,
                    maps,
                    jobs: threads(jobs),
                    ..Default::default()
                };
                let t = std::time::Instant::now();
                let rows = goselo::results::run(&cfg);
                let command = std::env::args()
                    .skip(1)
                    .fold("goselo".to_string(), |a, b| a + " " + &b);
                let md = goselo::results::markdown(&rows, &cfg, &command);
                if let Some(dir) = out.parent() {
                    let _ = std::fs::create_dir_all(dir);
                }
                std::fs::write(&out, &md)
                    .unwrap_or_else(|e| fail(format!("cannot write {}: {e}", out.display())));
                print!("{md}");
                eprintln!(
                    "wrote {} in {:.0} s",
                    out.display(),
                    t.elapsed().as_secs_f64()
                );
            }
            Command::Bench {
                sizes,
                encoding_size,
                reps,
                with_crate,
                json,
                decisions,
            } => {
                for &n in &sizes {
                    if let Err(e) = goselo::grid::Grid::check_size(n, n) {
                        fail(e);
                    }
                }
                if !(4..=goselo::encoder::MAX_SIZE).contains(&encoding_size) {
                    eprintln!(
                        "error: --encoding-size must be between 4 and {}",
                        goselo::encoder::MAX_SIZE
                    );
                    std::process::exit(2);
                }
                if decisions {
                    if !json {
                        println!(
                            "native: one decision, median ms (VIN and expert: right after a map edit)"
                        );
                        println!(
                            "{:>6} {:>10} {:>10} {:>10} {:>6} {:>10}",
                            "map", "GOSELO", "unknown", "VIN", "K", "expert"
                        );
                    }
                    // One size at a time, printed as it completes (VIN takes minutes at 1024²).
                    for &n in &sizes {
                        let rows =
                            goselo::evalcli::on_own_pool(|| goselo::bench::decisions(&[n], reps))
                                .unwrap_or_else(|e| fail(e));
                        for r in rows {
                            if json {
                                println!("{}", serde_json::to_string(&r).expect("serialisable"));
                            } else {
                                println!(
                                    "{:>5}² {:>10.3} {:>10.3} {:>10.1} {:>6} {:>10.2}",
                                    r.size,
                                    r.goselo_ms,
                                    r.goselo_unknown_ms,
                                    r.vin_ms,
                                    r.vin_iterations,
                                    r.expert_ms
                                );
                            }
                        }
                    }
                    return;
                }
                let rows = goselo::bench::run(&sizes, encoding_size, reps, with_crate);
                if json {
                    println!(
                        "{}",
                        serde_json::to_string_pretty(&rows).expect("serialisable")
                    );
                    return;
                }
                println!("native, encoding side {encoding_size}, median of {reps} (replans: fewer on big maps)");
                println!(
                    "{:>6} {:>12} {:>16} {:>14} {:>22}",
                    "map", "encode µs", "visit update µs", "replan µs", "pathfinding crate µs"
                );
                for r in rows {
                    let c = r
                        .replan_pathfinding_us
                        .map_or("-".into(), |v| format!("{v:.0}"));
                    println!(
                        "{:>5}² {:>12.1} {:>16.2} {:>14.0} {:>22}",
                        r.size, r.encode_us, r.visit_update_us, r.replan_us, c
                    );
                }
            }
        }
    }
}
