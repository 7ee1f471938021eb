//! Kinds chosen by name (`--mix`, `--input`, map kinds): one parse and one error message
//! listing the names a kind takes ("a, b or c"), read from the kind's `ALL` table, so that
//! adding a kind there is the only edit its parsing needs.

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

/// The kind in `all` whose `name` is `s`, else an error naming `what` was asked for and every
/// name it takes: the body of each named kind's `FromStr`.
///
/// ```
/// use goselo::generate::MapKind;
/// use goselo::names::parse;
/// assert_eq!(parse("map kind", "maze", &MapKind::ALL, MapKind::name), Ok(MapKind::Maze));
/// let err = parse("map kind", "lava", &MapKind::ALL, MapKind::name).unwrap_err();
/// assert!(err.starts_with("unknown map kind 'lava' (expected vin, rooms,"));
/// ```
pub fn parse<T: Copy>(
    what: &str,
    s: &str,
    all: &[T],
    name: fn(T) -> &'static str,
) -> Result<T, String> {
    all.iter().copied().find(|&k| name(k) == s).ok_or_else(|| {
        let names = all.iter().map(|&k| name(k));
        format!("unknown {what} '{s}' (expected {})", or_list(names))
    })
}

#[cfg(test)]
mod tests {
    use crate::dataset::MixKind;
    use crate::encoder::InputKind;
    use crate::generate::MapKind;
    use std::fmt::Debug;
    use std::str::FromStr;

    fn check<T>(all: &[T], name: fn(T) -> &'static str)
    where
        T: FromStr<Err = String> + PartialEq + Debug + Copy,
    {
        for &k in all {
            assert_eq!(name(k).parse::<T>(), Ok(k));
        }
        let err = "no-such-kind".parse::<T>().unwrap_err();
        assert!(err.contains("'no-such-kind'"), "{err}");
        for &k in all {
            assert!(err.contains(name(k)), "{err} lacks {}", name(k));
        }
    }

    #[test]
    fn every_kind_parses_its_name_and_the_error_lists_every_name() {
        check(&MixKind::ALL, MixKind::name);
        check(&MapKind::ALL, MapKind::name);
        check(&InputKind::ALL, InputKind::name);
        // The names serde writes into the cards are the ones the command line takes.
        for k in InputKind::ALL {
            let json = serde_json::to_string(&k).unwrap();
            assert_eq!(json, format!("\"{}\"", k.name()));
        }
    }
}
