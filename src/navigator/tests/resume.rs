//! Navigator tests: taking up an episode in a fresh navigator.
use super::*;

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
    for _ in 0..30 {
        a.step();
    }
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
            "path cell 1, (3, 1), is neither one move from the cell before it nor that cell",
        ),
        (
            &[c(4, 4), c(5, 5)],
            None,
            "the robot's cell (5, 5), the path's last, is an obstacle",
        ),
        (&[c(1, 1)], Some(&[0; 100]), "the terrain is known"),
        (
            &[c(1, 1), c(1, 1), c(1, 3)],
            None,
            "path cell 2, (1, 3), is neither one move from the cell before it nor that cell",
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
fn a_bump_is_a_step_on_the_path_and_comes_back_with_its_visit() {
    let make = super::unknown::facing_away_from_an_unseen_wall;
    let mut a = make();
    assert!(a.step().bumped);
    assert!(!a.step().bumped);
    assert_eq!(
        a.path()[..2],
        [Cell::new(5, 5), Cell::new(5, 5)],
        "the bump's step"
    );
    assert_eq!(a.path().len() as u64, a.steps() + 1);
    assert_eq!(a.visits()[a.grid().index(Cell::new(5, 5))], 2);
    let mut b = make();
    b.resume(a.path(), Some(&a.known().unwrap())).unwrap();
    assert_eq!(b.visits(), a.visits());
    assert_eq!(
        (b.steps(), b.path(), b.heading()),
        (a.steps(), a.path(), a.heading())
    );
    assert!((b.path_length() - a.path_length()).abs() < 1e-9);
    assert_eq!(b.grid(), a.grid());
    for _ in 0..12 {
        assert_eq!(b.step(), a.step());
    }
    assert_eq!(b.status(), Status::Arrived);
}
