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

/// `goselo eval --by-length --by-detour` adds the bands to the JSON object; each breakdown's
/// episodes add up to the whole, and the expert succeeds in every band.
#[test]
fn eval_by_length_and_detour_split_the_scenarios_into_bands() {
    let map = data_dir().join("den312d.map");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_goselo"))
        .args(["eval", "--policy", "expert", "--maps"])
        .arg(&map)
        .args(["--per-map", "30", "--corner", "nocut", "--json"])
        .args(["--by-length", "--by-detour"])
        .output()
        .expect("goselo runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    assert_eq!(v["episodes"], 30);
    // den312d's 30 spread scenarios run from a few cells to over 64, some straight, some not.
    for key in ["by_length", "by_detour"] {
        let bands = v[key].as_array().expect(key);
        assert!(bands.len() >= 3, "{key}: {bands:?}");
        let mut episodes = 0;
        let mut min = -1.0;
        for b in bands {
            assert!(b["min"].as_f64().unwrap() > min, "{key}: lowest first");
            min = b["min"].as_f64().unwrap();
            episodes += b["episodes"].as_u64().unwrap();
            assert_eq!(b["success_rate"], 1.0);
        }
        assert_eq!(episodes, 30, "{key}");
    }
}

/// Route-guided driving on the room map, where the pure mode loses most scenarios: the shipped
/// CNN between waypoints 16 cells apart reaches most of 20 scenarios spread across the buckets,
/// and the greedy step at the same spacing far fewer (the network, not the route, drives).
#[test]
fn route_guided_goselo_crosses_the_rooms_where_greedy_at_its_spacing_does_not() {
    use goselo::evalcli::{movingai, policy_maker, Settings};
    use goselo::PolicyKind;
    let map = data_dir().join("8room_000.map");
    let settings = Settings {
        route: Some(goselo::route::DEFAULT_SPACING),
        jobs: 2,
        ..Settings::new(CornerRule::NoCut)
    };
    let run = |kind| {
        let make = policy_maker(kind, None, None).unwrap();
        movingai(&map, None, 20, &settings, &*make).unwrap()
    };
    let (cnn, greedy) = (run(PolicyKind::Cnn), run(PolicyKind::Greedy));
    assert_eq!(cnn.episodes, 20);
    assert!(cnn.success_rate >= 0.75, "route + GOSELO: {cnn:?}");
    assert!(
        greedy.success_rate + 0.3 <= cnn.success_rate,
        "route + greedy {greedy:?} against route + GOSELO {cnn:?}"
    );
}
