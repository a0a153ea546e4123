//! The one error a job file can produce: what is wrong, and where (file, line,
//! column, dotted key), so that a user can fix it without reading the source.

use std::fmt;
use std::ops::Range;
use std::path::{Path, PathBuf};

use toml::de::{DeTable, DeValue};

/// A job that cannot run, located in its file.
#[derive(Debug, Clone, PartialEq)]
pub struct JobError {
    /// The job file.
    pub file: PathBuf,
    /// 1-based line of the offending value (0 when the file could not be read).
    pub line: usize,
    /// 1-based column (in characters) of the offending value.
    pub column: usize,
    /// The dotted key of the offending value (e.g. `model.physical.m`), when known.
    pub key: Option<String>,
    /// What is wrong.
    pub message: String,
}

impl JobError {
    /// An error about the whole file (it could not be read).
    pub fn file(file: &Path, message: String) -> Self {
        Self {
            file: file.to_path_buf(),
            line: 0,
            column: 0,
            key: None,
            message,
        }
    }

    /// An error at byte `span` of `source`. Without a `key` the key is read back
    /// from the source: the `key = value` line that holds the span, prefixed by the
    /// table header above it.
    pub fn at(
        file: &Path,
        source: &str,
        span: Range<usize>,
        key: Option<String>,
        message: String,
    ) -> Self {
        let start = span.start.min(source.len());
        let before = &source[..start];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let column = source[line_start..start].chars().count() + 1;
        Self {
            file: file.to_path_buf(),
            line,
            column,
            key: key.or_else(|| key_at(source, start)),
            message,
        }
    }

    /// An error about the value of the dotted `key` (its `element` when it is an
    /// array), located by the key: at the value when the file gives it, else at the
    /// nearest table above it that the file gives, else at the file's start (a
    /// default value has no place of its own).
    pub fn at_key(
        file: &Path,
        source: &str,
        key: &str,
        element: Option<usize>,
        message: String,
    ) -> Self {
        let span = span_of(source, key, element).unwrap_or(0..0);
        Self::at(file, source, span, Some(key.to_string()), message)
    }
}

/// The span of the deepest value along `key` (then `element`) that `source` holds.
fn span_of(source: &str, key: &str, element: Option<usize>) -> Option<Range<usize>> {
    let document = DeTable::parse(source).ok()?;
    let mut table = document.get_ref();
    let mut found = None;
    let mut names = key.split('.').peekable();
    while let Some(name) = names.next() {
        let Some((_, value)) = table.iter().find(|(k, _)| k.get_ref() == name) else {
            break;
        };
        found = Some(value.span());
        match value.get_ref() {
            DeValue::Table(t) => table = t,
            DeValue::Array(list) if names.peek().is_none() => {
                return element
                    .and_then(|i| list.get(i))
                    .map(|v| v.span())
                    .or(found);
            }
            _ => break,
        }
    }
    found
}

impl fmt::Display for JobError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file.display())?;
        if self.line > 0 {
            write!(f, ":{}:{}", self.line, self.column)?;
        }
        if let Some(key) = &self.key {
            write!(f, ": key `{key}`")?;
        }
        write!(f, ": {}", self.message)
    }
}

impl std::error::Error for JobError {}

/// The bare key of a `key = value` line, if the line is one.
fn assigned_key(line: &str) -> Option<&str> {
    let (key, _) = line.split_once('=')?;
    let key = key.trim();
    let bare = |c: char| c.is_ascii_alphanumeric() || c == '_' || c == '-' || c == '.';
    (!key.is_empty() && key.chars().all(bare)).then_some(key)
}

/// The table header `[a.b]` of a line, if it is one.
fn header(line: &str) -> Option<&str> {
    let inner = line.trim().strip_prefix('[')?.split(']').next()?;
    Some(inner.trim_matches(|c| c == '[' || c == ' '))
}

/// The dotted key of the value at byte `offset`: the nearest `key = ...` line at or
/// above it (a multi-line array belongs to the line that opens it), inside the
/// nearest table header above that.
fn key_at(source: &str, offset: usize) -> Option<String> {
    let upto = &source[..source[offset..]
        .find('\n')
        .map_or(source.len(), |i| offset + i)];
    let mut lines = upto
        .lines()
        .rev()
        .map(|l| l.split('#').next().unwrap_or(""));
    let mut key = None;
    for line in lines.by_ref() {
        if let Some(table) = header(line) {
            return Some(table.to_string());
        }
        if let Some(k) = assigned_key(line) {
            key = Some(k.to_string());
            break;
        }
    }
    let key = key?;
    let table = lines.find_map(header);
    Some(match table {
        Some(t) if !t.is_empty() => format!("{t}.{key}"),
        _ => key,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn locates_line_column_and_dotted_key() {
        let src = "name = \"a\"\n[model.physical]\n# mass\nm = -50.0\n";
        let offset = src.find("-50").unwrap();
        let e = JobError::at(
            Path::new("j.toml"),
            src,
            offset..offset + 5,
            None,
            "bad".into(),
        );
        assert_eq!((e.line, e.column), (4, 5));
        assert_eq!(e.key.as_deref(), Some("model.physical.m"));
        assert_eq!(e.to_string(), "j.toml:4:5: key `model.physical.m`: bad");
    }

    #[test]
    fn a_key_is_located_at_its_value_or_its_table() {
        let src =
            "name = \"a\"\n[sweep]\nsigma = [3.4, 0.001]\n[continuation]\nrange = [-2.0, -1.0]\n";
        let path = Path::new("j.toml");
        let e = JobError::at_key(path, src, "sweep.sigma", Some(1), "bad".into());
        assert_eq!((e.line, e.column), (3, 15));
        assert_eq!(e.key.as_deref(), Some("sweep.sigma"));
        let e = JobError::at_key(path, src, "continuation.start", None, "bad".into());
        assert_eq!(e.line, 4, "the table of a default value");
        let e = JobError::at_key(path, src, "model.ro", None, "bad".into());
        assert_eq!(
            (e.line, e.column),
            (1, 1),
            "a default table: the file's start"
        );
        assert_eq!(e.key.as_deref(), Some("model.ro"));
    }

    #[test]
    fn multi_line_array_belongs_to_its_key() {
        let src = "[sweep]\nyc = [\n  1.5,\n  \"x\",\n]\n";
        let offset = src.find("\"x\"").unwrap();
        let e = JobError::at(
            Path::new("j.toml"),
            src,
            offset..offset + 3,
            None,
            "bad".into(),
        );
        assert_eq!(e.key.as_deref(), Some("sweep.yc"));
        assert_eq!(e.line, 4);
    }
}
