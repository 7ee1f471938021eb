//! The one policy factory: a policy of any kind made once, with its shipped weights or given
//! ones, and handed out fresh for each robot (`goselo eval`'s episodes, the page's navigator
//! and its comparisons).

use super::{ExpertPolicy, GreedyPolicy, Policy, PolicyKind};
use crate::encoder::InputKind;
use crate::model::{CnnPolicy, Cpu, GoseloNet, ModelError};
use crate::vin::{Vin, VinPolicy};

/// How the CNN policies decide (both on by default; off gives the paper's rollout).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CnnOptions {
    /// [`CnnPolicy::with_mirror_average`].
    pub mirror: bool,
    /// [`CnnPolicy::with_loop_escape`].
    pub escape: bool,
}

impl CnnOptions {
    /// Mirror averaging and loop escape (the default).
    pub const FULL: CnnOptions = CnnOptions {
        mirror: true,
        escape: true,
    };
    /// The paper's rollout: one forward pass, no loop escape.
    pub const PAPER: CnnOptions = CnnOptions {
        mirror: false,
        escape: false,
    };
}

impl Default for CnnOptions {
    fn default() -> Self {
        CnnOptions::FULL
    }
}

/// Weights a policy drives with instead of its shipped ones.
#[derive(Clone)]
pub enum Weights {
    /// A GOSELO network and the input it was trained on (the CNN policies).
    Cnn(GoseloNet<Cpu>, InputKind),
    /// A VIN.
    Vin(Vin<Cpu>),
}

/// Why a policy could not be made.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum FactoryError {
    /// Weights were given to a policy that has none (the expert, greedy).
    #[error("the {} policy has no weights to load", .0.name())]
    NoWeights(PolicyKind),
    /// Weights of the other network were given (a VIN to a CNN policy, or the reverse).
    #[error("these are not weights of the {} policy's network", .0.name())]
    OtherNetwork(PolicyKind),
    /// The shipped weights could not be read (a baseline's file missing, say).
    #[error(transparent)]
    Shipped(#[from] ModelError),
}

impl PolicyKind {
    /// The input this kind's network is shown with its shipped weights (`None`: not a CNN
    /// policy).
    pub fn cnn_input(self) -> Option<InputKind> {
        match self {
            PolicyKind::Cnn => Some(crate::model::SHIPPED_INPUT),
            PolicyKind::NoVisits => Some(InputKind::NoVisits),
            PolicyKind::Reactive => Some(InputKind::Reactive),
            PolicyKind::Expert | PolicyKind::Greedy | PolicyKind::Vin => None,
        }
    }
}

/// What [`PolicyFactory::make`] clones.
#[derive(Clone)]
enum Made {
    Expert,
    Greedy,
    Cnn(Box<CnnPolicy<Cpu>>),
    Vin(Box<Vin<Cpu>>),
}

/// A policy made once; each [`PolicyFactory::make`] gives a fresh one that shares its
/// network's weights and keeps nothing of another robot's episode.
///
/// ```
/// use goselo::policy::{CnnOptions, PolicyFactory};
/// use goselo::PolicyKind;
/// let factory = PolicyFactory::new(PolicyKind::Cnn, None, CnnOptions::FULL).unwrap();
/// assert_eq!(factory.make().name(), "cnn");
/// assert!(PolicyFactory::new(PolicyKind::Expert, None, CnnOptions::FULL).is_ok());
/// ```
#[derive(Clone)]
pub struct PolicyFactory {
    kind: PolicyKind,
    made: Made,
}

impl PolicyFactory {
    /// The factory of `kind` policies: with `weights`, or the kind's shipped ones (the CNN's
    /// and VIN's embedded, the baselines' read from `weights/`); `options` for the CNN
    /// policies.
    pub fn new(
        kind: PolicyKind,
        weights: Option<Weights>,
        options: CnnOptions,
    ) -> Result<PolicyFactory, FactoryError> {
        let made = match (kind, weights) {
            (PolicyKind::Expert, None) => Made::Expert,
            (PolicyKind::Greedy, None) => Made::Greedy,
            (PolicyKind::Expert | PolicyKind::Greedy, Some(_)) => {
                return Err(FactoryError::NoWeights(kind))
            }
            (PolicyKind::Vin, None) => {
                Made::Vin(Box::new(crate::vin::shipped().map_err(ModelError::from)?))
            }
            (PolicyKind::Vin, Some(Weights::Vin(net))) => Made::Vin(Box::new(net)),
            (PolicyKind::Vin, Some(Weights::Cnn(..))) => {
                return Err(FactoryError::OtherNetwork(kind))
            }
            (_, Some(Weights::Vin(_))) => return Err(FactoryError::OtherNetwork(kind)),
            (_, given) => {
                let (net, input) = match given {
                    Some(Weights::Cnn(net, input)) => (net, input),
                    _ => {
                        let input = kind.cnn_input().expect("a CNN policy");
                        let (cfg, bytes) = crate::model::load_weights(input)?;
                        let net = GoseloNet::from_bytes(&cfg, &bytes, &Default::default())
                            .map_err(ModelError::from)?;
                        (net, input)
                    }
                };
                // Made once: making it copies the weights out of burn's tensors
                // (`model::Inference::new`); a clone shares them.
                Made::Cnn(Box::new(
                    CnnPolicy::with_input(net, Default::default(), input)
                        .with_mirror_average(options.mirror)
                        .with_loop_escape(options.escape),
                ))
            }
        };
        Ok(PolicyFactory { kind, made })
    }

    /// The kind of policy this factory makes.
    pub fn kind(&self) -> PolicyKind {
        self.kind
    }

    /// A fresh policy.
    pub fn make(&self) -> Box<dyn Policy> {
        match &self.made {
            Made::Expert => Box::new(ExpertPolicy::new()),
            Made::Greedy => Box::new(GreedyPolicy),
            Made::Cnn(p) => Box::new((**p).clone()),
            Made::Vin(net) => Box::new(VinPolicy::new((**net).clone(), Default::default())),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_kind_makes_its_policy_and_refuses_weights_it_cannot_take() {
        for kind in [
            PolicyKind::Cnn,
            PolicyKind::Vin,
            PolicyKind::Expert,
            PolicyKind::Greedy,
        ] {
            let f = PolicyFactory::new(kind, None, CnnOptions::FULL).unwrap();
            assert_eq!(f.kind(), kind);
            assert_eq!(f.make().name(), kind.name());
        }
        let vin = Weights::Vin(crate::vin::shipped().unwrap());
        let cnn = Weights::Cnn(
            crate::model::shipped().unwrap(),
            crate::model::SHIPPED_INPUT,
        );
        let refused = |kind, w: &Weights| {
            PolicyFactory::new(kind, Some(w.clone()), CnnOptions::FULL)
                .err()
                .expect("refused")
        };
        assert_eq!(
            refused(PolicyKind::Expert, &cnn),
            FactoryError::NoWeights(PolicyKind::Expert)
        );
        assert_eq!(
            refused(PolicyKind::Cnn, &vin),
            FactoryError::OtherNetwork(PolicyKind::Cnn)
        );
        assert_eq!(
            refused(PolicyKind::Vin, &cnn),
            FactoryError::OtherNetwork(PolicyKind::Vin)
        );
        assert_eq!(
            refused(PolicyKind::Greedy, &vin).to_string(),
            "the greedy policy has no weights to load"
        );
    }

    #[test]
    fn the_cnn_options_reach_the_policy_it_makes() {
        for options in [CnnOptions::FULL, CnnOptions::PAPER] {
            let f = PolicyFactory::new(PolicyKind::Cnn, None, options).unwrap();
            assert_eq!(f.make().escapes_loops(), options.escape);
        }
    }
}
