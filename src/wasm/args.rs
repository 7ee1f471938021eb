//! JS values in and out: the one error conversion, number and cell checks, serialisation,
//! the page's clock.

use crate::grid::{Cell, MAX_SIDE};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// The one error conversion of the binding.
pub(super) fn js_err(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

/// A string from a JS value. wasm-bindgen's own `&str` arguments are not checked in a release
/// build: a number or an object there made the glue write out of bounds
/// (`RuntimeError: memory access out of bounds`), so string arguments come in as `JsValue`.
pub(super) fn js_string(name: &str, v: &JsValue) -> Result<String, JsError> {
    v.as_string().ok_or_else(|| {
        JsError::new(&format!(
            "{name} must be a string, got {}",
            v.js_typeof().as_string().unwrap_or_default()
        ))
    })
}

/// An optional string: `undefined` and `null` are `None`, else as [`js_string`].
pub(super) fn optional_js_string(name: &str, v: &JsValue) -> Result<Option<String>, JsError> {
    if v.is_undefined() || v.is_null() {
        Ok(None)
    } else {
        js_string(name, v).map(Some)
    }
}

/// An array of strings from a JS value.
pub(super) fn js_strings(name: &str, v: &JsValue) -> Result<Vec<String>, JsError> {
    if !js_sys::Array::is_array(v) {
        return Err(JsError::new(&format!(
            "{name} must be an array of strings, got {}",
            v.js_typeof().as_string().unwrap_or_default()
        )));
    }
    js_sys::Array::from(v)
        .iter()
        .enumerate()
        .map(|(i, s)| js_string(&format!("{name}[{i}]"), &s))
        .collect()
}

/// What a JS value is, for an error: `null`, `undefined` or its `typeof`.
fn kind_of(v: &JsValue) -> String {
    if v.is_null() {
        "null".into()
    } else {
        v.js_typeof().as_string().unwrap_or_default()
    }
}

/// Whole numbers in `0..=max` from a JS array or typed array, each value checked; anything
/// else is an error that names what was due (`typed`, or an array). wasm-bindgen's own slice
/// arguments threw a bare `TypeError` ("Cannot read properties of null (reading 'length')")
/// for `null`, and wrapped 300 or -1 silently into a byte.
fn js_array_numbers(name: &str, v: &JsValue, typed: &str, max: u32) -> Result<Vec<u32>, JsError> {
    if !js_sys::Array::is_array(v) && !js_sys::ArrayBuffer::is_view(v) {
        return Err(JsError::new(&format!(
            "{name} must be a {typed} or an array of numbers, got {}",
            kind_of(v)
        )));
    }
    js_sys::Array::from(v)
        .iter()
        .enumerate()
        .map(|(i, x)| match x.as_f64() {
            Some(n) => whole(&format!("{name}[{i}]"), n, 0.0, max as f64),
            None => Err(JsError::new(&format!(
                "{name}[{i}] must be a number, got {}",
                kind_of(&x)
            ))),
        })
        .collect()
}

/// Bytes from a `Uint8Array` or `Uint8ClampedArray` (a canvas's `ImageData.data`), copied
/// as they are, or an array of whole numbers 0 to 255.
pub(super) fn js_bytes(name: &str, v: &JsValue) -> Result<Vec<u8>, JsError> {
    if let Some(t) = v.dyn_ref::<js_sys::Uint8Array>() {
        return Ok(t.to_vec());
    }
    if let Some(t) = v.dyn_ref::<js_sys::Uint8ClampedArray>() {
        return Ok(t.to_vec());
    }
    let n = js_array_numbers(name, v, "Uint8Array", u8::MAX as u32)?;
    Ok(n.into_iter().map(|b| b as u8).collect())
}

/// Optional bytes: `undefined` and `null` are `None`, else as [`js_bytes`].
pub(super) fn optional_js_bytes(name: &str, v: &JsValue) -> Result<Option<Vec<u8>>, JsError> {
    if v.is_undefined() || v.is_null() {
        Ok(None)
    } else {
        js_bytes(name, v).map(Some)
    }
}

/// Map coordinates (each 0 to `MAX_SIDE - 1`) from a `Uint32Array` or an array of numbers.
pub(super) fn js_coordinates(name: &str, v: &JsValue) -> Result<Vec<u32>, JsError> {
    let max = MAX_SIDE - 1;
    let Some(t) = v.dyn_ref::<js_sys::Uint32Array>() else {
        return js_array_numbers(name, v, "Uint32Array", max);
    };
    let n = t.to_vec();
    match n.iter().position(|&c| c > max) {
        Some(i) => Err(JsError::new(&format!(
            "{name}[{i}] must be a whole number between 0 and {max}, got {}",
            n[i]
        ))),
        None => Ok(n),
    }
}

/// A whole number in `lo..=hi` from a JS number.
pub(super) fn whole(name: &str, v: f64, lo: f64, hi: f64) -> Result<u32, JsError> {
    if !v.is_finite() || v.fract() != 0.0 || v < lo || v > hi {
        return Err(JsError::new(&format!(
            "{name} must be a whole number between {lo} and {hi}, got {v}"
        )));
    }
    Ok(v as u32)
}

/// A cell from JS numbers `x` and `y`.
pub(super) fn cell(x: f64, y: f64) -> Result<Cell, JsError> {
    named_cell(["x", "y"], x, y)
}

/// A cell from JS numbers, the coordinates named as given in errors.
pub(super) fn named_cell([nx, ny]: [&str; 2], x: f64, y: f64) -> Result<Cell, JsError> {
    let m = (MAX_SIDE - 1) as f64;
    Ok(Cell::new(whole(nx, x, 0.0, m)?, whole(ny, y, 0.0, m)?))
}

/// A step budget, in times the optimal number of moves.
pub(super) fn check_budget(budget: f64) -> Result<(), JsError> {
    if !budget.is_finite() || !(0.1..=100.0).contains(&budget) {
        return Err(JsError::new(&format!(
            "budget must be a number between 0.1 and 100 (times the optimal number of moves), got {budget}"
        )));
    }
    Ok(())
}

/// Milliseconds from `performance.now()` (the page, its workers and node have it), else
/// `Date.now()`.
pub(super) fn page_clock() -> impl FnMut() -> f64 {
    use js_sys::{Function, Reflect};
    let perf = Reflect::get(&js_sys::global(), &JsValue::from_str("performance"))
        .ok()
        .filter(JsValue::is_object);
    let now = perf
        .as_ref()
        .and_then(|p| Reflect::get(p, &JsValue::from_str("now")).ok())
        .and_then(|f| f.dyn_into::<Function>().ok());
    move || match (&perf, &now) {
        (Some(p), Some(f)) => f
            .call0(p)
            .ok()
            .and_then(|v| v.as_f64())
            .unwrap_or_else(js_sys::Date::now),
        _ => js_sys::Date::now(),
    }
}

/// A Rust value as a JS one; `None` becomes `null`, as the TypeScript types (`types.d.ts`) declare
/// (serde-wasm-bindgen's default would leave `undefined`).
pub(super) fn to_js<T: Serialize>(v: &T) -> Result<JsValue, JsError> {
    v.serialize(&serde_wasm_bindgen::Serializer::new().serialize_missing_as_null(true))
        .map_err(js_err)
}
