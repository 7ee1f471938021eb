//! The shipped networks through the lab: their floors on fixed worlds, the expert's labels, the
//! results table, `goselo eval` and `goselo train` as a user runs them.
#![cfg(not(target_arch = "wasm32"))]

use goselo::encoder::InputKind;
use goselo::{CornerRule, PolicyKind};
use goselo_lab::dataset::{collect, mirror_bits, MapMix};
use goselo_lab::evalcli::{generated, policy_maker, Settings};

/// The floor the shipped weights must reach on 40 fixed 16² VIN-style worlds (corner cutting,
/// budget 2x): far below the measured figure, far above a broken encoder or weights file.
const FLOOR_16: f64 = 0.85;
#[test]
fn cnn_reaches_the_floor_on_fixed_worlds() {
    let make = policy_maker(PolicyKind::Cnn, None, None).unwrap();
    let s = generated(16, 40, 777, &Settings::new(CornerRule::Cut), &*make).unwrap();
    assert_eq!(s.episodes, 40);
    assert!(
        s.success_rate >= FLOOR_16,
        "CNN success {:.3} < {FLOOR_16}",
        s.success_rate
    );
    // The greedy policy is a much weaker baseline on the same worlds.
    let greedy = policy_maker(PolicyKind::Greedy, None, None).unwrap();
    let g = generated(16, 40, 777, &Settings::new(CornerRule::Cut), &*greedy).unwrap();
    assert!(g.success_rate <= s.success_rate);
}

#[test]
fn expert_labels_are_sets_of_optimal_moves() {
    // Samples from expert episodes: every label is a non-empty set of optimal classes.
    let mix = MapMix::default();
    let data = collect(
        &mix,
        5,
        0,
        20,
        16,
        InputKind::Goselo,
        1.0,
        Default::default(),
        None,
    );
    assert!(data.len() > 50);
    // Mirroring twice is the identity, and mirrored labels stay in range.
    let mut a = vec![0.0; 6 * 16 * 16];
    let mut b = vec![0.0; 6 * 16 * 16];
    for i in 0..data.len() {
        let k = data.get(i, false, &mut a);
        let m = data.get(i, true, &mut b);
        assert_ne!(k, 0, "sample {i} has no optimal move");
        assert_eq!(mirror_bits(m), k);
        assert_eq!(m.count_ones(), k.count_ones());
        for c in 0..6 {
            for r in 0..16 {
                for j in 0..16 {
                    assert_eq!(a[c * 256 + r * 16 + j], b[c * 256 + r * 16 + 15 - j]);
                }
            }
        }
    }
    // Class 6 ("towards the goal") is the most common optimal move, as in the paper's data.
    let mut counts = [0usize; 8];
    for &bits in &data.optimal {
        for (k, c) in counts.iter_mut().enumerate() {
            *c += (bits >> k) as usize & 1;
        }
    }
    assert_eq!(
        counts
            .iter()
            .enumerate()
            .max_by_key(|(_, c)| **c)
            .unwrap()
            .0,
        6
    );
}

/// The baselines' floors on the same 40 worlds (below their measured figures, above broken
/// weights): `(policy, floor)`.
const BASELINE_FLOORS: [(PolicyKind, f64); 3] = [
    (PolicyKind::Vin, 0.75),
    (PolicyKind::Reactive, 0.75),
    (PolicyKind::NoVisits, 0.75),
];

#[test]
fn baselines_load_and_reach_their_floors() {
    for (kind, floor) in BASELINE_FLOORS {
        let make = policy_maker(kind, None, None).unwrap_or_else(|e| panic!("{kind:?}: {e}"));
        let s = generated(16, 40, 777, &Settings::new(CornerRule::Cut), &*make).unwrap();
        assert_eq!(s.episodes, 40);
        assert!(
            s.success_rate >= floor,
            "{kind:?} success {:.3} < {floor}",
            s.success_rate
        );
    }
}

#[test]
fn unknown_terrain_eval_runs_every_policy_on_what_it_has_seen() {
    // The expert on the known map cannot beat the expert on the true map.
    let make = policy_maker(PolicyKind::Expert, None, None).unwrap();
    let known = Settings {
        budget: 4.0,
        ..Settings::new(CornerRule::Cut)
    };
    let unknown = Settings {
        unknown: true,
        ..known
    };
    let known = generated(28, 20, 31, &known, &*make).unwrap();
    let unknown = generated(28, 20, 31, &unknown, &*make).unwrap();
    assert_eq!(known.success_rate, 1.0);
    assert!((known.mean_path_ratio - 1.0).abs() < 1e-9);
    assert!(unknown.success_rate > 0.5);
    assert!(unknown.mean_path_ratio >= 1.0);
}

#[test]
fn results_table_has_every_row_and_both_terrains() {
    let cfg = goselo_lab::results::ResultsConfig {
        count: 3,
        vin_unknown_count: 2,
        maps: None,
        ..Default::default()
    };
    let ran = goselo_lab::results::run(&cfg);
    let md = goselo_lab::results::markdown(&ran, &cfg, "goselo results --count 3");
    for spec in goselo_lab::results::ROWS {
        let name = spec.name;
        assert_eq!(
            md.matches(&format!("| {name} |")).count(),
            2,
            "{name}\n{md}"
        );
    }
    assert!(md.contains("## Known terrain") && md.contains("## Unknown terrain"));
    assert!(md.contains("MovingAI maps not found"));
    // Every generated cell ran: three worlds each (VIN unknown, with or without the route: two).
    let rows = goselo_lab::results::ROWS.len();
    let vins = goselo_lab::results::ROWS
        .iter()
        .filter(|r| r.policy == goselo::PolicyKind::Vin)
        .count();
    assert_eq!(vins, 2);
    assert_eq!(
        md.matches("<sub>(3)</sub>").count(),
        rows * 3 * 2 - vins * 3
    );
    assert_eq!(md.matches("<sub>(2)</sub>").count(), vins * 3);
    assert!(md.contains("| Route + GOSELO |") && md.contains("| GOSELO |"));
    // Each cell its 95 % interval: three successes of three leave 43.9 % to 100 %.
    assert!(
        md.contains("100.0 % <sub>43.9–100.0</sub> · 1.000 <sub>(3)</sub>"),
        "{md}"
    );
    // The plots: every band of the 9 known worlds a row ran (fewer than the 10 a point needs),
    // so no points there; the decision times, one point a side for each of four lines.
    let decisions = goselo_lab::bench::decisions(&[16, 32], 5).unwrap();
    let svgs = goselo_lab::results::svgs(&ran, &decisions);
    let names: Vec<&str> = svgs.iter().map(|(n, _)| *n).collect();
    assert_eq!(
        names,
        [
            "results-detour.svg",
            "results-length.svg",
            "results-time.svg"
        ]
    );
    for (name, svg) in &svgs {
        assert!(md.contains(&format!("]({name})")), "{name} linked");
        assert!(svg.contains(">GOSELO</text>"), "{svg}");
    }
    assert_eq!(svgs[0].1.matches("<circle").count(), 0);
    assert!(svgs[0].1.contains(">Expert</text>"));
    assert!(svgs[2].1.contains(">Expert, after an edit</text>"));
    assert_eq!(svgs[2].1.matches("<circle").count(), 4 * 2);
}
/// What an outcome says, without its decision times (which differ run to run).
fn figures(o: &goselo::eval::Outcome) -> (bool, u64, f64, f64, f64) {
    (o.success, o.steps, o.path_length, o.optimal, o.straight)
}

#[test]
fn episodes_on_several_threads_give_the_same_outcomes_in_the_same_order() {
    let cnn = policy_maker(PolicyKind::Cnn, None, None).unwrap();
    let one = Settings::new(CornerRule::Cut);
    let three = Settings { jobs: 3, ..one };
    let a = goselo_lab::evalcli::generated_outcomes(16, 25, 4242, &one, &*cnn).unwrap();
    let b = goselo_lab::evalcli::generated_outcomes(16, 25, 4242, &three, &*cnn).unwrap();
    assert_eq!(a.len(), 25);
    let fa: Vec<_> = a.iter().map(figures).collect();
    let fb: Vec<_> = b.iter().map(figures).collect();
    assert_eq!(fa, fb);
    assert!(
        b.iter().all(|o| !o.decision_ms.is_empty()),
        "every episode is timed"
    );
    // Greedy fails on some of these worlds, so the order of successes and failures is checked.
    let greedy = policy_maker(PolicyKind::Greedy, None, None).unwrap();
    let g1 = goselo_lab::evalcli::generated_outcomes(16, 25, 4242, &one, &*greedy).unwrap();
    let g4 = goselo_lab::evalcli::generated_outcomes(
        16,
        25,
        4242,
        &Settings { jobs: 4, ..one },
        &*greedy,
    )
    .unwrap();
    assert!(g1.iter().any(|o| o.success) && g1.iter().any(|o| !o.success));
    assert_eq!(
        g1.iter().map(figures).collect::<Vec<_>>(),
        g4.iter().map(figures).collect::<Vec<_>>()
    );
    // More threads asked for than there are episodes, and no episodes at all.
    let eight = Settings { jobs: 8, ..one };
    let two = goselo_lab::evalcli::generated_outcomes(16, 2, 4242, &eight, &*greedy).unwrap();
    assert_eq!(
        two.iter().map(figures).collect::<Vec<_>>(),
        g1[..2].iter().map(figures).collect::<Vec<_>>()
    );
    assert!(goselo_lab::evalcli::run_all(&[], &eight, &*greedy).is_empty());
}

/// `goselo eval --weights FILE` with a file that is not weights, or weights of another
/// network: an error that says so, no panic, no table.
#[test]
fn eval_refuses_a_weights_file_that_does_not_fit() {
    let dir = std::env::temp_dir().join(format!("goselo-weights-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = dir.join("notes.bin");
    std::fs::write(&text, "these are not weights\n").unwrap();
    // VIN's weights with no card beside them: read as the shipped GOSELO shape.
    let vin = dir.join("vin.bin");
    std::fs::copy(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../weights/vin.bin"),
        &vin,
    )
    .unwrap();
    for (file, policy, says) in [
        (
            &text,
            "cnn",
            "cannot read the weights: not a burn binary record of this network",
        ),
        (&vin, "cnn", "cannot read the weights"),
        (
            &text,
            "vin",
            "cannot read the VIN weights: not a burn binary record",
        ),
    ] {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_goselo"))
            .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
            .args([
                "eval",
                "--policy",
                policy,
                "--size",
                "8",
                "--count",
                "1",
                "--weights",
            ])
            .arg(file)
            .output()
            .expect("goselo runs");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{policy} {}: {err}", file.display());
        assert!(err.contains(says), "{policy} {}: {err}", file.display());
        assert!(!err.contains("panicked"), "{err}");
        assert!(out.stdout.is_empty(), "no table");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Arguments out of range are refused, with the reason, before anything runs: `train --epochs
/// 0` would have collected its data for minutes and written untrained weights over the shipped
/// ones, `eval --count 0` or `--budget 0` printed a table of nothing, `bench --sizes 3`
/// panicked, `eval --maps … --size N` ran the generated worlds without a word, and `train` with
/// an `--out` it could not write trained for most of an hour first.
#[test]
fn arguments_out_of_range_are_refused_before_anything_runs() {
    let zero = "0 is not in 1..";
    let budget = "the budget must be a number from 0.1 to 100";
    let trained = format!(
        "weights/goselo.bin was trained on the '{}' input (its card says so), not 'novisits'",
        goselo::model::SHIPPED_INPUT
    );
    for (args, says) in [
        (&["eval", "--size", "8", "--count", "0"][..], zero),
        (&["train", "--epochs", "0"], zero),
        (&["train", "--expert-episodes", "0"], zero),
        (&["train", "--hidden", "0"], zero),
        (&["train", "--channels", "8,0,16"], zero),
        (&["train-vin", "--steps", "0"], zero),
        (&["results", "--count", "0"], zero),
        (&["eval", "--size", "8", "--budget", "0"], budget),
        (&["eval", "--size", "8", "--budget", "nan"], budget),
        // (A negative number is a value here, refused by its range, not "unexpected argument".)
        (&["eval", "--size", "8", "--budget", "-1"], budget),
        (&["bench", "--sizes", "3"], "3 is not in 8..=2048"),
        (&["bench", "--reps", "0"], zero),
        (&["eval", "--size", "3"], "3 is not in 8..=2048"),
        (
            &[
                "results",
                "--maps",
                "Cargo.toml",
                "--out",
                "/tmp/goselo-results-refused.md",
            ],
            "--maps Cargo.toml is not a folder of MovingAI maps",
        ),
        (
            &[
                "eval",
                "--policy",
                "expert",
                "--weights",
                "weights/goselo.bin",
                "--size",
                "8",
            ],
            "the expert policy has no weights to load",
        ),
        (
            &[
                "eval",
                "--weights",
                "weights/goselo.bin",
                "--input",
                "novisits",
                "--size",
                "8",
            ],
            trained.as_str(),
        ),
        // An output that cannot be written, before the work (before: after the whole training).
        (
            &["train", "--out", "Cargo.toml/x.bin"],
            "cannot write Cargo.toml/x.bin: Cargo.toml is not a folder",
        ),
        (
            &["train-vin", "--out", "src"],
            "cannot write src: it is a folder",
        ),
        (
            &["results", "--out", "Cargo.toml/r.md"],
            "cannot write Cargo.toml/r.md: Cargo.toml is not a folder",
        ),
        (
            &["eval", "--maps", "x.map", "--size", "8"],
            "'--maps <MAPS>' cannot be used with '--size <SIZE>'",
        ),
    ] {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_goselo"))
            .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
            .args(args)
            .output()
            .expect("goselo runs");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{args:?}");
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        assert!(out.stdout.is_empty(), "{args:?}: nothing ran");
    }
}

/// Each shipped weights file runs through `eval --weights` with its policy: VIN's too, whose
/// card is not a CNN's (before: "weights/vin.json: missing field `input`").
#[test]
fn every_shipped_weights_file_runs_through_eval_weights() {
    for (policy, file) in [
        ("cnn", "weights/goselo.bin"),
        ("vin", "weights/vin.bin"),
        ("novisits", "weights/novisits.bin"),
        ("reactive", "weights/reactive.bin"),
    ] {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_goselo"))
            .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
            .args(["eval", "--policy", policy, "--weights", file])
            .args(["--size", "8", "--count", "2", "--corner", "cut", "--json"])
            .output()
            .expect("goselo runs");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(out.status.success(), "{policy}: {err}");
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
        assert_eq!(v["episodes"], 2, "{policy}");
    }
}

/// `goselo eval --by-squeezes` adds the bands by the expert path's diagonal squeezes: on 16²
/// VIN-style worlds with corner cutting some paths squeeze and most do not, the bands add up
/// to the whole, and the expert succeeds in each.
#[test]
fn eval_by_squeezes_splits_the_worlds_into_bands() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_goselo"))
        .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
        .args(["eval", "--policy", "expert", "--size", "16"])
        .args(["--count", "60", "--seed", "5000", "--corner", "cut"])
        .args(["--json", "--by-squeezes"])
        .output()
        .expect("goselo runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    let bands = v["by_squeezes"].as_array().expect("by_squeezes");
    assert!(bands.len() >= 2, "{bands:?}");
    assert_eq!(bands[0]["min"], 0.0);
    assert_eq!(bands[0]["max"], 1.0);
    let episodes: u64 = bands.iter().map(|b| b["episodes"].as_u64().unwrap()).sum();
    assert_eq!(episodes, 60);
    assert!(bands.iter().all(|b| b["success_rate"] == 1.0), "{bands:?}");
}

/// `train --average` switches the weight average on, `--average false` off, and without the
/// flag the default holds: the card beside the weights says which (its `average` key is left
/// off when off).
#[test]
fn train_average_takes_an_optional_value() {
    let dir = std::env::temp_dir().join(format!("goselo-average-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let default = goselo_lab::train::TrainConfig::default().average;
    for (flag, on) in [
        (&[][..], default),
        (&["--average"][..], true),
        (&["--average", "true"][..], true),
        (&["--average", "false"][..], false),
    ] {
        let out_file = dir.join("tiny.bin");
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_goselo"))
            .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
            .args(["train", "--seed", "3", "--expert-episodes", "2"])
            .args([
                "--dagger-rounds",
                "0",
                "--epochs",
                "1",
                "--validation-episodes",
                "1",
            ])
            .args(["--channels", "2,2,2", "--hidden", "4"])
            .args(["--route-episodes", "0", "--route-dagger-episodes", "0"])
            .args(["--unknown-route-episodes", "0"])
            .args(["--unknown-route-dagger-episodes", "0"])
            .args(flag)
            .arg("--out")
            .arg(&out_file)
            .output()
            .expect("goselo runs");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(out.status.success(), "{flag:?}: {err}");
        let card: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join("tiny.json")).unwrap()).unwrap();
        let average = card["config"].get("average").and_then(|v| v.as_bool());
        assert_eq!(average.unwrap_or(false), on, "{flag:?}: {}", card["config"]);
    }
    std::fs::remove_dir_all(&dir).ok();
}
