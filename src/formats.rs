//! Map and scenario file formats: MovingAI `.map` and `.scen` text, RGBA image bytes, and
//! writing a grid back as a `.map`.
//!
//! Every loader returns a [`FormatError`] that names the line (1-based) and the reason; none
//! panics on any input.

use crate::grid::{Cell, Grid, GridError, MAX_SIDE};

/// A file could not be read: where and why. It shows as `line N: reason`, or as the reason
/// alone where the problem is the whole input (an image's size), which has no line.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{}{reason}", if *line == 0 { String::new() } else { format!("line {line}: ") })]
pub struct FormatError {
    /// 1-based line number (0 when the problem is the whole input, e.g. image size).
    pub line: usize,
    pub reason: String,
}

impl FormatError {
    fn new(line: usize, reason: impl Into<String>) -> Self {
        FormatError {
            line,
            reason: reason.into(),
        }
    }
}

/// The text without the byte order mark that some editors (Windows Notepad) put before the
/// first line; a browser's `File.text()` drops it, `std::fs::read_to_string` keeps it.
pub fn without_bom(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

fn grid_error(line: usize, e: GridError) -> FormatError {
    FormatError::new(line, e.to_string())
}

/// Whether a MovingAI terrain character is passable. `.`, `G` and `S` (swamp) are passable;
/// `@`, `O`, `T` (trees) and `W` (water, passable only from water) are treated as blocked.
pub fn movingai_passable(ch: char) -> Option<bool> {
    match ch {
        '.' | 'G' | 'S' => Some(true),
        '@' | 'O' | 'T' | 'W' => Some(false),
        _ => None,
    }
}

/// Parses a MovingAI `.map` file.
///
/// ```
/// let text = "type octile\nheight 2\nwidth 3\nmap\n..@\n.T.\n";
/// let g = goselo::formats::parse_movingai_map(text).unwrap();
/// assert_eq!((g.width(), g.height()), (3, 2));
/// assert!(g.is_blocked(goselo::Cell::new(2, 0)));
/// assert!(goselo::formats::parse_movingai_map("type octile\nheight x\n").is_err());
/// ```
pub fn parse_movingai_map(text: &str) -> Result<Grid, FormatError> {
    let mut lines = without_bom(text)
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim_end_matches('\r')));
    let mut height: Option<u32> = None;
    let mut width: Option<u32> = None;
    let mut saw_type = false;
    let mut last_line = 0;
    // Header: `type`, `height`, `width` in any order, then `map`.
    loop {
        let Some((n, line)) = lines.next() else {
            return Err(FormatError::new(
                last_line + 1,
                "the file ends before the 'map' line",
            ));
        };
        last_line = n;
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        let mut parts = line.split_whitespace();
        let key = parts.next().unwrap_or_default();
        let value = parts.next();
        match key {
            "type" => {
                saw_type = true;
                match value {
                    Some("octile") => {}
                    Some(v) => {
                        return Err(FormatError::new(
                            n,
                            format!("unsupported map type '{v}' (expected 'octile')"),
                        ))
                    }
                    None => return Err(FormatError::new(n, "'type' needs a value")),
                }
            }
            "height" | "width" => {
                let v =
                    value.ok_or_else(|| FormatError::new(n, format!("'{key}' needs a number")))?;
                let v: u32 = v.parse().map_err(|_| {
                    FormatError::new(n, format!("'{key}' must be a whole number, got '{v}'"))
                })?;
                if v == 0 || v > MAX_SIDE {
                    return Err(FormatError::new(
                        n,
                        format!("'{key}' must be between 1 and {MAX_SIDE}, got {v}"),
                    ));
                }
                if key == "height" {
                    height = Some(v);
                } else {
                    width = Some(v);
                }
            }
            "map" => break,
            other => {
                return Err(FormatError::new(
                    n,
                    format!("unexpected header line starting with '{other}'"),
                ))
            }
        }
    }
    if !saw_type {
        return Err(FormatError::new(last_line, "missing 'type octile' line"));
    }
    let height = height.ok_or_else(|| FormatError::new(last_line, "missing 'height' line"))?;
    let width = width.ok_or_else(|| FormatError::new(last_line, "missing 'width' line"))?;
    let mut blocked = Vec::with_capacity(width as usize * height as usize);
    for row in 0..height {
        let Some((n, line)) = lines.next() else {
            return Err(FormatError::new(
                last_line + 1,
                format!("expected {height} map rows, the file ends after {row}"),
            ));
        };
        last_line = n;
        let mut count = 0u32;
        for (col, ch) in line.chars().enumerate() {
            let passable = movingai_passable(ch).ok_or_else(|| {
                FormatError::new(
                    n,
                    format!("unknown terrain character {ch:?} at column {}", col + 1),
                )
            })?;
            count += 1;
            if count > width {
                break;
            }
            blocked.push(!passable);
        }
        if count != width {
            return Err(FormatError::new(
                n,
                format!("row {} has {count} cells, expected {width}", row + 1),
            ));
        }
    }
    for (n, line) in lines {
        if !line.trim().is_empty() {
            return Err(FormatError::new(
                n,
                format!("unexpected text after the {height} map rows"),
            ));
        }
    }
    Grid::from_cells(width, height, blocked).map_err(|e| grid_error(0, e))
}

/// Writes a grid as MovingAI `.map` text (`.` free, `@` blocked).
pub fn write_movingai_map(grid: &Grid) -> String {
    let mut s = format!(
        "type octile\nheight {}\nwidth {}\nmap\n",
        grid.height(),
        grid.width()
    );
    for y in 0..grid.height() {
        for x in 0..grid.width() {
            s.push(if grid.is_blocked(Cell::new(x, y)) {
                '@'
            } else {
                '.'
            });
        }
        s.push('\n');
    }
    s
}

/// One line of a `.scen` file.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Scenario {
    pub bucket: u32,
    /// The map path as written in the file (often with folders, e.g. `maps/dao/arena.map`).
    pub map: String,
    pub width: u32,
    pub height: u32,
    pub start: Cell,
    pub goal: Cell,
    /// Optimal length with sqrt(2) diagonals and no corner cutting.
    pub optimal: f64,
}

impl Scenario {
    /// The file name of the map, without folders.
    pub fn map_file_name(&self) -> &str {
        self.map.rsplit(['/', '\\']).next().unwrap_or(&self.map)
    }
}

/// Parses a MovingAI `.scen` file (`version 1` or `version 1.0` first).
///
/// ```
/// let text = "version 1\n0\tmaps/dao/arena.map\t49\t49\t1\t11\t1\t12\t1\n";
/// let s = goselo::formats::parse_movingai_scen(text).unwrap();
/// assert_eq!(s[0].map_file_name(), "arena.map");
/// let err = goselo::formats::parse_movingai_scen("version 1\n0\tm\t4\t4\t1\n").unwrap_err();
/// assert_eq!(err.line, 2);
/// ```
pub fn parse_movingai_scen(text: &str) -> Result<Vec<Scenario>, FormatError> {
    let mut out = Vec::new();
    let mut lines = without_bom(text)
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim_end_matches('\r')));
    match lines.next() {
        Some((_, l)) if matches!(l.split_whitespace().collect::<Vec<_>>()[..], ["version", _]) => {}
        Some((n, _)) => {
            return Err(FormatError::new(
                n,
                "expected 'version 1' on the first line",
            ))
        }
        None => return Err(FormatError::new(1, "empty scenario file")),
    }
    for (n, line) in lines {
        if line.trim().is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split('\t').collect();
        if f.len() != 9 {
            return Err(FormatError::new(
                n,
                format!("expected 9 tab-separated fields, got {}", f.len()),
            ));
        }
        let num = |i: usize, name: &str| -> Result<u32, FormatError> {
            f[i].trim().parse::<u32>().map_err(|_| {
                FormatError::new(n, format!("{name} must be a whole number, got '{}'", f[i]))
            })
        };
        let bucket = num(0, "bucket")?;
        let width = num(2, "map width")?;
        let height = num(3, "map height")?;
        let start = Cell::new(num(4, "start x")?, num(5, "start y")?);
        let goal = Cell::new(num(6, "goal x")?, num(7, "goal y")?);
        let optimal: f64 = f[8].trim().parse().map_err(|_| {
            FormatError::new(
                n,
                format!("optimal length must be a number, got '{}'", f[8]),
            )
        })?;
        if !optimal.is_finite() || optimal < 0.0 {
            return Err(FormatError::new(
                n,
                format!("optimal length must be finite and >= 0, got {optimal}"),
            ));
        }
        for (what, c) in [("start", start), ("goal", goal)] {
            if c.x >= width || c.y >= height {
                return Err(FormatError::new(
                    n,
                    format!(
                        "{what} ({}, {}) lies outside the {width}x{height} map",
                        c.x, c.y
                    ),
                ));
            }
        }
        out.push(Scenario {
            bucket,
            map: f[1].to_string(),
            width,
            height,
            start,
            goal,
            optimal,
        });
    }
    Ok(out)
}

/// Pixels darker than this (0-255 luminance) are obstacles.
pub const DARK_THRESHOLD: f32 = 128.0;

/// A grid from RGBA bytes (row-major, 4 bytes a pixel, as a canvas hands them): a pixel is an
/// obstacle when it is opaque (alpha >= 128) and dark (luminance below [`DARK_THRESHOLD`]).
///
/// ```
/// let px = [0, 0, 0, 255, 255, 255, 255, 255];
/// let g = goselo::formats::grid_from_rgba(2, 1, &px).unwrap();
/// assert!(g.is_blocked(goselo::Cell::new(0, 0)) && g.is_free(goselo::Cell::new(1, 0)));
/// ```
pub fn grid_from_rgba(width: u32, height: u32, rgba: &[u8]) -> Result<Grid, FormatError> {
    Grid::check_size(width, height).map_err(|e| grid_error(0, e))?;
    let expected = width as usize * height as usize * 4;
    if rgba.len() != expected {
        return Err(FormatError::new(
            0,
            format!(
                "a {width}x{height} RGBA image has {expected} bytes, got {}",
                rgba.len()
            ),
        ));
    }
    let blocked = rgba
        .chunks_exact(4)
        .map(|p| {
            let lum = 0.299 * p[0] as f32 + 0.587 * p[1] as f32 + 0.114 * p[2] as f32;
            p[3] >= 128 && lum < DARK_THRESHOLD
        })
        .collect();
    Grid::from_cells(width, height, blocked).map_err(|e| grid_error(0, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn map_round_trips() {
        let text = "type octile\nheight 2\nwidth 3\nmap\n.@.\nTS.\n";
        let g = parse_movingai_map(text).unwrap();
        let again = parse_movingai_map(&write_movingai_map(&g)).unwrap();
        assert_eq!(g, again);
        assert!(g.is_blocked(Cell::new(0, 1)));
        assert!(g.is_free(Cell::new(1, 1)));
    }

    #[test]
    fn bad_maps_name_the_line() {
        let cases = [
            (
                "type octile\nheight 2\nwidth 3\nmap\n...\n..\n",
                6,
                "row 2 has 2",
            ),
            (
                "type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n",
                6,
                "unknown terrain",
            ),
            (
                "type octile\nheight 2\nwidth 3\nmap\n...\n",
                6,
                "ends after 1",
            ),
            ("type octile\nheight two\n", 2, "whole number"),
            ("type hex\n", 1, "unsupported"),
            ("type octile\nheight 0\n", 2, "between 1"),
            ("type octile\nheight 9999999\n", 2, "between 1"),
            ("", 1, "ends before"),
            (
                "type octile\nheight 1\nwidth 1\nmap\n.\nextra\n",
                6,
                "unexpected text",
            ),
            ("hello\n", 1, "unexpected header"),
        ];
        for (text, line, reason) in cases {
            let e = parse_movingai_map(text).unwrap_err();
            assert_eq!(e.line, line, "{text:?}: {e}");
            assert!(e.reason.contains(reason), "{text:?}: {e}");
        }
    }

    #[test]
    fn bad_scen_lines_are_rejected() {
        assert_eq!(parse_movingai_scen("").unwrap_err().line, 1);
        assert_eq!(parse_movingai_scen("hello\n").unwrap_err().line, 1);
        let e = parse_movingai_scen("version 1\n0\tm\t4\t4\t9\t0\t1\t1\t1.5\n").unwrap_err();
        assert!(e.reason.contains("outside"), "{e}");
        let e = parse_movingai_scen("version 1.0\n\n0\tm\t4\t4\t0\t0\t1\t1\tNaN\n").unwrap_err();
        assert_eq!(e.line, 3);
    }

    #[test]
    fn a_byte_order_mark_before_the_first_line_is_skipped() {
        // As Notepad saves UTF-8; it was "unexpected header line starting with '\u{feff}type'".
        let map = "\u{feff}type octile\nheight 1\nwidth 2\nmap\n.@\n";
        assert_eq!(parse_movingai_map(map).unwrap().width(), 2);
        let scen = "\u{feff}version 1\n0\tm.map\t2\t1\t0\t0\t0\t0\t0\n";
        assert_eq!(parse_movingai_scen(scen).unwrap().len(), 1);
        // Only at the start: one inside a row is still an unknown character.
        assert!(parse_movingai_map("type octile\nheight 1\nwidth 2\nmap\n.\u{feff}\n").is_err());
    }

    #[test]
    fn rgba_size_is_checked() {
        // A whole-input problem has no line to name: the reason alone (it read "line 0: …").
        let short = grid_from_rgba(2, 2, &[0; 15]).unwrap_err();
        assert_eq!(short.to_string(), "a 2x2 RGBA image has 16 bytes, got 15");
        let wide = grid_from_rgba(3000, 2, &[]).unwrap_err().to_string();
        assert_eq!(wide, "a map may be at most 2048x2048 cells, got 3000x2");
        let bad_row = parse_movingai_map("type octile\nheight 1\nwidth 2\nmap\n.\n").unwrap_err();
        assert!(bad_row.to_string().starts_with("line 5: "), "{bad_row}");
        assert!(grid_from_rgba(0, 2, &[]).is_err());
        // Transparent dark pixels are free.
        let g = grid_from_rgba(1, 1, &[0, 0, 0, 0]).unwrap();
        assert!(g.is_free(Cell::new(0, 0)));
    }
}
