//! Value Iteration Networks (Tamar et al., NIPS 2016), the paper's baseline, in burn.
//!
//! Input: the whole map, two channels (obstacles, a one-hot goal). A 3x3 convolution to
//! `h_channels` and a 1x1 one make a reward map `R`; `K` value-iteration steps
//! `Q = conv(R) + conv(V)`, `V = max_a Q`; the `A` Q-values at the agent's cell go through a
//! linear layer to the 8 moves (world directions, [`crate::grid::Dir`] order). `K` grows with the map
//! ([`iterations`]), so one decision costs O(K · W · H), against GOSELO's constant cost.
//!
//! The Q-values of every cell come out of one pass; training uses them all (dense labels from
//! one Dijkstra per map), and the policy keeps them until the map or the goal changes.

use crate::grid::{Cell, Grid};
use crate::policy::{Observation, Policy};
use burn::config::Config;
use burn::module::{Initializer, Module};
use burn::nn::conv::{Conv2d, Conv2dConfig};
use burn::nn::{Linear, LinearConfig, PaddingConfig2d};
use burn::record::{BinBytesRecorder, FullPrecisionSettings, Recorder};
use burn::tensor::backend::Backend;
use burn::tensor::{Tensor, TensorData};

/// The shipped VIN weights (`goselo train-vin --seed 1`, full precision: 13 KB).
pub const SHIPPED_VIN_WEIGHTS: &[u8] = include_bytes!("../weights/vin.bin");

/// Value-iteration steps for a `w x h` map: `max(10, ceil(1.25 · max(w, h)))`, close to the
/// published 10 (8²), 20 (16²) and 36 (28²).
pub fn iterations(w: u32, h: u32) -> usize {
    ((w.max(h) as usize * 5).div_ceil(4)).max(10)
}

/// Cells per strip of the reward computation on big maps.
const STRIP_CELLS: usize = 128 * 128;

/// The network's shape (the published sizes).
#[derive(Config, Debug)]
pub struct VinConfig {
    /// Channels of the hidden layer that makes the reward map.
    #[config(default = 150)]
    pub h_channels: usize,
    /// Q channels (actions inside the value iteration).
    #[config(default = 10)]
    pub q_channels: usize,
}

/// A value iteration network.
#[derive(Module, Debug)]
pub struct Vin<B: Backend> {
    h: Conv2d<B>,
    r: Conv2d<B>,
    q: Conv2d<B>,
    w: Conv2d<B>,
    fc: Linear<B>,
}

impl VinConfig {
    pub fn init<B: Backend>(&self, device: &B::Device) -> Vin<B> {
        // Small weights as in the published code (normal, std 0.01): with the default
        // initialisation the values of K iterations grow geometrically.
        let small = Initializer::Normal {
            mean: 0.0,
            std: 0.01,
        };
        let conv3 = |i: usize, o: usize, bias: bool| {
            Conv2dConfig::new([i, o], [3, 3])
                .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
                .with_bias(bias)
                .with_initializer(small.clone())
                .init(device)
        };
        Vin {
            h: conv3(2, self.h_channels, true),
            r: Conv2dConfig::new([self.h_channels, 1], [1, 1])
                .with_bias(false)
                .with_initializer(small.clone())
                .init(device),
            q: conv3(1, self.q_channels, false),
            w: conv3(1, self.q_channels, false),
            fc: LinearConfig::new(self.q_channels, 8)
                .with_bias(false)
                .with_initializer(small.clone())
                .init(device),
        }
    }
}

impl<B: Backend> Vin<B> {
    /// Logits of the 8 moves at every cell: `[N · H · W, 8]`, row `(n · H + y) · W + x`, for
    /// inputs `[N, 2, H, W]` and `k` iterations.
    pub fn forward_dense(&self, x: Tensor<B, 4>, k: usize) -> Tensor<B, 2> {
        let [n, _, h, w] = x.dims();
        let r = self.reward(x);
        let qr = self.q.forward(r);
        let mut q = qr.clone();
        for _ in 0..k {
            let v = q.max_dim(1);
            q = qr.clone() + self.w.forward(v);
        }
        let a = q.dims()[1];
        let q = q.permute([0, 2, 3, 1]).reshape([n * h * w, a]);
        self.fc.forward(q)
    }

    /// The logits of [`Vin::forward_dense`] for one map (`x`: `[1, 2, H, W]`), flat: 8 per
    /// cell, cells row-major. It runs the recurrence and the last layer in plain Rust
    /// ([`value_iteration`]) rather than as `k` burn convolutions of one channel each. The
    /// same numbers up to float rounding (test `the_plain_iteration_gives_burns_logits`), at
    /// a fraction of the time (docs/experiments/log.md, "The scalability table"). Inference only: training
    /// needs burn's graph.
    pub fn plan_dense(&self, x: Tensor<B, 4>, k: usize) -> Vec<f32> {
        let [_, _, h, w] = x.dims();
        let qr = floats(self.q.forward(self.reward(x)));
        let kernels: Vec<[f32; 9]> = floats(self.w.weight.val())
            .chunks_exact(9)
            .map(|c| c.try_into().expect("3x3 kernels"))
            .collect();
        let q = value_iteration(&qr, &kernels, w, h, k);
        // The last layer, 10 Q channels to 8 moves (burn's Linear weight is `[in, out]`).
        let fc = floats(self.fc.weight.val());
        let (a_n, cells) = (kernels.len(), w * h);
        let mut out = vec![0.0; cells * 8];
        for (cell, row) in out.chunks_exact_mut(8).enumerate() {
            for a in 0..a_n {
                let qa = q[a * cells + cell];
                for (o, f) in row.iter_mut().zip(&fc[a * 8..a * 8 + 8]) {
                    *o += qa * f;
                }
            }
        }
        out
    }

    /// The reward map `[N, 1, H, W]`. On big maps the hidden layer (`h_channels` planes of
    /// the whole map: 600 MB at 1024²) is computed in strips of rows with a one-row halo,
    /// which gives the same numbers.
    fn reward(&self, x: Tensor<B, 4>) -> Tensor<B, 4> {
        let [_, _, h, w] = x.dims();
        let strip = (STRIP_CELLS / w.max(1)).max(1);
        if h <= strip {
            return self.r.forward(self.h.forward(x));
        }
        let mut parts = Vec::new();
        for y0 in (0..h).step_by(strip) {
            let y1 = (y0 + strip).min(h);
            let (a, b) = (y0.saturating_sub(1), (y1 + 1).min(h));
            let part = self
                .r
                .forward(self.h.forward(x.clone().narrow(2, a, b - a)));
            parts.push(part.narrow(2, y0 - a, y1 - y0));
        }
        Tensor::cat(parts, 2)
    }

    pub fn to_bytes(&self) -> Vec<u8> {
        BinBytesRecorder::<FullPrecisionSettings>::default()
            .record(self.clone().into_record(), ())
            .expect("recording to memory cannot fail")
    }

    pub fn from_bytes(
        config: &VinConfig,
        bytes: &[u8],
        device: &B::Device,
    ) -> Result<Self, crate::weights::WeightsError> {
        crate::weights::load::<B, _, FullPrecisionSettings>(
            config.init::<B>(device),
            bytes,
            device,
            "the VIN weights",
        )
    }
}

fn floats<B: Backend, const D: usize>(t: Tensor<B, D>) -> Vec<f32> {
    t.into_data()
        .convert::<f32>()
        .into_vec()
        .unwrap_or_default()
}

/// `k` steps of value iteration on a `w x h` map: `V = max_a Q`, `Q = QR + conv3x3(V)` with
/// one 3x3 kernel per Q channel (row-major, cross-correlation as burn's convolution, zero
/// padding), starting from `Q = QR`. `qr` and the result are channel-planar, `[A · H · W]`;
/// `A = kernels.len()`. The recurrence of [`Vin::forward_dense`]: the cost of one step is
/// `9 · A` multiply-adds per cell, so a plan costs `O(k · W · H)`.
///
/// Panics if `qr` does not hold `A · W · H` values.
///
/// ```
/// use goselo::vin::value_iteration;
/// // One channel, a kernel that adds the left neighbour's value: 1, 2, 3 along the row.
/// let from_left = [[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0]];
/// assert_eq!(value_iteration(&[1.0, 1.0, 1.0], &from_left, 3, 1, 3), vec![1.0, 2.0, 3.0]);
/// ```
pub fn value_iteration(qr: &[f32], kernels: &[[f32; 9]], w: usize, h: usize, k: usize) -> Vec<f32> {
    let cells = w * h;
    assert_eq!(qr.len(), kernels.len() * cells, "qr must be A x H x W");
    if k == 0 || cells == 0 {
        return qr.to_vec();
    }
    // V with a border of zeros (the convolution's padding), row stride `pw`.
    let pw = w + 2;
    let mut v = vec![0.0f32; pw * (h + 2)];
    let mut best = vec![f32::NEG_INFINITY; w];
    let inner = |v: &mut [f32], y: usize, row: &[f32]| {
        v[(y + 1) * pw + 1..(y + 1) * pw + 1 + w].copy_from_slice(row);
    };
    // The first V: the max over the channels of QR.
    for y in 0..h {
        best.fill(f32::NEG_INFINITY);
        for a in 0..kernels.len() {
            for (b, &q) in best
                .iter_mut()
                .zip(&qr[a * cells + y * w..a * cells + (y + 1) * w])
            {
                *b = b.max(q);
            }
        }
        inner(&mut v, y, &best);
    }
    // `conv` adds kernel `kern` over V around row `y` to `acc` (one row of W values).
    let conv = |v: &[f32], y: usize, kern: &[f32; 9], acc: &mut [f32]| {
        for (ky, r) in v[y * pw..(y + 3) * pw].chunks_exact(pw).enumerate() {
            let (k0, k1, k2) = (kern[3 * ky], kern[3 * ky + 1], kern[3 * ky + 2]);
            for (x, o) in acc.iter_mut().enumerate() {
                *o += k0 * r[x] + k1 * r[x + 1] + k2 * r[x + 2];
            }
        }
    };
    let mut next = v.clone();
    let mut acc = vec![0.0f32; w];
    for _ in 1..k {
        for y in 0..h {
            best.fill(f32::NEG_INFINITY);
            for (a, kern) in kernels.iter().enumerate() {
                acc.copy_from_slice(&qr[a * cells + y * w..a * cells + (y + 1) * w]);
                conv(&v, y, kern, &mut acc);
                for (b, &q) in best.iter_mut().zip(&acc) {
                    *b = b.max(q);
                }
            }
            inner(&mut next, y, &best);
        }
        std::mem::swap(&mut v, &mut next);
    }
    // The last Q = QR + conv(V).
    let mut q = qr.to_vec();
    for (a, kern) in kernels.iter().enumerate() {
        for y in 0..h {
            conv(
                &v,
                y,
                kern,
                &mut q[a * cells + y * w..a * cells + (y + 1) * w],
            );
        }
    }
    q
}

/// The two input planes of one map and goal, row-major: obstacles, then the goal.
pub fn input_planes(grid: &Grid, goal: Cell) -> Vec<f32> {
    let mut x: Vec<f32> = grid.cells().iter().map(|&b| b as u8 as f32).collect();
    let mut g = vec![0.0; grid.len()];
    if grid.contains(goal) {
        g[grid.index(goal)] = 1.0;
    }
    x.extend(g);
    x
}

/// The shipped VIN on the CPU backend.
pub fn shipped() -> Result<Vin<crate::model::Cpu>, crate::weights::WeightsError> {
    Vin::from_bytes(&VinConfig::new(), SHIPPED_VIN_WEIGHTS, &Default::default())
}

/// VIN as a navigation policy. The value iteration runs again whenever the map or the goal
/// changes (every step in unknown terrain, where the known map grows).
pub struct VinPolicy<B: Backend = crate::model::Cpu> {
    net: Vin<B>,
    device: B::Device,
    /// `(map version, goal, width, logits of every cell)`.
    cache: Option<(u64, Cell, u32, Vec<f32>)>,
    runs: u64,
}

impl VinPolicy<crate::model::Cpu> {
    pub fn shipped() -> Result<Self, crate::weights::WeightsError> {
        Ok(Self::new(shipped()?, Default::default()))
    }
}

impl<B: Backend> VinPolicy<B> {
    pub fn new(net: Vin<B>, device: B::Device) -> Self {
        VinPolicy {
            net,
            device,
            cache: None,
            runs: 0,
        }
    }

    /// How many times the value iteration ran.
    pub fn runs(&self) -> u64 {
        self.runs
    }

    /// Logits `[W · H · 8]` of every cell of `grid` for `goal` (one full value iteration).
    pub fn plan(&self, grid: &Grid, goal: Cell) -> Vec<f32> {
        let (w, h) = (grid.width() as usize, grid.height() as usize);
        let x = Tensor::<B, 4>::from_data(
            TensorData::new(input_planes(grid, goal), [1, 2, h, w]),
            &self.device,
        );
        let k = iterations(grid.width(), grid.height());
        self.net.plan_dense(x, k)
    }
}

impl<B: Backend> Policy for VinPolicy<B> {
    fn name(&self) -> &'static str {
        "vin"
    }

    fn scores(&mut self, obs: &Observation) -> [f32; 8] {
        let stale = match &self.cache {
            Some((v, g, w, _)) => *v != obs.map_version || *g != obs.goal || *w != obs.grid.width(),
            None => true,
        };
        if stale {
            self.runs += 1;
            let logits = self.plan(obs.grid, obs.goal);
            self.cache = Some((obs.map_version, obs.goal, obs.grid.width(), logits));
        }
        let logits = &self.cache.as_ref().expect("just set").3;
        let i = obs.grid.index(obs.agent) * 8;
        let mut out = [f32::NEG_INFINITY; 8];
        if let Some(l) = logits.get(i..i + 8) {
            out.copy_from_slice(l);
        }
        for v in out.iter_mut().filter(|v| v.is_nan()) {
            *v = f32::NEG_INFINITY;
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn iterations_grow_with_the_map() {
        assert_eq!(iterations(8, 8), 10);
        assert_eq!(iterations(16, 16), 20);
        assert_eq!(iterations(28, 28), 35);
        assert_eq!(iterations(64, 32), 80);
    }

    #[test]
    fn dense_logits_have_one_row_per_cell() {
        let device = Default::default();
        let net: Vin<crate::model::Cpu> = VinConfig::new().init(&device);
        let g = Grid::new(5, 3).unwrap();
        let x = Tensor::from_data(
            TensorData::new(input_planes(&g, Cell::new(4, 2)), [1, 2, 3, 5]),
            &device,
        );
        assert_eq!(net.forward_dense(x, 3).dims(), [15, 8]);
    }

    #[test]
    fn the_plain_iteration_gives_burns_logits() {
        let net = shipped().unwrap();
        for (kind, w, h, seed) in [
            (crate::generate::MapKind::Vin, 28, 28, 1),
            (crate::generate::MapKind::Noise, 37, 23, 2),
            (crate::generate::MapKind::Rooms, 64, 48, 3),
        ] {
            let g = crate::generate::generate(kind, w, h, seed).unwrap();
            let goal = g.free_cells().last().unwrap();
            let x = || {
                Tensor::<crate::model::Cpu, 4>::from_data(
                    TensorData::new(input_planes(&g, goal), [1, 2, h as usize, w as usize]),
                    &Default::default(),
                )
            };
            for k in [0, 1, 2, iterations(w, h)] {
                let burn: Vec<f32> = net.forward_dense(x(), k).into_data().into_vec().unwrap();
                let plain = net.plan_dense(x(), k);
                assert_eq!(burn.len(), plain.len());
                let scale = burn.iter().fold(0.0f32, |m, v| m.max(v.abs()));
                let worst = burn
                    .iter()
                    .zip(&plain)
                    .fold(0.0f32, |m, (a, b)| m.max((a - b).abs()));
                assert!(
                    worst <= 1e-4 * scale.max(1.0),
                    "{kind:?} k {k}: {worst} of {scale}"
                );
                // The same move at every free cell, ties aside.
                let best = |l: &[f32]| (0..8).max_by(|&i, &j| l[i].total_cmp(&l[j])).unwrap();
                for c in g.free_cells() {
                    let i = g.index(c) * 8;
                    let (a, b) = (&burn[i..i + 8], &plain[i..i + 8]);
                    if (a[best(a)] - a[best(b)]).abs() > 1e-4 * scale.max(1.0) {
                        panic!("{kind:?} k {k} at {c:?}: {a:?} against {b:?}");
                    }
                }
            }
        }
    }

    #[test]
    fn the_reward_in_strips_equals_the_whole() {
        let device = Default::default();
        let net: Vin<crate::model::Cpu> = VinConfig::new().init(&device);
        let g = crate::generate::generate(crate::generate::MapKind::Noise, 200, 170, 3).unwrap();
        let x = Tensor::<crate::model::Cpu, 4>::from_data(
            TensorData::new(input_planes(&g, Cell::new(9, 9)), [1, 2, 170, 200]),
            &device,
        );
        let whole: Vec<f32> = net
            .r
            .forward(net.h.forward(x.clone()))
            .into_data()
            .into_vec()
            .unwrap();
        let strips: Vec<f32> = net.reward(x).into_data().into_vec().unwrap();
        assert_eq!(whole.len(), strips.len());
        let worst = whole
            .iter()
            .zip(&strips)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f32::max);
        assert!(worst < 1e-5, "{worst}");
    }
}
