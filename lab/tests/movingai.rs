//! `goselo eval` on the MovingAI sample maps: the bands, and route-guided driving on the rooms.
#![cfg(not(target_arch = "wasm32"))]

use goselo::CornerRule;
use std::path::PathBuf;

fn data_dir() -> PathBuf {
    std::env::var_os("GOSELO_MOVINGAI")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../data/movingai"))
}
/// `goselo eval --by-length --by-detour` adds the bands to the JSON object; each breakdown's
/// episodes add up to the whole, and the expert succeeds in every band.
#[test]
fn eval_by_length_and_detour_split_the_scenarios_into_bands() {
    let map = data_dir().join("den312d.map");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_goselo"))
        .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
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
    use goselo::PolicyKind;
    use goselo_lab::evalcli::{movingai, policy_maker, Settings};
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
