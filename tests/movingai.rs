//! The expert against the MovingAI benchmark: every scenario of the sample maps.
#![cfg(not(target_arch = "wasm32"))]

use goselo::formats::{parse_movingai_map, parse_movingai_scen};
use goselo::planner::{astar, CostField};
use goselo::CornerRule;
use std::path::PathBuf;

fn data_dir() -> PathBuf {
    std::env::var_os("GOSELO_MOVINGAI")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/movingai"))
}

/// The `.scen` files print lengths with six significant digits, cut rather than rounded
/// (`401.76450...` is written `401.764`): allow 1e-4 or one unit of the last printed digit,
/// whichever is larger.
fn tolerance(printed: &str) -> f64 {
    let decimals = printed.split('.').nth(1).map_or(0, |d| d.len()) as i32;
    10f64.powi(-decimals).max(1e-4)
}

#[test]
fn expert_matches_every_optimal_length_without_corner_cutting() {
    let dir = data_dir();
    let mut scen_files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "scen"))
        .collect();
    scen_files.sort();
    assert_eq!(scen_files.len(), 7, "the 7 sample maps");
    let mut total = 0;
    let mut worst: f64 = 0.0;
    for scen_path in &scen_files {
        let text = std::fs::read_to_string(scen_path).unwrap();
        let printed: Vec<String> = text
            .lines()
            .skip(1)
            .filter(|l| !l.trim().is_empty())
            .map(|l| l.split('\t').nth(8).unwrap().trim().to_string())
            .collect();
        let scens = parse_movingai_scen(&text).unwrap();
        let map = dir.join(scens[0].map_file_name());
        let grid = parse_movingai_map(&std::fs::read_to_string(&map).unwrap()).unwrap();
        let work: Vec<_> = scens.iter().zip(&printed).collect();
        // Two threads: the machine has two cores.
        let chunks: Vec<_> = work.chunks(work.len().div_ceil(2)).collect();
        let results: Vec<(usize, f64)> = std::thread::scope(|s| {
            let handles: Vec<_> = chunks
                .iter()
                .map(|chunk| {
                    let grid = &grid;
                    s.spawn(move || {
                        let mut worst: f64 = 0.0;
                        for (i, (sc, printed)) in chunk.iter().enumerate() {
                            assert_eq!((grid.width(), grid.height()), (sc.width, sc.height));
                            let f = CostField::until(grid, sc.goal, CornerRule::NoCut, sc.start);
                            let got = f.distance(sc.start);
                            let err = (got - sc.optimal).abs();
                            assert!(
                                err <= tolerance(printed),
                                "{}: {:?} -> {:?}: expert {got}, scen {}",
                                sc.map,
                                sc.start,
                                sc.goal,
                                sc.optimal
                            );
                            worst = worst.max(err);
                            // A* (pathfinding crate) on every 25th scenario.
                            if i % 25 == 0 {
                                let (_, len) =
                                    astar(grid, sc.start, sc.goal, CornerRule::NoCut).unwrap();
                                assert!((len - got).abs() < 1e-6, "A* {len} vs Dijkstra {got}");
                            }
                        }
                        (chunk.len(), worst)
                    })
                })
                .collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        for (n, w) in results {
            total += n;
            worst = worst.max(w);
        }
    }
    eprintln!("{total} scenarios, largest difference {worst:.2e}");
    assert!(total > 12_000);
}
