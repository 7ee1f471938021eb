use super::*;
use goselo::encoder::Frame;
use goselo::generate::MapKind;
use goselo::grid::CornerRule;
use goselo::grid::{Cell, Dir};

/// Each map mix parses from its name, and an unknown name's error lists them all.
#[test]
fn every_mix_parses_its_name_and_the_error_lists_every_name() {
    for k in MixKind::ALL {
        assert_eq!(k.name().parse::<MixKind>(), Ok(k));
    }
    let err = "no-such-mix".parse::<MixKind>().unwrap_err().to_string();
    assert!(err.contains("'no-such-mix'"), "{err}");
    for k in MixKind::ALL {
        assert!(err.contains(k.name()), "{err} lacks {}", k.name());
    }
}
#[test]
fn tied_moves_are_all_labelled() {
    let g = Grid::new(10, 10).unwrap();
    let (a, t) = (Cell::new(0, 0), Cell::new(5, 3));
    let f = CostField::new(&g, t, CornerRule::Cut);
    let costs = f.move_costs(&g, a);
    assert!(
        (costs[Dir::E.index()] - costs[Dir::SE.index()]).abs() < 1e-9,
        "E and SE tie"
    );
    let frame = Frame::new(a, t, Dir::E);
    let bits = optimal_classes(&f, &g, a, &frame);
    let want = 1 << frame.class_of(Dir::E) | 1 << frame.class_of(Dir::SE);
    assert_eq!(bits, want, "both tied moves, nothing else");
    assert_eq!(mirror_bits(mirror_bits(bits)), bits);
    assert_eq!(
        mirror_bits(bits),
        1 << mirror_class(frame.class_of(Dir::E)) | 1 << mirror_class(frame.class_of(Dir::SE))
    );
}

#[test]
fn the_detours_mix_seeks_long_ways_round_in_every_other_episode() {
    let (small, detours) = (MapMix::of(MixKind::Small), MapMix::of(MixKind::Detours));
    assert_eq!(small.maps, detours.maps);
    assert_eq!(
        (small.detour_tries, detours.detour_tries),
        (0, DETOUR_TRIES)
    );
    let detour = |mix: &MapMix, i: u64| {
        let (g, rule, t) = episode_setup(mix, 4, i).unwrap();
        let optimal = CostField::new(&g, t.goal, rule).distance(t.start);
        goselo::scenarios::detour(optimal, t.start.octile(t.goal))
    };
    let (mut plain, mut sought) = (0.0, 0.0);
    for i in 0..60 {
        if i % 2 == 0 {
            // Even episodes are the small mix's, task and all.
            assert_eq!(episode_setup(&small, 4, i), episode_setup(&detours, 4, i));
        } else {
            plain += detour(&small, i);
            sought += detour(&detours, i);
        }
    }
    assert!(
        sought > plain + 1.0,
        "{sought} against {plain} over 30 episodes"
    );
}

#[test]
fn the_squeezes_mix_seeks_squeezing_paths_in_every_other_vin_episode() {
    let (small, squeezes) = (MapMix::of(MixKind::Small), MapMix::of(MixKind::Squeezes));
    assert_eq!(small.maps, squeezes.maps);
    assert_eq!(
        (small.squeeze_tries, squeezes.squeeze_tries),
        (0, SQUEEZE_TRIES)
    );
    let count = |setup: &(Grid, CornerRule, goselo::scenarios::Task)| {
        let (g, rule, t) = setup;
        let path = CostField::new(g, t.goal, *rule).path(g, t.start).unwrap();
        g.squeezes_along(&path)
    };
    let (mut plain, mut sought, mut vin_odd) = (0, 0, 0);
    for i in 0..200 {
        let a = episode_setup(&small, 4, i).unwrap();
        let b = episode_setup(&squeezes, 4, i).unwrap();
        if i % 2 == 0 || a.1 == CornerRule::NoCut {
            // Even episodes, and those on maps without corner cutting, are the small mix's.
            assert_eq!(a, b, "episode {i}");
            continue;
        }
        vin_odd += 1;
        assert_eq!(a.0, b.0, "the same map");
        assert!(count(&b) >= count(&a), "episode {i}");
        plain += count(&a);
        sought += count(&b);
    }
    assert!(vin_odd > 30, "{vin_odd} odd episodes on VIN-style worlds");
    assert!(
        sought >= 2 * plain.max(1),
        "{sought} squeezes against {plain} over {vin_odd} episodes"
    );
}

#[test]
fn the_small_mix_lists_small_vin_worlds_four_times_as_often() {
    let count = |mix: &MapMix, n: u32| mix.maps.iter().filter(|&&m| m == (MapKind::Vin, n)).count();
    let (standard, small) = (MapMix::of(MixKind::Standard), MapMix::of(MixKind::Small));
    for n in SMALL_VIN_SIZES {
        assert_eq!(count(&standard, n), 1);
        assert_eq!(count(&small, n), 1 + SMALL_EXTRA_COPIES);
    }
    // Everything else as in the standard mix, every step kept.
    let rest = |mix: &MapMix| {
        mix.maps
            .iter()
            .filter(|&&(k, n)| !(k == MapKind::Vin && SMALL_VIN_SIZES.contains(&n)))
            .copied()
            .collect::<Vec<_>>()
    };
    assert_eq!(rest(&standard), rest(&small));
    assert!(small.samples_per_path.is_none());
    // Small8: the same, eight times.
    let small8 = MapMix::of(MixKind::Small8);
    for n in SMALL_VIN_SIZES {
        assert_eq!(count(&small8, n), 1 + SMALL8_EXTRA_COPIES);
    }
    assert_eq!(rest(&standard), rest(&small8));
    assert_eq!(small8.maps.len(), 50);
    // The office mix: the small one and one office grid of each size after it.
    let offices = MapMix::of(MixKind::Offices);
    let (head, tail) = offices.maps.split_at(small.maps.len());
    assert_eq!(head, &small.maps[..]);
    assert_eq!(tail, OFFICE_SIZES.map(|n| (MapKind::Offices, n)));
    // The cave mix: the small one and one cave of each size after it, every episode on
    // them driven without corner cutting (the MovingAI rule).
    let caves = MapMix::of(MixKind::Caves);
    let (head, tail) = caves.maps.split_at(small.maps.len());
    assert_eq!(head, &small.maps[..]);
    assert_eq!(tail, CAVE_SIZES.map(|n| (MapKind::Caves, n)));
    assert_eq!(rule_for(MapKind::Caves), CornerRule::NoCut);
}

#[test]
fn the_rules_mix_drives_every_other_large_vin_episode_without_corner_cutting() {
    let (rules, small) = (MapMix::of(MixKind::Rules), MapMix::of(MixKind::Small));
    assert_eq!(rules.maps, small.maps);
    let (mut large, mut nocut) = (0, 0);
    for i in 0..200 {
        let (g, rule, t) = episode_setup(&rules, 4, i).unwrap();
        let (g0, rule0, t0) = episode_setup(&small, 4, i).unwrap();
        // The same maps; only the rule of odd episodes on large VIN worlds (and so the
        // task, drawn among the cells reachable under it).
        assert!(g.cells() == g0.cells(), "episode {i}");
        if rule == rule0 {
            assert_eq!((t.start, t.goal), (t0.start, t0.goal), "episode {i}");
        }
        let vin = rule0 == CornerRule::Cut;
        if vin && g.width() > RULES_NOCUT_ABOVE {
            large += 1;
            let want = if i % 2 == 1 {
                CornerRule::NoCut
            } else {
                CornerRule::Cut
            };
            assert_eq!(rule, want, "episode {i}");
            nocut += usize::from(rule == CornerRule::NoCut);
        } else {
            assert_eq!(rule, rule0, "episode {i}");
        }
    }
    assert!(
        large > 20 && nocut > 5,
        "{large} large VIN episodes, {nocut} without cutting"
    );
}

/// A mix of one map kind and side, every sample kept.
fn only(kind: MapKind, side: u32) -> MapMix {
    MapMix {
        maps: vec![(kind, side)],
        samples_per_path: None,
        detour_tries: 0,
        squeeze_tries: 0,
        nocut_vin_above: 0,
    }
}

#[test]
fn long_episodes_are_thinned_to_about_samples_per_path() {
    let every = only(MapKind::Noise, 200);
    let thin = MapMix {
        samples_per_path: Some(10),
        ..every.clone()
    };
    let n = |mix: &MapMix| {
        collect(
            mix,
            3,
            0,
            4,
            16,
            InputKind::Goselo,
            1.0,
            Driving::default(),
            None,
        )
        .len()
    };
    let (all, kept) = (n(&every), n(&thin));
    // Four expert episodes of at least 50 moves each: every step, against ~10 per path.
    assert!(all >= 4 * 50, "{all}");
    assert!((4 * 5..=4 * 11).contains(&kept), "{kept} of {all}");
    assert!(MapMix::of(MixKind::Standard).samples_per_path.is_none());
    assert_eq!("large".parse::<MixKind>(), Ok(MixKind::Large));
    assert!("huge".parse::<MixKind>().is_err());
    assert_eq!("small".parse::<MixKind>(), Ok(MixKind::Small));
    for kind in MixKind::ALL {
        assert_eq!(kind.to_string().parse::<MixKind>(), Ok(kind));
    }
}

#[test]
fn route_guided_episodes_in_either_terrain_give_labelled_samples() {
    let mix = only(MapKind::Offices, 64);
    let input = InputKind::GoseloRule;
    for unknown in [false, true] {
        let driving = Driving {
            route: Some(8),
            unknown,
        };
        let s = collect(&mix, 3, 0, 3, 16, input, 1.0, driving, None);
        assert!(s.len() > 20, "unknown {unknown}: {} samples", s.len());
        assert!(
            s.optimal.iter().all(|&bits| bits != 0),
            "an optimal move each"
        );
        assert_eq!(s.x.len(), s.len() * input.channels() * 16 * 16);
    }
    // A spacing out of range drives no episode.
    let none = Driving {
        route: Some(0),
        unknown: false,
    };
    assert!(collect(&mix, 3, 0, 3, 16, input, 1.0, none, None).is_empty());
}

#[test]
fn samples_round_trip_through_bytes() {
    let mut s = Samples::new(4, goselo::encoder::CHANNELS);
    let mut data = vec![0.0; 6 * 16];
    data[3] = 1.0;
    data[3 * 16 + 5] = 2.5;
    s.push(&data, 1 << 3);
    let mut out = vec![0.0; 6 * 16];
    assert_eq!(s.get(0, false, &mut out), 1 << 3);
    assert_eq!(out[3], 1.0);
    assert!((out[3 * 16 + 5] - 2.5).abs() < 0.01);
    assert_eq!(s.get(0, true, &mut out), 1 << mirror_class(3));
    assert_eq!(out[0], 1.0, "column 3 mirrored to column 0");
}
