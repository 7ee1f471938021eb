//! The network: a small CNN on the GOSELO map (burn `Module` + `Config`), its shipped weights,
//! and the policy that drives the navigator with it.
//!
//! Input `[N, 6, S, S]`, three stride-2 3x3 convolutions with ReLU, a hidden fully connected
//! layer and 8 outputs, one per direction class in the goal-aligned frame (class 6 = towards
//! the goal). The authors used AlexNet (58 M parameters at 224²); this one has 0.16 M.

use crate::encoder::{Encoding, InputKind};
use crate::policy::{Observation, Policy};
use burn::config::Config;
use burn::module::Module;
use burn::nn::conv::{Conv2d, Conv2dConfig};
use burn::nn::{Linear, LinearConfig, PaddingConfig2d};
use burn::record::{BinBytesRecorder, HalfPrecisionSettings, Recorder};
use burn::tensor::activation::relu;
use burn::tensor::backend::Backend;
use burn::tensor::{Tensor, TensorData};

/// The inference backend: burn's ndarray backend on the CPU (natively and in wasm).
pub type Cpu = burn::backend::NdArray<f32>;

/// The shipped weights (half precision, burn's binary record).
pub const SHIPPED_WEIGHTS: &[u8] = include_bytes!("../weights/goselo.bin");

/// The network's shape.
#[derive(Config, Debug)]
pub struct GoseloNetConfig {
    /// Input channels: [`CHANNELS`](crate::encoder::CHANNELS) for the GOSELO map, more for
    /// [`InputKind::GoseloLocal`].
    #[config(default = 6)]
    pub in_channels: usize,
    /// Input side S.
    #[config(default = 32)]
    pub input: usize,
    /// Channels of the three convolutions.
    #[config(default = "[12, 24, 48]")]
    pub channels: [usize; 3],
    /// Width of the hidden fully connected layer.
    #[config(default = 192)]
    pub hidden: usize,
}

/// The GOSELO CNN.
#[derive(Module, Debug)]
pub struct GoseloNet<B: Backend> {
    conv1: Conv2d<B>,
    conv2: Conv2d<B>,
    conv3: Conv2d<B>,
    fc1: Linear<B>,
    fc2: Linear<B>,
}

impl GoseloNetConfig {
    /// A network with freshly initialised weights.
    pub fn init<B: Backend>(&self, device: &B::Device) -> GoseloNet<B> {
        let [c1, c2, c3] = self.channels;
        let conv = |i: usize, o: usize| {
            Conv2dConfig::new([i, o], [3, 3])
                .with_stride([2, 2])
                .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
                .init(device)
        };
        let side = self.input.div_ceil(8);
        GoseloNet {
            conv1: conv(self.in_channels, c1),
            conv2: conv(c1, c2),
            conv3: conv(c2, c3),
            fc1: LinearConfig::new(c3 * side * side, self.hidden).init(device),
            fc2: LinearConfig::new(self.hidden, 8).init(device),
        }
    }

    /// How many parameters a network of this shape has; `None` past `usize`.
    pub fn parameters(&self) -> Option<usize> {
        let [c1, c2, c3] = self.channels;
        let side = self.input.div_ceil(8);
        let conv = |i: usize, o: usize| i.checked_mul(o)?.checked_mul(9)?.checked_add(o);
        let linear = |i: usize, o: usize| i.checked_mul(o)?.checked_add(o);
        let flat = c3.checked_mul(side)?.checked_mul(side)?;
        [
            conv(self.in_channels, c1)?,
            conv(c1, c2)?,
            conv(c2, c3)?,
            linear(flat, self.hidden)?,
            linear(self.hidden, 8)?,
        ]
        .into_iter()
        .try_fold(0usize, |n, p| n.checked_add(p))
    }
}

impl<B: Backend> GoseloNet<B> {
    /// Logits `[N, 8]` for inputs `[N, 6, S, S]`.
    pub fn forward(&self, x: Tensor<B, 4>) -> Tensor<B, 2> {
        let x = relu(self.conv1.forward(x));
        let x = relu(self.conv2.forward(x));
        let x = relu(self.conv3.forward(x));
        let x: Tensor<B, 2> = x.flatten(1, 3);
        let x = relu(self.fc1.forward(x));
        self.fc2.forward(x)
    }

    /// The same logits as [`GoseloNet::forward`], computed as the policy computes them
    /// ([`Inference`]). Not for training: the gradients of `forward` are the ones measured.
    pub fn infer(&self, x: Tensor<B, 4>) -> Tensor<B, 2> {
        let device = x.device();
        let dims = x.dims();
        let v = Inference::new(self, &device).logits(&host_floats(x), dims);
        Tensor::from_data(TensorData::new(v, [dims[0], 8]), &device)
    }

    /// The input this network takes: its channels, and the largest side (a multiple of 8;
    /// every side from 7 less up to it gives the same feature map).
    pub fn input_shape(&self) -> (usize, usize) {
        let [_, channels, _, _] = self.conv1.weight.val().dims();
        let [c3, _, _, _] = self.conv3.weight.val().dims();
        let [flat, _] = self.fc1.weight.val().dims();
        let side = ((flat / c3.max(1)) as f64).sqrt().round() as usize;
        (channels, side * 8)
    }

    /// The weights as bytes (half precision).
    pub fn to_bytes(&self) -> Vec<u8> {
        BinBytesRecorder::<HalfPrecisionSettings>::default()
            .record(self.clone().into_record(), ())
            .expect("recording to memory cannot fail")
    }

    /// Loads weights written by [`GoseloNet::to_bytes`] into a network of shape `config`.
    pub fn from_bytes(
        config: &GoseloNetConfig,
        bytes: &[u8],
        device: &B::Device,
    ) -> Result<Self, String> {
        crate::weights::load::<B, _, HalfPrecisionSettings>(
            config.init::<B>(device),
            bytes,
            device,
            "the weights",
        )
    }
}

/// A [`GoseloNet`] prepared for the policy's passes (batches of one or two): the logits of
/// [`GoseloNet::forward`] within float rounding, in fewer and cheaper steps.
///
/// * Each convolution is im2col on the host and one burn matrix product (ndarray backend) of
///   its weights, reshaped once to `[O, 9C]`, by the columns of the whole batch; bias, ReLU
///   and layout on the host. In wasm under node burn's direct stride-2 convolution made one
///   mirrored decision's network pass 1.4-2.2 ms, the im2col of burn's strided views
///   1.0-1.6 ms (README, "Decision time"); the host im2col skips their copies.
/// * The two fully connected layers are matrix-vector products on the host, with their
///   weights copied out once. For a batch of two, burn's matrix product (matrixmultiply's
///   8x8 tiles) computed four times the sums it kept; one mirrored decision took 14 % less
///   time in node without it (an A/B run as `scripts/bench-ab.mjs` makes them).
pub struct Inference<B: Backend> {
    convs: Vec<(Tensor<B, 2>, Vec<f32>)>,
    dense: [Dense; 2],
    device: B::Device,
}

/// A fully connected layer on the host: `y = x W + b`, `W` row-major `[in, out]`.
struct Dense {
    weight: Vec<f32>,
    bias: Vec<f32>,
}

impl Dense {
    fn of<B: Backend>(layer: &Linear<B>) -> Dense {
        let weight = layer.weight.val();
        let out = weight.dims()[1];
        Dense {
            weight: host_floats(weight),
            bias: match &layer.bias {
                Some(b) => host_floats(b.val()),
                None => vec![0.0; out],
            },
        }
    }

    /// `y = x W + b` for each of the `x.len() / in` rows of `x`, ReLU applied when `relu`.
    fn apply(&self, x: &[f32], relu: bool) -> Vec<f32> {
        let out = self.bias.len();
        let inputs = self.weight.len() / out.max(1);
        let mut y = Vec::with_capacity(x.len() / inputs.max(1) * out);
        for x in x.chunks_exact(inputs.max(1)) {
            let start = y.len();
            y.extend_from_slice(&self.bias);
            let row = &mut y[start..];
            for (xi, w) in x.iter().zip(self.weight.chunks_exact(out.max(1))) {
                row.iter_mut().zip(w).for_each(|(yo, wo)| *yo += xi * wo);
            }
        }
        if relu {
            y.iter_mut().for_each(|v| *v = v.max(0.0));
        }
        y
    }
}

impl<B: Backend> Inference<B> {
    /// `net`'s weights, laid out for the passes.
    pub fn new(net: &GoseloNet<B>, device: &B::Device) -> Self {
        let convs = [&net.conv1, &net.conv2, &net.conv3]
            .into_iter()
            .map(|conv| {
                let weight = conv.weight.val();
                let [out, c, kh, kw] = weight.dims();
                let bias = match &conv.bias {
                    Some(b) => host_floats(b.val()),
                    None => vec![0.0; out],
                };
                (weight.reshape([out, c * kh * kw]), bias)
            })
            .collect();
        Inference {
            convs,
            dense: [Dense::of(&net.fc1), Dense::of(&net.fc2)],
            device: device.clone(),
        }
    }

    /// The logits `[N * 8]` of the inputs `x`, `[N, C, S, S]` row-major.
    pub fn logits(&self, x: &[f32], dims: [usize; 4]) -> Vec<f32> {
        let (mut a, mut dims) = (None, dims);
        for (weight, bias) in &self.convs {
            let input = a.as_deref().unwrap_or(x);
            let (y, d) = conv_as_matmul(weight, bias, input, dims, &self.device);
            (a, dims) = (Some(y), d);
        }
        let hidden = self.dense[0].apply(&a.unwrap_or_default(), true);
        self.dense[1].apply(&hidden, false)
    }
}

/// A tensor's numbers as `f32` on the host (the ndarray backend's own buffer when it can).
fn host_floats<B: Backend, const D: usize>(t: Tensor<B, D>) -> Vec<f32> {
    let n = t.shape().num_elements();
    // `convert` makes the data f32, so `into_vec` cannot fail; zeros keep it total.
    t.into_data()
        .convert::<f32>()
        .into_vec()
        .unwrap_or_else(|_| vec![0.0; n])
}

/// One of the network's convolutions (3x3, stride 2, padding 1, as [`GoseloNetConfig::init`]
/// makes them; `weight` reshaped to `[O, 9C]`) and its ReLU, on `x` (`[N, C, H, W]`
/// row-major, on the host): im2col on the host into a `[9C, N·H'W']` matrix (zero where the
/// padding is), the weights times it (one matrix product for the whole batch), then on the
/// host the bias, the ReLU and the `[N, O, H', W']` order. The same sums as
/// `conv.forward(x)` in another order. Returns the output and its dimensions.
fn conv_as_matmul<B: Backend>(
    weight: &Tensor<B, 2>,
    bias: &[f32],
    x: &[f32],
    [n, c, h, w]: [usize; 4],
    device: &B::Device,
) -> (Vec<f32>, [usize; 4]) {
    const K: usize = 3;
    let (ho, wo) = (h.div_ceil(2), w.div_ceil(2));
    let (rows, hw) = (c * K * K, ho * wo);
    let mut columns = vec![0.0f32; rows * n * hw];
    for (r, row) in columns.chunks_exact_mut(n * hw).enumerate() {
        // Row r of the columns: channel r / 9, kernel offset (r % 9) / 3, r % 3 (the order of
        // the weights' [C, 3, 3]).
        let (ci, kh, kw) = (r / (K * K), (r % (K * K)) / K, r % K);
        // Output columns whose input column 2·ox + kw - 1 lies inside (the rest is padding).
        let lo = usize::from(kw == 0);
        let hi = wo.min((w + 1 - kw).div_ceil(2));
        for (b, dst) in row.chunks_exact_mut(hw).enumerate() {
            let src = &x[(b * c + ci) * h * w..][..h * w];
            for (oy, dst) in dst.chunks_exact_mut(wo).enumerate() {
                // Input row 2·oy + kh - 1; the padding row reads 0.
                let Some(y) = (2 * oy + kh).checked_sub(1).filter(|&y| y < h) else {
                    continue;
                };
                let src = src[y * w..][2 * lo + kw - 1..].iter().step_by(2);
                dst[lo..hi].iter_mut().zip(src).for_each(|(d, s)| *d = *s);
            }
        }
    }
    let columns: Tensor<B, 2> = Tensor::from_data(TensorData::new(columns, [rows, n * hw]), device);
    let out = weight.dims()[0];
    let y = host_floats(weight.clone().matmul(columns));
    let mut result = vec![0.0f32; n * out * hw];
    for (o, (y, bias)) in y.chunks_exact(n * hw).zip(bias).enumerate() {
        for (b, y) in y.chunks_exact(hw).enumerate() {
            let dst = &mut result[(b * out + o) * hw..][..hw];
            dst.iter_mut()
                .zip(y)
                .for_each(|(d, v)| *d = (v + bias).max(0.0));
        }
    }
    (result, [n, out, ho, wo])
}

/// Where the training command writes, and `goselo eval` reads, the weights for `input`
/// (relative to the repository root).
pub fn weights_path(input: InputKind) -> std::path::PathBuf {
    std::path::PathBuf::from(format!("weights/{}.bin", input.name()))
}

/// The weights for `input` and the shape of the network they fit: the embedded ones for GOSELO
/// ([`shipped_config`]), else `weights/<input>.bin` read from the current folder or this
/// crate's (the baselines are not embedded in the web build), shaped as the card beside it
/// says ([`crate::card::network_of_card`]; [`config_for`] when there is no card).
pub fn load_weights(input: InputKind) -> Result<(GoseloNetConfig, Vec<u8>), String> {
    if input == InputKind::Goselo {
        return Ok((shipped_config(), SHIPPED_WEIGHTS.to_vec()));
    }
    let rel = weights_path(input);
    let here = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(&rel);
    let (path, bytes) = match std::fs::read(&rel) {
        Ok(b) => (rel, b),
        Err(_) => {
            let b =
                std::fs::read(&here).map_err(|e| format!("cannot read {}: {e}", here.display()))?;
            (here, b)
        }
    };
    let config = crate::card::network_of_card(&path.with_extension("json"))
        .transpose()?
        .unwrap_or_else(|| config_for(input));
    Ok((config, bytes))
}

/// The shape of the shipped network.
pub fn shipped_config() -> GoseloNetConfig {
    GoseloNetConfig::new()
}

/// The shipped network on the CPU backend.
pub fn shipped() -> Result<GoseloNet<Cpu>, String> {
    GoseloNet::from_bytes(&shipped_config(), SHIPPED_WEIGHTS, &Default::default())
}

/// The network shape for `input` at the shipped sizes.
pub fn config_for(input: InputKind) -> GoseloNetConfig {
    shipped_config().with_in_channels(input.channels())
}

/// One encoding as a `[1, C, S, S]` tensor.
pub fn input_tensor<B: Backend>(enc: &Encoding, device: &B::Device) -> Tensor<B, 4> {
    let s = enc.size;
    Tensor::from_data(
        TensorData::new(enc.data.clone(), [1, enc.data.len() / (s * s), s, s]),
        device,
    )
}

/// Drives the navigator with the network: class logits mapped to world directions.
pub struct CnnPolicy<B: Backend = Cpu> {
    net: GoseloNet<B>,
    inference: Inference<B>,
    input: InputKind,
    mirror: bool,
    escape: bool,
}

impl CnnPolicy<Cpu> {
    /// The policy with the shipped weights.
    pub fn shipped() -> Result<Self, String> {
        Ok(Self::with_input(
            shipped()?,
            Default::default(),
            InputKind::Goselo,
        ))
    }
}

impl<B: Backend> CnnPolicy<B> {
    /// A GOSELO policy with `net`.
    pub fn new(net: GoseloNet<B>, device: B::Device) -> Self {
        Self::with_input(net, device, InputKind::Goselo)
    }

    /// A policy that shows `net` the input `input` (a baseline's, for the ablations).
    pub fn with_input(net: GoseloNet<B>, device: B::Device, input: InputKind) -> Self {
        CnnPolicy {
            inference: Inference::new(&net, &device),
            net,
            input,
            mirror: false,
            escape: true,
        }
        .with_mirror_average(true)
    }

    /// The paper's rollout: one forward pass, no mirror averaging, no loop escape (what the
    /// training command rolls out and validates, so that the shipped weights reproduce).
    pub fn plain(net: GoseloNet<B>, device: B::Device, input: InputKind) -> Self {
        Self::with_input(net, device, input)
            .with_mirror_average(false)
            .with_loop_escape(false)
    }

    /// Loop escape on or off ([`crate::navigator::LOOP_VISITS`]; on by default).
    pub fn with_loop_escape(mut self, on: bool) -> Self {
        self.escape = on;
        self
    }

    /// Also show the network the encoding mirrored left-right (about the line from the agent
    /// to the goal, an exact symmetry of the goal-aligned inputs) and average the two outputs
    /// (on by default). Ignored for the reactive input, which is not goal-aligned.
    pub fn with_mirror_average(mut self, on: bool) -> Self {
        self.mirror = on && self.input != InputKind::Reactive;
        self
    }

    /// Logits of the 8 classes (goal-aligned frame) for one encoding.
    pub fn logits(&self, enc: &Encoding) -> [f32; 8] {
        let s = enc.size;
        let c = enc.data.len() / (s * s);
        let mut l = [0.0; 8];
        if !self.mirror {
            let v = self.inference.logits(&enc.data, [1, c, s, s]);
            l.copy_from_slice(&v[..8]);
            return l;
        }
        let mut both = enc.data.clone();
        both.extend(enc.data.chunks(s).flat_map(|row| row.iter().rev()));
        let v = self.inference.logits(&both, [2, c, s, s]);
        for (k, out) in l.iter_mut().enumerate() {
            *out = 0.5 * (v[k] + v[8 + crate::dataset::mirror_class(k)]);
        }
        l
    }
}

impl<B: Backend> Policy for CnnPolicy<B> {
    fn name(&self) -> &'static str {
        match self.input {
            InputKind::Goselo => "cnn",
            InputKind::NoVisits => "novisits",
            InputKind::Reactive => "reactive",
            InputKind::GoseloLocal => "cnn-local",
            InputKind::GoseloSqrt => "cnn-sqrt",
            InputKind::GoseloNear => "cnn-near",
        }
    }

    fn input(&self) -> Option<InputKind> {
        Some(self.input)
    }

    fn check_encoding_size(&self, size: usize) -> Result<(), String> {
        let (channels, side) = self.net.input_shape();
        let want = self.input.channels();
        if channels == want && size.div_ceil(8) * 8 == side {
            return Ok(());
        }
        Err(format!(
            "the {} policy's network takes {channels} channels of side {} to {side}; the \
             navigator encodes {want} channels of side {size}",
            self.name(),
            side.saturating_sub(7),
        ))
    }

    fn escapes_loops(&self) -> bool {
        self.escape
    }

    fn scores(&mut self, obs: &Observation) -> [f32; 8] {
        let Some(enc) = obs.encoding else {
            return [0.0; 8];
        };
        let logits = self.logits(enc);
        let mut out = [f32::NEG_INFINITY; 8];
        for (k, &v) in logits.iter().enumerate() {
            out[enc.frame.world_dir(k).index()] = v;
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_navigator_refuses_a_network_made_for_another_input_side() {
        use crate::grid::{Cell, CornerRule, Grid};
        use crate::navigator::Navigator;
        let net = GoseloNetConfig::new()
            .with_input(20)
            .init::<Cpu>(&Default::default());
        assert_eq!(net.input_shape(), (6, 24));
        assert_eq!(shipped().unwrap().input_shape(), (6, 32));
        let nav = |size: usize, policy: Box<dyn crate::policy::Policy>| {
            let (s, g) = (Cell::new(1, 1), Cell::new(8, 8));
            Navigator::new(
                Grid::new(10, 10).unwrap(),
                s,
                g,
                CornerRule::Cut,
                policy,
                size,
            )
        };
        // Before, the navigator took it and its first step panicked in burn's matmul.
        let err = nav(8, Box::new(CnnPolicy::shipped().unwrap()))
            .err()
            .unwrap()
            .to_string();
        assert_eq!(
            err,
            "the cnn policy's network takes 6 channels of side 25 to 32; the navigator \
             encodes 6 channels of side 8"
        );
        for size in [17, 24] {
            let policy = CnnPolicy::new(net.clone(), Default::default());
            let mut n = nav(size, Box::new(policy)).unwrap();
            n.step();
            assert_eq!(n.steps(), 1);
        }
        let mut n = nav(32, Box::new(crate::policy::GreedyPolicy)).unwrap();
        let policy = CnnPolicy::new(net.clone(), Default::default());
        assert!(n.set_policy(Box::new(policy)).is_err());
        assert_eq!(n.policy_name(), "greedy", "the policy is kept");
        let local = CnnPolicy::with_input(net, Default::default(), InputKind::GoseloLocal);
        assert!(
            nav(24, Box::new(local)).is_err(),
            "6 channels, the local view has 8"
        );
    }

    #[test]
    fn the_parameter_count_is_what_init_builds() {
        for config in [
            shipped_config(),
            GoseloNetConfig::new()
                .with_in_channels(7)
                .with_input(20)
                .with_channels([3, 5, 9])
                .with_hidden(11),
        ] {
            let net = config.init::<Cpu>(&Default::default());
            assert_eq!(config.parameters(), Some(net.num_params()));
        }
        assert_eq!(shipped_config().parameters(), Some(162_884));
        assert_eq!(
            GoseloNetConfig::new().with_hidden(usize::MAX).parameters(),
            None
        );
    }

    #[test]
    fn each_network_loads_with_the_shape_on_its_card() {
        // GOSELO's shape is the config default (its weights are embedded), the baselines'
        // are read from their cards: all must match what the training command wrote.
        for input in [InputKind::Goselo, InputKind::NoVisits, InputKind::Reactive] {
            let (config, bytes) = load_weights(input).unwrap();
            let card = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join(weights_path(input))
                .with_extension("json");
            let on_card = crate::card::network_of_card(&card).unwrap().unwrap();
            let shape = |c: &GoseloNetConfig| (c.in_channels, c.input, c.channels, c.hidden);
            assert_eq!(shape(&config), shape(&on_card), "{input:?}");
            GoseloNet::<Cpu>::from_bytes(&config, &bytes, &Default::default()).unwrap();
        }
    }

    /// `[n, c, side, side]` numbers in [-1, 1) that repeat (no random generator needed).
    fn input(n: usize, c: usize, side: usize) -> Tensor<Cpu, 4> {
        let data = (0..n * c * side * side)
            .map(|i| ((i * 7919) % 1000) as f32 / 500.0 - 1.0)
            .collect();
        Tensor::from_data(
            TensorData::new(data, [n, c, side, side]),
            &Default::default(),
        )
    }

    fn floats(t: Tensor<Cpu, 2>) -> Vec<f32> {
        t.into_data().into_vec().unwrap()
    }

    #[test]
    fn inference_gives_the_logits_of_the_convolutions() {
        // The shipped network, batches of one and two (mirror averaging), and a fresh one on
        // an odd-sided input (20 → 10 → 5 → 3) with another channel count.
        let net = shipped().unwrap();
        let fresh = GoseloNetConfig::new()
            .with_in_channels(7)
            .with_input(20)
            .init::<Cpu>(&Default::default());
        for (net, x) in [
            (&net, input(1, 6, 32)),
            (&net, input(2, 6, 32)),
            (&fresh, input(2, 7, 20)),
        ] {
            let want = floats(net.forward(x.clone()));
            let got = floats(net.infer(x));
            assert_eq!(got.len(), want.len());
            for (g, w) in got.iter().zip(&want) {
                assert!(
                    (g - w).abs() <= 1e-4 * w.abs().max(1.0),
                    "{got:?} against {want:?}"
                );
            }
        }
    }
}
