//! Kinds chosen by name (`--mix`, `--input`, `--policy`, `--corner`, map kinds): one parse and
//! one error message listing the names a kind takes ("a, b or c"), read from the kind's `ALL`
//! table, so that adding a kind there is the only edit its parsing needs.

/// `"a"`, `"a or b"`, `"a, b or c"`: the names joined as a sentence lists them.
///
/// ```
/// use goselo::names::or_list;
/// assert_eq!(or_list(["small", "standard", "large"]), "small, standard or large");
/// assert_eq!(or_list(["cut", "nocut"]), "cut or nocut");
/// assert_eq!(or_list(["vin"]), "vin");
/// assert_eq!(or_list(Vec::<&str>::new()), "");
/// ```
pub fn or_list<'a>(names: impl IntoIterator<Item = &'a str>) -> String {
    let names: Vec<&str> = names.into_iter().collect();
    match names.split_last() {
        None => String::new(),
        Some((last, [])) => last.to_string(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
    }
}

/// A name that no kind of its sort has: what was asked for (`what`: "map kind", "policy"),
/// the name given and the names it takes, as a sentence lists them.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown {what} '{given}' (expected {expected})")]
pub struct UnknownName {
    pub what: String,
    pub given: String,
    pub expected: String,
}

/// The kind in `all` whose `name` is `s`, else an error naming `what` was asked for and every
/// name it takes: the body of each named kind's `FromStr`.
///
/// ```
/// use goselo::generate::MapKind;
/// use goselo::names::parse;
/// assert_eq!(parse("map kind", "maze", &MapKind::ALL, MapKind::name), Ok(MapKind::Maze));
/// let err = parse("map kind", "lava", &MapKind::ALL, MapKind::name).unwrap_err();
/// assert!(err.to_string().starts_with("unknown map kind 'lava' (expected vin, rooms,"));
/// ```
pub fn parse<T: Copy>(
    what: &str,
    s: &str,
    all: &[T],
    name: fn(T) -> &'static str,
) -> Result<T, UnknownName> {
    parse_or_alias(what, s, all, name, &[])
}

/// [`parse`] that also takes the other spellings in `aliases` (left out of the error, which
/// lists each kind once, by its name).
///
/// ```
/// use goselo::grid::CornerRule;
/// use goselo::names::parse_or_alias;
/// let aliases = [("no-cut", CornerRule::NoCut)];
/// let p = |s| parse_or_alias("corner rule", s, &CornerRule::ALL, CornerRule::name, &aliases);
/// assert_eq!(p("no-cut"), Ok(CornerRule::NoCut));
/// assert_eq!(p("cut"), Ok(CornerRule::Cut));
/// let err = p("diagonal").unwrap_err().to_string();
/// assert_eq!(err, "unknown corner rule 'diagonal' (expected nocut or cut)");
/// ```
pub fn parse_or_alias<T: Copy>(
    what: &str,
    s: &str,
    all: &[T],
    name: fn(T) -> &'static str,
    aliases: &[(&str, T)],
) -> Result<T, UnknownName> {
    all.iter()
        .copied()
        .find(|&k| name(k) == s)
        .or_else(|| aliases.iter().find(|(a, _)| *a == s).map(|&(_, k)| k))
        .ok_or_else(|| UnknownName {
            what: what.to_string(),
            given: s.to_string(),
            expected: or_list(all.iter().map(|&k| name(k))),
        })
}

#[cfg(test)]
mod tests {
    use crate::encoder::InputKind;
    use crate::generate::MapKind;
    use crate::grid::CornerRule;
    use crate::policy::PolicyKind;
    use std::fmt::Debug;
    use std::str::FromStr;

    fn check<T>(all: &[T], name: fn(T) -> &'static str)
    where
        T: FromStr<Err = super::UnknownName> + PartialEq + Debug + Copy,
    {
        for &k in all {
            assert_eq!(name(k).parse::<T>(), Ok(k));
        }
        let err = "no-such-kind".parse::<T>().unwrap_err().to_string();
        assert!(err.contains("'no-such-kind'"), "{err}");
        for &k in all {
            assert!(err.contains(name(k)), "{err} lacks {}", name(k));
        }
    }

    /// The names serde writes (cards, the page's state) are the ones the command line takes.
    fn serde_names_match<T: serde::Serialize + Copy>(all: &[T], name: fn(T) -> &'static str) {
        for &k in all {
            let json = serde_json::to_string(&k).unwrap();
            assert_eq!(json, format!("\"{}\"", name(k)));
        }
    }

    #[test]
    fn every_kind_parses_its_name_and_the_error_lists_every_name() {
        check(&MapKind::ALL, MapKind::name);
        check(&InputKind::ALL, InputKind::name);
        check(&PolicyKind::ALL, PolicyKind::name);
        check(&CornerRule::ALL, CornerRule::name);
        serde_names_match(&InputKind::ALL, InputKind::name);
        serde_names_match(&PolicyKind::ALL, PolicyKind::name);
        serde_names_match(&CornerRule::ALL, CornerRule::name);
    }

    #[test]
    fn aliases_parse_to_their_kind_and_stay_out_of_the_error() {
        for (alias, kind) in PolicyKind::ALIASES {
            assert_eq!(alias.parse::<PolicyKind>(), Ok(kind));
        }
        for (alias, kind) in CornerRule::ALIASES {
            assert_eq!(alias.parse::<CornerRule>(), Ok(kind));
        }
        assert_eq!(
            "x".parse::<PolicyKind>().unwrap_err().to_string(),
            "unknown policy 'x' (expected cnn, vin, reactive, novisits, expert or greedy)"
        );
        assert_eq!(
            "x".parse::<CornerRule>().unwrap_err().to_string(),
            "unknown corner rule 'x' (expected nocut or cut)"
        );
    }
}
