//! Tests of the navigator.
use super::*;
use crate::policy::{ExpertPolicy, GreedyPolicy};

fn open(w: u32, h: u32) -> Grid {
    Grid::new(w, h).unwrap()
}

#[test]
fn expert_drives_optimally() {
    let g = crate::generate::generate(crate::generate::MapKind::Rooms, 40, 40, 2).unwrap();
    let (s, t) = crate::scenarios::far_pair(&g, CornerRule::NoCut).unwrap();
    let opt = planner::CostField::new(&g, t, CornerRule::NoCut).distance(s);
    let mut nav = Navigator::new(
        g,
        s,
        t,
        CornerRule::NoCut,
        Box::new(ExpertPolicy::new()),
        16,
    )
    .unwrap();
    assert_eq!(nav.run(10_000), Status::Arrived);
    assert!((nav.path_length() - opt).abs() < 1e-9);
}

#[test]
fn a_wall_painted_mid_run_is_driven_around() {
    let g = open(20, 20);
    let mut nav = Navigator::new(
        g,
        Cell::new(2, 10),
        Cell::new(17, 10),
        CornerRule::NoCut,
        Box::new(ExpertPolicy::new()),
        16,
    )
    .unwrap();
    for _ in 0..3 {
        nav.step();
    }
    // A wall across the straight route, open at the bottom.
    for y in 0..18 {
        nav.set_cell(Cell::new(10, y), true).unwrap();
    }
    assert_eq!(nav.run(200), Status::Arrived);
    assert!(nav.path().iter().any(|c| c.y >= 18), "went round the wall");
    assert!(nav.path().iter().all(|&c| nav.grid().is_free(c)));
}

#[test]
fn walled_off_goal_reports_no_path_and_keeps_acting() {
    let mut g = open(12, 12);
    for y in 0..12 {
        g.set_blocked(Cell::new(6, y), true);
    }
    let mut nav = Navigator::new(
        g,
        Cell::new(1, 5),
        Cell::new(10, 5),
        CornerRule::Cut,
        Box::new(ExpertPolicy::new()),
        16,
    )
    .unwrap();
    let r = nav.step();
    assert_eq!(r.status, Status::NoPath);
    assert!(r.dir.is_some(), "still acts");
    nav.run(50);
    assert_eq!(nav.status(), Status::NoPath);
    // Opening the wall lets it arrive.
    nav.set_cell(Cell::new(6, 5), false).unwrap();
    assert_eq!(nav.run(100), Status::Arrived);
}

#[test]
fn boxed_in_robot_stays_put() {
    let mut g = open(3, 3);
    for c in g.clone().free_cells() {
        if c != Cell::new(1, 1) && c != Cell::new(2, 2) {
            g.set_blocked(c, true);
        }
    }
    let mut nav = Navigator::new(
        g,
        Cell::new(1, 1),
        Cell::new(2, 2),
        CornerRule::NoCut,
        Box::new(GreedyPolicy),
        8,
    )
    .unwrap();
    let r = nav.step();
    assert_eq!(r.status, Status::Boxed);
    assert_eq!(r.dir, None);
    assert_eq!(nav.agent(), Cell::new(1, 1));
}

#[test]
fn greedy_uses_forced_avoidance() {
    let mut g = open(10, 5);
    g.set_blocked(Cell::new(4, 2), true);
    let mut nav = Navigator::new(
        g,
        Cell::new(3, 2),
        Cell::new(8, 2),
        CornerRule::Cut,
        Box::new(GreedyPolicy),
        8,
    )
    .unwrap();
    let r = nav.step();
    assert!(r.avoided);
    assert!(matches!(r.dir, Some(Dir::SE) | Some(Dir::NE)));
    assert_eq!(nav.run(50), Status::Arrived);
}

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
fn visit_counts_saturate() {
    let mut nav = Navigator::new(
        open(3, 3),
        Cell::new(1, 1),
        Cell::new(2, 2),
        CornerRule::Cut,
        Box::new(GreedyPolicy),
        8,
    )
    .unwrap();
    nav.visits[4] = u32::MAX;
    nav.step();
    assert_eq!(nav.visits()[4], u32::MAX);
}

#[test]
fn unknown_terrain_starts_blank_and_reveals_with_the_laser() {
    let mut g = open(40, 20);
    for y in 0..15 {
        g.set_blocked(Cell::new(20, y), true);
    }
    let truth = g.clone();
    let mut nav = Navigator::new(
        g,
        Cell::new(5, 5),
        Cell::new(35, 5),
        CornerRule::NoCut,
        Box::new(ExpertPolicy::new()),
        16,
    )
    .unwrap();
    nav.set_unknown_terrain(true);
    assert!(nav.unknown_terrain());
    assert_eq!(nav.truth(), &truth);
    // Facing east: the first scan sees the wall ahead, not the cells behind the robot.
    assert!(nav.grid().is_blocked(Cell::new(20, 5)));
    let seen = nav.seen().unwrap();
    assert!(!seen[nav.grid().index(Cell::new(0, 5))]);
    assert!(
        !seen[nav.grid().index(Cell::new(25, 5))],
        "nothing behind the wall"
    );
    // The expert on the known map reaches the goal round the wall.
    assert_eq!(nav.run(1_000), Status::Arrived);
    assert!(nav.path_length() > 30.0);
    for c in nav.path() {
        assert!(!truth.is_blocked(*c), "never inside an obstacle");
    }
    // Switching back gives the true map again.
    nav.set_unknown_terrain(false);
    assert_eq!(nav.grid(), &truth);
    assert!(nav.seen().is_none());
}

#[test]
fn an_unseen_obstacle_is_bumped_into_and_learned() {
    let mut g = open(10, 10);
    // Straight west of the robot, which faces east: unseen.
    g.set_blocked(Cell::new(4, 5), true);
    let mut nav = Navigator::new(
        g,
        Cell::new(5, 5),
        Cell::new(9, 5),
        CornerRule::NoCut,
        Box::new(GreedyPolicy),
        16,
    )
    .unwrap();
    nav.set_unknown_terrain(true);
    assert!(!nav.grid().is_blocked(Cell::new(4, 5)));
    nav.set_goal(Cell::new(0, 5)).unwrap();
    let r = nav.step();
    assert!(r.bumped, "{r:?}");
    assert_eq!(r.at, Cell::new(5, 5));
    assert!(
        nav.grid().is_blocked(Cell::new(4, 5)),
        "learned by the bump"
    );
    // Painting changes the truth; the robot learns it when its laser reaches the cell.
    assert!(nav.set_cell(Cell::new(7, 5), true).unwrap());
    assert!(!nav.grid().is_blocked(Cell::new(7, 5)));
    assert!(nav.truth().is_blocked(Cell::new(7, 5)));
}

/// Points west on even columns and east on odd ones (a two-cell loop), east always second best.
struct Oscillating {
    escape: bool,
}

impl Policy for Oscillating {
    fn name(&self) -> &'static str {
        "oscillating"
    }

    fn escapes_loops(&self) -> bool {
        self.escape
    }

    fn scores(&mut self, obs: &crate::policy::Observation) -> [f32; 8] {
        let mut s = [0.0; 8];
        s[Dir::E.index()] = 0.5;
        let best = if obs.agent.x % 2 == 0 { Dir::W } else { Dir::E };
        s[best.index()] = 1.0;
        s
    }
}

#[test]
fn loop_escape_leaves_a_two_cell_loop() {
    let run = |escape: bool| {
        let mut nav = Navigator::new(
            open(12, 3),
            Cell::new(3, 1),
            Cell::new(10, 1),
            CornerRule::NoCut,
            Box::new(Oscillating { escape }),
            8,
        )
        .unwrap();
        nav.run(40)
    };
    assert_ne!(
        run(false),
        Status::Arrived,
        "without escape it loops for ever"
    );
    assert_eq!(run(true), Status::Arrived);
}

#[test]
fn loop_escape_turns_away_from_a_cell_already_stood_on() {
    let grid = open(5, 5);
    let decide = |visits: &[u32], scores: &[f32; 8], escape: bool| {
        let here = avoid::Surroundings {
            grid: &grid,
            rule: CornerRule::Cut,
            agent: Cell::new(2, 2),
            visits,
        };
        avoid::decide(&here, scores, escape)
    };
    let mut visits = vec![0u32; 25];
    // E leads onto a cell stood on LOOP_VISITS times; the next three best (SE, NE, S) are
    // unvisited, and SE, the best of them, is taken.
    visits[grid.index(Cell::new(3, 2))] = LOOP_VISITS;
    let mut scores = [0.0f32; 8];
    for (d, s) in [(Dir::E, 1.0), (Dir::SE, 0.9), (Dir::NE, 0.8), (Dir::S, 0.7)] {
        scores[d.index()] = s;
    }
    assert_eq!(decide(&visits, &scores, false), (Some(Dir::E), false));
    assert_eq!(decide(&visits, &scores, true), (Some(Dir::SE), false));
    // A cell stood on fewer times than LOOP_VISITS does not trigger it.
    visits[grid.index(Cell::new(3, 2))] = LOOP_VISITS - 1;
    assert_eq!(decide(&visits, &scores, true), (Some(Dir::E), false));
}

/// A navigator with the shipped CNN on a rooms map, `(navigator, the map)`.
fn cnn_on_rooms(seed: u64) -> (Navigator, Grid) {
    let g = crate::generate::generate(crate::generate::MapKind::Rooms, 48, 48, seed).unwrap();
    let (s, t) = crate::scenarios::far_pair(&g, CornerRule::NoCut).unwrap();
    let policy = Box::new(crate::model::CnnPolicy::shipped().unwrap());
    let nav = Navigator::new(g.clone(), s, t, CornerRule::NoCut, policy, 32).unwrap();
    (nav, g)
}

#[test]
fn a_resumed_episode_drives_on_as_the_original_would() {
    let (mut a, g) = cnn_on_rooms(3);
    for _ in 0..25 {
        a.step();
    }
    let (mut b, _) = cnn_on_rooms(3);
    b.resume(a.path(), None).unwrap();
    assert_eq!(b.agent(), a.agent());
    assert_eq!(b.heading(), a.heading());
    assert_eq!(b.visits(), a.visits());
    assert_eq!((b.steps(), b.path()), (a.steps(), a.path()));
    assert!((b.path_length() - a.path_length()).abs() < 1e-9);
    assert_eq!(b.encode_now().data, a.encode_now().data);
    for _ in 0..40 {
        assert_eq!(b.step(), a.step());
    }
    assert_eq!(b.path(), a.path());
    assert!(b.path().iter().all(|&c| g.is_free(c)));
}

#[test]
fn a_resumed_episode_in_unknown_terrain_keeps_what_the_robot_had_seen() {
    let (mut a, _) = cnn_on_rooms(5);
    a.set_unknown_terrain(true);
    // On this map the robot sees every obstacle before it would bump into one, so the visits
    // too come back whole (a bump's visit is on no path).
    assert_eq!((0..30).filter(|_| a.step().bumped).count(), 0);
    let known = a.known().unwrap();
    assert!(
        known.contains(&crate::sensor::SEEN_OBSTACLE) && known.contains(&crate::sensor::UNSEEN)
    );
    let (mut b, _) = cnn_on_rooms(5);
    b.set_unknown_terrain(true);
    b.resume(a.path(), Some(&known)).unwrap();
    assert_eq!(b.grid(), a.grid(), "the known map");
    assert_eq!(b.seen(), a.seen());
    assert_eq!(b.truth(), a.truth());
    assert_eq!(b.visits(), a.visits());
    for _ in 0..20 {
        assert_eq!(b.step(), a.step());
    }
    assert_eq!(b.grid(), a.grid());
}

#[test]
fn a_bad_memory_is_refused_and_changes_nothing() {
    let mut g = open(10, 10);
    g.set_blocked(Cell::new(5, 5), true);
    let mut nav = Navigator::new(
        g,
        Cell::new(1, 1),
        Cell::new(8, 8),
        CornerRule::NoCut,
        Box::new(GreedyPolicy),
        8,
    )
    .unwrap();
    nav.step();
    let (path, visits, steps) = (nav.path().to_vec(), nav.visits().to_vec(), nav.steps());
    let c = Cell::new;
    type Case<'a> = (&'a [Cell], Option<&'a [u8]>, &'a str);
    let cases: [Case; 6] = [
        (&[], None, "the path is empty"),
        (
            &[c(1, 1), c(10, 1)],
            None,
            "path cell 1: cell (10, 1) is outside the 10x10 map",
        ),
        (
            &[c(1, 1), c(3, 1)],
            None,
            "path cell 1, (3, 1), is not one move from the cell before it",
        ),
        (
            &[c(4, 4), c(5, 5)],
            None,
            "the robot's cell (5, 5), the path's last, is an obstacle",
        ),
        (&[c(1, 1)], Some(&[0; 100]), "the terrain is known"),
        (
            &[c(1, 1), c(1, 1)],
            None,
            "path cell 1, (1, 1), is not one move",
        ),
    ];
    for (bad, known, why) in cases {
        let e = nav.resume(bad, known).unwrap_err().to_string();
        assert!(e.contains(why), "{e}");
        assert_eq!(
            (nav.path(), nav.visits(), nav.steps()),
            (&path[..], &visits[..], steps)
        );
    }
    nav.set_unknown_terrain(true);
    let seen = nav.seen().unwrap().to_vec();
    let e = nav
        .resume(&[c(1, 1)], Some(&[0; 99]))
        .unwrap_err()
        .to_string();
    assert_eq!(e, "what the robot knew has 99 cells, the map 100");
    let mut three = vec![0u8; 100];
    three[42] = 3;
    let e = nav
        .resume(&[c(1, 1)], Some(&three))
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("what the robot knew of cell 42 reads 3"),
        "{e}"
    );
    assert_eq!(nav.seen().unwrap(), &seen[..]);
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
fn the_laser_fan_is_drawn_from_the_robot_in_unknown_terrain_only() {
    let mut g = open(40, 20);
    for y in 0..20 {
        g.set_blocked(Cell::new(25, y), true);
    }
    let mut nav = Navigator::new(
        g,
        Cell::new(5, 10),
        Cell::new(20, 10),
        CornerRule::NoCut,
        Box::new(GreedyPolicy),
        16,
    )
    .unwrap();
    assert_eq!(nav.laser_fan(), None, "the terrain is known");
    nav.set_unknown_terrain(true);
    let fan = nav.laser_fan().unwrap();
    assert_eq!(fan.len(), crate::sensor::Laser::default().rays);
    let from = nav.agent().centre();
    for p in &fan {
        let v = *p - from;
        assert!(
            v.length() <= 100.0 + 1e-9 && v.x > 0.0,
            "{p:?}: ahead, within range"
        );
        assert!(p.x <= 25.5, "{p:?}: not beyond the wall");
    }
    assert!(
        (25.0..25.5).contains(&fan[fan.len() / 2].x),
        "the middle ray ends in the wall"
    );
}

#[test]
fn in_unknown_terrain_a_wall_painted_across_the_goal_is_no_path_and_its_gap_a_path_again() {
    // What the laser reveals changes only the known map; a wall painted on the true map, and
    // a gap opened in it, change whether the goal can be reached.
    let mut nav = Navigator::new(
        open(30, 12),
        Cell::new(2, 5),
        Cell::new(27, 5),
        CornerRule::NoCut,
        Box::new(ExpertPolicy::new()),
        16,
    )
    .unwrap();
    nav.set_unknown_terrain(true);
    assert_eq!(nav.step().status, Status::Moving);
    for y in 0..12 {
        nav.set_cell(Cell::new(20, y), true).unwrap();
    }
    assert_eq!(nav.step().status, Status::NoPath);
    assert_eq!(
        nav.step().status,
        Status::NoPath,
        "sensing keeps the verdict"
    );
    nav.set_cell(Cell::new(20, 3), false).unwrap();
    assert_eq!(nav.step().status, Status::Moving);
    assert_eq!(nav.run(200), Status::Arrived);
}
