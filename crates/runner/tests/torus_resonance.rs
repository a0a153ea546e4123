//! The torus curve of the mu = 0.3 map (`jobs/region_map_xc_yc_mu03.toml`)
//! ends at both ends at a 1:1 strong resonance, where its critical pair of
//! multipliers `e^(+-i theta)` meets at +1: once where theta changes sign, once
//! where the curve comes at the resonance tangentially, along a fold curve, and
//! stalls short of it. The check is the multipliers of an independent 1-D
//! study: on the line yc = 1.705, just below the first resonance, the study's
//! two torus points lie on the curve's two crossings of the line (to 1e-6), and
//! the one next to the resonance has its critical pair within a small angle of
//! +1, the other not.

mod common;

use common::{run_ok, scratch, Csv};

/// The line just below the first resonance, at yc = 1.70985.
const LINE: f64 = 1.705;

/// The shipped map with the check line `LINE`.
fn map() -> String {
    let job = std::fs::read_to_string(common::repo().join("jobs/region_map_xc_yc_mu03.toml"))
        .unwrap()
        .replace(
            "check_lines = [1.75, 2.5]",
            &format!("check_lines = [{LINE}]"),
        );
    assert!(job.contains(&format!("check_lines = [{LINE}]")), "{job}");
    job
}

/// The 1-D study of the line, with the map's continuation.
fn line() -> String {
    format!(
        "name = \"line\"

[model]
mu = 0.3
yc = {LINE}

[continuation]
parameter = \"xc\"
range = [-3.0, 0.0]
harmonics = 5
floquet = \"hill\"

[continuation.search]
"
    )
}

/// The angle of the complex multiplier pair nearest the unit circle, from a
/// special point's `details` (`multipliers=mod@arg ...`).
fn critical_angle(details: &str) -> f64 {
    let list = details
        .split("; ")
        .find_map(|kv| kv.strip_prefix("multipliers="))
        .expect("multipliers in details");
    list.split(' ')
        .map(|z| {
            let (m, a) = z.split_once('@').unwrap();
            (m.parse::<f64>().unwrap(), a.parse::<f64>().unwrap())
        })
        .filter(|(_, a)| a.abs() > 1e-9)
        .min_by(|x, y| (x.0 - 1.0).abs().total_cmp(&(y.0 - 1.0).abs()))
        .map(|(_, a)| a.abs())
        .expect("a complex pair")
}

#[test]
fn the_torus_curve_ends_where_an_independent_study_sees_its_pair_reach_one() {
    let dir = scratch("torus-resonance");
    std::fs::write(dir.join("map.toml"), map()).unwrap();
    std::fs::write(dir.join("line.toml"), line()).unwrap();
    run_ok(&dir.join("map.toml"), &dir.join("map"), "2");
    run_ok(&dir.join("line.toml"), &dir.join("line"), "2");
    let codim2 = Csv::read(&dir.join("map/codim2_points.csv"));
    let crossings = Csv::read(&dir.join("map/crossings.csv"));
    let special = Csv::read(&dir.join("line/special_points.csv"));
    std::fs::remove_dir_all(&dir).unwrap();

    // Two 1:1 resonances, the ends of one torus curve, each with its pair
    // within 3e-3 of +1 (sin theta).
    let resonances = codim2.rows_where("kind", "resonance_1_1");
    assert_eq!(resonances.len(), 2, "{:?}", codim2.rows);
    let curve = &resonances[0][codim2.column("curves")];
    assert_eq!(&resonances[1][codim2.column("curves")], curve);
    for r in &resonances {
        let sin = codim2.number(r, "coefficient");
        assert!(sin.abs() < 3e-3, "{r:?}");
    }
    let first = resonances
        .iter()
        .min_by(|a, b| codim2.number(a, "yc").total_cmp(&codim2.number(b, "yc")))
        .unwrap();
    let r1 = (codim2.number(first, "xc"), codim2.number(first, "yc"));
    assert!(r1.1 > LINE && r1.1 - LINE < 0.01, "{r1:?}");

    // The curve crosses the line twice; the 1-D study finds a torus point at
    // each crossing.
    let traced = crossings.crossings_at("curve", curve, LINE);
    let tori = special.rows_where("kind", "torus");
    assert_eq!(traced.len(), 2, "{traced:?}");
    assert_eq!(tori.len(), 2, "{tori:?}");
    for x in &traced {
        let t = tori
            .iter()
            .find(|t| (special.number(t, "parameter") - x).abs() < 1e-6)
            .unwrap_or_else(|| panic!("no torus point of the 1-D study at {x}: {tori:?}"));
        // Next to the resonance the pair is near +1 (theta grows as the
        // square root of the distance from it); on the other arm it is not.
        let theta = critical_angle(&t[special.column("details")]);
        let near = (x - r1.0).abs() < 0.01;
        match near {
            true => assert!(theta < 0.1, "theta {theta} at {x}, next to {r1:?}"),
            false => assert!(theta > 0.2, "theta {theta} at {x}, far from {r1:?}"),
        }
    }
    assert!(
        traced.iter().any(|x| (x - r1.0).abs() < 0.01),
        "{traced:?} vs {r1:?}"
    );
}
