use super::*;

#[test]
fn the_learning_rate_halves_each_round_and_anneals_in_the_last() {
    let plain = TrainConfig::default();
    let anneal = TrainConfig {
        anneal: true,
        ..plain.clone()
    };
    let last = plain.dagger_rounds;
    assert_eq!(learning_rate(&plain, 0, 50, 100), plain.learning_rate);
    assert_eq!(learning_rate(&plain, 1, 0, 100), plain.learning_rate / 2.0);
    assert_eq!(
        learning_rate(&plain, last, 99, 100),
        learning_rate(&plain, last, 0, 100)
    );
    // Annealing leaves earlier rounds alone and ends the last one near zero.
    assert_eq!(learning_rate(&anneal, 0, 99, 100), plain.learning_rate);
    let top = learning_rate(&anneal, last, 0, 100);
    assert_eq!(top, learning_rate(&plain, last, 0, 100));
    assert!((learning_rate(&anneal, last, 50, 100) - top / 2.0).abs() < 1e-12);
    let end = learning_rate(&anneal, last, 99, 100);
    assert!(end > 0.0 && end <= top / 100.0 + 1e-12, "{end}");
}

#[test]
fn the_defaults_are_the_shipped_weights_settings() {
    // `goselo train` (weights/README.md) must be the run the shipped card records.
    let card: serde_json::Value =
        serde_json::from_str(include_str!("../../../weights/goselo.json"))
            .expect("the shipped card is JSON");
    let defaults = serde_json::to_value(TrainConfig::default()).unwrap();
    assert_eq!(card["config"], defaults);
}

#[test]
fn with_average_training_writes_other_weights_and_says_so_on_the_card() {
    let cfg = TrainConfig {
        expert_episodes: 12,
        dagger_rounds: 0,
        epochs_per_round: 1,
        validation_episodes: 1,
        route_episodes: 2,
        unknown_route_episodes: 2,
        ..Default::default()
    };
    let net_cfg = goselo::model::config_for(cfg.input)
        .with_channels([4, 4, 4])
        .with_hidden(8);
    let averaged = TrainConfig {
        average: true,
        ..cfg.clone()
    };
    let bytes = |c: &TrainConfig| train(c, &net_cfg, true).0.to_bytes();
    let (last, average) = (bytes(&cfg), bytes(&averaged));
    assert_eq!(last.len(), average.len());
    // More than the 13-character parameter ids burn draws at random (docs/experiments/weights-log.md).
    let differ = last.iter().zip(&average).filter(|(a, b)| a != b).count();
    assert!(differ > 200, "{differ} bytes differ");
    let card = |c: &TrainConfig| serde_json::to_value(c).unwrap();
    assert_eq!(card(&averaged)["average"], true);
    assert!(card(&cfg).get("average").is_none(), "left off when off");
}

#[test]
fn the_loss_is_the_log_of_the_optimal_sets_mass() {
    let device = Default::default();
    // Row 0: equal logits, two optimal classes: log(2/8). Row 1: class 3 far ahead and the
    // only optimal one: about 0. Row 2: no optimal class: about -1e4.
    let mut logits = vec![0.0f32; 24];
    logits[8 + 3] = 30.0;
    let optimal: Vec<f32> = [bits_to_floats(0b1010_0000), bits_to_floats(1 << 3)]
        .into_iter()
        .chain([[0.0; 8]])
        .flatten()
        .collect();
    let ll = optimal_set_log_likelihood(
        Tensor::<Cpu, 2>::from_data(TensorData::new(logits, [3, 8]), &device),
        Tensor::<Cpu, 2>::from_data(TensorData::new(optimal, [3, 8]), &device),
    );
    let v: Vec<f32> = ll.into_data().into_vec().unwrap();
    assert!((v[0] - (0.25f32).ln()).abs() < 1e-5, "{v:?}");
    assert!(v[1].abs() < 1e-5 && v[1] <= 0.0, "{v:?}");
    assert!(v[2] < -9e3, "{v:?}");
}

/// Random logits `[64, 8]` and optimal sets (at least one class each) from `seed`.
fn random_batch(seed: u64) -> (Vec<f32>, Vec<f32>) {
    let mut r = rng(seed);
    let logits = (0..64 * 8).map(|_| r.random_range(-6.0..6.0)).collect();
    let optimal = (0..64)
        .flat_map(|_| bits_to_floats(r.random_range(1..=255u8)))
        .collect();
    (logits, optimal)
}

#[test]
fn the_loss_has_the_values_of_burns_log_softmax_and_log() {
    let device = Default::default();
    let (logits, optimal) = random_batch(3);
    let t =
        |v: &Vec<f32>| Tensor::<Cpu, 2>::from_data(TensorData::new(v.clone(), [64, 8]), &device);
    let masked = burn::tensor::activation::log_softmax(t(&logits), 1) + (t(&optimal) - 1.0) * 1e4;
    let mx = masked.clone().max_dim(1);
    let burns: Vec<f32> = (mx.clone() + (masked - mx).exp().sum_dim(1).log())
        .into_data()
        .into_vec()
        .unwrap();
    let ours: Vec<f32> = optimal_set_log_likelihood(t(&logits), t(&optimal))
        .into_data()
        .into_vec()
        .unwrap();
    let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&ours), bits(&burns));
}

#[test]
fn the_loss_gradients_repeat_to_the_bit() {
    // The gradients of the loss with respect to the logits, computed again and again in
    // one process (the buffers lie elsewhere each time). burn's own log took its gradient
    // from an approximate reciprocal on part of the elements, which part depending on
    // the buffer's alignment, and gave different bits here.
    let device = Default::default();
    let (logits, optimal) = random_batch(4);
    let gradient = || {
        let x = Tensor::<Train, 2>::from_data(TensorData::new(logits.clone(), [64, 8]), &device)
            .require_grad();
        let o = Tensor::<Train, 2>::from_data(TensorData::new(optimal.clone(), [64, 8]), &device);
        let grads = optimal_set_log_likelihood(x.clone(), o).mean().backward();
        let g: Vec<f32> = x.grad(&grads).unwrap().into_data().into_vec().unwrap();
        g.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
    };
    let first = gradient();
    // Buffers of other sizes in between, so that the next ones start elsewhere.
    let mut keep = Vec::new();
    for k in 1..24 {
        keep.push(vec![0u8; k * 4 + 8]);
        assert_eq!(gradient(), first, "after {k} shifts");
    }
}
