//! The one way a parse error lists the names a kind takes ("a, b or c"), so that adding a
//! kind to its `ALL` table is the only edit its error message needs.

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
