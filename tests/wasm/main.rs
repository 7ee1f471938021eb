//! The wasm build, under `wasm-pack test --node --release`: the binding's entry points, their
//! errors, and the golden encoding. One test binary (one wasm build), a module per concept.
#![cfg(target_arch = "wasm32")]

#[path = "../common/mod.rs"]
mod common;
mod episodes;
mod maps;
mod native;
mod policies;

use goselo::wasm::{encode_state, WasmNavigator};
use goselo::{CornerRule, Dir};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

fn message(e: wasm_bindgen::JsError) -> String {
    let v: JsValue = e.into();
    js_sys::Error::from(v).message().into()
}

/// A JS string, as the entry points take strings.
fn js(s: &str) -> JsValue {
    JsValue::from_str(s)
}

/// Bytes as a JS `Uint8Array`, as the entry points take them.
fn bytes(b: &[u8]) -> JsValue {
    js_sys::Uint8Array::from(b).into()
}

/// Numbers as a JS `Uint32Array`.
fn u32s(n: &[u32]) -> JsValue {
    js_sys::Uint32Array::from(n).into()
}

/// A JS array of strings.
fn js_list(items: &[&str]) -> JsValue {
    items
        .iter()
        .map(|s| JsValue::from_str(s))
        .collect::<js_sys::Array>()
        .into()
}

/// A JS value as JSON (through `JSON.stringify`).
fn json(v: &JsValue) -> serde_json::Value {
    let s: String = js_sys::JSON::stringify(v).unwrap().into();
    serde_json::from_str(&s).unwrap()
}

fn state(n: &WasmNavigator) -> serde_json::Value {
    json(&n.state().unwrap())
}

const SMALL_MAP: &str = "type octile\nheight 4\nwidth 6\nmap\n......\n.@@@..\n......\n......\n";
