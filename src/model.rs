//! The network: a small CNN on the GOSELO map (burn `Module` + `Config`), its shipped weights,
//! and the policy that drives the navigator with it.
//!
//! Input `[N, 6, S, S]`, three stride-2 3x3 convolutions with ReLU, a hidden fully connected
//! layer and 8 outputs, one per direction class in the goal-aligned frame (class 6 = towards
//! the goal). The authors used AlexNet (58 M parameters at 224²); this one has 0.16 M.

use crate::encoder::{Encoding, InputKind};
use crate::policy::{EncodingMismatch, Observation, Policy};
use crate::weights::WeightsError;
use burn::config::Config;
use burn::module::Module;
use burn::nn::conv::{Conv2d, Conv2dConfig};
use burn::nn::{Linear, LinearConfig, PaddingConfig2d};
use burn::record::{BinBytesRecorder, HalfPrecisionSettings, Recorder};
use burn::tensor::activation::relu;
use burn::tensor::backend::Backend;
use burn::tensor::{Tensor, TensorData};

mod compare;
mod inference;
pub use compare::{compare_weights, parameter_values, WeightsDiff};
use inference::host_floats;
pub use inference::Inference;

/// Weights for a network could not be had or compared.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ModelError {
    /// The weights are not a record of the network.
    #[error(transparent)]
    Weights(#[from] WeightsError),
    /// A baseline's weights file could not be read.
    #[error("cannot read {path}: {reason}")]
    Read { path: String, reason: String },
    /// The card beside the weights could not be read.
    #[error(transparent)]
    Card(#[from] crate::card::CardError),
    /// The card says the weights were trained on another input.
    #[error("{path} was trained on the '{trained}' input, not '{wanted}'")]
    OtherInput {
        path: String,
        trained: InputKind,
        wanted: InputKind,
    },
    /// One of two weights files to compare could not be read (`which`: first or second).
    #[error("the {which} file: {source}")]
    Compare {
        which: &'static str,
        source: WeightsError,
    },
}

/// The inference backend: burn's ndarray backend on the CPU (natively and in wasm).
pub type Cpu = burn::backend::NdArray<f32>;

/// The shipped weights as embedded: `weights/goselo.bin` packed by `goselo pack`
/// ([`crate::weights::pack`]; a test checks that they are that file packed).
pub const SHIPPED_PACKED: &[u8] = include_bytes!("../weights/goselo.q8");

/// The shipped weights: [`SHIPPED_PACKED`] unpacked, a half-precision burn binary record
/// (unpacked once).
pub fn shipped_weights() -> &'static [u8] {
    static RECORD: std::sync::OnceLock<Vec<u8>> = std::sync::OnceLock::new();
    RECORD.get_or_init(|| {
        let fresh = shipped_config().init::<Cpu>(&Default::default());
        crate::weights::pack::unpack(&fresh, SHIPPED_PACKED)
            .expect("the embedded weights unpack (the tests unpack them)")
    })
}

/// The input the shipped weights were trained on (their card, `weights/goselo.json`, says the
/// same; a test checks it): what `CnnPolicy::shipped`, `goselo eval --policy cnn`, `goselo
/// train` and the page's `cnn` policy show the network by default.
pub const SHIPPED_INPUT: InputKind = InputKind::GoseloRule;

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

    /// Loads weights written by [`GoseloNet::to_bytes`], or those packed by `goselo pack`
    /// ([`crate::weights::pack`]), into a network of shape `config`.
    pub fn from_bytes(
        config: &GoseloNetConfig,
        bytes: &[u8],
        device: &B::Device,
    ) -> Result<Self, WeightsError> {
        let unpacked;
        let bytes = if bytes.starts_with(crate::weights::pack::MAGIC) {
            unpacked = crate::weights::pack::unpack(&config.init::<B>(device), bytes)?;
            unpacked.as_slice()
        } else {
            bytes
        };
        crate::weights::load::<B, _, HalfPrecisionSettings>(
            config.init::<B>(device),
            bytes,
            device,
            "the weights",
        )
    }
}

/// Where the training command writes, and `goselo eval` reads, the weights for `input`
/// (relative to the repository root): `weights/goselo.bin` for the shipped input, else
/// `weights/<input>.bin`.
pub fn weights_path(input: InputKind) -> std::path::PathBuf {
    let name = if input == SHIPPED_INPUT {
        "goselo"
    } else {
        input.name()
    };
    std::path::PathBuf::from(format!("weights/{name}.bin"))
}

/// The weights for `input` and the shape of the network they fit: the embedded ones for
/// [`SHIPPED_INPUT`] ([`shipped_config`]), else [`weights_path`] read from the current folder
/// or this crate's (the baselines are not embedded in the web build), shaped as the card
/// beside it says ([`crate::card::trained_on`]; [`config_for`] when there is no card), and
/// an error when the card says they were trained on another input.
pub fn load_weights(input: InputKind) -> Result<(GoseloNetConfig, Vec<u8>), ModelError> {
    if input == SHIPPED_INPUT {
        return Ok((shipped_config(), shipped_weights().to_vec()));
    }
    let rel = weights_path(input);
    let here = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(&rel);
    let (path, bytes) = match std::fs::read(&rel) {
        Ok(b) => (rel, b),
        Err(_) => {
            let b = std::fs::read(&here).map_err(|e| ModelError::Read {
                path: here.display().to_string(),
                reason: e.to_string(),
            })?;
            (here, b)
        }
    };
    let card = path.with_extension("json");
    let config = match crate::card::trained_on(&card).transpose()? {
        Some((_, trained)) if trained != input => {
            return Err(ModelError::OtherInput {
                path: path.display().to_string(),
                trained,
                wanted: input,
            })
        }
        Some((config, _)) => config,
        None => config_for(input),
    };
    Ok((config, bytes))
}

/// The shape of the shipped network.
pub fn shipped_config() -> GoseloNetConfig {
    GoseloNetConfig::new().with_in_channels(SHIPPED_INPUT.channels())
}

/// The shipped network on the CPU backend.
pub fn shipped() -> Result<GoseloNet<Cpu>, WeightsError> {
    GoseloNet::from_bytes(&shipped_config(), shipped_weights(), &Default::default())
}

/// The network shape for `input` at the shipped sizes.
pub fn config_for(input: InputKind) -> GoseloNetConfig {
    shipped_config().with_in_channels(input.channels())
}

/// One encoding as a `[1, C, S, S]` tensor, for [`GoseloNet::forward`] and
/// [`GoseloNet::infer`].
///
/// ```
/// use goselo::encoder::{Encoder, DEFAULT_SIZE};
/// use goselo::grid::{Cell, CornerRule, Dir, Grid};
/// use goselo::model::{input_tensor, shipped, SHIPPED_INPUT};
///
/// let grid = Grid::new(16, 16).unwrap();
/// let encoder = Encoder::new(&grid, &vec![0; grid.len()], DEFAULT_SIZE).unwrap();
/// let (agent, goal) = (Cell::new(2, 3), Cell::new(12, 9));
/// let encoding = encoder.encode_as(SHIPPED_INPUT, agent, goal, Dir::E, CornerRule::Cut);
/// let net = shipped().unwrap();
/// let x = input_tensor(&encoding, &Default::default());
/// assert_eq!(x.dims(), [1, SHIPPED_INPUT.channels(), DEFAULT_SIZE, DEFAULT_SIZE]);
/// let logits = net.forward(x.clone()).into_data().to_vec::<f32>().unwrap();
/// let same = net.infer(x).into_data().to_vec::<f32>().unwrap();
/// assert_eq!(logits.len(), 8);
/// assert!(logits.iter().zip(&same).all(|(a, b)| (a - b).abs() < 1e-4));
/// ```
pub fn input_tensor<B: Backend>(enc: &Encoding, device: &B::Device) -> Tensor<B, 4> {
    let s = enc.size;
    Tensor::from_data(
        TensorData::new(enc.data.clone(), [1, enc.data.len() / (s * s), s, s]),
        device,
    )
}

/// Drives the navigator with the network: class logits mapped to world directions. A clone
/// shares the network's weights and keeps nothing of an episode, so that one made once serves
/// every episode of a run.
#[derive(Clone)]
pub struct CnnPolicy<B: Backend = Cpu> {
    net: GoseloNet<B>,
    inference: Inference<B>,
    input: InputKind,
    mirror: bool,
    escape: bool,
}

impl CnnPolicy<Cpu> {
    /// The policy with the shipped weights.
    pub fn shipped() -> Result<Self, WeightsError> {
        Ok(Self::with_input(
            shipped()?,
            Default::default(),
            SHIPPED_INPUT,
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
            *out = 0.5 * (v[k] + v[8 + crate::encoder::mirror_class(k)]);
        }
        l
    }
}

impl<B: Backend> Policy for CnnPolicy<B> {
    fn name(&self) -> &'static str {
        match self.input {
            // The GOSELO CNN, with or without the corner rule's plane: the policy `cnn`.
            InputKind::Goselo | InputKind::GoseloRule => "cnn",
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

    fn encoding_size(&self) -> Option<usize> {
        Some(self.net.input_shape().1)
    }

    fn check_encoding_size(&self, size: usize) -> Result<(), EncodingMismatch> {
        let (channels, side) = self.net.input_shape();
        let want = self.input.channels();
        if channels == want && size.div_ceil(8) * 8 == side {
            return Ok(());
        }
        Err(EncodingMismatch {
            policy: self.name(),
            channels,
            min_side: side.saturating_sub(7),
            side,
            want,
            size,
        })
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
mod tests;
