//! Line charts as SVG text, for the figures `goselo results` writes into docs/: one line per
//! policy over a few labelled points on the x axis, a missing point leaving a gap.

use std::fmt::Write;

/// The y axis of a chart.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum YAxis {
    /// A rate in `[0, 1]`, labelled in percent.
    Percent,
    /// Milliseconds on a logarithmic scale, from `min` to `max`.
    LogMs { min: f64, max: f64 },
}

/// One line: its name (in the legend) and a value per x label (`None`: no point there).
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    pub name: String,
    pub values: Vec<Option<f64>>,
}

/// Line colours, in series order (then again).
const COLOURS: [&str; 8] = [
    "#1d4ed8", "#ea580c", "#16a34a", "#9333ea", "#dc2626", "#0891b2", "#a16207", "#4b5563",
];

/// Escapes text for SVG.
fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// A line chart of `series` over `x_labels`, `x_title` under the axis, `y_title` beside it, the
/// legend at the right.
///
/// ```
/// use goselo_lab::plots::{line_chart, Series, YAxis};
/// let s = [Series { name: "GOSELO".into(), values: vec![Some(1.0), None, Some(0.5)] }];
/// let svg = line_chart(&["a".into(), "b".into(), "c".into()], "band", "success", YAxis::Percent, &s);
/// assert!(svg.starts_with("<svg") && svg.contains(">GOSELO</text>"));
/// assert_eq!(svg.matches("<circle").count(), 2);
/// ```
pub fn line_chart(
    x_labels: &[String],
    x_title: &str,
    y_title: &str,
    y_axis: YAxis,
    series: &[Series],
) -> String {
    let (w, h, left, legend, top, bottom) = (720.0, 340.0, 64.0, 230.0, 20.0, 56.0);
    let right = w - legend;
    let n = x_labels.len().max(2) as f64;
    let x = |i: usize| left + 16.0 + (right - left - 32.0) * i as f64 / (n - 1.0);
    let frac = |v: f64| match y_axis {
        YAxis::Percent => v.clamp(0.0, 1.0),
        YAxis::LogMs { min, max } => {
            ((v.max(min).ln() - min.ln()) / (max.ln() - min.ln())).clamp(0.0, 1.0)
        }
    };
    let y = |v: f64| top + (h - top - bottom) * (1.0 - frac(v));
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" font-family=\"sans-serif\" font-size=\"12\">\n\
         <rect width=\"{w}\" height=\"{h}\" fill=\"white\"/>\n"
    );
    let ticks: Vec<(f64, String)> = match y_axis {
        YAxis::Percent => (0..=4)
            .map(|k| (k as f64 / 4.0, format!("{}%", k * 25)))
            .collect(),
        YAxis::LogMs { min, max } => {
            let (from, to) = (min.log10().ceil() as i32, max.log10().floor() as i32);
            (from..=to)
                .map(|e| {
                    let v = 10f64.powi(e);
                    (v, format!("{v:.*}", (-e).max(0) as usize))
                })
                .collect()
        }
    };
    for (v, label) in ticks {
        let gy = y(v);
        let _ = writeln!(
            s,
            "<line x1=\"{left}\" x2=\"{right}\" y1=\"{gy:.1}\" y2=\"{gy:.1}\" stroke=\"#ddd\"/>\
             <text x=\"{}\" y=\"{:.1}\" text-anchor=\"end\">{label}</text>",
            left - 6.0,
            gy + 4.0
        );
    }
    for (i, label) in x_labels.iter().enumerate() {
        let _ = writeln!(
            s,
            "<text x=\"{:.1}\" y=\"{}\" text-anchor=\"middle\">{}</text>",
            x(i),
            h - bottom + 18.0,
            escape(label)
        );
    }
    let _ = writeln!(
        s,
        "<text x=\"{:.1}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n\
         <text x=\"14\" y=\"{:.1}\" text-anchor=\"middle\" transform=\"rotate(-90 14 {:.1})\">{}</text>",
        (left + right) / 2.0,
        h - 14.0,
        escape(x_title),
        (top + h - bottom) / 2.0,
        (top + h - bottom) / 2.0,
        escape(y_title)
    );
    for (k, line) in series.iter().enumerate() {
        let c = COLOURS[k % COLOURS.len()];
        // Consecutive points joined; a missing value breaks the line.
        let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
        for (i, v) in line.values.iter().enumerate().take(x_labels.len()) {
            match v {
                Some(v) if v.is_finite() => runs.last_mut().unwrap().push((x(i), y(*v))),
                _ => runs.push(Vec::new()),
            }
        }
        for run in runs.iter().filter(|r| r.len() > 1) {
            let pts: Vec<String> = run.iter().map(|(a, b)| format!("{a:.1},{b:.1}")).collect();
            let _ = writeln!(
                s,
                "<polyline fill=\"none\" stroke=\"{c}\" stroke-width=\"2\" points=\"{}\"/>",
                pts.join(" ")
            );
        }
        for (a, b) in runs.iter().flatten() {
            let _ = writeln!(
                s,
                "<circle cx=\"{a:.1}\" cy=\"{b:.1}\" r=\"3\" fill=\"{c}\"/>"
            );
        }
        let ly = top + 8.0 + 18.0 * k as f64;
        let _ = writeln!(
            s,
            "<line x1=\"{}\" x2=\"{}\" y1=\"{ly:.1}\" y2=\"{ly:.1}\" stroke=\"{c}\" stroke-width=\"2\"/>\
             <text x=\"{}\" y=\"{:.1}\">{}</text>",
            right + 12.0,
            right + 30.0,
            right + 36.0,
            ly + 4.0,
            escape(&line.name)
        );
    }
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_sit_where_their_values_say_and_gaps_break_lines() {
        let labels: Vec<String> = ["1", "2", "3", "4"].map(String::from).to_vec();
        let s = [
            Series {
                name: "a <b>".into(),
                values: vec![Some(1.0), Some(0.0), None, Some(0.5)],
            },
            Series {
                name: "c".into(),
                values: vec![Some(0.25); 4],
            },
        ];
        let svg = line_chart(&labels, "x", "y", YAxis::Percent, &s);
        // 100 % at the top (y 20), 0 % at the bottom (y 284).
        assert!(svg.contains("<circle cx=\"80.0\" cy=\"20.0\""), "{svg}");
        assert!(svg.contains("cy=\"284.0\""));
        // "a" has a run of two points and a lone one: one line; "c" one line of four.
        assert_eq!(svg.matches("<polyline").count(), 2);
        assert_eq!(svg.matches("<circle").count(), 3 + 4);
        assert!(svg.contains(">a &lt;b&gt;</text>"));
        let log = line_chart(
            &labels,
            "x",
            "ms",
            YAxis::LogMs {
                min: 0.01,
                max: 100.0,
            },
            &s[1..],
        );
        for tick in [">0.01<", ">0.1<", ">1<", ">10<", ">100<"] {
            assert!(log.contains(tick), "{tick}: {log}");
        }
    }
}
