//! Weight averaging for training: an exponential moving average of a network's parameters
//! over the batches of a phase, applied to a copy of the network at the end (`train
//! --average`, measured in docs/experiments/weights-log.md, "an average of the last round's weights").

use burn::module::{Module, ModuleMapper, ModuleVisitor, Param};
use burn::tensor::backend::Backend;
use burn::tensor::{Tensor, TensorData};

/// The running average of every float parameter, in the order burn visits them: each update
/// moves it `1 - decay` of the way to the current weights.
#[derive(Clone, Debug)]
pub struct WeightAverage {
    decay: f32,
    params: Vec<Vec<f32>>,
    updates: u64,
}

struct Collect(Vec<Vec<f32>>);

impl<B: Backend> ModuleVisitor<B> for Collect {
    fn visit_float<const D: usize>(&mut self, param: &Param<Tensor<B, D>>) {
        let v = param.val().into_data().convert::<f32>().into_vec::<f32>();
        self.0.push(v.expect("float parameters convert to f32"));
    }
}

struct Write<'a>(std::slice::Iter<'a, Vec<f32>>);

impl<B: Backend> ModuleMapper<B> for Write<'_> {
    fn map_float<const D: usize>(&mut self, param: Param<Tensor<B, D>>) -> Param<Tensor<B, D>> {
        let (id, tensor, mapper) = param.consume();
        let values = self.0.next().expect("the same module as averaged");
        let shape = tensor.shape();
        let data = TensorData::new(values.clone(), shape).convert_dtype(tensor.dtype());
        let t = Tensor::from_data(data, &tensor.device());
        Param::from_mapped_value(id, t, mapper)
    }
}

impl WeightAverage {
    /// An empty average whose updates move it `1 - decay` of the way each.
    pub fn new(decay: f32) -> Self {
        WeightAverage {
            decay,
            params: Vec::new(),
            updates: 0,
        }
    }

    /// How many updates the average holds.
    pub fn updates(&self) -> u64 {
        self.updates
    }

    /// Adds the current weights of `net` (the first update copies them).
    pub fn update<B: Backend, M: Module<B>>(&mut self, net: &M) {
        let mut c = Collect(Vec::new());
        net.visit(&mut c);
        self.updates += 1;
        if self.params.is_empty() {
            self.params = c.0;
            return;
        }
        let rate = 1.0 - self.decay;
        for (avg, now) in self.params.iter_mut().zip(&c.0) {
            for (a, w) in avg.iter_mut().zip(now) {
                *a += rate * (w - *a);
            }
        }
    }

    /// `net` with the averaged weights (`net` unchanged when nothing was averaged).
    pub fn apply<B: Backend, M: Module<B>>(&self, net: M) -> M {
        if self.params.is_empty() {
            return net;
        }
        net.map(&mut Write(self.params.iter()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use burn::nn::{Linear, LinearConfig};
    use goselo::model::Cpu;

    fn values(net: &Linear<Cpu>) -> Vec<Vec<f32>> {
        let mut c = Collect(Vec::new());
        net.visit(&mut c);
        c.0
    }

    fn nets() -> (Linear<Cpu>, Linear<Cpu>) {
        let device = Default::default();
        <Cpu as Backend>::seed(&device, 7);
        let cfg = LinearConfig::new(3, 2);
        let (a, b) = (cfg.init(&device), cfg.init(&device));
        // burn initialises parameters lazily, and a clone made before would draw its own.
        values(&a);
        values(&b);
        (a, b)
    }

    #[test]
    fn an_exponential_average_moves_one_minus_the_decay_towards_each_update() {
        let (a, b) = nets();
        assert_ne!(values(&a), values(&b));
        let mut avg = WeightAverage::new(0.75);
        avg.update(&a);
        assert_eq!(
            values(&avg.apply(b.clone())),
            values(&a),
            "the first update copies"
        );
        avg.update(&b);
        assert_eq!(avg.updates(), 2);
        let got = values(&avg.apply(b.clone()));
        for ((g, x), y) in got.iter().zip(&values(&a)).zip(&values(&b)) {
            for ((g, x), y) in g.iter().zip(x).zip(y) {
                assert!((g - (x + 0.25 * (y - x))).abs() < 1e-6);
            }
        }
    }

    #[test]
    fn nothing_averaged_leaves_the_network_as_it_is() {
        let (a, _) = nets();
        let avg = WeightAverage::new(0.5);
        assert_eq!(values(&avg.apply(a.clone())), values(&a));
    }
}
