use super::*;

#[test]
fn a_navigator_refuses_a_network_made_for_another_input_side() {
    use crate::grid::{Cell, CornerRule, Grid};
    use crate::navigator::Navigator;
    let net = GoseloNetConfig::new()
        .with_input(20)
        .init::<Cpu>(&Default::default());
    assert_eq!(net.input_shape(), (6, 24));
    assert_eq!(
        shipped().unwrap().input_shape(),
        (SHIPPED_INPUT.channels(), 32)
    );
    let nav = |size: usize, policy: Box<dyn crate::policy::Policy>| {
        let (s, g) = (Cell::new(1, 1), Cell::new(8, 8));
        Navigator::new(
            Grid::new(10, 10).unwrap(),
            s,
            g,
            CornerRule::Cut,
            policy,
            size,
        )
    };
    // Before, the navigator took it and its first step panicked in burn's matmul.
    let err = nav(8, Box::new(CnnPolicy::shipped().unwrap()))
        .err()
        .unwrap()
        .to_string();
    let (name, c) = (
        CnnPolicy::shipped().unwrap().name(),
        SHIPPED_INPUT.channels(),
    );
    assert_eq!(
        err,
        format!(
            "the {name} policy's network takes {c} channels of side 25 to 32; the navigator \
             encodes {c} channels of side 8"
        )
    );
    for size in [17, 24] {
        let policy = CnnPolicy::new(net.clone(), Default::default());
        let mut n = nav(size, Box::new(policy)).unwrap();
        n.step();
        assert_eq!(n.steps(), 1);
    }
    let mut n = nav(32, Box::new(crate::policy::GreedyPolicy)).unwrap();
    let policy = CnnPolicy::new(net.clone(), Default::default());
    assert!(n.set_policy(Box::new(policy)).is_err());
    assert_eq!(n.policy_name(), "greedy", "the policy is kept");
    let local = CnnPolicy::with_input(net, Default::default(), InputKind::GoseloLocal);
    assert!(
        nav(24, Box::new(local)).is_err(),
        "6 channels, the local view has 8"
    );
}

#[test]
fn the_parameter_count_is_what_init_builds() {
    for config in [
        shipped_config(),
        GoseloNetConfig::new()
            .with_in_channels(7)
            .with_input(20)
            .with_channels([3, 5, 9])
            .with_hidden(11),
    ] {
        let net = config.init::<Cpu>(&Default::default());
        assert_eq!(config.parameters(), Some(net.num_params()));
    }
    // 162 884 on the six GOSELO channels; each input channel more adds a 3×3 kernel per
    // first-layer filter.
    let extra = 12 * 9 * (SHIPPED_INPUT.channels() - 6);
    assert_eq!(shipped_config().parameters(), Some(162_884 + extra));
    assert_eq!(
        GoseloNetConfig::new().with_hidden(usize::MAX).parameters(),
        None
    );
}

#[test]
fn each_network_loads_with_the_shape_on_its_card() {
    // GOSELO's shape is the config default (its weights are embedded), the baselines'
    // are read from their cards: all must match what the training command wrote.
    for input in [SHIPPED_INPUT, InputKind::NoVisits, InputKind::Reactive] {
        let (config, bytes) = load_weights(input).unwrap();
        let card = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join(weights_path(input))
            .with_extension("json");
        let on_card = crate::card::network_of_card(&card).unwrap().unwrap();
        let shape = |c: &GoseloNetConfig| (c.in_channels, c.input, c.channels, c.hidden);
        assert_eq!(shape(&config), shape(&on_card), "{input:?}");
        GoseloNet::<Cpu>::from_bytes(&config, &bytes, &Default::default()).unwrap();
    }
    // The shipped card names the shipped input.
    let card = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("weights/goselo.json");
    assert_eq!(
        crate::card::trained_on(&card).unwrap().unwrap().1,
        SHIPPED_INPUT
    );
    // weights/goselo.bin is the shipped input's: another input has no weights of its own.
    if SHIPPED_INPUT != InputKind::Goselo {
        let e = load_weights(InputKind::Goselo).unwrap_err().to_string();
        let says =
            format!("weights/goselo.bin was trained on the '{SHIPPED_INPUT}' input, not 'goselo'");
        assert!(e.ends_with(&says), "{e}");
    }
}

/// `[n, c, side, side]` numbers in [-1, 1) that repeat (no random generator needed).
fn input(n: usize, c: usize, side: usize) -> Tensor<Cpu, 4> {
    let data = (0..n * c * side * side)
        .map(|i| ((i * 7919) % 1000) as f32 / 500.0 - 1.0)
        .collect();
    Tensor::from_data(
        TensorData::new(data, [n, c, side, side]),
        &Default::default(),
    )
}

fn floats(t: Tensor<Cpu, 2>) -> Vec<f32> {
    t.into_data().into_vec().unwrap()
}

#[test]
fn inference_gives_the_logits_of_the_convolutions() {
    // The shipped network, batches of one and two (mirror averaging), and a fresh one on
    // an odd-sided input (20 → 10 → 5 → 3) with another channel count.
    let net = shipped().unwrap();
    let fresh = GoseloNetConfig::new()
        .with_in_channels(7)
        .with_input(20)
        .init::<Cpu>(&Default::default());
    for (net, x) in [
        (&net, input(1, SHIPPED_INPUT.channels(), 32)),
        (&net, input(2, SHIPPED_INPUT.channels(), 32)),
        (&fresh, input(2, 7, 20)),
    ] {
        let want = floats(net.forward(x.clone()));
        let got = floats(net.infer(x));
        assert_eq!(got.len(), want.len());
        for (g, w) in got.iter().zip(&want) {
            assert!(
                (g - w).abs() <= 1e-4 * w.abs().max(1.0),
                "{got:?} against {want:?}"
            );
        }
    }
}
