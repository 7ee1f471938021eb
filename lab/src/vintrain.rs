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
use goselo::grid::{CornerRule, Dir};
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
    /// Held-back worlds per side (8², 16², 28², 64², apart from the validation worlds) on
    /// which every 100-step checkpoint is driven closed-loop; the network that reaches the
    /// most goals in all is kept. 0: the checkpoint of the lowest mean loss is kept instead.
    pub select_episodes: usize,
    /// The loss's weight at a cell whose optimal moves include a diagonal squeeze between two
    /// blocked cells (1: every labelled cell alike); where the closed loop fails most.
    pub squeeze_weight: f64,
    /// Weights to start from instead of the small random ones (a longer training in
    /// stages); the card names the file, and that file's own card its training.
    pub init: Option<std::path::PathBuf>,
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
            select_episodes: 0,
            squeeze_weight: 1.0,
            init: None,
        }
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct VinReport {
    pub maps: usize,
    pub labelled_cells: usize,
    pub final_loss: f64,
    /// Mean loss over the last 40 steps before the kept network's checkpoint.
    pub best_loss: f64,
    /// The kept checkpoint's step, and its goals reached on the selection worlds (0 when
    /// the checkpoint is chosen by loss).
    pub best_step: usize,
    pub best_selection_successes: usize,
    /// Every checkpoint: `(step, mean loss, selection goals reached)`.
    pub checkpoints: Vec<(usize, f64, usize)>,
    /// Closed-loop success on held-back VIN-style worlds of 8², 16², 28², 64² (corner cutting,
    /// budget 2x).
    pub validation_success: Vec<(u32, Summary)>,
    pub seconds: f64,
}

/// One batch: inputs `[M, 2, n, n]`, optimal-move masks `[M·n·n, 8]`, each cell's loss
/// weight `[M·n·n, 1]` (0 where unlabelled).
struct Batch {
    x: Vec<f32>,
    optimal: Vec<f32>,
    valid: Vec<f32>,
    maps: usize,
    labelled: usize,
}

fn batch(n: u32, maps: usize, seed: u64, squeeze_weight: f32) -> Batch {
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
            let squeeze = labelled
                && (0..8).any(|k| {
                    optimal[k]
                        && grid
                            .step(c, Dir::from_index(k), CornerRule::Cut)
                            .is_some_and(|t| grid.squeezes(c, t))
                });
            b.valid.push(if squeeze {
                squeeze_weight
            } else {
                labelled as u8 as f32
            });
        }
        b.maps += 1;
    }
    b
}

/// `-mean log P(optimal set)` over the labelled cells, each with its weight.
fn loss(logits: Tensor<Train, 2>, b: &Batch) -> Tensor<Train, 1> {
    let device = logits.device();
    let p = b.valid.len();
    let optimal =
        Tensor::<Train, 2>::from_data(TensorData::new(b.optimal.clone(), [p, 8]), &device);
    let valid = Tensor::<Train, 2>::from_data(TensorData::new(b.valid.clone(), [p, 1]), &device);
    let n = b.valid.iter().sum::<f32>().max(1.0);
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

/// Goals `net` reaches on `count` selection worlds of each side: worlds of their own seeds,
/// apart from the validation worlds and from the seeds `goselo eval` and `goselo results` use.
fn selection_successes(net: &Vin<Cpu>, count: usize, seed: u64) -> usize {
    let make = || -> Box<dyn goselo::policy::Policy> {
        Box::new(VinPolicy::new(net.clone(), Default::default()))
    };
    [8, 16, 28, 64]
        .into_iter()
        .map(|n| {
            let s = vin_worlds_success(n, count, seed ^ 0xC3C3_0000_0000_0000 ^ n as u64, 8, &make);
            (s.success_rate * s.episodes as f64).round() as usize
        })
        .sum()
}

/// Trains VIN, from nothing or from `cfg.init`; `Err` when `cfg.init` cannot be read as VIN
/// weights.
pub fn train(
    cfg: &VinTrainConfig,
    net_cfg: &VinConfig,
    quiet: bool,
) -> Result<(Vin<Cpu>, VinReport), String> {
    if !(cfg.squeeze_weight.is_finite() && cfg.squeeze_weight >= 0.0) {
        return Err(format!(
            "the squeeze weight must be a number at least 0, not {}",
            cfg.squeeze_weight
        ));
    }
    let t0 = std::time::Instant::now();
    let device = Default::default();
    <Train as burn::tensor::backend::Backend>::seed(&device, cfg.seed);
    let mut model: Vin<Train> = match &cfg.init {
        None => net_cfg.init(&device),
        Some(path) => {
            let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
            Vin::from_bytes(net_cfg, &bytes, &device)
                .map_err(|e| format!("{}: {e}", path.display()))?
        }
    };
    // Clipped: the values of K iterations can grow fast when the recurrence weights do.
    let mut optim = AdamConfig::new()
        .with_grad_clipping(Some(GradientClippingConfig::Norm(1.0)))
        .init();
    // Every 100 steps a checkpoint; the one returned reaches the most selection goals (ties:
    // the earlier), or with `select_episodes` 0 has the lowest mean loss. Measured: a lower
    // loss does not mean more goals reached (docs/experiments/weights-log.md).
    let mut best: Option<(usize, f64, usize, Vin<Cpu>)> = None;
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
    let mut checkpoints = Vec::new();
    let mut recent = Vec::new();
    for step in 0..cfg.steps {
        let (n, m) = cfg.sizes[step % cfg.sizes.len()];
        let b = batch(
            n,
            m,
            cfg.seed.wrapping_mul(1_000_003) ^ step as u64,
            cfg.squeeze_weight as f32,
        );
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
            if mean.is_finite() {
                let net = model.valid();
                let reached = if cfg.select_episodes > 0 {
                    selection_successes(&net, cfg.select_episodes, cfg.seed)
                } else {
                    0
                };
                let better = best.as_ref().is_none_or(|(r, l, _, _)| {
                    if cfg.select_episodes > 0 {
                        reached > *r
                    } else {
                        mean < *l
                    }
                });
                if !quiet && bar.is_hidden() && cfg.select_episodes > 0 {
                    eprintln!("step {}: {reached} selection goals reached", step + 1);
                }
                checkpoints.push((step + 1, mean, reached));
                if better {
                    best = Some((reached, mean, step + 1, net));
                }
            }
        }
    }
    bar.finish();
    let (best_selection_successes, best_loss, best_step, net) =
        best.unwrap_or_else(|| (0, f64::NAN, cfg.steps, model.valid()));
    let mut success = Vec::new();
    for n in [8, 16, 28, 64] {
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
        best_step,
        best_selection_successes,
        checkpoints,
        validation_success: success,
        seconds: t0.elapsed().as_secs_f64(),
    };
    Ok((net, report))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_network_kept_is_the_checkpoint_that_reached_most_selection_goals() {
        let cfg = VinTrainConfig {
            steps: 300,
            sizes: vec![(8, 4)],
            validation_episodes: 1,
            select_episodes: 10,
            ..Default::default()
        };
        let (net, report) = train(&cfg, &VinConfig::new(), true).unwrap();
        assert_eq!(report.checkpoints.len(), 3);
        let most = report.checkpoints.iter().map(|c| c.2).max().unwrap();
        let first = report.checkpoints.iter().find(|c| c.2 == most).unwrap();
        assert_eq!(
            (report.best_step, report.best_selection_successes),
            (first.0, most)
        );
        // The figure on the card is the returned network's own, driven again.
        assert_eq!(
            selection_successes(&net, cfg.select_episodes, cfg.seed),
            report.best_selection_successes
        );
    }

    #[test]
    fn the_squeeze_weight_raises_only_labelled_cells_and_a_negative_one_is_refused() {
        let (plain, heavy) = (batch(16, 6, 9, 1.0), batch(16, 6, 9, 5.0));
        assert_eq!(plain.optimal, heavy.optimal, "the same maps and labels");
        let squeezing = heavy.valid.iter().filter(|&&w| w == 5.0).count();
        assert!(squeezing > 0, "VIN-style worlds of 16² have squeezes");
        for (p, h) in plain.valid.iter().zip(&heavy.valid) {
            assert!(*h == *p || (*p == 1.0 && *h == 5.0), "{p} -> {h}");
        }
        assert_eq!(plain.valid.iter().sum::<f32>(), plain.labelled as f32);
        let bad = VinTrainConfig {
            squeeze_weight: -1.0,
            ..Default::default()
        };
        let e = train(&bad, &VinConfig::new(), true).err().unwrap();
        assert!(e.contains("squeeze weight"), "{e}");
    }

    #[test]
    fn training_goes_on_from_init_weights_and_refuses_a_bad_file() {
        let dir = std::env::temp_dir().join(format!("goselo-vin-init-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let start = dir.join("start.bin");
        std::fs::write(&start, goselo::vin::SHIPPED_VIN_WEIGHTS).unwrap();
        // One step at a learning rate of zero: the network it returns is the one it read.
        let cfg = VinTrainConfig {
            steps: 1,
            sizes: vec![(8, 2)],
            learning_rate: 0.0,
            validation_episodes: 1,
            init: Some(start),
            ..Default::default()
        };
        let (net, _) = train(&cfg, &VinConfig::new(), true).unwrap();
        let grid = generate(MapKind::Vin, 8, 8, 3).unwrap();
        let goal = grid.free_cells().last().unwrap();
        let x = || {
            Tensor::<Cpu, 4>::from_data(
                TensorData::new(input_planes(&grid, goal), [1, 2, 8, 8]),
                &Default::default(),
            )
        };
        let shipped = goselo::vin::shipped().unwrap();
        assert_eq!(net.plan_dense(x(), 10), shipped.plan_dense(x(), 10));
        // A file that is not VIN weights: an error naming it, no training.
        let bad = dir.join("bad.bin");
        std::fs::write(&bad, b"not weights").unwrap();
        let cfg = VinTrainConfig {
            init: Some(bad.clone()),
            ..cfg
        };
        let e = train(&cfg, &VinConfig::new(), true).err().unwrap();
        assert!(e.contains(&bad.display().to_string()), "{e}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
