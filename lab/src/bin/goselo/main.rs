//! The `goselo` command: training, evaluation, the results table and benchmarks.

#[cfg(target_arch = "wasm32")]
fn main() {}

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    cli::main()
}

#[cfg(not(target_arch = "wasm32"))]
mod args;
#[cfg(not(target_arch = "wasm32"))]
mod eval;

/// Running each command (the arguments: `args.rs`).
#[cfg(not(target_arch = "wasm32"))]
mod cli {
    use super::args::{Args, Command};
    use clap::Parser;

    pub(super) fn fail(msg: impl std::fmt::Display) -> ! {
        eprintln!("error: {msg}");
        std::process::exit(2)
    }

    /// `--jobs`: 0 is one per core.
    pub(super) fn threads(jobs: usize) -> usize {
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

    /// Writes trained weights to `out` and their card beside them (`out` with `.json`: the
    /// command as run, the training and network configurations, the file's size and the
    /// training's measured report), then says so with the training's `seconds`.
    fn save_trained(
        out: &std::path::Path,
        bytes: &[u8],
        cfg: &impl serde::Serialize,
        net_cfg: &impl serde::Serialize,
        report: &impl serde::Serialize,
        seconds: f64,
    ) {
        let card = serde_json::json!({
            "command": std::env::args().collect::<Vec<_>>().join(" "),
            "config": cfg,
            "network": net_cfg,
            "bytes": bytes.len(),
            "report": report,
        });
        if let Some(dir) = out.parent() {
            let _ = std::fs::create_dir_all(dir);
        }
        std::fs::write(out, bytes)
            .unwrap_or_else(|e| fail(format!("cannot write {}: {e}", out.display())));
        let card_path = out.with_extension("json");
        std::fs::write(
            &card_path,
            serde_json::to_string_pretty(&card).expect("serialisable"),
        )
        .unwrap_or_else(|e| fail(format!("cannot write {}: {e}", card_path.display())));
        println!(
            "wrote {} ({} bytes) and its card {} in {seconds:.0} s",
            out.display(),
            bytes.len(),
            card_path.display()
        );
    }

    /// Decisions one at a time (eval, results, bench): matrixmultiply's own threads, which
    /// split the hidden layer's product of a batch of two, cost more than they save there
    /// (docs/experiments/log.md, "Decision time"), so they are turned off unless `MATMUL_NUM_THREADS` says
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
            Command::Eval(_)
                | Command::Results { .. }
                | Command::Bench { .. }
                | Command::Horizon { .. }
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
                average,
                input,
                mix,
                channels,
                hidden,
                input_side,
                route_episodes,
                route_dagger_episodes,
                route_spacing,
                unknown_route_episodes,
                unknown_route_dagger_episodes,
                out,
            } => {
                let out = out.unwrap_or_else(|| goselo::model::weights_path(input));
                check_writable(&out);
                let cfg = goselo_lab::train::TrainConfig {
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
                    average,
                    route_episodes,
                    route_dagger_episodes,
                    route_spacing,
                    unknown_route_episodes,
                    unknown_route_dagger_episodes,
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
                if let Some(side) = input_side {
                    net_cfg.input = side;
                }
                let (net, report) = goselo_lab::train::train(&cfg, &net_cfg, false);
                save_trained(
                    &out,
                    &net.to_bytes(),
                    &cfg,
                    &net_cfg,
                    &report,
                    report.seconds,
                );
            }
            Command::TrainVin {
                seed,
                steps,
                learning_rate,
                validation_episodes,
                select_episodes,
                squeeze_weight,
                init,
                out,
            } => {
                check_writable(&out);
                let cfg = goselo_lab::vintrain::VinTrainConfig {
                    seed,
                    steps,
                    learning_rate,
                    validation_episodes,
                    select_episodes,
                    squeeze_weight,
                    init,
                    ..Default::default()
                };
                let net_cfg = goselo::vin::VinConfig::new();
                let (net, report) =
                    goselo_lab::vintrain::train(&cfg, &net_cfg, false).unwrap_or_else(|e| fail(e));
                save_trained(
                    &out,
                    &net.to_bytes(),
                    &cfg,
                    &net_cfg,
                    &report,
                    report.seconds,
                );
            }
            Command::Eval(args) => super::eval::run(args),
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
                let maps = maps.or_else(goselo_lab::results::default_maps);
                let cfg = goselo_lab::results::ResultsConfig {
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
                let rows = goselo_lab::results::run(&cfg);
                let decisions = goselo_lab::bench::decisions(&goselo_lab::results::TIME_SIDES, 200)
                    .unwrap_or_else(|e| fail(e));
                let command = std::env::args()
                    .skip(1)
                    .fold("goselo".to_string(), |a, b| a + " " + &b);
                let md = goselo_lab::results::markdown(&rows, &cfg, &command);
                if let Some(dir) = out.parent() {
                    let _ = std::fs::create_dir_all(dir);
                }
                let md = format!(
                    "{md}The run took {:.0} s on {} threads.\n",
                    t.elapsed().as_secs_f64(),
                    cfg.jobs
                );
                std::fs::write(&out, &md)
                    .unwrap_or_else(|e| fail(format!("cannot write {}: {e}", out.display())));
                // The plots beside the table, which links them by file name.
                let dir = out.parent().unwrap_or(std::path::Path::new(""));
                for (name, svg) in goselo_lab::results::svgs(&rows, &decisions) {
                    let path = dir.join(name);
                    std::fs::write(&path, svg)
                        .unwrap_or_else(|e| fail(format!("cannot write {}: {e}", path.display())));
                }
                print!("{md}");
                eprintln!(
                    "wrote {} and its plots in {:.0} s",
                    out.display(),
                    t.elapsed().as_secs_f64()
                );
            }
            Command::Horizon {
                spacings,
                per_map,
                maps,
                out,
                jobs,
            } => {
                check_writable(&out);
                let maps = maps
                    .or_else(goselo_lab::results::default_maps)
                    .unwrap_or_else(|| fail("no MovingAI maps: give --maps"));
                let t = std::time::Instant::now();
                let points = goselo_lab::horizon::run(&maps, per_map, &spacings, threads(jobs))
                    .unwrap_or_else(|e| fail(e));
                let command = std::env::args()
                    .skip(1)
                    .fold("goselo".to_string(), |a, b| a + " " + &b);
                let svg = out.with_extension("svg");
                let name = svg
                    .file_name()
                    .map_or("horizon.svg".into(), |n| n.to_string_lossy().into_owned());
                let md = goselo_lab::horizon::markdown(&points, per_map, &command, &name);
                if let Some(dir) = out.parent() {
                    let _ = std::fs::create_dir_all(dir);
                }
                for (path, text) in [
                    (&out, md.clone()),
                    (&svg, goselo_lab::horizon::svg(&points)),
                ] {
                    std::fs::write(path, text)
                        .unwrap_or_else(|e| fail(format!("cannot write {}: {e}", path.display())));
                }
                print!("{md}");
                eprintln!(
                    "wrote {} and {} in {:.0} s",
                    out.display(),
                    svg.display(),
                    t.elapsed().as_secs_f64()
                );
            }
            Command::Compare { first, second } => {
                let read = |p: &std::path::Path| {
                    std::fs::read(p)
                        .unwrap_or_else(|e| fail(format!("cannot read {}: {e}", p.display())))
                };
                let config = match goselo::card::network_of_card(&first.with_extension("json")) {
                    Some(c) => c.unwrap_or_else(|e| fail(e)),
                    None => goselo::model::shipped_config(),
                };
                let d = goselo::model::compare_weights(&config, &read(&first), &read(&second))
                    .unwrap_or_else(|e| fail(e));
                println!(
                    "{} values, {} differ ({} and {})",
                    d.values,
                    d.differ,
                    first.display(),
                    second.display()
                );
                if d.differ > 0 {
                    std::process::exit(1);
                }
            }
            Command::Pack { input, out } => {
                let record = std::fs::read(&input)
                    .unwrap_or_else(|e| fail(format!("cannot read {}: {e}", input.display())));
                let fresh =
                    goselo::model::shipped_config().init::<goselo::model::Cpu>(&Default::default());
                let packed =
                    goselo::weights::pack::pack(&fresh, &record).unwrap_or_else(|e| fail(e));
                std::fs::write(&out, &packed)
                    .unwrap_or_else(|e| fail(format!("cannot write {}: {e}", out.display())));
                println!(
                    "{}: {} bytes, packed {} bytes",
                    out.display(),
                    record.len(),
                    packed.len()
                );
            }
            Command::Bench {
                sizes,
                encoding_size,
                reps,
                with_crate,
                json,
                decisions,
                routes,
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
                if routes {
                    if !json {
                        println!("native, corner cutting, median of {reps}: one route from the robot to the goal, and again after one cell of it is blocked");
                        println!(
                            "{:>6} {:>8} {:>32} {:>10} {:>10} {:>11} {:>7}",
                            "map", "kind", "planner", "first ms", "(build)", "reroute ms", "length"
                        );
                    }
                    let mut clock = goselo::eval::system_clock();
                    for &n in &sizes {
                        for r in goselo_lab::route_bench::run(&[n], reps, &mut clock) {
                            if json {
                                println!("{}", serde_json::to_string(&r).expect("serialisable"));
                            } else {
                                let build = r.build_ms.map_or("".into(), |b| format!("({b:.2})"));
                                println!(
                                    "{:>5}² {:>8} {:>32} {:>10.3} {:>10} {:>11.3} {:>7.3}",
                                    r.side,
                                    r.map,
                                    r.planner,
                                    r.first_ms,
                                    build,
                                    r.reroute_ms,
                                    r.length_ratio
                                );
                            }
                        }
                    }
                    return;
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
                        let rows = goselo_lab::evalcli::on_own_pool(|| {
                            goselo_lab::bench::decisions(&[n], reps)
                        })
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
                let rows = goselo_lab::bench::run(&sizes, encoding_size, reps, with_crate);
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
