//! The scenario sets behind `goselo eval`: MovingAI files and generated worlds.

use crate::summary::{summarise, Summary};
use goselo::encoder::InputKind;
use goselo::eval::{run_episode, Episode, Outcome};
use goselo::formats::{parse_movingai_map, parse_movingai_scen, Scenario};
use goselo::generate::{generate, rng, MapKind};
use goselo::grid::CornerRule;
use goselo::model::GoseloNet;
pub use goselo::policy::CnnOptions;
use goselo::policy::{FactoryError, Policy, PolicyFactory, PolicyKind, Weights};
use goselo::scenarios::random_task;
use goselo::vin::{Vin, VinConfig};
use std::path::Path;

/// Makes a fresh policy per episode (from any thread: see [`Settings::jobs`]).
pub type PolicyMaker = Box<dyn Fn() -> Box<dyn Policy> + Send + Sync>;

/// How the episodes of a scenario set are run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    pub rule: CornerRule,
    /// Step budget, in multiples of the optimal number of moves.
    pub budget: f64,
    /// Unknown terrain: the robot starts knowing nothing and sees with its laser.
    pub unknown: bool,
    /// Route-guided driving: the waypoint spacing ([`goselo::route`]); `None`: pure mode.
    pub route: Option<u32>,
    /// Episodes run at once, each on a thread of its own (at least 1). The outcomes do not
    /// depend on it; the decision times do, when the threads share cores.
    pub jobs: usize,
}

impl Settings {
    /// `rule`, budget 2× (VIN's), known terrain, one episode at a time.
    pub fn new(rule: CornerRule) -> Settings {
        Settings {
            rule,
            budget: 2.0,
            unknown: false,
            route: None,
            jobs: 1,
        }
    }
}

/// Runs each of `episodes` with a fresh policy from `make`, on `settings.jobs` threads; the
/// outcomes in the episodes' order (`None` where the goal cannot be reached).
pub fn run_all(
    episodes: &[Episode],
    settings: &Settings,
    make: &(dyn Fn() -> Box<dyn Policy> + Sync),
) -> Vec<Option<Outcome>> {
    let run = |ep: &Episode| {
        let policy = make();
        let size = policy.encoding_size().unwrap_or_else(encoding_size);
        run_episode(*ep, settings.rule, policy, settings.budget, size)
    };
    let jobs = settings.jobs.clamp(1, episodes.len().max(1));
    if jobs == 1 {
        return on_own_pool(|| episodes.iter().map(run).collect());
    }
    // Thread t runs episodes t, t + jobs, t + 2 jobs, ...: long and short ones mix.
    let mut out: Vec<Option<Outcome>> = vec![None; episodes.len()];
    std::thread::scope(|scope| {
        let threads: Vec<_> = (0..jobs)
            .map(|t| {
                scope.spawn(move || {
                    on_own_pool(|| {
                        (t..episodes.len())
                            .step_by(jobs)
                            .map(|i| (i, run(&episodes[i])))
                            .collect::<Vec<_>>()
                    })
                })
            })
            .collect();
        for th in threads {
            for (i, o) in th.join().expect("an episode thread panicked") {
                out[i] = o;
            }
        }
    });
    out
}

/// `f()` on a rayon pool of its own with one thread: the tensor operations of the decisions
/// in it, which burn's ndarray backend hands to rayon, run on that thread instead of waking
/// the global pool's threads for each one (a decision's operations are too small to share;
/// docs/experiments/log.md, "Decision time"). Each episode thread of [`run_all`] has its own.
pub fn on_own_pool<T: Send>(f: impl FnOnce() -> T + Send) -> T {
    match rayon::ThreadPoolBuilder::new().num_threads(1).build() {
        Ok(pool) => pool.install(f),
        Err(_) => f(),
    }
}

/// Why `goselo eval`'s policy or scenarios could not be had.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum EvalError {
    #[error(transparent)]
    Weights(#[from] goselo::weights::WeightsError),
    #[error(transparent)]
    Model(#[from] goselo::model::ModelError),
    #[error(transparent)]
    Factory(#[from] FactoryError),
    #[error(transparent)]
    Grid(#[from] goselo::grid::GridError),
    /// `--input` asks for another input than the weights' card says they were trained on.
    #[error("{file} was trained on the '{trained}' input (its card says so), not '{asked}'")]
    OtherInput {
        file: String,
        trained: InputKind,
        asked: InputKind,
    },
    /// A baseline's own input is not the one its weights were trained on.
    #[error(
        "the {} policy sees the '{own}' input, and {file} was trained on the '{trained}' input \
         (its card says so)",
        .policy.name()
    )]
    PolicyInput {
        policy: PolicyKind,
        own: InputKind,
        file: String,
        trained: InputKind,
    },
    /// `--input` for a policy that is not a CNN.
    #[error(
        "the {} policy has no CNN input to choose (--input is for cnn, novisits and reactive)",
        .0.name()
    )]
    NoInput(PolicyKind),
    #[error("cannot read {path}: {reason}")]
    Read { path: String, reason: String },
    /// A MovingAI file that is not one (the line and the reason).
    #[error("{path}: {error}")]
    Format {
        path: String,
        error: goselo::formats::FormatError,
    },
    #[error("{0} is not a .map file (--maps takes a MovingAI .map file or a folder of them)")]
    NotAMap(String),
    #[error("{0} holds no .map files")]
    NoMaps(String),
    #[error("the scenario files hold no scenario")]
    NoScenarios,
}

/// A maker for `kind`; `weights` replaces the shipped CNN weights.
/// `input` replaces the CNN policy's input (for weights trained on another input).
pub fn policy_maker(
    kind: PolicyKind,
    weights: Option<&[u8]>,
    input: Option<InputKind>,
) -> Result<PolicyMaker, EvalError> {
    policy_maker_with(kind, weights, input, CnnOptions::default(), None)
}

/// The input the CNN of `kind` is shown with weights of a file (`file`, for the error) whose
/// card says they were trained on `trained` (`None`: no card), where `asked` is `--input`.
/// The card's input unless `--input` or the policy's own input (the baselines') says
/// another, which is refused: such weights would drive on inputs they never saw. (Before,
/// `--weights` on `goselo-sqrt` weights without `--input goselo-sqrt` ran them on the GOSELO map.)
pub fn cnn_input(
    kind: PolicyKind,
    asked: Option<InputKind>,
    trained: Option<InputKind>,
    file: &str,
) -> Result<Option<InputKind>, EvalError> {
    let Some(t) = trained else {
        return Ok(asked);
    };
    let own = match kind {
        PolicyKind::NoVisits => Some(InputKind::NoVisits),
        PolicyKind::Reactive => Some(InputKind::Reactive),
        _ => None,
    };
    match (asked, own) {
        (Some(a), _) if a != t => Err(EvalError::OtherInput {
            file: file.to_string(),
            trained: t,
            asked: a,
        }),
        (None, Some(o)) if o != t => Err(EvalError::PolicyInput {
            policy: kind,
            own: o,
            file: file.to_string(),
            trained: t,
        }),
        _ => Ok(Some(t)),
    }
}

/// [`policy_maker`] with the CNN policies' `options`; `network` is the shape of the CNN
/// `weights` (default: the shipped shape for the input). The policies come from the core's
/// [`PolicyFactory`]; what is `goselo eval`'s own is reading `--weights` and `--input`.
pub fn policy_maker_with(
    kind: PolicyKind,
    weights: Option<&[u8]>,
    input: Option<InputKind>,
    options: CnnOptions,
    network: Option<goselo::model::GoseloNetConfig>,
) -> Result<PolicyMaker, EvalError> {
    let own_input = kind.cnn_input();
    if own_input.is_none() && input.is_some() {
        return Err(EvalError::NoInput(kind));
    }
    let given = match (weights, own_input) {
        (Some(_), None) if kind != PolicyKind::Vin => {
            return Err(FactoryError::NoWeights(kind).into())
        }
        (Some(b), None) => Some(Weights::Vin(Vin::from_bytes(
            &VinConfig::new(),
            b,
            &Default::default(),
        )?)),
        (Some(b), Some(own)) => {
            let input = input.unwrap_or(own);
            let cfg = network.unwrap_or_else(|| goselo::model::config_for(input));
            let net = GoseloNet::from_bytes(&cfg, b, &Default::default())?;
            Some(Weights::Cnn(net, input))
        }
        // Another input's weights from `weights/` (`--input` without `--weights`).
        (None, Some(own)) if input.is_some_and(|i| i != own) => {
            let input = input.expect("just checked");
            let (cfg, bytes) = goselo::model::load_weights(input)?;
            let net = GoseloNet::from_bytes(&cfg, &bytes, &Default::default())?;
            Some(Weights::Cnn(net, input))
        }
        (None, _) => None,
    };
    let factory = PolicyFactory::new(kind, given, options)?;
    Ok(Box::new(move || factory.make()))
}

fn encoding_size() -> usize {
    goselo::model::shipped_config().input
}

/// `count` generated VIN-style worlds of side `n` from `seed`.
pub fn generated(
    n: u32,
    count: usize,
    seed: u64,
    settings: &Settings,
    make: &(dyn Fn() -> Box<dyn Policy> + Sync),
) -> Result<Summary, EvalError> {
    generated_outcomes(n, count, seed, settings, make).map(|o| summarise(&o))
}

/// [`generated`], episode by episode.
pub fn generated_outcomes(
    n: u32,
    count: usize,
    seed: u64,
    settings: &Settings,
    make: &(dyn Fn() -> Box<dyn Policy> + Sync),
) -> Result<Vec<Outcome>, EvalError> {
    goselo::grid::Grid::check_size(n, n)?;
    let mut r = rng(seed);
    let mut outcomes = Vec::new();
    let mut tries = 0;
    // Worlds are drawn in batches of at most as many as are still missing, then run: the
    // same worlds, in the same order, as drawing and running one at a time. A batch holds a
    // few worlds per thread, not all `count` of them (1 000 worlds of 1024² would be 1 GB).
    let batch = settings.jobs.max(1) * 8;
    while outcomes.len() < count && tries < count * 10 {
        let mut tasks = Vec::new();
        while tasks.len() < (count - outcomes.len()).min(batch) && tries < count * 10 {
            tries += 1;
            let grid = generate(MapKind::Vin, n, n, rand::Rng::random(&mut r))?;
            if let Some(task) = random_task(&grid, settings.rule, 2.0, &mut r) {
                tasks.push((grid, task));
            }
        }
        let episodes: Vec<Episode> = tasks
            .iter()
            .map(|(grid, task)| Episode {
                grid,
                start: task.start,
                goal: task.goal,
                unknown: settings.unknown,
                route: settings.route,
            })
            .collect();
        outcomes.extend(run_all(&episodes, settings, make).into_iter().flatten());
    }
    Ok(outcomes)
}

/// Every `step`-th scenario so that `per_map` are spread across the buckets.
fn spread(scens: Vec<Scenario>, per_map: usize) -> Vec<Scenario> {
    if per_map == 0 || scens.len() <= per_map {
        return scens;
    }
    let step = scens.len() as f64 / per_map as f64;
    (0..per_map)
        .map(|i| scens[(i as f64 * step) as usize].clone())
        .collect()
}

/// MovingAI maps (a `.map` file or a folder) with their scenarios.
pub fn movingai(
    maps: &Path,
    scen: Option<&Path>,
    per_map: usize,
    settings: &Settings,
    make: &(dyn Fn() -> Box<dyn Policy> + Sync),
) -> Result<Summary, EvalError> {
    movingai_outcomes(maps, scen, per_map, settings, make).map(|o| summarise(&o))
}

/// [`movingai`], episode by episode.
pub fn movingai_outcomes(
    maps: &Path,
    scen: Option<&Path>,
    per_map: usize,
    settings: &Settings,
    make: &(dyn Fn() -> Box<dyn Policy> + Sync),
) -> Result<Vec<Outcome>, EvalError> {
    let read = |p: &Path| {
        std::fs::read_to_string(p).map_err(|e| EvalError::Read {
            path: p.display().to_string(),
            reason: e.to_string(),
        })
    };
    let format = |p: &Path| {
        let path = p.display().to_string();
        move |error| EvalError::Format { path, error }
    };
    let dir = if maps.is_dir() {
        maps.to_path_buf()
    } else {
        maps.parent().unwrap_or(Path::new(".")).to_path_buf()
    };
    // (scen file, its scenarios)
    let mut sets: Vec<Vec<Scenario>> = Vec::new();
    if let Some(scen) = scen {
        let s = parse_movingai_scen(&read(scen)?).map_err(format(scen))?;
        sets.push(s);
    } else {
        let mut files: Vec<_> = if maps.is_dir() {
            std::fs::read_dir(maps)
                .map_err(|e| EvalError::Read {
                    path: maps.display().to_string(),
                    reason: e.to_string(),
                })?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|x| x == "map"))
                .collect()
        } else if !maps.exists() {
            return Err(EvalError::Read {
                path: maps.display().to_string(),
                reason: "no such file or folder".into(),
            });
        } else if !matches!(maps.extension(), Some(x) if x == "map") {
            return Err(EvalError::NotAMap(maps.display().to_string()));
        } else {
            vec![maps.to_path_buf()]
        };
        files.sort();
        if files.is_empty() {
            return Err(EvalError::NoMaps(maps.display().to_string()));
        }
        for m in files {
            let sp = m.with_extension("map.scen");
            let s = parse_movingai_scen(&read(&sp)?).map_err(format(&sp))?;
            sets.push(s);
        }
    }
    // (map name, its scenarios to run), in the order they are run.
    let mut chosen: Vec<(String, Vec<Scenario>)> = Vec::new();
    let mut grids = std::collections::HashMap::new();
    for set in sets {
        // A scen file may name several maps; spread per map.
        let mut by_map: std::collections::BTreeMap<String, Vec<Scenario>> = Default::default();
        for s in set {
            by_map
                .entry(s.map_file_name().to_string())
                .or_default()
                .push(s);
        }
        for (name, scens) in by_map {
            if !grids.contains_key(&name) {
                let p = dir.join(&name);
                let g = parse_movingai_map(&read(&p)?).map_err(format(&p))?;
                grids.insert(name.clone(), g);
            }
            chosen.push((name, spread(scens, per_map)));
        }
    }
    let episodes: Vec<Episode> = chosen
        .iter()
        .flat_map(|(name, scens)| {
            let grid = &grids[name];
            scens.iter().map(move |sc| Episode {
                grid,
                start: sc.start,
                goal: sc.goal,
                unknown: settings.unknown,
                route: settings.route,
            })
        })
        .collect();
    if episodes.is_empty() {
        return Err(EvalError::NoScenarios);
    }
    Ok(run_all(&episodes, settings, make)
        .into_iter()
        .flatten()
        .collect())
}

#[cfg(test)]
mod tests;
