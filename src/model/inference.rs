//! The network's pass as the policy runs it ([`Inference`]).

use super::GoseloNet;
use burn::nn::Linear;
use burn::tensor::backend::Backend;
use burn::tensor::{Tensor, TensorData};
use std::sync::Arc;

/// A [`GoseloNet`] prepared for the policy's passes (batches of one or two): the logits of
/// [`GoseloNet::forward`] within float rounding, in fewer and cheaper steps.
///
/// * Each convolution is im2col on the host and one burn matrix product (ndarray backend) of
///   its weights, reshaped once to `[O, 9C]`, by the columns of the whole batch; bias, ReLU
///   and layout on the host. In wasm under node burn's direct stride-2 convolution made one
///   mirrored decision's network pass 1.4-2.2 ms, the im2col of burn's strided views
///   1.0-1.6 ms (docs/experiments/log.md, "Decision time"); the host im2col skips their copies.
/// * The two fully connected layers are matrix-vector products on the host, with their
///   weights copied out once. For a batch of two, burn's matrix product (matrixmultiply's
///   8x8 tiles) computed four times the sums it kept; one mirrored decision took 14 % less
///   time in node without it (an A/B run as `scripts/bench-ab.mjs` makes them).
#[derive(Clone)]
pub struct Inference<B: Backend> {
    convs: Vec<(Tensor<B, 2>, Vec<f32>)>,
    dense: [Dense; 2],
    device: B::Device,
}

/// A fully connected layer on the host: `y = x W + b`, `W` row-major `[in, out]` (shared by
/// the clones of a policy).
#[derive(Clone)]
struct Dense {
    weight: Arc<[f32]>,
    bias: Vec<f32>,
}

impl Dense {
    fn of<B: Backend>(layer: &Linear<B>) -> Dense {
        let weight = layer.weight.val();
        let out = weight.dims()[1];
        Dense {
            weight: host_floats(weight).into(),
            bias: match &layer.bias {
                Some(b) => host_floats(b.val()),
                None => vec![0.0; out],
            },
        }
    }

    /// `y = x W + b` for each of the `x.len() / in` rows of `x`, ReLU applied when `relu`.
    ///
    /// Each output is the bias plus the products in the order of the inputs, as written; the
    /// zero inputs are skipped, since adding `0·w` leaves a sum as it is (after their ReLUs
    /// 65 % of the first layer's inputs and 71 % of the second's were zero over 338 decisions
    /// of the shipped network), and four inputs go through the row at a time, so that it is
    /// loaded and stored once for four products.
    fn apply(&self, x: &[f32], relu: bool) -> Vec<f32> {
        let out = self.bias.len().max(1);
        let inputs = (self.weight.len() / out).max(1);
        let mut y = Vec::with_capacity(x.len() / inputs * out);
        let mut terms: Vec<(&[f32], f32)> = Vec::with_capacity(inputs);
        for x in x.chunks_exact(inputs) {
            terms.clear();
            terms.extend(
                self.weight
                    .chunks_exact(out)
                    .zip(x)
                    .filter(|(_, xi)| **xi != 0.0)
                    .map(|(w, xi)| (w, *xi)),
            );
            let start = y.len();
            y.extend_from_slice(&self.bias);
            let row = &mut y[start..];
            let mut fours = terms.chunks_exact(4);
            for t in &mut fours {
                let [(w0, x0), (w1, x1), (w2, x2), (w3, x3)] = [t[0], t[1], t[2], t[3]];
                for ((((yo, a), b), c), d) in row.iter_mut().zip(w0).zip(w1).zip(w2).zip(w3) {
                    *yo = *yo + x0 * a + x1 * b + x2 * c + x3 * d;
                }
            }
            for &(w, xi) in fours.remainder() {
                row.iter_mut().zip(w).for_each(|(yo, wo)| *yo += xi * wo);
            }
        }
        if relu {
            y.iter_mut().for_each(|v| *v = self::relu(*v));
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
        let hidden = self.dense[0].apply(a.as_deref().unwrap_or(x), true);
        self.dense[1].apply(&hidden, false)
    }
}

/// `max(v, 0)` as a compare and select, which LLVM vectorises in wasm (`f32::max` keeps
/// IEEE `maxNum`'s rule for NaN, which wasm's `f32.max` lacks, and compiles to a longer
/// sequence). A NaN gives 0 either way.
#[inline]
fn relu(v: f32) -> f32 {
    if v > 0.0 {
        v
    } else {
        0.0
    }
}

/// A tensor's numbers as `f32` on the host (the ndarray backend's own buffer when it can).
pub(super) fn host_floats<B: Backend, const D: usize>(t: Tensor<B, D>) -> Vec<f32> {
    let n = t.shape().num_elements();
    // `convert` makes the data f32, so `into_vec` cannot fail; zeros keep it total.
    t.into_data()
        .convert::<f32>()
        .into_vec()
        .unwrap_or_else(|_| vec![0.0; n])
}

/// One of the network's convolutions (3x3, stride 2, padding 1, as
/// [`GoseloNetConfig::init`](super::GoseloNetConfig::init) makes them; `weight` reshaped to
/// `[O, 9C]`) and its ReLU, on `x` (`[N, C, H, W]` row-major, on the host): im2col on the host
/// into a `[9C, N·H'W']` matrix (zero where the padding is), the weights times it (one matrix
/// product for the whole batch), then on the host the bias, the ReLU and the `[N, O, H', W']`
/// order. The same sums as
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
    // Each input row split into its even and odd columns (`[even | odd]`, `w.div_ceil(2)`
    // and `w / 2` of them): output column ox reads input column 2·ox + kw - 1, the odd column
    // ox - 1 for kw = 0, the even column ox for kw = 1 and the odd column ox for kw = 2, so each
    // row of the columns is a few contiguous copies.
    let (evens, odds) = (w.div_ceil(2), w / 2);
    let mut split = Vec::with_capacity(x.len());
    for row in x.chunks_exact(w) {
        split.extend((0..evens).map(|i| row[2 * i]));
        split.extend((0..odds).map(|i| row[2 * i + 1]));
    }
    let mut columns = vec![0.0f32; rows * n * hw];
    for (r, row) in columns.chunks_exact_mut(n * hw).enumerate() {
        // Row r of the columns: channel r / 9, kernel offset (r % 9) / 3, r % 3 (the order of
        // the weights' [C, 3, 3]).
        let (ci, kh, kw) = (r / (K * K), (r % (K * K)) / K, r % K);
        for (b, dst) in row.chunks_exact_mut(hw).enumerate() {
            let src = &split[(b * c + ci) * h * w..][..h * w];
            for (oy, dst) in dst.chunks_exact_mut(wo).enumerate() {
                // Input row 2·oy + kh - 1; the padding row reads 0.
                let Some(y) = (2 * oy + kh).checked_sub(1).filter(|&y| y < h) else {
                    continue;
                };
                let (even, odd) = src[y * w..][..w].split_at(evens);
                // The rest of `dst` is padding (input column -1 or w).
                match kw {
                    0 => dst[1..].copy_from_slice(&odd[..wo - 1]),
                    1 => dst.copy_from_slice(even),
                    _ => dst[..odds].copy_from_slice(odd),
                }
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
            dst.iter_mut().zip(y).for_each(|(d, v)| *d = relu(v + bias));
        }
    }
    (result, [n, out, ho, wo])
}

#[cfg(test)]
mod tests {
    use super::Dense;

    #[test]
    fn a_dense_layer_gives_the_sums_in_the_order_written() {
        // Two rows of seven inputs, some zero (skipped) and a remainder of the fours; the
        // result must be the bias plus each product in input order, to the bit.
        let (inputs, out) = (7, 5);
        let weight: Vec<f32> = (0..inputs * out)
            .map(|i| ((i * 37) % 23) as f32 / 7.0 - 1.5)
            .collect();
        let bias: Vec<f32> = (0..out).map(|o| o as f32 * 0.25 - 0.5).collect();
        let x = [
            0.3, 0.0, -1.2, 2.5, 0.0, 0.7, 1.1, //
            0.0, 0.0, 0.9, 0.0, -0.4, 0.0, 0.0,
        ];
        let dense = Dense {
            weight: weight.clone().into(),
            bias: bias.clone(),
        };
        for relu in [false, true] {
            let got = dense.apply(&x, relu);
            let mut want = Vec::new();
            for row in x.chunks(inputs) {
                for o in 0..out {
                    let mut v = bias[o];
                    for (i, xi) in row.iter().enumerate() {
                        v += xi * weight[i * out + o];
                    }
                    want.push(if relu { v.max(0.0) } else { v });
                }
            }
            let bits = |v: &[f32]| v.iter().map(|f| f.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&got), bits(&want), "relu {relu}");
        }
    }
}
