use super::*;

#[test]
fn a_folder_without_maps_or_a_scenario_file_without_scenarios_is_an_error() {
    let dir = std::env::temp_dir().join(format!("goselo-evalcli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let make = policy_maker(PolicyKind::Expert, None, None).unwrap();
    let settings = Settings::new(CornerRule::NoCut);
    let e = movingai_outcomes(&dir, None, 0, &settings, &*make)
        .unwrap_err()
        .to_string();
    assert_eq!(e, format!("{} holds no .map files", dir.display()));
    let map = dir.join("open.map");
    std::fs::write(&map, "type octile\nheight 2\nwidth 3\nmap\n...\n...\n").unwrap();
    std::fs::write(dir.join("open.map.scen"), "version 1\n").unwrap();
    let e = movingai_outcomes(&dir, None, 0, &settings, &*make)
        .unwrap_err()
        .to_string();
    assert_eq!(e, "the scenario files hold no scenario");
    // One scenario: it runs.
    std::fs::write(
        dir.join("open.map.scen"),
        "version 1\n0\topen.map\t3\t2\t0\t0\t2\t1\t2.41421356\n",
    )
    .unwrap();
    let o = movingai_outcomes(&map, None, 0, &settings, &*make).unwrap();
    assert_eq!(o.len(), 1);
    // A path that is not there, or a file that is no .map, is named as such (before: "cannot
    // read <path>.map.scen", a file the user never named).
    let gone = dir.join("gone");
    let e = movingai_outcomes(&gone, None, 0, &settings, &*make)
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        format!("cannot read {}: no such file or folder", gone.display())
    );
    let e = movingai_outcomes(&dir.join("open.map.scen"), None, 0, &settings, &*make)
        .unwrap_err()
        .to_string();
    assert!(e.ends_with("open.map.scen is not a .map file (--maps takes a MovingAI .map file or a folder of them)"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_input_of_weights_is_their_cards_and_another_is_refused() {
    use InputKind::*;
    let f = "w.bin";
    // No card: as asked (or the policy's own, later).
    assert_eq!(cnn_input(PolicyKind::Cnn, None, None, f), Ok(None));
    assert_eq!(
        cnn_input(PolicyKind::Cnn, Some(GoseloSqrt), None, f),
        Ok(Some(GoseloSqrt))
    );
    // A card: its input, also without --input.
    assert_eq!(
        cnn_input(PolicyKind::Cnn, None, Some(GoseloSqrt), f),
        Ok(Some(GoseloSqrt))
    );
    assert_eq!(
        cnn_input(PolicyKind::NoVisits, None, Some(NoVisits), f),
        Ok(Some(NoVisits))
    );
    assert_eq!(
        cnn_input(PolicyKind::Cnn, Some(NoVisits), Some(Goselo), f)
            .unwrap_err()
            .to_string(),
        "w.bin was trained on the 'goselo' input (its card says so), not 'novisits'"
    );
    assert_eq!(
        cnn_input(PolicyKind::Reactive, None, Some(Goselo), f).unwrap_err().to_string(),
        "the reactive policy sees the 'reactive' input, and w.bin was trained on the 'goselo' input (its card says so)"
    );
}

#[test]
fn weights_or_an_input_for_a_policy_without_them_are_refused() {
    let bin = Some(goselo::model::shipped_weights());
    let err = |r: Result<PolicyMaker, EvalError>| r.err().expect("refused").to_string();
    assert_eq!(
        err(policy_maker(PolicyKind::Expert, bin, None)),
        "the expert policy has no weights to load"
    );
    assert_eq!(
        err(policy_maker(PolicyKind::Greedy, bin, None)),
        "the greedy policy has no weights to load"
    );
    assert!(
        err(policy_maker(PolicyKind::Vin, None, Some(InputKind::Goselo)))
            .starts_with("the vin policy has no CNN input to choose")
    );
    assert!(policy_maker(PolicyKind::Cnn, bin, Some(goselo::model::SHIPPED_INPUT)).is_ok());
    assert!(policy_maker(PolicyKind::Expert, None, None).is_ok());
}

#[test]
fn decisions_run_on_a_pool_of_one_thread_and_give_the_same_outcomes() {
    assert_eq!(on_own_pool(rayon::current_num_threads), 1);
    // The same worlds on one and on two episode threads, each with a pool of its own.
    let worlds = |jobs| {
        let settings = Settings {
            jobs,
            ..Settings::new(CornerRule::Cut)
        };
        let make = policy_maker(PolicyKind::Cnn, None, None).unwrap();
        generated_outcomes(16, 6, 5000, &settings, &make)
            .unwrap()
            .iter()
            .map(|o| (o.success, o.steps, o.path_length))
            .collect::<Vec<_>>()
    };
    let one = worlds(1);
    assert_eq!(one.len(), 6);
    assert_eq!(one, worlds(2));
}

#[test]
fn a_network_of_another_input_side_is_run_at_its_side() {
    // Before, every episode encoded at the shipped side, the navigator refused the
    // network, and the episodes were dropped from the figures without a word.
    let cfg = goselo::model::config_for(goselo::model::SHIPPED_INPUT)
        .with_input(16)
        .with_channels([4, 4, 4])
        .with_hidden(8);
    let net = cfg.init::<goselo::model::Cpu>(&Default::default());
    assert_eq!(net.input_shape().1, 16);
    let bytes = net.to_bytes();
    let make = policy_maker_with(
        PolicyKind::Cnn,
        Some(&bytes),
        None,
        CnnOptions::FULL,
        Some(cfg),
    )
    .unwrap();
    assert_eq!(make().encoding_size(), Some(16));
    let settings = Settings::new(CornerRule::Cut);
    let outcomes = generated_outcomes(16, 4, 5000, &settings, &make).unwrap();
    assert_eq!(outcomes.len(), 4);
    assert!(outcomes.iter().all(|o| o.steps > 0));
    // The planners take no encoding, and the shipped network its own side.
    let expert = policy_maker(PolicyKind::Expert, None, None).unwrap();
    assert_eq!(expert().encoding_size(), None);
    let shipped = policy_maker(PolicyKind::Cnn, None, None).unwrap();
    assert_eq!(shipped().encoding_size(), Some(encoding_size()));
}
