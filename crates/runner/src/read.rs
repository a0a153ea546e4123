//! The tables read back from their CSV files, for the figures: a run draws its
//! figures from exactly the bytes of its tables, so a run, a resumed run and a
//! merge of shards draw the same figures. Each cell's kind is read from its
//! text: empty, an integer, a number (also `NaN`, `inf`), `true`/`false`, else
//! text.

use std::path::Path;

use crate::job::resolved::TableName;
use crate::tables::{Cell, Table};

fn cell(text: &str) -> Cell {
    if text.is_empty() {
        Cell::Empty
    } else if let Ok(i) = text.parse::<i64>() {
        Cell::Int(i)
    } else if let Ok(v) = text.parse::<f64>() {
        Cell::Float(v)
    } else {
        match text {
            "true" => Cell::Bool(true),
            "false" => Cell::Bool(false),
            _ => Cell::Text(text.to_string()),
        }
    }
}

/// Reads the table `name` from `dir/<name>.csv`.
pub fn table(dir: &Path, name: TableName) -> csv::Result<Table> {
    let mut reader = csv::Reader::from_path(dir.join(format!("{}.csv", name.name())))?;
    let header = reader.headers()?.iter().map(String::from).collect();
    let rows = reader
        .records()
        .map(|r| r.map(|r| r.iter().map(cell).collect()))
        .collect::<csv::Result<_>>()?;
    Ok(Table { name, header, rows })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_read_back_as_what_the_figures_ask_for() {
        assert_eq!(cell(""), Cell::Empty);
        assert_eq!(cell("3"), Cell::Int(3));
        assert_eq!(cell("-1.5e-5"), Cell::Float(-1.5e-5));
        assert!(matches!(cell("NaN"), Cell::Float(v) if v.is_nan()));
        assert_eq!(cell("true"), Cell::Bool(true));
        assert_eq!(cell("stroboscopic"), Cell::Text("stroboscopic".into()));
        assert_eq!(
            cell("reason=max_points"),
            Cell::Text("reason=max_points".into())
        );
    }
}
