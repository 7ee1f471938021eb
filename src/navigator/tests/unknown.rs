//! Navigator tests: unknown terrain (the laser, bumps, its field of view, reachability).
use super::*;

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

/// Greedy in unknown terrain at (5, 5) of an open 10x10 map, facing east, the goal at (0, 5)
/// west, and straight west of the robot an unseen obstacle at (4, 5): its first step bumps.
pub(super) fn facing_away_from_an_unseen_wall() -> Navigator {
    let mut g = open(10, 10);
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
    nav.set_goal(Cell::new(0, 5)).unwrap();
    nav
}

#[test]
fn an_unseen_obstacle_is_bumped_into_and_learned() {
    let mut nav = facing_away_from_an_unseen_wall();
    assert!(!nav.grid().is_blocked(Cell::new(4, 5)));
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
