//! Training VIN (`goselo train-vin`): generated VIN-style worlds of 8², 16² and 28², one
//! goal per map, the expert's optimal moves as labels at every free cell (one Dijkstra per
//! map, VIN's corner-cutting rule), Adam on the log of the probability the network gives to
//! the set of optimal moves. Validation: closed-loop success on held-back worlds.

use crate::summary::{vin_worlds_success, Summary};
use crate::train::optimal_set_log_likelihood;
use burn::backend::Autodiff;
use burn::module::AutodiffModule;
use burn::optim::grad_clipping::GradientClippingConfig;
use burn::optim::{AdamConfig, GradientsParams, Optimizer};
use burn::tensor::{Tensor, TensorData};
use goselo::generate::{generate, rng, MapKind};
use goselo::grid::CornerRule;
use goselo::model::Cpu;
use goselo::planner::CostField;
use goselo::scenarios::random_task;
use goselo::vin::{input_planes, iterations, Vin, VinConfig, VinPolicy};
use indicatif::{ProgressBar, ProgressStyle};
use rand::Rng;
use serde::Serialize;

type Train = Autodiff<Cpu>;

/// Training settings; printed on the weights' card.
#[derive(Clone, Debug, Serialize)]
pub struct VinTrainConfig {
    pub seed: u64,
    /// Optimiser steps; each takes one batch of maps of one side, the sides in turn.
    pub steps: usize,
    /// `(side, maps per batch)`.
    pub sizes: Vec<(u32, usize)>,
    pub learning_rate: f64,
    pub validation_episodes: usize,
}

impl Default for VinTrainConfig {
    fn default() -> Self {
        VinTrainConfig {
            seed: 1,
            steps: 5000,
            // 64² is left to evaluation with K scaled: mixing K = 80 into training made the
            // loss jump at every learning rate tried (5e-3 to 2e-2, and 2e-3 with clipping).
            sizes: vec![(8, 32), (16, 32), (28, 16)],
            learning_rate: 3e-3,
            validation_episodes: 100,
        }
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct VinReport {
    pub maps: usize,
    pub labelled_cells: usize,
    pub final_loss: f64,
    /// Mean loss over the last 40 steps before the kept network's checkpoint (every 100
    /// steps, the lowest kept).
    pub best_loss: f64,
    /// Closed-loop success on held-back VIN-style worlds of 16², 28², 64² (corner cutting,
    /// budget 2x).
    pub validation_success: Vec<(u32, Summary)>,
    pub seconds: f64,
}

/// One batch: inputs `[M, 2, n, n]`, optimal-move masks `[M·n·n, 8]`, labelled-cell mask
/// `[M·n·n, 1]`.
struct Batch {
    x: Vec<f32>,
    optimal: Vec<f32>,
    valid: Vec<f32>,
    maps: usize,
    labelled: usize,
}

fn batch(n: u32, maps: usize, seed: u64) -> Batch {
    let mut r = rng(seed);
    let cells = (n * n) as usize;
    let mut b = Batch {
        x: Vec::with_capacity(maps * 2 * cells),
        optimal: Vec::with_capacity(maps * cells * 8),
        valid: Vec::with_capacity(maps * cells),
        maps: 0,
        labelled: 0,
    };
    while b.maps < maps {
        let Ok(grid) = generate(MapKind::Vin, n, n, r.random()) else {
            continue;
        };
        let Some(task) = random_task(&grid, CornerRule::Cut, 1.0, &mut r) else {
            continue;
        };
        let field = CostField::new(&grid, task.goal, CornerRule::Cut);
        b.x.extend(input_planes(&grid, task.goal));
        for i in 0..cells {
            let c = grid.cell(i);
            let labelled = !grid.is_blocked(c) && c != task.goal && field.reachable(c);
            if labelled {
                b.labelled += 1;
            }
            let optimal = field.optimal_moves(&grid, c);
            b.optimal
                .extend(optimal.map(|o| (labelled && o) as u8 as f32));
            b.valid.push(labelled as u8 as f32);
        }
        b.maps += 1;
    }
    b
}

/// `-mean log P(optimal set)` over the labelled cells.
fn loss(logits: Tensor<Train, 2>, b: &Batch) -> Tensor<Train, 1> {
    let device = logits.device();
    let p = b.valid.len();
    let optimal =
        Tensor::<Train, 2>::from_data(TensorData::new(b.optimal.clone(), [p, 8]), &device);
    let valid = Tensor::<Train, 2>::from_data(TensorData::new(b.valid.clone(), [p, 1]), &device);
    let n = b.labelled.max(1) as f32;
    (optimal_set_log_likelihood(logits, optimal) * valid)
        .sum()
        .neg()
        / n
}

/// Closed-loop success of `net` on `count` held-back VIN-style worlds of side `n`.
pub fn validation_success(net: &Vin<Cpu>, n: u32, count: usize, seed: u64) -> Summary {
    let make = || -> Box<dyn goselo::policy::Policy> {
        Box::new(VinPolicy::new(net.clone(), Default::default()))
    };
    vin_worlds_success(n, count, seed ^ 0x5A5A_0000_0000_0000 ^ n as u64, 8, &make)
}

/// Trains VIN from nothing.
pub fn train(cfg: &VinTrainConfig, net_cfg: &VinConfig, quiet: bool) -> (Vin<Cpu>, VinReport) {
    let t0 = std::time::Instant::now();
    let device = Default::default();
    <Train as burn::tensor::backend::Backend>::seed(&device, cfg.seed);
    let mut model: Vin<Train> = net_cfg.init(&device);
    // Clipped: the values of K iterations can grow fast when the recurrence weights do.
    let mut optim = AdamConfig::new()
        .with_grad_clipping(Some(GradientClippingConfig::Norm(1.0)))
        .init();
    // The network with the lowest mean loss over a window of 100 steps is the one returned.
    let mut best: Option<(f64, Vin<Cpu>)> = None;
    let bar = if quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(cfg.steps as u64)
    };
    bar.set_style(
        ProgressStyle::with_template("vin [{bar:30}] {pos}/{len} {msg} ({eta})")
            .expect("valid template")
            .progress_chars("=> "),
    );
    let (mut maps, mut labelled) = (0, 0);
    let mut recent = Vec::new();
    for step in 0..cfg.steps {
        let (n, m) = cfg.sizes[step % cfg.sizes.len()];
        let b = batch(n, m, cfg.seed.wrapping_mul(1_000_003) ^ step as u64);
        maps += b.maps;
        labelled += b.labelled;
        let x = Tensor::<Train, 4>::from_data(
            TensorData::new(b.x.clone(), [b.maps, 2, n as usize, n as usize]),
            &device,
        );
        let l = loss(model.forward_dense(x, iterations(n, n)), &b);
        let lv = l
            .clone()
            .into_data()
            .into_vec::<f32>()
            .map(|v| v[0] as f64)
            .unwrap_or(f64::NAN);
        recent.push(lv);
        if recent.len() > 40 {
            recent.remove(0);
        }
        // Halved at half and at three quarters of the steps.
        let lr = cfg.learning_rate
            * if step * 4 >= cfg.steps * 3 {
                0.25
            } else if step * 2 >= cfg.steps {
                0.5
            } else {
                1.0
            };
        let grads = GradientsParams::from_grads(l.backward(), &model);
        model = optim.step(lr, model, grads);
        let mean = recent.iter().sum::<f64>() / recent.len() as f64;
        bar.inc(1);
        bar.set_message(format!("loss {mean:.3}"));
        if (step + 1) % 100 == 0 {
            if !quiet && bar.is_hidden() {
                eprintln!("step {}: loss {mean:.3}", step + 1);
            }
            if mean.is_finite() && best.as_ref().is_none_or(|(l, _)| mean < *l) {
                best = Some((mean, model.valid()));
            }
        }
    }
    bar.finish();
    let (best_loss, net) = best.unwrap_or_else(|| (f64::NAN, model.valid()));
    let mut success = Vec::new();
    for n in [16, 28, 64] {
        let s = validation_success(&net, n, cfg.validation_episodes, cfg.seed);
        if !quiet {
            eprintln!(
                "validation {n}²: {:.1}% success, path ratio {:.3}",
                100.0 * s.success_rate,
                s.mean_path_ratio
            );
        }
        success.push((n, s));
    }
    let report = VinReport {
        maps,
        labelled_cells: labelled,
        final_loss: recent.iter().sum::<f64>() / recent.len().max(1) as f64,
        best_loss,
        validation_success: success,
        seconds: t0.elapsed().as_secs_f64(),
    };
    (net, report)
}
