//! Large numeric tables packed for the page: little-endian `f32` in base64 (RFC 4648 §4),
//! decoded by the page into a `Float32Array`. A 10,000-node model's 50 mode shapes are 1.5
//! million translations: 8 MB packed against about 30 MB as JSON text. Single precision
//! (7 significant digits) is for drawing and for tables printed to 4 digits; the full
//! precision stays in results.json.

use serde_json::{json, Value};

const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

/// Standard base64 with `=` padding (RFC 4648 §4).
pub fn base64(bytes: &[u8]) -> String {
    let mut out = Vec::with_capacity(bytes.len().div_ceil(3) * 4);
    let sym = |n: u32, k: u32| ALPHABET[((n >> (18 - 6 * k)) & 63) as usize];
    let mut chunks = bytes.chunks_exact(3);
    for c in &mut chunks {
        let n = (u32::from(c[0]) << 16) | (u32::from(c[1]) << 8) | u32::from(c[2]);
        out.extend_from_slice(&[sym(n, 0), sym(n, 1), sym(n, 2), sym(n, 3)]);
    }
    let rest = chunks.remainder();
    if !rest.is_empty() {
        let b1 = rest.get(1).copied().unwrap_or(0);
        let n = (u32::from(rest[0]) << 16) | (u32::from(b1) << 8);
        out.extend_from_slice(&[sym(n, 0), sym(n, 1)]);
        out.push(if rest.len() == 2 { sym(n, 2) } else { b'=' });
        out.push(b'=');
    }
    // the alphabet is ASCII
    String::from_utf8(out).unwrap_or_default()
}

/// Rows of numbers, each cut to its first `width` columns, as
/// `{"f32": base64, "rows": n, "w": width}`.
pub fn rows<R: AsRef<[f64]>>(rows: &[R], width: usize) -> Value {
    let mut bytes = Vec::with_capacity(rows.len() * width * 4);
    for r in rows {
        let r = r.as_ref();
        for k in 0..width {
            // display data: a value past the f32 range is drawn at its edge (results.json
            // keeps the f64), never as an infinity on the page
            let v = (r.get(k).copied().unwrap_or(0.0) as f32).clamp(f32::MIN, f32::MAX);
            bytes.extend_from_slice(&v.to_le_bytes());
        }
    }
    packed(&bytes, rows.len(), width)
}

/// The packed form of `rows` rows of `w` little-endian `f32` each.
pub fn packed(bytes: &[u8], rows: usize, w: usize) -> Value {
    json!({ "f32": base64(bytes), "rows": rows, "w": w })
}

/// A JSON array of equal-length arrays of numbers, packed with [`rows`] (up to `width`
/// columns); `None` for anything else.
pub fn value_rows(v: &Value, width: usize) -> Option<Value> {
    let arr = v.as_array()?;
    let w = arr.first()?.as_array()?.len().min(width);
    let mut data = Vec::with_capacity(arr.len());
    for r in arr {
        let r = r.as_array()?;
        if r.len() < w {
            return None;
        }
        let row: Option<Vec<f64>> = r[..w].iter().map(Value::as_f64).collect();
        data.push(row?);
    }
    Some(rows(&data, w))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_matches_rfc4648_vectors() {
        // RFC 4648 §10 test vectors
        for (i, o) in [
            ("", ""),
            ("f", "Zg=="),
            ("fo", "Zm8="),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg=="),
            ("fooba", "Zm9vYmE="),
            ("foobar", "Zm9vYmFy"),
        ] {
            assert_eq!(base64(i.as_bytes()), o);
        }
    }

    #[test]
    fn rows_are_little_endian_f32() {
        let v = rows(&[[1.0, 2.0, 9.0], [3.0, 4.0, 9.0]], 2);
        assert_eq!(v["rows"], 2);
        assert_eq!(v["w"], 2);
        // 1.0f32 = 00 00 80 3f, 2.0f32 = 00 00 00 40, 3.0 = 00 00 40 40, 4.0 = 00 00 80 40
        let bytes = [0, 0, 128, 63, 0, 0, 0, 64, 0, 0, 64, 64, 0, 0, 128, 64];
        assert_eq!(v["f32"], base64(&bytes));
        let j = serde_json::json!([[1.0, 2.0], [3.0, 4.0]]);
        assert_eq!(value_rows(&j, 6).unwrap(), v);
        assert!(value_rows(&serde_json::json!([1.0, 2.0]), 6).is_none());
    }
}
