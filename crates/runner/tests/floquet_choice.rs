//! `floquet = "gauss_legendre"` on the xc study against the default (DOP853)
//! monodromy: two integrators of the variational equation, one fixed-step
//! collocation and one adaptive, must give the same stability at every point of
//! the cycle branch, the same special points, and the folds to 1e-9.

mod common;

use common::{repo, run_ok, scratch, Csv};

fn special(out: &std::path::Path) -> Vec<(String, f64)> {
    let t = Csv::read(&out.join("special_points.csv"));
    let (kind, parameter) = (t.column("kind"), t.column("parameter"));
    t.rows
        .iter()
        .map(|r| (r[kind].clone(), r[parameter].parse().unwrap()))
        .collect()
}

fn stability(out: &std::path::Path) -> Vec<String> {
    let t = Csv::read(&out.join("cycles.csv"));
    let stable = t.column("stable");
    t.rows.iter().map(|r| r[stable].clone()).collect()
}

#[test]
fn gauss_legendre_monodromy_gives_the_default_s_verdicts_and_folds() {
    let dir = scratch("floquet_choice");
    let text = std::fs::read_to_string(repo().join("jobs/xc_sweep.toml")).unwrap();
    assert!(text.contains("floquet = \"monodromy\""));
    let job = dir.join("gauss.toml");
    std::fs::write(
        &job,
        text.replace("floquet = \"monodromy\"", "floquet = \"gauss_legendre\""),
    )
    .unwrap();
    let (default, gauss) = (dir.join("default"), dir.join("gauss"));
    run_ok(&repo().join("jobs/xc_sweep.toml"), &default, "2");
    run_ok(&job, &gauss, "2");

    assert_eq!(stability(&default), stability(&gauss));
    let (a, b) = (special(&default), special(&gauss));
    assert_eq!(
        a.iter().map(|s| &s.0).collect::<Vec<_>>(),
        b.iter().map(|s| &s.0).collect::<Vec<_>>()
    );
    assert_eq!(a.iter().filter(|s| s.0 == "fold").count(), 3, "{a:?}");
    for (x, y) in a.iter().zip(&b) {
        let tolerance = if x.0 == "fold" { 1e-9 } else { 1e-7 };
        assert!((x.1 - y.1).abs() < tolerance, "{}: {} vs {}", x.0, x.1, y.1);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
