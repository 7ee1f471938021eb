//! Tests of the summed-area tables: every layout against brute force and each other.
use super::*;
use rand::{Rng, SeedableRng};

fn brute_prefix(w: usize, v: &[[u32; 2]], x: usize, y: usize, lane: usize) -> u32 {
    let mut s = 0;
    for yy in 0..y {
        for xx in 0..x {
            s += v[yy * w + xx][lane];
        }
    }
    s
}

#[test]
fn prefix_sums_match_brute_force_through_updates() {
    let mut r = rand_chacha::ChaCha8Rng::seed_from_u64(5);
    for (w, h, t) in [(1, 1, 4), (7, 5, 4), (13, 9, 4), (16, 16, 8), (40, 33, 32)] {
        let mut vals: Vec<[u32; 2]> = (0..w * h)
            .map(|_| [r.random_range(0..2), r.random_range(0..9)])
            .collect();
        // All three layouts, changed alike.
        let mut tables = [
            BoxSum::with_tile(w, h, vals.clone(), t),
            BoxSum::flat(w, h, vals.clone()),
            BoxSum::with_bands(w, h, vals.clone(), t),
            BoxSum::with_bands(w, h, vals.clone(), 1),
        ];
        for round in 0..80 {
            if round > 0 {
                let (x, y) = (r.random_range(0..w), r.random_range(0..h));
                let lane = r.random_range(0..2);
                let v = r.random_range(0..9);
                vals[y * w + x][lane] = v;
                tables.iter_mut().for_each(|s| s.set(x, y, lane, v));
            }
            for _ in 0..20 {
                // The integral at a real point, which reads the table its own way: the
                // same to the bit in every layout.
                let (x, y) = (
                    r.random_range(-1.0..w as f64 + 1.0),
                    r.random_range(-1.0..h as f64 + 1.0),
                );
                let want = tables[1].integral(x, y);
                for s in &tables {
                    assert_eq!(
                        s.integral(x, y),
                        want,
                        "{w}x{h} {:?} at ({x},{y})",
                        s.layout
                    );
                }
                let (x, y) = (r.random_range(0..=w), r.random_range(0..=h));
                for (s, lane) in tables.iter().flat_map(|s| [(s, 0), (s, 1)]) {
                    assert_eq!(
                        s.prefix(x, y, lane),
                        brute_prefix(w, &vals, x, y, lane),
                        "{w}x{h} t{t} {:?} at ({x},{y}) lane {lane}",
                        s.layout
                    );
                }
            }
        }
        let fresh = BoxSum::with_tile(w, h, vals.clone(), t);
        for y in 0..=h {
            for x in 0..=w {
                for s in &tables {
                    assert_eq!(fresh.prefix_packed(x, y), s.prefix_packed(x, y));
                }
            }
        }
    }
}

#[test]
fn fractional_boxes_are_exact_area_integrals() {
    // One cell of value 4 (lane 1) and 1 (lane 0) at (2, 1).
    let mut vals = vec![[0u32; 2]; 5 * 4];
    vals[5 + 2] = [1, 4];
    for s in [
        BoxSum::with_tile(5, 4, vals.clone(), 4),
        BoxSum::with_bands(5, 4, vals.clone(), 2),
        BoxSum::flat(5, 4, vals),
    ] {
        // The box [2.5, 3.5] x [1.25, 1.75] covers half the cell's width, half its height.
        let got = s.box_integral(2.5, 1.25, 3.5, 1.75);
        assert!((got[1] - 4.0 * 0.25).abs() < 1e-12, "{got:?}");
        assert!((got[0] - 0.25).abs() < 1e-12, "{got:?}");
        // A box partly outside the map counts the outside as 0.
        let got = s.box_integral(-3.0, -3.0, 10.0, 10.0);
        assert!((got[1] - 4.0).abs() < 1e-12 && (got[0] - 1.0).abs() < 1e-12);
    }
}

#[test]
fn small_tables_are_flat_middling_ones_banded_and_large_ones_tiled() {
    let table = |w: usize, h: usize| BoxSum::new(w, h, vec![[0, 0]; w * h]).layout;
    assert!(matches!(table(180, 180), Layout::Flat));
    assert!(matches!(table(1, 16382), Layout::Flat));
    // (15 + 32) x 513 additions at most for a change, against 2^15 for the flat limit.
    assert!(matches!(table(512, 512), Layout::Banded { shift: 4 }));
    assert!(matches!(table(181, 181), Layout::Banded { .. }));
    assert_eq!(band_for(512, 512), Some(16));
    // (31 + 32) x 1025 > 2^15: tiled.
    assert!(matches!(table(1024, 1024), Layout::Tiled(t) if t.side() == TILE));
    assert!(matches!(table(2048, 128), Layout::Tiled(_)));
}

#[test]
fn lanes_stay_separate_when_values_fall() {
    let vals = vec![[1, 8]; 36];
    for mut s in [
        BoxSum::with_tile(6, 6, vals.clone(), 4),
        BoxSum::with_bands(6, 6, vals.clone(), 4),
        BoxSum::flat(6, 6, vals),
    ] {
        for y in 0..6 {
            for x in 0..6 {
                s.set(x, y, 1, 0);
            }
        }
        assert_eq!(s.prefix(6, 6, 0), 36);
        assert_eq!(s.prefix(6, 6, 1), 0);
    }
}
