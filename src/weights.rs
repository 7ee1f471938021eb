//! Reading weight records (burn's binary recorder): bytes that are not a record of the
//! network become an error instead of a panic, and a record of another shape is refused.
//!
//! burn 0.21's `BinBytesRecorder` unwraps its decoder, so bytes that are not a record panic
//! inside burn; natively (`goselo eval --weights FILE`) that panic is caught and reported.
//! The wasm build reads only the weights embedded in it, which its tests load.

use burn::module::{Module, ModuleVisitor, Param};
use burn::record::{BinBytesRecorder, PrecisionSettings, Recorder};
use burn::tensor::backend::Backend;
use burn::tensor::Tensor;

/// Each float parameter of `module` as (path, shape), in the module's order; a parameter not
/// yet initialised (a fresh network's) stays so.
pub fn shapes<B: Backend, M: Module<B>>(module: &M) -> Vec<(String, Vec<usize>)> {
    /// The shapes found, and the path of submodules (fields) down to the current one.
    struct Shapes(Vec<(String, Vec<usize>)>, Vec<String>);
    impl<B: Backend> ModuleVisitor<B> for Shapes {
        fn enter_module(&mut self, name: &str, _container_type: &str) {
            self.1.push(name.to_string());
        }
        fn exit_module(&mut self, _name: &str, _container_type: &str) {
            self.1.pop();
        }
        fn visit_float<const D: usize>(&mut self, param: &Param<Tensor<B, D>>) {
            self.0.push((self.1.join("."), param.lazy_shape().to_vec()));
        }
    }
    let mut v = Shapes(Vec::new(), Vec::new());
    module.visit(&mut v);
    v.0
}

/// Loads `bytes`, a binary record written with precision `S`, into `fresh`, a network of the
/// shape the record must have. `what` names the weights in the errors: bytes that are not
/// such a record, or a record of another shape (the first parameter that differs).
pub fn load<B, M, S>(fresh: M, bytes: &[u8], device: &B::Device, what: &str) -> Result<M, String>
where
    B: Backend,
    M: Module<B>,
    S: PrecisionSettings,
{
    let want = shapes(&fresh);
    let read = || BinBytesRecorder::<S, Vec<u8>>::default().load(bytes.to_vec(), device);
    let record = quietly(read)
        .ok_or_else(|| format!("cannot read {what}: not a burn binary record of this network"))?
        .map_err(|e| format!("cannot read {what}: {e}"))?;
    let net = fresh.load_record(record);
    let got = shapes(&net);
    if got.len() != want.len() {
        return Err(format!(
            "cannot read {what}: {} parameters, this network has {}",
            got.len(),
            want.len()
        ));
    }
    for ((name, g), (_, w)) in got.iter().zip(&want) {
        if g != w {
            return Err(format!(
                "cannot read {what}: {name} is {g:?}, in this network {w:?} (weights of another network shape)"
            ));
        }
    }
    Ok(net)
}

/// `f()`, or `None` if it panicked, without the panic's message on stderr.
#[cfg(not(target_arch = "wasm32"))]
fn quietly<T>(f: impl FnOnce() -> T) -> Option<T> {
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let out = std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).ok();
    std::panic::set_hook(hook);
    out
}

/// In wasm a panic aborts, so there is nothing to catch; the page's panic hook keeps its
/// message.
#[cfg(target_arch = "wasm32")]
fn quietly<T>(f: impl FnOnce() -> T) -> Option<T> {
    Some(f())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Cpu, GoseloNet, GoseloNetConfig, SHIPPED_WEIGHTS};

    fn read(config: &GoseloNetConfig, bytes: &[u8]) -> Result<GoseloNet<Cpu>, String> {
        GoseloNet::from_bytes(config, bytes, &Default::default())
    }

    #[test]
    fn the_shapes_are_the_networks_parameters() {
        let net = GoseloNetConfig::new().init::<Cpu>(&Default::default());
        let s = shapes(&net);
        assert_eq!(s.len(), 10, "{s:?}");
        assert!(
            s.contains(&("conv1.weight".into(), vec![12, 6, 3, 3])),
            "{s:?}"
        );
        assert!(s.contains(&("fc1.weight".into(), vec![768, 192])), "{s:?}");
    }

    #[test]
    fn bytes_that_are_not_a_record_are_an_error() {
        let config = GoseloNetConfig::new();
        assert!(read(&config, SHIPPED_WEIGHTS).is_ok());
        for bytes in [&b"not weights"[..], &[], &SHIPPED_WEIGHTS[..1000]] {
            let e = read(&config, bytes).expect_err("refused");
            assert!(e.starts_with("cannot read the weights: "), "{e}");
        }
    }

    #[test]
    fn a_record_of_another_shape_is_refused_by_name() {
        let dev = Default::default();
        let narrow = GoseloNetConfig::new().with_hidden(64).init::<Cpu>(&dev);
        let e = read(&GoseloNetConfig::new(), &narrow.to_bytes()).expect_err("refused");
        assert!(
            e.contains("fc1.weight is [768, 64], in this network [768, 192]"),
            "{e}"
        );
        let vin = crate::vin::Vin::<Cpu>::from_bytes(
            &crate::vin::VinConfig::new(),
            SHIPPED_WEIGHTS,
            &dev,
        );
        assert!(vin.is_err(), "GOSELO's weights are not VIN's");
    }
}
