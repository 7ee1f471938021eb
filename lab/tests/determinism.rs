//! Training computes the same numbers on every x86-64 machine with AVX2, with or without
//! AVX-512 (ARCHITECTURE.md, "Training repeats to the bit").
#![cfg(not(target_arch = "wasm32"))]

/// burn-ndarray's SIMD kernels dispatch through macerator, which would pick its AVX-512
/// backend on a CPU that has it; it is taken without its `avx512` feature, which leaves that
/// backend out (vendor/burn-ndarray/Cargo.toml).
#[cfg(target_arch = "x86_64")]
#[test]
fn the_simd_kernels_never_dispatch_to_avx512() {
    let arch = format!("{:?}", macerator::Arch::new());
    assert!(!arch.starts_with("V4"), "macerator dispatches to {arch}");
    if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
        assert_eq!(arch, "V3");
    }
}

/// A small training run's mean loss, to the last bit, as measured on 2026-12-18 on a machine
/// without AVX-512 (docs/experiments/weights-log.md, "the corner rule shown to the network"). The same
/// build with macerator's AVX-512 backend, on an AVX-512 machine, gave 1.3127248329775674.
#[test]
fn a_small_training_gives_the_loss_measured_on_another_machine() {
    use goselo::encoder::InputKind;
    use goselo_lab::dataset::MixKind;
    use goselo_lab::train::{train, TrainConfig};
    let cfg = TrainConfig {
        seed: 3,
        input: InputKind::GoseloRule,
        mix: MixKind::Small,
        expert_episodes: 60,
        dagger_rounds: 0,
        epochs_per_round: 1,
        average: false,
        anneal: false,
        full_rollout: false,
        validation_episodes: 2,
        dagger_episodes: 1545,
        batch: 128,
        learning_rate: 2e-3,
        route_episodes: 0,
        route_dagger_episodes: 0,
        route_spacing: 16,
        unknown_route_episodes: 0,
        unknown_route_dagger_episodes: 0,
    };
    let net = goselo::model::config_for(cfg.input);
    let (_, report) = train(&cfg, &net, true);
    assert_eq!(report.rounds[0].train_loss, 1.312724850007466);
}
