use super::*;
use goselo::grid::{Cell, Grid};
use goselo::planner::CostField;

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
    let run = |grid: &Grid, rule| {
        let ep = Episode {
            grid,
            start,
            goal,
            unknown: false,
            route: None,
        };
        let expert = Box::new(goselo::policy::ExpertPolicy::new());
        run_episode(ep, rule, expert, 2.0, 16)
    };
    let o = run(&grid, CornerRule::Cut).unwrap();
    assert!(o.success);
    assert_eq!(o.squeezes, 4, "every move of the diagonal squeezes");
    // Without corner cutting there is no way at all.
    assert!(run(&grid, CornerRule::NoCut).is_none());

    let free = run(&Grid::new(5, 5).unwrap(), CornerRule::Cut).unwrap();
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
