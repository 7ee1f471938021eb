use super::*;

/// A 16² VIN-style world and a task on it whose optimal path has several moves.
fn world() -> (Grid, Cell, Cell) {
    let grid = crate::generate::generate(crate::generate::MapKind::Vin, 16, 16, 3).unwrap();
    let (start, goal) = crate::scenarios::far_pair(&grid, CornerRule::NoCut).unwrap();
    (grid, start, goal)
}

/// A known-terrain episode.
fn episode(grid: &Grid, start: Cell, goal: Cell) -> Episode<'_> {
    Episode {
        grid,
        start,
        goal,
        unknown: false,
        route: None,
    }
}

/// A fake clock that advances by `tick` milliseconds each time it is read.
fn ticks(tick: f64) -> impl FnMut() -> f64 {
    let mut t = 0.0;
    move || {
        t += tick;
        t
    }
}

fn policies() -> Vec<Box<dyn Policy>> {
    vec![
        Box::new(crate::policy::ExpertPolicy::new()),
        Box::new(crate::policy::GreedyPolicy),
    ]
}

#[test]
fn a_comparison_runs_each_policy_as_an_episode_of_its_own() {
    let (grid, start, goal) = world();
    let ep = episode(&grid, start, goal);
    let runs = compare(ep, CornerRule::NoCut, 2.0, 16, policies(), &mut ticks(0.5)).unwrap();
    let moves = CostField::new(&grid, goal, CornerRule::NoCut)
        .path(&grid, start)
        .unwrap()
        .len()
        - 1;
    assert!(moves >= 8, "a far pair: {moves} moves");
    assert_eq!(runs.len(), 2);
    for (run, policy) in runs.iter().zip(policies()) {
        let alone =
            run_episode_timed(ep, CornerRule::NoCut, policy, 2.0, 16, &mut ticks(1.0)).unwrap();
        assert_eq!(run.reached, alone.success, "{}", run.policy);
        assert_eq!(run.steps, alone.steps, "{}", run.policy);
        assert_eq!(run.path_length, alone.path_length, "{}", run.policy);
        assert_eq!(run.optimal, alone.optimal);
        assert_eq!(run.budget_steps, 2 * moves as u64);
        // Every decision took one tick of the fake clock.
        assert_eq!(run.median_ms_per_decision, 0.5);
        assert_eq!(run.total_ms, 0.5 * alone.decision_ms.len() as f64);
    }
    assert_eq!(runs[0].policy, "expert");
    assert!(runs[0].reached);
    assert_eq!(runs[0].steps, moves as u64);
    assert!((runs[0].path_ratio.unwrap() - 1.0).abs() < 1e-9);
    assert_eq!(runs[1].policy, "greedy");
}

#[test]
fn a_run_out_of_budget_has_no_ratio_and_an_unreachable_goal_no_comparison() {
    let (mut grid, start, goal) = world();
    let mut tick = ticks(1.0);
    // Half the optimal number of moves: even the expert stops short.
    let ep = episode(&grid, start, goal);
    let runs = compare(ep, CornerRule::NoCut, 0.5, 16, policies(), &mut tick).unwrap();
    assert!(!runs[0].reached);
    assert_eq!(runs[0].path_ratio, None);
    assert_eq!(runs[0].steps, runs[0].budget_steps);
    // Wall the goal in.
    for d in crate::grid::Dir::ALL {
        if let Some(n) = grid.neighbour(goal, d) {
            grid.set_blocked(n, true);
        }
    }
    let ep = episode(&grid, start, goal);
    assert!(compare(ep, CornerRule::NoCut, 2.0, 16, policies(), &mut tick).is_none());
}
