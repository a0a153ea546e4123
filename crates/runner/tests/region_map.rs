//! A small region map (`kind = "region_map"`) run through the binary, against an
//! independent 1-D study (a branch job, `joint_model::study::line`) at a line of
//! yc that was not a seed: every Hopf point and cycle fold that study locates lies
//! on a traced curve of that kind within 1e-6 in xc (crossings.csv, located on
//! the curves by bisection), every traced crossing of the line is one the study
//! finds, and each of the study's regions is a named region of the plane with the
//! same structure. A region no seed or check line crosses gets a 1-D line of
//! its own (in region_lines.csv) at its own y.
//! The line yc = 1.75 crosses a band between two branches of a fold curve
//! 0.0037 wide in xc, narrower than a cell of the map's base raster (0.02):
//! the raster is refined until the band holds whole cells, and it is a region
//! of the plane with the structure the 1-D study gives it (fixed point stable,
//! one stable and three unstable cycles).
//! The tables are checked for their documented columns (results/README.md,
//! "Region maps").

mod common;

use common::{run_ok, scratch, Csv};

/// The window: xc in [-2, -0.4], yc in [1.6, 2.4], one seed line (yc = 2), the
/// check line 1.75, a base raster of 80 x 40 cells refined up to 2000000; the
/// lines search for cycles (the map's default).
const MAP: &str = "name = \"small_map\"
kind = \"region_map\"

[region_map]
x_range = [-2.0, -0.4]
y_range = [1.6, 2.4]
seed_lines = 1
check_lines = [1.75]
raster = [80, 40]
max_cells = 2000000

[continuation]
harmonics = 5
floquet = \"hill\"
";

/// The independent 1-D study at the check line, with the map's continuation.
const LINE: &str = "name = \"line\"

[model]
yc = 1.75

[continuation]
parameter = \"xc\"
range = [-2.0, -0.4]
harmonics = 5
floquet = \"hill\"

[continuation.search]
";

/// The check line.
const CHECK: f64 = 1.75;

/// The header of `table` is `columns`.
fn has_columns(dir: &std::path::Path, table: &str, columns: &[&str]) -> Csv {
    let csv = Csv::read(&dir.join(table));
    assert_eq!(csv.header, columns, "{table}");
    csv
}

#[test]
fn a_small_map_agrees_with_a_one_d_study_off_its_seeds() {
    let dir = scratch("region-map");
    std::fs::write(dir.join("map.toml"), MAP).unwrap();
    std::fs::write(dir.join("line.toml"), LINE).unwrap();
    let (map, line) = (dir.join("map"), dir.join("line"));
    run_ok(&dir.join("map.toml"), &map, "2");
    run_ok(&dir.join("line.toml"), &line, "1");

    let curves = has_columns(
        &map,
        "curves.csv",
        &[
            "task",
            "curve",
            "kind",
            "point",
            "xc",
            "yc",
            "frequency",
            "l1",
            "zero_hopf",
            "amplitude",
            "cusp",
            "angle",
            "tangent_x",
            "tangent_y",
            "harmonics",
        ],
    );
    has_columns(
        &map,
        "codim2_points.csv",
        &[
            "task",
            "kind",
            "xc",
            "yc",
            "frequency",
            "coefficient",
            "curves",
        ],
    );
    let crossings = has_columns(
        &map,
        "crossings.csv",
        &["task", "curve", "kind", "yc", "xc"],
    );
    let lines = Csv::read(&map.join("region_lines.csv"));
    let one_d = Csv::read(&line.join("regions.csv"));
    assert_eq!(lines.header[..2], ["task", "yc"]);
    assert_eq!(lines.header[2..], one_d.header[1..], "region_lines.csv");
    let plane = has_columns(
        &map,
        "plane_regions.csv",
        &[
            "task",
            "region",
            "name",
            "fixed_point",
            "stable_cycles",
            "unstable_cycles",
            "cells",
            "xc",
            "yc",
            "conflicting",
        ],
    );
    let special = Csv::read(&line.join("special_points.csv"));
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(map.join("manifest.json")).unwrap()).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();

    // A Hopf curve and fold curves were traced.
    let kinds: Vec<&str> = curves
        .rows
        .iter()
        .map(|r| r[curves.column("kind")].as_str())
        .collect();
    assert!(kinds.contains(&"hopf") && kinds.contains(&"cycle_fold"));

    // Boundaries at the check line: the study's Hopf points and folds against
    // the curves' crossings there, one to one within 1e-6 in xc.
    for (point, curve) in [("hopf", "hopf"), ("fold", "cycle_fold")] {
        let mut study: Vec<f64> = special
            .rows_where("kind", point)
            .iter()
            .map(|r| special.number(r, "parameter"))
            .collect();
        let traced = crossings.crossings_at("kind", curve, CHECK);
        study.sort_by(f64::total_cmp);
        study.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
        assert!(!study.is_empty(), "no {point} at yc = {CHECK}");
        assert_eq!(
            study.len(),
            traced.len(),
            "{point}: {study:?} vs {traced:?}"
        );
        for (a, b) in study.iter().zip(&traced) {
            assert!((a - b).abs() < 1e-6, "{point}: {a} vs {b}");
        }
    }

    // Regions: each of the study's regions is a region of the plane, with its
    // name among the plane region's names (a paper name) and the same structure; none of the
    // plane's regions is in conflict or unnamed.
    let structure = |csv: &Csv, r: &[String]| {
        ["fixed_point", "stable_cycles", "unstable_cycles"].map(|c| r[csv.column(c)].clone())
    };
    for r in &one_d.rows {
        let name = &r[one_d.column("name")];
        let found = plane.rows.iter().any(|p| {
            // A line's neutral labels (R1, R2, ...: not the paper's layout)
            // name no region of the plane.
            (name.starts_with('R') || p[plane.column("name")].split('/').any(|n| n == name))
                && structure(&plane, p) == structure(&one_d, r)
        });
        assert!(
            found,
            "region {name} {:?} not on the map",
            structure(&one_d, r)
        );
    }
    // The narrow band at the check line: the 1-D study's region between two
    // folds 0.0037 apart, fixed point stable with one stable and three unstable
    // cycles, is a region of the plane of that structure (above), found in a
    // raster refined beyond the base (one cell 0.02 wide) with no band left
    // unresolved.
    let band = one_d
        .rows
        .iter()
        .find(|r| structure(&one_d, r) == ["stable", "1", "3"].map(String::from))
        .expect("the band's region at yc = 1.75");
    let width = one_d.number(band, "end") - one_d.number(band, "start");
    assert!(width > 0.003 && width < 0.005, "{width}");
    let raster = &manifest["tasks"][0]["raster"];
    let columns = raster["columns"].as_u64().unwrap();
    assert!(columns as f64 * width / 1.6 >= 3.0, "{raster}");
    assert!(raster["unresolved"].is_null(), "{raster}");
    // The lines: the seed, the check line, then any extra line, each at the y of the
    // region it was run for.
    let ys: Vec<f64> = lines.rows.iter().map(|r| lines.number(r, "yc")).collect();
    assert_eq!(ys[0], 2.0);
    assert!(ys.contains(&CHECK), "{ys:?}");
    let extra: Vec<f64> = ys
        .iter()
        .copied()
        .filter(|&y| y != 2.0 && y != CHECK)
        .collect();
    for y in extra {
        assert!(plane.rows.iter().any(|p| plane.number(p, "yc") == y), "{y}");
    }
    for p in &plane.rows {
        assert_eq!(p[plane.column("conflicting")], "false", "{p:?}");
        assert_ne!(p[plane.column("name")], "?", "{p:?}");
    }
}
