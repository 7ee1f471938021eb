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
    #[command(name = "goselo", version, about = "GOSELO robot navigation: benchmarks, training, evaluation")]
    struct Args {
        #[command(subcommand)]
        command: Command,
    }

    #[derive(Subcommand)]
    enum Command {
        /// Median time of one encoding and one expert replan on generated maps.
        Bench {
            /// Map sides.
            #[arg(long, value_delimiter = ',', default_value = "32,128,512,1024")]
            sizes: Vec<u32>,
            /// Encoding side.
            #[arg(long, default_value_t = goselo::encoder::DEFAULT_SIZE)]
            encoding_size: usize,
            /// Encodings timed per map.
            #[arg(long, default_value_t = 200)]
            reps: usize,
            /// Also time `pathfinding::dijkstra_all` for the replan.
            #[arg(long)]
            with_crate: bool,
            /// Print JSON instead of a table.
            #[arg(long)]
            json: bool,
        },
    }

    pub fn main() {
        let args = Args::parse();
        match args.command {
            Command::Bench {
                sizes,
                encoding_size,
                reps,
                with_crate,
                json,
            } => {
                if let Err(e) = goselo::grid::Grid::new(*sizes.iter().max().unwrap_or(&1), 1) {
                    eprintln!("error: {e}");
                    std::process::exit(2);
                }
                if !(4..=goselo::encoder::MAX_SIZE).contains(&encoding_size) {
                    eprintln!("error: --encoding-size must be between 4 and {}", goselo::encoder::MAX_SIZE);
                    std::process::exit(2);
                }
                let rows = goselo::bench::run(&sizes, encoding_size, reps, with_crate);
                if json {
                    println!("{}", serde_json::to_string_pretty(&rows).expect("serialisable"));
                    return;
                }
                println!("native, encoding side {encoding_size}, median of {reps} (replans: fewer on big maps)");
                println!("{:>6} {:>12} {:>16} {:>14} {:>22}", "map", "encode µs", "visit update µs", "replan µs", "pathfinding crate µs");
                for r in rows {
                    let c = r.replan_pathfinding_us.map_or("-".into(), |v| format!("{v:.0}"));
                    println!("{:>5}² {:>12.1} {:>16.2} {:>14.0} {:>22}", r.size, r.encode_us, r.visit_update_us, r.replan_us, c);
                }
            }
        }
    }
}
