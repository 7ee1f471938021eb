//! Properties of the GOSELO encoder.
#![cfg(not(target_arch = "wasm32"))]

mod common;

use goselo::encoder::{Encoder, Frame, InputKind, CHANNELS};
use goselo::generate::{generate, MapKind};
use goselo::grid::rotate_cell_cw;
use goselo::{Cell, CornerRule, Dir, Grid};

fn encoder(grid: &Grid, visits: &[u32], size: usize) -> Encoder {
    Encoder::new(grid, visits, size).unwrap()
}

#[test]
fn the_goal_lands_straight_above_the_centre() {
    let grid = Grid::new(60, 50).unwrap();
    let pairs = [
        ((5, 5), (50, 40)),
        ((30, 25), (31, 10)),
        ((50, 3), (2, 47)),
        ((10, 40), (40, 40)),
        ((20, 20), (21, 21)),
    ];
    for size in [16, 32, 64] {
        for ((ax, ay), (gx, gy)) in pairs {
            let (a, g) = (Cell::new(ax, ay), Cell::new(gx, gy));
            let f = Frame::new(a, g, Dir::E);
            for crop in 0..3 {
                let pg = f.to_pixel(crop, size, g.centre());
                let pa = f.to_pixel(crop, size, a.centre());
                let half = size as f64 / 2.0;
                assert!((pg.x - half).abs() < 1e-9, "goal column {pg:?}");
                assert!((pa.x - half).abs() < 1e-9, "agent column {pa:?}");
                assert!(pg.y < half && pa.y > half, "goal above, agent below");
                assert!((pg.y + pa.y - 2.0 * half).abs() < 1e-9, "M is the centre");
            }
            // And in the numbers: a visit mark on the goal cell only shows up centred and above
            // the middle of the first visit channel.
            let mut visits = vec![0; grid.len()];
            visits[grid.index(g)] = 6;
            let e = encoder(&grid, &visits, size).encode(a, g, Dir::E);
            let (mut mass, mut mx, mut my) = (0.0f64, 0.0f64, 0.0f64);
            for i in 0..size {
                for j in 0..size {
                    let v = e.at(3, i, j) as f64;
                    mass += v;
                    mx += v * (j as f64 + 0.5);
                    my += v * (i as f64 + 0.5);
                }
            }
            assert!(mass > 0.0);
            assert!(
                (mx / mass - size as f64 / 2.0).abs() < 0.35,
                "centroid x {}",
                mx / mass
            );
            assert!(my / mass < size as f64 / 2.0);
        }
    }
}

#[test]
fn turning_the_world_by_90_degrees_gives_the_same_encoding() {
    // The small maps use the exact table only; the 301x203 one also the coarse levels.
    for (kind, seed, w, h) in [
        (MapKind::Rooms, 3, 37, 23),
        (MapKind::Noise, 4, 37, 23),
        (MapKind::Vin, 5, 37, 23),
        (MapKind::Rooms, 6, 301, 203),
    ] {
        let grid = generate(kind, w, h, seed).unwrap();
        let free: Vec<Cell> = grid.free_cells().collect();
        let mut visits = vec![0u32; grid.len()];
        for (k, c) in free.iter().enumerate().step_by(7) {
            visits[grid.index(*c)] = (k % 9) as u32;
        }
        let rot = grid.rotated_cw();
        let mut rvisits = vec![0u32; rot.len()];
        for (i, &v) in visits.iter().enumerate() {
            rvisits[rot.index(rotate_cell_cw(grid.cell(i), grid.height()))] = v;
        }
        let e = encoder(&grid, &visits, 32);
        let er = encoder(&rot, &rvisits, 32);
        for t in 0..10 {
            let a = free[t * free.len() / 10];
            let g = free[free.len() - 1 - t * free.len() / 13];
            let x = e.encode(a, g, Dir::S);
            let y = er.encode(
                rotate_cell_cw(a, grid.height()),
                rotate_cell_cw(g, grid.height()),
                Dir::S.rotate(2),
            );
            let d = common::max_diff(&x.data, &y.data);
            assert!(d < 1e-5, "{kind:?} {a:?}->{g:?}: differs by {d}");
            // The world moves turn with the world.
            for k in 0..8 {
                assert_eq!(y.frame.world_dir(k), x.frame.world_dir(k).rotate(2));
            }
        }
    }
}

#[test]
fn area_averaging_keeps_the_obstacle_mass() {
    // A crop that lies inside the map: the sum of a channel times the pixel area equals the
    // number of obstacle cells it covers, which a nearest-pixel sampler would not keep.
    let mut grid = Grid::new(200, 200).unwrap();
    for x in 90..110 {
        grid.set_blocked(Cell::new(x, 100), true);
    }
    let e = encoder(&grid, &vec![0; grid.len()], 32);
    let enc = e.encode(Cell::new(100, 110), Cell::new(100, 90), Dir::E);
    // Crop 2 has side 8L = 160 cells: it covers the whole 20-cell wall.
    let s = enc.frame.sides[2] / 32.0;
    let mass: f64 = (0..32 * 32)
        .map(|k| enc.data[2 * 1024 + k] as f64)
        .sum::<f64>()
        * s
        * s;
    assert!((mass - 20.0).abs() < 1e-3, "mass {mass}");
    // Values are fractions, not only 0 and 1.
    assert!(enc.data[2048..3072].iter().any(|&v| v > 0.0 && v < 1.0));
}

#[test]
fn edits_keep_the_tables_exact() {
    // An encoder updated cell by cell equals one built from scratch.
    let mut grid = generate(MapKind::Maze, 70, 45, 9).unwrap();
    let mut visits = vec![0u32; grid.len()];
    let mut e = encoder(&grid, &visits, 24);
    for k in 0..300u32 {
        let c = Cell::new((k * 37) % 70, (k * 11) % 45);
        if k % 3 == 0 {
            let b = !grid.is_blocked(c);
            grid.set_blocked(c, b);
            e.set_blocked(c, b);
        } else {
            let i = grid.index(c);
            visits[i] += k % 4;
            e.set_visits(c, visits[i]);
        }
    }
    let fresh = encoder(&grid, &visits, 24);
    let (a, g) = (Cell::new(3, 40), Cell::new(60, 5));
    let d = common::max_diff(
        &e.encode(a, g, Dir::E).data,
        &fresh.encode(a, g, Dir::E).data,
    );
    assert_eq!(d, 0.0);
}

#[test]
fn outside_the_map_reads_as_obstacle() {
    let grid = Grid::new(5, 5).unwrap();
    let mut visits = vec![0; 25];
    visits[12] = 3;
    let e = encoder(&grid, &visits, 16);
    // Agent and goal at the corners: the 8L crop reaches far outside the free map.
    let enc = e.encode(Cell::new(0, 0), Cell::new(4, 4), Dir::E);
    assert_eq!(enc.data.len(), CHANNELS * 256);
    let ch0 = &enc.data[..256];
    assert!(ch0.contains(&0.0), "the map itself is free");
    assert!(
        enc.data[2 * 256..3 * 256].contains(&1.0),
        "the outside is blocked"
    );
    assert!(enc.data.iter().all(|&v| (0.0..=4.0).contains(&v)));
    // Visits outside stay 0; the one visited cell shows up.
    assert!(enc.data[5 * 256..].iter().any(|&v| v > 0.0));
}

#[test]
fn golden_encoding_is_stable() {
    let (grid, visits, agent, goal) = common::golden_state();
    let enc = encoder(&grid, &visits, common::GOLDEN_SIZE).encode(agent, goal, Dir::E);
    if std::env::var_os("GOSELO_BLESS").is_some() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden/encoding.json");
        std::fs::write(path, serde_json::to_string(&enc.data).unwrap()).unwrap();
    }
    let d = common::max_diff(&enc.data, &common::golden_numbers());
    assert!(
        d <= 1e-6,
        "native encoding differs from the golden file by {d}"
    );
}

#[test]
fn golden_local_view_is_stable() {
    let (grid, visits, agent, goal) = common::golden_state();
    let enc = encoder(&grid, &visits, common::GOLDEN_SIZE).encode_as(
        InputKind::GoseloLocal,
        agent,
        goal,
        Dir::E,
        goselo::grid::CornerRule::Cut,
    );
    let plane = common::GOLDEN_SIZE * common::GOLDEN_SIZE;
    assert_eq!(enc.data.len(), 8 * plane);
    assert!(common::max_diff(&enc.data[..6 * plane], &common::golden_numbers()) <= 1e-6);
    let local = &enc.data[6 * plane..];
    if std::env::var_os("GOSELO_BLESS").is_some() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden/local-view.json");
        std::fs::write(path, serde_json::to_string(local).unwrap()).unwrap();
    }
    assert!(local[..plane].iter().any(|&v| v > 0.0) && local[plane..].iter().any(|&v| v > 0.0));
    let d = common::max_diff(local, &common::golden_local_view());
    assert!(
        d <= 1e-6,
        "native local view differs from the golden file by {d}"
    );
}

#[test]
fn generated_maps_match_their_fingerprints() {
    // Every generator, so that a new one is fingerprinted too.
    let got: Vec<(&str, u64)> = MapKind::ALL
        .iter()
        .map(|&kind| {
            let g = goselo::generate::generate(kind, 40, 30, 7).unwrap();
            (
                kind.name(),
                common::map_fingerprint(g.cells().iter().copied()),
            )
        })
        .collect();
    assert_eq!(got, common::GENERATED_40X30_SEED7, "{got:#x?}");
}

#[test]
fn random_goals_match_the_recorded_draws() {
    let g = generate(MapKind::Rooms, 40, 30, 7).unwrap();
    let (start, goal) = goselo::scenarios::far_pair(&g, CornerRule::NoCut).unwrap();
    let mut nav = goselo::Navigator::new(
        g,
        start,
        goal,
        CornerRule::NoCut,
        Box::new(goselo::GreedyPolicy),
        16,
    )
    .unwrap();
    let got: Vec<(u32, u32)> = (0..6)
        .map(|seed| {
            let c = nav.random_goal(seed).unwrap();
            (c.x, c.y)
        })
        .collect();
    assert_eq!(got, common::ROOMS_40X30_SEED7_RANDOM_GOALS);
}
