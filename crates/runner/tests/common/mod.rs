//! Helpers shared by the runner's integration tests: the built binary, the
//! repository's files, scratch folders, CSV reading, and the direct time
//! integration that checks a cycle at yc = 1.4.

#![allow(dead_code)]

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use continuation::family::SystemFamily;
use continuation::integrate::{Dopri5, Dopri5Work};
use joint_model::family::{Coordinates, JointFamily, Parameter};
use joint_model::NormalizedParams;

/// The repository root (the job files the tests run are its `jobs/`).
pub fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// A file of the tests' own, under `crates/runner/tests/`.
pub fn own(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join(path)
}

/// A fresh, empty scratch folder for one test, removed first if left over.
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("runner-test-{}-{name}", std::process::id()));
    if dir.exists() {
        std::fs::remove_dir_all(&dir).expect("remove old scratch folder");
    }
    std::fs::create_dir_all(&dir).expect("create scratch folder");
    dir
}

/// Runs the built `runner` with `args`.
pub fn runner(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_runner"))
        .args(args)
        .output()
        .expect("the runner binary starts")
}

/// Runs the built `runner` on `job` into `out` with `--quiet` and `--threads`,
/// and asserts that it succeeds.
pub fn run_ok(job: &Path, out: &Path, threads: &str) {
    let r = runner(&[
        job.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--threads",
        threads,
        "--quiet",
    ]);
    assert_eq!(
        r.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&r.stderr)
    );
}

/// A CSV file as its header and rows of strings.
pub struct Csv {
    pub header: Vec<String>,
    pub rows: Vec<Vec<String>>,
}

impl Csv {
    /// Reads `path`.
    pub fn read(path: &Path) -> Self {
        let mut reader = csv::Reader::from_path(path).expect("the table exists");
        let header = reader
            .headers()
            .expect("a header")
            .iter()
            .map(String::from)
            .collect();
        let rows = reader
            .records()
            .map(|r| r.expect("a row").iter().map(String::from).collect())
            .collect();
        Self { header, rows }
    }

    /// The index of column `name`.
    pub fn column(&self, name: &str) -> usize {
        self.header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("no column {name} in {:?}", self.header))
    }

    /// The rows whose column `name` equals `value`.
    pub fn rows_where(&self, name: &str, value: &str) -> Vec<&Vec<String>> {
        let c = self.column(name);
        self.rows.iter().filter(|r| r[c] == value).collect()
    }

    /// Column `name` of `row` as a number.
    pub fn number(&self, row: &[String], name: &str) -> f64 {
        let v = &row[self.column(name)];
        v.parse()
            .unwrap_or_else(|_| panic!("{name} = {v:?} is not a number"))
    }
    /// Of a map's crossings.csv: the `xc` of the crossings of the line
    /// `yc = line` by the curves whose column `name` is `value`, in order.
    pub fn crossings_at(&self, name: &str, value: &str, line: f64) -> Vec<f64> {
        let mut xs: Vec<f64> = self
            .rows_where(name, value)
            .iter()
            .filter(|r| self.number(r, "yc") == line)
            .map(|r| self.number(r, "xc"))
            .collect();
        xs.sort_by(f64::total_cmp);
        xs
    }
}

/// The CSV tables of a result folder, by file name, with their bytes.
pub fn tables(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "csv"))
        .map(|p| {
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                std::fs::read(&p).unwrap(),
            )
        })
        .collect()
}

/// Where the large-cycle fold curve of the (xc, yc) plane crosses the line
/// yc = 1.4 of the reference set (located on that curve,
/// `continuation::codim2::CycleFoldCurve`, traced down from the fold of the
/// yc = 2 branch at n = 5: independent of any branch along the line).
pub const FOLDS_YC_1_4: [f64; 2] = [-1.097_679_578_8, -0.581_811_599_7];

/// The frequency and radius R1 of the motion at `xc` (yc = 1.4) by direct
/// integration from `start` (relative coordinates): 3000 time units, then 60
/// more sampled every 1e-3; the period from the first and last
/// maxima of u1 (parabolic interpolation on the samples), the radius from the
/// extreme samples.
pub fn integrated(xc: f64, start: &[f64]) -> (f64, f64) {
    let params = NormalizedParams::reference().with_tool(xc, 1.4);
    let family = JointFamily {
        base: params,
        parameter: Parameter::Xc,
        coordinates: Coordinates::Relative,
    };
    let sys = family.system(xc).unwrap();
    let field = sys.first_order().unwrap();
    let ro = params.ro;
    let solver = Dopri5 {
        rtol: 1e-11,
        atol: 1e-11 * ro,
        max_steps: 10_000_000,
        ..Dopri5::default()
    };
    let mut work = Dopri5Work::new(4);
    let mut x = start.to_vec();
    solver
        .integrate(&field, 0.0, &mut x, 3000.0, &mut work)
        .unwrap();
    let dt = 1e-3;
    let times: Vec<f64> = (0..=60_000).map(|k| 3000.0 + k as f64 * dt).collect();
    let mut u1 = Vec::with_capacity(times.len());
    solver
        .integrate_dense(
            &field,
            3000.0,
            &mut x,
            3060.0,
            &times,
            |_, s| u1.push(s[0]),
            &mut work,
        )
        .unwrap();
    let maxima: Vec<f64> = (1..u1.len() - 1)
        .filter(|&k| u1[k] > u1[k - 1] && u1[k] >= u1[k + 1])
        .map(|k| {
            let (a, b, c) = (u1[k - 1], u1[k], u1[k + 1]);
            times[k] + 0.5 * dt * (a - c) / (a - 2.0 * b + c)
        })
        .collect();
    let period = (maxima[maxima.len() - 1] - maxima[0]) / (maxima.len() - 1) as f64;
    let (lo, hi) = u1
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
            (l.min(*v), h.max(*v))
        });
    (std::f64::consts::TAU / period, 0.5 * (hi - lo))
}
