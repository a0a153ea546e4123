//! `index.html` of a result folder: one self-contained page (inline CSS, no
//! scripts, no fonts or anything else fetched) that shows the run as a person
//! opens it: its status, every task with its failures first (stage and
//! message), the special points, regions and kinds of forced motion as tables,
//! every figure, links to every table and to `manifest.json`, and the job as
//! resolved. Every link is a bare file name of the folder, so the page keeps
//! working when the folder is copied or moved; it reads on a phone (viewport
//! meta, tables scroll sideways in their own box).

use std::fmt::Write as _;
use std::path::Path;

use serde_json::Value;

/// Tables shown inline (small: one row per special point, region or run); the
/// large ones (branch points, grids, time series) are linked only.
const INLINE: [(&str, &str); 3] = [
    ("special_points.csv", "Special points"),
    ("regions.csv", "Regions"),
    ("classification.csv", "Kinds of forced motion"),
];

/// Rows of an inline table shown at most (the CSV link has them all).
const MAX_ROWS: usize = 200;

const STYLE: &str = "body{font-family:system-ui,-apple-system,'Segoe UI',sans-serif;margin:0 auto;\
max-width:70em;padding:0.8em;line-height:1.4;color:#222}\
h1{font-size:1.4em}h2{font-size:1.15em;margin-top:1.6em;border-bottom:1px solid #ccc}\
.scroll{overflow-x:auto;-webkit-overflow-scrolling:touch}\
table{border-collapse:collapse;font-size:0.85em}\
td,th{border:1px solid #ccc;padding:0.2em 0.45em;text-align:left;vertical-align:top}\
th{background:#f0f0f0}tr.failed td{background:#fde8e8}\
.failed{color:#a00;font-weight:bold}.ok{color:#070}\
img{max-width:100%;height:auto;border:1px solid #ddd}figure{margin:1em 0}\
pre{background:#f6f6f6;padding:0.6em;overflow-x:auto;font-size:0.8em}\
ul.files{columns:14em}";

/// Writes `folder/index.html` from the folder's files and its `manifest`
/// (the `manifest.json` value).
pub fn write(folder: &Path, manifest: &Value) -> std::io::Result<()> {
    let mut files: Vec<String> = std::fs::read_dir(folder)?
        .filter_map(Result::ok)
        .filter(|e| e.file_type().is_ok_and(|t| t.is_file()))
        .filter_map(|e| e.file_name().into_string().ok())
        .filter(|n| !n.starts_with('.') && n != "index.html")
        .collect();
    // A run writes its manifest after this page (the manifest lists the page
    // with its checksum), so it is linked whether or not it is there yet.
    if !files.iter().any(|n| n == crate::manifest::NAME) {
        files.push(crate::manifest::NAME.to_string());
    }
    files.sort();
    // The folder is a staging folder, replaced whole at the end: no temporary
    // file is needed here.
    crate::write::bytes(
        folder,
        "index.html",
        page(folder, manifest, &files).as_bytes(),
    )
}

fn page(folder: &Path, manifest: &Value, files: &[String]) -> String {
    let job = &manifest["job"];
    let name = job["name"].as_str().unwrap_or("run");
    let mut s = String::new();
    let _ = write!(
        s,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\
         <title>{}</title><style>{STYLE}</style></head><body>\n",
        esc(name)
    );
    summary(&mut s, manifest, name);
    tasks(&mut s, manifest);
    for (file, title) in INLINE {
        if files.iter().any(|f| f == file) {
            csv_table(&mut s, &folder.join(file), file, title);
        }
    }
    figures(&mut s, files);
    let _ = write!(s, "<h2>Files</h2><ul class=\"files\">");
    for f in files
        .iter()
        .filter(|f| f.ends_with(".csv") || f.ends_with(".json"))
    {
        let _ = write!(s, "<li><a href=\"{0}\">{0}</a></li>", esc(f));
    }
    s.push_str("</ul>\n<h2>The job as resolved</h2>\n<pre>");
    let text = toml::to_string(job).unwrap_or_else(|_| job.to_string());
    s.push_str(&esc(&text));
    s.push_str("</pre>\n</body></html>\n");
    s
}

fn summary(s: &mut String, m: &Value, name: &str) {
    let status = m["status"].as_str().unwrap_or("unknown");
    let class = if status == "ok" { "ok" } else { "failed" };
    let tasks = m["tasks"].as_array().map_or(0, Vec::len);
    let failed = m["tasks"]
        .as_array()
        .map_or(0, |t| t.iter().filter(|t| t["status"] != "ok").count());
    let _ = write!(
        s,
        "<h1>{}</h1>\n<p>Kind <b>{}</b>; status <span class=\"{class}\">{}</span> \
         ({failed} of {tasks} task(s) failed); {} thread(s), {:.2} s; job file <code>{}</code>; \
         {} {}. Tables and columns: <code>results/README.md</code> of the project.</p>\n",
        esc(name),
        esc(m["job"]["kind"].as_str().unwrap_or("?")),
        esc(status),
        m["threads"],
        m["total_seconds"].as_f64().unwrap_or(f64::NAN),
        esc(m["job_file"].as_str().unwrap_or("?")),
        esc(m["program"].as_str().unwrap_or("runner")),
        esc(m["version"].as_str().unwrap_or("")),
    );
}

/// Every task, failed ones first, with the stage and message of each failure.
fn tasks(s: &mut String, m: &Value) {
    let mut list: Vec<&Value> = m["tasks"]
        .as_array()
        .map(|t| t.iter().collect())
        .unwrap_or_default();
    list.sort_by_key(|t| (t["status"] == "ok", t["id"].as_u64()));
    s.push_str(
        "<h2>Tasks</h2><div class=\"scroll\"><table><tr><th>task</th><th>values</th>\
         <th>status</th><th>seconds</th><th>failures (stage: message)</th></tr>\n",
    );
    for t in list {
        let status = t["status"].as_str().unwrap_or("?");
        let values = t["values"]
            .as_object()
            .map(|v| {
                v.iter()
                    .map(|(k, x)| format!("{k} = {x}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            })
            .unwrap_or_default();
        let failures = t["failures"]
            .as_array()
            .map(|f| {
                f.iter()
                    .map(|f| {
                        format!(
                            "<b>{}</b>: {}",
                            esc(f["stage"].as_str().unwrap_or("?")),
                            esc(f["message"].as_str().unwrap_or("?"))
                        )
                    })
                    .collect::<Vec<_>>()
                    .join("<br>")
            })
            .unwrap_or_default();
        let _ = writeln!(
            s,
            "<tr{}><td>{}</td><td>{}</td><td class=\"{}\">{}</td><td>{:.3}</td><td>{failures}</td></tr>",
            if status == "ok" { "" } else { " class=\"failed\"" },
            t["id"],
            esc(&values),
            if status == "ok" { "ok" } else { "failed" },
            esc(status),
            t["seconds"].as_f64().unwrap_or(f64::NAN),
        );
    }
    s.push_str("</table></div>\n");
}

/// A CSV table of the folder as an HTML table (at most [`MAX_ROWS`] rows).
fn csv_table(s: &mut String, path: &Path, file: &str, title: &str) {
    let _ = writeln!(s, "<h2>{title} (<a href=\"{0}\">{0}</a>)</h2>", esc(file));
    let mut reader = match csv::Reader::from_path(path) {
        Ok(r) => r,
        Err(e) => {
            let _ = writeln!(
                s,
                "<p class=\"failed\">cannot read it: {}</p>",
                esc(&e.to_string())
            );
            return;
        }
    };
    s.push_str("<div class=\"scroll\"><table><tr>");
    if let Ok(h) = reader.headers() {
        for c in h {
            let _ = write!(s, "<th>{}</th>", esc(c));
        }
    }
    s.push_str("</tr>\n");
    let mut shown = 0;
    let mut total = 0;
    for record in reader.records().map_while(Result::ok) {
        total += 1;
        if shown == MAX_ROWS {
            continue;
        }
        shown += 1;
        s.push_str("<tr>");
        for c in &record {
            let _ = write!(s, "<td>{}</td>", esc(c));
        }
        s.push_str("</tr>\n");
    }
    s.push_str("</table></div>\n");
    if total > shown {
        let _ = writeln!(
            s,
            "<p>{shown} of {total} rows; all in <a href=\"{0}\">{0}</a>.</p>",
            esc(file)
        );
    }
}

/// Every PNG of the folder, with a link to its SVG when there is one.
fn figures(s: &mut String, files: &[String]) {
    let pngs: Vec<&String> = files.iter().filter(|f| f.ends_with(".png")).collect();
    if pngs.is_empty() {
        return;
    }
    s.push_str("<h2>Figures</h2>\n");
    for png in pngs {
        let stem = png.trim_end_matches(".png");
        let svg = format!("{stem}.svg");
        let _ = write!(
            s,
            "<figure><a href=\"{0}\"><img src=\"{0}\" alt=\"{1}\" loading=\"lazy\"></a><figcaption>{1}",
            esc(png),
            esc(stem)
        );
        if files.contains(&svg) {
            let _ = write!(s, " (<a href=\"{0}\">SVG</a>)", esc(&svg));
        }
        s.push_str("</figcaption></figure>\n");
    }
}

/// Text escaped for HTML content and attribute values.
fn esc(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::esc;

    #[test]
    fn markup_in_messages_is_escaped() {
        assert_eq!(esc("a<b & \"c\"'"), "a&lt;b &amp; &quot;c&quot;&#39;");
    }
}
