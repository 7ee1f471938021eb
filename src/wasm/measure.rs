//! What a run on the page is measured against (the expert's path, the optimal length and the
//! step budget: the navigator's, `navigator/measure.rs`) and the comparison of every policy
//! on the task.

use super::args::{check_budget, js_strings, page_clock, to_js};
use super::policies::{make_policy, web_policy, WEB_POLICIES};
use super::{WasmNavigator, PAGE_ENCODING_SIZE};
use crate::policy::PolicyKind;
use wasm_bindgen::prelude::*;

#[wasm_bindgen(js_class = Navigator)]
impl WasmNavigator {
    /// The optimal path on the true map from the robot to the goal under the current rule, `[x0, y0, ...]`,
    /// empty when there is none.
    #[wasm_bindgen(js_name = expertPath)]
    pub fn expert_path(&self) -> Vec<u32> {
        self.nav
            .expert_path()
            .unwrap_or_default()
            .iter()
            .flat_map(|c| [c.x, c.y])
            .collect()
    }

    /// Runs each named policy (`cnn`, `vin`, `expert`, `greedy`; an empty list: all four) on
    /// this task, one fresh robot each: from where the robot stands to the goal on the true
    /// map, with the current corner rule and terrain, at most `budget` times the optimal
    /// number of moves (2 as VIN scores). This navigator does not move. Decisions are timed
    /// with `performance.now()`.
    #[wasm_bindgen(unchecked_return_type = "Comparison[]")]
    pub fn compare(
        &self,
        #[wasm_bindgen(unchecked_param_type = "string[]")] policies: JsValue,
        budget: f64,
    ) -> Result<JsValue, JsError> {
        let policies = js_strings("policies", &policies)?;
        check_budget(budget)?;
        let kinds: Vec<PolicyKind> = if policies.is_empty() {
            WEB_POLICIES.to_vec()
        } else {
            policies
                .iter()
                .map(|p| web_policy(p))
                .collect::<Result<_, _>>()?
        };
        let made = kinds
            .into_iter()
            .map(|k| make_policy(k, self.weights.as_ref()))
            .collect::<Result<Vec<_>, _>>()?;
        let ep = crate::eval::Episode {
            grid: self.nav.truth(),
            start: self.nav.agent(),
            goal: self.nav.goal(),
            unknown: self.nav.unknown_terrain(),
            route: self.nav.route().map(|r| r.spacing()),
        };
        let mut now = page_clock();
        let runs = crate::eval::compare(
            ep,
            self.nav.rule(),
            budget,
            PAGE_ENCODING_SIZE,
            made,
            &mut now,
        )
        .ok_or_else(|| JsError::new("the goal cannot be reached from where the robot stands"))?;
        to_js(&runs)
    }

    /// The optimal path length on the true map from where this episode started to the goal,
    /// under the current rule (what "ratio to optimal" divides by); `undefined` when the goal
    /// cannot be reached from there.
    #[wasm_bindgen(js_name = optimalLength)]
    pub fn optimal_length(&self) -> Option<f64> {
        self.nav.optimal_length()
    }

    /// The most moves this episode may take by the benchmarks' rule: `budget` times the
    /// optimal number of moves from where it started to the goal, on the true map under the
    /// current rule (2 as VIN and `goselo eval` score); `undefined` when the goal cannot be
    /// reached from there.
    #[wasm_bindgen(js_name = budgetSteps)]
    pub fn budget_steps(&self, budget: f64) -> Result<Option<f64>, JsError> {
        check_budget(budget)?;
        Ok(self.nav.budget_steps(budget).map(|n| n as f64))
    }
}
