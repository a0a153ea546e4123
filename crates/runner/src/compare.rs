//! `runner compare RESULT_DIR GOLDEN`: every golden quantity of a new run against
//! a golden file (or another result folder), one row each with the golden value,
//! the new one, their difference and a verdict: `ok`, `moved` (a number beyond its
//! tolerance, or a different label), `appeared` (only in the new run) or
//! `vanished` (only in the golden). Tolerances come from the golden file (see
//! [`crate::golden`]), overridden by `--tolerance`.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::path::Path;
use std::process::ExitCode;

use crate::golden::{Golden, TaskGolden, Values};

/// The verdict of one compared value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    Ok,
    Moved,
    Appeared,
    Vanished,
}

impl Verdict {
    fn name(self) -> &'static str {
        match self {
            Verdict::Ok => "ok",
            Verdict::Moved => "moved",
            Verdict::Appeared => "appeared",
            Verdict::Vanished => "vanished",
        }
    }
}

/// One compared value: task, quantity, index within the quantity's list.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    pub task: usize,
    pub quantity: String,
    pub index: usize,
    pub golden: String,
    pub new: String,
    /// new - golden, for numbers present on both sides.
    pub difference: Option<f64>,
    /// The tolerance used, for numbers.
    pub tolerance: Option<f64>,
    pub verdict: Verdict,
}

/// Tolerances given on the command line: one for every quantity, and per name.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Overrides {
    pub all: Option<f64>,
    pub by_name: BTreeMap<String, f64>,
}

impl Overrides {
    /// Parses `--tolerance` values: `X` (every quantity) or `NAME=X`.
    pub fn parse(args: &[String]) -> Result<Self, String> {
        let mut o = Self::default();
        for a in args {
            let (name, value) = match a.split_once('=') {
                Some((n, v)) => (Some(n.trim()), v),
                None => (None, a.as_str()),
            };
            let x: f64 = value
                .trim()
                .parse()
                .ok()
                .filter(|x: &f64| x.is_finite() && *x >= 0.0)
                .ok_or_else(|| {
                    format!("--tolerance {a}: not a finite number >= 0 (use X or NAME=X)")
                })?;
            match name {
                Some(n) => {
                    o.by_name.insert(n.to_owned(), x);
                }
                None => o.all = Some(x),
            }
        }
        Ok(o)
    }

    fn of(&self, name: &str, golden: &Golden, new: &Golden) -> f64 {
        self.by_name
            .get(name)
            .copied()
            .or(self.all)
            .or_else(|| golden.tolerance.get(name).copied())
            .or_else(|| new.tolerance.get(name).copied())
            .unwrap_or(0.0)
    }
}

/// Compares `new` with `golden`, task by task (matched by id) and quantity by
/// quantity, element by element in order.
pub fn compare(new: &Golden, golden: &Golden, overrides: &Overrides) -> Vec<Row> {
    let ids: BTreeSet<usize> = new
        .tasks
        .iter()
        .chain(&golden.tasks)
        .map(|t| t.id)
        .collect();
    let empty = |id| TaskGolden {
        id,
        values: BTreeMap::new(),
        quantities: BTreeMap::new(),
    };
    let mut rows = Vec::new();
    for id in ids {
        let find = |g: &Golden| g.tasks.iter().find(|t| t.id == id).cloned();
        let (n, g) = (
            find(new).unwrap_or(empty(id)),
            find(golden).unwrap_or(empty(id)),
        );
        let names: BTreeSet<&String> = n.values.keys().chain(g.values.keys()).collect();
        for name in names {
            let side = |t: &TaskGolden| t.values.get(name).map(|v| vec![*v]).unwrap_or_default();
            numbers(
                &mut rows,
                id,
                &format!("values.{name}"),
                &side(&g),
                &side(&n),
                0.0,
            );
        }
        let names: BTreeSet<&String> = n.quantities.keys().chain(g.quantities.keys()).collect();
        for name in names {
            let (gv, nv) = (g.quantities.get(name), n.quantities.get(name));
            let labelled = |v: Option<&Values>| matches!(v, Some(Values::Labels(_)));
            if labelled(gv) || labelled(nv) {
                // Compared as labels when either side is: numbers (an empty list
                // reads back as numbers) as their text.
                labels(&mut rows, id, name, &as_labels(gv), &as_labels(nv));
            } else {
                let as_numbers = |v: Option<&Values>| match v {
                    Some(Values::Numbers(x)) => x.clone(),
                    _ => Vec::new(),
                };
                let tol = overrides.of(name, golden, new);
                numbers(&mut rows, id, name, &as_numbers(gv), &as_numbers(nv), tol);
            }
        }
    }
    rows
}

/// A quantity's values as labels (numbers as their text; none when absent).
fn as_labels(v: Option<&Values>) -> Vec<String> {
    match v {
        Some(Values::Labels(x)) => x.clone(),
        Some(Values::Numbers(x)) => x.iter().map(|n| n.to_string()).collect(),
        None => Vec::new(),
    }
}

fn numbers(
    rows: &mut Vec<Row>,
    task: usize,
    quantity: &str,
    golden: &[f64],
    new: &[f64],
    tol: f64,
) {
    for i in 0..golden.len().max(new.len()) {
        let (g, n) = (golden.get(i).copied(), new.get(i).copied());
        let (difference, verdict) = match (g, n) {
            (Some(g), Some(n)) if g.is_nan() && n.is_nan() => (None, Verdict::Ok),
            (Some(g), Some(n)) => {
                let d = n - g;
                (
                    Some(d),
                    if d.abs() <= tol {
                        Verdict::Ok
                    } else {
                        Verdict::Moved
                    },
                )
            }
            (Some(_), None) => (None, Verdict::Vanished),
            _ => (None, Verdict::Appeared),
        };
        let show = |x: Option<f64>| x.map_or(String::new(), |x| format!("{x}"));
        rows.push(Row {
            task,
            quantity: quantity.to_owned(),
            index: i,
            golden: show(g),
            new: show(n),
            difference,
            tolerance: Some(tol),
            verdict,
        });
    }
}

fn labels(rows: &mut Vec<Row>, task: usize, quantity: &str, golden: &[String], new: &[String]) {
    for i in 0..golden.len().max(new.len()) {
        let (g, n) = (golden.get(i), new.get(i));
        let verdict = match (g, n) {
            (Some(g), Some(n)) if g == n => Verdict::Ok,
            (Some(_), Some(_)) => Verdict::Moved,
            (Some(_), None) => Verdict::Vanished,
            _ => Verdict::Appeared,
        };
        rows.push(Row {
            task,
            quantity: quantity.to_owned(),
            index: i,
            golden: g.cloned().unwrap_or_default(),
            new: n.cloned().unwrap_or_default(),
            difference: None,
            tolerance: None,
            verdict,
        });
    }
}

/// `runner compare DIR GOLDEN [--tolerance X]`: prints the table; exit 0 when
/// every row is `ok`, 1 otherwise, 2 when an input cannot be read or the jobs'
/// kinds differ.
pub fn main(dir: &Path, golden: &Path, tolerance: &[String]) -> ExitCode {
    let bad = |why: String| {
        eprintln!("error: {why}");
        ExitCode::from(2)
    };
    let overrides = match Overrides::parse(tolerance) {
        Ok(o) => o,
        Err(why) => return bad(why),
    };
    let (new, old) = match (Golden::load(dir), Golden::load(golden)) {
        (Ok(n), Ok(o)) => (n, o),
        (Err(e), _) | (_, Err(e)) => return bad(e.to_string()),
    };
    if new.kind != old.kind {
        return bad(format!(
            "{} is a `{}` job, {} a `{}` one: nothing to compare",
            dir.display(),
            new.kind,
            golden.display(),
            old.kind
        ));
    }
    let rows = compare(&new, &old, &overrides);
    print!("{}", table(&rows));
    if rows.iter().all(|r| r.verdict == Verdict::Ok) {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}

/// The rows as an aligned text table with a closing count of each verdict.
pub fn table(rows: &[Row]) -> String {
    let head = [
        "task",
        "quantity",
        "#",
        "golden",
        "new",
        "difference",
        "tolerance",
        "verdict",
    ];
    let cells: Vec<[String; 8]> = rows
        .iter()
        .map(|r| {
            let e = |x: Option<f64>| x.map_or(String::new(), |x| format!("{x:.3e}"));
            [
                r.task.to_string(),
                r.quantity.clone(),
                r.index.to_string(),
                r.golden.clone(),
                r.new.clone(),
                e(r.difference),
                e(r.tolerance),
                r.verdict.name().to_owned(),
            ]
        })
        .collect();
    let mut width = head.map(str::len);
    for c in &cells {
        for (w, s) in width.iter_mut().zip(c) {
            *w = (*w).max(s.chars().count());
        }
    }
    let mut out = String::new();
    let line = |out: &mut String, c: &[&str]| {
        let padded: Vec<String> = c
            .iter()
            .zip(&width)
            .map(|(s, w)| format!("{s:<w$}"))
            .collect();
        let _ = writeln!(out, "{}", padded.join("  ").trim_end());
    };
    line(&mut out, &head);
    for c in &cells {
        line(&mut out, &c.each_ref().map(String::as_str));
    }
    let count = |v: Verdict| rows.iter().filter(|r| r.verdict == v).count();
    let _ = writeln!(
        out,
        "{} compared: {} ok, {} moved, {} appeared, {} vanished",
        rows.len(),
        count(Verdict::Ok),
        count(Verdict::Moved),
        count(Verdict::Appeared),
        count(Verdict::Vanished)
    );
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn golden(fold: Vec<f64>, region: &[&str]) -> Golden {
        Golden {
            job: "j".into(),
            kind: "branches".into(),
            tolerance: [("fold".to_string(), 1e-4)].into(),
            tasks: vec![TaskGolden {
                id: 0,
                values: BTreeMap::new(),
                quantities: [
                    ("fold".to_string(), Values::Numbers(fold)),
                    (
                        "region".to_string(),
                        Values::Labels(region.iter().map(|s| s.to_string()).collect()),
                    ),
                ]
                .into(),
            }],
        }
    }

    fn verdicts(rows: &[Row]) -> Vec<(&str, usize, Verdict)> {
        rows.iter()
            .map(|r| (r.quantity.as_str(), r.index, r.verdict))
            .collect()
    }

    #[test]
    fn moved_appeared_and_vanished_values_are_named() {
        let old = golden(vec![-1.5, -0.5], &["I", "II"]);
        let same = golden(vec![-1.50005, -0.5], &["I", "II"]);
        let rows = compare(&same, &old, &Overrides::default());
        assert!(rows.iter().all(|r| r.verdict == Verdict::Ok), "{rows:?}");
        let new = golden(vec![-1.5002, -0.5, -0.2], &["I"]);
        let rows = compare(&new, &old, &Overrides::default());
        assert_eq!(
            verdicts(&rows),
            [
                ("fold", 0, Verdict::Moved),
                ("fold", 1, Verdict::Ok),
                ("fold", 2, Verdict::Appeared),
                ("region", 0, Verdict::Ok),
                ("region", 1, Verdict::Vanished),
            ]
        );
        // A looser tolerance for folds lets the moved one pass.
        let loose = Overrides::parse(&["fold=1e-3".into()]).unwrap();
        assert_eq!(compare(&new, &old, &loose)[0].verdict, Verdict::Ok);
        let text = table(&rows);
        assert!(
            text.ends_with("5 compared: 2 ok, 1 moved, 1 appeared, 1 vanished\n"),
            "{text}"
        );
    }

    #[test]
    fn tolerances_parse_or_say_why_not() {
        let o = Overrides::parse(&["1e-5".into(), "hopf = 2e-6".into()]).unwrap();
        assert_eq!(o.all, Some(1e-5));
        assert_eq!(o.by_name["hopf"], 2e-6);
        assert!(Overrides::parse(&["fold=x".into()]).is_err());
        assert!(Overrides::parse(&["-1".into()]).is_err());
        assert!(Overrides::parse(&["nan".into()]).is_err());
    }
}
