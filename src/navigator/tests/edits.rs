//! Navigator tests: edits between steps (cells, goal, robot, a new task, a random goal).
use super::*;

#[test]
fn edits_are_validated() {
    let mut nav = Navigator::new(
        open(5, 5),
        Cell::new(0, 0),
        Cell::new(4, 4),
        CornerRule::Cut,
        Box::new(GreedyPolicy),
        8,
    )
    .unwrap();
    assert!(nav.set_cell(Cell::new(5, 0), true).is_err());
    assert_eq!(nav.set_cell(Cell::new(0, 0), true), Ok(false), "robot cell");
    assert_eq!(nav.set_cell(Cell::new(4, 4), true), Ok(false), "goal cell");
    nav.set_cell(Cell::new(2, 2), true).unwrap();
    assert!(matches!(
        nav.set_goal(Cell::new(2, 2)),
        Err(EditError::Blocked(2, 2))
    ));
    assert!(nav.set_robot(Cell::new(9, 9)).is_err());
    assert_eq!(nav.paint(Cell::new(2, 2), 1, true).unwrap(), 4);
    assert!(Navigator::new(
        open(5, 5),
        Cell::new(0, 0),
        Cell::new(9, 4),
        CornerRule::Cut,
        Box::new(GreedyPolicy),
        8
    )
    .is_err());
}

#[test]
fn a_brush_wider_than_the_map_paints_the_map_and_stops() {
    let mut nav = Navigator::new(
        open(6, 4),
        Cell::new(0, 0),
        Cell::new(5, 3),
        CornerRule::Cut,
        Box::new(GreedyPolicy),
        8,
    )
    .unwrap();
    // Every cell but the robot's and the goal's; before, the loop ran over the whole square
    // of side 2 × radius + 1 (2^33 + 1 here) and its squares overflowed.
    assert_eq!(nav.paint(Cell::new(5, 0), u32::MAX, true), Ok(22));
    assert_eq!(nav.paint(Cell::new(0, 3), u32::MAX, false), Ok(22));
    assert!(nav.grid().free_cells().count() == 24);
    // A disc cut by the map's edge: radius 1 at a corner covers it and two neighbours.
    assert_eq!(nav.paint(Cell::new(5, 0), 1, true), Ok(3));
}

#[test]
fn a_new_task_moves_robot_and_goal_at_once_or_changes_nothing() {
    let mut g = open(12, 10);
    g.set_blocked(Cell::new(6, 6), true);
    let mut nav = Navigator::new(
        g,
        Cell::new(1, 1),
        Cell::new(10, 1),
        CornerRule::NoCut,
        Box::new(GreedyPolicy),
        16,
    )
    .unwrap();
    for _ in 0..3 {
        nav.step();
    }
    let (agent, path) = (nav.agent(), nav.path().to_vec());
    let bad = [
        (
            Cell::new(6, 6),
            Cell::new(2, 2),
            "the start: cell (6, 6) is an obstacle",
        ),
        (
            Cell::new(2, 2),
            Cell::new(6, 6),
            "the goal: cell (6, 6) is an obstacle",
        ),
        (
            Cell::new(12, 2),
            Cell::new(2, 2),
            "the start: cell (12, 2) is outside the 12x10 map",
        ),
        (
            Cell::new(2, 2),
            Cell::new(2, 10),
            "the goal: cell (2, 10) is outside the 12x10 map",
        ),
    ];
    for (s, t, why) in bad {
        assert_eq!(nav.set_task(s, t).unwrap_err().to_string(), why);
        assert_eq!(
            (nav.agent(), nav.goal(), nav.path()),
            (agent, Cell::new(10, 1), &path[..])
        );
    }
    nav.set_task(Cell::new(2, 8), Cell::new(10, 8)).unwrap();
    assert_eq!(
        (nav.agent(), nav.goal()),
        (Cell::new(2, 8), Cell::new(10, 8))
    );
    assert_eq!(nav.path(), &[Cell::new(2, 8)]);
    assert_eq!(nav.steps(), 0);
    assert_eq!(nav.heading(), Dir::E, "facing the new goal");
    assert!(
        nav.visits().iter().all(|&v| v == 0),
        "the old visits are gone"
    );
    assert_eq!(nav.run(100), Status::Arrived);
}

#[test]
fn a_random_goal_starts_an_episode_on_the_true_map_or_changes_nothing() {
    // In unknown terrain the robot has seen nothing yet: the goal is drawn on the true map,
    // so never beyond the wall at x = 8.
    let mut g = open(16, 16);
    for y in 0..16 {
        g.set_blocked(Cell::new(8, y), true);
    }
    let mut nav = Navigator::new(
        g,
        Cell::new(2, 2),
        Cell::new(6, 12),
        CornerRule::NoCut,
        Box::new(GreedyPolicy),
        16,
    )
    .unwrap();
    nav.set_unknown_terrain(true);
    for _ in 0..3 {
        nav.step();
    }
    let goal = nav.random_goal(11).unwrap();
    assert!(goal.x < 8 && goal.octile(nav.agent()) >= 4.0, "{goal:?}");
    assert_eq!((nav.goal(), nav.steps()), (goal, 0));
    assert_eq!(nav.path(), &[nav.agent()]);
    assert!(nav.visits().iter().all(|&v| v == 0));
    assert!(nav.unknown_terrain(), "the terrain stays as it was");
    let mut again = Navigator::new(
        nav.truth().clone(),
        nav.agent(),
        Cell::new(6, 12),
        CornerRule::NoCut,
        Box::new(GreedyPolicy),
        16,
    )
    .unwrap();
    assert_eq!(again.random_goal(11), Some(goal), "the seed decides");

    // Walled in alone: no goal, nothing changes.
    let mut cell = open(5, 5);
    for (x, y) in [
        (1, 2),
        (3, 2),
        (2, 1),
        (2, 3),
        (1, 1),
        (3, 1),
        (1, 3),
        (3, 3),
    ] {
        cell.set_blocked(Cell::new(x, y), true);
    }
    let mut boxed = Navigator::new(
        cell,
        Cell::new(2, 2),
        Cell::new(0, 0),
        CornerRule::Cut,
        Box::new(GreedyPolicy),
        16,
    )
    .unwrap();
    assert_eq!(boxed.random_goal(1), None);
    assert_eq!(boxed.goal(), Cell::new(0, 0));
}

#[test]
fn the_episode_changes_whenever_the_path_is_replaced_and_only_then() {
    let mut nav = Navigator::new(
        open(8, 8),
        Cell::new(0, 0),
        Cell::new(7, 7),
        CornerRule::Cut,
        Box::new(GreedyPolicy),
        8,
    )
    .unwrap();
    let mut last = nav.episode();
    // Steps and painted walls keep the episode, and the path held before stays its prefix.
    let held = nav.path().to_vec();
    nav.step();
    nav.set_cell(Cell::new(4, 0), true).unwrap();
    nav.step();
    assert_eq!(nav.episode(), last);
    assert_eq!(nav.path()[..held.len()], held[..]);
    let mut changes = |nav: &mut Navigator, what: &str| {
        assert_ne!(nav.episode(), last, "{what}");
        assert_eq!(nav.path().len(), 1, "{what}");
        last = nav.episode();
    };
    nav.new_episode();
    changes(&mut nav, "new episode");
    nav.step();
    nav.set_goal(Cell::new(6, 7)).unwrap();
    changes(&mut nav, "goal");
    nav.step();
    nav.set_robot(Cell::new(0, 1)).unwrap();
    changes(&mut nav, "robot");
    nav.step();
    nav.set_task(Cell::new(0, 0), Cell::new(7, 7)).unwrap();
    changes(&mut nav, "task");
    nav.step();
    nav.random_goal(3).unwrap();
    changes(&mut nav, "random goal");
    // A resumed path of two cells: a new episode too.
    nav.resume(&[Cell::new(0, 0), Cell::new(1, 1)], None)
        .unwrap();
    assert_ne!(nav.episode(), last, "resume");
}

#[test]
fn the_reachability_kept_through_paint_and_erase_is_the_flood_made_anew() {
    use rand::{Rng, SeedableRng};
    let mut r = rand_chacha::ChaCha8Rng::seed_from_u64(21);
    let mut kept = 0;
    for (unknown, rule) in [
        (false, CornerRule::Cut),
        (false, CornerRule::NoCut),
        (true, CornerRule::NoCut),
    ] {
        let grid = crate::generate::generate(crate::generate::MapKind::Vin, 24, 24, 3).unwrap();
        let free: Vec<Cell> = grid.free_cells().collect();
        let (start, goal) = (free[0], free[free.len() - 1]);
        let mut nav = Navigator::new(grid, start, goal, rule, Box::new(GreedyPolicy), 8).unwrap();
        nav.set_unknown_terrain(unknown);
        for round in 0..200 {
            let c = Cell::new(r.random_range(0..24), r.random_range(0..24));
            nav.paint(c, r.random_range(0..2), r.random_bool(0.6))
                .unwrap();
            if round % 3 == 0 {
                nav.step();
            }
            let want = planner::flood(nav.truth(), nav.goal, rule);
            if let Some(reach) = nav.reach.as_ref().filter(|r| r.truth == nav.truth_key()) {
                kept += 1;
                assert_eq!(
                    reach.cells, want,
                    "round {round}, unknown {unknown}, {rule:?}"
                );
            }
            assert_eq!(nav.goal_reachable(), want[nav.grid.index(nav.agent)]);
        }
    }
    // The flood was carried over the edits, not only made anew.
    assert!(kept > 100, "{kept}");
}
