use super::*;
use crate::model::{shipped_config, shipped_weights, Cpu, GoseloNet, GoseloNetConfig};

fn read(config: &GoseloNetConfig, bytes: &[u8]) -> Result<GoseloNet<Cpu>, WeightsError> {
    GoseloNet::from_bytes(config, bytes, &Default::default())
}

#[test]
fn the_shapes_are_the_networks_parameters() {
    let net = GoseloNetConfig::new().init::<Cpu>(&Default::default());
    let s = shapes(&net);
    assert_eq!(s.len(), 10, "{s:?}");
    assert!(
        s.contains(&("conv1.weight".into(), vec![12, 6, 3, 3])),
        "{s:?}"
    );
    assert!(s.contains(&("fc1.weight".into(), vec![768, 192])), "{s:?}");
}

#[test]
fn bytes_that_are_not_a_record_are_an_error() {
    let config = shipped_config();
    read(&config, shipped_weights()).unwrap();
    // In words, where it stops (bincode's own errors are Rust debug text:
    // `UnexpectedEnd { additional: 462 }`).
    for (bytes, says) in [
        (&b"not weights"[..], "(metadata: the file ends early)"),
        (&[], "(metadata: the file ends early)"),
        (&shipped_weights()[..1000], "(conv1: the file ends early)"),
    ] {
        let e = read(&config, bytes).expect_err("refused").to_string();
        assert!(
            e.starts_with("cannot read the weights: not a burn binary record of this network "),
            "{e}"
        );
        assert!(e.ends_with(says), "{e}");
    }
    // The shipped metadata, then text (spaces): serde's refusal, in words (before:
    // `OtherString("invalid value: integer `32`, …")`, as a README read as weights gave).
    let mut rest = shipped_weights();
    take::<BurnMetadata>(&mut rest).unwrap();
    let mut text = shipped_weights()[..shipped_weights().len() - rest.len()].to_vec();
    text.extend([b' '; 600]);
    let e = read(&config, &text).expect_err("refused").to_string();
    assert!(
        e.contains("(conv1: bytes that no record of these layers holds: invalid value"),
        "{e}"
    );
    assert!(!e.contains("OtherString"), "{e}");
}

#[test]
fn a_record_of_another_shape_is_refused_by_name() {
    let dev = Default::default();
    let narrow = GoseloNetConfig::new().with_hidden(64).init::<Cpu>(&dev);
    let e = read(&GoseloNetConfig::new(), &narrow.to_bytes())
        .expect_err("refused")
        .to_string();
    assert!(
        e.contains("fc1.weight is [768, 64], in this network [768, 192]"),
        "{e}"
    );
    let vin =
        crate::vin::Vin::<Cpu>::from_bytes(&crate::vin::VinConfig::new(), shipped_weights(), &dev);
    assert!(vin.is_err(), "GOSELO's weights are not VIN's");
}

fn vin(bytes: &[u8]) -> Result<crate::vin::Vin<Cpu>, WeightsError> {
    crate::vin::Vin::from_bytes(&crate::vin::VinConfig::new(), bytes, &Default::default())
}

#[test]
fn the_reader_walks_the_records_burn_writes() {
    // Both shipped records (half and full precision) and a fresh network's are read;
    // VIN's layers are found with their types and parameters (its linear layer has no
    // bias).
    let dev = Default::default();
    let config = shipped_config();
    assert!(read(&config, shipped_weights()).is_ok());
    assert!(vin(crate::vin::SHIPPED_VIN_WEIGHTS).is_ok());
    let small = GoseloNetConfig::new().with_hidden(32);
    assert!(read(&small, &small.init::<Cpu>(&dev).to_bytes()).is_ok());
    let kinds: Vec<_> = layers(&crate::vin::VinConfig::new().init::<Cpu>(&dev))
        .into_iter()
        .map(|l| (l.name, l.kind, l.params.len()))
        .collect();
    assert!(
        kinds.contains(&("fc".into(), "Struct:Linear".into(), 1)),
        "{kinds:?}"
    );
    assert!(
        kinds.contains(&("h".into(), "Struct:Conv2d".into(), 2)),
        "{kinds:?}"
    );
}

#[test]
fn each_fault_is_named() {
    let config = shipped_config();
    let n = shipped_weights().len();
    let mut longer = shipped_weights().to_vec();
    longer.push(0);
    let e = read(&config, &longer).expect_err("refused").to_string();
    assert!(
        e.ends_with("a byte after the record of this network"),
        "{e}"
    );
    // The file ends with fc2.bias: its eight half-precision values, its shape (a length
    // and 8) and its type; the last value made infinite.
    let mut inf = shipped_weights().to_vec();
    inf[n - 5..n - 3].copy_from_slice(&0x7c00u16.to_le_bytes());
    let e = read(&config, &inf).expect_err("refused").to_string();
    assert!(
        e.contains("fc2.bias holds a value that is not a finite number"),
        "{e}"
    );
    let e = vin(shipped_weights()).expect_err("refused").to_string();
    assert!(e.starts_with("cannot read the VIN weights: "), "{e}");
    // VIN's record (full precision) has the layout of GOSELO's with 342 bytes more; its
    // first parameter says what differs.
    let e = read(&config, crate::vin::SHIPPED_VIN_WEIGHTS)
        .expect_err("refused")
        .to_string();
    assert!(
        e.ends_with("conv1.weight is stored as F32, this network reads F16"),
        "{e}"
    );
}

/// The record written again from what [`read_raw`] read: so the reader's layout is burn's.
fn rewrite(raw: &RawRecord) -> Vec<u8> {
    pack::write_raw(raw)
}

#[test]
fn the_raw_reading_writes_back_the_same_bytes() {
    let dev = Default::default();
    let goselo = layers(&shipped_config().init::<Cpu>(&dev));
    let vin_layers = layers(&crate::vin::VinConfig::new().init::<Cpu>(&dev));
    for (layers, bytes) in [
        (&goselo, shipped_weights()),
        (&vin_layers, crate::vin::SHIPPED_VIN_WEIGHTS),
    ] {
        let raw = read_raw(layers, bytes).unwrap();
        assert_eq!((raw.layers.len(), raw.trailing), (5, 0));
        assert!(rewrite(&raw) == bytes, "the layout differs from burn's");
    }
    // Values that do not fill the shape: two bytes short of fc2.bias's eight.
    let mut raw = read_raw(&goselo, shipped_weights()).unwrap();
    let RawLayer::Linear(fc2) = &mut raw.layers[4] else {
        panic!("fc2 is linear")
    };
    let bias = &mut fc2.bias.as_mut().unwrap().param;
    let short = TensorData::from_bytes_vec(bias.bytes[..14].to_vec(), [8], bias.dtype);
    bias.bytes = short.bytes;
    let e = read(&shipped_config(), &rewrite(&raw))
        .expect_err("refused")
        .to_string();
    assert!(
        e.ends_with("fc2.bias has 14 bytes of values, its shape [8] needs 16"),
        "{e}"
    );
}

/// Every byte of VIN's record (13 KB) and the first 600 of GOSELO's (the header and the
/// first layer's), set to a few values, and both cut at many lengths: each is read or
/// refused, none panics (in wasm a panic would abort).
#[test]
fn no_damaged_record_panics() {
    let config = shipped_config();
    let mut refused = 0;
    let mut read_ok = 0;
    let mut count = |r: bool| if r { read_ok += 1 } else { refused += 1 };
    let v = crate::vin::SHIPPED_VIN_WEIGHTS;
    for i in 0..v.len() {
        for b in [0x00, 0x01, 0x80, 0xff] {
            let mut m = v.to_vec();
            m[i] = b;
            count(vin(&m).is_ok());
        }
    }
    for len in (0..v.len()).step_by(7) {
        count(vin(&v[..len]).is_ok());
    }
    let g = shipped_weights();
    for i in 0..600 {
        for b in [0x00, 0x7f, 0xff] {
            let mut m = g.to_vec();
            m[i] = b;
            count(read(&config, &m).is_ok());
        }
    }
    for len in (0..g.len()).step_by(g.len() / 50).chain(0..300) {
        count(read(&config, &g[..len]).is_ok());
    }
    assert!(
        refused > 1000 && read_ok > 1000,
        "{refused} refused, {read_ok} read"
    );
}
