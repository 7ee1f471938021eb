//! Built-in maps: generated worlds with fixed seeds, and a start and goal far apart.

use crate::generate::{generate, MapKind};
use crate::grid::{Cell, CornerRule, Grid};
use crate::scenarios::far_pair;

/// Names of the built-in maps, the default first.
pub const NAMES: [&str; 7] = [
    "default", "vin16", "vin28", "vin64", "rooms64", "maze64", "noise64",
];

/// The built-in map `name` with its start and goal, or `None` for an unknown name.
pub fn builtin(name: &str) -> Option<(Grid, Cell, Cell)> {
    let (kind, side, seed) = match name {
        "default" => (MapKind::Vin, 48, 1),
        "vin16" => (MapKind::Vin, 16, 1),
        "vin28" => (MapKind::Vin, 28, 1),
        "vin64" => (MapKind::Vin, 64, 1),
        "rooms64" => (MapKind::Rooms, 64, 2),
        "maze64" => (MapKind::Maze, 64, 3),
        "noise64" => (MapKind::Noise, 64, 4),
        _ => return None,
    };
    let grid = generate(kind, side, side, seed).ok()?;
    let (s, g) = far_pair(&grid, CornerRule::NoCut)?;
    Some((grid, s, g))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_builtin_has_a_path() {
        for name in NAMES {
            let (g, s, t) = builtin(name).unwrap();
            assert!(
                crate::planner::connected(&g, s, t, CornerRule::NoCut),
                "{name}"
            );
            assert!(s.octile(t) > 5.0, "{name}: start and goal far apart");
        }
        assert!(builtin("nope").is_none());
    }
}
