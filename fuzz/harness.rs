//! What each fuzz target does with its input, shared by the libFuzzer targets
//! (`fuzz/fuzz_targets/`, run by `scripts/fuzz.sh`) and by the ordinary test suite, which runs
//! the committed corpus and every crash found so far through the same functions
//! (`tests/fuzz_corpus.rs`). A function panics exactly when an input breaks a rule: a parser
//! that panics instead of returning its error, an error without a reason, a navigator whose
//! invariants do not hold after a call.

use goselo::card;
use goselo::formats::{self, FormatError};
use goselo::generate::{generate, MapKind};
use goselo::grid::{Cell, CornerRule, MAX_SIDE};
use goselo::model::{shipped_config, Cpu, GoseloNet, GoseloNetConfig};
use goselo::navigator::{Navigator, Status};
use goselo::policy::{ExpertPolicy, GreedyPolicy, Policy};
use goselo::vin::{Vin, VinConfig};

/// What a target does with one input.
pub type Target = fn(&[u8]);

/// The targets, by name: the fuzz target's name, the corpus folder's and the test's.
pub const TARGETS: [(&str, Target); 6] = [
    ("movingai_map", movingai_map),
    ("movingai_scen", movingai_scen),
    ("rgba_grid", rgba_grid),
    ("weights", weights),
    ("card", card_text),
    ("navigator", navigator),
];

/// An error names its line (1-based, or 0 for the whole input) within the text, and a reason.
fn check_error(e: &FormatError, text: &str) {
    assert!(!e.reason.is_empty(), "an error without a reason: {e:?}");
    assert!(
        e.line <= text.lines().count() + 1,
        "line {} of {} lines: {e}",
        e.line,
        text.lines().count()
    );
}

/// A MovingAI `.map` text: a grid of the size its header gives, or an error with the line.
pub fn movingai_map(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    match formats::parse_movingai_map(&text) {
        Ok(g) => {
            assert!(
                g.width() >= 1
                    && g.height() >= 1
                    && g.width() <= MAX_SIDE
                    && g.height() <= MAX_SIDE
            );
            assert_eq!(g.cells().len(), (g.width() * g.height()) as usize);
            // What the writer writes, the parser reads back as the same grid.
            let again = formats::parse_movingai_map(&formats::write_movingai_map(&g))
                .expect("its own text");
            assert_eq!(again.cells(), g.cells());
        }
        Err(e) => check_error(&e, &text),
    }
}

/// A MovingAI `.scen` text: scenarios inside the map size each names, or an error with the line.
pub fn movingai_scen(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    match formats::parse_movingai_scen(&text) {
        Ok(scens) => {
            for s in scens {
                for c in [s.start, s.goal] {
                    assert!(
                        c.x < s.width && c.y < s.height,
                        "{c:?} outside {}x{}",
                        s.width,
                        s.height
                    );
                }
                assert!(s.optimal.is_finite() && s.optimal >= 0.0, "{}", s.optimal);
            }
        }
        Err(e) => check_error(&e, &text),
    }
}

/// RGBA pixels (the first four bytes: width and height, one byte pair each): a grid of that
/// size, or an error that says why.
pub fn rgba_grid(data: &[u8]) {
    let Some((head, rgba)) = data.split_first_chunk::<4>() else {
        return;
    };
    let w = u32::from(u16::from_le_bytes([head[0], head[1]]));
    let h = u32::from(u16::from_le_bytes([head[2], head[3]]));
    match formats::grid_from_rgba(w, h, rgba) {
        Ok(g) => {
            assert_eq!((g.width(), g.height()), (w, h));
            assert_eq!(rgba.len(), 4 * (w * h) as usize);
        }
        Err(e) => assert!(!e.reason.is_empty(), "{e:?}"),
    }
}

/// A GOSELO network of one channel a layer: its record is a few hundred bytes, so that the
/// fuzzer reaches every part of a record (the shipped one is 326 KB).
pub fn tiny_config() -> GoseloNetConfig {
    GoseloNetConfig::new()
        .with_in_channels(6)
        .with_channels([1, 1, 1])
        .with_hidden(1)
}

/// A weights record, read as the tiny network's, the shipped CNN's and VIN's: a network or
/// an error, never a panic; a record read is written back to the same values.
pub fn weights(data: &[u8]) {
    let device = Default::default();
    for config in [tiny_config(), shipped_config()] {
        if let Ok(net) = GoseloNet::<Cpu>::from_bytes(&config, data, &device) {
            let again = GoseloNet::<Cpu>::from_bytes(&config, &net.to_bytes(), &device)
                .expect("its own record");
            assert_eq!(again.to_bytes(), net.to_bytes());
        }
    }
    let _ = Vin::<Cpu>::from_bytes(&VinConfig::new(), data, &device);
}

/// A training card and weights (the card's text up to the first zero byte, the weights
/// after it), as the page's `setWeights` takes them: a network or an error with a reason.
pub fn card_text(data: &[u8]) {
    let (card, bytes) = match data.iter().position(|&b| b == 0) {
        Some(i) => (&data[..i], &data[i + 1..]),
        None => (data, &[][..]),
    };
    let text = String::from_utf8_lossy(card);
    if let Err(e) = card::card_network(&text) {
        assert!(!e.to_string().is_empty());
    }
    if let Err(e) = card::user_network(bytes, Some(&text), 32) {
        assert!(!e.to_string().is_empty());
    }
}

/// Reads the input a byte at a time, zeros once it runs out.
struct Bytes<'a>(&'a [u8]);

impl Bytes<'_> {
    fn byte(&mut self) -> u8 {
        let (&b, rest) = self.0.split_first().unwrap_or((&0, &[]));
        self.0 = rest;
        b
    }
    fn done(&self) -> bool {
        self.0.is_empty()
    }
}

/// A policy of the cheap ones (the CNN's decisions cost a millisecond; the fuzzer wants many).
fn policy(k: u8) -> Box<dyn Policy> {
    match k % 2 {
        0 => Box::new(GreedyPolicy),
        _ => Box::new(ExpertPolicy::new()),
    }
}

/// A navigator driven by an arbitrary sequence of calls (edits, steps, goal and robot moves,
/// policy, corner rule, unknown terrain, route on and off, resume), its invariants checked
/// after each: the robot on a free cell of the true map at the end of its path, one visit
/// for each step of the episode (the cell it was taken from: the path less its last cell),
/// the status consistent with the robot and the goal, and after a step with the goal's
/// reachability.
pub fn navigator(data: &[u8]) {
    let mut b = Bytes(data);
    let side = 4 + u32::from(b.byte() % 44);
    let kind = MapKind::ALL[usize::from(b.byte()) % MapKind::ALL.len()];
    let Ok(grid) = generate(kind, side, side, u64::from(b.byte())) else {
        return;
    };
    let Some((start, goal)) = goselo::scenarios::far_pair(&grid, CornerRule::NoCut) else {
        return;
    };
    let mut nav = Navigator::new(grid, start, goal, CornerRule::NoCut, policy(b.byte()), 16)
        .expect("a free start and goal");
    let cell = |b: &mut Bytes| {
        Cell::new(
            u32::from(b.byte()) % (side + 2),
            u32::from(b.byte()) % (side + 2),
        )
    };
    let mut calls = 0;
    while !b.done() && calls < 200 {
        calls += 1;
        match b.byte() % 12 {
            0..=3 => {
                for _ in 0..1 + b.byte() % 8 {
                    nav.step();
                }
                // The status is the last step's: an edit counts from the next step on.
                if matches!(nav.status(), Status::Moving | Status::NoPath) {
                    let reachable = nav.goal_reachable();
                    assert_eq!(
                        nav.status() == Status::Moving,
                        reachable,
                        "{:?}",
                        nav.status()
                    );
                }
            }
            4 => {
                let c = cell(&mut b);
                let _ = nav.set_cell(c, b.byte() % 2 == 0);
            }
            5 => {
                let c = cell(&mut b);
                let _ = nav.paint(c, u32::from(b.byte() % 4), b.byte() % 2 == 0);
            }
            6 => {
                let _ = nav.set_goal(cell(&mut b));
            }
            7 => {
                let _ = nav.set_robot(cell(&mut b));
            }
            8 => nav
                .set_policy(policy(b.byte()))
                .expect("the cheap policies take any side"),
            9 => nav.set_rule(CornerRule::ALL[usize::from(b.byte()) % 2]),
            10 => nav.set_unknown_terrain(b.byte() % 2 == 0),
            _ => {
                let spacing = b.byte();
                let _ = nav.set_route((spacing % 3 != 0).then_some(u32::from(spacing)));
            }
        }
        check(&mut nav);
    }
}

fn check(nav: &mut Navigator) {
    let a = nav.agent();
    assert!(
        nav.truth().contains(a) && !nav.truth().is_blocked(a),
        "robot on {a:?}, not a free cell"
    );
    assert_eq!(
        nav.path().last(),
        Some(&a),
        "the path ends where the robot is"
    );
    let visits: u64 = nav.visits().iter().map(|&v| u64::from(v)).sum();
    assert_eq!(visits, nav.steps(), "visits: one per step of the episode");
    assert_eq!(
        nav.path().len() as u64,
        nav.steps() + 1,
        "the path: the start and a cell a step"
    );
    match nav.status() {
        Status::Arrived => assert_eq!(a, nav.goal()),
        _ => assert_ne!(a, nav.goal(), "{:?} on the goal", nav.status()),
    }
    let _ = nav.update_route();
    assert!(nav.truth().contains(nav.target()));
}
