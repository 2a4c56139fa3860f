//! The last guard before a number leaves the program (issue 17): no result file may carry
//! NaN or ±∞. The engine's finite guard runs after every solve; this one sits at the
//! writers, so a quantity that guard missed is a clear write failure naming where it is,
//! never a silent `null` in results.json (serde_json writes NaN as `null`) or `NaN` in a
//! table.
//!
//! - [`Finite`] wraps any serde [`Serializer`] and refuses a non-finite `f32`/`f64`
//!   anywhere in the tree, with the path of keys to it (`analyses.Modes.modes[3].period_s`).
//! - [`check_text`] scans a text file (report, CSV, SVG, HTML) for the tokens Rust's float
//!   formatting writes for non-finite values (`NaN`, `inf`, `-inf`) standing alone.

use serde::ser::{self, Serialize, Serializer};
use std::fmt::Display;

const TAG: &str = "non-finite number";

/// Prefix a non-finite error raised below with the key or index it was found under.
fn at<E: ser::Error>(e: E, key: impl Display) -> E {
    let m = e.to_string();
    match m.strip_prefix(TAG) {
        Some(rest) => {
            let (v, path) = rest.split_once(" at ").unwrap_or((rest, ""));
            let path = if path.is_empty() {
                key.to_string()
            } else if path.starts_with('[') {
                format!("{key}{path}")
            } else {
                format!("{key}.{path}")
            };
            E::custom(format!("{TAG}{v} at {path}"))
        }
        None => e,
    }
}

fn refuse<E: ser::Error>(v: f64) -> E {
    E::custom(format!("{TAG} {v} at "))
}

/// A value serialised through [`Finite`].
struct Checked<'a, T: ?Sized>(&'a T);

impl<T: ?Sized + Serialize> Serialize for Checked<'_, T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.0.serialize(Finite(s))
    }
}

/// A serializer that forwards to `S` and fails on a non-finite float.
pub struct Finite<S>(pub S);

/// A compound of `S` whose elements are checked; `n` counts elements for the path.
pub struct Compound<C> {
    inner: C,
    n: usize,
}

impl<S: Serializer> Serializer for Finite<S> {
    type Ok = S::Ok;
    type Error = S::Error;
    type SerializeSeq = Compound<S::SerializeSeq>;
    type SerializeTuple = Compound<S::SerializeTuple>;
    type SerializeTupleStruct = Compound<S::SerializeTupleStruct>;
    type SerializeTupleVariant = Compound<S::SerializeTupleVariant>;
    type SerializeMap = Compound<S::SerializeMap>;
    type SerializeStruct = Compound<S::SerializeStruct>;
    type SerializeStructVariant = Compound<S::SerializeStructVariant>;

    fn serialize_f64(self, v: f64) -> Result<S::Ok, S::Error> {
        if !v.is_finite() {
            return Err(refuse(v));
        }
        self.0.serialize_f64(v)
    }
    fn serialize_f32(self, v: f32) -> Result<S::Ok, S::Error> {
        if !v.is_finite() {
            return Err(refuse(v as f64));
        }
        self.0.serialize_f32(v)
    }
    fn serialize_bool(self, v: bool) -> Result<S::Ok, S::Error> {
        self.0.serialize_bool(v)
    }
    fn serialize_i8(self, v: i8) -> Result<S::Ok, S::Error> {
        self.0.serialize_i8(v)
    }
    fn serialize_i16(self, v: i16) -> Result<S::Ok, S::Error> {
        self.0.serialize_i16(v)
    }
    fn serialize_i32(self, v: i32) -> Result<S::Ok, S::Error> {
        self.0.serialize_i32(v)
    }
    fn serialize_i64(self, v: i64) -> Result<S::Ok, S::Error> {
        self.0.serialize_i64(v)
    }
    fn serialize_u8(self, v: u8) -> Result<S::Ok, S::Error> {
        self.0.serialize_u8(v)
    }
    fn serialize_u16(self, v: u16) -> Result<S::Ok, S::Error> {
        self.0.serialize_u16(v)
    }
    fn serialize_u32(self, v: u32) -> Result<S::Ok, S::Error> {
        self.0.serialize_u32(v)
    }
    fn serialize_u64(self, v: u64) -> Result<S::Ok, S::Error> {
        self.0.serialize_u64(v)
    }
    fn serialize_char(self, v: char) -> Result<S::Ok, S::Error> {
        self.0.serialize_char(v)
    }
    fn serialize_str(self, v: &str) -> Result<S::Ok, S::Error> {
        self.0.serialize_str(v)
    }
    fn serialize_bytes(self, v: &[u8]) -> Result<S::Ok, S::Error> {
        self.0.serialize_bytes(v)
    }
    fn serialize_none(self) -> Result<S::Ok, S::Error> {
        self.0.serialize_none()
    }
    fn serialize_some<T: ?Sized + Serialize>(self, v: &T) -> Result<S::Ok, S::Error> {
        self.0.serialize_some(&Checked(v))
    }
    fn serialize_unit(self) -> Result<S::Ok, S::Error> {
        self.0.serialize_unit()
    }
    fn serialize_unit_struct(self, name: &'static str) -> Result<S::Ok, S::Error> {
        self.0.serialize_unit_struct(name)
    }
    fn serialize_unit_variant(
        self,
        name: &'static str,
        index: u32,
        variant: &'static str,
    ) -> Result<S::Ok, S::Error> {
        self.0.serialize_unit_variant(name, index, variant)
    }
    fn serialize_newtype_struct<T: ?Sized + Serialize>(
        self,
        name: &'static str,
        v: &T,
    ) -> Result<S::Ok, S::Error> {
        self.0.serialize_newtype_struct(name, &Checked(v))
    }
    fn serialize_newtype_variant<T: ?Sized + Serialize>(
        self,
        name: &'static str,
        index: u32,
        variant: &'static str,
        v: &T,
    ) -> Result<S::Ok, S::Error> {
        self.0
            .serialize_newtype_variant(name, index, variant, &Checked(v))
            .map_err(|e| at(e, variant))
    }
    fn serialize_seq(self, len: Option<usize>) -> Result<Self::SerializeSeq, S::Error> {
        Ok(Compound::new(self.0.serialize_seq(len)?))
    }
    fn serialize_tuple(self, len: usize) -> Result<Self::SerializeTuple, S::Error> {
        Ok(Compound::new(self.0.serialize_tuple(len)?))
    }
    fn serialize_tuple_struct(
        self,
        name: &'static str,
        len: usize,
    ) -> Result<Self::SerializeTupleStruct, S::Error> {
        Ok(Compound::new(self.0.serialize_tuple_struct(name, len)?))
    }
    fn serialize_tuple_variant(
        self,
        name: &'static str,
        index: u32,
        variant: &'static str,
        len: usize,
    ) -> Result<Self::SerializeTupleVariant, S::Error> {
        Ok(Compound::new(
            self.0.serialize_tuple_variant(name, index, variant, len)?,
        ))
    }
    fn serialize_map(self, len: Option<usize>) -> Result<Self::SerializeMap, S::Error> {
        Ok(Compound::new(self.0.serialize_map(len)?))
    }
    fn serialize_struct(
        self,
        name: &'static str,
        len: usize,
    ) -> Result<Self::SerializeStruct, S::Error> {
        Ok(Compound::new(self.0.serialize_struct(name, len)?))
    }
    fn serialize_struct_variant(
        self,
        name: &'static str,
        index: u32,
        variant: &'static str,
        len: usize,
    ) -> Result<Self::SerializeStructVariant, S::Error> {
        Ok(Compound::new(
            self.0.serialize_struct_variant(name, index, variant, len)?,
        ))
    }
    fn is_human_readable(&self) -> bool {
        self.0.is_human_readable()
    }
}

impl<C> Compound<C> {
    fn new(inner: C) -> Self {
        Compound { inner, n: 0 }
    }
    /// The index of the next element, for the path (formatted only when an error needs
    /// it: a 100,000-node model's mode shapes are 35 million elements).
    fn next(&mut self) -> Index {
        self.n += 1;
        Index(self.n - 1)
    }
}

/// An element's index in a path, shown as `[i]`.
struct Index(usize);

impl Display for Index {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "[{}]", self.0)
    }
}

macro_rules! elements {
    ($trait:ident, $method:ident) => {
        impl<C: ser::$trait> ser::$trait for Compound<C> {
            type Ok = C::Ok;
            type Error = C::Error;
            fn $method<T: ?Sized + Serialize>(&mut self, v: &T) -> Result<(), C::Error> {
                let i = self.next();
                self.inner.$method(&Checked(v)).map_err(|e| at(e, i))
            }
            fn end(self) -> Result<C::Ok, C::Error> {
                self.inner.end()
            }
        }
    };
}
elements!(SerializeSeq, serialize_element);
elements!(SerializeTuple, serialize_element);
elements!(SerializeTupleStruct, serialize_field);
elements!(SerializeTupleVariant, serialize_field);

macro_rules! fields {
    ($trait:ident) => {
        impl<C: ser::$trait> ser::$trait for Compound<C> {
            type Ok = C::Ok;
            type Error = C::Error;
            fn serialize_field<T: ?Sized + Serialize>(
                &mut self,
                key: &'static str,
                v: &T,
            ) -> Result<(), C::Error> {
                self.inner
                    .serialize_field(key, &Checked(v))
                    .map_err(|e| at(e, key))
            }
            fn end(self) -> Result<C::Ok, C::Error> {
                self.inner.end()
            }
        }
    };
}
fields!(SerializeStruct);
fields!(SerializeStructVariant);

impl<C: ser::SerializeMap> ser::SerializeMap for Compound<C> {
    type Ok = C::Ok;
    type Error = C::Error;
    fn serialize_key<T: ?Sized + Serialize>(&mut self, k: &T) -> Result<(), C::Error> {
        self.inner.serialize_key(&Checked(k))
    }
    fn serialize_value<T: ?Sized + Serialize>(&mut self, v: &T) -> Result<(), C::Error> {
        let i = self.next();
        self.inner
            .serialize_value(&Checked(v))
            .map_err(|e| at(e, format!("{{{i}}}")))
    }
    fn serialize_entry<K: ?Sized + Serialize, V: ?Sized + Serialize>(
        &mut self,
        k: &K,
        v: &V,
    ) -> Result<(), C::Error> {
        let key = serde_json::to_value(k)
            .ok()
            .and_then(|k| k.as_str().map(str::to_string))
            .unwrap_or_else(|| self.next().to_string());
        self.inner
            .serialize_entry(&Checked(k), &Checked(v))
            .map_err(|e| at(e, key))
    }
    fn end(self) -> Result<C::Ok, C::Error> {
        self.inner.end()
    }
}

/// The words the model file gave (names and titles), for [`check_text_masked`].
pub fn user_words(model: &pipedyn_model::Model, source: &str) -> Vec<String> {
    let s = &model.structure;
    let mut w = vec![model.title.clone(), source.to_string()];
    w.extend(s.load_cases.iter().map(|c| c.name.clone()));
    w.extend(s.sections.iter().map(|c| c.name.clone()));
    w.extend(s.materials.iter().map(|c| c.name.clone()));
    w.extend(s.nonlinear_supports.iter().map(|c| c.name.clone()));
    w.extend(s.supports.iter().filter_map(|c| c.group.clone()));
    w.extend(model.analyses.iter().map(|a| a.name().to_string()));
    w.extend(model.excitations.iter().map(|e| e.name.clone()));
    if let Some(c) = &model.code {
        w.extend(c.combinations.iter().map(|c| c.name.clone()));
    }
    for e in &model.piping.elements {
        w.extend(e.temperatures.iter().map(|t| t.0.clone()));
        w.extend(e.pressures.iter().map(|p| p.0.clone()));
    }
    if let Some(h) = &model.hangers {
        w.push(h.catalogue.name.clone());
        w.push(h.catalogue.source.clone());
    }
    w.sort();
    w.dedup();
    w
}

/// [`check_text`] with the user's own words masked: a title, a load case or a section
/// named with a stand-alone `inf` or `NaN` (`"B3-inf line"`) is text the model gave, not a
/// number. Every whitespace-separated piece of `user` that holds such a token is blanked
/// (same byte length, so line numbers stay) wherever it appears before the scan.
pub fn check_text_masked(name: &str, text: &str, user: &[String]) -> Result<(), String> {
    if !has_token(text) {
        return Ok(());
    }
    let pieces: Vec<&str> = user
        .iter()
        .flat_map(|u| u.split_whitespace())
        .filter(|p| check_text("", p).is_err())
        .collect();
    if pieces.is_empty() {
        return check_text(name, text);
    }
    let mut masked = text.to_string();
    for p in pieces {
        masked = masked.replace(p, &" ".repeat(p.len()));
    }
    check_text(name, &masked)
}

/// [`check_text_masked`] for `report.html`: the packed tables of the page's data
/// (`"f32":"<base64>"`, `html::pack`) are binary, so their text (`…/inf+…` is base64) is
/// blanked before the scan; their numbers were checked as f64 by [`Finite`] and are
/// finite by construction in `pack::rows`.
///
/// The page is first scanned in place, the packed tables skipped: only if a stand-alone
/// token is found there is the blanked copy made, for the message and the user's words.
pub fn check_html(name: &str, text: &str, user: &[String]) -> Result<(), String> {
    const KEY: &str = "\"f32\":\"";
    if !text.contains(KEY) {
        return check_text_masked(name, text, user);
    }
    let mut clean = true;
    let mut rest = text;
    while clean {
        let Some(k) = rest.find(KEY) else {
            clean = !has_token(rest);
            break;
        };
        let start = k + KEY.len();
        clean = !has_token(&rest[..start]);
        let len = rest[start..].find('"').unwrap_or(rest.len() - start);
        rest = &rest[start + len..];
    }
    if clean {
        return Ok(());
    }
    let mut masked = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(k) = rest.find(KEY) {
        let start = k + KEY.len();
        masked.push_str(&rest[..start]);
        let len = rest[start..].find('"').unwrap_or(rest.len() - start);
        masked.extend(std::iter::repeat_n(' ', len));
        rest = &rest[start + len..];
    }
    masked.push_str(rest);
    check_text_masked(name, &masked, user)
}

/// Whether `text` holds a stand-alone `NaN` or `inf` token ([`check_text`]'s test without
/// its message). The substring test first: `str::contains` is vectorised for short needles,
/// and most texts hold neither.
fn has_token(text: &str) -> bool {
    (text.contains("NaN") || text.contains("inf")) && check_text("", text).is_err()
}

/// The first stand-alone `NaN`, `inf` or `-inf` token of a text file, with its line:
/// `Err("report.txt line 12: \"T = inf s\"")`. A token stands alone when neither
/// neighbour is a letter, digit or `_` (`info`, `infeasible`, `NaNo` are words).
pub fn check_text(name: &str, text: &str) -> Result<(), String> {
    let b = text.as_bytes();
    let word = |c: u8| c.is_ascii_alphanumeric() || c == b'_';
    for tok in ["NaN", "inf"] {
        let mut from = 0;
        while let Some(k) = text[from..].find(tok) {
            let i = from + k;
            let j = i + tok.len();
            let before = i == 0 || !word(b[i - 1]);
            let after = j == b.len() || !word(b[j]);
            if before && after {
                let line = text[..i].matches('\n').count() + 1;
                let l = text.lines().nth(line - 1).unwrap_or("").trim();
                let l: String = l.chars().take(120).collect();
                return Err(format!(
                    "{name} line {line}: a non-finite number would be written: \"{l}\""
                ));
            }
            from = j;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(serde::Serialize)]
    struct Mode {
        f: f64,
        shape: Vec<[f64; 2]>,
    }
    #[derive(serde::Serialize)]
    struct Doc {
        modes: Vec<Mode>,
        note: Option<f64>,
    }

    fn write(d: &Doc) -> Result<String, String> {
        let mut v = Vec::new();
        let mut ser = serde_json::Serializer::new(&mut v);
        d.serialize(Finite(&mut ser)).map_err(|e| e.to_string())?;
        Ok(String::from_utf8(v).unwrap())
    }

    #[test]
    fn finite_values_pass_unchanged() {
        let d = Doc {
            modes: vec![Mode {
                f: 1.5,
                shape: vec![[0.0, -1.0]],
            }],
            note: None,
        };
        let plain = serde_json::to_string(&d).unwrap();
        assert_eq!(write(&d).unwrap(), plain);
    }

    #[test]
    fn a_nan_deep_in_the_tree_is_refused_with_its_path() {
        let d = Doc {
            modes: vec![
                Mode {
                    f: 1.0,
                    shape: vec![],
                },
                Mode {
                    f: 2.0,
                    shape: vec![[0.0, 0.0], [1.0, f64::NAN]],
                },
            ],
            note: None,
        };
        let e = write(&d).unwrap_err();
        assert_eq!(e, "non-finite number NaN at modes[1].shape[1][1]");
        let d = Doc {
            modes: vec![],
            note: Some(f64::NEG_INFINITY),
        };
        assert_eq!(write(&d).unwrap_err(), "non-finite number -inf at note");
    }

    #[test]
    fn map_entries_name_their_key() {
        let mut m = std::collections::BTreeMap::new();
        m.insert("Modes", vec![1.0, f64::INFINITY]);
        let mut v = Vec::new();
        let mut ser = serde_json::Serializer::new(&mut v);
        let e = m.serialize(Finite(&mut ser)).unwrap_err().to_string();
        assert_eq!(e, "non-finite number inf at Modes[1]");
    }

    #[test]
    fn text_tokens_standing_alone_are_refused() {
        assert!(check_text("r.txt", "info: infeasible, Infinity\nNaNo").is_ok());
        let e = check_text("r.txt", "mode 1\n  T = inf s\n").unwrap_err();
        assert!(e.starts_with("r.txt line 2:"), "{e}");
        assert!(check_text("a.csv", "1,NaN,2").is_err());
        assert!(check_text("a.csv", "1,-inf\n").is_err());
        assert!(check_text("a.svg", "<path d=\"M 1 2\"/>").is_ok());
    }

    #[test]
    fn packed_tables_are_binary_not_text() {
        let html = "<script>{\"f32\":\"AAB/inf+NaN/\",\"rows\":1}</script>";
        assert!(check_text("r.html", html).is_err());
        assert!(check_html("r.html", html, &[]).is_ok());
        let bad = "<script>{\"f32\":\"AAAA\",\"x\":NaN}</script>";
        assert!(check_html("r.html", bad, &[]).is_err());
    }

    #[test]
    fn the_users_own_words_are_not_numbers() {
        let user = vec!["B3-inf line".to_string(), "W".to_string()];
        let svg = "<text>B3-inf line with a miter</text>\n<path d=\"M 1 2\"/>";
        assert!(check_text("m.svg", svg).is_err());
        assert!(check_text_masked("m.svg", svg, &user).is_ok());
        let bad = format!("{svg}\n<circle r=\"NaN\"/>");
        let e = check_text_masked("m.svg", &bad, &user).unwrap_err();
        assert!(e.starts_with("m.svg line 3:"), "{e}");
    }
}
