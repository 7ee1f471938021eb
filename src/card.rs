//! Training cards and weights from elsewhere: the network shape and input a card names
//! (`goselo train` writes `FILE.json` beside `FILE.bin`), and a user's weights checked against
//! their card before a network is built for them.

use crate::encoder::InputKind;
use crate::model::{shipped_config, Cpu, GoseloNet, GoseloNetConfig, SHIPPED_INPUT};
use crate::weights::WeightsError;

/// A card, or weights with their card, that cannot be used.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum CardError {
    /// The card's text is not a training card (serde's reason).
    #[error("{0}")]
    Json(String),
    /// A card file that is not a training card.
    #[error("{path}: {reason}")]
    File { path: String, reason: String },
    /// The card given with a user's weights is not a training card.
    #[error("cannot read the card: {0}")]
    Given(String),
    /// The weights were trained on an input the page's GOSELO map is not.
    #[error("these weights were trained on the '{0}' input; here the network sees the GOSELO map")]
    Input(InputKind),
    /// The card's network takes other inputs than the navigator encodes.
    #[error(
        "the card's network takes {channels} channels of {side}×{side} pixels; the GOSELO map \
         here is {want} of {size}×{size}"
    )]
    Shape {
        channels: usize,
        side: usize,
        want: usize,
        size: usize,
    },
    #[error("the card's network has a layer of width 0")]
    ZeroWidth,
    /// More parameters than [`MAX_USER_PARAMETERS`] (`None`: more than a `usize` counts).
    #[error(
        "the card's network has {} parameters; at most {MAX_USER_PARAMETERS} are loaded here",
        .0.map_or("too many".to_string(), |n| n.to_string())
    )]
    TooLarge(Option<usize>),
    /// The weights do not fit the card's network.
    #[error(transparent)]
    Weights(#[from] WeightsError),
}

/// The network shape written on a training card (`goselo train` writes `FILE.json` beside
/// `FILE.bin`): `None` when there is no such file, an error when it cannot be read. Cards
/// written before the shape named its input channels get them from the card's input kind.
pub fn network_of_card(card: &std::path::Path) -> Option<Result<GoseloNetConfig, CardError>> {
    trained_on(card).map(|r| r.map(|(net, _)| net))
}

/// The network shape and the input written on a training card ([`network_of_card`], with the
/// input the weights were trained on).
pub fn trained_on(
    card: &std::path::Path,
) -> Option<Result<(GoseloNetConfig, InputKind), CardError>> {
    let text = std::fs::read_to_string(card).ok()?;
    Some(card_network(&text).map_err(|e| CardError::File {
        path: card.display().to_string(),
        reason: e.to_string(),
    }))
}

/// The network shape and the input a training card's text names (the input is GOSELO's on
/// cards that do not say; cards written before the shape named its input channels get them
/// from the input).
pub fn card_network(text: &str) -> Result<(GoseloNetConfig, InputKind), CardError> {
    /// The parts of a card read here; the others are left alone.
    #[derive(serde::Deserialize)]
    struct Card {
        network: Network,
        #[serde(default)]
        config: Trained,
    }
    #[derive(serde::Deserialize)]
    struct Network {
        in_channels: Option<usize>,
        input: usize,
        channels: [usize; 3],
        hidden: usize,
    }
    #[derive(serde::Deserialize, Default)]
    struct Trained {
        #[serde(default)]
        input: InputKind,
    }
    let card: Card = serde_json::from_str(crate::formats::without_bom(text))
        .map_err(|e| CardError::Json(e.to_string()))?;
    let (net, input) = (card.network, card.config.input);
    let config = GoseloNetConfig::new()
        .with_in_channels(net.in_channels.unwrap_or(input.channels()))
        .with_input(net.input)
        .with_channels(net.channels)
        .with_hidden(net.hidden);
    Ok((config, input))
}

/// The most parameters [`user_network`] builds (the issue's networks have at most 0.5 M).
pub const MAX_USER_PARAMETERS: usize = 4_000_000;

/// A GOSELO network from weights someone trained (`goselo train`'s `FILE.bin` and, for another
/// shape or input than the shipped one, the card `FILE.json` beside it), for a navigator that
/// encodes `size`-pixel GOSELO maps, and the input it sees: the card's shape is checked before
/// anything is built (the GOSELO map, with or without the corner rule's plane, at that size,
/// every width at least 1, at most [`MAX_USER_PARAMETERS`]), then the weights against it
/// ([`GoseloNet::from_bytes`]).
pub fn user_network(
    bytes: &[u8],
    card: Option<&str>,
    size: usize,
) -> Result<(GoseloNet<Cpu>, InputKind), CardError> {
    let (config, input) = match card {
        Some(text) => card_network(text).map_err(|e| CardError::Given(e.to_string()))?,
        None => (shipped_config(), SHIPPED_INPUT),
    };
    if !matches!(input, InputKind::Goselo | InputKind::GoseloRule) {
        return Err(CardError::Input(input));
    }
    if config.in_channels != input.channels() || config.input != size {
        return Err(CardError::Shape {
            channels: config.in_channels,
            side: config.input,
            want: input.channels(),
            size,
        });
    }
    let [c1, c2, c3] = config.channels;
    if [c1, c2, c3, config.hidden].contains(&0) {
        return Err(CardError::ZeroWidth);
    }
    match config.parameters() {
        Some(n) if n <= MAX_USER_PARAMETERS => {}
        n => return Err(CardError::TooLarge(n)),
    }
    Ok((
        GoseloNet::from_bytes(&config, bytes, &Default::default())?,
        input,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::shipped_weights;

    #[test]
    fn a_users_weights_are_checked_with_their_card_before_anything_is_built() {
        let card = include_str!("../weights/goselo.json");
        assert!(user_network(shipped_weights(), None, 32).is_ok());
        assert!(user_network(shipped_weights(), Some(card), 32).is_ok());
        let c = SHIPPED_INPUT.channels();
        let narrow = GoseloNetConfig::new().with_in_channels(c).with_hidden(64);
        let bytes = narrow.init::<Cpu>(&Default::default()).to_bytes();
        let card_of = |net: &str, input: &str| {
            format!(r#"{{"network": {net}, "config": {{"input": "{input}"}}}}"#)
        };
        let narrow_card = card_of(
            &format!(
                r#"{{"in_channels": {c}, "input": 32, "channels": [12, 24, 48], "hidden": 64}}"#
            ),
            SHIPPED_INPUT.name(),
        );
        let narrow_card = narrow_card.as_str();
        assert_eq!(
            user_network(&bytes, Some(narrow_card), 32).unwrap().1,
            SHIPPED_INPUT
        );
        // Weights trained on the GOSELO map alone load with their card, and see it.
        let plain = GoseloNetConfig::new().with_hidden(64);
        let plain_card = card_of(
            r#"{"in_channels": 6, "input": 32, "channels": [12, 24, 48], "hidden": 64}"#,
            "goselo",
        );
        let plain_bytes = plain.init::<Cpu>(&Default::default()).to_bytes();
        let (_, input) = user_network(&plain_bytes, Some(&plain_card), 32).unwrap();
        assert_eq!(input, InputKind::Goselo);
        let net = |channels: &str, in_channels: u32, hidden: u64| {
            format!(
                r#"{{"in_channels": {in_channels}, "input": 32, "channels": [{channels}], "hidden": {hidden}}}"#
            )
        };
        let shipped = net("12, 24, 48", c as u32, 192);
        let cases: [(&[u8], Option<String>, usize, &str); 11] = [
            (
                &bytes,
                None,
                32,
                "fc1.weight is [768, 64], in this network [768, 192]",
            ),
            (
                shipped_weights(),
                Some(narrow_card.into()),
                32,
                "fc1.weight is [768, 192], in this network [768, 64]",
            ),
            (
                shipped_weights(),
                Some("{".into()),
                32,
                "cannot read the card: ",
            ),
            (
                shipped_weights(),
                Some("{}".into()),
                32,
                "missing field `network`",
            ),
            (shipped_weights(), None, 24, "of 24×24"),
            (
                shipped_weights(),
                Some(card_of(&shipped, "novisits")),
                32,
                "trained on the 'novisits' input",
            ),
            (
                shipped_weights(),
                Some(card_of(&shipped, "nonsense")),
                32,
                "unknown variant `nonsense`",
            ),
            (
                shipped_weights(),
                Some(card_of(&net("12, 24, 48", 6, 1_000_000_000), "goselo")),
                32,
                "at most 4000000 are loaded",
            ),
            (
                shipped_weights(),
                Some(card_of(&net("12, 0, 48", 6, 192), "goselo")),
                32,
                "a layer of width 0",
            ),
            (
                shipped_weights(),
                Some(card_of(&net("12, 24, 48", 7, 192), "goselo")),
                32,
                "takes 7 channels of 32×32",
            ),
            (
                shipped_weights(),
                Some(card_of(&shipped, SHIPPED_INPUT.name())),
                32,
                "",
            ),
        ];
        for (bytes, card, size, why) in cases {
            match user_network(bytes, card.as_deref(), size) {
                Ok(_) => assert!(why.is_empty(), "accepted, expected: {why}"),
                Err(e) => assert!(!why.is_empty() && e.to_string().contains(why), "{e}"),
            }
        }
    }

    #[test]
    fn the_network_shape_is_read_from_a_card() {
        let dir = std::env::temp_dir().join(format!("goselo-card-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let card = dir.join("w.json");
        assert!(network_of_card(&card).is_none(), "no card, no shape");
        std::fs::write(
            &card,
            r#"{"network": {"in_channels": 6, "input": 32, "channels": [12, 24, 48], "hidden": 64}}"#,
        )
        .unwrap();
        let net = network_of_card(&card).unwrap().unwrap();
        assert_eq!((net.channels, net.hidden), ([12, 24, 48], 64));
        // The baselines' cards were written before the card named the input channels.
        std::fs::write(
            &card,
            r#"{"network": {"input": 32, "channels": [8, 16, 32], "hidden": 128}}"#,
        )
        .unwrap();
        let net = network_of_card(&card).unwrap().unwrap();
        assert_eq!((net.in_channels, net.channels), (6, [8, 16, 32]));
        // A card saved by an editor that puts a byte order mark first reads the same.
        std::fs::write(
            &card,
            "\u{feff}{\"network\": {\"input\": 32, \"channels\": [8, 16, 32], \"hidden\": 128}}",
        )
        .unwrap();
        assert_eq!(network_of_card(&card).unwrap().unwrap().hidden, 128);
        std::fs::write(
            &card,
            r#"{"config": {"input": "goselo-local"},
                "network": {"input": 32, "channels": [8, 16, 32], "hidden": 128}}"#,
        )
        .unwrap();
        let net = network_of_card(&card).unwrap().unwrap();
        assert_eq!(net.in_channels, 8);
        std::fs::write(&card, r#"{"config": {}}"#).unwrap();
        let e = network_of_card(&card).unwrap().unwrap_err().to_string();
        assert!(e.contains("missing field `network`"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
