//! The training command: expert data, then DAgger rounds on the network's own trajectories,
//! Adam on the log of the probability the network gives to the set of optimal moves, validation
//! accuracy (the share of moves the network picks among the optimal ones) and success rate after
//! each round.

use crate::average::WeightAverage;
use crate::dataset::{collect, Driving, MapMix, MixKind, Samples};
use crate::summary::{vin_worlds_success, Summary};
use burn::backend::Autodiff;
use burn::module::AutodiffModule;
use burn::optim::{AdamConfig, GradientsParams, Optimizer};
use burn::tensor::backend::Backend;
use burn::tensor::{Tensor, TensorData};
use goselo::encoder::InputKind;
use goselo::generate::rng;
use goselo::model::{CnnPolicy, Cpu, GoseloNet, GoseloNetConfig};
use indicatif::{ProgressBar, ProgressStyle};
use rand::seq::SliceRandom;
use rand::Rng;
use serde::Serialize;

type Train = Autodiff<Cpu>;

/// The decay per batch of [`TrainConfig::average`]'s moving average (a memory of about 3 300
/// batches, most of the last round's 4 000 or so). Chosen over 0.999 and the plain mean of
/// the round on the tuning worlds of seed 9000 (docs/experiments/weights-log.md).
pub const AVERAGE_DECAY: f32 = 0.9997;

/// Training settings; every field is printed on the weights' card.
#[derive(Clone, Debug, Serialize)]
pub struct TrainConfig {
    pub seed: u64,
    /// What the network is shown (GOSELO, or a baseline's input).
    pub input: InputKind,
    /// Which maps episodes are drawn from.
    pub mix: MixKind,
    pub expert_episodes: u64,
    pub dagger_rounds: u32,
    pub dagger_episodes: u64,
    pub epochs_per_round: u32,
    pub batch: usize,
    pub learning_rate: f64,
    /// In the last round the learning rate falls linearly from its round's value towards zero,
    /// batch by batch, instead of staying constant.
    pub anneal: bool,
    /// DAgger rounds roll out the policy as `goselo eval` and the page drive it (mirror
    /// averaging and loop escape) instead of the paper's rollout (off: the shipped weights';
    /// left off their card when off).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub full_rollout: bool,
    /// Write, instead of the last weights, their exponential moving average over the last
    /// round's batches ([`AVERAGE_DECAY`]; off: the shipped weights'; left off their card
    /// when off).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub average: bool,
    pub validation_episodes: usize,
    /// Route-guided expert episodes on [`MapMix::routes`] in round 0, each step labelled
    /// toward the waypoint driven to ([`goselo::route`]; 0: none).
    pub route_episodes: u64,
    /// Route-guided episodes each DAgger round adds, the network driving with the route on.
    pub route_dagger_episodes: u64,
    /// The waypoint spacing of the route-guided episodes.
    pub route_spacing: u32,
    /// Route-guided expert episodes in round 0 in unknown terrain: the robot sees with its
    /// laser, the label is the expert's on what it has seen (0: none).
    pub unknown_route_episodes: u64,
    /// The same, each DAgger round, the network driving.
    pub unknown_route_dagger_episodes: u64,
}

/// The route-guided episodes are drawn from a stream of their own, `seed ^ ROUTE_STREAM`, so
/// that the pure-mode episodes stay those of the same seed without them.
pub const ROUTE_STREAM: u64 = 0x524F_5554_4500_0000;

/// The unknown-terrain route-guided episodes' stream is `seed ^ ROUTE_STREAM ^ UNKNOWN_STREAM`.
pub const UNKNOWN_STREAM: u64 = 0x0000_0000_554E_4B4E;

impl Default for TrainConfig {
    fn default() -> Self {
        TrainConfig {
            // The shipped weights' seed: of seeds 1 and 2 with the route-guided episodes, the
            // one whose pure-mode figures keep those of the weights before on every set
            // (docs/experiments/route-guided.md).
            seed: 1,
            input: goselo::model::SHIPPED_INPUT,
            mix: MixKind::default(),
            // 3 000 and 1 000 episodes on the standard mix's 22 maps, scaled to the small
            // mix's 34 (4 636 and 1 545) so that each of the 22 keeps its expected number of
            // episodes, and again to the cave mix's 39 (5 318 and 1 772).
            expert_episodes: 5318,
            dagger_rounds: 2,
            dagger_episodes: 1772,
            epochs_per_round: 2,
            batch: 128,
            learning_rate: 2e-3,
            anneal: false,
            full_rollout: false,
            average: false,
            validation_episodes: 100,
            route_episodes: 1200,
            route_dagger_episodes: 600,
            route_spacing: goselo::route::DEFAULT_SPACING,
            unknown_route_episodes: 1500,
            unknown_route_dagger_episodes: 800,
        }
    }
}

/// What training measured.
#[derive(Clone, Debug, Serialize)]
pub struct Report {
    pub samples: usize,
    pub validation_samples: usize,
    pub rounds: Vec<RoundReport>,
    pub seconds: f64,
}

#[derive(Clone, Debug, Serialize)]
pub struct RoundReport {
    pub round: u32,
    pub samples: usize,
    pub train_loss: f64,
    pub validation_accuracy: f64,
    /// Success on held-back generated VIN-style worlds: 16², 28², 64² (corner cutting).
    pub validation_success: Vec<(u32, Summary)>,
}

/// Per row, `log P(optimal set)` `[N, 1]`: the log of the softmax mass the logits `[N, 8]` put
/// on the classes where `optimal` `[N, 8]` is 1 (a row without any gives about -1e4).
///
/// The values are those of burn's `log_softmax` and `log` (the same operations in the same
/// order); the logs go through [`ln_exact_gradient`], so that training repeats to the bit.
pub fn optimal_set_log_likelihood<B: Backend>(
    logits: Tensor<B, 2>,
    optimal: Tensor<B, 2>,
) -> Tensor<B, 2> {
    // burn's log_softmax: shifted by the (untracked) row maximum.
    let shifted = logits.clone() - logits.detach().max_dim(1);
    let log_softmax = shifted.clone() - ln_exact_gradient(shifted.exp().sum_dim(1));
    let masked = log_softmax + (optimal - 1.0) * 1e4;
    let mx = masked.clone().max_dim(1);
    mx.clone() + ln_exact_gradient((masked - mx).exp().sum_dim(1))
}

/// `ln(x)` for positive `x`, whose gradient is `1 / x` from a division.
///
/// burn's `log` (and a division's) gradient multiplies by the backend's `recip`, which
/// burn-ndarray's SIMD build computes with the x86 approximate reciprocal (`rcp_ps`, about 12
/// bits) on the elements its vector loop covers and exactly on the rest, and which elements
/// those are depends on where the buffer lies: the same training gave other weights from run
/// to run. Here the value is `ln(x)` itself (`x - x` is 0) and the gradient is the incoming
/// one times `1 / x`, divided exactly and held constant.
pub fn ln_exact_gradient<B: Backend>(x: Tensor<B, 2>) -> Tensor<B, 2> {
    let held = x.clone().detach();
    let inverse = held.ones_like() / held.clone();
    held.clone().log() + (x - held) * inverse
}

/// The learning rate of batch `done` of the `batches` in `round`: halved each round, and with
/// [`TrainConfig::anneal`] falling linearly towards zero over the last round.
pub fn learning_rate(cfg: &TrainConfig, round: u32, done: usize, batches: usize) -> f64 {
    let lr = cfg.learning_rate * 0.5f64.powi(round as i32);
    if cfg.anneal && round == cfg.dagger_rounds {
        lr * (1.0 - done as f64 / batches.max(1) as f64)
    } else {
        lr
    }
}

/// Optimal-class bits as 0/1 floats, 8 per sample.
fn bits_to_floats(bits: u8) -> [f32; 8] {
    std::array::from_fn(|k| ((bits >> k) & 1) as f32)
}

fn batch_tensors(
    data: &Samples,
    idx: &[(usize, bool)],
    device: &<Train as burn::tensor::backend::BackendTypes>::Device,
) -> (Tensor<Train, 4>, Tensor<Train, 2>) {
    let s = data.size;
    let (c, per) = (data.channels, data.channels * s * s);
    let mut x = vec![0.0f32; idx.len() * per];
    let mut y = Vec::with_capacity(idx.len() * 8);
    for (b, &(i, m)) in idx.iter().enumerate() {
        y.extend(bits_to_floats(data.get(
            i,
            m,
            &mut x[b * per..(b + 1) * per],
        )));
    }
    (
        Tensor::from_data(TensorData::new(x, [idx.len(), c, s, s]), device),
        Tensor::from_data(TensorData::new(y, [idx.len(), 8]), device),
    )
}

/// Accuracy of the network on samples (no mirroring): the share whose best-scored class is one
/// of the optimal ones.
pub fn accuracy(net: &GoseloNet<Cpu>, data: &Samples) -> f64 {
    let device = Default::default();
    let s = data.size;
    let (c, per) = (data.channels, data.channels * s * s);
    let mut right = 0usize;
    for start in (0..data.len()).step_by(256) {
        let end = (start + 256).min(data.len());
        let mut x = vec![0.0f32; (end - start) * per];
        let mut y = Vec::new();
        for i in start..end {
            y.push(data.get(i, false, &mut x[(i - start) * per..(i - start + 1) * per]));
        }
        let t = Tensor::<Cpu, 4>::from_data(TensorData::new(x, [end - start, c, s, s]), &device);
        let pred: Vec<i64> = net
            .forward(t)
            .argmax(1)
            .into_data()
            .into_vec()
            .unwrap_or_default();
        right += pred
            .iter()
            .zip(&y)
            .filter(|(p, bits)| (0..8).contains(&**p) && **bits & (1 << **p) != 0)
            .count();
    }
    right as f64 / data.len().max(1) as f64
}

/// Success of the network on `count` held-back VIN-style worlds of side `n` (seeds far from
/// the training ones), corner cutting, budget 2x.
pub fn validation_success(
    net: &GoseloNet<Cpu>,
    n: u32,
    count: usize,
    seed: u64,
    size: usize,
    input: InputKind,
) -> Summary {
    let policy = CnnPolicy::plain(net.clone(), Default::default(), input);
    let make = || -> Box<dyn goselo::policy::Policy> { Box::new(policy.clone()) };
    vin_worlds_success(
        n,
        count,
        seed ^ 0xA5A5_0000_0000_0000 ^ n as u64,
        size,
        &make,
    )
}

/// Trains from nothing; returns the network and what was measured.
pub fn train(
    cfg: &TrainConfig,
    net_cfg: &GoseloNetConfig,
    quiet: bool,
) -> (GoseloNet<Cpu>, Report) {
    let t0 = std::time::Instant::now();
    let device = Default::default();
    <Train as burn::tensor::backend::Backend>::seed(&device, cfg.seed);
    let mix = MapMix::of(cfg.mix);
    let size = net_cfg.input;
    let mut model: GoseloNet<Train> = net_cfg.init(&device);
    let mut optim = AdamConfig::new().init();
    let mut r = rng(cfg.seed);

    let say = |m: String| {
        if !quiet {
            eprintln!("{m}")
        }
    };
    say(format!(
        "collecting {} expert episodes",
        cfg.expert_episodes
    ));
    let mut data = collect(
        &mix,
        cfg.seed,
        0,
        cfg.expert_episodes,
        size,
        cfg.input,
        1.0,
        Driving::default(),
        None,
    );
    let routes = MapMix::routes();
    let route = Some(cfg.route_spacing);
    // Route-guided episodes in known terrain, then in unknown terrain (a stream of their own).
    let streams = [
        (
            Driving {
                route,
                unknown: false,
            },
            cfg.route_episodes,
            cfg.route_dagger_episodes,
            cfg.seed ^ ROUTE_STREAM,
        ),
        (
            Driving {
                route,
                unknown: true,
            },
            cfg.unknown_route_episodes,
            cfg.unknown_route_dagger_episodes,
            cfg.seed ^ ROUTE_STREAM ^ UNKNOWN_STREAM,
        ),
    ];
    for (driving, n, _, seed) in streams {
        if n > 0 {
            let terrain = driving.terrain();
            say(format!(
                "collecting {n} route-guided expert episodes in {terrain} terrain"
            ));
            data.extend(collect(
                &routes, seed, 0, n, size, cfg.input, 1.0, driving, None,
            ));
        }
    }
    // Validation samples: expert episodes from another seed.
    let val = collect(
        &mix,
        cfg.seed ^ 0xDEAD_BEEF,
        0,
        150,
        size,
        cfg.input,
        1.0,
        Driving::default(),
        None,
    );
    say(format!(
        "{} training samples, {} validation samples",
        data.len(),
        val.len()
    ));
    let mut rounds = Vec::new();
    let mut written = None;
    let mut next_episode = cfg.expert_episodes;
    for round in 0..=cfg.dagger_rounds {
        if round > 0 {
            let net = model.valid();
            let policy = if cfg.full_rollout {
                CnnPolicy::with_input(net, Default::default(), cfg.input)
            } else {
                CnnPolicy::plain(net, Default::default(), cfg.input)
            };
            let mut make = || -> Box<dyn goselo::policy::Policy> { Box::new(policy.clone()) };
            let extra = collect(
                &mix,
                cfg.seed,
                next_episode,
                cfg.dagger_episodes,
                size,
                cfg.input,
                2.0,
                Driving::default(),
                Some(&mut make),
            );
            next_episode += cfg.dagger_episodes;
            say(format!(
                "round {round}: {} samples from the network's own trajectories",
                extra.len()
            ));
            data.extend(extra);
            for (driving, expert, n, seed) in streams {
                if n == 0 {
                    continue;
                }
                let first = expert + (round as u64 - 1) * n;
                let extra = collect(
                    &routes,
                    seed,
                    first,
                    n,
                    size,
                    cfg.input,
                    2.0,
                    driving,
                    Some(&mut make),
                );
                let terrain = driving.terrain();
                say(format!(
                    "round {round}: {} samples from its route-guided trajectories in {terrain} terrain",
                    extra.len()
                ));
                data.extend(extra);
            }
        }
        let mut order: Vec<usize> = (0..data.len()).collect();
        let mut loss_sum = 0.0;
        let mut loss_n = 0usize;
        let batches = order.len().div_ceil(cfg.batch);
        let round_batches = cfg.epochs_per_round as usize * batches;
        let mut done = 0usize;
        let mut average =
            (cfg.average && round == cfg.dagger_rounds).then(|| WeightAverage::new(AVERAGE_DECAY));
        for epoch in 0..cfg.epochs_per_round {
            order.shuffle(&mut r);
            let bar = if quiet {
                ProgressBar::hidden()
            } else {
                ProgressBar::new(batches as u64)
            };
            bar.set_style(
                ProgressStyle::with_template("{prefix} [{bar:30}] {pos}/{len} {msg} ({eta})")
                    .expect("valid template")
                    .progress_chars("=> "),
            );
            bar.set_prefix(format!("round {round} epoch {}", epoch + 1));
            for chunk in order.chunks(cfg.batch) {
                let lr = learning_rate(cfg, round, done, round_batches);
                done += 1;
                let idx: Vec<(usize, bool)> =
                    chunk.iter().map(|&i| (i, r.random_bool(0.5))).collect();
                let (x, y) = batch_tensors(&data, &idx, &device);
                let loss = optimal_set_log_likelihood(model.forward(x), y).mean().neg();
                let lv: f64 = loss
                    .clone()
                    .into_data()
                    .into_vec::<f32>()
                    .map(|v| v[0] as f64)
                    .unwrap_or(f64::NAN);
                loss_sum += lv;
                loss_n += 1;
                let grads = GradientsParams::from_grads(loss.backward(), &model);
                model = optim.step(lr, model, grads);
                if let Some(a) = average.as_mut() {
                    a.update(&model);
                }
                bar.inc(1);
                bar.set_message(format!("loss {:.3}", loss_sum / loss_n as f64));
            }
            bar.finish();
        }
        let net = match &average {
            Some(a) => a.apply(model.valid()),
            None => model.valid(),
        };
        let acc = accuracy(&net, &val);
        let mut success = Vec::new();
        for n in [16, 28, 64] {
            let s = validation_success(&net, n, cfg.validation_episodes, cfg.seed, size, cfg.input);
            success.push((n, s));
        }
        let rep = RoundReport {
            round,
            samples: data.len(),
            train_loss: loss_sum / loss_n.max(1) as f64,
            validation_accuracy: acc,
            validation_success: success,
        };
        say(format!(
            "round {round}: loss {:.3}, validation accuracy {:.3}, success {}",
            rep.train_loss,
            rep.validation_accuracy,
            rep.validation_success
                .iter()
                .map(|(n, s)| format!("{n}²: {:.1}%", 100.0 * s.success_rate))
                .collect::<Vec<_>>()
                .join(", ")
        ));
        rounds.push(rep);
        written = Some(net);
    }
    let report = Report {
        samples: data.len(),
        validation_samples: val.len(),
        rounds,
        seconds: t0.elapsed().as_secs_f64(),
    };
    (written.unwrap_or_else(|| model.valid()), report)
}

#[cfg(test)]
mod tests;
