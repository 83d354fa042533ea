//! Every picture written parses as XML (SVG) and holds the expected
//! elements; the HTML replay is driven in headless Chromium (skipped with a
//! visible message where no browser is installed, except under CI=true).

use std::path::Path;
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_trackability"))
}

fn svg_elements(path: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let doc = roxmltree::Document::parse(&text)
        .unwrap_or_else(|e| panic!("{} is not XML: {e}", path.display()));
    assert_eq!(doc.root_element().tag_name().name(), "svg");
    doc.descendants()
        .filter(|n| n.is_element())
        .map(|n| n.tag_name().name().to_string())
        .collect()
}

#[test]
fn render_draws_domain_triangulation_graph_and_paths() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().join("d.wkt");
    std::fs::write(
        &d,
        "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (4 4, 4 6, 6 6, 6 4, 4 4))",
    )
    .unwrap();
    let q = dir.path().join("q.csv");
    std::fs::write(&q, "sx,sy,tx,ty\n1,5,9,5\n1,1,9,9\n").unwrap();
    let out = dir.path().join("d.svg");
    let o = bin()
        .args([
            "render",
            "--domain",
            d.to_str().unwrap(),
            "--queries",
            q.to_str().unwrap(),
            "--triangulation",
            "--visibility-graph",
            "--out",
            out.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let els = svg_elements(&out);
    assert!(
        els.iter().filter(|e| *e == "path").count() >= 2,
        "free space and hole"
    );
    assert!(
        els.iter().filter(|e| *e == "line").count() >= 8,
        "triangulation and graph edges"
    );
    assert_eq!(
        els.iter().filter(|e| *e == "polyline").count(),
        2,
        "two shortest paths"
    );
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(
        text.contains(r#"class="vis""#)
            && text.contains(r#"class="tri""#)
            && text.contains(r#"class="path""#)
    );
}

#[test]
fn play_and_reproduce_write_svg_pictures() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("g");
    let o = bin()
        .args([
            "play",
            "--tracker",
            "greedy",
            "--target",
            "phase",
            "--sensor",
            "relative",
            "--time",
            "8",
            "--out",
            out.to_str().unwrap(),
            "--html",
        ])
        .output()
        .unwrap();
    assert!(o.status.success());
    let game = svg_elements(&out.join("game.svg"));
    assert!(
        game.iter().filter(|e| *e == "polyline").count() >= 2,
        "P and Q trajectories"
    );
    assert!(
        game.iter().filter(|e| *e == "circle").count() >= 10,
        "reports and error disks"
    );
    let dist = svg_elements(&out.join("distance.svg"));
    assert!(dist.iter().any(|e| e == "polyline"), "D(t) curve");
    assert!(dist.iter().any(|e| e == "text"), "axis labels and legend");
    let text = std::fs::read_to_string(out.join("distance.svg")).unwrap();
    assert!(
        text.contains("D(t) measured") && text.contains("upper bound"),
        "legend"
    );
    assert!(std::fs::read_to_string(out.join("replay.html"))
        .unwrap()
        .contains(r#"id="slider""#));
    let r = dir.path().join("r");
    let o = bin()
        .args(["reproduce", "--quick", "--out", r.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(o.status.success());
    for f in ["rates_vs_lambda.svg", "sigma_vs_lambda.svg", "game.svg"] {
        let els = svg_elements(&r.join(f));
        assert!(els.len() > 10, "{f}");
    }
    let t = std::fs::read_to_string(r.join("rates_vs_lambda.svg")).unwrap();
    assert!(t.contains("T1 measured") && t.contains("lower bound"));
    assert!(r.join("replay.html").is_file());
}

fn chromium() -> Option<String> {
    for c in ["chromium", "chromium-browser", "google-chrome"] {
        if let Ok(o) = Command::new("which").arg(c).output() {
            if o.status.success() {
                return Some(String::from_utf8_lossy(&o.stdout).trim().to_string());
            }
        }
    }
    None
}

#[test]
fn html_replay_shows_the_trajectory_distance_in_a_real_browser() {
    let Some(browser) = chromium() else {
        if std::env::var("CI").as_deref() == Ok("true") {
            panic!("no Chromium under CI=true: .ci/run must install it");
        }
        println!(
            "SKIPPED html_replay browser test: no chromium installed (apt-get install chromium)"
        );
        eprintln!(
            "SKIPPED html_replay browser test: no chromium installed (apt-get install chromium)"
        );
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("g");
    let o = bin()
        .args([
            "play",
            "--tracker",
            "greedy",
            "--target",
            "tangent",
            "--sensor",
            "relative",
            "--lambda",
            "3",
            "--time",
            "10",
            "--out",
            out.to_str().unwrap(),
            "--html",
        ])
        .output()
        .unwrap();
    assert!(o.status.success());
    // The trajectory row at t = 3.
    let csv = std::fs::read_to_string(out.join("trajectory.csv")).unwrap();
    let row = csv
        .lines()
        .find(|l| {
            l.starts_with("3.0,") || l.starts_with("3.0000000000000004,") || l.starts_with("2.99")
        })
        .map(|l| l.to_string());
    let expected: f64 = {
        let rows: Vec<Vec<f64>> = csv
            .lines()
            .skip(1)
            .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
            .collect();
        let r = rows.iter().filter(|r| r[0] <= 3.0).next_back().unwrap();
        r[7]
    };
    let _ = row;
    let page = out.join("replay.html");
    let url = format!("file://{}#t=3", page.display());
    let profile = dir.path().join("profile");
    let shot = dir.path().join("shot.png");
    let flags = [
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--virtual-time-budget=3000",
    ];
    let user = format!("--user-data-dir={}", profile.display());
    let o = Command::new(&browser)
        .args(flags)
        .arg(&user)
        .arg("--dump-dom")
        .arg(&url)
        .output()
        .unwrap();
    let dom = String::from_utf8_lossy(&o.stdout);
    let shown = dom
        .split(r#"<span id="dval">"#)
        .nth(1)
        .and_then(|s| s.split("</span>").next())
        .unwrap_or_else(|| panic!("no D shown; stderr: {}", String::from_utf8_lossy(&o.stderr)));
    let shown: f64 = shown
        .trim()
        .parse()
        .unwrap_or_else(|_| panic!("D shown is not a number: {shown:?}"));
    assert_eq!(shown, expected, "the page shows D(3) from the trajectory");
    let slider_value = dom.split(r#"id="slider""#).nth(1).unwrap_or("");
    assert!(slider_value.contains("max="), "the slider is there");
    let o = Command::new(&browser)
        .args(flags)
        .arg(&user)
        .arg(format!("--screenshot={}", shot.display()))
        .arg("--window-size=800,700")
        .arg(&url)
        .output()
        .unwrap();
    assert!(
        shot.is_file() && std::fs::metadata(&shot).unwrap().len() > 1000,
        "screenshot: {}",
        String::from_utf8_lossy(&o.stderr)
    );
}
