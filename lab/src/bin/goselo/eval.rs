//! `goselo eval`: a policy on MovingAI scenarios or generated worlds, its figures as a table
//! or JSON, optionally split into bands of optimal length, detour or squeezes.

use super::args::EvalArgs;
use super::cli::{fail, threads};

pub fn run(args: EvalArgs) {
    let EvalArgs {
        policy,
        maps,
        scen,
        per_map,
        size,
        count,
        seed,
        corner,
        budget,
        unknown,
        route,
        spacing,
        weights,
        input,
        no_mirror,
        no_escape,
        by_length,
        by_detour,
        by_squeezes,
        jobs,
        json,
    } = args;
    let options = goselo_lab::evalcli::CnnOptions {
        mirror: !no_mirror,
        escape: !no_escape,
    };
    // The card beside CNN weights: their shape and the input they were trained on
    // (VIN's card is of another network, its shape fixed).
    let cnn = matches!(
        policy,
        goselo::PolicyKind::Cnn | goselo::PolicyKind::NoVisits | goselo::PolicyKind::Reactive
    );
    let card = weights
        .as_ref()
        .filter(|_| cnn)
        .and_then(|p| goselo::card::trained_on(&p.with_extension("json")))
        .transpose()
        .unwrap_or_else(|e| fail(e));
    let input = match (&weights, &card) {
        (Some(p), Some((_, trained))) => {
            goselo_lab::evalcli::cnn_input(policy, input, Some(*trained), &p.display().to_string())
                .unwrap_or_else(|e| fail(e))
        }
        _ => input,
    };
    let network = card.map(|(net, _)| net);
    let weights = weights.map(|p| {
        std::fs::read(&p).unwrap_or_else(|e| fail(format!("cannot read {}: {e}", p.display())))
    });
    let make =
        goselo_lab::evalcli::policy_maker_with(policy, weights.as_deref(), input, options, network)
            .unwrap_or_else(|e| fail(e));
    let settings = goselo_lab::evalcli::Settings {
        rule: corner,
        budget,
        unknown,
        route: route.then_some(spacing),
        jobs: threads(jobs),
    };
    let outcomes = if let Some(n) = size {
        goselo_lab::evalcli::generated_outcomes(n, count, seed, &settings, &*make)
            .unwrap_or_else(|e| fail(e))
    } else {
        let maps = maps.unwrap_or_else(|| fail("give --maps (a .map file or folder) or --size"));
        goselo_lab::evalcli::movingai_outcomes(&maps, scen.as_deref(), per_map, &settings, &*make)
            .unwrap_or_else(|e| fail(e))
    };
    let summary = goselo_lab::summary::summarise(&outcomes);
    // (JSON key, table column, bands)
    let mut groups = Vec::new();
    if by_length {
        groups.push((
            "by_length",
            "optimal",
            goselo_lab::summary::by_length(&outcomes),
        ));
    }
    if by_detour {
        groups.push((
            "by_detour",
            "detour",
            goselo_lab::summary::by_detour(&outcomes),
        ));
    }
    if by_squeezes {
        let bands = goselo_lab::summary::by_squeezes(&outcomes);
        groups.push(("by_squeezes", "squeezes", bands));
    }
    if json {
        let mut v = serde_json::to_value(&summary).expect("serialisable");
        for (key, _, bands) in &groups {
            v[*key] = serde_json::to_value(bands).expect("serialisable");
        }
        println!("{v}");
    } else {
        let row = |first: &str, s: &goselo_lab::summary::Summary| {
            println!(
                "{first}{:>9} {:>12.1}% {:>16.3} {:>22.3}",
                s.episodes,
                100.0 * s.success_rate,
                s.mean_path_ratio,
                s.median_ms_per_decision
            )
        };
        let header = |first: &str| {
            println!(
                "{first}{:>9} {:>13} {:>16} {:>22}",
                "episodes", "success rate", "mean path ratio", "median ms / decision"
            )
        };
        if groups.is_empty() {
            header("");
            row("", &summary);
        }
        // One table per breakdown, its bands in the first column, then the whole.
        for (i, (_, column, bands)) in groups.iter().enumerate() {
            if i > 0 {
                println!();
            }
            header(&format!("{column:>13} "));
            for b in bands {
                let label = match b.max {
                    Some(m) => format!("{}–{}", b.min, m),
                    None => format!("{}+", b.min),
                };
                row(&format!("{label:>13} "), &b.summary);
            }
            row(&format!("{:>13} ", "all"), &summary);
        }
    }
}
