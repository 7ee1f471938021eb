//! Maps in and out of the binding: built-in, MovingAI, RGBA and generated maps, cell edits,
//! `.scen` files; bad input names what is wrong.

use super::*;

#[wasm_bindgen_test]
fn every_builtin_loads() {
    for name in WasmNavigator::builtin_names() {
        let n = WasmNavigator::from_builtin(js(&name)).unwrap();
        assert!(n.width() > 0);
    }
    let e = WasmNavigator::from_builtin(js("nowhere")).err().unwrap();
    assert!(message(e).contains("unknown built-in map"));
}

#[wasm_bindgen_test]
fn movingai_text_loads_and_bad_text_names_the_line() {
    let n = WasmNavigator::from_movingai(js(SMALL_MAP)).unwrap();
    assert_eq!((n.width(), n.height()), (6, 4));
    let bad = "type octile\nheight 4\nwidth 6\nmap\n......\n.@x@..\n";
    let m = message(WasmNavigator::from_movingai(js(bad)).err().unwrap());
    assert!(m.contains("line 6") && m.contains("unknown terrain"), "{m}");
    let m = message(WasmNavigator::from_movingai(js("")).err().unwrap());
    assert!(m.contains("line 1"), "{m}");
    // A map with no two connected free cells.
    let m = message(
        WasmNavigator::from_movingai(js("type octile\nheight 1\nwidth 2\nmap\n@@\n"))
            .err()
            .unwrap(),
    );
    assert!(m.contains("no two connected free cells"), "{m}");
    // A map whose top-left free cell is a pocket of its own loads (it was refused as above).
    let pocket = "type octile\nheight 4\nwidth 6\nmap\n.@....\n@@....\n......\n......\n";
    assert!(WasmNavigator::from_movingai(js(pocket)).is_ok());
}

#[wasm_bindgen_test]
fn rgba_bytes_load_and_bad_sizes_are_errors() {
    let mut px = vec![255u8; 8 * 8 * 4];
    for y in 2..6 {
        let i = (y * 8 + 4) * 4;
        px[i..i + 3].copy_from_slice(&[0, 0, 0]);
    }
    let n = WasmNavigator::from_rgba(8.0, 8.0, bytes(&px)).unwrap();
    assert_eq!(n.cells().iter().filter(|&&c| c == 1).count(), 4);
    for (w, h, len) in [
        (8.0, 8.0, 10),
        (0.0, 8.0, 0),
        (f64::NAN, 8.0, 256),
        (1e9, 1.0, 4),
    ] {
        assert!(WasmNavigator::from_rgba(w, h, bytes(&px[..len.min(px.len())])).is_err());
    }
    let huge = WasmNavigator::from_rgba(5000.0, 5000.0, bytes(&[]))
        .err()
        .unwrap();
    assert!(message(huge).contains("width"));
    // The pixels as a plain array are read the same; no array, or a value that is no byte,
    // is named (it was a bare `TypeError`, and 300 wrapped silently to 44).
    let plain: js_sys::Array = px.iter().map(|&b| JsValue::from(b)).collect();
    let again = WasmNavigator::from_rgba(8.0, 8.0, plain.into()).unwrap();
    assert_eq!(again.cells(), n.cells());
    // A canvas's ImageData.data (a Uint8ClampedArray), as the glue took it before, and
    // another typed array, value by value.
    let clamped: JsValue = js_sys::Uint8ClampedArray::from(&px[..]).into();
    let from_canvas = WasmNavigator::from_rgba(8.0, 8.0, clamped).unwrap();
    assert_eq!(from_canvas.cells(), n.cells());
    let wide: Vec<u16> = px.iter().map(|&b| b as u16).collect();
    let from_u16 = WasmNavigator::from_rgba(8.0, 8.0, js_sys::Uint16Array::from(&wide[..]).into());
    assert_eq!(from_u16.unwrap().cells(), n.cells());
    let m = message(
        WasmNavigator::from_rgba(1.0, 1.0, JsValue::NULL)
            .err()
            .unwrap(),
    );
    assert_eq!(
        m,
        "rgba must be a Uint8Array or an array of numbers, got null"
    );
    let wide: js_sys::Array = [0, 0, 300, 255].iter().map(|&b| JsValue::from(b)).collect();
    let m = message(
        WasmNavigator::from_rgba(1.0, 1.0, wide.into())
            .err()
            .unwrap(),
    );
    assert_eq!(
        m,
        "rgba[2] must be a whole number between 0 and 255, got 300"
    );
    let m = message(
        WasmNavigator::from_rgba(2.0, 2.0, bytes(&[0; 15]))
            .err()
            .unwrap(),
    );
    assert_eq!(
        m, "a 2x2 RGBA image has 16 bytes, got 15",
        "no line 0 for a whole image"
    );
}

#[wasm_bindgen_test]
fn generate_validates_its_arguments() {
    let n = WasmNavigator::generate_map(js("maze"), 40.0, 30.0, 7.0).unwrap();
    assert_eq!((n.width(), n.height()), (40, 30));
    assert!(WasmNavigator::generate_map(js("swamp"), 40.0, 30.0, 7.0).is_err());
    assert!(WasmNavigator::generate_map(js("vin"), 40.5, 30.0, 7.0).is_err());
    assert!(WasmNavigator::generate_map(js("vin"), 40.0, -1.0, 7.0).is_err());
    assert!(WasmNavigator::generate_map(js("vin"), 40.0, 30.0, f64::INFINITY).is_err());
    assert!(WasmNavigator::generate_map(js("vin"), 0.0, 30.0, 1.0).is_err());
}

#[wasm_bindgen_test]
fn edits_validate_cells() {
    let mut n = WasmNavigator::from_movingai(js(SMALL_MAP)).unwrap();
    assert!(n.set_cell(5.0, 0.0, true).is_ok());
    for (x, y) in [
        (6.0, 0.0),
        (-1.0, 0.0),
        (f64::NAN, 1.0),
        (0.5, 1.0),
        (1.0, 1e12),
    ] {
        assert!(n.set_cell(x, y, true).is_err(), "({x}, {y})");
        assert!(n.paint(x, y, 1.0, true).is_err(), "({x}, {y})");
        assert!(n.set_goal(x, y).is_err(), "({x}, {y})");
        assert!(n.set_robot(x, y).is_err(), "({x}, {y})");
    }
    assert!(n.paint(2.0, 2.0, 100.0, true).is_err(), "radius too large");
    assert!(n.paint(2.0, 2.0, f64::NAN, true).is_err());
    let m = message(n.set_goal(2.0, 1.0).err().unwrap());
    assert!(m.contains("obstacle"), "{m}");
    assert!(n.set_robot(1.0, 1.0).is_err(), "robot onto an obstacle");
}

#[wasm_bindgen_test]
fn a_scen_file_is_parsed_and_its_task_set_or_refused_whole() {
    let text = "version 1\n0\tmaps/x.map\t6\t4\t0\t0\t5\t3\t5.82842712\n\
                1\tmaps/x.map\t6\t4\t0\t3\t5\t0\t6.2\n";
    let list = json(&WasmNavigator::parse_scenarios(js(text)).unwrap());
    assert_eq!(list.as_array().unwrap().len(), 2);
    assert_eq!(list[1]["bucket"], 1);
    assert_eq!(list[1]["map"], "maps/x.map");
    assert_eq!(
        (&list[1]["width"], &list[1]["height"]),
        (&6.into(), &4.into())
    );
    assert_eq!(list[1]["start"], serde_json::json!({ "x": 0, "y": 3 }));
    assert_eq!(list[1]["goal"], serde_json::json!({ "x": 5, "y": 0 }));
    assert_eq!(list[1]["optimal"], 6.2);
    let bad = "version 1\n0\tm\t6\t4\t0\t0\t5\t3\t5.8\n0\tm\t6\t4\t0\n";
    let m = message(WasmNavigator::parse_scenarios(js(bad)).err().unwrap());
    assert_eq!(m, "line 3: expected 9 tab-separated fields, got 5");

    let mut n = WasmNavigator::from_movingai(js(SMALL_MAP)).unwrap();
    n.step().unwrap();
    n.set_task(0.0, 3.0, 5.0, 0.0).unwrap();
    let s = state(&n);
    assert_eq!(
        (&s["agent"], &s["goal"]),
        (&list[1]["start"], &list[1]["goal"])
    );
    assert_eq!(s["steps"], 0);
    // (1, 1) is a wall: refused, and the task stays.
    for (args, why) in [
        (
            [1.0, 1.0, 5.0, 0.0],
            "the start: cell (1, 1) is an obstacle",
        ),
        ([0.0, 0.0, 1.0, 1.0], "the goal: cell (1, 1) is an obstacle"),
        (
            [0.0, 0.0, 6.0, 0.0],
            "the goal: cell (6, 0) is outside the 6x4 map",
        ),
        ([-1.0, 0.0, 5.0, 0.0], "start x must be a whole number"),
    ] {
        let m = message(
            n.set_task(args[0], args[1], args[2], args[3])
                .err()
                .unwrap(),
        );
        assert!(m.starts_with(why), "{m}");
        assert_eq!(state(&n)["agent"], list[1]["start"]);
        assert_eq!(state(&n)["goal"], list[1]["goal"]);
    }
}

/// Every map kind the module names (the page's generator list) generates a map, and the
/// names are the generator's own.
#[wasm_bindgen_test]
fn every_map_kind_named_generates_a_map() {
    let kinds = WasmNavigator::map_kinds();
    let want: Vec<&str> = goselo::generate::MapKind::ALL
        .iter()
        .map(|k| k.name())
        .collect();
    assert_eq!(kinds, want);
    for kind in kinds {
        let n = WasmNavigator::generate_map(js(&kind), 32.0, 32.0, 1.0)
            .unwrap_or_else(|e| panic!("{kind}: {}", message(e)));
        assert_eq!(n.width(), 32, "{kind}");
    }
}
