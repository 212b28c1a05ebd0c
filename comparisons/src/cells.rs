//! The cell formats of the report's CSV files, defined once: a row of a
//! table is a `#[derive(Serialize)]` struct whose field names are the
//! header and whose fields are these cells (or strings and integers). A
//! field may itself be such a struct (the columns every section shares,
//! [`SettingCells`]): its fields stand in its place ([`header`]).

use crate::families::Family;
use crate::output::num;
use serde::ser::{self, Impossible, SerializeStruct};
use serde::{Serialize, Serializer};
use std::fmt;

/// The columns naming a setting: `family`, `setting` (its label), `knobs`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SettingCells {
    /// [`Family::family`].
    pub family: &'static str,
    /// [`Family::label`].
    pub setting: String,
    /// [`Family::knobs`].
    pub knobs: String,
}

impl SettingCells {
    /// The cells of `setting`.
    #[must_use]
    pub fn of(setting: &dyn Family) -> Self {
        let d = setting.describe();
        Self { family: d.family, setting: d.label, knobs: d.knobs }
    }
}

/// A number written with [`num`]'s 10 significant digits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Num(pub f64);

impl Serialize for Num {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&num(self.0))
    }
}

/// A number with `N` decimals (`{:.N$}`), as a printed table gives it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fixed<const N: usize>(pub f64);

impl<const N: usize> Serialize for Fixed<N> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&format!("{:.N$}", self.0))
    }
}

/// A number, or a word where there is none (`n/a`, `never`, an error's text).
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A number, written as [`Num`].
    Num(f64),
    /// A word in place of the number.
    Text(String),
}

impl Value {
    /// `x`, or `word` when there is none.
    #[must_use]
    pub fn or(x: Option<f64>, word: &str) -> Self {
        x.map_or_else(|| Self::Text(word.into()), Self::Num)
    }

    /// `x`, or `n/a`.
    #[must_use]
    pub fn or_na(x: Option<f64>) -> Self {
        Self::or(x, "n/a")
    }

    /// The number, if there is one.
    #[must_use]
    pub fn num(&self) -> Option<f64> {
        match self {
            Self::Num(x) => Some(*x),
            Self::Text(_) => None,
        }
    }
}

impl Serialize for Value {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Self::Num(x) => Num(*x).serialize(s),
            Self::Text(t) => s.serialize_str(t),
        }
    }
}

/// Why a value is not a table row: only a struct of cells (and structs of
/// cells) has a header.
#[derive(Debug)]
pub struct NotARow(String);

impl fmt::Display for NotARow {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "not a table row: {}", self.0)
    }
}

impl std::error::Error for NotARow {}

impl ser::Error for NotARow {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        Self(msg.to_string())
    }
}

/// The CSV header of `row`: its field names, in order, with a nested
/// struct's field names in place of the field holding it (`csv` writes a
/// nested struct's cells in place, but cannot name them).
///
/// # Errors
/// [`NotARow`] when `row` is not a struct, or holds a sequence or a map.
pub fn header<R: Serialize>(row: &R) -> Result<Vec<&'static str>, NotARow> {
    let mut names = Names { out: Vec::new(), field: None };
    row.serialize(&mut names)?;
    Ok(names.out)
}

/// The field names met so far, and the field being serialised.
struct Names {
    out: Vec<&'static str>,
    field: Option<&'static str>,
}

impl Names {
    /// A cell: the name of the field holding it.
    fn cell(&mut self) -> Result<(), NotARow> {
        let name = self.field.ok_or_else(|| NotARow("a cell outside a struct".into()))?;
        self.out.push(name);
        Ok(())
    }
}

/// Serializer methods of values that are one cell.
macro_rules! cells {
    ($($method:ident($($t:ty),*)),* $(,)?) => {
        $(fn $method(self, $(_: $t),*) -> Result<(), NotARow> {
            self.cell()
        })*
    };
}

/// Serializer methods of values that hold more than one cell but are not
/// structs: not a row.
macro_rules! refused {
    ($($method:ident($($t:ty),*) -> $kind:ident: $what:literal),* $(,)?) => {
        $(fn $method(self, $(_: $t),*) -> Result<Self::$kind, NotARow> {
            Err(NotARow($what.into()))
        })*
    };
}

impl Serializer for &mut Names {
    type Ok = ();
    type Error = NotARow;
    type SerializeSeq = Impossible<(), NotARow>;
    type SerializeTuple = Impossible<(), NotARow>;
    type SerializeTupleStruct = Impossible<(), NotARow>;
    type SerializeTupleVariant = Impossible<(), NotARow>;
    type SerializeMap = Impossible<(), NotARow>;
    type SerializeStruct = Self;
    type SerializeStructVariant = Impossible<(), NotARow>;

    cells!(
        serialize_bool(bool),
        serialize_i8(i8),
        serialize_i16(i16),
        serialize_i32(i32),
        serialize_i64(i64),
        serialize_u8(u8),
        serialize_u16(u16),
        serialize_u32(u32),
        serialize_u64(u64),
        serialize_f32(f32),
        serialize_f64(f64),
        serialize_char(char),
        serialize_str(&str),
        serialize_bytes(&[u8]),
        serialize_none(),
        serialize_unit(),
        serialize_unit_struct(&'static str),
        serialize_unit_variant(&'static str, u32, &'static str),
    );

    fn serialize_some<T: ?Sized + Serialize>(self, value: &T) -> Result<(), NotARow> {
        value.serialize(self)
    }

    fn serialize_newtype_struct<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        value: &T,
    ) -> Result<(), NotARow> {
        value.serialize(self)
    }

    fn serialize_newtype_variant<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: &T,
    ) -> Result<(), NotARow> {
        self.cell()
    }

    refused!(
        serialize_seq(Option<usize>) -> SerializeSeq: "a sequence",
        serialize_tuple(usize) -> SerializeTuple: "a tuple",
        serialize_tuple_struct(&'static str, usize) -> SerializeTupleStruct: "a tuple struct",
        serialize_tuple_variant(&'static str, u32, &'static str, usize) -> SerializeTupleVariant: "a tuple variant",
        serialize_map(Option<usize>) -> SerializeMap: "a map",
        serialize_struct_variant(&'static str, u32, &'static str, usize) -> SerializeStructVariant: "a struct variant",
    );

    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Self, NotARow> {
        Ok(self)
    }
}

impl SerializeStruct for &mut Names {
    type Ok = ();
    type Error = NotARow;

    fn serialize_field<T: ?Sized + Serialize>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<(), NotARow> {
        let outer = self.field.replace(key);
        value.serialize(&mut **self)?;
        self.field = outer;
        Ok(())
    }

    fn end(self) -> Result<(), NotARow> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Serialize)]
    struct Row {
        a: Num,
        b: Value,
        c: Value,
        n: usize,
    }

    #[test]
    fn cells_write_the_formats_of_num() {
        let mut w = csv::Writer::from_writer(Vec::new());
        w.serialize(Row { a: Num(0.1), b: Value::or_na(None), c: Value::Num(2.5e-12), n: 3 }).unwrap();
        let text = String::from_utf8(w.into_inner().unwrap()).unwrap();
        assert_eq!(text, format!("a,b,c,n\n{},n/a,{},3\n", num(0.1), num(2.5e-12)));
    }

    #[derive(Serialize)]
    struct Nested {
        first: usize,
        setting: SettingCells,
        #[serde(skip)]
        _hidden: usize,
        last: Option<Num>,
    }

    #[test]
    fn a_nested_struct_names_its_own_columns() {
        let setting = SettingCells { family: "f", setting: "s".into(), knobs: "k=1".into() };
        let row = Nested { first: 1, setting, _hidden: 0, last: None };
        assert_eq!(header(&row).unwrap(), ["first", "family", "setting", "knobs", "last"]);
        assert!(header(&1.0).is_err());
        assert!(header(&(1, 2)).is_err());
    }
}
