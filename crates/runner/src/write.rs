//! Files: values formatted as CSV text (here and only here), and files written
//! into a run's staging folder (see [`crate::folder`]: readers never see it until
//! it is complete).

use std::fmt::{self, Write as _};
use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::Path;

use serde::Serialize;

use crate::tables::{Cell, Table};

/// Appends a number as written: shortest round-trip digits, in exponent form
/// outside `[1e-4, 1e9)`.
fn number(v: f64, out: &mut String) -> fmt::Result {
    if v == 0.0 || !v.is_finite() || (1e-4..1e9).contains(&v.abs()) {
        write!(out, "{v}")
    } else {
        write!(out, "{v:e}")
    }
}

/// Appends the text of `cell` to `out` (one buffer for every cell of a table:
/// no allocation per value).
fn format(cell: &Cell, out: &mut String) -> fmt::Result {
    match cell {
        Cell::Int(i) => write!(out, "{i}")?,
        Cell::Float(v) => number(*v, out)?,
        Cell::Bool(b) => write!(out, "{b}")?,
        Cell::Text(s) => out.push_str(s),
        Cell::Empty => {}
        Cell::Polar(values) => {
            for (k, (m, a)) in values.iter().enumerate() {
                if k > 0 {
                    out.push(' ');
                }
                number(*m, out)?;
                out.push('@');
                number(*a, out)?;
            }
        }
        Cell::Details(pairs) => {
            for (k, (key, v)) in pairs.iter().enumerate() {
                if k > 0 {
                    out.push_str("; ");
                }
                out.push_str(key);
                out.push('=');
                format(v, out)?;
            }
        }
    }
    Ok(())
}

/// Writes `dir/name` (inside a staging folder, so no one reads it half-written).
fn file(
    dir: &Path,
    name: &str,
    write: impl FnOnce(&mut BufWriter<File>) -> io::Result<()>,
) -> io::Result<()> {
    let mut out = BufWriter::new(File::create(dir.join(name))?);
    write(&mut out)?;
    out.flush()
}

/// The CSV text of `rows` (without a header): what a task's part holds for one
/// table. The CSV of a table is its header's text followed by the rows' texts
/// of its tasks in task order, since every record is formatted on its own.
pub fn rows(rows: &[Vec<Cell>]) -> io::Result<Vec<u8>> {
    let mut csv = csv::Writer::from_writer(Vec::new());
    let mut field = String::new();
    for row in rows {
        for cell in row {
            field.clear();
            format(cell, &mut field).map_err(io::Error::other)?;
            csv.write_field(&field)?;
        }
        csv.write_record(None::<&[u8]>)?;
    }
    csv.into_inner().map_err(|e| e.into_error())
}

/// The CSV text of `table`'s header line.
pub fn header(table: &Table) -> io::Result<Vec<u8>> {
    let mut csv = csv::Writer::from_writer(Vec::new());
    csv.write_record(&table.header)?;
    csv.into_inner().map_err(|e| e.into_error())
}

/// Writes `data` to `dir/name` (a figure, a table).
pub fn bytes(dir: &Path, name: &str, data: &[u8]) -> io::Result<()> {
    file(dir, name, |out| out.write_all(data))
}

/// Writes `value` as pretty JSON to `dir/name`.
pub fn json(dir: &Path, name: &str, value: &impl Serialize) -> io::Result<()> {
    file(dir, name, |out| {
        serde_json::to_writer_pretty(&mut *out, value)?;
        out.write_all(b"\n")
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_round_trip_and_stay_readable() {
        let text = |v: f64| {
            let mut s = String::new();
            number(v, &mut s).unwrap();
            s
        };
        for v in [6.4e-5, -1.5569127267, 1e-12, 3.4e20, 0.0, 1.0 / 3.0] {
            assert_eq!(text(v).parse::<f64>().unwrap(), v);
        }
        assert_eq!(text(6.4e-5), "6.4e-5");
        assert_eq!(text(-1.5), "-1.5");
        assert_eq!(text(f64::NAN), "NaN");
    }
}
