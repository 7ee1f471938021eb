//! What an episode is measured against: the optimal length and the step budget from where it
//! started, and the expert's path from where the robot stands. All three come from one
//! cost-to-go field of the true map to the goal, kept while the true map, goal and rule stay.

use super::Navigator;
use crate::grid::Cell;
use crate::planner::CostField;
use std::rc::Rc;

/// What the kept field was computed for: the true map's version, the goal and the rule.
pub(super) type FieldKey = ((bool, u64), Cell, crate::grid::CornerRule);

impl Navigator {
    /// The cost-to-go field of the true map to the goal under the current rule, computed once
    /// for each version of the true map, goal and rule.
    pub fn goal_field(&self) -> Rc<CostField> {
        let key = (self.truth_key(), self.goal, self.rule);
        let mut kept = self.goal_field.borrow_mut();
        match &*kept {
            Some((k, f)) if *k == key => f.clone(),
            _ => {
                let f = Rc::new(CostField::new(self.truth(), key.1, key.2));
                *kept = Some((key, f.clone()));
                f
            }
        }
    }

    /// The cell this episode started from.
    pub fn episode_start(&self) -> Cell {
        self.path.first().copied().unwrap_or(self.agent)
    }

    /// The optimal path length on the true map from where this episode started to the goal
    /// under the current rule (what a path ratio divides by); `None` where the goal cannot be
    /// reached from there.
    pub fn optimal_length(&self) -> Option<f64> {
        let (start, f) = (self.episode_start(), self.goal_field());
        f.reachable(start).then(|| f.distance(start))
    }

    /// The most moves this episode may take by the benchmarks' rule: `budget` times the
    /// optimal number of moves from where it started ([`crate::eval::budget_steps`]); `None`
    /// where the goal cannot be reached from there.
    pub fn budget_steps(&self, budget: f64) -> Option<u64> {
        let start = self.episode_start();
        self.goal_field()
            .path(self.truth(), start)
            .map(|p| crate::eval::budget_steps(p.len() - 1, budget))
    }

    /// An optimal path on the true map from the robot to the goal under the current rule;
    /// `None` where there is none.
    pub fn expert_path(&self) -> Option<Vec<Cell>> {
        self.goal_field().path(self.truth(), self.agent)
    }
}
