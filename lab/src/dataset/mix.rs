//! The training mixes: which kinds and sizes of maps episodes are drawn from ([`MixKind`],
//! [`MapMix`]), the corner rule each episode drives under, and the map and task of episode
//! `(seed, index)` ([`episode_setup`]).

use goselo::generate::{generate, rng, MapKind};
use goselo::grid::{CornerRule, Grid};
use goselo::names;
use goselo::planner::CostField;
use goselo::scenarios::random_task;
use rand::Rng;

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
    /// docs/experiments/weights-log.md: no better on the MovingAI maps, slightly worse on VIN-style worlds.
    Large,
    /// Standard with VIN-style worlds of 12²–28² four times as often: in the standard mix
    /// they give about 4 % of the expert samples (their episodes are short), so the sizes the
    /// VIN benchmark scores are the ones the network saw least. The shipped weights' mix until
    /// the cave mix replaced it (2026-12-21), run with 34/22 of the standard mix's episode
    /// counts (the standard mix lists 22 maps, this one 34), so that the other maps keep their
    /// number of samples.
    Small,
    /// Small plus office grids ([`MapKind::Offices`]: rooms of 5–11 cells, one-cell doors) of
    /// [`OFFICE_SIZES`], where a far goal leaves the robot's own room under a pixel of the
    /// GOSELO crops. Tried for the MovingAI room maps (docs/experiments/weights-log.md).
    Offices,
    /// Small's maps, with every other episode's task the one of [`DETOUR_TRIES`] drawn whose
    /// optimal path strays farthest from the straight line: in the small mix about three in
    /// four expert samples lie on ways within 1.25 times the straight line, where the MovingAI
    /// scenarios are lost beyond it. Tried in docs/experiments/weights-log.md.
    Detours,
    /// Small's maps, with every other episode on a VIN-style world given the task, of
    /// [`SQUEEZE_TRIES`] drawn, whose optimal path squeezes most often diagonally between two
    /// walls: 14 % of the 16² test worlds' expert paths squeeze, and they held most of the 16²
    /// misses (docs/experiments/weights-log.md, "Where the misses lie"). Tried in docs/experiments/weights-log.md.
    Squeezes,
    /// Standard with VIN-style worlds of 12²–28² eight times as often
    /// ([`SMALL8_EXTRA_COPIES`]): the small mix's four times took 16² from 98.7 to 99.0, 98.0
    /// to 99.1 and 97.9 to 99.5 % on three test seeds, and those worlds still give about 3 %
    /// of its expert samples. Run with 50/22 of the standard mix's episode counts, so that the
    /// other maps keep their number of samples. Tried in docs/experiments/weights-log.md.
    Small8,
    /// Small's maps, with every other episode on a VIN-style world larger than
    /// [`RULES_NOCUT_ABOVE`]² driven without corner cutting: for the `goselo-rule` input, which
    /// tells the network the rule, so that the no-cut rule is not learnt from rooms, noise
    /// and mazes alone (the VIN benchmark's sizes keep corner cutting). Tried in
    /// docs/experiments/weights-log.md.
    Rules,
    /// Small plus cellular-automaton caves ([`MapKind::Caves`]) of [`CAVE_SIZES`]: the
    /// MovingAI game maps (den312d, lak303d, AR0011SR) are caverns joined by narrow passages,
    /// which no map of the small mix is, and the small mix's network turned back at such
    /// passages. The shipped weights' mix since 2026-12-21, run with 39/34 of the small mix's
    /// episode counts, so that its maps keep their number of samples (docs/experiments/weights-log.md).
    #[default]
    Caves,
}

/// The cave sizes [`MixKind::Caves`] adds.
pub const CAVE_SIZES: [u32; 5] = [48, 64, 96, 128, 192];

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
    pub const ALL: [MixKind; 9] = [
        MixKind::Small,
        MixKind::Standard,
        MixKind::Large,
        MixKind::Offices,
        MixKind::Detours,
        MixKind::Squeezes,
        MixKind::Small8,
        MixKind::Rules,
        MixKind::Caves,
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
            MixKind::Caves => "caves",
        }
    }
}

impl std::fmt::Display for MixKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for MixKind {
    type Err = goselo::names::UnknownName;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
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
                | MixKind::Caves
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
        if kind == MixKind::Caves {
            for n in CAVE_SIZES {
                maps.push((MapKind::Caves, n));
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

/// The maps of the route-guided episodes ([`MapMix::routes`]): real-map structure at the
/// sizes where the route hands the network tasks of a spacing: rooms with one-cell doors
/// (offices) and wider ones (rooms), one-cell corridors, dense clutter, caves and mazes of
/// wider corridors.
pub const ROUTE_MAPS: [(MapKind, u32); 14] = [
    (MapKind::Offices, 96),
    (MapKind::Offices, 128),
    (MapKind::Offices, 192),
    (MapKind::Offices, 256),
    (MapKind::Rooms, 128),
    (MapKind::Rooms, 256),
    (MapKind::Corridors, 64),
    (MapKind::Corridors, 128),
    (MapKind::Corridors, 192),
    (MapKind::Clutter, 64),
    (MapKind::Clutter, 128),
    (MapKind::Caves, 192),
    (MapKind::Caves, 256),
    (MapKind::Maze, 256),
];

/// About how many samples a route-guided episode keeps.
pub const ROUTE_SAMPLES_PER_PATH: usize = 80;

impl MapMix {
    /// The route-guided episodes' maps ([`ROUTE_MAPS`]), long episodes thinned to about
    /// [`ROUTE_SAMPLES_PER_PATH`] samples (their paths run to several hundred moves, whose
    /// neighbouring steps look alike).
    pub fn routes() -> MapMix {
        MapMix {
            maps: ROUTE_MAPS.to_vec(),
            samples_per_path: Some(ROUTE_SAMPLES_PER_PATH),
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
) -> Option<(Grid, CornerRule, goselo::scenarios::Task)> {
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
        let detour = |t: &goselo::scenarios::Task| {
            let optimal = goselo::planner::CostField::new(&grid, t.goal, rule).distance(t.start);
            goselo::scenarios::detour(optimal, t.start.octile(t.goal))
        };
        (0..mix.detour_tries)
            .filter_map(|_| random_task(&grid, rule, min_distance, &mut r))
            .map(|t| (detour(&t), t))
            .max_by(|a, b| a.0.total_cmp(&b.0))
            .map(|(_, t)| t)?
    } else if mix.squeeze_tries > 0 && index % 2 == 1 && rule == CornerRule::Cut {
        let squeezes = |t: &goselo::scenarios::Task| {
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
