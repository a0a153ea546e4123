//! Every figure kind rendered from a small computed job through the whole run
//! (job file -> results -> parts -> figures), checked as a reader's viewer would: the
//! files exist, the PNG decodes to its stated size and is not blank, the SVG
//! holds drawn paths and text.

use std::collections::HashSet;
use std::io::Cursor;
use std::path::{Path, PathBuf};

use crate::job::resolve::resolve;
use crate::job::Plan;
use crate::preflight::preflight;
use crate::progress::Mode;
use crate::run::{run, Options};

/// A fresh scratch folder for one test.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("runner-figures-{}-{name}", std::process::id()));
    if dir.exists() {
        std::fs::remove_dir_all(&dir).unwrap();
    }
    dir
}

/// Runs the job `text` into a scratch folder; returns the folder.
fn run_job(name: &str, text: &str, plots: bool) -> PathBuf {
    let out = scratch(name);
    let job = resolve(Path::new("t.toml"), text).unwrap();
    let plan = Plan {
        tasks: preflight(&job).unwrap(),
        job,
    };
    let options = Options {
        threads: Some(2),
        out: Some(out.clone()),
        progress: Mode::Quiet,
        plots,
        resume: false,
        shard: None,
    };
    let summary = run(&plan, Path::new("t.toml"), &options).unwrap();
    assert!(summary.failures.is_empty(), "{:?}", summary.failures);
    out
}

/// The figure files (PNG, SVG) in `dir`, sorted.
fn figures(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".png") || n.ends_with(".svg"))
        .collect();
    names.sort();
    names
}

/// Whether `svg` writes the text `s` (plotters puts it on a line of its own).
fn has_text(svg: &str, s: &str) -> bool {
    svg.contains(&format!(">\n{s}\n</text>"))
}

/// Checks `dir/stem.png` and `dir/stem.svg`: a valid 1200 px wide PNG with
/// enough distinct colours and ink to be a drawing, and an SVG of the same size
/// with paths and text.
fn check(dir: &Path, stem: &str) {
    let bytes = std::fs::read(dir.join(format!("{stem}.png"))).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{stem}.png: not a PNG");
    let mut reader = png::Decoder::new(Cursor::new(bytes)).read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(info.width, super::style::WIDTH, "{stem}.png");
    assert!(info.height > 600, "{stem}.png: {} px high", info.height);
    assert_eq!(info.color_type, png::ColorType::Rgb);
    let pixels: Vec<[u8; 3]> = buf[..info.buffer_size()]
        .chunks_exact(3)
        .map(|p| [p[0], p[1], p[2]])
        .collect();
    let colours: HashSet<[u8; 3]> = pixels.iter().copied().collect();
    assert!(colours.len() > 30, "{stem}.png: {} colours", colours.len());
    let ink = pixels.iter().filter(|p| **p != [255, 255, 255]).count();
    let fraction = ink as f64 / pixels.len() as f64;
    assert!(
        fraction > 0.01,
        "{stem}.png: {fraction} of the pixels drawn"
    );

    let svg = std::fs::read_to_string(dir.join(format!("{stem}.svg"))).unwrap();
    assert!(svg.starts_with("<svg"), "{stem}.svg");
    assert!(
        svg.contains(&format!("width=\"{}\"", info.width)),
        "{stem}.svg: size"
    );
    let paths = svg.matches("<path").count() + svg.matches("<polyline").count();
    assert!(paths > 10, "{stem}.svg: {paths} paths");
    assert!(svg.contains("<text"), "{stem}.svg: no text");
    assert!(svg.trim_end().ends_with("</svg>"), "{stem}.svg: cut short");
}

const XC_SWEEP: &str = "name = \"x\"\n[continuation]\nparameter = \"xc\"\nrange = [-1.8, -0.3]\n";

#[test]
fn a_branch_job_draws_figures_4_to_7() {
    let out = run_job("branches", XC_SWEEP, true);
    let stems = [
        "fig4_radii",
        "fig5_biases",
        "fig6_frequency",
        "fig7_accuracy",
        "fig7_multipliers",
    ];
    let mut expected: Vec<String> = stems
        .iter()
        .flat_map(|s| [format!("{s}.png"), format!("{s}.svg")])
        .collect();
    expected.sort();
    assert_eq!(figures(&out), expected);
    for stem in stems {
        check(&out, stem);
    }
    // The four segments of the reference branch are the paper's four panels
    // (a)-(d), each named with its stability.
    let svg = std::fs::read_to_string(out.join("fig7_multipliers.svg")).unwrap();
    for caption in [
        "(a) stable, region III",
        "(b) unstable, regions II, III",
        "(c) stable, regions II, III, IV, V",
        "(d) unstable, region V",
    ] {
        assert!(has_text(&svg, caption), "no panel {caption}");
    }
    assert!(!svg.contains("(e)"));
    // Regions I-VI named in Figure 4, and the special points labelled.
    let svg = std::fs::read_to_string(out.join("fig4_radii.svg")).unwrap();
    for label in ["I", "II", "III", "IV", "V", "VI", "LP", "H"] {
        assert!(has_text(&svg, label), "no {label} in fig4_radii.svg");
    }
    std::fs::remove_dir_all(out).unwrap();
}

#[test]
fn a_sweep_overlays_its_tasks_and_splits_the_multipliers() {
    let text = "name = \"s\"\n[continuation]\nparameter = \"xc\"\nrange = [-1.8, -1.2]\n\
                [sweep]\nyc = [2.0, 2.25]\n";
    let out = run_job("sweep", text, true);
    let names = figures(&out);
    for stem in [
        "fig7_multipliers_task0",
        "fig7_multipliers_task1",
        "fig4_radii",
    ] {
        assert!(names.contains(&format!("{stem}.png")), "{names:?}");
        check(&out, stem);
    }
    let svg = std::fs::read_to_string(out.join("fig4_radii.svg")).unwrap();
    assert!(has_text(&svg, "yc = 2.25"), "no legend entry per task");
    std::fs::remove_dir_all(out).unwrap();
}

#[test]
fn shards_merged_draw_the_very_figures_of_one_run() {
    // The merge draws from the parts' figure data (figures.cbor), the run from
    // the same data written and read back: the files are byte for byte equal.
    let text = "name = \"m\"\n[continuation]\nparameter = \"xc\"\nrange = [-1.8, -1.2]\n\
                [sweep]\nyc = [2.0, 2.25]\n";
    let job = resolve(Path::new("t.toml"), text).unwrap();
    let plan = Plan {
        tasks: preflight(&job).unwrap(),
        job,
    };
    let whole = run_job("whole", text, true);
    let options = |out: PathBuf, shard| Options {
        threads: Some(2),
        out: Some(out),
        progress: Mode::Quiet,
        plots: true,
        resume: false,
        shard,
    };
    let shards: Vec<PathBuf> = (0..2)
        .map(|index| {
            let out = scratch(&format!("shard{index}"));
            let shard = Some(crate::shard::Shard { index, count: 2 });
            run(&plan, Path::new("t.toml"), &options(out.clone(), shard)).unwrap();
            out
        })
        .collect();
    let merged = scratch("merged");
    crate::merge::merge(&shards, &options(merged.clone(), None)).unwrap();
    let names = figures(&whole);
    assert!(names.len() >= 10, "{names:?}");
    assert_eq!(figures(&merged), names);
    for name in &names {
        let (a, b) = (whole.join(name), merged.join(name));
        assert!(
            std::fs::read(a).unwrap() == std::fs::read(b).unwrap(),
            "{name} differs"
        );
    }
    for dir in shards.iter().chain([&whole, &merged]) {
        std::fs::remove_dir_all(dir).unwrap();
    }
}

#[test]
fn hill_multipliers_draw_no_accuracy_figure() {
    let text = "name = \"h\"\n[continuation]\nparameter = \"xc\"\nrange = [-1.8, -1.45]\n\
                floquet = \"hill\"\n";
    let out = run_job("hill", text, true);
    let names = figures(&out);
    assert!(names.contains(&"fig4_radii.png".to_string()), "{names:?}");
    assert!(
        !names.iter().any(|n| n.starts_with("fig7_accuracy")),
        "{names:?}"
    );
    std::fs::remove_dir_all(out).unwrap();
}

#[test]
fn stability_maps_draw_figure_3a_and_3b() {
    for (plane, stem) in [
        ("xc_yc", "fig3a_stability_map"),
        ("s_ro", "fig3b_stability_map"),
    ] {
        let text = format!(
            "name = \"m\"\nkind = \"stability_map\"\n[map]\nplane = \"{plane}\"\n\
             x_count = 41\ny_count = 41\n"
        );
        let out = run_job(plane, &text, true);
        assert_eq!(
            figures(&out),
            [format!("{stem}.png"), format!("{stem}.svg")]
        );
        check(&out, stem);
        let svg = std::fs::read_to_string(out.join(format!("{stem}.svg"))).unwrap();
        let boundary = if plane == "xc_yc" { "(46)" } else { "(51)" };
        assert!(
            svg.contains(&format!("\n{boundary} ")),
            "{stem}: no {boundary} in the legend"
        );
        std::fs::remove_dir_all(out).unwrap();
    }
}

#[test]
fn a_forced_job_draws_its_response_with_section_and_spectrum() {
    // The paper's Figure 8 case (region I, 12 micrometres at 500 Hz), short.
    let text = "name = \"f\"\nkind = \"forced\"\n[model.physical]\nxc = -0.425\n\
                e = 12e-6\nspindle_hz = 500.0\n[forced]\ntransient_periods = 50\n\
                periods = 128\n";
    let out = run_job("forced", text, true);
    assert_eq!(
        figures(&out),
        ["forced_response.png", "forced_response.svg"]
    );
    check(&out, "forced_response");
    let svg = std::fs::read_to_string(out.join("forced_response.svg")).unwrap();
    for caption in [
        "(b) phase plane, Poincaré points",
        "(c) power spectrum of u₁",
    ] {
        assert!(has_text(&svg, caption), "no panel {caption}");
    }
    // Panel (a) names the motion as classification.csv has it.
    let table = std::fs::read_to_string(out.join("classification.csv")).unwrap();
    let mut lines = table.lines().map(|l| l.split(',').collect::<Vec<_>>());
    let header = lines.next().unwrap();
    let kind = lines.next().unwrap()[header.iter().position(|c| *c == "kind").unwrap()];
    let caption = format!("(a) time series: {kind}");
    assert!(svg.contains(&caption), "no {caption:?}");
    std::fs::remove_dir_all(out).unwrap();
}

#[test]
fn plots_can_be_switched_off_in_the_job_and_on_the_command_line() {
    let text = "name = \"o\"\nkind = \"stability_map\"\n[map]\nx_count = 5\ny_count = 5\n";
    let off = run_job("off-cli", text, false);
    assert!(figures(&off).is_empty());
    let in_job = format!("{text}[output]\nplots = false\n");
    let off_job = run_job("off-job", &in_job, true);
    assert!(figures(&off_job).is_empty());
    for dir in [off, off_job] {
        assert!(dir.join("stability_map.csv").exists());
        std::fs::remove_dir_all(dir).unwrap();
    }
}

/// The rows of `dir/table.csv` as maps from column name to cell.
fn csv_rows(dir: &Path, table: &str) -> Vec<std::collections::HashMap<String, String>> {
    let text = std::fs::read_to_string(dir.join(format!("{table}.csv"))).unwrap();
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    lines
        .map(|l| {
            header
                .iter()
                .cloned()
                .zip(l.split(',').map(String::from))
                .collect()
        })
        .collect()
}

/// A small region map (one seed line through the paper's line yc = 2, the
/// window around its Hopf points), drawn from its part's figure data and read
/// back as a viewer sees it: every named region of `plane_regions.csv` is
/// shaded, around its label point, with the shade its structure in that table
/// calls for; the Hopf curve is drawn, in its own colour, where `curves.csv`
/// has it; the names, points and Figure 3a's lines are written.
#[test]
fn a_region_map_shades_its_regions_and_draws_its_curves_where_the_tables_have_them() {
    use super::region_map_style::{self as looks, Shade};
    use crate::regions::Structure;
    use plotters::prelude::{BitMapBackend, IntoDrawingArea};

    let text = "name = \"r\"\nkind = \"region_map\"\n[region_map]\nplane = [\"xc\", \"yc\"]\n\
                x_range = [-1.6, -1.0]\ny_range = [1.9, 2.2]\nseed_lines = 1\nraster = [120, 60]\n\
                [continuation]\nharmonics = 5\n";
    let out = run_job("region_map", text, true);
    let stem = "region_map_xc_yc";
    assert_eq!(
        figures(&out),
        [format!("{stem}.png"), format!("{stem}.svg")]
    );
    check(&out, stem);
    // The figure data of the same task computed here (the run's parts are gone
    // once it finished), through its CBOR as a part keeps it.
    let job = resolve(Path::new("t.toml"), text).unwrap();
    let task = &preflight(&job).unwrap()[0];
    let data = job.kind.study().run(&job, task, &()).figures(&job, task);
    let data = super::TaskFigures::from_bytes(&data.to_bytes().unwrap()).unwrap();
    let super::TaskFigures::RegionMap(figure) = data else {
        panic!("no region map in the task's figure data");
    };
    // The PNG's pixels, and where the figure's chart puts a point of the plane.
    let png = std::fs::read(out.join(format!("{stem}.png"))).unwrap();
    let mut reader = png::Decoder::new(Cursor::new(png)).read_info().unwrap();
    let mut rgb = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut rgb).unwrap();
    let (w, h) = (info.width as i32, info.height as i32);
    assert_eq!(
        (info.width, info.height),
        super::render::Figure::size(&figure)
    );
    let mut scratch = vec![255; rgb.len()];
    let root = BitMapBackend::with_buffer(&mut scratch, (w as u32, h as u32)).into_drawing_area();
    let chart = figure.frame(&root).unwrap();
    let pixel = |at: (f64, f64)| chart.backend_coord(&figure.scaled(at));
    let colour = |(x, y): (i32, i32)| {
        let k = 3 * (y.clamp(0, h - 1) * w + x.clamp(0, w - 1)) as usize;
        plotters::style::RGBColor(rgb[k], rgb[k + 1], rgb[k + 2])
    };
    let float =
        |r: &std::collections::HashMap<String, String>, c: &str| -> f64 { r[c].parse().unwrap() };

    let regions = csv_rows(&out, "plane_regions");
    let svg = std::fs::read_to_string(out.join(format!("{stem}.svg"))).unwrap();
    let mut named = 0;
    for r in &regions {
        let cells: usize = r["cells"].parse().unwrap();
        if cells < 30 {
            continue;
        }
        named += 1;
        let structure = Structure {
            fixed_point_stable: match r["fixed_point"].as_str() {
                "stable" => Some(true),
                "unstable" => Some(false),
                _ => None,
            },
            stable_cycles: r["stable_cycles"].parse().unwrap_or(0),
            unstable_cycles: r["unstable_cycles"].parse().unwrap_or(0),
        };
        // An empty count: no seed line crossed the region, no structure.
        let present = !r["stable_cycles"].is_empty();
        let expected = Shade::of(present.then_some(structure)).color();
        // The commonest colour around the label point (the name's glyphs on it).
        let (px, py) = pixel((float(r, "xc"), float(r, "yc")));
        let mut counts: Vec<(plotters::style::RGBColor, usize)> = Vec::new();
        for dy in -10..=10 {
            for dx in -10..=10 {
                let c = colour((px + dx, py + dy));
                match counts.iter_mut().find(|e| e.0 == c) {
                    Some(e) => e.1 += 1,
                    None => counts.push((c, 1)),
                }
            }
        }
        let commonest = counts.iter().max_by_key(|e| e.1).unwrap().0;
        assert_eq!(
            commonest,
            expected,
            "region {} at {:?}",
            r["name"],
            (px, py)
        );
        assert!(has_text(&svg, &r["name"]), "region {} not named", r["name"]);
    }
    assert!(named >= 3, "{named} regions named: {regions:?}");

    // The Hopf curve, solid, in its colour within a pixel of each of its points
    // inside the window (those of curves.csv, not of the figure data).
    let hopf = looks::curve("hopf").1.color;
    let inside: Vec<(f64, f64)> = csv_rows(&out, "curves")
        .iter()
        .filter(|r| r["kind"] == "hopf")
        .map(|r| (float(r, "xc"), float(r, "yc")))
        .filter(|&(x, y)| (-1.59..-1.01).contains(&x) && (1.91..2.19).contains(&y))
        .collect();
    assert!(inside.len() > 10, "{} Hopf curve points", inside.len());
    let drawn = inside
        .iter()
        .filter(|&&at| {
            let (px, py) = pixel(at);
            (-1..=1).any(|dy| (-1..=1).any(|dx| colour((px + dx, py + dy)) == hopf))
        })
        .count();
    assert!(
        drawn as f64 >= 0.95 * inside.len() as f64,
        "the Hopf curve is drawn at {drawn} of its {} points",
        inside.len()
    );
    for label in ["(46) ", "(49) ", "Hopf curve of the fixed point"] {
        assert!(
            svg.contains(&format!("\n{label}")),
            "no {label} in the legend"
        );
    }
    std::fs::remove_dir_all(out).unwrap();
}
