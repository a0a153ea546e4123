//! Malformed jobs: each gives one error naming the file, line, column and key,
//! exit code 2, and writes nothing. And `runner check` prints a job that checks
//! to itself.

mod common;

use std::path::Path;

use common::{repo, runner, scratch};

/// Writes `text` as `bad.toml`, runs it (and `check`), checks that both refuse it
/// with one error at `line` naming `key`, and returns the error.
fn rejected(name: &str, text: &str, line: usize, key: &str) -> String {
    let dir = scratch(name);
    let job = dir.join("bad.toml");
    std::fs::write(&job, text).unwrap();
    let out = dir.join("out");
    let run = runner(&[
        job.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    let stderr = String::from_utf8_lossy(&run.stderr).to_string();
    assert_eq!(run.status.code(), Some(2), "{name}: {stderr}");
    assert!(!out.exists(), "{name}: wrote {}", out.display());
    assert_eq!(stderr.lines().count(), 1, "{name}: one error, got {stderr}");
    let place = format!("bad.toml:{line}:");
    assert!(stderr.contains(&place), "{name}: no {place} in {stderr}");
    assert!(
        stderr.contains(&format!("key `{key}`")),
        "{name}: no key {key} in {stderr}"
    );
    let check = runner(&["check", job.to_str().unwrap()]);
    assert_eq!(check.status.code(), Some(2), "{name}: check");
    assert!(check.stdout.is_empty());
    assert_eq!(
        String::from_utf8_lossy(&check.stderr),
        stderr,
        "{name}: check and run give the same error"
    );
    std::fs::remove_dir_all(&dir).unwrap();
    stderr
}

#[test]
fn a_typo_in_a_key_is_rejected() {
    rejected(
        "typo",
        "name = \"t\"\n[continuation]\nparamter = \"xc\"\n",
        3,
        "continuation.paramter",
    );
}

#[test]
fn a_string_for_a_number_is_rejected() {
    rejected(
        "string",
        "name = \"t\"\n\n[model]\nsigma = \"3.4\"\n",
        4,
        "model.sigma",
    );
}

#[test]
fn a_negative_mass_is_rejected() {
    rejected(
        "mass",
        "name = \"t\"\n[model.physical]\nl = 0.5\nm = -50.0\n",
        4,
        "model.physical.m",
    );
}

#[test]
fn a_reversed_range_is_rejected() {
    rejected(
        "range",
        "name = \"t\"\n[continuation]\nparameter = \"xc\"\nrange = [-0.3, -1.8]\n",
        4,
        "continuation.range",
    );
}

#[test]
fn out_of_range_settings_are_rejected() {
    rejected(
        "zeta",
        "name = \"t\"\n[model]\nzeta = 1.5\n",
        3,
        "model.zeta",
    );
    rejected(
        "harmonics",
        "name = \"t\"\n[continuation]\nharmonics = 0\n",
        3,
        "continuation.harmonics",
    );
    rejected(
        "sweep",
        "name = \"t\"\n[sweep]\nsigma = [\n  3.4,\n  -1.0,\n]\n",
        5,
        "sweep.sigma",
    );
    rejected(
        "swept-parameter",
        "name = \"t\"\n[continuation]\nparameter = \"xc\"\n[sweep]\nxc = [-1.5]\n",
        5,
        "sweep.xc",
    );
    rejected(
        "mixed-model",
        "name = \"t\"\n[model]\nsigma = 3.4\n[model.physical]\nm = 50.0\n",
        3,
        "model.sigma",
    );
}

#[test]
fn malformed_forced_jobs_are_rejected() {
    rejected(
        "forced-in-branch-job",
        "name = \"t\"\n[forced]\nperiods = 100\n",
        2,
        "forced",
    );
    rejected(
        "no-frequency",
        "name = \"t\"\nkind = \"forced\"\n[model]\neps = 1e-5\n",
        2,
        "model.omega",
    );
    rejected(
        "foreign-start-key",
        "name = \"t\"\nkind = \"forced\"\n[model]\nomega = 2.0\n\
         [[forced.start]]\nfrom = \"cycle\"\ncycle = \"small\"\noffset = [0.0, 0.0, 0.0, 0.0]\n",
        8,
        "forced.start.offset",
    );
    rejected(
        "map-without-grid",
        "name = \"t\"\nkind = \"forced_map\"\n[model]\nomega = 2.0\n",
        2,
        "forced.grid",
    );
    rejected(
        "negative-eps",
        "name = \"t\"\nkind = \"forced\"\n[model]\nomega = 2.0\n[sweep]\neps = [1e-5, -1e-5]\n",
        6,
        "sweep.eps",
    );
    rejected(
        "unknown-lyapunov-key",
        "name = \"t\"\nkind = \"forced\"\n[model]\nomega = 2.0\n[forced.lyapunov]\nrenormalisations = 10\n",
        6,
        "forced.lyapunov.renormalisations",
    );
    rejected(
        "eps-in-branch-job",
        "name = \"t\"\n[model]\neps = 1e-5\n",
        3,
        "model.eps",
    );
}

/// A table of another kind is refused at its place, for every kind that has
/// tables of its own, naming the kinds it belongs to.
#[test]
fn a_table_of_another_kind_is_refused_at_its_place() {
    for (name, text, line, key, owners) in [
        (
            "continuation-in-stability-map",
            "name = \"t\"\nkind = \"stability_map\"\n[continuation]\nstart = -1.0\n",
            3,
            "continuation",
            "kind = \"branches\" and \"region_map\"",
        ),
        (
            "map-in-forced-map",
            "name = \"t\"\nkind = \"forced_map\"\n[model]\nomega = 2.0\n[map]\nx_count = 3\n",
            5,
            "map",
            "kind = \"stability_map\"",
        ),
        (
            "continuation-in-forced-branch",
            "name = \"t\"\nkind = \"forced_branch\"\n[model]\nomega = 2.0\n[continuation]\n",
            5,
            "continuation",
            "kind = \"branches\" and \"region_map\"",
        ),
        (
            "forced-in-region-map",
            "name = \"t\"\nkind = \"region_map\"\n[forced]\nperiods = 10\n",
            3,
            "forced",
            "kind = \"forced\", \"forced_map\" and \"forced_branch\"",
        ),
        (
            "region-map-in-branches",
            "name = \"t\"\n[region_map]\nseed_lines = 3\n",
            2,
            "region_map",
            "kind = \"region_map\"",
        ),
    ] {
        let e = rejected(name, text, line, key);
        assert!(e.contains(&format!("belongs to {owners}")), "{name}: {e}");
    }
}

#[test]
fn a_region_maps_plane_in_a_stability_maps_table_points_to_region_map() {
    for (name, kind) in [
        ("in-region-map", "region_map"),
        ("in-stability-map", "stability_map"),
    ] {
        let text = format!("name = \"t\"\nkind = \"{kind}\"\n[map]\nplane = [\"xc\", \"yc\"]\n");
        let e = rejected(name, &text, 4, "map.plane");
        assert!(e.contains("`plane` in [region_map]"), "{name}: {e}");
    }
    let e = rejected(
        "unknown-plane",
        "name = \"t\"\nkind = \"stability_map\"\n[map]\nplane = \"xc_zeta\"\n",
        4,
        "map.plane",
    );
    assert!(e.contains("xc_yc") && e.contains("s_ro"), "{e}");
}

#[test]
fn arrays_of_the_wrong_length_are_rejected() {
    let e = rejected(
        "long-range",
        "name = \"t\"\n[continuation]\nrange = [-1.8, -1.0, -0.3]\n",
        3,
        "continuation.range",
    );
    assert!(e.contains("expected an array of 2 numbers, got 3"), "{e}");
    rejected(
        "short-map-range",
        "name = \"t\"\nkind = \"stability_map\"\n[map]\nx_range = [1.0]\n",
        4,
        "map.x_range",
    );
    let e = rejected(
        "long-offset",
        "name = \"t\"\nkind = \"forced\"\n[model]\nomega = 2.0\n\
         [[forced.start]]\noffset = [0.01, 0.0, 0.0, 0.0, 0.0]\n",
        6,
        "forced.start.offset",
    );
    assert!(e.contains("expected an array of 4 numbers, got 5"), "{e}");
}

#[test]
fn a_parameter_without_a_default_range_needs_one() {
    for p in ["mu", "sigma", "zeta", "yc", "ro"] {
        let e = rejected(
            &format!("no-range-{p}"),
            &format!("name = \"t\"\n[continuation]\nparameter = \"{p}\"\nstart = 0.5\n"),
            3,
            "continuation.range",
        );
        assert!(e.contains("has no default range"), "{e}");
    }
}

#[test]
fn a_negative_count_says_what_was_given() {
    let e = rejected(
        "negative-harmonics",
        "name = \"t\"\n[continuation]\nharmonics = -3\n",
        3,
        "continuation.harmonics",
    );
    assert!(e.contains("got -3"), "{e}");
}

#[test]
fn counts_that_size_work_have_upper_bounds() {
    let e = rejected(
        "max-points",
        "name = \"t\"\n[continuation.periodic]\nmax_points = 4000000000000000000\n",
        3,
        "continuation.periodic.max_points",
    );
    assert!(e.contains("2..=100000"), "{e}");
    rejected(
        "iterations",
        "name = \"t\"\n[continuation.equilibrium]\nmax_iterations = 1000000\n",
        3,
        "continuation.equilibrium.max_iterations",
    );
    rejected(
        "cells",
        "name = \"t\"\nkind = \"stability_map\"\n[map]\nx_count = 10000\ny_count = 401\n",
        5,
        "map.y_count",
    );
    rejected(
        "max-harmonics",
        "name = \"t\"\n[continuation]\nharmonics = \"auto\"\nmax_harmonics = 65\n",
        4,
        "continuation.max_harmonics",
    );
    // The search's budget: integration time and starts are bounded.
    let e = rejected(
        "search-time",
        "name = \"t\"\n[continuation.search]\nmax_time = 1e9\n",
        3,
        "continuation.search.max_time",
    );
    assert!(e.contains("at most 1000000"), "{e}");
    rejected(
        "search-kicks",
        "name = \"t\"\n[continuation.search]\nkicks = 17\n",
        3,
        "continuation.search.kicks",
    );
}

#[test]
fn check_refuses_what_a_run_refuses_before_work() {
    // The stiffness s = sigma / ro^2 overflows: blamed on ro, the key given.
    let e = rejected(
        "tiny-ro",
        "name = \"t\"\n[model]\nro = 1e-300\n",
        3,
        "model.ro",
    );
    assert!(e.contains("task 0"), "{e}");
    let e = rejected(
        "long-name",
        &format!("name = \"{}\"\n", "n".repeat(300)),
        1,
        "name",
    );
    assert!(e.contains("at most 200"), "{e}");
    // A task whose start has no unique fixed point (three at xc = -0.7 with
    // sigma = 0.001): blamed on its swept value.
    let e = rejected(
        "non-unique-start",
        "name = \"t\"\n[continuation]\nstart = -0.7\n[sweep]\nsigma = [\n  3.4,\n  0.001,\n]\n",
        7,
        "sweep.sigma",
    );
    assert!(
        e.contains("task 1") && e.contains("no unique fixed point"),
        "{e}"
    );
    rejected(
        "cycle-start-outside-its-range",
        "name = \"t\"\nkind = \"forced\"\n[model]\nomega = 2.0\nxc = -1.0\n\
         [[forced.start]]\nfrom = \"cycle\"\ncycle = \"small\"\nrange = [-1.8, -1.2]\n",
        9,
        "forced.start.range",
    );
}

fn check(job: &Path) -> String {
    let run = runner(&["check", job.to_str().unwrap()]);
    assert_eq!(
        run.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    String::from_utf8(run.stdout).unwrap()
}

#[test]
fn check_prints_a_job_that_resolves_to_itself() {
    let dir = scratch("check");
    for name in ["xc_sweep", "yc_family", "stability_map_s_ro"] {
        let resolved = check(&repo().join(format!("jobs/{name}.toml")));
        assert!(resolved.contains("[continuation.periodic]") || resolved.contains("[map]"));
        let again = dir.join(format!("{name}.toml"));
        std::fs::write(&again, &resolved).unwrap();
        assert_eq!(check(&again), resolved, "{name}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_bad_fold_start_is_rejected_at_its_place() {
    let head = "name = \"t\"\n[continuation]\nrange = [-1.8, -0.3]\n";
    rejected(
        "fold-start-outside",
        &format!("{head}[[continuation.fold_start]]\nat = -2.0\n"),
        5,
        "continuation.fold_start.at",
    );
    rejected(
        "fold-start-no-at",
        &format!("{head}[[continuation.fold_start]]\nat = -1.0\n[[continuation.fold_start]]\ntolerance = 0.1\n"),
        6,
        "continuation.fold_start.at",
    );
    rejected(
        "fold-start-tolerance",
        &format!("{head}[[continuation.fold_start]]\nat = -1.0\ntolerance = 2.0\n"),
        6,
        "continuation.fold_start.tolerance",
    );
    rejected(
        "fold-start-typo",
        &format!("{head}[[continuation.fold_start]]\nat = -1.0\nside = 1\n"),
        6,
        "continuation.fold_start.side",
    );
    rejected(
        "fold-start-region-map",
        "name = \"m\"\nkind = \"region_map\"\n[[continuation.fold_start]]\nat = -1.0\n",
        3,
        "continuation.fold_start",
    );
}
