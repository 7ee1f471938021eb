//! Policies: what the robot sees → 8 scores, one per world direction (index = [`Dir`] index,
//! higher is better). The navigator takes the best and applies forced avoidance.
//!
//! Here: the expert (Dijkstra from the goal, replanned when the map, goal or corner rule
//! changes) and a greedy straight-to-goal policy. The CNN policy lives in `model`, VIN's in
//! `vin`; [`PolicyFactory`] makes any of them.

use crate::encoder::{Encoding, InputKind};
use crate::grid::{Cell, CornerRule, Dir, Grid};
use crate::planner::CostField;
use serde::{Deserialize, Serialize};

mod factory;
pub use factory::{CnnOptions, FactoryError, PolicyFactory, Weights};

/// What a policy sees at one step.
pub struct Observation<'a> {
    /// The map the robot plans on.
    pub grid: &'a Grid,
    /// Visit counts, row-major (the current cell already counted).
    pub visits: &'a [u32],
    pub agent: Cell,
    pub goal: Cell,
    pub heading: Dir,
    pub rule: CornerRule,
    /// Changes whenever any cell of `grid` changes.
    pub map_version: u64,
    /// The GOSELO encoding of this step, present when the policy asks for it.
    pub encoding: Option<&'a Encoding>,
}

/// A policy's network does not take the encodings a navigator makes.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "the {policy} policy's network takes {channels} channels of side {min_side} to {side}; \
     the navigator encodes {want} channels of side {size}"
)]
pub struct EncodingMismatch {
    pub policy: &'static str,
    /// The channels and the largest side the network takes (a side rounded up to a multiple
    /// of 8 from `min_side` on gives the same network).
    pub channels: usize,
    pub min_side: usize,
    pub side: usize,
    /// The channels and the side the navigator encodes.
    pub want: usize,
    pub size: usize,
}

/// A navigation policy.
pub trait Policy {
    /// Short name (`expert`, `greedy`, `cnn`, ...).
    fn name(&self) -> &'static str;

    /// Which network input [`Observation::encoding`] must hold (`None`: no encoding needed).
    fn input(&self) -> Option<InputKind> {
        None
    }

    /// The side, in pixels, of the encoding this policy's network takes (`None`: any side,
    /// or no encoding at all).
    fn encoding_size(&self) -> Option<usize> {
        None
    }

    /// Whether this policy can drive a navigator that encodes at side `size`, and why not
    /// if it cannot (a network made for another input side).
    fn check_encoding_size(&self, size: usize) -> Result<(), EncodingMismatch> {
        let _ = size;
        Ok(())
    }

    /// Whether the navigator applies loop escape to this policy's choices
    /// ([`crate::navigator::LOOP_VISITS`]).
    fn escapes_loops(&self) -> bool {
        false
    }

    /// Scores of the eight world moves; higher is better. Illegal moves may score anything:
    /// the navigator never takes them.
    fn scores(&mut self, obs: &Observation) -> [f32; 8];
}

/// The names of the built-in policies.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PolicyKind {
    Expert,
    Greedy,
    /// GOSELO: the encoder + the CNN.
    Cnn,
    /// The ablation: GOSELO without the visit channels.
    NoVisits,
    /// The reactive-CNN baseline on agent-centred, un-rotated crops.
    Reactive,
    /// Value Iteration Networks (the paper's baseline).
    Vin,
}

impl PolicyKind {
    /// Every policy, in the order error messages list them.
    pub const ALL: [PolicyKind; 6] = [
        PolicyKind::Cnn,
        PolicyKind::Vin,
        PolicyKind::Reactive,
        PolicyKind::NoVisits,
        PolicyKind::Expert,
        PolicyKind::Greedy,
    ];

    /// Other names `--policy` and `setPolicy` take.
    pub const ALIASES: [(&'static str, PolicyKind); 1] = [("goselo", PolicyKind::Cnn)];

    /// The name `--policy` and `setPolicy` take (and serde writes).
    pub fn name(self) -> &'static str {
        match self {
            PolicyKind::Expert => "expert",
            PolicyKind::Greedy => "greedy",
            PolicyKind::Cnn => "cnn",
            PolicyKind::NoVisits => "novisits",
            PolicyKind::Reactive => "reactive",
            PolicyKind::Vin => "vin",
        }
    }
}

impl std::str::FromStr for PolicyKind {
    type Err = crate::names::UnknownName;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let (all, aliases) = (&PolicyKind::ALL, &PolicyKind::ALIASES);
        crate::names::parse_or_alias("policy", s, all, PolicyKind::name, aliases)
    }
}

/// The optimal planner as a policy: score = -(step cost + cost-to-go). When the goal cannot be
/// reached it still acts, scoring moves by the octile distance of their target to the goal.
#[derive(Default)]
pub struct ExpertPolicy {
    field: Option<(u64, CostField)>,
    replans: u64,
}

impl ExpertPolicy {
    pub fn new() -> Self {
        Self::default()
    }

    /// How many times the cost field was computed.
    pub fn replans(&self) -> u64 {
        self.replans
    }

    /// The cost field for this observation, recomputed only when the map, goal or rule changed.
    pub fn field(&mut self, obs: &Observation) -> &CostField {
        let stale = match &self.field {
            Some((v, f)) => *v != obs.map_version || f.goal() != obs.goal || f.rule() != obs.rule,
            None => true,
        };
        if stale {
            self.replans += 1;
            self.field = Some((
                obs.map_version,
                CostField::new(obs.grid, obs.goal, obs.rule),
            ));
        }
        &self.field.as_ref().expect("just set").1
    }
}

impl Policy for ExpertPolicy {
    fn name(&self) -> &'static str {
        "expert"
    }

    fn scores(&mut self, obs: &Observation) -> [f32; 8] {
        let field = self.field(obs);
        let reachable = field.reachable(obs.agent);
        let costs = field.move_costs(obs.grid, obs.agent);
        let mut out = [f32::NEG_INFINITY; 8];
        for d in Dir::ALL {
            if reachable {
                out[d.index()] = -(costs[d.index()] as f32);
            } else if let Some(n) = obs.grid.step(obs.agent, d, obs.rule) {
                out[d.index()] = -(d.cost() + n.octile(obs.goal)) as f32;
            }
        }
        out
    }
}

/// Moves straight towards the goal: score = cosine between the move and the goal direction.
#[derive(Default)]
pub struct GreedyPolicy;

impl Policy for GreedyPolicy {
    fn name(&self) -> &'static str {
        "greedy"
    }

    fn scores(&mut self, obs: &Observation) -> [f32; 8] {
        let to_goal = obs.goal.centre() - obs.agent.centre();
        let mut out = [0.0; 8];
        if to_goal.length_squared() == 0.0 {
            return out;
        }
        let to_goal = to_goal.normalize();
        for d in Dir::ALL {
            let (dx, dy) = d.offset();
            let v = glam::DVec2::new(dx as f64, dy as f64).normalize();
            out[d.index()] = v.dot(to_goal) as f32;
        }
        out
    }
}
