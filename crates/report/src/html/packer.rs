//! The page's results document built with its large tables packed on the way
//! ([`packed_value`]), so a 100,000-node model's 50 mode shapes (30 million numbers) never
//! become a tree of `serde_json::Value`s (a gigabyte of small allocations, most of the
//! writing time and the run's page faults) only to be packed by `data::pack_tree` after.
//!
//! [`Packer`] builds the same `Value` as `serde_json::value::Serializer`, except at the two
//! places where `pack_tree` would pack: an array under the key `shapes` has each element
//! that is a table of numbers packed to its first 3 columns, and any other array of more
//! than `PACK_ROWS` rows of numbers is packed to its first 12 (`pack::rows`: the bytes are
//! those `pack::value_rows` gives for the same rows). A value that is not such a table is
//! built as a tree; what this packer leaves unpacked, `pack_tree` still packs, so the page
//! is the same either way.

use super::pack;
use serde::ser::{self, Impossible, Serialize, Serializer};
use serde_json::{Map, Value};

/// `v` as a `Value` with its tables packed (see the module documentation).
#[cfg(test)]
pub fn packed_value<T: Serialize + ?Sized>(v: &T) -> Result<Value, serde_json::Error> {
    v.serialize(Packer)
}

/// A value at a position that is not under `shapes`: packed when it is a large table.
fn child<T: Serialize + ?Sized>(v: &T) -> Result<Value, serde_json::Error> {
    match table(v, 12, super::data::PACK_ROWS + 1) {
        Some(p) => Ok(p),
        None => v.serialize(Packer),
    }
}

/// A value under the key `shapes`: each element of an array packed to 3 columns when it is
/// a table, everything else as a plain tree (as `pack_tree` leaves it).
fn shapes<T: Serialize + ?Sized>(v: &T) -> Result<Value, serde_json::Error> {
    match v.serialize(Shapes) {
        Ok(p) => Ok(p),
        Err(_) => v.serialize(serde_json::value::Serializer),
    }
}

fn field<T: Serialize + ?Sized>(key: &str, v: &T) -> Result<Value, serde_json::Error> {
    if key == "shapes" {
        shapes(v)
    } else {
        child(v)
    }
}

/// `v` packed as `pack::value_rows(v, width)` would when it is an array of at least
/// `min_rows` rows whose first `width` (or fewer, as many as the first row has) entries are
/// numbers; `None` otherwise (also where `value_rows` would pack but this is unsure: a
/// row with something else than numbers past the packed columns).
fn table<T: Serialize + ?Sized>(v: &T, width: usize, min_rows: usize) -> Option<Value> {
    let mut t = Table {
        width,
        w: None,
        rows: 0,
        bytes: Vec::new(),
    };
    v.serialize(TableSer(&mut t)).ok()?;
    let w = t.w?;
    (t.rows >= min_rows.max(1)).then(|| pack::packed(&t.bytes, t.rows, w))
}

/// Not a table: the cheap error of the trial serialisers (a message is dropped).
#[derive(Debug)]
pub struct NotTable;

impl std::fmt::Display for NotTable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("not a table")
    }
}
impl std::error::Error for NotTable {}
impl ser::Error for NotTable {
    fn custom<M: std::fmt::Display>(_: M) -> Self {
        NotTable
    }
}

/// Serialiser methods that refuse their value.
macro_rules! refuse {
    ($ok:ty; $($name:ident($($arg:ty),*)),*) => {$(
        fn $name(self, $(_: $arg),*) -> Result<$ok, NotTable> {
            Err(NotTable)
        }
    )*};
}

/// Methods of a serialiser of tables, rows or numbers that are never one.
macro_rules! not_a_table {
    ($ok:ty) => {
        refuse!($ok; serialize_bool(bool), serialize_char(char), serialize_str(&str),
            serialize_bytes(&[u8]), serialize_none(), serialize_unit(),
            serialize_unit_struct(&'static str),
            serialize_unit_variant(&'static str, u32, &'static str));
        fn serialize_newtype_variant<T: ?Sized + Serialize>(
            self, _: &'static str, _: u32, _: &'static str, _: &T,
        ) -> Result<$ok, NotTable> {
            Err(NotTable)
        }
        fn serialize_map(self, _: Option<usize>) -> Result<Self::SerializeMap, NotTable> {
            Err(NotTable)
        }
        fn serialize_struct(
            self, _: &'static str, _: usize,
        ) -> Result<Self::SerializeStruct, NotTable> {
            Err(NotTable)
        }
        fn serialize_struct_variant(
            self, _: &'static str, _: u32, _: &'static str, _: usize,
        ) -> Result<Self::SerializeStructVariant, NotTable> {
            Err(NotTable)
        }
        fn serialize_tuple_variant(
            self, _: &'static str, _: u32, _: &'static str, _: usize,
        ) -> Result<Self::SerializeTupleVariant, NotTable> {
            Err(NotTable)
        }
    };
}

/// Numbers (as `Value::as_f64` reads them) and the sequences of a table.
macro_rules! numbers_and_seqs {
    ($ok:ty, $num:ident, $seq:ident) => {
        fn serialize_i8(self, v: i8) -> Result<$ok, NotTable> {
            self.$num(v as f64)
        }
        fn serialize_i16(self, v: i16) -> Result<$ok, NotTable> {
            self.$num(v as f64)
        }
        fn serialize_i32(self, v: i32) -> Result<$ok, NotTable> {
            self.$num(v as f64)
        }
        fn serialize_i64(self, v: i64) -> Result<$ok, NotTable> {
            self.$num(v as f64)
        }
        fn serialize_u8(self, v: u8) -> Result<$ok, NotTable> {
            self.$num(v as f64)
        }
        fn serialize_u16(self, v: u16) -> Result<$ok, NotTable> {
            self.$num(v as f64)
        }
        fn serialize_u32(self, v: u32) -> Result<$ok, NotTable> {
            self.$num(v as f64)
        }
        fn serialize_u64(self, v: u64) -> Result<$ok, NotTable> {
            self.$num(v as f64)
        }
        fn serialize_f32(self, v: f32) -> Result<$ok, NotTable> {
            self.$num(v as f64)
        }
        fn serialize_f64(self, v: f64) -> Result<$ok, NotTable> {
            self.$num(v)
        }
        fn serialize_some<T: ?Sized + Serialize>(self, v: &T) -> Result<$ok, NotTable> {
            v.serialize(self)
        }
        fn serialize_newtype_struct<T: ?Sized + Serialize>(
            self,
            _: &'static str,
            v: &T,
        ) -> Result<$ok, NotTable> {
            v.serialize(self)
        }
        fn serialize_seq(self, _: Option<usize>) -> Result<Self::SerializeSeq, NotTable> {
            self.$seq()
        }
        fn serialize_tuple(self, _: usize) -> Result<Self::SerializeTuple, NotTable> {
            self.$seq()
        }
        fn serialize_tuple_struct(
            self,
            _: &'static str,
            _: usize,
        ) -> Result<Self::SerializeTupleStruct, NotTable> {
            self.$seq()
        }
    };
}

/// A table being packed: `w` the packed width (from the first row), `bytes` the rows'
/// little-endian f32.
struct Table {
    width: usize,
    w: Option<usize>,
    rows: usize,
    bytes: Vec<u8>,
}

struct TableSer<'a>(&'a mut Table);

impl<'a> TableSer<'a> {
    fn not_number(self, _: f64) -> Result<(), NotTable> {
        Err(NotTable)
    }
    fn rows(self) -> Result<Rows<'a>, NotTable> {
        Ok(Rows(self.0))
    }
}

impl<'a> Serializer for TableSer<'a> {
    type Ok = ();
    type Error = NotTable;
    type SerializeSeq = Rows<'a>;
    type SerializeTuple = Rows<'a>;
    type SerializeTupleStruct = Rows<'a>;
    type SerializeTupleVariant = Impossible<(), NotTable>;
    type SerializeMap = Impossible<(), NotTable>;
    type SerializeStruct = Impossible<(), NotTable>;
    type SerializeStructVariant = Impossible<(), NotTable>;
    numbers_and_seqs!((), not_number, rows);
    not_a_table!(());
}

/// The rows of a table.
struct Rows<'a>(&'a mut Table);

impl Rows<'_> {
    fn row<T: ?Sized + Serialize>(&mut self, v: &T) -> Result<(), NotTable> {
        let mut r = RowState {
            t: self.0,
            col: 0,
            first: Vec::new(),
        };
        v.serialize(RowSer(&mut r))?;
        let RowState { t, col, first } = r;
        match t.w {
            None => {
                let w = col.min(t.width);
                for x in &first[..w] {
                    push_f32(&mut t.bytes, *x);
                }
                t.w = Some(w);
            }
            Some(w) if col < w => return Err(NotTable),
            Some(_) => {}
        }
        t.rows += 1;
        Ok(())
    }
}

/// A packed number: single precision, a value past the f32 range at its edge (as
/// `pack::rows`).
fn push_f32(bytes: &mut Vec<u8>, x: f64) {
    let v = (x as f32).clamp(f32::MIN, f32::MAX);
    bytes.extend_from_slice(&v.to_le_bytes());
}

macro_rules! seq_of_rows {
    ($trait:ident, $method:ident) => {
        impl ser::$trait for Rows<'_> {
            type Ok = ();
            type Error = NotTable;
            fn $method<T: ?Sized + Serialize>(&mut self, v: &T) -> Result<(), NotTable> {
                self.row(v)
            }
            fn end(self) -> Result<(), NotTable> {
                Ok(())
            }
        }
    };
}
seq_of_rows!(SerializeSeq, serialize_element);
seq_of_rows!(SerializeTuple, serialize_element);
seq_of_rows!(SerializeTupleStruct, serialize_field);

/// One row being read: `first` holds the first row's packed columns until its length (and
/// so the packed width) is known.
struct RowState<'a> {
    t: &'a mut Table,
    col: usize,
    first: Vec<f64>,
}

struct RowSer<'a, 'b>(&'b mut RowState<'a>);

impl<'a, 'b> RowSer<'a, 'b> {
    fn not_number(self, _: f64) -> Result<(), NotTable> {
        Err(NotTable)
    }
    fn entries(self) -> Result<Entries<'a, 'b>, NotTable> {
        Ok(Entries(self.0))
    }
}

impl<'a, 'b> Serializer for RowSer<'a, 'b> {
    type Ok = ();
    type Error = NotTable;
    type SerializeSeq = Entries<'a, 'b>;
    type SerializeTuple = Entries<'a, 'b>;
    type SerializeTupleStruct = Entries<'a, 'b>;
    type SerializeTupleVariant = Impossible<(), NotTable>;
    type SerializeMap = Impossible<(), NotTable>;
    type SerializeStruct = Impossible<(), NotTable>;
    type SerializeStructVariant = Impossible<(), NotTable>;
    numbers_and_seqs!((), not_number, entries);
    not_a_table!(());
}

/// The entries of a row: numbers only (past the packed columns too, or the row is left to
/// `pack_tree`).
struct Entries<'a, 'b>(&'b mut RowState<'a>);

impl Entries<'_, '_> {
    fn entry<T: ?Sized + Serialize>(&mut self, v: &T) -> Result<(), NotTable> {
        let x = v.serialize(Number)?;
        let r = &mut *self.0;
        match r.t.w {
            None if r.col < r.t.width => r.first.push(x),
            Some(w) if r.col < w => push_f32(&mut r.t.bytes, x),
            _ => {}
        }
        r.col += 1;
        Ok(())
    }
}

macro_rules! entries {
    ($trait:ident, $method:ident) => {
        impl ser::$trait for Entries<'_, '_> {
            type Ok = ();
            type Error = NotTable;
            fn $method<T: ?Sized + Serialize>(&mut self, v: &T) -> Result<(), NotTable> {
                self.entry(v)
            }
            fn end(self) -> Result<(), NotTable> {
                Ok(())
            }
        }
    };
}
entries!(SerializeSeq, serialize_element);
entries!(SerializeTuple, serialize_element);
entries!(SerializeTupleStruct, serialize_field);

/// A number of a row.
struct Number;

impl Number {
    fn number(self, v: f64) -> Result<f64, NotTable> {
        Ok(v)
    }
    fn no_seq(self) -> Result<Impossible<f64, NotTable>, NotTable> {
        Err(NotTable)
    }
}

impl Serializer for Number {
    type Ok = f64;
    type Error = NotTable;
    type SerializeSeq = Impossible<f64, NotTable>;
    type SerializeTuple = Impossible<f64, NotTable>;
    type SerializeTupleStruct = Impossible<f64, NotTable>;
    type SerializeTupleVariant = Impossible<f64, NotTable>;
    type SerializeMap = Impossible<f64, NotTable>;
    type SerializeStruct = Impossible<f64, NotTable>;
    type SerializeStructVariant = Impossible<f64, NotTable>;
    numbers_and_seqs!(f64, number, no_seq);
    not_a_table!(f64);
}

/// The value under `shapes` when it is an array: its elements packed or plain.
struct Shapes;

impl Shapes {
    fn not_number(self, _: f64) -> Result<Value, NotTable> {
        Err(NotTable)
    }
    fn modes(self) -> Result<Modes, NotTable> {
        Ok(Modes(Vec::new()))
    }
}

impl Serializer for Shapes {
    type Ok = Value;
    type Error = NotTable;
    type SerializeSeq = Modes;
    type SerializeTuple = Modes;
    type SerializeTupleStruct = Modes;
    type SerializeTupleVariant = Impossible<Value, NotTable>;
    type SerializeMap = Impossible<Value, NotTable>;
    type SerializeStruct = Impossible<Value, NotTable>;
    type SerializeStructVariant = Impossible<Value, NotTable>;
    numbers_and_seqs!(Value, not_number, modes);
    not_a_table!(Value);
}

struct Modes(Vec<Value>);

macro_rules! modes {
    ($trait:ident, $method:ident) => {
        impl ser::$trait for Modes {
            type Ok = Value;
            type Error = NotTable;
            fn $method<T: ?Sized + Serialize>(&mut self, v: &T) -> Result<(), NotTable> {
                let m = match table(v, 3, 1) {
                    Some(p) => p,
                    None => v
                        .serialize(serde_json::value::Serializer)
                        .map_err(|_| NotTable)?,
                };
                self.0.push(m);
                Ok(())
            }
            fn end(self) -> Result<Value, NotTable> {
                Ok(Value::Array(self.0))
            }
        }
    };
}
modes!(SerializeSeq, serialize_element);
modes!(SerializeTuple, serialize_element);
modes!(SerializeTupleStruct, serialize_field);

#[path = "packer_tree.rs"]
mod tree;
pub use tree::Packer;

#[cfg(test)]
#[path = "packer_tests.rs"]
mod tests;

/// Shared by the tree builder: an object under construction.
pub(crate) type Object = Map<String, Value>;
