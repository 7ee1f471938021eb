//! The shipped weights packed for the download: the fully connected layers' large weight
//! matrices (GOSELO's `fc1`, 90 % of its parameters) stored as 8-bit integers with one scale
//! per output, everything else as it was (half precision). [`unpack`] gives back a burn binary
//! record, which [`super::load`] reads as any other.
//!
//! Why: half-precision weights are nearly incompressible (brotli keeps 90 % of them), and they
//! were the larger half of the page's first download; 8 bits with a scale per output is the
//! usual post-training quantization of a dense layer. The packed values are those of the
//! network that runs everywhere (natively, in wasm, in every figure of the shipped weights):
//! the record is unpacked, not the original half-precision one.
//!
//! Layout: [`MAGIC`], the number of scales (u32, little-endian), the scales (f32,
//! little-endian, the packed matrices' outputs in the record's order), then the record with
//! each packed matrix's values as `i8` (dtype `I8`) in place of its half-precision ones.

use super::{layers, read_raw, RawLayer, RawRecord, RawTensor, WeightsError};
use burn::module::Module;
use burn::tensor::backend::Backend;
use burn::tensor::{f16, DType, TensorData};

/// The first bytes of a packed record.
pub const MAGIC: &[u8; 8] = b"goselo8\0";

/// A `Linear` weight matrix with at least this many values is packed; smaller ones (and the
/// convolutions and biases) stay half precision.
pub const PACK_MIN_VALUES: usize = 16 * 1024;

/// The largest integer of the symmetric 8-bit range (`-127..=127`; -128 is left unused so
/// that the range is symmetric about zero).
const LEVELS: f32 = 127.0;

/// `record` (a half-precision burn binary record of `fresh`'s shape) packed.
pub fn pack<B: Backend, M: Module<B>>(fresh: &M, record: &[u8]) -> Result<Vec<u8>, WeightsError> {
    let error = |reason: String| WeightsError {
        what: "the weights to pack".into(),
        reason,
    };
    let mut raw = read_raw(&layers(fresh), record).map_err(error)?;
    let mut scales = Vec::new();
    for w in linear_weights(&mut raw) {
        let [inputs, outputs] = w.shape[..] else {
            return Err(error("a linear weight that is not a matrix".into()));
        };
        if inputs * outputs < PACK_MIN_VALUES {
            continue;
        }
        if w.dtype != DType::F16 {
            return Err(error(format!("a matrix stored as {:?}, not F16", w.dtype)));
        }
        let values = as_data(w)
            .to_vec::<f16>()
            .map_err(|e| error(format!("{e:?}")))?;
        let values: Vec<f32> = values.into_iter().map(f16::to_f32).collect();
        // burn's `Linear` holds W as [inputs, outputs], row-major: output j is column j.
        let values = &values;
        let s: Vec<f32> = (0..outputs)
            .map(|j| (0..inputs).fold(0f32, |m, i| m.max(values[i * outputs + j].abs())) / LEVELS)
            .collect();
        let q: Vec<i8> = values
            .iter()
            .enumerate()
            .map(|(k, &v)| {
                let s = s[k % outputs];
                if s > 0.0 {
                    (v / s).round().clamp(-LEVELS, LEVELS) as i8
                } else {
                    0
                }
            })
            .collect();
        w.bytes = TensorData::new(q, [inputs, outputs]).bytes;
        w.dtype = DType::I8;
        scales.extend(s);
    }
    let mut out = MAGIC.to_vec();
    out.extend((scales.len() as u32).to_le_bytes());
    for s in scales {
        out.extend(s.to_le_bytes());
    }
    out.extend(write_raw(&raw));
    Ok(out)
}

/// `packed` (what [`pack`] wrote for a network of `fresh`'s shape) as the half-precision burn
/// binary record it stands for, each 8-bit value times its output's scale rounded to half
/// precision.
pub fn unpack<B: Backend, M: Module<B>>(fresh: &M, packed: &[u8]) -> Result<Vec<u8>, WeightsError> {
    let error = |reason: &str| WeightsError {
        what: "the packed weights".into(),
        reason: reason.to_string(),
    };
    let rest = packed
        .strip_prefix(MAGIC.as_slice())
        .ok_or_else(|| error("not packed weights (their first bytes are not goselo's)"))?;
    let (count, rest) = rest
        .split_first_chunk::<4>()
        .ok_or_else(|| error("the file ends early"))?;
    let count = u32::from_le_bytes(*count) as usize;
    let (scales, record) = rest
        .split_at_checked(count.saturating_mul(4))
        .ok_or_else(|| error("the file ends before its scales do"))?;
    let scales: Vec<f32> = scales
        .chunks_exact(4)
        .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .collect();
    let mut raw = read_raw(&layers(fresh), record).map_err(|e| error(&e))?;
    if raw.trailing > 0 {
        return Err(error("bytes after the record of this network"));
    }
    let mut next = scales.as_slice();
    for w in linear_weights(&mut raw) {
        if w.dtype != DType::I8 {
            continue;
        }
        let [inputs, outputs] = w.shape[..] else {
            return Err(error("a packed weight that is not a matrix"));
        };
        let Some((s, after)) = next.split_at_checked(outputs) else {
            return Err(error("fewer scales than packed outputs"));
        };
        next = after;
        if w.bytes.len() != inputs.saturating_mul(outputs) {
            return Err(error("a packed matrix whose values do not fill its shape"));
        }
        let values: Vec<f16> = w
            .bytes
            .iter()
            .enumerate()
            .map(|(k, &b)| f16::from_f32(b as i8 as f32 * s[k % outputs]))
            .collect();
        if !values.iter().all(|v| v.is_finite()) {
            return Err(error("a scale that is not a finite number"));
        }
        w.bytes = TensorData::new(values, [inputs, outputs]).bytes;
        w.dtype = DType::F16;
    }
    if !next.is_empty() {
        return Err(error("more scales than packed outputs"));
    }
    Ok(write_raw(&raw))
}

/// The weight of each `Linear` layer of `raw`, in order.
fn linear_weights(raw: &mut RawRecord) -> impl Iterator<Item = &mut RawTensor> {
    raw.layers.iter_mut().filter_map(|l| match l {
        RawLayer::Linear(l) => Some(&mut l.weight.param),
        RawLayer::Conv2d(_) => None,
    })
}

/// A tensor's values as burn's `TensorData` (a clone of the bytes).
fn as_data(t: &RawTensor) -> TensorData {
    TensorData {
        bytes: t.bytes.clone(),
        shape: t.shape.as_slice().into(),
        dtype: t.dtype,
    }
}

/// The record written as burn writes it: bincode writes a struct as its fields one after
/// another, so the record is its metadata and then each layer's record.
pub(super) fn write_raw(raw: &RawRecord) -> Vec<u8> {
    let config = bincode::config::standard();
    let encode = |e: Result<Vec<u8>, bincode::error::EncodeError>| {
        e.expect("encoding a record read from bytes cannot fail")
    };
    let mut out = encode(bincode::serde::encode_to_vec(&raw.metadata, config));
    for layer in &raw.layers {
        out.extend(encode(match layer {
            RawLayer::Conv2d(c) => bincode::serde::encode_to_vec(c, config),
            RawLayer::Linear(l) => bincode::serde::encode_to_vec(l, config),
        }));
    }
    out
}

#[cfg(test)]
mod tests;
