//! Two weight files compared value by value ([`compare_weights`]): how `goselo compare`
//! checks that a training wrote the shipped weights again.

use super::{Cpu, GoseloNet, GoseloNetConfig, ModelError};
use burn::module::Module;
use burn::tensor::backend::Backend;
use burn::tensor::Tensor;

/// Every parameter of a network, layer by layer in the record's order.
pub fn parameter_values<B: Backend>(net: &GoseloNet<B>) -> Vec<f32> {
    struct Values(Vec<f32>);
    impl<B: Backend> burn::module::ModuleVisitor<B> for Values {
        fn visit_float<const D: usize>(&mut self, p: &burn::module::Param<Tensor<B, D>>) {
            // The record's values are f16 widened to f32; `to_vec` cannot fail for floats.
            self.0
                .extend(p.val().into_data().to_vec::<f32>().unwrap_or_default());
        }
    }
    let mut v = Values(Vec::new());
    net.visit(&mut v);
    v.0
}

/// How two weight files compare, parameter by parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct WeightsDiff {
    /// Parameters in each file.
    pub values: usize,
    /// Parameters whose bits differ.
    pub differ: usize,
}

/// Compares two weight records for networks of shape `config`, value by value to the bit.
/// The record files of two trainings that computed the same weights differ in the parameter
/// ids burn draws at random; this compares what the network computes with.
///
/// ```
/// use goselo::model::{compare_weights, shipped_config, shipped_weights};
/// let d = compare_weights(&shipped_config(), shipped_weights(), shipped_weights()).unwrap();
/// assert_eq!((d.values, d.differ), (162_992, 0));
/// ```
pub fn compare_weights(
    config: &GoseloNetConfig,
    a: &[u8],
    b: &[u8],
) -> Result<WeightsDiff, ModelError> {
    let device = Default::default();
    let load = |bytes: &[u8], which: &'static str| {
        GoseloNet::<Cpu>::from_bytes(config, bytes, &device)
            .map(|n| parameter_values(&n))
            .map_err(|source| ModelError::Compare { which, source })
    };
    let (a, b) = (load(a, "first")?, load(b, "second")?);
    let differ = a
        .iter()
        .zip(&b)
        .filter(|(x, y)| x.to_bits() != y.to_bits())
        .count()
        + a.len().abs_diff(b.len());
    Ok(WeightsDiff {
        values: a.len(),
        differ,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{shipped, shipped_config, shipped_weights};

    #[test]
    fn weights_compare_by_value_not_by_record_bytes() {
        let cfg = shipped_config();
        let net = shipped().unwrap();
        // The same values under another parameter id (the first layer's, after the record's
        // settings name): other bytes, the same weights.
        let mut again = net.to_bytes();
        let name = b"HalfPrecisionSettings";
        let at = again
            .windows(name.len())
            .enumerate()
            .filter(|(_, w)| *w == name)
            .nth(1)
            .map(|(i, _)| i + name.len() + 1)
            .expect("the settings name, then the first id");
        again[at] = if again[at] == b'a' { b'b' } else { b'a' };
        assert_ne!(again.as_slice(), shipped_weights());
        let same = compare_weights(&cfg, shipped_weights(), &again).unwrap();
        assert_eq!(
            same,
            WeightsDiff {
                values: 162_992,
                differ: 0
            }
        );
        // Freshly initialised weights differ almost everywhere.
        let fresh = cfg.init::<Cpu>(&Default::default()).to_bytes();
        let d = compare_weights(&cfg, shipped_weights(), &fresh).unwrap();
        assert_eq!(d.values, 162_992);
        assert!(d.differ > 150_000, "{d:?}");
        // A record for another shape is refused, naming the file.
        let other = GoseloNetConfig::new()
            .with_hidden(64)
            .init::<Cpu>(&Default::default());
        let e = compare_weights(&cfg, shipped_weights(), &other.to_bytes())
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("the second file: "), "{e}");
    }
}
