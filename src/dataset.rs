//! Training data: GOSELO encodings along trajectories, each labelled with the expert's
//! optimal moves as a set of goal-frame classes (paper III.C labels one best move; with ties
//! between equally short moves a single label would depend on the world orientation, which the
//! goal-aligned encoding hides).
//!
//! Round 0 follows the expert; later rounds follow the network and ask the expert at every
//! step (the paper's self-training, DAgger-style), so that the network learns to recover from
//! its own mistakes. Every episode is reproducible from `(seed, index)`.

use crate::encoder::{is_obstacle_channel, InputKind};
use crate::generate::{generate, rng, MapKind};
use crate::grid::{CornerRule, Grid};
use crate::names;
use crate::navigator::Navigator;
use crate::planner::CostField;
use crate::policy::{ExpertPolicy, Policy};
use crate::scenarios::random_task;
use rand::Rng;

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

/// The kinds and sizes of maps episodes are drawn from.
#[derive(Clone, Debug)]
pub struct MapMix {
    pub maps: Vec<(MapKind, u32)>,
    /// Keep about this many samples per optimal path (every k-th step of a long episode, twice
    /// as many when the learner takes twice as long); `None` keeps every step.
    pub samples_per_path: Option<usize>,
    /// When above 0, every other episode's task is the one, of this many drawn, whose optimal
    /// path is longest against the straight line ([`MixKind::Detours`]); 0 draws one task.
    pub detour_tries: usize,
    /// When above 0, every other episode on a corner-cutting map takes the task, of this many
    /// drawn, whose optimal path [squeezes](Grid::squeezes) most often between two walls (the
    /// first drawn when none squeezes more; [`MixKind::Squeezes`]); 0 draws one task.
    pub squeeze_tries: usize,
    /// When above 0, every other episode on a VIN-style world larger than this many cells a
    /// side drives without corner cutting ([`MixKind::Rules`]); 0 keeps [`rule_for`].
    pub nocut_vin_above: u32,
}

/// The VIN-style world sizes [`MixKind::Small`] draws more often.
pub const SMALL_VIN_SIZES: [u32; 4] = [12, 16, 20, 28];

/// How many more times [`MixKind::Small`] lists each of [`SMALL_VIN_SIZES`].
pub const SMALL_EXTRA_COPIES: usize = 3;

/// The named training mixes (`goselo train --mix`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum MixKind {
    /// VIN-style worlds 8²–128², rooms and noise 24²–128², mazes 32² and 64²: the GOSELO
    /// weights' mix until the small mix replaced it, and the CNN baselines' a while longer.
    Standard,
    /// Standard plus mazes of 128², caves of 48²–384² and rooms and noise of 256² and 512²
    /// (MovingAI-sized maps), long episodes kept at about 100 samples per path. Measured in
    /// weights/README.md: no better on the MovingAI maps, slightly worse on VIN-style worlds.
    Large,
    /// Standard with VIN-style worlds of 12²–28² four times as often: in the standard mix
    /// they give about 4 % of the expert samples (their episodes are short), so the sizes the
    /// VIN benchmark scores are the ones the network saw least. The shipped weights' mix, run
    /// with 34/22 of the standard mix's episode counts (the standard mix lists 22 maps, this
    /// one 34), so that the other maps keep their number of samples.
    #[default]
    Small,
    /// Small plus office grids ([`MapKind::Offices`]: rooms of 5–11 cells, one-cell doors) of
    /// [`OFFICE_SIZES`], where a far goal leaves the robot's own room under a pixel of the
    /// GOSELO crops. Tried for the MovingAI room maps (weights/README.md).
    Offices,
    /// Small's maps, with every other episode's task the one of [`DETOUR_TRIES`] drawn whose
    /// optimal path strays farthest from the straight line: in the small mix about three in
    /// four expert samples lie on ways within 1.25 times the straight line, where the MovingAI
    /// scenarios are lost beyond it. Tried in weights/README.md.
    Detours,
    /// Small's maps, with every other episode on a VIN-style world given the task, of
    /// [`SQUEEZE_TRIES`] drawn, whose optimal path squeezes most often diagonally between two
    /// walls: 14 % of the 16² test worlds' expert paths squeeze, and they held most of the 16²
    /// misses (weights/README.md, "Where the misses lie"). Tried in weights/README.md.
    Squeezes,
    /// Standard with VIN-style worlds of 12²–28² eight times as often
    /// ([`SMALL8_EXTRA_COPIES`]): the small mix's four times took 16² from 98.7 to 99.0, 98.0
    /// to 99.1 and 97.9 to 99.5 % on three test seeds, and those worlds still give about 3 %
    /// of its expert samples. Run with 50/22 of the standard mix's episode counts, so that the
    /// other maps keep their number of samples. Tried in weights/README.md.
    Small8,
    /// Small's maps, with every other episode on a VIN-style world larger than
    /// [`RULES_NOCUT_ABOVE`]² driven without corner cutting: for the `goselo-rule` input, which
    /// tells the network the rule, so that the no-cut rule is not learnt from rooms, noise
    /// and mazes alone (the VIN benchmark's sizes keep corner cutting). Tried in
    /// weights/README.md.
    Rules,
}

/// VIN-style worlds of [`MixKind::Rules`] larger than this side drive every other episode
/// without corner cutting (the VIN benchmark scores 16² and 28² with it).
pub const RULES_NOCUT_ABOVE: u32 = 28;

/// How many more times [`MixKind::Small8`] lists each of [`SMALL_VIN_SIZES`].
pub const SMALL8_EXTRA_COPIES: usize = 7;

/// Tasks drawn per squeeze-seeking episode of [`MixKind::Squeezes`].
pub const SQUEEZE_TRIES: usize = 4;

/// Tasks drawn per detour-seeking episode of [`MixKind::Detours`].
pub const DETOUR_TRIES: usize = 8;

/// The office-grid sizes [`MixKind::Offices`] adds.
pub const OFFICE_SIZES: [u32; 3] = [64, 128, 256];

impl MixKind {
    pub const ALL: [MixKind; 8] = [
        MixKind::Small,
        MixKind::Standard,
        MixKind::Large,
        MixKind::Offices,
        MixKind::Detours,
        MixKind::Squeezes,
        MixKind::Small8,
        MixKind::Rules,
    ];

    /// The name `goselo train --mix` takes.
    pub fn name(self) -> &'static str {
        match self {
            MixKind::Standard => "standard",
            MixKind::Large => "large",
            MixKind::Small => "small",
            MixKind::Offices => "offices",
            MixKind::Detours => "detours",
            MixKind::Squeezes => "squeezes",
            MixKind::Small8 => "small8",
            MixKind::Rules => "rules",
        }
    }
}

impl std::fmt::Display for MixKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for MixKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        names::parse("mix", s, &MixKind::ALL, MixKind::name)
    }
}

impl MapMix {
    pub fn of(kind: MixKind) -> Self {
        let mut maps = Vec::new();
        for n in [8, 12, 16, 20, 28, 32, 48, 64, 96, 128] {
            maps.push((MapKind::Vin, n));
        }
        for n in [24, 48, 64, 96, 128] {
            maps.push((MapKind::Rooms, n));
            maps.push((MapKind::Noise, n));
        }
        for n in [32, 64] {
            maps.push((MapKind::Maze, n));
        }
        if matches!(
            kind,
            MixKind::Small
                | MixKind::Offices
                | MixKind::Detours
                | MixKind::Squeezes
                | MixKind::Small8
                | MixKind::Rules
        ) {
            let copies = if kind == MixKind::Small8 {
                SMALL8_EXTRA_COPIES
            } else {
                SMALL_EXTRA_COPIES
            };
            for _ in 0..copies {
                for n in SMALL_VIN_SIZES {
                    maps.push((MapKind::Vin, n));
                }
            }
        }
        if kind == MixKind::Offices {
            for n in OFFICE_SIZES {
                maps.push((MapKind::Offices, n));
            }
        }
        if kind != MixKind::Large {
            return MapMix {
                maps,
                samples_per_path: None,
                detour_tries: if kind == MixKind::Detours {
                    DETOUR_TRIES
                } else {
                    0
                },
                squeeze_tries: if kind == MixKind::Squeezes {
                    SQUEEZE_TRIES
                } else {
                    0
                },
                nocut_vin_above: if kind == MixKind::Rules {
                    RULES_NOCUT_ABOVE
                } else {
                    0
                },
            };
        }
        maps.push((MapKind::Maze, 128));
        for n in [48, 96, 192, 384] {
            maps.push((MapKind::Caves, n));
        }
        for n in [256, 512] {
            maps.push((MapKind::Rooms, n));
            maps.push((MapKind::Noise, n));
        }
        MapMix {
            maps,
            samples_per_path: Some(100),
            detour_tries: 0,
            squeeze_tries: 0,
            nocut_vin_above: 0,
        }
    }
}

impl Default for MapMix {
    fn default() -> Self {
        MapMix::of(MixKind::default())
    }
}

/// The corner rule an episode on `kind` uses: VIN worlds cut corners (VIN's rule), the others
/// do not (the MovingAI rule).
pub fn rule_for(kind: MapKind) -> CornerRule {
    if kind == MapKind::Vin {
        CornerRule::Cut
    } else {
        CornerRule::NoCut
    }
}

/// The map and task of episode `index` of `seed`.
pub fn episode_setup(
    mix: &MapMix,
    seed: u64,
    index: u64,
) -> Option<(Grid, CornerRule, crate::scenarios::Task)> {
    let mut r = rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ index);
    let (kind, n) = mix.maps[r.random_range(0..mix.maps.len())];
    let grid = generate(kind, n, n, r.random()).ok()?;
    let rule = if mix.nocut_vin_above > 0
        && kind == MapKind::Vin
        && n > mix.nocut_vin_above
        && index % 2 == 1
    {
        CornerRule::NoCut
    } else {
        rule_for(kind)
    };
    let min_distance = (n as f64 / 4.0).max(2.0);
    let task = if mix.detour_tries > 0 && index % 2 == 1 {
        let detour = |t: &crate::scenarios::Task| {
            let optimal = crate::planner::CostField::new(&grid, t.goal, rule).distance(t.start);
            crate::scenarios::detour(optimal, t.start.octile(t.goal))
        };
        (0..mix.detour_tries)
            .filter_map(|_| random_task(&grid, rule, min_distance, &mut r))
            .map(|t| (detour(&t), t))
            .max_by(|a, b| a.0.total_cmp(&b.0))
            .map(|(_, t)| t)?
    } else if mix.squeeze_tries > 0 && index % 2 == 1 && rule == CornerRule::Cut {
        let squeezes = |t: &crate::scenarios::Task| {
            CostField::new(&grid, t.goal, rule)
                .path(&grid, t.start)
                .map_or(0, |p| grid.squeezes_along(&p))
        };
        // The first of the most squeezing (`max_by_key` would keep the last).
        (0..mix.squeeze_tries)
            .filter_map(|_| random_task(&grid, rule, min_distance, &mut r))
            .map(|t| (squeezes(&t), t))
            .reduce(|best, next| if next.0 > best.0 { next } else { best })
            .map(|(_, t)| t)?
    } else {
        random_task(&grid, rule, min_distance, &mut r)?
    };
    Some((grid, rule, task))
}

/// The label at `at`: the optimal moves (ties within 1e-9) as goal-frame classes, bit `k` for
/// class `k`.
pub fn optimal_classes(
    field: &CostField,
    grid: &Grid,
    at: crate::grid::Cell,
    frame: &crate::encoder::Frame,
) -> u8 {
    let optimal = field.optimal_moves(grid, at);
    crate::grid::Dir::ALL
        .into_iter()
        .filter(|d| optimal[d.index()])
        .fold(0, |m, d| m | 1 << frame.class_of(d))
}

/// Samples of `episodes` episodes starting at `first`, following `make_policy()` (the expert
/// when `None`) for at most `budget` times the optimal number of moves, labelled by the expert;
/// the encodings are those of `input` at side `size`.
#[allow(clippy::too_many_arguments)]
pub fn collect(
    mix: &MapMix,
    seed: u64,
    first: u64,
    episodes: u64,
    size: usize,
    input: InputKind,
    budget: f64,
    mut make_policy: Option<&mut dyn FnMut() -> Box<dyn Policy>>,
) -> Samples {
    let mut out = Samples::new(size, input.channels());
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
        nav.keep_encoding_as(input);
        let max_steps = ((path.len() - 1) as f64 * budget).ceil() as u64;
        // Long episodes keep every `stride`-th step, so that big maps do not crowd out the rest.
        let stride = mix
            .samples_per_path
            .map_or(1, |k| (path.len() - 1).div_ceil(k.max(1)).max(1)) as u64;
        for step in 0..max_steps {
            let at = nav.agent();
            if at == task.goal {
                break;
            }
            let Some(best) = field.best_move(&grid, at) else {
                break;
            };
            nav.step();
            // The encoding the policy saw at `at` (the visit there already counted).
            let Some(enc) = nav.last_encoding() else {
                break;
            };
            if step % stride == 0 {
                out.push(&enc.data, optimal_classes(&field, &grid, at, &enc.frame));
            }
            if !learner && nav.agent() != grid.neighbour(at, best).unwrap_or(at) {
                break;
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::encoder::Frame;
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

    #[test]
    fn long_episodes_are_thinned_to_about_samples_per_path() {
        let every = MapMix {
            maps: vec![(MapKind::Noise, 200)],
            samples_per_path: None,
            detour_tries: 0,
            squeeze_tries: 0,
            nocut_vin_above: 0,
        };
        let thin = MapMix {
            samples_per_path: Some(10),
            ..every.clone()
        };
        let n = |mix: &MapMix| collect(mix, 3, 0, 4, 16, InputKind::Goselo, 1.0, None).len();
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
