//! The horizon curve (`goselo horizon`, written to docs/horizon.md and docs/horizon.svg):
//! success on the MovingAI sample maps against the waypoint spacing, route + GOSELO beside
//! route + greedy, and without a route (the paper's pure mode) last. Where greedy keeps up,
//! the route does the driving; where GOSELO stays up and greedy falls, the network does; where
//! GOSELO falls too, the spacing asks more than a reactive network sees.

use crate::evalcli::{movingai, policy_maker, Settings};
use crate::summary::Summary;
use goselo::grid::CornerRule;
use goselo::policy::PolicyKind;
use std::fmt::Write;
use std::path::Path;

/// The spacings measured, in cells; the pure mode comes after them.
pub const SPACINGS: [u32; 5] = [2, 4, 8, 16, 32];

/// The policies compared: the network, and the greedy step that only heads for the waypoint.
pub const POLICIES: [PolicyKind; 2] = [PolicyKind::Cnn, PolicyKind::Greedy];

/// One point of the curve.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Point {
    pub policy: PolicyKind,
    /// `None`: the paper's pure mode (no route).
    pub spacing: Option<u32>,
    pub summary: Summary,
}

/// Every policy of [`POLICIES`] at every spacing of `spacings` and without a route, on the
/// maps of `maps` (`per_map` scenarios each, no corner cutting, budget 2×).
pub fn run(
    maps: &Path,
    per_map: usize,
    spacings: &[u32],
    jobs: usize,
) -> Result<Vec<Point>, crate::evalcli::EvalError> {
    let mut out = Vec::new();
    for policy in POLICIES {
        let make = policy_maker(policy, None, None)?;
        for spacing in spacings.iter().copied().map(Some).chain([None]) {
            let settings = Settings {
                route: spacing,
                jobs,
                ..Settings::new(CornerRule::NoCut)
            };
            let summary = movingai(maps, None, per_map, &settings, &*make)?;
            eprintln!(
                "{} at {}: {:.1} %",
                policy.name(),
                spacing.map_or("no route".into(), |s| format!("{s} cells")),
                100.0 * summary.success_rate
            );
            out.push(Point {
                policy,
                spacing,
                summary,
            });
        }
    }
    Ok(out)
}

/// The curve's label of a spacing.
fn label(spacing: Option<u32>) -> String {
    spacing.map_or("none (pure mode)".into(), |s| s.to_string())
}

/// The table as Markdown, the plot beside it (`svg`, the plot's file name).
pub fn markdown(points: &[Point], per_map: usize, command: &str, svg: &str) -> String {
    let mut out = String::from("# The horizon curve\n\n");
    let _ = write!(
        out,
        "Written by `{command}`. Success on the MovingAI sample maps ({per_map} scenarios per map \
         spread across the buckets, no corner cutting, budget 2× the optimal number of moves) \
         against the waypoint spacing of the route, in cells along it; *none* is the paper's \
         pure mode, the policy driving for the goal itself. Each cell: success rate · mean \
         path-length ratio over the successful episodes <sub>(episodes)</sub>.\n\n\
         ![success against spacing]({svg})\n\n| spacing |"
    );
    for p in POLICIES {
        let _ = write!(out, " route + {} |", display(p));
    }
    out.push_str("\n|---|");
    out.push_str(&"---|".repeat(POLICIES.len()));
    out.push('\n');
    let spacings: Vec<Option<u32>> = points
        .iter()
        .filter(|p| p.policy == POLICIES[0])
        .map(|p| p.spacing)
        .collect();
    for s in spacings {
        let _ = write!(out, "| {} |", label(s));
        for policy in POLICIES {
            match points.iter().find(|p| p.policy == policy && p.spacing == s) {
                Some(p) => {
                    let _ = write!(
                        out,
                        " {:.1} % · {:.3} <sub>({})</sub> |",
                        100.0 * p.summary.success_rate,
                        p.summary.mean_path_ratio,
                        p.summary.episodes
                    );
                }
                None => out.push_str(" – |"),
            }
        }
        out.push('\n');
    }
    out
}

fn display(p: PolicyKind) -> &'static str {
    match p {
        PolicyKind::Cnn => "GOSELO",
        PolicyKind::Greedy => "greedy",
        other => other.name(),
    }
}

/// The curve as an SVG line plot ([`crate::plots::line_chart`]): success against the
/// spacing, one line per policy of [`POLICIES`], the pure mode a point of its own at the right.
pub fn svg(points: &[Point]) -> String {
    use crate::plots::{line_chart, Series, YAxis};
    let spacings: Vec<Option<u32>> = points
        .iter()
        .filter(|p| p.policy == POLICIES[0])
        .map(|p| p.spacing)
        .collect();
    let labels: Vec<String> = spacings
        .iter()
        .map(|s| s.map_or("none".into(), |v| v.to_string()))
        .collect();
    let series: Vec<Series> = POLICIES
        .iter()
        .map(|&policy| Series {
            name: format!("route + {}", display(policy)),
            values: spacings
                .iter()
                .map(|&sp| {
                    points
                        .iter()
                        .find(|p| p.policy == policy && p.spacing == sp)
                        .map(|p| p.summary.success_rate)
                })
                .collect(),
        })
        .collect();
    line_chart(
        &labels,
        "waypoint spacing, cells (none: the paper's pure mode)",
        "success",
        YAxis::Percent,
        &series,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(policy: PolicyKind, spacing: Option<u32>, rate: f64) -> Point {
        Point {
            policy,
            spacing,
            summary: Summary {
                episodes: 10,
                success_rate: rate,
                mean_path_ratio: 1.0,
                median_ms_per_decision: 0.1,
            },
        }
    }

    #[test]
    fn the_table_and_plot_hold_every_point() {
        let points = vec![
            point(PolicyKind::Cnn, Some(4), 1.0),
            point(PolicyKind::Cnn, None, 0.5),
            point(PolicyKind::Greedy, Some(4), 0.9),
            point(PolicyKind::Greedy, None, 0.1),
        ];
        let md = markdown(&points, 10, "goselo horizon", "horizon.svg");
        assert!(
            md.contains("| 4 | 100.0 % · 1.000 <sub>(10)</sub> | 90.0 % · 1.000 <sub>(10)</sub> |"),
            "{md}"
        );
        assert!(md.contains("| none (pure mode) | 50.0 % · 1.000 <sub>(10)</sub> | 10.0 % · 1.000 <sub>(10)</sub> |"), "{md}");
        let plot = svg(&points);
        assert_eq!(plot.matches("<circle").count(), 4);
        assert_eq!(plot.matches("<polyline").count(), 2);
        assert!(plot.starts_with("<svg") && plot.trim_end().ends_with("</svg>"));
        assert!(plot.contains(">route + GOSELO</text>") && plot.contains(">none</text>"));
    }
}
