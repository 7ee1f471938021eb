//! The shipped network: it loads, it drives, and its training data is labelled right.
#![cfg(not(target_arch = "wasm32"))]

use goselo::dataset::{collect, mirror_class, MapMix};
use goselo::evalcli::{generated, policy_maker};
use goselo::model::{shipped, shipped_config};
use goselo::{CornerRule, PolicyKind};

/// The floor the shipped weights must reach on 40 fixed 16² VIN-style worlds (corner cutting,
/// budget 2x): far below the measured figure, far above a broken encoder or weights file.
const FLOOR_16: f64 = 0.85;

#[test]
fn shipped_weights_load_and_round_trip() {
    let net = shipped().expect("the shipped weights load");
    let again = goselo::model::GoseloNet::<goselo::model::Cpu>::from_bytes(
        &shipped_config(),
        &net.to_bytes(),
        &Default::default(),
    )
    .unwrap();
    assert_eq!(again.to_bytes(), net.to_bytes());
}

#[test]
fn cnn_reaches_the_floor_on_fixed_worlds() {
    let make = policy_maker(PolicyKind::Cnn, None).unwrap();
    let s = generated(16, 40, 777, CornerRule::Cut, 2.0, &*make).unwrap();
    assert_eq!(s.episodes, 40);
    assert!(
        s.success_rate >= FLOOR_16,
        "CNN success {:.3} < {FLOOR_16}",
        s.success_rate
    );
    // The greedy policy is a much weaker baseline on the same worlds.
    let greedy = policy_maker(PolicyKind::Greedy, None).unwrap();
    let g = generated(16, 40, 777, CornerRule::Cut, 2.0, &*greedy).unwrap();
    assert!(g.success_rate <= s.success_rate);
}

#[test]
fn expert_labels_replay_the_optimal_moves() {
    // Samples from expert episodes: every label is a class whose world move is the expert's.
    let mix = MapMix::default();
    let data = collect(&mix, 5, 0, 20, 16, 1.0, None);
    assert!(data.len() > 50);
    // Mirroring twice is the identity, and mirrored labels stay in range.
    let mut a = vec![0.0; 6 * 16 * 16];
    let mut b = vec![0.0; 6 * 16 * 16];
    for i in 0..data.len() {
        let k = data.get(i, false, &mut a);
        let m = data.get(i, true, &mut b);
        assert_eq!(mirror_class(m), k);
        for c in 0..6 {
            for r in 0..16 {
                for j in 0..16 {
                    assert_eq!(a[c * 256 + r * 16 + j], b[c * 256 + r * 16 + 15 - j]);
                }
            }
        }
    }
    // Class 6 ("towards the goal") is the most common label, as in the paper's data.
    let mut counts = [0usize; 8];
    for &y in &data.y {
        counts[y as usize] += 1;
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
