//! A cycle branch started from a given fold (`[[continuation.fold_start]]`) on
//! the line yc = 1.4 of the reference set, with the search off: the line has no
//! Hopf point, so without the fold start the task has no cycle at all. Given
//! only where the large-cycle fold curve of the (xc, yc) plane crosses the line
//! (`FOLDS_YC_1_4`, located on that curve: independent of the line's branches),
//! the start settles a kick onto the stable cycle next to it by time
//! integration and continues it: the branch locates the fold to 1e-6, and the
//! cycle it started from agrees with a direct integration of the joint's
//! equations. A fold start where the line has no fold is reported as a
//! failure naming it, and the task's tables are written all the same.

mod common;

use common::{integrated, repo, runner, scratch, Csv, FOLDS_YC_1_4 as FOLDS};

fn manifest(out: &std::path::Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(out.join("manifest.json")).unwrap()).unwrap()
}

#[test]
fn a_branch_from_a_given_fold_locates_it_and_its_stable_cycle_is_the_integrated_one() {
    let dir = scratch("fold-start");
    let out = dir.join("out");
    common::run_ok(&repo().join("jobs/fold_start_yc_1_4.toml"), &out, "1");
    let manifest = manifest(&out);
    let special = Csv::read(&out.join("special_points.csv"));
    let regions = Csv::read(&out.join("regions.csv"));
    std::fs::remove_dir_all(&dir).unwrap();

    let task = &manifest["tasks"][0];
    assert_eq!(task["status"], "ok", "{task}");
    assert!(task.get("search").is_none());
    let start = &task["fold_starts"][0];
    let fold = start["fold"].as_f64().unwrap();
    assert!((fold - FOLDS[0]).abs() < 1e-6, "{fold} vs {}", FOLDS[0]);

    // Both folds of the isola are on the branch (the second was not given).
    let kind = special.column("kind");
    assert!(special.rows.iter().all(|r| r[kind] != "hopf"));
    let folds: Vec<f64> = special
        .rows
        .iter()
        .filter(|r| r[kind] == "fold")
        .map(|r| special.number(r, "parameter"))
        .collect();
    for f in FOLDS {
        assert!(
            folds.iter().any(|g| (g - f).abs() < 1e-6),
            "{f} not in {folds:?}"
        );
    }

    // The cycle the start settled on, against direct integration at a tighter
    // tolerance from the same kick (the HB truncation error at n = 5 is about
    // 2e-4 in R1 and 4e-5 in the frequency; see hard_excitation.rs).
    let searched = start["searched"].as_array().unwrap();
    let last = searched.last().unwrap();
    let xc = last["value"].as_f64().unwrap();
    assert!((xc - FOLDS[0]).abs() <= start["tolerance"].as_f64().unwrap());
    let cycle = &last["cycles"][0];
    assert_eq!(cycle["stable"], true, "{cycle}");
    let k = cycle["starts"][0].as_u64().unwrap() as usize;
    let kick: Vec<f64> = start["starts"][k]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    let (omega, r1) = integrated(xc, &kick);
    let hb_omega = cycle["frequency"].as_f64().unwrap();
    let hb_r1 = cycle["radii"][0].as_f64().unwrap();
    assert!(
        (hb_omega - omega).abs() < 1e-4 * omega,
        "{hb_omega} vs {omega}"
    );
    assert!((hb_r1 - r1).abs() < 1e-3 * r1, "{hb_r1} vs {r1}");

    // The regions count the branch: a stable cycle beside the stable fixed
    // point between the folds.
    let stable = regions.column("stable_cycles");
    let hard: Vec<(f64, f64)> = regions
        .rows
        .iter()
        .filter(|r| r[stable] != "0")
        .map(|r| (regions.number(r, "start"), regions.number(r, "end")))
        .collect();
    let first = hard.iter().map(|h| h.0).fold(f64::INFINITY, f64::min);
    let last = hard.iter().map(|h| h.1).fold(f64::NEG_INFINITY, f64::max);
    assert!(
        (first - FOLDS[0]).abs() < 1e-6 && (last - FOLDS[1]).abs() < 1e-6,
        "{hard:?}"
    );
}

#[test]
fn a_fold_start_where_there_is_no_fold_is_reported_and_the_job_goes_on() {
    let dir = scratch("fold-start-none");
    let job = dir.join("none.toml");
    // xc = -1.5 lies outside the isola: every kick comes to rest.
    std::fs::write(
        &job,
        "name = \"none\"\n[model]\nyc = 1.4\n[continuation]\nrange = [-1.8, -0.3]\n\
         [[continuation.fold_start]]\nat = -1.5\ntolerance = 0.02\n",
    )
    .unwrap();
    let out = dir.join("out");
    let run = runner(&[
        job.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--threads",
        "1",
        "--quiet",
    ]);
    let stderr = String::from_utf8_lossy(&run.stderr).to_string();
    assert_eq!(run.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("fold start at xc = -1.5"), "{stderr}");
    let manifest = manifest(&out);
    let equilibria = Csv::read(&out.join("equilibria.csv"));
    std::fs::remove_dir_all(&dir).unwrap();

    let task = &manifest["tasks"][0];
    assert_eq!(task["status"], "failed");
    let failures = task["failures"].as_array().unwrap();
    assert_eq!(failures.len(), 1, "{failures:?}");
    assert_eq!(failures[0]["stage"], "fold start at xc = -1.5");
    let message = failures[0]["message"].as_str().unwrap();
    assert!(message.contains("no stable cycle settled"), "{message}");
    let start = &task["fold_starts"][0];
    assert!(start.get("fold").is_none(), "{start}");
    let searched = start["searched"].as_array().unwrap();
    assert_eq!(searched.len(), 6, "{start}");
    assert!(searched.iter().all(|v| v["attractors"]
        .as_array()
        .unwrap()
        .iter()
        .all(|a| a == "rest")));
    // The rest of the task stands: the equilibria over the whole range.
    assert!(equilibria.rows.len() > 10);
}
