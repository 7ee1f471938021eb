//! Tests of the navigator.
use super::*;
use crate::policy::{ExpertPolicy, GreedyPolicy};

mod edits;
mod resume;
mod route;
mod unknown;

pub(super) fn open(w: u32, h: u32) -> Grid {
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
fn the_rule_input_shows_the_navigators_corner_rule() {
    let mut nav = Navigator::new(
        open(12, 12),
        Cell::new(2, 2),
        Cell::new(9, 9),
        CornerRule::Cut,
        Box::new(ExpertPolicy::new()),
        16,
    )
    .unwrap();
    nav.keep_encoding_as(crate::encoder::InputKind::GoseloRule);
    let plane = |nav: &Navigator| nav.encode_now().data[6 * 256..].to_vec();
    assert_eq!(plane(&nav), vec![1.0; 256]);
    nav.set_rule(CornerRule::NoCut);
    assert_eq!(plane(&nav), vec![0.0; 256]);
    nav.step();
    let kept = nav.last_encoding().unwrap();
    assert!(kept.data[6 * 256..].iter().all(|&v| v == 0.0));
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
    for _ in 0..3 {
        let r = nav.step();
        assert_eq!(r.status, Status::Boxed);
        assert_eq!(r.dir, None);
        assert_eq!(r.blocked, [true; 8]);
    }
    assert_eq!(nav.agent(), Cell::new(1, 1));
    // No step taken, so no visit and no path: what `resume` rebuilds from the path is what
    // the robot has.
    assert_eq!((nav.steps(), nav.path().len()), (0, 1));
    assert_eq!(nav.visits().iter().sum::<u32>(), 0);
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

/// A resumed episode keeps what loop escape knows of the way so far: the resumed robot leaves
/// the two-cell loop as the original does.
#[test]
fn a_resumed_episode_escapes_loops_as_the_original_would() {
    let make = || {
        Navigator::new(
            open(12, 3),
            Cell::new(3, 1),
            Cell::new(10, 1),
            CornerRule::NoCut,
            Box::new(Oscillating { escape: true }),
            8,
        )
        .unwrap()
    };
    let mut a = make();
    for _ in 0..3 {
        a.step();
    }
    let mut b = make();
    b.resume(a.path(), None).unwrap();
    while a.status() == Status::Moving && a.steps() < 40 {
        assert_eq!(b.step(), a.step());
    }
    assert_eq!(a.status(), Status::Arrived);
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
            legs: None,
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

/// Loop escape and forced avoidance count a cell's visits only when it was stood on during the
/// current leg: after the target changes, the robot may go back over its trail.
#[test]
fn avoidance_counts_the_visits_of_the_current_leg() {
    let grid = open(5, 5);
    let (here, east, west) = (Cell::new(2, 2), Cell::new(3, 2), Cell::new(1, 2));
    let (a, b) = (Cell::new(4, 4), Cell::new(0, 0));
    let mut visits = vec![0u32; 25];
    let mut legs = avoid::Legs::new(25);
    for c in [east, west] {
        visits[grid.index(c)] = 1;
    }
    // East stood on while driving to `a`, west while driving to `b`; now driving to `b`.
    legs.stand(grid.index(east), a);
    legs.stand(grid.index(west), b);
    legs.stand(grid.index(here), b);
    assert!(!legs.on_leg(grid.index(east)));
    assert!(legs.on_leg(grid.index(west)) && legs.on_leg(grid.index(here)));
    let mut scores = [0.0f32; 8];
    scores[Dir::E.index()] = 1.0;
    scores[Dir::SE.index()] = 0.9;
    let decide = |legs: Option<&avoid::Legs>, scores: &[f32; 8]| {
        let at = avoid::Surroundings {
            grid: &grid,
            rule: CornerRule::Cut,
            agent: here,
            visits: &visits,
            legs,
        };
        avoid::decide(&at, scores, true)
    };
    // East was stood on on another leg: no loop, the best move stands.
    assert_eq!(decide(Some(&legs), &scores), (Some(Dir::E), false));
    // Counting every visit, it is one, and loop escape turns to SE.
    assert_eq!(decide(None, &scores), (Some(Dir::SE), false));
    // West, stood on this leg, is one.
    let mut west_first = [0.0f32; 8];
    west_first[Dir::W.index()] = 1.0;
    west_first[Dir::SW.index()] = 0.9;
    assert_eq!(decide(Some(&legs), &west_first), (Some(Dir::SW), false));
    // A new episode forgets every leg.
    legs.clear();
    assert!(!legs.on_leg(grid.index(west)));
}

/// In the pure mode the target is the goal all episode: one leg, every visit counts.
#[test]
fn an_episode_in_the_pure_mode_is_one_leg() {
    let mut legs = avoid::Legs::new(4);
    let goal = Cell::new(1, 1);
    for i in 0..4 {
        legs.stand(i, goal);
    }
    assert!((0..4).all(|i| legs.on_leg(i)));
}

/// The step report names the moves the map and the corner rule refused where the robot
/// decided: a wall east of it, and without corner cutting the two diagonals beside that wall.
#[test]
fn a_step_reports_the_moves_blocked_where_the_robot_decided() {
    let mut g = open(8, 8);
    g.set_blocked(Cell::new(4, 3), true);
    let start = Cell::new(3, 3);
    let blocked_under = |rule| {
        let mut nav = Navigator::new(
            g.clone(),
            start,
            Cell::new(3, 6),
            rule,
            Box::new(ExpertPolicy::new()),
            16,
        )
        .unwrap();
        let r = nav.step();
        assert_ne!(r.at, start, "the robot moved on");
        r.blocked
    };
    // Dir index order: E, SE, S, SW, W, NW, N, NE.
    let mut nocut = [false; 8];
    for d in [Dir::E, Dir::SE, Dir::NE] {
        nocut[d as usize] = true;
    }
    assert_eq!(blocked_under(CornerRule::NoCut), nocut);
    let mut cut = [false; 8];
    cut[Dir::E as usize] = true;
    assert_eq!(blocked_under(CornerRule::Cut), cut);
}

/// The optimal length, the budget and the expert's path come from one field of the true map,
/// kept until the map, the goal or the rule changes; measured from the episode's start.
#[test]
fn one_kept_field_measures_the_episode_from_its_start() {
    let g = open(20, 10);
    let (start, goal) = (Cell::new(1, 5), Cell::new(18, 5));
    let mut nav = Navigator::new(
        g,
        start,
        goal,
        CornerRule::NoCut,
        Box::new(ExpertPolicy::new()),
        16,
    )
    .unwrap();
    assert_eq!(nav.optimal_length(), Some(17.0));
    assert_eq!(nav.budget_steps(2.0), Some(34));
    let field = nav.goal_field();
    for _ in 0..3 {
        nav.step();
    }
    // From the episode's start still, the field the same one.
    assert_eq!(nav.optimal_length(), Some(17.0));
    assert!(Rc::ptr_eq(&field, &nav.goal_field()));
    let path = nav.expert_path().unwrap();
    assert_eq!(path.first(), Some(&nav.agent()));
    assert_eq!(path.last(), Some(&goal));
    // A wall across the way: a new field, a longer way.
    for y in 0..9 {
        nav.set_cell(Cell::new(10, y), true).unwrap();
    }
    assert!(!Rc::ptr_eq(&field, &nav.goal_field()));
    assert!(nav.optimal_length().unwrap() > 17.0);
    for y in 0..10 {
        nav.set_cell(Cell::new(10, y), true).unwrap();
    }
    assert_eq!(nav.optimal_length(), None);
    assert_eq!(nav.budget_steps(2.0), None);
    assert_eq!(nav.expert_path(), None);
}
