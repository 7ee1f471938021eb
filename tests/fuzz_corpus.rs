//! The fuzz targets' committed corpus (`fuzz/corpus/<target>/`) and every crash the fuzzer
//! found (`fuzz/regressions/<target>/`), run through the same functions the fuzzer runs
//! (`fuzz/harness.rs`). The fuzzer itself runs in `scripts/fuzz.sh`, not here.
#![cfg(not(target_arch = "wasm32"))]

#[path = "../fuzz/harness.rs"]
mod harness;

use std::alloc::{GlobalAlloc, Layout, System};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

/// The most one allocation may ask for, as `scripts/fuzz.sh` runs the fuzzer
/// (`-malloc_limit_mb=1024`): natively a larger request may be granted and never touched, but
/// a wasm module cannot have 4 GiB, and the page's worker would die on it.
const MAX_ALLOCATION: usize = 1 << 30;

/// The system allocator, keeping the largest request it was given.
struct Measured;
static LARGEST: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Measured {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        LARGEST.fetch_max(layout.size(), Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        LARGEST.fetch_max(new_size, Ordering::Relaxed);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static ALLOCATOR: Measured = Measured;

/// The files of `dir/<target>`, sorted (none when the folder is missing).
fn inputs(dir: &str, target: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join(dir).join(target);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    files.retain(|p| p.is_file());
    files.sort();
    files
}

#[test]
fn every_corpus_input_and_every_crash_found_passes_its_target() {
    for (target, run) in harness::TARGETS {
        let corpus = inputs("fuzz/corpus", target);
        assert!(!corpus.is_empty(), "fuzz/corpus/{target} holds no inputs");
        for file in corpus.iter().chain(&inputs("fuzz/regressions", target)) {
            let data = std::fs::read(file).unwrap();
            LARGEST.store(0, Ordering::Relaxed);
            let outcome = std::panic::catch_unwind(|| run(&data));
            assert!(outcome.is_ok(), "{target} fails on {}", file.display());
            let largest = LARGEST.load(Ordering::Relaxed);
            assert!(
                largest <= MAX_ALLOCATION,
                "{target} asks for {largest} bytes at once on {}",
                file.display()
            );
        }
    }
}

/// Writes the seed corpus (`cargo test --release --test fuzz_corpus -- --ignored`): small
/// valid inputs of each target, from which the fuzzer mutates.
#[test]
#[ignore]
fn write_seed_corpus() {
    use goselo::model::{Cpu, GoseloNet};
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus");
    let write = |target: &str, name: &str, data: &[u8]| {
        let dir = root.join(target);
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join(name), data).unwrap();
    };
    let map = "type octile\nheight 4\nwidth 6\nmap\n......\n.@@@..\n..T.W.\n......\n";
    write("movingai_map", "small.map", map.as_bytes());
    write(
        "movingai_map",
        "crlf.map",
        map.replace('\n', "\r\n").as_bytes(),
    );
    let scen = "version 1\n0\tsmall.map\t6\t4\t0\t0\t5\t3\t5.82842712\n1\tsmall.map\t6\t4\t5\t0\t0\t3\t6.24264069\n";
    write("movingai_scen", "small.scen", scen.as_bytes());
    let mut rgba = vec![2, 0, 2, 0];
    rgba.extend([
        0, 0, 0, 255, 255, 255, 255, 255, 255, 255, 255, 255, 10, 10, 10, 255,
    ]);
    write("rgba_grid", "two.rgba", &rgba);
    let tiny = GoseloNet::<Cpu>::from_bytes(
        &harness::tiny_config(),
        &harness::tiny_config()
            .init::<Cpu>(&Default::default())
            .to_bytes(),
        &Default::default(),
    )
    .unwrap()
    .to_bytes();
    write("weights", "tiny.bin", &tiny);
    write("weights", "tiny-cut.bin", &tiny[..tiny.len() / 2]);
    let card = r#"{"network":{"in_channels":6,"input":32,"channels":[1,1,1],"hidden":1},"config":{"input":"goselo"}}"#;
    let mut with = card.as_bytes().to_vec();
    with.push(0);
    with.extend(&tiny);
    write("card", "tiny.card", &with);
    write(
        "card",
        "shipped-card.json",
        include_bytes!("../weights/goselo.json"),
    );
    write(
        "navigator",
        "walk.bin",
        &[
            20, 1, 7, 0, 3, 3, 3, 4, 5, 5, 1, 2, 6, 9, 9, 3, 11, 16, 3, 10, 0, 3,
        ],
    );
    write(
        "navigator",
        "edits.bin",
        &[
            30, 3, 2, 1, 5, 10, 10, 2, 1, 7, 4, 4, 2, 9, 1, 1, 8, 1, 11, 8, 0, 2,
        ],
    );
}
