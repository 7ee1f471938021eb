//! Training data: GOSELO encodings along trajectories, each labelled with the expert's
//! optimal moves as a set of goal-frame classes (paper III.C labels one best move; with ties
//! between equally short moves a single label would depend on the world orientation, which the
//! goal-aligned encoding hides).
//!
//! Round 0 follows the expert; later rounds follow the network and ask the expert at every
//! step (the paper's self-training, DAgger-style), so that the network learns to recover from
//! its own mistakes. Every episode is reproducible from `(seed, index)`.

use crate::encoder::{is_obstacle_channel, InputKind};
use crate::grid::Grid;
use crate::navigator::Navigator;
use crate::planner::CostField;
use crate::policy::{ExpertPolicy, Policy};

mod mix;
pub use mix::*;

/// Obstacle channels are stored as `round(v * 255)`, visit channels as `round(v * 255 / 4)`.
pub const OBSTACLE_SCALE: f32 = 255.0;
pub const VISIT_SCALE: f32 = 255.0 / crate::encoder::VISIT_CAP;

/// Samples, quantised to bytes.
#[derive(Clone, Debug, Default)]
pub struct Samples {
    pub size: usize,
    /// Channels per sample (the input kind's).
    pub channels: usize,
    pub x: Vec<u8>,
    /// Per sample, the optimal goal-frame classes as bits (bit `k` = class `k`).
    pub optimal: Vec<u8>,
}

impl Samples {
    pub fn new(size: usize, channels: usize) -> Self {
        Samples {
            size,
            channels,
            x: Vec::new(),
            optimal: Vec::new(),
        }
    }

    pub fn len(&self) -> usize {
        self.optimal.len()
    }

    pub fn is_empty(&self) -> bool {
        self.optimal.is_empty()
    }

    fn plane(&self) -> usize {
        self.size * self.size
    }

    /// Adds one encoding with its optimal classes (bits, see [`optimal_classes`]).
    pub fn push(&mut self, data: &[f32], optimal: u8) {
        let p = self.plane();
        for (c, chunk) in data.chunks(p).enumerate() {
            let scale = if is_obstacle_channel(c) {
                OBSTACLE_SCALE
            } else {
                VISIT_SCALE
            };
            self.x.extend(
                chunk
                    .iter()
                    .map(|&v| (v * scale).round().clamp(0.0, 255.0) as u8),
            );
        }
        self.optimal.push(optimal);
    }

    pub fn extend(&mut self, other: Samples) {
        self.x.extend(other.x);
        self.optimal.extend(other.optimal);
    }

    /// Sample `i` as floats into `out`, mirrored left-right when `mirror`; returns its optimal
    /// classes (mirrored too: goal-frame class `k` becomes `(4 - k) mod 8`).
    pub fn get(&self, i: usize, mirror: bool, out: &mut [f32]) -> u8 {
        let (s, p) = (self.size, self.plane());
        let per = self.channels * p;
        let src = &self.x[i * per..(i + 1) * per];
        for c in 0..self.channels {
            let scale = if is_obstacle_channel(c) {
                OBSTACLE_SCALE
            } else {
                VISIT_SCALE
            };
            for r in 0..s {
                for j in 0..s {
                    let sj = if mirror { s - 1 - j } else { j };
                    out[c * p + r * s + j] = src[c * p + r * s + sj] as f32 / scale;
                }
            }
        }
        let bits = self.optimal[i];
        if mirror {
            mirror_bits(bits)
        } else {
            bits
        }
    }
}

/// Mirrored class: E↔W, SE↔SW, NE↔NW.
pub fn mirror_class(k: usize) -> usize {
    (12 - k) % 8
}

/// A set of classes (bits) mirrored class by class.
pub fn mirror_bits(bits: u8) -> u8 {
    (0..8)
        .filter(|k| bits & (1 << k) != 0)
        .fold(0, |m, k| m | 1 << mirror_class(k))
}

/// The label at `at`: the optimal moves (ties within 1e-9) as goal-frame classes, bit `k` for
/// class `k`.
pub fn optimal_classes(
    field: &CostField,
    grid: &Grid,
    at: crate::grid::Cell,
    frame: &crate::encoder::Frame,
) -> u8 {
    classes(&field.optimal_moves(grid, at), frame)
}

/// How the robot drives in the episodes [`collect`] records.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Driving {
    /// Route-guided with this waypoint spacing ([`crate::route`]); `None`: the pure mode.
    pub route: Option<u32>,
    /// Unknown terrain: the robot sees with its laser and the expert plans on what it has
    /// seen, as [`ExpertPolicy`] does there.
    pub unknown: bool,
}

impl Driving {
    /// "known" or "unknown", the terrain driven in (training's progress lines).
    pub fn terrain(self) -> &'static str {
        if self.unknown {
            "unknown"
        } else {
            "known"
        }
    }
}

/// Samples of `episodes` episodes starting at `first`, following `make_policy()` (the expert
/// when `None`) for at most `budget` times the optimal number of moves (at least twice in
/// unknown terrain, where the way is found as it is seen), labelled by the expert; the
/// encodings are those of `input` at side `size`. The label is the expert's toward the cell
/// the encoding is built toward (the goal, or route-guided the current waypoint), on the map
/// the robot knows as the decision was made.
#[allow(clippy::too_many_arguments)]
pub fn collect(
    mix: &MapMix,
    seed: u64,
    first: u64,
    episodes: u64,
    size: usize,
    input: InputKind,
    budget: f64,
    driving: Driving,
    mut make_policy: Option<&mut dyn FnMut() -> Box<dyn Policy>>,
) -> Samples {
    let mut out = Samples::new(size, input.channels());
    let budget = if driving.unknown {
        budget.max(2.0)
    } else {
        budget
    };
    for index in first..first + episodes {
        let Some((grid, rule, task)) = episode_setup(mix, seed, index) else {
            continue;
        };
        let field = CostField::new(&grid, task.goal, rule);
        let Some(path) = field.path(&grid, task.start) else {
            continue;
        };
        let policy: Box<dyn Policy> = match make_policy.as_mut() {
            Some(f) => f(),
            None => Box::new(ExpertPolicy::new()),
        };
        let learner = make_policy.is_some();
        let Ok(mut nav) = Navigator::new(grid.clone(), task.start, task.goal, rule, policy, size)
        else {
            continue;
        };
        if nav.set_route(driving.route).is_err() {
            continue;
        }
        nav.set_unknown_terrain(driving.unknown);
        nav.keep_encoding_as(input);
        let max_steps = ((path.len() - 1) as f64 * budget).ceil() as u64;
        // Long episodes keep every `stride`-th step, so that big maps do not crowd out the rest.
        let stride = mix
            .samples_per_path
            .map_or(1, |k| (path.len() - 1).div_ceil(k.max(1)).max(1)) as u64;
        let pure = driving == Driving::default();
        for step in 0..max_steps {
            let at = nav.agent();
            if at == task.goal {
                break;
            }
            // What the step will see and drive to: the scan it begins with, the route after it.
            nav.look();
            let target = nav.update_route();
            // The pure mode's label comes from the one field to the goal; otherwise from a
            // search toward the target on the known map that stops at the robot's cell, whose
            // optimal moves are exact there (they lead to cells settled before it).
            let toward;
            let label = if pure {
                &field
            } else {
                toward = CostField::until(nav.grid(), target, rule, at);
                &toward
            };
            let optimal = label.optimal_moves(nav.grid(), at);
            let best = label.best_move(nav.grid(), at);
            nav.step();
            // The encoding the policy saw at `at` (the visit there already counted).
            let Some(enc) = nav.last_encoding() else {
                break;
            };
            if step % stride == 0 && optimal.iter().any(|&o| o) {
                out.push(&enc.data, classes(&optimal, &enc.frame));
            }
            // The expert's own episodes end where it left its path (in unknown terrain it
            // bumps into walls it has not seen: its episodes go on).
            if !learner
                && !driving.unknown
                && Some(nav.agent()) != best.and_then(|d| grid.neighbour(at, d))
            {
                break;
            }
        }
    }
    out
}

/// Optimal moves (by direction index) as goal-frame classes, bit `k` for class `k`.
fn classes(optimal: &[bool; 8], frame: &crate::encoder::Frame) -> u8 {
    crate::grid::Dir::ALL
        .into_iter()
        .filter(|d| optimal[d.index()])
        .fold(0, |m, d| m | 1 << frame.class_of(d))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::encoder::Frame;
    use crate::generate::MapKind;
    use crate::grid::CornerRule;
    use crate::grid::{Cell, Dir};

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
            crate::scenarios::detour(optimal, t.start.octile(t.goal))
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
        let count = |setup: &(Grid, CornerRule, crate::scenarios::Task)| {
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
        let count =
            |mix: &MapMix, n: u32| mix.maps.iter().filter(|&&m| m == (MapKind::Vin, n)).count();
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
        let mut s = Samples::new(4, crate::encoder::CHANNELS);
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
}
