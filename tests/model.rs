//! The shipped network: it loads, its mirror averaging is exact, and a route-guided episode
//! is the one recorded for wasm to repeat.
#![cfg(not(target_arch = "wasm32"))]

mod common;

use goselo::encoder::mirror_class;
use goselo::model::{shipped, shipped_config};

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

/// Mirror averaging makes the network exactly mirror-equivariant: on a world mirrored about the
/// line from the agent to the goal, its class scores are the mirrored ones.
#[test]
fn mirror_averaging_is_mirror_equivariant() {
    use goselo::model::CnnPolicy;
    use goselo::{Cell, Dir, Encoder, Grid};
    let (w, h) = (21u32, 24u32);
    let grid = goselo::generate::generate(goselo::generate::MapKind::Noise, w, h, 3).unwrap();
    let mut mirrored = Grid::new(w, h).unwrap();
    for y in 0..h {
        for x in 0..w {
            mirrored.set_blocked(Cell::new(w - 1 - x, y), grid.is_blocked(Cell::new(x, y)));
        }
    }
    let (agent, goal) = (Cell::new(10, 20), Cell::new(10, 3));
    let mut grid = grid;
    for g in [&mut grid, &mut mirrored] {
        g.set_blocked(agent, false);
        g.set_blocked(goal, false);
    }
    let visits = vec![0; grid.len()];
    let enc = |g: &Grid| {
        Encoder::new(g, &visits, 32).unwrap().encode_as(
            goselo::model::SHIPPED_INPUT,
            agent,
            goal,
            Dir::N,
            goselo::grid::CornerRule::Cut,
        )
    };
    let (a, b) = (enc(&grid), enc(&mirrored));
    assert_ne!(a.data, b.data, "the map is not symmetric");
    let policy = CnnPolicy::shipped().unwrap();
    let (la, lb) = (policy.logits(&a), policy.logits(&b));
    for k in 0..8 {
        assert!(
            (la[k] - lb[mirror_class(k)]).abs() < 1e-4,
            "class {k}: {la:?} vs {lb:?}"
        );
    }
    let plain = CnnPolicy::shipped().unwrap().with_mirror_average(false);
    let pa = plain.logits(&a);
    assert!(
        (0..8).any(|k| (pa[k] - la[k]).abs() > 1e-4),
        "averaging changes the scores"
    );
}

#[test]
fn a_route_guided_episode_is_the_one_recorded_for_wasm_to_repeat() {
    let (status, steps, print) = common::route_episode();
    assert_eq!((status, steps, print), common::ROUTE_EPISODE, "{print:#x}");
    assert!(steps > 32, "a task of some length: {steps} steps");
}
