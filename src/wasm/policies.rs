//! The policies of the web build: which ones it runs, each made by the core's
//! [`PolicyFactory`], and the entry points that choose the policy and the CNN's weights.

use super::args::{js_bytes, js_err, js_string, optional_js_string};
use super::{WasmNavigator, PAGE_ENCODING_SIZE};
use crate::encoder::InputKind;
use crate::model::{Cpu, GoseloNet};
use crate::policy::{CnnOptions, Policy, PolicyFactory, PolicyKind, Weights};
use wasm_bindgen::prelude::*;

/// A policy of the web build, from the core's [`PolicyFactory`]; `weights`: the network the
/// `cnn` policy drives with, when not the shipped one.
pub(super) fn make_policy(
    kind: PolicyKind,
    weights: Option<&(GoseloNet<Cpu>, InputKind)>,
) -> Result<Box<dyn Policy>, JsError> {
    if !WEB_POLICIES.contains(&kind) {
        return Err(JsError::new(&format!(
            "the baselines 'novisits' and 'reactive' run in `goselo eval`, not in the web build \
             (policies here: {})",
            WEB_POLICIES.map(PolicyKind::name).join(", ")
        )));
    }
    let given = match (kind, weights) {
        (PolicyKind::Cnn, Some((net, input))) => Some(Weights::Cnn(net.clone(), *input)),
        _ => None,
    };
    let factory = PolicyFactory::new(kind, given, CnnOptions::FULL).map_err(js_err)?;
    Ok(factory.make())
}

/// The policies of the web build, in the order a comparison lists them.
pub(super) const WEB_POLICIES: [PolicyKind; 4] = [
    PolicyKind::Cnn,
    PolicyKind::Vin,
    PolicyKind::Expert,
    PolicyKind::Greedy,
];

/// The policy named `name`. A name no policy has is refused with the web build's policies
/// (not `goselo eval`'s, which the baselines' names are told of by [`make_policy`]).
pub(super) fn web_policy(name: &str) -> Result<PolicyKind, JsError> {
    name.parse().map_err(|_| {
        JsError::new(&format!(
            "unknown policy '{name}' (expected {})",
            crate::names::or_list(WEB_POLICIES.map(PolicyKind::name))
        ))
    })
}

/// The page drives with the GOSELO CNN by default.
pub(super) fn default_policy() -> PolicyKind {
    PolicyKind::Cnn
}

#[wasm_bindgen(js_class = Navigator)]
impl WasmNavigator {
    /// Chooses the policy: `cnn` (GOSELO), `vin`, `expert` or `greedy`.
    #[wasm_bindgen(js_name = setPolicy)]
    pub fn set_policy(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "string")] name: JsValue,
    ) -> Result<(), JsError> {
        let kind = web_policy(&js_string("name", &name)?)?;
        self.nav
            .set_policy(make_policy(kind, self.weights.as_ref())?)
            .map_err(js_err)?;
        self.policy = kind;
        Ok(())
    }

    /// Drives the `cnn` policy with other weights: `bytes`, a weights file `goselo train`
    /// wrote (or `goselo pack` packed), and `card`, the JSON card it wrote beside them (the network's shape; without
    /// it, the shipped shape). Both are checked before anything changes: a file that is not
    /// such a record, or one of another shape, is an error that says what is wrong, and the
    /// weights driving stay. If the robot drives with `cnn`, it goes on with the new weights
    /// from where it stands. Returns the network's number of parameters.
    #[wasm_bindgen(js_name = setWeights)]
    pub fn set_weights(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "Uint8Array | number[]")] bytes: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "string | null")] card: JsValue,
    ) -> Result<u32, JsError> {
        let bytes = js_bytes("bytes", &bytes)?;
        let card = optional_js_string("card", &card)?;
        let net = crate::card::user_network(&bytes, card.as_deref(), PAGE_ENCODING_SIZE)
            .map_err(js_err)?;
        let parameters = burn::module::Module::num_params(&net.0);
        if self.policy == PolicyKind::Cnn {
            self.nav
                .set_policy(make_policy(self.policy, Some(&net))?)
                .map_err(js_err)?;
        }
        self.weights = Some(net);
        Ok(parameters as u32)
    }

    /// Back to the shipped weights (after [`setWeights`](WasmNavigator::set_weights)).
    #[wasm_bindgen(js_name = useShippedWeights)]
    pub fn use_shipped_weights(&mut self) -> Result<(), JsError> {
        if self.weights.is_some() && self.policy == PolicyKind::Cnn {
            self.nav
                .set_policy(make_policy(self.policy, None)?)
                .map_err(js_err)?;
        }
        self.weights = None;
        Ok(())
    }
}
