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
