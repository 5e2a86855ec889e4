//! Data CSV files: typed cells written through the `csv` crate, numbers at full precision (the
//! shortest text that reads back to the same `f64`), enums spelt as in the JSON outputs,
//! absent values as empty cells. Headers follow one convention, `name_unit` in snake case
//! (`max_lateral_m`, `peak_rudder_moment_nm`, `worn_volume_cm3`); dimensionless quantities
//! carry no unit. The rounded tables for reading are [`super::table::Table`]'s.

use super::CliError;
use serde::{Serialize, Serializer};

/// One cell of a data row.
#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    /// A number, written at full precision.
    Num(f64),
    /// A count or an index.
    Int(u64),
    /// A name or an enum value.
    Text(String),
    /// A flag, written `true` / `false`.
    Bool(bool),
    /// No value (an empty cell).
    Empty,
}

impl Serialize for Cell {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Self::Num(v) => s.serialize_f64(*v),
            Self::Int(v) => s.serialize_u64(*v),
            Self::Text(v) => s.serialize_str(v),
            Self::Bool(v) => s.serialize_bool(*v),
            Self::Empty => s.serialize_none(),
        }
    }
}

impl From<f64> for Cell {
    fn from(v: f64) -> Self {
        Self::Num(v)
    }
}

impl From<Option<f64>> for Cell {
    fn from(v: Option<f64>) -> Self {
        v.map_or(Self::Empty, Self::Num)
    }
}

impl From<u64> for Cell {
    fn from(v: u64) -> Self {
        Self::Int(v)
    }
}

impl From<usize> for Cell {
    fn from(v: usize) -> Self {
        Self::Int(v as u64)
    }
}

impl From<bool> for Cell {
    fn from(v: bool) -> Self {
        Self::Bool(v)
    }
}

impl From<&str> for Cell {
    fn from(v: &str) -> Self {
        Self::Text(v.to_owned())
    }
}

impl From<String> for Cell {
    fn from(v: String) -> Self {
        Self::Text(v)
    }
}

/// The name serde gives `value` (a unit enum variant), as in the JSON outputs
/// (`taxi-speed`, not `TaxiSpeed`).
pub fn enum_name(value: &impl Serialize) -> Cell {
    match serde_json::to_value(value) {
        Ok(serde_json::Value::String(s)) => Cell::Text(s),
        _ => Cell::Empty,
    }
}

/// A data table: a header and rows of typed cells, one per column.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct DataTable {
    header: Vec<String>,
    rows: Vec<Vec<Cell>>,
}

impl DataTable {
    /// An empty table with the given column names.
    pub fn new<S: Into<String>>(header: impl IntoIterator<Item = S>) -> Self {
        Self {
            header: header.into_iter().map(Into::into).collect(),
            rows: Vec::new(),
        }
    }

    /// Appends one row.
    pub fn push<C: Into<Cell>>(&mut self, row: impl IntoIterator<Item = C>) {
        self.rows.push(row.into_iter().map(Into::into).collect());
    }

    /// The CSV text: the header line, then one line per row.
    pub fn to_csv(&self) -> Result<String, CliError> {
        let failed = |e: &dyn std::fmt::Display| CliError::failed(format!("CSV output: {e}"));
        let mut w = csv::WriterBuilder::new()
            .has_headers(false)
            .from_writer(Vec::new());
        w.write_record(&self.header).map_err(|e| failed(&e))?;
        for row in &self.rows {
            if row.len() != self.header.len() {
                return Err(failed(&format!(
                    "a row has {} cells for {} columns",
                    row.len(),
                    self.header.len()
                )));
            }
            w.serialize(row).map_err(|e| failed(&e))?;
        }
        let bytes = w.into_inner().map_err(|e| failed(&e))?;
        String::from_utf8(bytes).map_err(|e| failed(&e))
    }
}
