//! Arguments from JavaScript, read without running the caller's code and converted exactly.
//!
//! Every parameter of the wasm face arrives as a `JsValue`. wasm-bindgen's own conversions of
//! `u32`, `f64` or `bool` parameters call `valueOf` (or coerce silently) after the method has
//! read its object's pointer: a `valueOf` that frees the object then makes Rust use freed memory,
//! and `2**32 + 3` becomes `3`. Here a number must be a JavaScript number (`typeof`, which runs
//! nothing), an integer in range where an integer is meant, a boolean a boolean; a typed array is
//! read through the built-in getters of `intrinsics.js`. Anything else is an `Error` naming the
//! argument. Imports that might throw are `catch`, so no JavaScript exception unwinds through
//! Rust frames while an object is borrowed.

use wasm_bindgen::prelude::*;

#[wasm_bindgen(module = "/src/wasm/intrinsics.js")]
extern "C" {
    #[wasm_bindgen(catch, js_name = float64Length)]
    fn float64_length(value: &JsValue) -> Result<f64, JsValue>;
    #[wasm_bindgen(catch, js_name = copyFloat64)]
    fn copy_float64(source: &JsValue, target: &mut [f64]) -> Result<(), JsValue>;
    #[wasm_bindgen(catch, js_name = stringList)]
    fn string_list(value: &JsValue, max: u32) -> Result<JsValue, JsValue>;
}

/// An `Error` with `message`.
pub(super) fn error(message: String) -> JsError {
    JsError::new(&message)
}

/// What `value` is, for a message, found with `typeof` only.
fn describe(value: &JsValue) -> String {
    if let Some(x) = value.as_f64() {
        return crate::error::number_text(x);
    }
    if let Some(b) = value.as_bool() {
        return b.to_string();
    }
    if let Some(s) = value.as_string() {
        let shown: String = s.chars().take(40).collect();
        let more = if s.chars().nth(40).is_some() { "..." } else { "" };
        return format!("the string {shown:?}{more}");
    }
    let kind = if value.is_undefined() {
        "undefined"
    } else if value.is_null() {
        "null"
    } else if value.is_bigint() {
        "a BigInt"
    } else if value.is_symbol() {
        "a symbol"
    } else if value.is_function() {
        "a function"
    } else {
        "an object"
    };
    kind.to_string()
}

/// An integer from `min` to `max` (both at most 2^53 in size, so every one is exact).
pub(super) fn integer(value: &JsValue, name: &str, min: i64, max: i64) -> Result<i64, JsError> {
    integer_for(value, name, (min, max), (min, max))
}

/// An integer from `min` to `max`, the range of the type it is read into; refused with a message
/// naming `real`, the range the argument really has. A value of the type outside `real` goes on
/// to the core, which refuses it in its own words (`points` 13: "an odd number from 3 to 11 or an
/// even number from 2 to 12"), as before; a value of no such type (`-3`, `2**32 + 3`, `3.9`) is
/// refused here, and named against the real range, not the type's (`points` -3 said "from 0 to
/// 4294967295").
fn integer_for(value: &JsValue, name: &str, (min, max): (i64, i64), real: (i64, i64)) -> Result<i64, JsError> {
    match value.as_f64() {
        Some(x) if x.fract() == 0.0 && x >= min as f64 && x <= max as f64 => Ok(x as i64),
        _ => Err(error(format!("{name} must be an integer from {} to {}, got {}", real.0, real.1, describe(value)))),
    }
}

/// An integer from 0 to `u32::MAX`: a level, a count, an index, whose real range is set later
/// (by the budget, the count).
pub(super) fn u32_arg(value: &JsValue, name: &str) -> Result<u32, JsError> {
    integer(value, name, 0, i64::from(u32::MAX)).map(|x| x as u32)
}

/// A `u32` whose real range is `lo..=hi` (see [`integer_for`]): `points`, an arity, a degree.
pub(super) fn u32_in(value: &JsValue, name: &str, lo: u32, hi: u32) -> Result<u32, JsError> {
    integer_for(value, name, (0, i64::from(u32::MAX)), (i64::from(lo), i64::from(hi))).map(|x| x as u32)
}

/// An index or count: an integer from 0 to `u32::MAX` (wasm32's `usize`).
pub(super) fn usize_arg(value: &JsValue, name: &str) -> Result<usize, JsError> {
    u32_arg(value, name).map(|x| x as usize)
}

/// A `usize` whose real range is `lo..=hi` (see [`integer_for`]): a dimension, a sweep's count.
pub(super) fn usize_in(value: &JsValue, name: &str, lo: usize, hi: usize) -> Result<usize, JsError> {
    u32_in(value, name, lo as u32, hi as u32).map(|x| x as usize)
}

/// `true` or `false`.
pub(super) fn boolean(value: &JsValue, name: &str) -> Result<bool, JsError> {
    value.as_bool().ok_or_else(|| error(format!("{name} must be true or false, got {}", describe(value))))
}

/// Any JavaScript number (the core checks its range).
pub(super) fn number(value: &JsValue, name: &str) -> Result<f64, JsError> {
    value.as_f64().ok_or_else(|| error(format!("{name} must be a number, got {}", describe(value))))
}

/// A JavaScript string (`typeof`, so a `toString` of the caller never runs).
pub(super) fn text(value: &JsValue, name: &str) -> Result<String, JsError> {
    value.as_string().ok_or_else(|| error(format!("{name} must be a string, got {}", describe(value))))
}

/// A string, or `None` for `undefined`.
pub(super) fn optional_text(value: &JsValue, name: &str) -> Result<Option<String>, JsError> {
    if value.is_undefined() {
        Ok(None)
    } else {
        text(value, name).map(Some)
    }
}

/// A first index: an `i32` integer, or `None` for `undefined` or `null` (the centred default).
/// Its real range is `-40000..=40000` (twice the longest mask: see [`crate::Mask::new`]).
pub(super) fn optional_first(value: &JsValue, name: &str) -> Result<Option<i64>, JsError> {
    if value.is_undefined() || value.is_null() {
        return Ok(None);
    }
    let far = 2 * crate::MAX_MASK_LEN as i64;
    integer_for(value, name, (i64::from(i32::MIN), i64::from(i32::MAX)), (-far, far)).map(Some)
}

/// The values of a `Float64Array` of at most `max` values, copied into wasm memory.
///
/// Its length is the built-in one, checked before anything is allocated: wasm-bindgen's own
/// `&[f64]` glue would `malloc(length * 8)` on whatever an array-like claims, and a failed
/// allocation aborts the module.
pub(super) fn float64_array(value: &JsValue, name: &str, max: u32) -> Result<Vec<f64>, JsError> {
    let length = float64_length(value).map_err(|_| error(format!("{name} could not be read")))?;
    if length == -2.0 {
        return Err(error(format!("{name} is a Float64Array on a detached buffer (transferred away?)")));
    }
    if length < 0.0 {
        return Err(error(format!("{name} must be a Float64Array, got {}", describe(value))));
    }
    if length > f64::from(max) {
        return Err(error(format!("{name} has {length} values, at most {max} are accepted")));
    }
    let mut values = vec![0.0; length as usize];
    copy_float64(value, &mut values).map_err(|_| error(format!("{name} could not be read")))?;
    Ok(values)
}

/// The strings of an array of at most `max` strings.
pub(super) fn strings(value: &JsValue, name: &str, max: u32) -> Result<Vec<String>, JsError> {
    let list = string_list(value, max).map_err(|_| error(format!("{name} could not be read")))?;
    if list.is_null() {
        return Err(error(format!("{name} must be an array of strings, got {}", describe(value))));
    }
    if let Some(problem) = list.as_string() {
        return Err(error(format!("{name}{problem}")));
    }
    let list: &js_sys::Array = list.unchecked_ref();
    Ok(list.iter().map(|s| s.as_string().unwrap_or_default()).collect())
}

/// A `Float64Array` of exactly `N` numbers (a view transform, a rotation).
pub(super) fn float64_fixed<const N: usize>(value: &JsValue, name: &str) -> Result<[f64; N], JsError> {
    let values = float64_array(value, name, N as u32)?;
    <[f64; N]>::try_from(values.as_slice())
        .map_err(|_| error(format!("{name} must hold {N} numbers, got {}", values.len())))
}
