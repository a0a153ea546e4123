//! Cycles that no Hopf point gives birth to, on a real case of the model: the
//! line yc = 1.4 of the reference set (`jobs/hard_excitation_yc_1_4.toml`) lies
//! below the Hopf curve's lowest point (yc = 1.59013), so the fixed point has no
//! Hopf point along xc, but the large-cycle fold curve of the (xc, yc) plane
//! crosses it twice, at xc = -1.0976796 and -0.5818116 (located on that curve,
//! `continuation::codim2::CycleFoldCurve`, traced down from the fold of the yc = 2
//! branch at n = 5: an independent computation). Between them a large stable
//! cycle coexists with the stable fixed point: hard excitation.
//!
//! Checked: the search finds the cycle; it agrees with a direct time integration
//! of the joint's equations from a kick (period and radius R1); the branch
//! continued from it folds where the fold curve crosses the line; and
//! `regions.csv` reports the stable cycle beside the stable fixed point.

mod common;

use common::{integrated, repo, run_ok, scratch, Csv, FOLDS_YC_1_4 as FOLDS};

#[test]
fn the_search_finds_the_stable_cycle_that_no_hopf_point_gives_birth_to() {
    let dir = scratch("hard-excitation");
    let out = dir.join("out");
    run_ok(&repo().join("jobs/hard_excitation_yc_1_4.toml"), &out, "2");
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("manifest.json")).unwrap()).unwrap();
    let special = Csv::read(&out.join("special_points.csv"));
    let regions = Csv::read(&out.join("regions.csv"));
    std::fs::remove_dir_all(&dir).unwrap();

    // No Hopf point on the line.
    let kind = special.column("kind");
    assert!(special.rows.iter().all(|r| r[kind] != "hopf"));

    // The search at xc = -1.05 and -0.75 (inside the folds) finds one stable
    // cycle each, and at -1.65, -1.35, -0.45 (outside) none.
    let search = &manifest["tasks"][0]["search"];
    let found = search["found"].as_array().unwrap();
    let mut checked = 0;
    for v in found {
        let xc = v["value"].as_f64().unwrap();
        let cycles = v["cycles"].as_array().unwrap();
        let inside = FOLDS[0] < xc && xc < FOLDS[1];
        assert_eq!(cycles.len(), usize::from(inside), "{v}");
        for c in cycles {
            assert_eq!(c["stable"], true, "{c}");
            // Against direct integration. The HB cycle (n = 5) carries the
            // truncation error of the series, measured here at 2.1e-4 in R1 and
            // 4e-5 in the frequency (at both values); the integration's own error
            // (rtol 1e-11, maxima of u1 on a 1e-3 grid refined by a parabola,
            // extremes of the samples within 1e-6 of R1) is far below.
            // From the first kick the search saw settle on it (the manifest's
            // state), integrated again at a tighter tolerance.
            let k = c["starts"][0].as_u64().unwrap() as usize;
            let start: Vec<f64> = search["starts"][k]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect();
            let (omega, r1) = integrated(xc, &start);
            let hb_omega = c["frequency"].as_f64().unwrap();
            let hb_r1 = c["radii"][0].as_f64().unwrap();
            assert!(
                (hb_omega - omega).abs() < 1e-4 * omega,
                "{hb_omega} vs {omega}"
            );
            assert!((hb_r1 - r1).abs() < 1e-3 * r1, "{hb_r1} vs {r1}");
            // The integrated period of the search itself.
            let period = c["integrated_period"].as_f64().unwrap();
            assert!((period * omega / std::f64::consts::TAU - 1.0).abs() < 1e-6);
            checked += 1;
        }
    }
    assert_eq!(checked, 2);

    // The branch continued from the first cycle found folds where the fold
    // curve crosses the line (both folds, to 1e-6 in xc).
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

    // The regions: the fixed point is stable everywhere, and between the folds
    // a stable cycle coexists with it.
    let (fp, stable) = (
        regions.column("fixed_point"),
        regions.column("stable_cycles"),
    );
    assert!(regions.rows.iter().all(|r| r[fp] == "stable"));
    let hard: Vec<(f64, f64)> = regions
        .rows
        .iter()
        .filter(|r| r[stable] != "0")
        .map(|r| (regions.number(r, "start"), regions.number(r, "end")))
        .collect();
    assert!(!hard.is_empty());
    let first = hard.iter().map(|h| h.0).fold(f64::INFINITY, f64::min);
    let last = hard.iter().map(|h| h.1).fold(f64::NEG_INFINITY, f64::max);
    assert!(
        (first - FOLDS[0]).abs() < 1e-6 && (last - FOLDS[1]).abs() < 1e-6,
        "{hard:?}"
    );
}
