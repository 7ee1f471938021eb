use super::*;

#[test]
fn a_flood_kept_through_edits_is_the_flood_made_anew() {
    use rand::{Rng, SeedableRng};
    let mut r = rand_chacha::ChaCha8Rng::seed_from_u64(12);
    let mut kept_through_blocking = 0;
    for (w, h) in [(1, 6), (5, 5), (12, 9), (24, 24)] {
        for rule in [CornerRule::Cut, CornerRule::NoCut] {
            let mut g = Grid::new(w, h).unwrap();
            for c in (0..w * h).map(|i| g.cell(i as usize)).collect::<Vec<_>>() {
                g.set_blocked(c, r.random_bool(0.3));
            }
            let from = g.cell(0);
            g.set_blocked(from, false);
            let mut seen = flood(&g, from, rule);
            for _ in 0..300 {
                let c = g.cell(r.random_range(1..g.len()));
                let blocked = !g.is_blocked(c);
                if blocked && seen[g.index(c)] && !blocking_keeps_connected(&g, c, rule) {
                    g.set_blocked(c, true);
                    seen = flood(&g, from, rule);
                    continue;
                }
                let was_seen = seen[g.index(c)];
                g.set_blocked(c, blocked);
                if blocked {
                    seen[g.index(c)] = false;
                    kept_through_blocking += was_seen as u32;
                } else {
                    flood_after_freeing(&g, &mut seen, c, rule);
                }
                assert_eq!(seen, flood(&g, from, rule), "{w}x{h} {rule:?} at {c:?}");
            }
        }
    }
    // The local test answered yes for many reached cells, so the case is exercised.
    assert!(kept_through_blocking > 100, "{kept_through_blocking}");
}

#[test]
fn blocking_a_cut_vertex_is_not_kept() {
    // A corridor one cell wide: blocking its middle disconnects it, under both rules.
    let mut g = Grid::new(5, 3).unwrap();
    for x in 0..5 {
        g.set_blocked(Cell::new(x, 0), true);
        g.set_blocked(Cell::new(x, 2), true);
    }
    for rule in [CornerRule::Cut, CornerRule::NoCut] {
        assert!(!blocking_keeps_connected(&g, Cell::new(2, 1), rule));
        // Its end: nothing beyond it.
        assert!(blocking_keeps_connected(&g, Cell::new(4, 1), rule));
    }
    // Open ground around the cell: a way round it.
    let g = Grid::new(5, 5).unwrap();
    assert!(blocking_keeps_connected(
        &g,
        Cell::new(2, 2),
        CornerRule::NoCut
    ));
    // Two cells touching only at a corner: connected with corner cutting only.
    let mut g = Grid::new(3, 3).unwrap();
    for c in [(1, 0), (2, 0), (0, 1), (2, 1), (0, 2), (1, 2), (2, 2)] {
        g.set_blocked(Cell::new(c.0, c.1), true);
    }
    g.set_blocked(Cell::new(2, 0), false);
    // Free: (0, 0), (1, 1), (2, 0). Blocking (1, 1) leaves (0, 0) and (2, 0) apart.
    assert!(!blocking_keeps_connected(
        &g,
        Cell::new(1, 1),
        CornerRule::Cut
    ));
}

#[test]
fn the_flood_reaches_what_the_grids_moves_reach() {
    use rand::{Rng, SeedableRng};
    let mut r = rand_chacha::ChaCha8Rng::seed_from_u64(11);
    for (w, h) in [(1, 1), (1, 9), (9, 1), (2, 2), (7, 5), (30, 30), (41, 17)] {
        for density in [0.0, 0.2, 0.35, 0.5] {
            let mut g = Grid::new(w, h).unwrap();
            for c in (0..w * h).map(|i| g.cell(i as usize)).collect::<Vec<_>>() {
                g.set_blocked(c, r.random_bool(density));
            }
            let from = g.cell(r.random_range(0..g.len()));
            for rule in [CornerRule::Cut, CornerRule::NoCut] {
                // The reference: a breadth-first search through `Grid::moves`.
                let mut want = vec![false; g.len()];
                let mut stack = vec![from];
                if g.is_free(from) {
                    want[g.index(from)] = true;
                } else {
                    stack.clear();
                }
                while let Some(c) = stack.pop() {
                    for (_, n) in g.moves(c, rule) {
                        if !std::mem::replace(&mut want[g.index(n)], true) {
                            stack.push(n);
                        }
                    }
                }
                assert_eq!(flood(&g, from, rule), want, "{w}x{h} {density} {rule:?}");
            }
        }
    }
}

fn wall_grid() -> Grid {
    // A wall with one gap at the bottom.
    crate::grid::walled_map(7, 7, 3, 6)
}

#[test]
fn dijkstra_and_astar_agree() {
    let g = wall_grid();
    for rule in [CornerRule::Cut, CornerRule::NoCut] {
        let f = CostField::new(&g, Cell::new(6, 0), rule);
        for s in g.free_cells() {
            let (_, len) = astar(&g, s, Cell::new(6, 0), rule).unwrap();
            assert!((f.distance(s) - len).abs() < 1e-9, "{s:?} {rule:?}");
            let p = f.path(&g, s).unwrap();
            assert!((path_length(&p) - len).abs() < 1e-9);
        }
    }
}

#[test]
fn unreachable_and_blocked_goals() {
    let mut g = wall_grid();
    g.set_blocked(Cell::new(3, 6), true);
    let f = CostField::new(&g, Cell::new(6, 0), CornerRule::Cut);
    assert!(!f.reachable(Cell::new(0, 0)));
    assert_eq!(f.best_move(&g, Cell::new(0, 0)), None);
    assert!(f.path(&g, Cell::new(0, 0)).is_none());
    assert!(astar(&g, Cell::new(0, 0), Cell::new(6, 0), CornerRule::Cut).is_none());
    assert!(!connected(
        &g,
        Cell::new(0, 0),
        Cell::new(6, 0),
        CornerRule::Cut
    ));
    let f = CostField::new(&g, Cell::new(3, 0), CornerRule::Cut);
    assert!(!f.reachable(Cell::new(0, 0)));
}

#[test]
fn corner_rule_changes_lengths() {
    let mut g = Grid::new(3, 3).unwrap();
    g.set_blocked(Cell::new(1, 0), true);
    let cut = CostField::new(&g, Cell::new(2, 1), CornerRule::Cut);
    let nocut = CostField::new(&g, Cell::new(2, 1), CornerRule::NoCut);
    // From (0,0): cut goes SE then E (sqrt2 + 1); no cut goes S, E, E... or S then SE? SE from
    // (0,1) to (1,2)? Either way it is longer than with cutting.
    assert!(cut.distance(Cell::new(0, 0)) < nocut.distance(Cell::new(0, 0)));
}

/// Dijkstra with a binary heap through [`Grid::moves`], the planner's earlier code.
fn heap_dijkstra(grid: &Grid, goal: Cell, rule: CornerRule) -> Vec<f64> {
    use std::cmp::Reverse;
    use std::collections::BinaryHeap;
    let mut dist = vec![f64::INFINITY; grid.len()];
    if grid.is_blocked(goal) {
        return dist;
    }
    let mut heap = BinaryHeap::new();
    dist[grid.index(goal)] = 0.0;
    // Non-negative floats order as their bits.
    heap.push(Reverse((0f64.to_bits(), grid.index(goal))));
    while let Some(Reverse((bits, i))) = heap.pop() {
        let cost = f64::from_bits(bits);
        if cost > dist[i] {
            continue;
        }
        for (d, n) in grid.moves(grid.cell(i), rule) {
            let (j, nc) = (grid.index(n), cost + d.cost());
            if nc < dist[j] {
                dist[j] = nc;
                heap.push(Reverse((nc.to_bits(), j)));
            }
        }
    }
    dist
}

#[test]
fn the_bucket_queue_gives_a_heaps_costs_to_the_bit() {
    use rand::{Rng, SeedableRng};
    let mut r = rand_chacha::ChaCha8Rng::seed_from_u64(21);
    let mut unreachable = 0;
    for (w, h) in [(1, 1), (1, 9), (7, 3), (16, 16), (40, 25), (90, 90)] {
        for density in [0.0, 0.15, 0.35] {
            for rule in CornerRule::ALL {
                let mut g = Grid::new(w, h).unwrap();
                for i in 0..g.len() {
                    g.set_blocked(g.cell(i), r.random_bool(density));
                }
                let goal = g.cell(r.random_range(0..g.len()));
                let want = heap_dijkstra(&g, goal, rule);
                let got = CostField::new(&g, goal, rule);
                for (i, want) in want.iter().enumerate() {
                    let c = g.cell(i);
                    assert_eq!(
                        got.distance(c).to_bits(),
                        want.to_bits(),
                        "{w}x{h} {density} {rule:?} goal {goal:?} at {c:?}"
                    );
                    unreachable += want.is_infinite() as u32;
                }
            }
        }
    }
    // Blocked goals and walled-off cells are exercised too.
    assert!(unreachable > 100, "{unreachable}");
}

#[test]
fn early_stop_is_exact_at_the_stop_cell() {
    let g = wall_grid();
    let full = CostField::new(&g, Cell::new(6, 0), CornerRule::NoCut);
    let part = CostField::until(&g, Cell::new(6, 0), CornerRule::NoCut, Cell::new(0, 0));
    assert_eq!(
        full.distance(Cell::new(0, 0)),
        part.distance(Cell::new(0, 0))
    );
}

/// The costs of `f` as bits, for comparing fields exactly.
fn bits(f: &CostField) -> Vec<u64> {
    f.dist.iter().map(|d| d.to_bits()).collect()
}

#[test]
fn a_repaired_field_is_the_field_made_anew_bit_for_bit() {
    use rand::{Rng, SeedableRng};
    let mut r = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let (mut repaired, mut remade, mut raised) = (0, 0, 0);
    for (w, h) in [(1, 9), (6, 5), (17, 13), (40, 40)] {
        for rule in [CornerRule::Cut, CornerRule::NoCut] {
            let mut g = Grid::new(w, h).unwrap();
            for i in 0..g.len() {
                g.set_blocked(g.cell(i), r.random_bool(0.25));
            }
            let goal = g.cell(r.random_range(0..g.len()));
            g.set_blocked(goal, false);
            let mut unlimited = CostField::new(&g, goal, rule);
            let mut limited = unlimited.clone();
            for round in 0..200 {
                // One cell toggled, or a stroke of a few (blocked and freed mixed); now and
                // then the goal itself.
                let n = if round % 3 == 0 {
                    r.random_range(2..6)
                } else {
                    1
                };
                let changed: Vec<Cell> =
                    (0..n).map(|_| g.cell(r.random_range(0..g.len()))).collect();
                for &c in &changed {
                    let blocked = r.random_bool(0.5);
                    g.set_blocked(c, blocked);
                }
                let fresh = CostField::new(&g, goal, rule);
                let before = bits(&unlimited);
                match unlimited.repair_within(&g, &changed, usize::MAX) {
                    Repair::Cells(_) => repaired += 1,
                    Repair::Remade => assert!(changed.contains(&goal)),
                }
                raised += (bits(&unlimited) != before) as u32;
                assert_eq!(
                    bits(&unlimited),
                    bits(&fresh),
                    "{w}x{h} {rule:?} {changed:?}"
                );
                if limited.repair(&g, &changed) == Repair::Remade {
                    remade += 1;
                }
                assert_eq!(bits(&limited), bits(&fresh), "{w}x{h} {rule:?} {changed:?}");
            }
        }
    }
    // Both outcomes and real changes happened.
    assert!(
        repaired > 1000 && remade > 100 && raised > 500,
        "{repaired} {remade} {raised}"
    );
}

#[test]
fn a_repair_reaching_too_many_cells_makes_the_field_anew() {
    // A corridor two cells high, the goal at one end: a wall near the far end raises a few
    // cells behind it; one near the goal raises almost all (past an eighth of the 400).
    let mut g = Grid::new(200, 2).unwrap();
    let goal = Cell::new(0, 0);
    let mut field = CostField::new(&g, goal, CornerRule::NoCut);
    g.set_blocked(Cell::new(190, 0), true);
    let far = field.repair(&g, &[Cell::new(190, 0)]);
    assert!(
        matches!(far, Repair::Cells(n) if (1..=50).contains(&n)),
        "{far:?}"
    );
    g.set_blocked(Cell::new(3, 0), true);
    assert_eq!(field.repair(&g, &[Cell::new(3, 0)]), Repair::Remade);
    assert_eq!(
        bits(&field),
        bits(&CostField::new(&g, goal, CornerRule::NoCut))
    );
    // A listed cell that did not change costs nothing.
    assert_eq!(field.repair(&g, &[Cell::new(100, 1)]), Repair::Cells(0));
}
