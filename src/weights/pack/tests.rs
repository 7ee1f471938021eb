use super::*;
use crate::model::{shipped_config, Cpu, GoseloNet, SHIPPED_PACKED};

/// The training's output, which `goselo pack` packs into the shipped weights.
const TRAINED: &[u8] = include_bytes!("../../../weights/goselo.bin");

fn fresh() -> GoseloNet<Cpu> {
    shipped_config().init::<Cpu>(&Default::default())
}

/// Every float value of a record, by parameter, in order.
fn values(record: &[u8]) -> Vec<Vec<f32>> {
    let raw = read_raw(&layers(&fresh()), record).unwrap();
    let mut out = Vec::new();
    for l in &raw.layers {
        let (w, b) = match l {
            RawLayer::Conv2d(c) => (&c.weight, &c.bias),
            RawLayer::Linear(l) => (&l.weight, &l.bias),
        };
        for p in std::iter::once(w).chain(b) {
            out.push(as_data(&p.param).iter::<f32>().collect());
        }
    }
    out
}

#[test]
fn the_shipped_weights_are_the_trainings_packed() {
    assert!(
        pack(&fresh(), TRAINED).unwrap() == SHIPPED_PACKED,
        "run `goselo pack`"
    );
}

#[test]
fn unpacking_moves_each_packed_value_by_at_most_half_its_step() {
    let before = values(TRAINED);
    let record = unpack(&fresh(), SHIPPED_PACKED).unwrap();
    let after = values(&record);
    // Only fc1.weight ([768, 192], the seventh parameter) is large enough to pack.
    for (k, (b, a)) in before.iter().zip(&after).enumerate() {
        if k != 6 {
            assert_eq!(b, a, "parameter {k} is not packed");
            continue;
        }
        assert_eq!(b.len(), 768 * 192);
        let mut moved = 0;
        for j in 0..192 {
            let column = (0..768).map(|i| i * 192 + j);
            let step = column.clone().fold(0f32, |m, i| m.max(b[i].abs())) / 127.0;
            for i in column {
                // Half a step, and half-precision rounding of the product.
                let bound = step / 2.0 + a[i].abs() / 1024.0;
                assert!((a[i] - b[i]).abs() <= bound, "{} moved to {}", b[i], a[i]);
                moved += usize::from(a[i] != b[i]);
            }
        }
        assert!(moved > 100_000, "{moved} values moved: packing packs");
    }
    // The unpacked record is an ordinary one: burn loads it, and packing it again changes
    // nothing.
    assert!(GoseloNet::<Cpu>::from_bytes(&shipped_config(), &record, &Default::default()).is_ok());
    assert!(pack(&fresh(), &record).unwrap() == SHIPPED_PACKED);
}

#[test]
fn damaged_packed_weights_are_refused_in_words_and_none_panics() {
    let f = fresh();
    let say = |bytes: &[u8]| unpack(&f, bytes).unwrap_err().to_string();
    assert_eq!(
        say(TRAINED),
        "cannot read the packed weights: not packed weights (their first bytes are not goselo's)"
    );
    assert!(say(&SHIPPED_PACKED[..10]).ends_with("the file ends early"));
    assert!(say(&SHIPPED_PACKED[..100]).ends_with("the file ends before its scales do"));
    let mut fewer = SHIPPED_PACKED.to_vec();
    fewer[8..12].copy_from_slice(&191u32.to_le_bytes());
    fewer.drain(12 + 191 * 4..12 + 192 * 4);
    assert!(
        say(&fewer).ends_with("fewer scales than packed outputs"),
        "{}",
        say(&fewer)
    );
    let mut inf = SHIPPED_PACKED.to_vec();
    inf[12..16].copy_from_slice(&f32::INFINITY.to_le_bytes());
    assert!(say(&inf).ends_with("a scale that is not a finite number"));
    let mut longer = SHIPPED_PACKED.to_vec();
    longer.push(0);
    assert!(say(&longer).ends_with("bytes after the record of this network"));
    // Cut at many lengths and bytes of the header and scales set: read or refused.
    let p = SHIPPED_PACKED;
    for len in (0..p.len()).step_by(97) {
        assert!(unpack(&f, &p[..len]).is_err());
    }
    for i in 0..1200 {
        for b in [0x00, 0x7f, 0xff] {
            let mut m = p.to_vec();
            m[i] = b;
            if let Ok(record) = unpack(&f, &m) {
                let _ =
                    GoseloNet::<Cpu>::from_bytes(&shipped_config(), &record, &Default::default());
            }
        }
    }
    // A record of another shape is not packed.
    let vin = crate::vin::VinConfig::new().init::<Cpu>(&Default::default());
    assert!(pack(&vin, TRAINED).is_err());
}

#[test]
fn packed_weights_load_as_weights_do() {
    let dev = Default::default();
    let packed = GoseloNet::<Cpu>::from_bytes(&shipped_config(), SHIPPED_PACKED, &dev).unwrap();
    let shipped = crate::model::shipped().unwrap();
    let x = burn::tensor::Tensor::<Cpu, 4>::ones([1, 7, 32, 32], &dev);
    let (a, b) = (packed.forward(x.clone()), shipped.forward(x));
    assert_eq!(
        a.into_data().to_vec::<f32>().unwrap(),
        b.into_data().to_vec::<f32>().unwrap()
    );
}
