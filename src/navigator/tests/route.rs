//! Route-guided driving: the policy's goal is the route's next waypoint.
use super::*;

/// A 40×40 map with a wall across y = 20 from the left edge to x = 34: from the top left the
/// way to the bottom left goes round its end at the right.
fn walled() -> Grid {
    let mut g = open(40, 40);
    for x in 0..35 {
        g.set_blocked(Cell::new(x, 20), true);
    }
    g
}

fn greedy(grid: Grid, start: Cell, goal: Cell) -> Navigator {
    Navigator::new(
        grid,
        start,
        goal,
        CornerRule::NoCut,
        Box::new(GreedyPolicy),
        16,
    )
    .unwrap()
}

#[test]
fn a_route_of_near_waypoints_takes_greedy_round_a_wall_it_cannot_pass_alone() {
    let (start, goal) = (Cell::new(3, 5), Cell::new(3, 35));
    let mut pure = greedy(walled(), start, goal);
    assert_ne!(
        pure.run(400),
        Status::Arrived,
        "greedy alone runs into the wall"
    );
    let mut routed = greedy(walled(), start, goal);
    routed.set_route(Some(4)).unwrap();
    assert_eq!(routed.run(400), Status::Arrived);
    assert!(
        routed.path().iter().any(|c| c.y == 20 && c.x >= 35),
        "round the wall's end"
    );
    let counts = routed.route().unwrap().counts();
    assert_eq!(counts.fields, 1, "no edit, no new search");
}

#[test]
fn the_policy_sees_the_waypoint_as_its_goal_and_the_status_stays_the_goals() {
    let (start, goal) = (Cell::new(3, 5), Cell::new(3, 35));
    let mut nav = greedy(walled(), start, goal);
    nav.keep_encoding(true);
    nav.set_route(Some(8)).unwrap();
    assert_eq!(nav.target(), goal, "no route laid before the first step");
    nav.step();
    let w = nav.waypoints();
    assert_eq!(*w.last().unwrap(), goal);
    assert_eq!(nav.target(), w[0]);
    assert_ne!(w[0], goal);
    // The encoding is built toward the waypoint.
    assert_eq!(nav.last_encoding().unwrap().frame.goal, w[0]);
    assert_eq!(nav.status(), Status::Moving);
    // A spacing out of range changes nothing; the pure mode drops the waypoints.
    assert!(nav.set_route(Some(0)).is_err());
    assert_eq!(nav.route().unwrap().spacing(), 8);
    nav.set_route(None).unwrap();
    assert!(nav.waypoints().is_empty());
    assert_eq!(nav.target(), goal);
    nav.step();
    assert_eq!(nav.last_encoding().unwrap().frame.goal, goal);
}

#[test]
fn a_wall_painted_across_the_route_is_routed_round_at_the_next_step() {
    let (start, goal) = (Cell::new(20, 3), Cell::new(20, 36));
    let mut nav = greedy(open(40, 40), start, goal);
    nav.set_route(Some(4)).unwrap();
    for _ in 0..3 {
        nav.step();
    }
    assert_eq!(nav.route().unwrap().counts().fields, 1);
    // The same wall, painted now across the straight way down.
    for x in 0..35 {
        nav.set_cell(Cell::new(x, 20), true).unwrap();
    }
    nav.update_route();
    assert_eq!(
        nav.route().unwrap().counts().fields,
        2,
        "the cut route laid again"
    );
    assert!(nav.waypoints().iter().all(|w| w.y != 20 || w.x >= 35));
    assert_eq!(nav.run(400), Status::Arrived);
    // A new goal lays a new route from a new field.
    nav.set_goal(Cell::new(5, 5)).unwrap();
    nav.step();
    assert_eq!(nav.route().unwrap().counts().fields, 3);
}
