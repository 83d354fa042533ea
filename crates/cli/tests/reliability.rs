//! Regression tests of the reliability issue: every input here once gave a
//! wrong answer with exit 0, a panic, a hang or a lost file. Each test is
//! named after what it guards.
// Test helpers unwrap: a failure there is a failed test.
#![allow(clippy::unwrap_used)]

use std::path::Path;
use std::process::{Output, Stdio};
use std::time::{Duration, Instant};

mod common;
use common::*;

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Exit 2 and a message containing every one of `needles`, no panic.
fn assert_bad_input(o: &Output, needles: &[&str]) {
    let e = stderr(o);
    assert_eq!(o.status.code(), Some(2), "stderr: {e}");
    assert!(!e.contains("panicked"), "{e}");
    for n in needles {
        assert!(e.contains(n), "missing {n:?} in: {e}");
    }
}

#[test]
fn endpoint_near_f64_max_is_bad_input_not_a_spade_panic() {
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "d.wkt", SQUARE_WITH_HOLE);
    let o = run(&[
        "path",
        "--domain",
        s(&f),
        "--from",
        "1,1",
        "--to",
        "3,1e308",
    ]);
    assert_bad_input(&o, &["--to", "2^201"]);
    // One bad row does not kill the file: it is `outside`.
    let q = write(dir.path(), "q.csv", "sx,sy,tx,ty\n1,1,3,1e308\n1,1,9,1\n");
    let o = run(&["distances", "--domain", s(&f), "--queries", s(&q)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let rows: Vec<String> = stdout(&o).lines().map(String::from).collect();
    assert!(rows[1].ends_with(",,outside"), "{rows:?}");
    assert!(rows[2].ends_with(",ok"), "{rows:?}");
    // The obstacle game's start.
    let o = run(&[
        "play",
        "--domain",
        s(&f),
        "--tracker",
        "greedy",
        "--target",
        "flee",
        "--sensor",
        "relative",
        "--tracker-start",
        "1e308,1",
        "--script",
        s(&q),
        "--out",
        s(&dir.path().join("o")),
    ]);
    assert_bad_input(&o, &["--tracker-start"]);
}

#[test]
fn distances_status_blocked_is_told_apart_from_outside() {
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "d.wkt", SQUARE_WITH_HOLE);
    let q = write(dir.path(), "q.csv", "sx,sy,tx,ty\n5,5,1,1\n-3,1,1,1\n");
    let o = run(&["distances", "--domain", s(&f), "--queries", s(&q)]);
    assert_eq!(
        stdout(&o),
        "sx,sy,tx,ty,length,status\n5.0,5.0,1.0,1.0,,blocked\n-3.0,1.0,1.0,1.0,,outside\n"
    );
}

/// `path` and `play --json` panicked when stdout failed.
#[test]
fn a_full_stdout_is_exit_2_with_a_message() {
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        eprintln!("SKIPPED a_full_stdout_is_exit_2_with_a_message: no /dev/full here");
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "d.wkt", SQUARE_WITH_HOLE);
    let o = bin()
        .args([
            "path",
            "--domain",
            s(&f),
            "--from",
            "1,5",
            "--to",
            "9,5",
            "--json",
        ])
        .stdout(Stdio::from(full.try_clone().unwrap()))
        .output()
        .unwrap();
    assert_bad_input(&o, &["cannot write to standard output"]);
    let out = dir.path().join("game");
    let o = bin()
        .args([
            "play",
            "--tracker",
            "greedy",
            "--target",
            "tangent",
            "--sensor",
            "relative",
            "--time",
            "1",
            "--out",
            s(&out),
            "--json",
        ])
        .stdout(Stdio::from(full))
        .output()
        .unwrap();
    assert_bad_input(&o, &["cannot write to standard output"]);
}

/// A closed pipe (`trackability ... | head -0`) ends quietly, no panic.
#[test]
fn a_closed_pipe_ends_quietly() {
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "d.wkt", SQUARE_WITH_HOLE);
    let mut q = String::from("sx,sy,tx,ty\n");
    for _ in 0..20_000 {
        q.push_str("1,5,9,5\n");
    }
    let q = write(dir.path(), "q.csv", &q);
    let mut child = bin()
        .args(["distances", "--domain", s(&f), "--queries", s(&q)])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let o = child.wait_with_output().unwrap();
    let e = stderr(&o);
    assert!(!e.contains("panicked"), "{e}");
    assert_ne!(o.status.code(), Some(101), "{e}");
}

/// `--script` waypoints inside an obstacle made the target stand still
/// with exit 0.
#[test]
fn a_script_waypoint_inside_an_obstacle_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "d.wkt", SQUARE_WITH_HOLE);
    let w = write(dir.path(), "w.csv", "x,y\n1,1\n5,5\n9,9\n");
    let o = run(&[
        "play",
        "--domain",
        s(&f),
        "--tracker",
        "greedy",
        "--target",
        "scripted",
        "--script",
        s(&w),
        "--tracker-start",
        "1,9",
        "--sensor",
        "geodesic",
        "--out",
        s(&dir.path().join("o")),
    ]);
    assert_bad_input(&o, &["waypoint 2 (5.0, 5.0)", "inside an obstacle"]);
}

/// `play --domain ... --dim 3` (and --d0, --seed, --eps) were silently
/// ignored by the obstacle game; sweep ignored them for fixtures.
#[test]
fn plane_only_options_are_refused_by_obstacle_games() {
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "d.wkt", SQUARE_WITH_HOLE);
    let w = write(dir.path(), "w.csv", "x,y\n9,9\n");
    for (option, value) in [
        ("--dim", "3"),
        ("--d0", "2"),
        ("--seed", "7"),
        ("--eps", "1"),
    ] {
        let o = run(&[
            "play",
            "--domain",
            s(&f),
            "--tracker",
            "greedy",
            "--target",
            "scripted",
            "--script",
            s(&w),
            "--tracker-start",
            "1,9",
            "--sensor",
            "geodesic",
            option,
            value,
            "--out",
            s(&dir.path().join("o")),
        ]);
        assert_bad_input(&o, &[option, "does not apply"]);
        let o = run(&[
            "sweep",
            "--fixture",
            "u-trap-lambda2",
            "--target",
            "u-trap",
            option,
            value,
            "--out",
            s(&dir.path().join("sw")),
        ]);
        assert_bad_input(&o, &[option, "does not apply"]);
    }
}

/// The phase target forward-simulated ceil(2 d/dt) steps whatever the
/// horizon: `--d0 1e308 --time 0.02` never ended.
#[test]
fn forward_simulation_never_plans_past_the_horizon() {
    let dir = tempfile::tempdir().unwrap();
    let t0 = Instant::now();
    let o = play(
        "greedy",
        "phase",
        "relative",
        &[
            "--d0",
            "1e12",
            "--time",
            "0.02",
            "--out",
            s(&dir.path().join("o")),
        ],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(t0.elapsed() < Duration::from_secs(20));
    // At 1e308 positions overflow: a typed rule violation, not a hang.
    let o = play(
        "greedy",
        "phase",
        "relative",
        &[
            "--d0",
            "1e308",
            "--time",
            "0.02",
            "--out",
            s(&dir.path().join("o2")),
        ],
    );
    assert!(matches!(o.status.code(), Some(0 | 2)), "{}", stderr(&o));
    assert!(!stderr(&o).contains("panicked"));
}

#[test]
fn the_step_cap_refuses_a_run_before_it_starts() {
    let dir = tempfile::tempdir().unwrap();
    let o = play(
        "greedy",
        "tangent",
        "relative",
        &["--time", "1e9", "--out", s(&dir.path().join("o"))],
    );
    assert_bad_input(&o, &["--max-steps", "100000000"]);
    let o = play(
        "greedy",
        "tangent",
        "relative",
        &[
            "--time",
            "10",
            "--max-steps",
            "500",
            "--out",
            s(&dir.path().join("o")),
        ],
    );
    assert_bad_input(&o, &["--max-steps", "1000 steps"]);
    // Forward simulations count: 900 game steps fit in 1000, but the phase
    // target's plans do not.
    let o = play(
        "greedy",
        "phase",
        "relative",
        &[
            "--time",
            "9",
            "--max-steps",
            "1000",
            "--out",
            s(&dir.path().join("o")),
        ],
    );
    assert_bad_input(&o, &["--max-steps", "forward simulations"]);
    let o = run(&[
        "play",
        "--fixture",
        "u-trap-lambda2",
        "--tracker",
        "greedy",
        "--target",
        "u-trap",
        "--sensor",
        "relative",
        "--max-steps",
        "100",
        "--out",
        s(&dir.path().join("o")),
    ]);
    assert_bad_input(&o, &["--max-steps"]);
}

#[test]
fn the_vertex_cap_refuses_a_large_domain_while_reading() {
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "d.wkt", SQUARE_WITH_HOLE);
    let o = run(&[
        "path",
        "--domain",
        s(&f),
        "--from",
        "1,5",
        "--to",
        "9,5",
        "--max-vertices",
        "6",
    ]);
    assert_bad_input(&o, &["--max-vertices", "more than 6 vertices"]);
}

/// Guards the abort (SIGABRT after gigabytes): `--fixture
/// phase-gadget-lambda1e10` asked for about 1e11 rungs.
#[test]
fn a_fixture_too_large_is_refused_naming_the_cap() {
    let dir = tempfile::tempdir().unwrap();
    let o = run(&[
        "play",
        "--fixture",
        "phase-gadget-lambda1e10",
        "--tracker",
        "greedy",
        "--target",
        "gadget",
        "--sensor",
        "geodesic",
        "--out",
        s(&dir.path().join("o")),
    ]);
    assert_bad_input(&o, &["MAX_GADGET_VERTICES", "2000000"]);
}

/// Guards the 9 GB run folder: a game of 50 million steps wrote every step
/// to trajectory.csv and every point into the pictures. Rows are capped by
/// `--max-samples` (the stride on stderr and in summary.json), pictures by
/// their own cap.
#[test]
fn long_games_are_recorded_with_a_stride_and_the_final_state() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    let o = play(
        "greedy",
        "tangent",
        "relative",
        &["--time", "100", "--max-samples", "100", "--out", s(&out)],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("one row every 100 steps"),
        "{}",
        stderr(&o)
    );
    let csv = std::fs::read_to_string(out.join("trajectory.csv")).unwrap();
    let rows: Vec<&str> = csv.lines().skip(1).collect();
    assert!(rows.len() <= 102, "{} rows", rows.len());
    assert!(
        rows.last().unwrap().starts_with("100.0,"),
        "{}",
        rows.last().unwrap()
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["record_every"], 100);
    assert_eq!(summary["steps_checked"], 10_000);
}

/// A bad `--dt` in a fixture game was reported as a bad horizon.
#[test]
fn a_bad_dt_in_a_fixture_game_is_named_as_dt() {
    let dir = tempfile::tempdir().unwrap();
    for dt in ["0", "-1", "nan"] {
        let o = run(&[
            "play",
            "--fixture",
            "u-trap-lambda2",
            "--tracker",
            "greedy",
            "--target",
            "gadget",
            "--sensor",
            "geodesic",
            "--dt",
            dt,
            "--out",
            s(&dir.path().join("o")),
        ]);
        assert_bad_input(&o, &["--dt", "dt must be"]);
    }
}

/// Guards the silent "invalid domain" without a place: validity errors
/// give the coordinates of the crossing, as GEOS does.
#[test]
fn validity_errors_give_the_coordinates_of_the_crossing() {
    let dir = tempfile::tempdir().unwrap();
    let f = write(
        dir.path(),
        "bow.wkt",
        "POLYGON((0 0,10 0,0 10,10 10,0 0))\n",
    );
    let o = run(&["path", "--domain", s(&f), "--from", "1,1", "--to", "2,1"]);
    assert_bad_input(&o, &["self-intersection", "near (5.0, 5.0)"]);
}

/// `dt = 0` saturated the step count; the command line refused it, the
/// library did not.
#[test]
fn dt_zero_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let o = play(
        "greedy",
        "tangent",
        "relative",
        &["--dt", "0", "--out", s(&dir.path().join("o"))],
    );
    assert_bad_input(&o, &["dt must be"]);
}

/// One bad run (`--d0 1,2,1e308`) lost every other run of the sweep.
#[test]
fn a_failed_sweep_run_keeps_its_row_and_the_others() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sw");
    let o = run(&[
        "sweep",
        "--target",
        "tangent",
        "--d0",
        "1,-2,3",
        "--time",
        "2",
        "--out",
        s(&out),
    ]);
    assert_bad_input(&o, &["1 of 3 runs failed", "d0 -2.0", "d0 must be"]);
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 4, "{csv}");
    assert!(lines[0].ends_with(",error"));
    assert!(
        lines[1].contains(",ok,") && lines[3].contains(",ok,"),
        "{csv}"
    );
    assert!(
        lines[2].contains(",error,") && lines[2].contains("d0 must be"),
        "{csv}"
    );
    let cols = lines[0].split(',').count();
    assert!(lines.iter().all(|l| l.split(',').count() >= cols), "{csv}");
    // Fixtures: u-trap on the decoy comb fails, the trap runs are kept.
    let out = dir.path().join("sw2");
    let o = run(&[
        "sweep",
        "--fixture",
        "u-trap-lambda2,decoy-comb-lambda4",
        "--target",
        "u-trap",
        "--out",
        s(&out),
    ]);
    assert_bad_input(&o, &["1 of 2 runs failed", "decoy-comb-lambda4"]);
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    assert_eq!(
        csv.lines().filter(|l| l.contains(",error,")).count(),
        1,
        "{csv}"
    );
    assert_eq!(
        csv.lines().filter(|l| l.contains(",ok,")).count(),
        1,
        "{csv}"
    );
}

/// A run folder is written whole or not at all: a failing run leaves the
/// previous run's files, and a folder that is not a run is never replaced.
#[test]
fn a_run_folder_never_mixes_two_runs() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("game");
    let o = play(
        "greedy",
        "tangent",
        "relative",
        &["--time", "1", "--out", s(&out)],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let before = std::fs::read(out.join("trajectory.csv")).unwrap();
    // A second run that fails (a rule violation cannot happen here; a bad
    // script file stops it before anything is written).
    let o = run(&[
        "play",
        "--tracker",
        "greedy",
        "--target",
        "scripted",
        "--script",
        s(&dir.path().join("missing.csv")),
        "--sensor",
        "relative",
        "--out",
        s(&out),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(std::fs::read(out.join("trajectory.csv")).unwrap(), before);
    let names: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(
        names,
        vec!["game".to_string()],
        "no staging folder left behind"
    );
    let mine = dir.path().join("thesis");
    std::fs::create_dir(&mine).unwrap();
    std::fs::write(mine.join("chapter1.tex"), "x").unwrap();
    let o = play(
        "greedy",
        "tangent",
        "relative",
        &["--time", "1", "--out", s(&mine)],
    );
    assert_bad_input(&o, &["not a run folder"]);
    assert!(mine.join("chapter1.tex").exists());
}

/// Domain-file errors printed their text two or three times and echoed
/// whole tokens.
#[test]
fn a_file_error_is_one_message_with_a_short_excerpt() {
    let dir = tempfile::tempdir().unwrap();
    let long = "7".repeat(100_000);
    let f = write(
        dir.path(),
        "d.poly",
        &format!("poly 1 1\n3 0 0 1 0 0 x{long}\n"),
    );
    let o = run(&[
        "path",
        "--domain",
        s(&f),
        "--from",
        "0.1,0.1",
        "--to",
        "0.2,0.2",
    ]);
    assert_bad_input(&o, &["d.poly", "line 2"]);
    let e = stderr(&o);
    assert!(e.len() < 400, "{} characters: {e}", e.len());
    assert_eq!(e.matches("line 2").count(), 1, "{e}");
    let f = write(
        dir.path(),
        "d.wkt",
        "POLYGON ((0 0, 4 0, 4 4, 0 0)) POLYGON",
    );
    let o = run(&[
        "path",
        "--domain",
        s(&f),
        "--from",
        "1,0.5",
        "--to",
        "3,0.5",
    ]);
    assert_bad_input(&o, &["d.wkt", "column 32"]);
    assert_eq!(stderr(&o).matches("column 32").count(), 1, "{}", stderr(&o));
}

/// Numbers in messages in the shortest form, not 300-digit expansions.
#[test]
fn numbers_in_messages_are_short() {
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "d.wkt", SQUARE_WITH_HOLE);
    let o = run(&["path", "--domain", s(&f), "--from", "1e60,1", "--to", "9,5"]);
    assert_bad_input(&o, &["1e60"]);
    assert!(stderr(&o).len() < 200, "{}", stderr(&o));
}

#[test]
fn geojson_loads_print_a_one_line_summary() {
    let dir = tempfile::tempdir().unwrap();
    let f = write(
        dir.path(),
        "d.geojson",
        r#"{"type":"FeatureCollection","features":[
        {"type":"Feature","properties":{"role":"Domain"},"geometry":{"type":"Polygon","coordinates":[[[0,0],[10,0],[10,10],[0,10],[0,0]]]}},
        {"type":"Feature","properties":{"role":"OBSTACLE"},"geometry":{"type":"Polygon","coordinates":[[[4,0],[6,0],[6,8],[4,8],[4,0]]]}}]}"#,
    );
    let o = run(&[
        "path",
        "--domain",
        s(&f),
        "--from",
        "1,1",
        "--to",
        "9,1",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("1 domain polygon, 1 obstacle, 0 ignored"),
        "{}",
        stderr(&o)
    );
    let doc: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert!(
        doc["length"].as_f64().unwrap() > 17.0,
        "around the wall, not through it: {doc}"
    );
    let o = run(&[
        "path",
        "--domain",
        s(&f),
        "--from",
        "1,1",
        "--to",
        "9,1",
        "--obstacles-only",
        "--margin",
        "1",
    ]);
    // Both polygons are obstacles now: the room covers the start.
    assert_bad_input(&o, &["1 domain polygon, 2 obstacles", "inside an obstacle"]);
}

/// Tracker parameters reach the tracker, and one it does not take is
/// refused naming both (they were not options before).
#[test]
fn tracker_parameters_are_taken_or_refused() {
    let dir = tempfile::tempdir().unwrap();
    let folder = dir.path().join("o");
    let out = s(&folder);
    let o = play(
        "averaging",
        "tangent",
        "relative",
        &["--window", "3", "--out", out],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let o = play(
        "greedy",
        "tangent",
        "relative",
        &["--window", "3", "--out", out],
    );
    assert_bad_input(&o, &["--tracker", "window is not a parameter"]);
}

/// delayed-greedy takes its wait from a tree or trap fixture; on a domain
/// file it needs --wait, a typed refusal naming it.
#[test]
fn delayed_greedy_needs_a_wait_where_no_fixture_gives_one() {
    let dir = tempfile::tempdir().unwrap();
    let folder = dir.path().join("o");
    let out = s(&folder);
    let o = run(&[
        "play",
        "--fixture",
        "u-trap-lambda2",
        "--tracker",
        "delayed-greedy",
        "--target",
        "u-trap",
        "--sensor",
        "relative",
        "--out",
        out,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(folder.join("trajectory.csv")).unwrap();
    // It stands still through the first phase's duration (1 + 1/2) d0.
    let still: Vec<&str> = csv
        .lines()
        .skip(1)
        .filter(|l| l.split(',').next().unwrap().parse::<f64>().unwrap() < 1.4)
        .collect();
    let start: Vec<&str> = still[0].split(',').collect();
    assert!(still.iter().all(|l| {
        let c: Vec<&str> = l.split(',').collect();
        c[1] == start[1] && c[2] == start[2]
    }));
    let domain = write(dir.path(), "d.wkt", SQUARE_WITH_HOLE);
    let script = write(dir.path(), "s.csv", "x,y\n5,7\n9,9\n");
    let o = run(&[
        "play",
        "--domain",
        s(&domain),
        "--tracker",
        "delayed-greedy",
        "--target",
        "scripted",
        "--script",
        s(&script),
        "--tracker-start",
        "1,1",
        "--sensor",
        "geodesic",
        "--out",
        out,
    ]);
    assert_bad_input(&o, &["--tracker", "delayed-greedy", "--wait W is needed"]);
}

/// Obstacle games recorded every step whatever their length; they stride
/// as plane games do (every step still checked).
#[test]
fn long_obstacle_games_are_recorded_with_a_stride() {
    let dir = tempfile::tempdir().unwrap();
    let folder = dir.path().join("o");
    let o = run(&[
        "play",
        "--fixture",
        "u-trap-lambda2",
        "--tracker",
        "greedy",
        "--target",
        "u-trap",
        "--sensor",
        "relative",
        "--max-samples",
        "50",
        "--out",
        s(&folder),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("one row every 28 steps"),
        "{}",
        stderr(&o)
    );
    let rows = std::fs::read_to_string(folder.join("trajectory.csv"))
        .unwrap()
        .lines()
        .count()
        - 1;
    assert!((50..=60).contains(&rows), "{rows} rows");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(folder.join("summary.json")).unwrap())
            .unwrap();
    assert_eq!(summary["record_every"], 28);
    assert_eq!(summary["steps_checked"], 1400);
}

/// An endpoint outside the domain names the domain's extent (a user with
/// coordinates in another frame sees it at once).
#[test]
fn an_endpoint_outside_the_domain_names_its_extent() {
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "d.wkt", SQUARE_WITH_HOLE);
    let o = run(&["path", "--domain", s(&f), "--from", "-5,1", "--to", "1,1"]);
    assert_bad_input(
        &o,
        &[
            "start point (-5.0, 1.0)",
            "outside the domain",
            "spans x 0.0 to 10.0 and y 0.0 to 10.0",
        ],
    );
}

/// `--pinch-points closed` keeps a path from crossing where two obstacles
/// touch at a corner; the default for WKT lets it through.
#[test]
fn pinch_points_can_be_closed_from_the_command_line() {
    let dir = tempfile::tempdir().unwrap();
    let f = write(
        dir.path(),
        "d.wkt",
        "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (2 2, 2 5, 5 5, 5 2, 2 2), (5 5, 5 8, 8 8, 8 5, 5 5))",
    );
    let length = |extra: &[&str]| -> f64 {
        let mut args = vec![
            "path",
            "--domain",
            s(&f),
            "--from",
            "4,6",
            "--to",
            "6,4",
            "--json",
        ];
        args.extend_from_slice(extra);
        let o = run(&args);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let v: serde_json::Value = serde_json::from_str(stdout(&o).trim()).unwrap();
        v["length"].as_f64().unwrap()
    };
    let through = length(&[]);
    assert!((through - 8f64.sqrt()).abs() < 1e-12, "{through}");
    assert_eq!(length(&["--pinch-points", "passable"]), through);
    let around = length(&["--pinch-points", "closed"]);
    assert!(around > through + 1.0, "{around}");
    let o = run(&[
        "path",
        "--domain",
        s(&f),
        "--from",
        "4,6",
        "--to",
        "6,4",
        "--pinch-points",
        "open",
    ]);
    assert_eq!(o.status.code(), Some(2));
}

/// An endpoint inside an obstacle names the obstacle and the nearest free
/// point; `--snap` moves it there and says how far (JSON `snapped`).
#[test]
fn an_endpoint_in_an_obstacle_names_it_and_snaps_on_request() {
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "d.wkt", SQUARE_WITH_HOLE);
    let o = run(&["path", "--domain", s(&f), "--from", "4.5,5", "--to", "1,1"]);
    assert_bad_input(
        &o,
        &[
            "inside an obstacle (hole 0 of polygon 0)",
            "nearest free point is (4.0, 5.0), 0.5 away",
            "--snap",
        ],
    );
    let o = run(&[
        "path",
        "--domain",
        s(&f),
        "--from",
        "4.5,5",
        "--to",
        "1,1",
        "--snap",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stderr(&o).contains("snapped the start point (4.5, 5.0) to (4.0, 5.0), 0.5 away"));
    let v: serde_json::Value = serde_json::from_str(stdout(&o).trim()).unwrap();
    assert_eq!(v["snapped"]["start"], 0.5);
    assert_eq!(v["snapped"]["goal"], 0.0);
    assert_eq!(v["points"][0], serde_json::json!([4.0, 5.0]));
}

/// The obstacle that holds an endpoint is named as the input gave it, not
/// as the union merged it: a GeoJSON feature by index and id (both
/// features where two overlapping ones hold the point), a grid map's cell
/// by column and row.
#[test]
fn an_endpoint_in_an_obstacle_names_its_feature_or_cell() {
    let dir = tempfile::tempdir().unwrap();
    let doc = serde_json::json!({
        "type": "FeatureCollection",
        "features": [
            {"type": "Feature", "properties": {"role": "domain"},
             "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [10, 0], [10, 10], [0, 10], [0, 0]]]}},
            {"type": "Feature", "id": "B12", "properties": {"role": "obstacle"},
             "geometry": {"type": "Polygon", "coordinates": [[[2, 2], [5, 2], [5, 5], [2, 5], [2, 2]]]}},
            {"type": "Feature", "properties": {"role": "obstacle", "id": 7},
             "geometry": {"type": "Polygon", "coordinates": [[[4, 4], [7, 4], [7, 7], [4, 7], [4, 4]]]}}
        ]
    });
    let f = write(dir.path(), "d.geojson", &doc.to_string());
    let o = run(&["path", "--domain", s(&f), "--from", "3,3", "--to", "9,1"]);
    assert_bad_input(&o, &["inside an obstacle (feature 1 (id \"B12\"))"]);
    let o = run(&[
        "path",
        "--domain",
        s(&f),
        "--from",
        "4.5,4.5",
        "--to",
        "9,1",
    ]);
    assert_bad_input(
        &o,
        &[
            "(feature 1 (id \"B12\") and feature 2 (id \"7\"))",
            "--snap",
        ],
    );
    let map = write(
        dir.path(),
        "m.map",
        "type octile\nheight 3\nwidth 4\nmap\n....\n.@@.\n....\n",
    );
    let o = run(&[
        "path",
        "--domain",
        s(&map),
        "--from",
        "2.5,1.5",
        "--to",
        "0.5,0.5",
    ]);
    assert_bad_input(&o, &["(cell (2, 1))", "nearest free point"]);
}

/// `distances --snap` answers queries with endpoints in obstacles from the
/// nearest free points and records how far each endpoint moved.
#[test]
fn distances_snap_moves_endpoints_and_records_how_far() {
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "d.wkt", SQUARE_WITH_HOLE);
    let q = write(dir.path(), "q.csv", "sx,sy,tx,ty\n4.5,5,1,1\n1,1,9,9\n");
    let o = run(&["distances", "--domain", s(&f), "--queries", s(&q), "--snap"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = stdout(&o);
    let rows: Vec<&str> = out.lines().collect();
    assert_eq!(
        rows[0],
        "sx,sy,tx,ty,length,status,snapped_start,snapped_goal"
    );
    assert!(rows[1].ends_with(",ok,0.5,0.0"), "{}", rows[1]);
    assert!(rows[2].ends_with(",ok,0.0,0.0"), "{}", rows[2]);
    // Without --snap the first query is blocked.
    let o = run(&["distances", "--domain", s(&f), "--queries", s(&q)]);
    assert!(stdout(&o).lines().nth(1).unwrap().ends_with(",,blocked"));
}

/// `--radius R`: the path keeps clearance R (it bends further round the
/// obstacle and is longer), a passage narrower than 2R closes (exit 1),
/// and a bad radius is bad input naming the option.
#[test]
fn a_robot_radius_keeps_its_clearance_and_closes_narrow_passages() {
    let dir = tempfile::tempdir().unwrap();
    // Two walls 1.5 apart across a room.
    let f = write(
        dir.path(),
        "gap.wkt",
        "POLYGON((0 0,20 0,20 20,0 20,0 0),(5 0,6 0,6 9.25,5 9.25,5 0),(5 10.75,6 10.75,6 20,5 20,5 10.75))",
    );
    let path = |radius: &str| {
        run(&[
            "path",
            "--domain",
            s(&f),
            "--from",
            "2,3",
            "--to",
            "9,3",
            "--json",
            "--radius",
            radius,
        ])
    };
    let point = run(&[
        "path",
        "--domain",
        s(&f),
        "--from",
        "2,3",
        "--to",
        "9,3",
        "--json",
    ]);
    let thin = path("0.7");
    assert_eq!(thin.status.code(), Some(0), "{}", stderr(&thin));
    let length = |o: &Output| {
        serde_json::from_str::<serde_json::Value>(stdout(o).trim()).unwrap()["length"]
            .as_f64()
            .unwrap()
    };
    assert!(length(&thin) > length(&point) + 0.5);
    let v: serde_json::Value = serde_json::from_str(stdout(&thin).trim()).unwrap();
    for q in v["points"].as_array().unwrap() {
        let (x, y) = (q[0].as_f64().unwrap(), q[1].as_f64().unwrap());
        // Every waypoint at least 0.7 from the walls' corners and sides.
        let to_wall = |x0: f64, x1: f64, y0: f64, y1: f64| {
            let dx = (x0 - x).max(0.0).max(x - x1);
            let dy = (y0 - y).max(0.0).max(y - y1);
            (dx * dx + dy * dy).sqrt()
        };
        assert!(to_wall(5.0, 6.0, 0.0, 9.25) >= 0.7 - 1e-9, "{q}");
        assert!(to_wall(5.0, 6.0, 10.75, 20.0) >= 0.7 - 1e-9, "{q}");
    }
    let fat = path("0.8");
    assert_eq!(fat.status.code(), Some(1), "{}", stderr(&fat));
    assert_eq!(
        serde_json::from_str::<serde_json::Value>(stdout(&fat).trim()).unwrap()["status"],
        "unreachable"
    );
    assert_bad_input(&path("-1"), &["--radius -1", "finite number >= 0"]);
    assert_bad_input(&path("30"), &["fits nowhere"]);
}

/// A ROS map (YAML + PGM, shipped in examples/data): paths in metres, the
/// unknown patch blocked unless `--unknown free`, a point in it named by
/// its pixel, a missing image named by its path.
#[test]
fn a_ros_map_reads_with_its_origin_resolution_and_unknown_cells() {
    let yaml = "examples/data/lab.yaml";
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let at = |args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_trackability"))
            .current_dir(&root)
            .args(args)
            .output()
            .unwrap()
    };
    let o = at(&[
        "path",
        "--domain",
        yaml,
        "--from",
        "-0.9,-0.4",
        "--to",
        "0.9,0.9",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let o = at(&[
        "path", "--domain", yaml, "--from", "0.5,-0.2", "--to", "0.9,0.9",
    ]);
    assert_bad_input(&o, &["inside an obstacle (cell (30, 24))"]);
    let o = at(&[
        "path",
        "--domain",
        yaml,
        "--from",
        "0.5,-0.2",
        "--to",
        "0.9,0.9",
        "--unknown",
        "free",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let dir = tempfile::tempdir().unwrap();
    let lost = write(
        dir.path(),
        "lost.yaml",
        "image: nowhere.pgm\nresolution: 1\norigin: [0, 0, 0]\n",
    );
    let o = run(&["path", "--domain", s(&lost), "--from", "0,0", "--to", "1,1"]);
    assert_bad_input(&o, &["nowhere.pgm", "cannot read"]);
    let rotated = write(
        dir.path(),
        "rotated.yaml",
        "image: lab.pgm\nresolution: 1\norigin: [0, 0, 1.57]\n",
    );
    let o = run(&[
        "path",
        "--domain",
        s(&rotated),
        "--from",
        "0,0",
        "--to",
        "1,1",
    ]);
    assert_bad_input(&o, &["line 3", "yaw of 1.57"]);
}

/// `sweep --shard K/N` splits the runs by id (shards disjoint, together the
/// whole sweep, whatever machine runs them), and `--resume` keeps the
/// finished rows, runs the missing and the failed ones again, and writes
/// the same rows a sweep from scratch writes.
#[test]
fn sweep_shards_split_the_runs_and_resume_finishes_them() {
    let dir = tempfile::tempdir().unwrap();
    let sweep = |out: &Path, extra: &[&str]| {
        let mut args = vec![
            "sweep",
            "--tracker",
            "greedy,modified-greedy",
            "--target",
            "tangent,phase",
            "--lambda",
            "2,4",
            "--time",
            "2",
            "--out",
            s(out),
        ];
        args.extend_from_slice(extra);
        run(&args)
    };
    let rows = |out: &Path| -> Vec<String> {
        let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
        let mut r: Vec<String> = csv.lines().skip(1).map(String::from).collect();
        r.sort();
        r
    };
    let full = dir.path().join("full");
    assert_eq!(sweep(&full, &[]).status.code(), Some(0));
    let all = rows(&full);
    assert_eq!(all.len(), 8);
    // Shards: disjoint, and together every run once.
    let mut union = Vec::new();
    for k in 1..=3 {
        let out = dir.path().join(format!("shard{k}"));
        let shard = format!("{k}/3");
        let o = sweep(&out, &["--shard", &shard]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        union.extend(rows(&out));
    }
    union.sort();
    assert_eq!(union, all, "the shards' rows are the full sweep's");
    let o = sweep(&dir.path().join("bad"), &["--shard", "4/3"]);
    assert_eq!(o.status.code(), Some(2));
    // Resume: a row lost and a row failed are run again; the rest is kept.
    let csv = std::fs::read_to_string(full.join("sweep.csv")).unwrap();
    let mut lines: Vec<String> = csv.lines().map(String::from).collect();
    lines.remove(3);
    let cells: Vec<&str> = lines[1].split(',').collect();
    let failed = format!("{},error,,,,,,,,,interrupted", cells[..13].join(","));
    lines[1] = failed;
    std::fs::write(full.join("sweep.csv"), lines.join("\n") + "\n").unwrap();
    let o = sweep(&full, &["--resume"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("resuming: 6 finished runs kept"),
        "{}",
        stderr(&o)
    );
    assert_eq!(
        rows(&full),
        all,
        "the resumed sweep has every row, as computed from scratch"
    );
    // Nothing left to do: a second resume keeps all 8.
    let o = sweep(&full, &["--resume"]);
    assert!(stderr(&o).contains("resuming: 8 finished runs kept"));
    assert_eq!(rows(&full), all);
}

/// Growing a large domain's obstacles takes seconds: `--radius` says so
/// on stderr before it starts (from INFLATE_NOTICE_VERTICES = 2,000
/// vertices on), and stays quiet on small domains.
#[test]
fn a_long_inflation_says_what_it_is_doing() {
    let dir = tempfile::tempdir().unwrap();
    let mut wkt = String::from("POLYGON((0 0,100 0,100 60,0 60,0 0)");
    for i in 0..25 {
        for j in 0..20 {
            let (x, y) = (1.0 + 4.0 * f64::from(i), 1.0 + 3.0 * f64::from(j));
            wkt.push_str(&format!(
                ",({x} {y},{x} {},{} {},{} {y},{x} {y})",
                y + 1.0,
                x + 1.0,
                y + 1.0,
                x + 1.0
            ));
        }
    }
    wkt.push(')');
    let f = write(dir.path(), "many.wkt", &wkt);
    let o = run(&[
        "path",
        "--domain",
        s(&f),
        "--from",
        "0.2,0.2",
        "--to",
        "99.8,59.8",
        "--radius",
        "0.1",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("growing the obstacles of 2004 vertices by the radius 0.1"),
        "{}",
        stderr(&o)
    );
    let small = write(dir.path(), "d.wkt", SQUARE_WITH_HOLE);
    let o = run(&[
        "path",
        "--domain",
        s(&small),
        "--from",
        "1,1",
        "--to",
        "9,9",
        "--radius",
        "0.1",
    ]);
    assert!(!stderr(&o).contains("growing"), "{}", stderr(&o));
}
