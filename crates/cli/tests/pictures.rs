//! Every picture written parses as XML (SVG) and holds the expected
//! elements; the HTML replay is driven in headless Chromium (skipped with a
//! visible message where no browser is installed, except under CI=true).
// Test helpers unwrap: a failure there is a failed test.
#![allow(clippy::unwrap_used)]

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

/// The texts of an SVG's elements of class `class` (legend entries,
/// labels), and of every text element when `class` is empty.
fn texts(path: &Path, class: &str) -> Vec<String> {
    let text = std::fs::read_to_string(path).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter(|n| class.is_empty() || n.attribute("class") == Some(class))
        .filter_map(|n| n.text().map(|t| t.trim().to_string()))
        .collect()
}

/// Whether a drawing has a scale bar (a group of class `scalebar` with a
/// bar and its length in the domain's units).
fn has_scale_bar(path: &Path) -> bool {
    let text = std::fs::read_to_string(path).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    doc.descendants().any(|n| {
        n.attribute("class") == Some("scalebar")
            && n.children().any(|c| c.attribute("class") == Some("bar"))
            && n.descendants()
                .any(|c| c.text().is_some_and(|t| t.contains("domain units")))
    })
}

/// The drawing's legend names exactly what it must, and the scale bar is
/// there.
fn assert_legend(path: &Path, names: &[&str]) {
    let legend = texts(path, "legend");
    for name in names {
        assert!(
            legend.iter().any(|l| l.contains(name)),
            "{}: legend {legend:?} lacks {name}",
            path.display()
        );
    }
    assert!(has_scale_bar(path), "{}: no scale bar", path.display());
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
    // Obstacles are drawn as such: a blocked backdrop under the free space.
    assert!(text.contains(r#"class="blocked""#) && text.contains(r#"class="free""#));
    assert_legend(
        &out,
        &[
            "free space",
            "obstacles (1 holes)",
            "triangulation",
            "visibility graph",
            "2 shortest paths",
            "start",
            "goal",
        ],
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
    assert_legend(
        &out.join("game.svg"),
        &[
            "tracker P",
            "target Q",
            "reports Q~",
            "error disk",
            "P(0)",
            "Q(0)",
        ],
    );
    // The tracker's path is drawn over the reports and the target's path.
    let g = std::fs::read_to_string(out.join("game.svg")).unwrap();
    let (o, q, p) = (
        g.find(r#"class="o""#).unwrap(),
        g.find(r#"<polyline class="q""#).unwrap(),
        g.find(r#"<polyline class="p""#).unwrap(),
    );
    assert!(o < q && q < p, "draw order: reports, Q, then P");
    let dist = svg_elements(&out.join("distance.svg"));
    assert!(dist.iter().any(|e| e == "polyline"), "D(t) curve");
    let axis = texts(&out.join("distance.svg"), "");
    assert!(
        axis.iter().any(|t| t == "t") && axis.iter().any(|t| t == "D(t)"),
        "axis titles: {axis:?}"
    );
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
    for f in [
        "rates_vs_lambda.svg",
        "sigma_vs_lambda.svg",
        "game.svg",
        "gadget_game.svg",
        "gadget_distance.svg",
    ] {
        let els = svg_elements(&r.join(f));
        assert!(els.len() > 10, "{f}");
    }
    // Log axes: a labelled tick at every decade and between them.
    let ticks = texts(&r.join("rates_vs_lambda.svg"), "");
    for label in ["2", "3", "5", "10", "0.01", "0.1", "lambda", "rate dD/dt"] {
        assert!(
            ticks.iter().any(|t| t == label),
            "rates_vs_lambda.svg lacks the tick or axis {label}: {ticks:?}"
        );
    }
    let ticks = texts(&r.join("sigma_vs_lambda.svg"), "");
    for label in ["2", "10", "100", "0.001", "sigma - 1"] {
        assert!(
            ticks.iter().any(|t| t == label),
            "sigma_vs_lambda.svg lacks {label}: {ticks:?}"
        );
    }
    assert_legend(
        &r.join("gadget_game.svg"),
        &["tracker P", "target Q", "obstacles"],
    );
    let t = std::fs::read_to_string(r.join("rates_vs_lambda.svg")).unwrap();
    for series in [
        "T1 measured",
        "T2 measured",
        "T6 measured",
        "T7 measured",
        "T7 lower bound",
        "T7-tight measured",
        "T7-tight lower bound",
    ] {
        assert!(t.contains(series), "rates_vs_lambda.svg lacks {series}");
    }
    let g = svg_elements(&r.join("gadget_game.svg"));
    assert!(
        g.iter().filter(|e| *e == "path").count() >= 2,
        "the gadget tree's free space and walls"
    );
    assert!(r.join("replay.html").is_file() && r.join("gadget_replay.html").is_file());
}

fn which(cmd: &str) -> Option<String> {
    let o = Command::new("which").arg(cmd).output().ok()?;
    o.status
        .success()
        .then(|| String::from_utf8_lossy(&o.stdout).trim().to_string())
}

/// A minimal HTTP/1.1 exchange with the local WebDriver (no dependency).
fn http(
    port: u16,
    method: &str,
    path: &str,
    body: Option<&serde_json::Value>,
) -> serde_json::Value {
    use std::io::{Read, Write};
    let mut s = std::net::TcpStream::connect(("127.0.0.1", port)).expect("chromedriver listens");
    let body = body.map(|b| b.to_string()).unwrap_or_default();
    write!(
        s,
        "{method} {path} HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n{body}",
        body.len()
    )
    .unwrap();
    s.set_read_timeout(Some(std::time::Duration::from_secs(60)))
        .unwrap();
    // Read the head, then exactly Content-Length bytes (the driver may keep the connection open).
    let mut resp = Vec::new();
    let mut buf = [0u8; 4096];
    let (head_end, length) = loop {
        let n = s.read(&mut buf).expect("WebDriver replies");
        assert!(n > 0, "WebDriver closed the connection");
        resp.extend_from_slice(&buf[..n]);
        if let Some(i) = resp.windows(4).position(|w| w == b"\r\n\r\n") {
            let head = String::from_utf8_lossy(&resp[..i]).to_ascii_lowercase();
            let len = head
                .lines()
                .find_map(|l| {
                    l.strip_prefix("content-length:")
                        .map(|v| v.trim().parse::<usize>().unwrap_or(0))
                })
                .unwrap_or(0);
            break (i + 4, len);
        }
    };
    while resp.len() < head_end + length {
        let n = s.read(&mut buf).expect("WebDriver body");
        if n == 0 {
            break;
        }
        resp.extend_from_slice(&buf[..n]);
    }
    let text = String::from_utf8_lossy(&resp[head_end..]).into_owned();
    let json = if text.trim().is_empty() {
        "{}"
    } else {
        text.as_str()
    };
    serde_json::from_str(json)
        .unwrap_or_else(|e| panic!("bad WebDriver reply to {path}: {e}: {text}"))
}

/// Drives replay.html in headless Chromium through WebDriver: presses the
/// right-arrow key on the slider `presses` times, reads the shown D and
/// takes a screenshot.
/// What the replay page showed after the slider moved and the zoom
/// button was pressed.
struct Shown {
    /// D as the page prints it (4 significant digits).
    text: String,
    /// D exactly (`data-value`).
    exact: String,
    /// The slider's position.
    slider: String,
    /// The picture's viewBox before and after "zoom in".
    view_before: String,
    view_after: String,
    /// The legend's text.
    legend: String,
}

fn drive_replay(driver: &str, browser: &str, page: &Path, presses: usize, shot: &Path) -> Shown {
    let port = std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port();
    let mut child = Command::new(driver)
        .arg(format!("--port={port}"))
        .spawn()
        .expect("chromedriver starts");
    let mut ready = false;
    for _ in 0..100 {
        if std::net::TcpStream::connect(("127.0.0.1", port)).is_ok() {
            ready = true;
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(100));
    }
    assert!(ready, "chromedriver did not start");
    let caps = serde_json::json!({"capabilities": {"alwaysMatch": {"browserName": "chrome", "goog:chromeOptions": {
        "binary": browser,
        "args": ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync", "--window-size=800,700"]}}}});
    let session = http(port, "POST", "/session", Some(&caps));
    let id = session["value"]["sessionId"]
        .as_str()
        .unwrap_or_else(|| panic!("no session: {session}"))
        .to_string();
    let url = format!("file://{}", page.display());
    http(
        port,
        "POST",
        &format!("/session/{id}/url"),
        Some(&serde_json::json!({"url": url})),
    );
    let find = |css: &str| {
        let r = http(
            port,
            "POST",
            &format!("/session/{id}/element"),
            Some(&serde_json::json!({"using": "css selector", "value": css})),
        );
        r["value"]
            .as_object()
            .and_then(|o| o.values().next())
            .and_then(|v| v.as_str())
            .unwrap_or_else(|| panic!("no {css}: {r}"))
            .to_string()
    };
    let slider = find("#slider");
    let keys: String = std::iter::repeat_n('\u{E014}', presses).collect();
    http(
        port,
        "POST",
        &format!("/session/{id}/element/{slider}/value"),
        Some(&serde_json::json!({"text": keys})),
    );
    let get = |path: String| {
        http(port, "GET", &format!("/session/{id}/element/{path}"), None)["value"]
            .as_str()
            .unwrap_or("")
            .to_string()
    };
    let dval = find("#dval");
    let text = get(format!("{dval}/text"));
    let exact = get(format!("{dval}/attribute/data-value"));
    let value = get(format!("{slider}/property/value"));
    let view = find("#view");
    let view_before = get(format!("{view}/attribute/viewBox"));
    let zoom = find("#zoom-in");
    http(
        port,
        "POST",
        &format!("/session/{id}/element/{zoom}/click"),
        Some(&serde_json::json!({})),
    );
    let view_after = get(format!("{view}/attribute/viewBox"));
    let legend_el = find("#legend");
    let legend = get(format!("{legend_el}/text"));
    let png = http(port, "GET", &format!("/session/{id}/screenshot"), None)["value"]
        .as_str()
        .unwrap_or("")
        .to_string();
    std::fs::write(shot, png.as_bytes()).unwrap();
    http(port, "DELETE", &format!("/session/{id}"), None);
    let _ = child.kill();
    let _ = child.wait();
    Shown {
        text,
        exact,
        slider: value,
        view_before,
        view_after,
        legend,
    }
}

/// The checks both browser tests make: the slider moved to `frame`, D
/// is shown to 4 significant digits and exactly in `data-value` (equal to
/// the trajectory's), "zoom in" halves the viewBox, and the legend names
/// the players (and the obstacles when there are some).
fn check_shown(shown: &Shown, frame: usize, d: f64, obstacles: bool) {
    assert_eq!(shown.slider, frame.to_string(), "the slider moved");
    let exact: f64 = shown
        .exact
        .parse()
        .unwrap_or_else(|_| panic!("{:?}", shown.exact));
    assert_eq!(exact, d, "the page holds D of frame {frame} exactly");
    let text: f64 = shown
        .text
        .trim()
        .parse()
        .unwrap_or_else(|_| panic!("{:?}", shown.text));
    assert!(
        (text - d).abs() <= 5e-4 * d.abs(),
        "{text} is not {d} to 4 digits"
    );
    assert!(
        shown.text.trim().trim_start_matches(['0', '.', '-']).len() <= 5,
        "{:?}",
        shown.text
    );
    let width = |v: &str| {
        v.split_whitespace()
            .nth(2)
            .and_then(|w| w.parse::<f64>().ok())
            .unwrap_or(f64::NAN)
    };
    assert_eq!(width(&shown.view_before), 640.0, "{}", shown.view_before);
    assert_eq!(
        width(&shown.view_after),
        320.0,
        "zoom in halves the view: {}",
        shown.view_after
    );
    for name in ["tracker P", "target Q", "report Q~", "error disk"] {
        assert!(
            shown.legend.contains(name),
            "legend lacks {name}: {}",
            shown.legend
        );
    }
    assert_eq!(
        shown.legend.contains("obstacles"),
        obstacles,
        "{}",
        shown.legend
    );
}

/// Chromium and ChromeDriver, or None after a visible SKIPPED message (a
/// failure under CI=true, where .ci/run installs them).
fn browser_or_skip(test: &str) -> Option<(String, String)> {
    if let (Some(browser), Some(driver)) = (which("chromium"), which("chromedriver")) {
        return Some((browser, driver));
    }
    if std::env::var("CI").as_deref() == Ok("true") {
        panic!("no Chromium/ChromeDriver under CI=true: .ci/run must install chromium and chromium-driver");
    }
    let msg = format!("SKIPPED {test} browser test: chromium and chromedriver not installed (apt-get install chromium chromium-driver)");
    println!("{msg}");
    eprintln!("{msg}");
    None
}

#[test]
fn html_replay_shows_the_trajectory_distance_in_a_real_browser() {
    let Some((browser, driver)) = browser_or_skip("html_replay") else {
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
    let csv = std::fs::read_to_string(out.join("trajectory.csv")).unwrap();
    let rows: Vec<Vec<f64>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    // 300 presses of the right-arrow key move the slider to frame 300 (t = 3).
    let shot = dir.path().join("shot.b64");
    let shown = drive_replay(&driver, &browser, &out.join("replay.html"), 300, &shot);
    check_shown(&shown, 300, rows[300][7], false);
    assert!(
        std::fs::metadata(&shot).unwrap().len() > 1000,
        "screenshot taken"
    );
}

#[test]
fn fixture_pictures_draw_the_domain_paths_and_named_points() {
    let dir = tempfile::tempdir().unwrap();
    let o = bin()
        .args(["fixtures", "--out", dir.path().to_str().unwrap()])
        .output()
        .unwrap();
    assert!(o.status.success());
    let els = svg_elements(&dir.path().join("gadget-tree-k3-lambda2.svg"));
    // 7 gadgets: 21 paths, 8 marks (start and the junctions) with labels.
    assert!(els.iter().filter(|e| *e == "polyline").count() >= 21);
    assert!(els.iter().filter(|e| *e == "circle").count() >= 8);
    assert!(els.iter().filter(|e| *e == "text").count() >= 9);
    let els = svg_elements(&dir.path().join("u-trap-lambda8.svg"));
    assert!(els.iter().any(|e| e == "path"), "the domain");
    assert_legend(
        &dir.path().join("gadget-tree-k3-lambda2.svg"),
        &[
            "free space",
            "obstacles",
            "paths to q_a",
            "paths to q_b",
            "paths to q_c",
            "named points",
        ],
    );
    // The legend names only what is drawn: the decoy comb has no paths.
    let decoy = dir.path().join("decoy-comb-lambda4.svg");
    assert!(!texts(&decoy, "legend").iter().any(|l| l.contains("paths")));
    // A long thin strip is drawn at least 180 pixels high.
    let strip = std::fs::read_to_string(dir.path().join("phase-gadget-lambda4.svg")).unwrap();
    let doc = roxmltree::Document::parse(&strip).unwrap();
    let height: f64 = doc
        .root_element()
        .attribute("height")
        .unwrap()
        .parse()
        .unwrap();
    assert!(height >= 180.0, "height {height}");
}

#[test]
fn an_obstacle_replay_shows_the_trajectory_distance_in_a_real_browser() {
    let Some((browser, driver)) = browser_or_skip("obstacle replay") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("g");
    let o = bin()
        .args([
            "play",
            "--fixture",
            "phase-gadget-lambda4",
            "--tracker",
            "modified-greedy",
            "--target",
            "gadget",
            "--sensor",
            "geodesic",
            "--out",
            out.to_str().unwrap(),
            "--html",
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(out.join("trajectory.csv")).unwrap();
    let rows: Vec<Vec<f64>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    let page = std::fs::read_to_string(out.join("replay.html")).unwrap();
    assert!(
        page.contains("\"rings\":[["),
        "the domain's rings are embedded"
    );
    let shot = dir.path().join("shot.b64");
    let shown = drive_replay(&driver, &browser, &out.join("replay.html"), 100, &shot);
    check_shown(&shown, 100, rows[100][7], true);
}
