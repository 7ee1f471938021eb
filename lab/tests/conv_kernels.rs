//! The convolution kernels of the vendored burn-ndarray (`vendor/burn-ndarray/PATCHED.md`)
//! give upstream's numbers to the bit: each test computes a convolution with upstream's loops,
//! written out here as upstream writes them, and compares every output's bits with burn's.
//! Native only: training runs natively, and the page's network pass does its own im2col
//! (`model::Inference`), so these kernels do not run in wasm.
#![cfg(not(target_arch = "wasm32"))]

use burn::tensor::module::{conv2d, conv_transpose2d};
use burn::tensor::ops::{ConvOptions, ConvTransposeOptions};
use burn::tensor::{Tensor, TensorData};
use goselo::model::Cpu;

/// Deterministic values in [-1, 1) with a spread of exponents, so that the order of the
/// additions shows in the last bits.
fn values(n: usize, seed: u64) -> Vec<f32> {
    let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    (0..n)
        .map(|_| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            let u = (s >> 40) as f32 / (1u64 << 24) as f32;
            (2.0 * u - 1.0) * [1.0, 0.01, 37.0][(s % 3) as usize]
        })
        .collect()
}

fn tensor(v: &[f32], shape: [usize; 4]) -> Tensor<Cpu, 4> {
    Tensor::from_data(TensorData::new(v.to_vec(), shape), &Default::default())
}

fn bits(t: Tensor<Cpu, 4>) -> Vec<u32> {
    let v = t.into_data().into_vec::<f32>().expect("f32 values");
    v.iter().map(|f| f.to_bits()).collect()
}

struct Conv {
    batch: usize,
    in_c: usize,
    out_c: usize,
    side: usize,
    k: usize,
    stride: usize,
    pad: usize,
    dilation: usize,
}

impl Conv {
    /// `[batch, in_c, out_c, side, k, stride, pad, dilation]`.
    fn of(d: [usize; 8]) -> Conv {
        let [batch, in_c, out_c, side, k, stride, pad, dilation] = d;
        Conv {
            batch,
            in_c,
            out_c,
            side,
            k,
            stride,
            pad,
            dilation,
        }
    }

    /// Burn's output against `reference`'s, bit for bit.
    fn check(&self, reference: fn(&Conv) -> Vec<u32>) {
        let what = format!("{} -> {} channels at {}²", self.in_c, self.out_c, self.side);
        assert_eq!(self.burn(), reference(self), "{what}");
    }

    /// The input index that tap `k` of output index `o` reads, if it lies inside the input.
    fn inside(&self, o: usize, k: usize) -> Option<usize> {
        (o * self.stride + k * self.dilation)
            .checked_sub(self.pad)
            .filter(|&i| i < self.side)
    }

    fn out_side(&self) -> usize {
        (self.side + 2 * self.pad - self.dilation * (self.k - 1) - 1) / self.stride + 1
    }

    fn inputs(&self) -> (Vec<f32>, Vec<f32>, Vec<f32>) {
        let x = values(self.batch * self.in_c * self.side * self.side, 1);
        let w = values(self.out_c * self.in_c * self.k * self.k, 2);
        let b = values(self.out_c, 3);
        (x, w, b)
    }

    fn burn(&self) -> Vec<u32> {
        let (x, w, b) = self.inputs();
        let o = ConvOptions::new([self.stride; 2], [self.pad; 2], [self.dilation; 2], 1);
        let bias =
            Tensor::<Cpu, 1>::from_data(TensorData::new(b, [self.out_c]), &Default::default());
        bits(conv2d(
            tensor(&x, [self.batch, self.in_c, self.side, self.side]),
            tensor(&w, [self.out_c, self.in_c, self.k, self.k]),
            Some(bias),
            o,
        ))
    }

    /// Upstream's scalar `conv2d` (`ops/conv.rs`): the zero-padded input, per output plane
    /// the terms of (ic, kh, kw) in that order, `out += x * w`, then the bias.
    fn scalar(&self) -> Vec<u32> {
        let (x, w, b) = self.inputs();
        let (s, p, n) = (self.side, self.side + 2 * self.pad, self.out_side());
        let mut padded = vec![0f32; self.batch * self.in_c * p * p];
        for bc in 0..self.batch * self.in_c {
            for i in 0..s {
                for j in 0..s {
                    padded[(bc * p + i + self.pad) * p + j + self.pad] = x[(bc * s + i) * s + j];
                }
            }
        }
        let mut out = vec![0f32; self.batch * self.out_c * n * n];
        for bi in 0..self.batch {
            for oc in 0..self.out_c {
                let o = &mut out[(bi * self.out_c + oc) * n * n..][..n * n];
                for ic in 0..self.in_c {
                    for kh in 0..self.k {
                        for kw in 0..self.k {
                            let k = w[((oc * self.in_c + ic) * self.k + kh) * self.k + kw];
                            for oh in 0..n {
                                for ow in 0..n {
                                    let ih = oh * self.stride + kh * self.dilation;
                                    let iw = ow * self.stride + kw * self.dilation;
                                    o[oh * n + ow] +=
                                        padded[((bi * self.in_c + ic) * p + ih) * p + iw] * k;
                                }
                            }
                        }
                    }
                }
                for v in o.iter_mut() {
                    *v += b[oc];
                }
            }
        }
        out.iter().map(|f| f.to_bits()).collect()
    }

    /// Upstream's SIMD `conv2d` (`ops/simd/conv.rs`) on macerator's V3 backend: from the bias,
    /// the taps inside the input in the order (ic, kh, kw), one fused multiply-add each.
    fn fused(&self) -> Vec<u32> {
        let (x, w, b) = self.inputs();
        let (s, n) = (self.side, self.out_side());
        let mut out = vec![0f32; self.batch * self.out_c * n * n];
        for bi in 0..self.batch {
            for oc in 0..self.out_c {
                for oh in 0..n {
                    for ow in 0..n {
                        let mut acc = b[oc];
                        for ic in 0..self.in_c {
                            for kh in 0..self.k {
                                let Some(ih) = self.inside(oh, kh) else {
                                    continue;
                                };
                                for kw in 0..self.k {
                                    let Some(iw) = self.inside(ow, kw) else {
                                        continue;
                                    };
                                    let xv = x[((bi * self.in_c + ic) * s + ih) * s + iw];
                                    let k = w[((oc * self.in_c + ic) * self.k + kh) * self.k + kw];
                                    acc = xv.mul_add(k, acc);
                                }
                            }
                        }
                        out[((bi * self.out_c + oc) * n + oh) * n + ow] = acc;
                    }
                }
            }
        }
        out.iter().map(|f| f.to_bits()).collect()
    }
}

/// Whether burn-ndarray's SIMD kernels run on macerator's AVX2 + FMA backend here.
fn v3() -> bool {
    cfg!(target_arch = "x86_64") && format!("{:?}", macerator::Arch::new()) == "V3"
}

#[test]
fn conv2d_without_simd_adds_in_upstreams_order() {
    // 7 output channels: no SIMD backend takes them (lanes 4 or 8), so upstream's scalar
    // kernel is the reference on every machine; 12 where macerator runs V3 (8 lanes).
    let mut shapes = vec![[3, 5, 7, 11, 3, 2, 1, 1], [2, 4, 7, 9, 3, 1, 0, 2]];
    if v3() {
        shapes.push([4, 7, 12, 16, 3, 2, 1, 1]);
        // The weight gradient's shape: batch and channels swapped, the output grid as kernel.
        shapes.push([7, 16, 12, 16, 8, 1, 1, 2]);
    }
    for d in shapes {
        Conv::of(d).check(Conv::scalar);
    }
}

#[test]
fn conv2d_with_simd_adds_as_upstreams_fused_kernel() {
    if !v3() {
        return; // another backend: upstream's SIMD kernel runs unchanged
    }
    for d in [
        [3, 12, 24, 16, 3, 2, 1, 1],
        [2, 24, 48, 8, 3, 2, 1, 1],
        [5, 6, 16, 10, 3, 1, 1, 1],
        [12, 16, 24, 16, 8, 1, 1, 2],
    ] {
        Conv::of(d).check(Conv::fused);
    }
}

#[test]
fn conv_transpose2d_adds_in_upstreams_order() {
    // (batch, in_c, out_c, side, k, stride, pad, pad_out, dilation)
    let shapes = [
        (3, 24, 12, 8, 3, 2, 1, 1, 1),
        (2, 48, 24, 4, 3, 2, 1, 1, 1),
        (2, 5, 7, 6, 3, 1, 0, 0, 1),
        (2, 4, 9, 5, 3, 2, 2, 1, 2),
    ];
    for (batch, in_c, out_c, side, k, stride, pad, pad_out, dilation) in shapes {
        let x = values(batch * in_c * side * side, 4);
        let w = values(in_c * out_c * k * k, 5);
        let b = values(out_c, 6);
        let n = (side - 1) * stride + dilation * (k - 1) + pad_out + 1 - 2 * pad;
        let bias =
            Tensor::<Cpu, 1>::from_data(TensorData::new(b.clone(), [out_c]), &Default::default());
        let got = bits(conv_transpose2d(
            tensor(&x, [batch, in_c, side, side]),
            tensor(&w, [in_c, out_c, k, k]),
            Some(bias),
            ConvTransposeOptions::new([stride; 2], [pad; 2], [pad_out; 2], [dilation; 2], 1),
        ));
        // Upstream's loops (`ops/conv.rs`): per output plane, scatter (ic, ih, iw, kh, kw).
        let mut out = vec![0f32; batch * out_c * n * n];
        for bi in 0..batch {
            for oc in 0..out_c {
                for ic in 0..in_c {
                    for ih in 0..side {
                        for iw in 0..side {
                            for kh in 0..k {
                                for kw in 0..k {
                                    let oh = ih * stride + kh * dilation;
                                    let ow = iw * stride + kw * dilation;
                                    if oh >= n + pad || ow >= n + pad || oh < pad || ow < pad {
                                        continue;
                                    }
                                    out[((bi * out_c + oc) * n + oh - pad) * n + ow - pad] += x
                                        [((bi * in_c + ic) * side + ih) * side + iw]
                                        * w[((ic * out_c + oc) * k + kh) * k + kw];
                                }
                            }
                        }
                    }
                }
                for v in &mut out[(bi * out_c + oc) * n * n..][..n * n] {
                    *v += b[oc];
                }
            }
        }
        let want: Vec<u32> = out.iter().map(|f| f.to_bits()).collect();
        assert_eq!(
            got, want,
            "{in_c} -> {out_c} channels at {side}², stride {stride}"
        );
    }
}
