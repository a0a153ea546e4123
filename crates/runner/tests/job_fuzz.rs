//! Generated job files against the binary's promises (jobs/README.md): whatever a
//! job file says, the process ends by itself with exit code 0, 1 or 2 (never a
//! signal, never a panic's 101); exit 2 writes nothing; exit 0 or 1 leaves a folder
//! whose `manifest.json` lists files that are there (with their sizes and SHA-256
//! when the manifest gives them); and `runner check` refuses exactly the jobs that
//! a run refuses.
//!
//! The jobs come from the documented schema, every kind, with admissible values
//! mostly and inadmissible ones sometimes (out of range, of the wrong type or
//! length, reversed ranges, huge counts), keys left out at random, and small ranges
//! and point budgets so that each run is quick. The seed is fixed; the case count
//! is `RUNNER_PROPTEST_CASES` (default [`DEFAULT_CASES`], what fits CI's budget).

mod common;

use std::path::Path;
use std::process::{Command, ExitStatus, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestCaseError, TestRunner};
use sha2::{Digest, Sha256};

use common::scratch;

/// Cases run by default (CI: 54 s measured on 2 cores at load 11); more on
/// demand by `RUNNER_PROPTEST_CASES`.
const DEFAULT_CASES: u32 = 1000;
/// A run longer than this has run without bound (the jobs are tiny).
const RUN_LIMIT: Duration = Duration::from_secs(120);

/// One line of a job file: its table header (`""` at the top, `[[...]]#i` for
/// the i-th table of an array), key and value as TOML text.
type Line = (String, String, String);
type Lines = Vec<Line>;

/// The job file of `lines`: top-level keys, then each table in first-seen order.
fn render(lines: &[Line]) -> String {
    let mut tables: Vec<&str> = Vec::new();
    for (t, _, _) in lines {
        if !tables.contains(&t.as_str()) {
            tables.push(t);
        }
    }
    tables.sort_by_key(|t| !t.is_empty());
    let mut text = String::new();
    for table in tables {
        if !table.is_empty() {
            let header = table.split('#').next().unwrap_or(table);
            text.push_str(&format!("\n{header}\n"));
        }
        for (_, k, v) in lines.iter().filter(|(t, _, _)| t == table) {
            text.push_str(&format!("{k} = {v}\n"));
        }
    }
    text
}

/// A key present with probability `p`.
fn key(table: &str, name: &str, value: BoxedStrategy<String>, p: f64) -> BoxedStrategy<Lines> {
    let (table, name) = (table.to_string(), name.to_string());
    let value = if p < 1.0 {
        prop::option::weighted(p, value).boxed()
    } else {
        value.prop_map(Some).boxed()
    };
    value
        .prop_map(move |v| {
            v.map(|v| vec![(table.clone(), name.clone(), v)])
                .unwrap_or_default()
        })
        .boxed()
}

fn all(parts: Vec<BoxedStrategy<Lines>>) -> BoxedStrategy<Lines> {
    parts.prop_map(|v| v.concat()).boxed()
}

fn float(v: f64) -> String {
    format!("{v:?}")
}

/// Numbers no key admits, or only some do.
fn bad_number() -> BoxedStrategy<String> {
    prop::sample::select(vec![
        "nan", "inf", "-inf", "0.0", "-1.0", "1e300", "1e-300", "\"1\"", "[1.0]", "true",
    ])
    .prop_map(String::from)
    .boxed()
}

/// A number in `lo..hi` mostly, an inadmissible one sometimes.
fn real(lo: f64, hi: f64) -> BoxedStrategy<String> {
    prop_oneof![40 => (lo..hi).prop_map(float), 1 => bad_number()].boxed()
}

/// A count in `lo..=hi` mostly, an inadmissible or huge one sometimes.
fn count(lo: u64, hi: u64) -> BoxedStrategy<String> {
    let bad = prop::sample::select(vec![
        "0",
        "-3",
        "1",
        "1000000000",
        "4000000000000000000",
        "1.5",
        "\"x\"",
    ])
    .prop_map(String::from);
    prop_oneof![40 => (lo..=hi).prop_map(|n| n.to_string()), 1 => bad].boxed()
}

/// One of `options` (quoted) mostly, an unknown one sometimes.
fn choice(options: &[&'static str]) -> BoxedStrategy<String> {
    let good = prop::sample::select(options.to_vec()).prop_map(|o| format!("\"{o}\""));
    prop_oneof![40 => good, 1 => Just("\"bogus\"".to_string())].boxed()
}

/// `[lo, hi]` with `lo` in `lo_range` and width in `width`; sometimes reversed,
/// empty, or of the wrong length.
fn pair(lo_range: (f64, f64), width: (f64, f64)) -> BoxedStrategy<String> {
    (lo_range.0..lo_range.1, width.0..width.1, 0..40_u8)
        .prop_map(|(lo, w, bad)| pair_text(lo, lo + w, bad))
        .boxed()
}

/// `[lo, hi]`, or for `bad` in 0..4 reversed, short, long or empty.
fn pair_text(lo: f64, hi: f64, bad: u8) -> String {
    match bad {
        0 => format!("[{}, {}]", float(hi), float(lo)),
        1 => format!("[{}]", float(lo)),
        2 => format!("[{}, {}, {}]", float(lo), float(hi), float(2.0 * hi - lo)),
        3 => format!("[{}, {}]", float(lo), float(lo)),
        _ => format!("[{}, {}]", float(lo), float(hi)),
    }
}

/// A state or offset of four numbers; sometimes three or five.
fn quad(scale: f64) -> BoxedStrategy<String> {
    (prop::collection::vec(-scale..scale, 3..=5), 0..8_u8)
        .prop_map(|(v, right)| {
            let v = if right > 1 { &v[..v.len().min(4)] } else { &v };
            let v: Vec<String> = v.iter().map(|x| float(*x)).collect();
            format!("[{}]", v.join(", "))
        })
        .boxed()
}

/// A parameter, the interval of its lower range end and of a range's width.
type Span = (&'static str, (f64, f64), (f64, f64));

/// The parameters of a continuation or a sweep: a quick admissible span of each.
const SPANS: [Span; 8] = [
    ("xc", (-2.2, -0.4), (0.05, 0.6)),
    ("yc", (1.5, 2.8), (0.05, 0.5)),
    ("sigma", (1.0, 6.0), (0.1, 2.0)),
    ("zeta", (0.02, 0.15), (0.01, 0.05)),
    ("mu", (0.2, 0.8), (0.05, 0.3)),
    ("fx", (0.1, 0.5), (0.02, 0.2)),
    ("fy", (0.2, 0.6), (0.02, 0.2)),
    ("ro", (2e-5, 1e-4), (1e-5, 5e-5)),
];

fn model(forced: bool) -> BoxedStrategy<Lines> {
    let t = "[model]";
    let sigma = prop_oneof![5 => real(0.5, 8.0), 1 => Just("0.001".to_string())].boxed();
    let mut keys = vec![
        key(t, "sigma", sigma, 0.3),
        key(t, "mu", real(0.1, 1.0), 0.2),
        key(t, "fx", real(0.0, 0.6), 0.2),
        key(t, "fy", real(0.2, 0.6), 0.2),
        key(t, "xc", real(-1.9, -0.4), if forced { 0.7 } else { 0.1 }),
        key(t, "yc", real(1.5, 3.0), 0.3),
        key(t, "zeta", real(0.02, 0.2), 0.2),
        key(t, "ro", real(1e-5, 1e-4), 0.2),
    ];
    if forced {
        keys.push(key(t, "omega", real(1.5, 2.5), 0.95));
        keys.push(key(t, "eps", real(0.0, 2e-5), 0.8));
    }
    let physical = all(vec![
        key("[model.physical]", "m", real(10.0, 100.0), 0.5),
        key("[model.physical]", "r", real(5e-6, 3e-5), 0.5),
        key("[model.physical]", "xc", real(-0.45, -0.1), 0.5),
    ]);
    prop_oneof![8 => all(keys), 1 => physical].boxed()
}

fn steps(table: &str, max_points: u64, periodic: bool) -> BoxedStrategy<Lines> {
    let mut keys = vec![
        key(table, "max_points", count(2, max_points), 0.95),
        key(table, "initial_step", real(0.005, 0.05), 0.1),
        key(table, "min_step", real(1e-9, 1e-4), 0.1),
        key(table, "max_step", real(0.01, 0.1), 0.2),
        key(table, "tolerance", real(1e-11, 1e-6), 0.05),
        key(table, "max_iterations", count(1, 20), 0.1),
        key(table, "target_iterations", count(1, 8), 0.05),
        key(table, "max_angle", real(0.05, 1.0), 0.05),
    ];
    if periodic {
        keys.push(key(table, "start_amplitude", real(0.001, 0.1), 0.05));
    }
    all(keys)
}

/// `[continuation]` along one parameter, with a range suited to it.
fn continuation() -> BoxedStrategy<Lines> {
    let t = "[continuation]";
    let along = prop_oneof![6 => Just(0_usize), 3 => 1..SPANS.len()];
    let place = along.prop_flat_map(move |i| {
        let (name, lo, width) = SPANS[i];
        (
            prop::bool::weighted(0.8),
            prop::option::weighted(0.85, (lo.0..lo.1, width.0..width.1, 0..40_u8)),
            prop::option::weighted(0.2, 0.0..1.0_f64),
        )
            .prop_map(move |(named, range, start)| {
                let mut lines = Lines::new();
                let mut line = |k: &str, v: String| lines.push((t.into(), k.into(), v));
                if named {
                    line("parameter", format!("\"{name}\""));
                }
                if let Some((lo, w, bad)) = range {
                    line("range", pair_text(lo, lo + w, bad));
                    if let Some(f) = start {
                        line("start", float(lo + f * w));
                    }
                }
                lines
            })
    });
    let harmonics = prop_oneof![
        10 => count(1, 7),
        1 => Just("\"auto\"".to_string()),
    ]
    .boxed();
    all(vec![
        place.boxed(),
        key(t, "harmonics", harmonics, 0.7),
        key(t, "max_harmonics", count(5, 7), 0.9),
        key(
            t,
            "floquet",
            choice(&["monodromy", "hill", "koopman_hill", "gauss_legendre"]),
            0.4,
        ),
        key(t, "phase", choice(&["b11", "integral"]), 0.3),
        key(t, "lambda_tolerance", real(1e-9, 1e-4), 0.1),
        key(t, "return_tolerance", real(1e-4, 1e-1), 0.1),
        key(t, "auto_tolerance", real(1e-5, 1e-2), 0.1),
        steps("[continuation.equilibrium]", 300, false),
        steps("[continuation.periodic]", 40, true),
    ])
}

fn stability_map() -> BoxedStrategy<Lines> {
    let t = "[map]";
    prop_oneof![
        all(vec![
            key(t, "plane", Just("\"xc_yc\"".to_string()).boxed(), 0.5),
            key(t, "x_range", pair((-3.0, 0.0), (0.5, 3.0)), 0.5),
            key(t, "y_range", pair((-3.0, 0.0), (0.5, 3.0)), 0.5),
            key(t, "x_count", count(2, 30), 0.95),
            key(t, "y_count", count(2, 30), 0.95),
        ]),
        all(vec![
            key(t, "plane", choice(&["s_ro"]), 1.0),
            key(t, "x_range", pair((1e8, 1e9), (1e8, 3e9)), 0.5),
            key(t, "y_range", pair((1e-6, 5e-5), (1e-5, 1e-4)), 0.5),
            key(t, "x_count", count(2, 30), 0.95),
            key(t, "y_count", count(2, 30), 0.95),
        ]),
    ]
    .boxed()
}

/// One `[[forced.start]]` table, the `i`-th.
fn forced_start(i: usize) -> BoxedStrategy<Lines> {
    let t = format!("[[forced.start]]#{i}");
    let t = t.as_str();
    prop_oneof![
        all(vec![
            key(t, "from", Just("\"fixed_point\"".to_string()).boxed(), 0.5),
            key(t, "offset", quad(0.05), 0.5),
        ]),
        all(vec![
            key(t, "from", Just("\"state\"".to_string()).boxed(), 1.0),
            key(t, "state", quad(1e-4), 0.95),
        ]),
        all(vec![
            key(t, "from", Just("\"cycle\"".to_string()).boxed(), 1.0),
            key(t, "cycle", choice(&["small", "large"]), 0.95),
            key(t, "range", pair((-1.9, -1.5), (0.3, 1.5)), 0.9),
            key(t, "harmonics", count(1, 5), 0.9),
            key(t, "phase", real(0.0, 1.0), 0.3),
        ]),
    ]
    .boxed()
}

/// `[forced]` and its tables, with budgets of tens of periods.
fn forced(kind: &str) -> BoxedStrategy<Lines> {
    let t = "[forced]";
    let mut keys = vec![
        key(t, "transient_periods", count(0, 20), 0.95),
        key(t, "periods", count(2, 30), 0.95),
        key(t, "samples_per_period", count(4, 16), 0.9),
        key(t, "rtol", real(1e-9, 1e-5), 0.3),
        key(t, "timeseries_periods", count(0, 30), 0.2),
        key(t, "max_steps", count(1, 1_000_000), 0.05),
        key("[forced.lyapunov]", "exponents", count(1, 4), 0.3),
        key("[forced.lyapunov]", "settle", count(0, 10), 0.95),
        key("[forced.lyapunov]", "renormalizations", count(2, 30), 0.9),
        key("[forced.lyapunov]", "blocks", count(2, 5), 0.6),
        key("[forced.classify]", "max_period", count(1, 16), 0.3),
        key(
            "[forced.classify]",
            "recurrence_tolerance",
            real(1e-7, 1e-3),
            0.1,
        ),
        key("[forced.classify]", "max_curves", count(1, 4), 0.1),
        key(
            "[forced.section]",
            "component",
            choice(&["u1", "u2", "v1", "v2"]),
            0.2,
        ),
        key("[forced.spectrum]", "peaks", count(0, 8), 0.1),
        (0..3_usize)
            .prop_flat_map(|n| (0..n).map(forced_start).collect::<Vec<_>>())
            .prop_map(|v| v.concat())
            .boxed(),
    ];
    match kind {
        "forced_map" => keys.extend([
            key(
                "[forced.grid.omega]",
                "range",
                pair((1.5, 2.0), (0.1, 0.5)),
                0.9,
            ),
            key("[forced.grid.omega]", "count", count(2, 3), 0.9),
            key(
                "[forced.grid.eps]",
                "range",
                pair((0.0, 1e-5), (1e-6, 1e-5)),
                0.3,
            ),
            key("[forced.grid.eps]", "count", count(2, 3), 0.3),
            key("[forced.grid]", "section_points", count(0, 30), 0.2),
        ]),
        "forced_branch" => keys.extend([
            // A range that holds the model's value, mostly.
            prop_oneof![
                Just(("eps", (0.0, 5e-6), (2e-5, 4e-5))),
                Just(("omega", (1.2, 1.5), (1.0, 1.5))),
            ]
            .prop_flat_map(|(p, lo, w)| {
                all(vec![
                    key("[forced.branch]", "parameter", choice(&[p]), 0.95),
                    key("[forced.branch]", "range", pair(lo, w), 0.9),
                ])
            })
            .boxed(),
            key("[forced.branch]", "harmonics", count(1, 7), 0.5),
            key("[forced.branch.steps]", "max_points", count(2, 30), 0.95),
        ]),
        _ => {}
    }
    all(keys)
}

/// `[sweep]`: one or two parameters of 1 to 3 values, sometimes none.
fn sweep(forced: bool) -> BoxedStrategy<Lines> {
    let one = (0..SPANS.len(), prop::collection::vec(0.0..1.0_f64, 0..=3)).prop_map(
        move |(i, fractions)| {
            let (name, lo, w) = SPANS[i];
            let values: Vec<String> = fractions
                .iter()
                .map(|f| float(lo.0 + f * (lo.1 - lo.0 + w.1)))
                .collect();
            vec![(
                "[sweep]".to_string(),
                name.to_string(),
                format!("[{}]", values.join(", ")),
            )]
        },
    );
    let mut options = vec![one.clone().boxed(), one.boxed()];
    if forced {
        options.push(key(
            "[sweep]",
            "omega",
            Just("[1.6, 2.2]".to_string()).boxed(),
            1.0,
        ));
    }
    let indices: Vec<usize> = (0..options.len()).collect();
    prop::option::weighted(0.3, prop::sample::subsequence(indices, 1..=2))
        .prop_flat_map(move |pick| {
            let chosen: Vec<_> = pick
                .unwrap_or_default()
                .into_iter()
                .map(|i| options[i].clone())
                .collect();
            all(chosen)
        })
        .prop_map(|mut lines: Lines| {
            // Two picks of the same key: keep the first.
            let mut seen = Vec::new();
            lines.retain(|(_, k, _)| {
                let fresh = !seen.contains(k);
                seen.push(k.clone());
                fresh
            });
            lines
        })
        .boxed()
}

fn output(kind: &str) -> BoxedStrategy<Lines> {
    let tables: &[&str] = match kind {
        "branches" => &["equilibria", "cycles", "special_points", "regions"],
        "stability_map" => &["stability_map", "boundaries"],
        "forced_map" => &["classification", "poincare"],
        "forced_branch" => &["cycles", "special_points"],
        _ => &[
            "timeseries",
            "poincare",
            "spectrum",
            "peaks",
            "classification",
            "lyapunov",
        ],
    };
    let list = prop::sample::subsequence(tables.to_vec(), 0..=tables.len())
        .prop_map(|t| {
            let t: Vec<String> = t.iter().map(|t| format!("\"{t}\"")).collect();
            format!("[{}]", t.join(", "))
        })
        .boxed();
    all(vec![
        key("[output]", "tables", list, 0.2),
        // Figures are slow to draw: mostly off.
        key(
            "[output]",
            "plots",
            prop_oneof![6 => Just("false".to_string()), 1 => Just("true".to_string())].boxed(),
            1.0,
        ),
    ])
}

/// A whole job file of any kind.
fn job() -> BoxedStrategy<String> {
    let kinds = vec![
        "branches",
        "branches",
        "branches",
        "stability_map",
        "forced",
        "forced",
        "forced_map",
        "forced_branch",
    ];
    let name = prop_oneof![
        20 => Just("\"fuzz\"".to_string()),
        1 => prop::sample::select(vec!["\"\"", "\"a/b\"", "\".x\"", "3"]).prop_map(String::from),
        1 => Just(format!("\"{}\"", "n".repeat(300))),
    ]
    .boxed();
    (
        prop::sample::select(kinds),
        name,
        prop::bool::weighted(0.02),
    )
        .prop_flat_map(|(kind, name, typo)| {
            let forced_kind = kind.starts_with("forced");
            let mut parts = vec![
                Just(vec![(String::new(), "name".to_string(), name)]).boxed(),
                key("", "kind", Just(format!("\"{kind}\"")).boxed(), 0.9),
                model(forced_kind),
                sweep(forced_kind),
                output(kind),
            ];
            parts.push(match kind {
                "branches" => continuation(),
                "stability_map" => stability_map(),
                k => forced(k),
            });
            if typo {
                parts.push(Just(vec![("[model]".into(), "sigmaa".into(), "3.4".into())]).boxed());
            }
            all(parts)
        })
        .prop_map(|lines| render(&lines))
        .boxed()
}

/// Runs the binary with `args`; fails the case if it runs past [`RUN_LIMIT`].
fn run(args: &[&str]) -> Result<ExitStatus, TestCaseError> {
    let mut child = Command::new(env!("CARGO_BIN_EXE_runner"))
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .map_err(|e| TestCaseError::fail(format!("cannot start the runner: {e}")))?;
    let started = Instant::now();
    loop {
        if let Some(status) = child
            .try_wait()
            .map_err(|e| TestCaseError::fail(e.to_string()))?
        {
            return Ok(status);
        }
        if started.elapsed() > RUN_LIMIT {
            let _ = child.kill();
            let _ = child.wait();
            return Err(TestCaseError::fail(format!(
                "ran for more than {RUN_LIMIT:?}"
            )));
        }
        std::thread::sleep(Duration::from_millis(2));
    }
}

/// The exit code, or a failure naming the signal that ended the process.
fn code(status: ExitStatus) -> Result<i32, TestCaseError> {
    use std::os::unix::process::ExitStatusExt;
    match (status.code(), status.signal()) {
        (Some(c), _) => Ok(c),
        (None, Some(s)) => Err(TestCaseError::fail(format!("killed by signal {s}"))),
        (None, None) => Err(TestCaseError::fail("no exit code")),
    }
}

/// The output folder of a run that exited 0 or 1: a manifest, and every file it
/// lists there, with the size and SHA-256 it gives.
fn complete(out: &Path) -> Result<(), TestCaseError> {
    let text = std::fs::read_to_string(out.join("manifest.json"))
        .map_err(|e| TestCaseError::fail(format!("no manifest.json: {e}")))?;
    let manifest: serde_json::Value = serde_json::from_str(&text)
        .map_err(|e| TestCaseError::fail(format!("manifest.json is not JSON: {e}")))?;
    let Some(files) = manifest.get("files").and_then(|f| f.as_array()) else {
        return Ok(());
    };
    for entry in files {
        let name = ["path", "name", "file"]
            .iter()
            .find_map(|k| entry.get(*k).and_then(|v| v.as_str()))
            .ok_or_else(|| TestCaseError::fail(format!("a file entry without a name: {entry}")))?;
        let bytes = std::fs::read(out.join(name))
            .map_err(|e| TestCaseError::fail(format!("listed {name} is missing: {e}")))?;
        if let Some(size) = ["size", "bytes"]
            .iter()
            .find_map(|k| entry.get(*k).and_then(|v| v.as_u64()))
        {
            prop_assert_eq!(size, bytes.len() as u64, "size of {}", name);
        }
        if let Some(hash) = entry.get("sha256").and_then(|v| v.as_str()) {
            let actual: String = Sha256::digest(&bytes)
                .iter()
                .map(|b| format!("{b:02x}"))
                .collect();
            prop_assert_eq!(hash.to_lowercase(), actual, "SHA-256 of {}", name);
        }
    }
    Ok(())
}

/// One job: run it and check it against the promises above; its exit code.
fn case(dir: &Path, text: &str, threads: &str) -> Result<i32, TestCaseError> {
    let job = dir.join("job.toml");
    let out = dir.join("out");
    if out.exists() {
        std::fs::remove_dir_all(&out).map_err(|e| TestCaseError::fail(e.to_string()))?;
    }
    std::fs::write(&job, text).map_err(|e| TestCaseError::fail(e.to_string()))?;
    let job = job.to_str().unwrap_or_default();
    let ran = code(run(&[
        job,
        "--out",
        out.to_str().unwrap_or_default(),
        "--quiet",
        "--threads",
        threads,
    ])?)?;
    prop_assert!(matches!(ran, 0..=2), "exit code {}", ran);
    if ran == 2 {
        prop_assert!(!out.exists(), "exit 2 wrote {}", out.display());
    } else {
        complete(&out)?;
    }
    let checked = code(run(&["check", job])?)?;
    prop_assert_eq!(
        checked == 2,
        ran == 2,
        "check exits {} where the run exits {}",
        checked,
        ran
    );
    Ok(ran)
}

#[test]
fn generated_jobs_keep_the_exit_code_and_output_promises() {
    let cases = std::env::var("RUNNER_PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(DEFAULT_CASES);
    let config = Config {
        cases,
        rng_seed: RngSeed::Fixed(9),
        failure_persistence: None,
        max_shrink_iters: 32,
        ..Config::default()
    };
    let dir = scratch("fuzz");
    let mut runner = TestRunner::new(config);
    let codes: [AtomicUsize; 3] = Default::default();
    let result = runner.run(&(job(), prop::bool::ANY), |(text, two)| {
        case(&dir, &text, if two { "2" } else { "1" })
            .map(|c| {
                codes[c as usize].fetch_add(1, Ordering::Relaxed);
            })
            .map_err(|e| TestCaseError::fail(format!("{e}\n--- job.toml ---\n{text}")))
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    let [ok, failed, refused] = codes.map(|c| c.into_inner());
    eprintln!("{cases} jobs: {ok} exit 0, {failed} exit 1, {refused} exit 2");
    // The generator must reach the numerics, not only the checks.
    assert!(
        ok + failed >= refused / 2,
        "too few jobs ran: {ok} + {failed} of {cases}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Admissible jobs that once killed the process: the fixed point stops
/// being unique inside the range (near xc = -0.7 with sigma = 0.001), which the
/// equilibrium branch walks into. Each ends as a run, exit 0 or 1, with its
/// folder; none panics. Short periodic branches: the equilibria are what matter.
#[test]
fn jobs_that_walk_into_a_non_unique_fixed_point_end_as_runs() {
    let dir = scratch("non-unique");
    let jobs = [
        "name = \"s\"\n[model]\nsigma = 0.001\n",
        "name = \"y\"\n[model]\nsigma = 0.001\n[continuation]\nparameter = \"yc\"\nrange = [1.0, 3.0]\nstart = 2.0\n",
        "name = \"w\"\n[sweep]\nsigma = [3.4, 0.001]\n",
    ];
    for text in jobs {
        let budget = "[continuation.periodic]\nmax_points = 20\n[output]\nplots = false\n";
        match case(&dir, &format!("{text}{budget}"), "2") {
            Ok(code) => assert!(code < 2, "refused:\n{text}"),
            Err(e) => panic!("{e}\n--- job.toml ---\n{text}"),
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
