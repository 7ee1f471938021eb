use super::*;

fn known(grid: &Grid, map_version: u64, agent: Cell, goal: Cell) -> Known<'_> {
    Known {
        grid,
        map_version,
        agent,
        goal,
        rule: CornerRule::NoCut,
    }
}

/// Brings `r` up to date for a robot at `agent` on `g` (map version 0); the cell it drives to.
fn at(r: &mut Route, g: &Grid, agent: Cell, goal: Cell) -> Cell {
    r.update(&known(g, 0, agent, goal))
}

/// A 40×20 map with a wall down x = 20 from the top to y = 17: the way from the left half to
/// the right one goes round its foot.
fn walled() -> Grid {
    crate::grid::walled_map(40, 20, 20, 18)
}

#[test]
fn waypoints_lie_on_the_route_at_least_a_spacing_apart_and_end_at_the_goal() {
    let g = walled();
    let (a, goal) = (Cell::new(2, 2), Cell::new(37, 2));
    for spacing in [1, 2, 4, 8, 16, 32, 100] {
        let mut r = Route::new(spacing).unwrap();
        let first = at(&mut r, &g, a, goal);
        let w = r.waypoints();
        assert_eq!(first, w[0]);
        assert_eq!(*w.last().unwrap(), goal, "spacing {spacing}");
        let field = CostField::new(&g, goal, CornerRule::NoCut);
        let mut before = field.distance(a);
        for c in &w {
            let d = field.distance(*c);
            // Along one shortest route: each waypoint a spacing nearer the goal, the goal
            // possibly less.
            assert!(
                before - d >= spacing as f64 - 1e-9 || *c == goal,
                "{spacing}: {w:?}"
            );
            before = d;
        }
        // Diagonal moves may carry a waypoint up to √2 past its spacing.
        let len = field.distance(a);
        let most = (len / spacing as f64).ceil().max(1.0) as usize;
        let least = (len / (spacing as f64 + 1.5)).floor() as usize;
        assert!(
            (least..=most).contains(&w.len()),
            "spacing {spacing}: {}",
            w.len()
        );
    }
}

#[test]
fn the_next_waypoint_is_taken_within_a_cell_of_the_current_one() {
    let g = Grid::new(64, 8).unwrap();
    let goal = Cell::new(63, 0);
    let mut r = Route::new(16).unwrap();
    assert_eq!(at(&mut r, &g, Cell::new(0, 0), goal), Cell::new(16, 0));
    // Two cells short, beside the route: still the first.
    assert_eq!(at(&mut r, &g, Cell::new(14, 2), goal), Cell::new(16, 0));
    // Within one cell: the second.
    assert_eq!(at(&mut r, &g, Cell::new(15, 1), goal), Cell::new(32, 0));
    // Nearer the goal than the second, off the route: the third.
    assert_eq!(at(&mut r, &g, Cell::new(40, 6), goal), Cell::new(48, 0));
    assert_eq!(r.waypoints(), [Cell::new(48, 0), goal]);
    assert_eq!(
        r.counts(),
        RouteCounts {
            fields: 1,
            repairs: 0,
            routes: 1
        }
    );
}

#[test]
fn an_edit_that_cuts_the_route_routes_again_and_one_beside_it_does_not() {
    let mut g = walled();
    let (a, goal) = (Cell::new(2, 2), Cell::new(37, 2));
    let mut r = Route::new(8).unwrap();
    at(&mut r, &g, a, goal);
    let path = r.plan.as_ref().unwrap().path.clone();
    // A wall far from the route.
    g.set_blocked(Cell::new(5, 15), true);
    assert!(!path.contains(&Cell::new(5, 15)));
    let before = r.waypoints();
    assert_eq!(r.update(&known(&g, 1, a, goal)), before[0]);
    assert_eq!(
        r.counts(),
        RouteCounts {
            fields: 1,
            repairs: 0,
            routes: 1
        }
    );
    // Close the way round the wall's foot: the route is cut, the goal cut off.
    for y in 18..20 {
        g.set_blocked(Cell::new(20, y), true);
    }
    assert_eq!(r.update(&known(&g, 2, a, goal)), goal);
    assert!(r.waypoints().is_empty());
    assert_eq!(r.counts().fields, 2);
    // Open a door at the top: a new route through it.
    g.set_blocked(Cell::new(20, 1), false);
    let t = r.update(&known(&g, 3, a, goal));
    assert_ne!(t, goal);
    assert!(r.plan.as_ref().unwrap().path.contains(&Cell::new(20, 1)));
    assert_eq!(
        r.counts(),
        RouteCounts {
            fields: 3,
            repairs: 0,
            routes: 2
        }
    );
}

#[test]
fn a_wall_on_the_route_in_open_ground_repairs_the_field_and_routes_round_it() {
    let mut g = Grid::new(100, 100).unwrap();
    let (a, goal) = (Cell::new(10, 50), Cell::new(90, 50));
    let mut r = Route::new(8).unwrap();
    at(&mut r, &g, a, goal);
    let wall = r.waypoints()[1];
    g.set_blocked(wall, true);
    let t = r.update(&known(&g, 1, a, goal));
    assert_eq!(
        r.counts(),
        RouteCounts {
            fields: 1,
            repairs: 1,
            routes: 2
        }
    );
    assert!(!r.plan.as_ref().unwrap().path.contains(&wall));
    // The route a route layer new to the map lays.
    let mut new = Route::new(8).unwrap();
    assert_eq!(new.update(&known(&g, 1, a, goal)), t);
    assert_eq!(new.waypoints(), r.waypoints());
}

#[test]
fn a_robot_that_strays_is_routed_again_from_where_it_stands_without_a_search() {
    let g = Grid::new(100, 100).unwrap();
    let goal = Cell::new(90, 50);
    let mut r = Route::new(8).unwrap();
    assert_eq!(at(&mut r, &g, Cell::new(10, 50), goal), Cell::new(18, 50));
    // Far back from the first waypoint: more than two spacings of cost-to-go behind it.
    let t = at(&mut r, &g, Cell::new(1, 50), goal);
    assert_eq!(t, Cell::new(9, 50));
    assert_eq!(
        r.counts(),
        RouteCounts {
            fields: 1,
            repairs: 0,
            routes: 2
        }
    );
    // A robot that moved (a new episode) is routed from its cell.
    r.forget();
    // Down the diagonal: six moves make the first spacing.
    assert_eq!(at(&mut r, &g, Cell::new(50, 10), goal), Cell::new(56, 16));
    assert_eq!(
        r.counts(),
        RouteCounts {
            fields: 1,
            repairs: 0,
            routes: 3
        }
    );
    // A new goal makes a new field.
    r.update(&known(&g, 0, Cell::new(50, 10), Cell::new(5, 5)));
    assert_eq!(r.counts().fields, 2);
}

#[test]
fn a_robot_on_a_cell_freed_since_the_field_was_made_gets_a_new_one() {
    let mut g = walled();
    let goal = Cell::new(37, 2);
    let mut r = Route::new(8).unwrap();
    at(&mut r, &g, Cell::new(2, 2), goal);
    g.set_blocked(Cell::new(20, 5), false);
    // The robot dragged onto the freed cell; the route forgotten as a new episode does.
    r.forget();
    let t = r.update(&known(&g, 1, Cell::new(20, 5), goal));
    assert!(t.x > 20, "{t:?}");
    assert_eq!(r.counts().fields, 2);
}

#[test]
fn a_spacing_must_be_a_whole_number_of_cells_in_range() {
    assert_eq!(Route::check_spacing(16.0), Ok(16));
    for bad in [0.0, -3.0, 2.5, f64::NAN, f64::INFINITY, 4097.0] {
        let e = Route::check_spacing(bad).unwrap_err();
        assert!(
            e.to_string().starts_with("the waypoint spacing must be"),
            "{e}"
        );
    }
    assert!(Route::new(0).is_err());
    assert_eq!(
        Route::new(5000).err().unwrap().to_string(),
        "the waypoint spacing must be a whole number of cells from 1 to 4096, not 5000"
    );
}
