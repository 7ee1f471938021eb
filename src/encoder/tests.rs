//! Tests of the encoder.
use super::*;

#[test]
fn classes_map_to_world_moves() {
    // Goal straight east of the agent: "up" (class 6) is east.
    let f = Frame::new(Cell::new(2, 5), Cell::new(9, 5), Dir::N);
    assert_eq!(f.world_dir(6), Dir::E);
    assert_eq!(f.world_dir(0), Dir::S, "goal-frame east is world south");
    for d in Dir::ALL {
        assert_eq!(f.world_dir(f.class_of(d)), d);
    }
    // Goal straight north: the frame is the identity.
    let f = Frame::new(Cell::new(5, 9), Cell::new(5, 2), Dir::E);
    for k in 0..8 {
        assert_eq!(f.world_dir(k), Dir::from_index(k));
    }
}

#[test]
fn same_cell_uses_the_heading() {
    let f = Frame::new(Cell::new(3, 3), Cell::new(3, 3), Dir::W);
    assert_eq!(f.l, 0);
    assert_eq!(f.world_dir(6), Dir::W);
    assert_eq!(f.sides, [4.0, 4.0, 8.0]);
    let f = Frame::new(Cell::new(3, 3), Cell::new(4, 4), Dir::W);
    assert_eq!(f.l, 1);
    assert_eq!(f.sides, [5.0, 4.0, 8.0]);
    assert_eq!(f.world_dir(6), Dir::SE);
}

#[test]
fn reactive_input_is_north_up_with_the_goal_marked() {
    let mut g = Grid::new(100, 100).unwrap();
    g.set_blocked(Cell::new(50, 40), true);
    let e = Encoder::new(&g, &[0; 10000], 32).unwrap();
    let enc = e.encode_as(
        InputKind::Reactive,
        Cell::new(50, 50),
        Cell::new(52, 50),
        Dir::E,
        CornerRule::Cut,
    );
    for k in 0..8 {
        assert_eq!(enc.frame.world_dir(k), Dir::from_index(k));
    }
    // Scale 0 is one cell per pixel, the agent on pixel (15, 15): the obstacle 10 cells
    // north of it.
    assert_eq!(enc.at(0, 5, 15), 1.0);
    assert_eq!(enc.data[..1024].iter().sum::<f32>(), 1.0);
    assert_eq!(enc.at(3, 15, 17), 1.0, "goal two cells east");
    // A goal far away is drawn on the border of the smallest crop.
    let enc = e.encode_as(
        InputKind::Reactive,
        Cell::new(50, 50),
        Cell::new(99, 50),
        Dir::E,
        CornerRule::Cut,
    );
    assert_eq!(enc.at(3, 15, 31), 1.0);
    assert_eq!(enc.data[3 * 1024..4 * 1024].iter().sum::<f32>(), 1.0);
    let nv = e.encode_as(
        InputKind::NoVisits,
        Cell::new(50, 50),
        Cell::new(99, 50),
        Dir::E,
        CornerRule::Cut,
    );
    assert!(nv.data[3 * 1024..].iter().all(|&v| v == 0.0));
}

#[test]
fn the_sqrt_input_lifts_faint_walls_and_keeps_the_visits() {
    // A one-cell wall across a 300-cell task: at the L + 4 crop a pixel covers ~10 cells.
    let mut g = Grid::new(400, 400).unwrap();
    for x in 100..300 {
        g.set_blocked(Cell::new(x, 200), true);
    }
    let mut visits = vec![0; 400 * 400];
    visits[350 * 400 + 200] = 4;
    let e = Encoder::new(&g, &visits, 32).unwrap();
    let (p, goal) = (Cell::new(200, 350), Cell::new(200, 50));
    let plain = e.encode(p, goal, Dir::N);
    let lifted = e.encode_as(InputKind::GoseloSqrt, p, goal, Dir::N, CornerRule::Cut);
    assert_eq!(lifted.data.len(), plain.data.len());
    assert_eq!(lifted.data[3 * 1024..], plain.data[3 * 1024..]);
    let wall = (0..1024).map(|k| plain.data[k]).fold(0.0, f32::max);
    assert!(wall > 0.05 && wall < 0.2, "the wall averages to {wall}");
    for (a, b) in plain.data[..3 * 1024].iter().zip(&lifted.data[..3 * 1024]) {
        assert_eq!(*b, a.sqrt());
    }
    let lifted_wall = (0..1024).map(|k| lifted.data[k]).fold(0.0, f32::max);
    assert!(lifted_wall > 0.2, "lifted to {lifted_wall}");
}

#[test]
fn the_near_input_is_goselo_up_to_near_l_and_a_nearer_goals_beyond() {
    let g = crate::generate::generate(crate::generate::MapKind::Rooms, 300, 300, 3).unwrap();
    let visits = vec![0; g.len()];
    let e = Encoder::new(&g, &visits, 32).unwrap();
    let p = Cell::new(20, 150);
    // Within NEAR_L: the GOSELO map itself.
    let close = Cell::new(60, 170);
    assert_eq!(
        e.encode_as(InputKind::GoseloNear, p, close, Dir::E, CornerRule::Cut)
            .data,
        e.encode(p, close, Dir::E).data
    );
    // Beyond: the map of the cell NEAR_L away on the line (here along a row), same frame
    // orientation and goal.
    let far = Cell::new(280, 150);
    let near = e.encode_as(InputKind::GoseloNear, p, far, Dir::E, CornerRule::Cut);
    let stand_in = e.encode(p, Cell::new(20 + NEAR_L as u32, 150), Dir::E);
    assert_eq!(near.frame.goal, far);
    assert_eq!(near.frame.down, e.encode(p, far, Dir::E).frame.down);
    assert_eq!(near.frame.sides, [NEAR_L + 4.0, 4.0 * NEAR_L, 8.0 * NEAR_L]);
    assert_eq!(near.frame.centre, stand_in.frame.centre);
    assert_eq!(near.data, stand_in.data);
    assert_ne!(near.data, e.encode(p, far, Dir::E).data);
}

#[test]
fn local_view_is_sharp_around_the_agent() {
    let mut g = Grid::new(100, 100).unwrap();
    g.set_blocked(Cell::new(50, 40), true);
    let mut visits = vec![0; 10000];
    visits[51 * 100 + 50] = 3;
    let e = Encoder::new(&g, &visits, 32).unwrap();
    // Goal far north: the frame is north up, the local view one cell per pixel.
    let (p, goal) = (Cell::new(50, 51), Cell::new(50, 1));
    let enc = e.encode_as(InputKind::GoseloLocal, p, goal, Dir::N, CornerRule::Cut);
    assert_eq!(InputKind::GoseloLocal.channels(), 8);
    assert_eq!(enc.data.len(), 8 * 1024);
    let plain = e.encode(p, goal, Dir::N);
    assert_eq!(enc.data[..6 * 1024], plain.data[..]);
    // The agent is on row 15, between columns 15 and 16; the obstacle 11 rows above it
    // covers half of each of those two pixels.
    assert_eq!(enc.at(6, 4, 15), 0.5);
    assert_eq!(enc.at(6, 4, 16), 0.5);
    assert_eq!(enc.data[6 * 1024..7 * 1024].iter().sum::<f32>(), 1.0);
    // Three visits are 3 half units, half a cell in each of two pixels: 0.75 each.
    assert_eq!(enc.at(7, 15, 15), 0.75);
    assert_eq!(enc.at(7, 15, 16), 0.75);
    assert!(is_obstacle_channel(6) && !is_obstacle_channel(7) && !is_obstacle_channel(3));
}

#[test]
fn the_rule_input_adds_a_plane_of_ones_for_corner_cutting_and_zeros_without() {
    let g = crate::generate::generate(crate::generate::MapKind::Vin, 16, 16, 5).unwrap();
    let mut visits = vec![0; g.len()];
    visits[g.index(Cell::new(3, 4))] = 2;
    let e = Encoder::new(&g, &visits, 32).unwrap();
    let (p, goal) = (Cell::new(3, 4), Cell::new(12, 11));
    let plain = e.encode(p, goal, Dir::E);
    assert_eq!(InputKind::GoseloRule.channels(), 7);
    for (rule, value) in [(CornerRule::Cut, 1.0), (CornerRule::NoCut, 0.0)] {
        let enc = e.encode_as(InputKind::GoseloRule, p, goal, Dir::E, rule);
        assert_eq!(enc.data.len(), 7 * 1024);
        assert_eq!(enc.data[..6 * 1024], plain.data[..]);
        assert!(enc.data[6 * 1024..].iter().all(|&v| v == value), "{rule:?}");
        // The other inputs do not show the rule.
        assert_eq!(
            e.encode_as(InputKind::Goselo, p, goal, Dir::E, rule).data,
            plain.data
        );
    }
}

#[test]
fn visit_units_are_bounded() {
    assert_eq!(visit_units(0), 0);
    assert_eq!(visit_units(1), 2);
    assert_eq!(visit_units(5), 5);
    assert_eq!(visit_units(u32::MAX), 8);
}

#[test]
fn bad_sizes_and_visit_counts_are_errors() {
    let g = Grid::new(4, 4).unwrap();
    assert_eq!(
        Encoder::new(&g, &[0; 16], 3).err(),
        Some(EncoderError::Size(3))
    );
    assert!(Encoder::new(&g, &[0; 16], MAX_SIZE + 1).is_err());
    let short = Encoder::new(&g, &[0; 15], 16).err().unwrap();
    assert_eq!(
        short,
        EncoderError::Visits {
            cells: 16,
            visits: 15
        }
    );
    assert_eq!(
        short.to_string(),
        "one visit count per cell: the map has 16 cells, 15 counts were given"
    );
    assert!(Encoder::new(&g, &[0; 16], 16).is_ok());
}
