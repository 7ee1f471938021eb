use super::*;

fn outcome(optimal: f64, success: bool) -> Outcome {
    Outcome {
        success,
        path_length: optimal * 1.5,
        optimal,
        straight: optimal / 2.0,
        steps: optimal as u64,
        squeezes: 0,
        decision_ms: vec![1.0],
    }
}

/// The expert's path down a diagonal of gaps between walls counts each squeeze, and
/// `by_squeezes` puts each episode in its band.
#[test]
fn an_episode_counts_the_squeezes_of_the_experts_path() {
    // S at the top left, G at the bottom right; the only way runs down the diagonal,
    // each of its four moves between two walls.
    let rows = ["S#...", "#.#..", ".#.#.", "..#.#", "...#G"];
    let blocked: Vec<bool> = rows
        .iter()
        .flat_map(|r| r.bytes().map(|b| b == b'#'))
        .collect();
    let grid = Grid::from_cells(5, 5, blocked).unwrap();
    let (start, goal) = (Cell::new(0, 0), Cell::new(4, 4));
    let ep = episode(&grid, start, goal);
    let expert = || Box::new(crate::policy::ExpertPolicy::new()) as Box<dyn Policy>;
    let o = run_episode_timed(ep, CornerRule::Cut, expert(), 2.0, 16, &mut ticks(1.0)).unwrap();
    assert!(o.success);
    assert_eq!(o.squeezes, 4, "every move of the diagonal squeezes");
    // Without corner cutting there is no way at all.
    assert!(run_episode_timed(ep, CornerRule::NoCut, expert(), 2.0, 16, &mut ticks(1.0)).is_none());

    let open = Grid::new(5, 5).unwrap();
    let free = run_episode_timed(
        episode(&open, start, goal),
        CornerRule::Cut,
        expert(),
        2.0,
        16,
        &mut ticks(1.0),
    )
    .unwrap();
    assert_eq!(free.squeezes, 0);
    let one = Outcome {
        squeezes: 1,
        ..outcome(10.0, false)
    };
    let bands = by_squeezes(&[o.clone(), free, one, o]);
    let edges: Vec<_> = bands
        .iter()
        .map(|b| (b.min, b.max, b.summary.episodes))
        .collect();
    assert_eq!(
        edges,
        [(0.0, Some(1.0), 1), (1.0, Some(2.0), 1), (2.0, None, 2)]
    );
    assert_eq!(bands[1].summary.success_rate, 0.0);
    assert_eq!(bands[2].summary.success_rate, 1.0);
}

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

#[test]
fn every_episode_lands_in_exactly_one_length_band() {
    // Lengths on, just below and past every edge, and one past the last edge.
    let mut all = vec![outcome(0.0, true), outcome(5000.0, false)];
    for (i, &e) in LENGTH_BAND_EDGES.iter().enumerate() {
        all.push(outcome(e - 0.5, i % 2 == 0));
        all.push(outcome(e, i % 3 == 0));
    }
    let bands = by_length(&all);
    assert_eq!(
        bands.iter().map(|b| b.summary.episodes).sum::<usize>(),
        all.len()
    );
    assert_eq!(bands.len(), LENGTH_BAND_EDGES.len() + 1);
    for (i, b) in bands.iter().enumerate() {
        assert_eq!(b.max, LENGTH_BAND_EDGES.get(i).copied());
        let inside: Vec<Outcome> = all
            .iter()
            .filter(|o| o.optimal >= b.min && b.max.is_none_or(|m| o.optimal < m))
            .cloned()
            .collect();
        let want = summarise(&inside);
        assert_eq!(b.summary.episodes, want.episodes);
        assert_eq!(b.summary.success_rate, want.success_rate);
        // NaN (no successes) in both or the same number.
        assert_eq!(
            b.summary.mean_path_ratio.to_bits(),
            want.mean_path_ratio.to_bits()
        );
    }
    assert_eq!(bands[0].min, 0.0);
    assert_eq!(bands.last().unwrap().min, 1024.0);
    // The last band holds 1024 (i = 5, a failure) and 5000 (a failure); 1023.5 is below it.
    assert_eq!(bands.last().unwrap().summary.success_rate, 0.0);
    assert!(by_length(&[]).is_empty());
}

#[test]
fn detour_bands_start_at_one_and_read_optimal_over_straight() {
    let mut o = outcome(30.0, true);
    assert_eq!(o.detour(), 2.0);
    o.straight = 0.0;
    assert_eq!(o.detour(), 1.0);
    let mut straight = outcome(10.0, true);
    straight.straight = 10.0;
    let mut maze = outcome(50.0, false);
    maze.straight = 10.0;
    let bands = by_detour(&[straight, outcome(30.0, true), maze]);
    let edges: Vec<(f64, Option<f64>, usize)> = bands
        .iter()
        .map(|b| (b.min, b.max, b.summary.episodes))
        .collect();
    assert_eq!(
        edges,
        vec![(1.0, Some(1.05), 1), (2.0, Some(4.0), 1), (4.0, None, 1)]
    );
    assert_eq!(bands[2].summary.success_rate, 0.0);
}

#[test]
fn a_straight_way_counts_in_the_first_detour_band_whatever_the_rounding() {
    // On an open map the optimal path is the straight line, but Dijkstra's sum of √2 steps
    // and the octile formula can differ in the last bits.
    let grid = Grid::new(64, 64).unwrap();
    let (start, goal) = (Cell::new(1, 2), Cell::new(60, 45));
    let field = CostField::new(&grid, goal, CornerRule::NoCut);
    let mut o = outcome(field.distance(start), true);
    o.straight = start.octile(goal);
    assert!((o.optimal - o.straight).abs() < 1e-9);
    let mut below = o.clone();
    below.optimal = o.straight * (1.0 - 1e-15);
    let bands = by_detour(&[o, below]);
    assert_eq!(bands.len(), 1);
    assert_eq!((bands[0].min, bands[0].summary.episodes), (1.0, 2));
}
