//! The native API under seeded random input: the file parsers and a navigator's calls give
//! a value or an error, never a panic or a hang, and keep their invariants. (Its first run
//! found two: a brush radius of `u32::MAX` looped over 2^66 cells, and a CNN made for 32-cell
//! inputs panicked in burn on a navigator that encoded 8 cells.)
use goselo::formats::{
    grid_from_rgba, parse_movingai_map, parse_movingai_scen, write_movingai_map,
};
use goselo::model::CnnPolicy;
use goselo::vin::VinPolicy;
use goselo::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const MAP: &str = "type octile\nheight 4\nwidth 5\nmap\n@@@@@\n@..T@\n@.S.@\n@@@@@\n";
const SCEN: &str = "version 1\n0\tm.map\t5\t4\t1\t1\t2\t2\t1.41421356\n";

/// `s` with a few characters deleted, inserted, replaced or a stretch repeated.
fn mutate(r: &mut ChaCha8Rng, s: &str) -> String {
    let mut b: Vec<char> = s.chars().collect();
    for _ in 0..r.random_range(1..6) {
        let pool = [
            '@', '.', '\n', '\t', '-', '9', '0', 'x', ' ', '\u{e9}', 'e', '1',
        ];
        match r.random_range(0..4) {
            0 if !b.is_empty() => {
                let i = r.random_range(0..b.len());
                b.remove(i);
            }
            1 => {
                let i = r.random_range(0..=b.len());
                b.insert(i, pool[r.random_range(0..pool.len())]);
            }
            2 if !b.is_empty() => {
                let i = r.random_range(0..b.len());
                b[i] = pool[r.random_range(0..pool.len())];
            }
            _ => {
                let i = r.random_range(0..=b.len());
                let j = r.random_range(i..=b.len());
                let seg: Vec<char> = b[i..j].to_vec();
                b.splice(i..i, seg);
            }
        }
    }
    b.into_iter().collect()
}

#[test]
fn the_parsers_take_any_text_and_a_map_they_read_writes_back_the_same() {
    let mut r = ChaCha8Rng::seed_from_u64(1);
    for _ in 0..50_000 {
        let t = mutate(&mut r, MAP);
        if let Ok(g) = parse_movingai_map(&t) {
            let again = parse_movingai_map(&write_movingai_map(&g)).unwrap();
            assert_eq!(
                (again.width(), again.height()),
                (g.width(), g.height()),
                "{t:?}"
            );
            assert_eq!(again.cells(), g.cells(), "{t:?}");
        }
        let t = mutate(&mut r, SCEN);
        if let Ok(scenarios) = parse_movingai_scen(&t) {
            assert!(!scenarios.is_empty() || t.lines().count() <= 1, "{t:?}");
        }
    }
    for _ in 0..2000 {
        let w = r.random_range(0..6);
        let h = r.random_range(0..6);
        let n = r.random_range(0..(w * h * 4 + 6) as usize);
        let px: Vec<u8> = (0..n).map(|_| r.random()).collect();
        let _ = grid_from_rgba(w, h, &px);
    }
}

/// A cell in or just outside a `w` × `h` map, now and then at the far end of `u32`.
fn cell(r: &mut ChaCha8Rng, w: u32, h: u32) -> Cell {
    if r.random_bool(0.05) {
        return Cell {
            x: [0, u32::MAX, u32::MAX - 1][r.random_range(0..3)],
            y: [0, u32::MAX][r.random_range(0..2)],
        };
    }
    Cell {
        x: r.random_range(0..w + 3),
        y: r.random_range(0..h + 3),
    }
}

/// Policy `k` of the four the page offers: expert, greedy, the shipped CNN, the shipped VIN.
fn policy(k: u64) -> Box<dyn Policy> {
    match k {
        0 => Box::new(ExpertPolicy::new()),
        1 => Box::new(GreedyPolicy),
        2 => Box::new(CnnPolicy::shipped().unwrap()),
        _ => Box::new(VinPolicy::shipped().unwrap()),
    }
}

#[test]
fn a_navigator_takes_any_sequence_of_calls() {
    for seed in 0..3000u64 {
        let mut r = ChaCha8Rng::seed_from_u64(seed);
        let w = r.random_range(1..30);
        let h = r.random_range(1..30);
        let blocked: Vec<bool> = (0..w * h).map(|_| r.random_bool(0.3)).collect();
        let Ok(mut g) = Grid::from_cells(w, h, blocked) else {
            continue;
        };
        let s = cell(&mut r, w, h);
        let goal = cell(&mut r, w, h);
        if g.contains(s) {
            g.set_blocked(s, false);
        }
        if g.contains(goal) {
            g.set_blocked(goal, false);
        }
        // Mostly a side the shipped CNN takes (25 to 32), now and then one it refuses.
        let size = [1usize, 8, 25, 32, 32, 32][r.random_range(0..6)];
        let pol = policy(seed % 4);
        let Ok(mut nav) = Navigator::new(
            g,
            s,
            goal,
            if r.random_bool(0.5) {
                CornerRule::Cut
            } else {
                CornerRule::NoCut
            },
            pol,
            size,
        ) else {
            continue;
        };
        for _ in 0..120 {
            match r.random_range(0..15) {
                0 => {
                    let c = cell(&mut r, w, h);
                    let _ = nav.set_cell(c, r.random_bool(0.5));
                }
                1 => {
                    let c = cell(&mut r, w, h);
                    let _ = nav.paint(
                        c,
                        if r.random_bool(0.05) {
                            u32::MAX
                        } else {
                            r.random_range(0..8)
                        },
                        r.random_bool(0.5),
                    );
                }
                2 => {
                    let c = cell(&mut r, w, h);
                    let _ = nav.set_goal(c);
                }
                3 => {
                    let c = cell(&mut r, w, h);
                    let _ = nav.set_robot(c);
                }
                4 => {
                    let a = cell(&mut r, w, h);
                    let b = cell(&mut r, w, h);
                    let _ = nav.set_task(a, b);
                }
                5 => {
                    let _ = nav.random_goal(r.random());
                }
                6 => {
                    let n = r.random_range(0..6);
                    let p: Vec<Cell> = (0..n).map(|_| cell(&mut r, w, h)).collect();
                    let k: Option<Vec<u8>> = if r.random_bool(0.5) {
                        Some(
                            (0..r.random_range(0..(w * h + 2) as usize))
                                .map(|_| r.random_range(0..4))
                                .collect(),
                        )
                    } else {
                        None
                    };
                    let _ = nav.resume(&p, k.as_deref());
                }
                7 => nav.set_rule(if r.random_bool(0.5) {
                    CornerRule::Cut
                } else {
                    CornerRule::NoCut
                }),
                8 => nav.set_unknown_terrain(r.random_bool(0.5)),
                9 => nav.new_episode(),
                10 => {
                    let before = nav.policy_name();
                    if nav.set_policy(policy(r.random_range(0..4))).is_err() {
                        assert_eq!(nav.policy_name(), before, "seed {seed}");
                    }
                }
                11 => {
                    let _ = nav.goal_reachable();
                    let _ = nav.laser_fan();
                    let _ = nav.known();
                    let _ = nav.encode_now();
                }
                _ => {
                    let _ = nav.step();
                }
            }
            let (agent, goal) = (nav.agent(), nav.goal());
            assert!(
                nav.truth().is_free(agent),
                "seed {seed}: robot on {agent:?}"
            );
            assert!(nav.truth().is_free(goal), "seed {seed}: goal on {goal:?}");
            assert_eq!(nav.path().last(), Some(&agent), "seed {seed}");
        }
    }
}
