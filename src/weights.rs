//! Reading weight records (burn 0.21's binary recorder, bincode) without trusting them: bytes
//! that are not a record of the network, or a record of another shape, become an error that
//! names the first thing wrong, and burn is handed only records it can load.
//!
//! burn 0.21 panics on a bad record in several places: `BinBytesRecorder` unwraps its decoder,
//! a tensor's bytes that do not fill its shape (or are stored as another type) panic when
//! converted, and so does a parameter id that is not one. In wasm a panic aborts, so
//! [`load`] first walks the record itself (`check_record`): the layout burn writes for a
//! network of `Conv2d` and `Linear` layers, the two kinds the project's networks are made of.

use burn::module::{Module, ModuleVisitor, Param, ParamId};
use burn::record::{BinBytesRecorder, BurnMetadata, PrecisionSettings, Recorder};
use burn::tensor::backend::Backend;
use burn::tensor::{Element, Tensor, TensorData};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

/// Each float parameter of `module` as (path, shape), in the module's order; a parameter not
/// yet initialised (a fresh network's) stays so.
pub fn shapes<B: Backend, M: Module<B>>(module: &M) -> Vec<(String, Vec<usize>)> {
    layers(module)
        .into_iter()
        .flat_map(|l| {
            let name = l.name;
            l.params
                .into_iter()
                .map(move |(field, shape)| (format!("{name}.{field}"), shape))
        })
        .collect()
}

/// One layer of a network, as [`layers`] finds it.
#[derive(Debug, PartialEq)]
struct Layer {
    /// The field that holds it (`conv1`).
    name: String,
    /// burn's name of its type (`Struct:Conv2d`).
    kind: String,
    /// Its float parameters (`weight`, `bias`) with their shapes, in order.
    params: Vec<(String, Vec<usize>)>,
}

/// The layers of `module` that hold float parameters, in the module's (and the record's)
/// order.
fn layers<B: Backend, M: Module<B>>(module: &M) -> Vec<Layer> {
    /// The layers found, and the path (field, the type that has the field) down to the
    /// current one.
    struct Layers(Vec<Layer>, Vec<(String, String)>);
    impl<B: Backend> ModuleVisitor<B> for Layers {
        fn enter_module(&mut self, name: &str, container_type: &str) {
            self.1.push((name.to_string(), container_type.to_string()));
        }
        fn exit_module(&mut self, _name: &str, _container_type: &str) {
            self.1.pop();
        }
        fn visit_float<const D: usize>(&mut self, param: &Param<Tensor<B, D>>) {
            // Each step of the path is a field and the type that has it: the last, the
            // parameter's own field in its layer's type; the steps before, the layer's.
            let (field, kind, parents) = match self.1.split_last() {
                Some(((field, kind), parents)) => (field.clone(), kind.clone(), parents),
                None => Default::default(),
            };
            let name = parents
                .iter()
                .map(|(n, _)| n.as_str())
                .collect::<Vec<_>>()
                .join(".");
            let shape = param.lazy_shape().to_vec();
            match self.0.last_mut() {
                Some(l) if l.name == name => l.params.push((field, shape)),
                _ => self.0.push(Layer {
                    name,
                    kind,
                    params: vec![(field, shape)],
                }),
            }
        }
    }
    let mut v = Layers(Vec::new(), Vec::new());
    module.visit(&mut v);
    v.0
}

/// The largest record read (bytes claimed while decoding; the shipped ones are 13 KB and
/// 326 KB), so that a length field cannot ask for more memory than that.
const MAX_RECORD_BYTES: usize = 64 << 20;

/// A parameter as burn's recorder writes it (`ParamSerde`): its id and its values.
#[derive(Serialize, Deserialize)]
struct RawParam {
    id: String,
    param: RawTensor,
}

/// A tensor as burn writes it (`TensorData`: bytes, shape, type), its shape read as a `Vec`:
/// burn reads it into a `SmallVec`, which reserves as many dimensions as the length field
/// claims before reading one, so that a short file asked for exabytes (found by fuzzing,
/// fuzz/regressions/weights); serde's `Vec` reserves cautiously and stops at the file's end.
#[derive(Serialize, Deserialize)]
struct RawTensor {
    bytes: burn::tensor::Bytes,
    shape: Vec<usize>,
    dtype: burn::tensor::DType,
}

/// A `Linear` layer's record: weight and bias.
#[derive(Serialize, Deserialize)]
struct RawLinear {
    weight: RawParam,
    bias: Option<RawParam>,
}

/// A `Conv2d` layer's record: weight, bias and five settings that the recorder writes as
/// nothing (`EmptyRecord`, one byte).
#[derive(Serialize, Deserialize)]
struct RawConv2d {
    weight: RawParam,
    bias: Option<RawParam>,
    settings: [Option<()>; 5],
}

/// A layer's record, as the layer's type lays it out.
enum RawLayer {
    Conv2d(RawConv2d),
    Linear(RawLinear),
}

/// A record read as burn lays it out for a network of `Conv2d` and `Linear` layers, before
/// anything in it is checked.
struct RawRecord {
    /// Written again by [`pack::write_raw`].
    metadata: BurnMetadata,
    layers: Vec<RawLayer>,
    /// Bytes after the last layer's record.
    trailing: usize,
}

/// Reads one `T` off the front of `rest`.
fn take<T: DeserializeOwned>(rest: &mut &[u8]) -> Result<T, String> {
    let config = bincode::config::standard().with_limit::<MAX_RECORD_BYTES>();
    let (v, used) = bincode::serde::decode_from_slice(rest, config).map_err(|e| in_words(&e))?;
    *rest = &rest[used..];
    Ok(v)
}

/// A bincode error in words (bincode's `Display` is its `Debug`).
fn in_words(e: &bincode::error::DecodeError) -> String {
    use bincode::error::DecodeError as E;
    match e {
        E::UnexpectedEnd { .. } => "the file ends early".into(),
        E::LimitExceeded => format!("a length past {} MiB", MAX_RECORD_BYTES >> 20),
        E::Utf8 { .. } => "a name that is not UTF-8".into(),
        E::InvalidBooleanValue(_) | E::UnexpectedVariant { .. } => {
            "bytes that no record of these layers holds".into()
        }
        // (serde's own words, as "invalid value: integer `32`, expected variant index 0 <= i < 15")
        E::OtherString(why) => format!("bytes that no record of these layers holds: {why}"),
        E::Other(why) => format!("bytes that no record of these layers holds: {why}"),
        other => format!("{other:?}"),
    }
}

/// Reads `bytes` as the record of `layers` (bincode writes a struct as its fields one after
/// another, so the record is its metadata and then each layer's record).
fn read_raw(layers: &[Layer], bytes: &[u8]) -> Result<RawRecord, String> {
    let not_a_record = |e: String| format!("not a burn binary record of this network ({e})");
    let mut rest = bytes;
    let metadata =
        take::<BurnMetadata>(&mut rest).map_err(|e| not_a_record(format!("metadata: {e}")))?;
    let mut raw = Vec::new();
    for layer in layers {
        let at = |e: String| not_a_record(format!("{}: {e}", layer.name));
        raw.push(match layer.kind.as_str() {
            "Struct:Conv2d" => RawLayer::Conv2d(take(&mut rest).map_err(at)?),
            "Struct:Linear" => RawLayer::Linear(take(&mut rest).map_err(at)?),
            other => {
                return Err(format!(
                    "{}: a layer of type {other}, which this reader does not know",
                    layer.name
                ))
            }
        });
    }
    Ok(RawRecord {
        metadata,
        layers: raw,
        trailing: rest.len(),
    })
}

/// Checks `bytes` against the record burn writes for `fresh` with values of type `E`: the
/// layers in order, each parameter there (and no other), of the same shape, stored as `E`,
/// its values filling the shape and finite, its id one burn reads; and nothing after.
fn check_record<B: Backend, M: Module<B>, E: Element>(
    fresh: &M,
    bytes: &[u8],
) -> Result<(), String> {
    let layers = layers(fresh);
    let raw = read_raw(&layers, bytes)?;
    for (layer, raw) in layers.iter().zip(raw.layers) {
        let (weight, bias) = match raw {
            RawLayer::Conv2d(c) => {
                if c.settings.iter().any(Option::is_some) {
                    return Err(format!("{}: settings recorded", layer.name));
                }
                (c.weight, c.bias)
            }
            RawLayer::Linear(l) => (l.weight, l.bias),
        };
        let mut want = layer.params.iter();
        for (field, raw) in [("weight", Some(weight)), ("bias", bias)] {
            let expected = want.next().filter(|(f, _)| f == field);
            let name = format!("{}.{field}", layer.name);
            match (raw, expected) {
                (None, None) => {}
                (Some(_), None) => {
                    return Err(format!("{name} is in the weights, not in this network"))
                }
                (None, Some(_)) => {
                    return Err(format!("{name} is missing from the weights"));
                }
                (Some(raw), Some((_, shape))) => check_param::<E>(&name, &raw, shape)?,
            }
        }
    }
    match raw.trailing {
        0 => Ok(()),
        1 => Err("a byte after the record of this network".into()),
        n => Err(format!("{n} bytes after the record of this network")),
    }
}

/// One parameter: its id, type, shape, length and values.
fn check_param<E: Element>(name: &str, raw: &RawParam, want: &[usize]) -> Result<(), String> {
    // burn's own reading of an id panics on one that decodes to more than 8 bytes.
    let id_ok =
        (raw.id.len() <= 13 || raw.id.contains('-')) && ParamId::try_deserialize(&raw.id).is_some();
    if !id_ok {
        return Err(format!("{name} has an id burn cannot read"));
    }
    let data = &raw.param;
    if data.dtype != E::dtype() {
        // A quantized type's Debug reads its scheme's own length field, which a file can set
        // past its storage: it panicked (found by fuzzing, fuzz/regressions/weights).
        let stored = match data.dtype {
            burn::tensor::DType::QFloat(_) => "a quantized type".to_string(),
            other => format!("{other:?}"),
        };
        return Err(format!(
            "{name} is stored as {stored}, this network reads {:?}",
            E::dtype()
        ));
    }
    let shape = data.shape.as_slice();
    if shape != want {
        return Err(format!(
            "{name} is {shape:?}, in this network {want:?} (weights of another network shape)"
        ));
    }
    let size = shape
        .iter()
        .try_fold(E::dtype().size(), |n, &d| n.checked_mul(d));
    if size != Some(data.bytes.len()) {
        return Err(format!(
            "{name} has {} bytes of values, its shape {shape:?} needs {}",
            data.bytes.len(),
            size.map_or("more".to_string(), |s| s.to_string())
        ));
    }
    let values = TensorData {
        bytes: data.bytes.clone(),
        shape: shape.into(),
        dtype: data.dtype,
    };
    if !values.iter::<f32>().all(f32::is_finite) {
        return Err(format!("{name} holds a value that is not a finite number"));
    }
    Ok(())
}

/// Weights that could not be read: bytes that are not a record of the network, or a record
/// of another shape (the first parameter that differs), in words.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("cannot read {what}: {reason}")]
pub struct WeightsError {
    /// The weights, as the error names them ("the weights", "VIN's weights").
    pub what: String,
    /// What is wrong with them.
    pub reason: String,
}

/// Loads `bytes`, a binary record written with precision `S`, into `fresh`, a network of the
/// shape the record must have. `what` names the weights in the errors.
pub fn load<B, M, S>(
    fresh: M,
    bytes: &[u8],
    device: &B::Device,
    what: &str,
) -> Result<M, WeightsError>
where
    B: Backend,
    M: Module<B>,
    S: PrecisionSettings,
{
    let error = |reason: String| WeightsError {
        what: what.to_string(),
        reason,
    };
    check_record::<B, M, S::FloatElem>(&fresh, bytes).map_err(error)?;
    let record = BinBytesRecorder::<S, Vec<u8>>::default()
        .load(bytes.to_vec(), device)
        .map_err(|e| error(e.to_string()))?;
    Ok(fresh.load_record(record))
}

pub mod pack;

#[cfg(test)]
mod tests;
