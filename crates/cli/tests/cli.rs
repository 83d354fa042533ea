//! The command-line contract: outputs, JSON keys, exit codes 0/1/2 and the
//! messages for bad input.
// Test helpers unwrap: a failure there is a failed test.
#![allow(clippy::unwrap_used)]

use std::path::Path;

mod common;
use common::*;

#[test]
fn path_prints_length_and_waypoints_and_json() {
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "d.wkt", SQUARE_WITH_HOLE);
    let o = run(&[
        "path",
        "--domain",
        f.to_str().unwrap(),
        "--from",
        "1,5",
        "--to",
        "9,5",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = stdout(&o);
    let expected = 2.0 * 10f64.sqrt() + 2.0;
    assert_eq!(out.lines().next().unwrap(), format!("length {expected:?}"));
    assert_eq!(out.lines().nth(1).unwrap(), "1.0 5.0");
    for engine in ["mesh", "visibility"] {
        let o = run(&[
            "path",
            "--domain",
            f.to_str().unwrap(),
            "--from",
            "1,5",
            "--to",
            "9,5",
            "--engine",
            engine,
            "--json",
        ]);
        assert_eq!(o.status.code(), Some(0));
        let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("only JSON on stdout");
        assert_eq!(v["schema"], 1);
        assert_eq!(v["status"], "ok");
        assert_eq!(v["length"].as_f64().unwrap(), expected);
        assert_eq!(v["points"][0], serde_json::json!([1.0, 5.0]));
        assert_eq!(v["points"].as_array().unwrap().len(), 4);
    }
}

#[test]
fn negative_coordinates_work_as_values() {
    let dir = tempfile::tempdir().unwrap();
    let f = write(
        dir.path(),
        "d.wkt",
        "POLYGON ((-5 -5, 5 -5, 5 5, -5 5, -5 -5))",
    );
    let o = run(&[
        "path",
        "--domain",
        f.to_str().unwrap(),
        "--from",
        "-1,-2",
        "--to",
        "-3,-4",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["points"][0], serde_json::json!([-1.0, -2.0]));
}

#[test]
fn unreachable_exits_1() {
    let dir = tempfile::tempdir().unwrap();
    let f = write(
        dir.path(),
        "d.wkt",
        "MULTIPOLYGON (((0 0, 1 0, 1 1, 0 1, 0 0)), ((2 0, 3 0, 3 1, 2 1, 2 0)))",
    );
    let o = run(&[
        "path",
        "--domain",
        f.to_str().unwrap(),
        "--from",
        "0.5,0.5",
        "--to",
        "2.5,0.5",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v, serde_json::json!({"schema": 1, "status": "unreachable"}));
}

#[test]
fn bad_input_exits_2_with_a_message_naming_what_and_where() {
    let dir = tempfile::tempdir().unwrap();
    let good = write(dir.path(), "d.wkt", SQUARE_WITH_HOLE);
    let g = good.to_str().unwrap();
    let cases: Vec<(Vec<String>, &str)> = vec![
        (
            vec!["--from".into(), "5,5".into(), "--to".into(), "1,1".into()],
            "start point (5.0, 5.0) is not in free space: it is inside an obstacle",
        ),
        (
            vec!["--from".into(), "1,1".into(), "--to".into(), "50,1".into()],
            "goal point (50.0, 1.0) is not in free space: it is outside the domain",
        ),
        (
            vec!["--from".into(), "1;1".into(), "--to".into(), "2,2".into()],
            "--from: expected X,Y",
        ),
        (
            vec!["--from".into(), "1,x".into(), "--to".into(), "2,2".into()],
            "--from: y is not a number",
        ),
    ];
    for (args, msg) in cases {
        let mut a = vec!["path".to_string(), "--domain".into(), g.into()];
        a.extend(args);
        let a: Vec<&str> = a.iter().map(String::as_str).collect();
        let o = run(&a);
        assert_eq!(o.status.code(), Some(2), "{a:?}");
        assert!(stderr(&o).contains(msg), "{a:?}: {}", stderr(&o));
    }
    // Unknown engine (clap's usage error is exit 2 too).
    let o = run(&[
        "path", "--domain", g, "--from", "1,1", "--to", "2,2", "--engine", "warp",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("warp"), "{}", stderr(&o));
    // Missing file, unknown extension, malformed and invalid files.
    let missing = dir.path().join("nope.poly");
    let o = run(&[
        "path",
        "--domain",
        missing.to_str().unwrap(),
        "--from",
        "1,1",
        "--to",
        "2,2",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("nope.poly: cannot read"),
        "{}",
        stderr(&o)
    );
    let files = [
        ("d.txt", "whatever", "unknown domain format"),
        (
            "bad.poly",
            "poly\n1\n1\n4 0 0 1 0 1 x 0 1\n",
            "bad.poly: line 4: expected y of vertex 2 of ring 0, found \"x\"",
        ),
        (
            "short.poly",
            "poly 1 1\n4 0 0 1 0\n",
            "unexpected end of file",
        ),
        (
            "bowtie.wkt",
            "POLYGON ((0 0, 2 2, 2 0, 0 2, 0 0))",
            "exterior ring of polygon 0 has a self-intersection",
        ),
        (
            "bad.geojson",
            "{\"type\": \"Polygon\",\n \"coordinates\": [[[0,0],[1,0]]]",
            "bad.geojson: line 2: column 31: malformed JSON",
        ),
        (
            "hole.geojson",
            r#"{"type":"Polygon","coordinates":[[[0,0],[4,0],[4,4],[0,4],[0,0]],[[5,5],[6,5],[6,6],[5,5]]]}"#,
            "interior ring 0 of polygon 0 is not inside the exterior ring",
        ),
        (
            "bad.mesh",
            "mesh\n3\n3 1\n0 0\n1 0\n0 1\n1 3 1 2 9 0 0 0\n",
            "face 1: vertex id 9 out of range",
        ),
        (
            "bad.wkt",
            "LINESTRING (0 0, 1 1)",
            "expected POLYGON or MULTIPOLYGON",
        ),
    ];
    for (name, text, msg) in files {
        let f = write(dir.path(), name, text);
        let o = run(&[
            "path",
            "--domain",
            f.to_str().unwrap(),
            "--from",
            "1,1",
            "--to",
            "2,2",
        ]);
        assert_eq!(o.status.code(), Some(2), "{name}");
        assert!(stderr(&o).contains(msg), "{name}: {}", stderr(&o));
        assert!(!stderr(&o).contains("panicked"), "{name}");
    }
}

#[test]
fn distances_from_csv_and_scen() {
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "d.wkt", SQUARE_WITH_HOLE);
    let q = write(
        dir.path(),
        "q.csv",
        "sx,sy,tx,ty\n1,5,9,5\n5,5,1,1\n-3,1,1,1\n1,1,1,1\n",
    );
    let out = dir.path().join("r.csv");
    let o = run(&[
        "distances",
        "--domain",
        f.to_str().unwrap(),
        "--queries",
        q.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stderr(&o).contains("queries/s"), "throughput on stderr");
    let text = std::fs::read_to_string(&out).unwrap();
    let l = 2.0 * 10f64.sqrt() + 2.0;
    assert_eq!(
        text,
        format!("sx,sy,tx,ty,length,status\n1.0,5.0,9.0,5.0,{l:?},ok\n5.0,5.0,1.0,1.0,,blocked\n-3.0,1.0,1.0,1.0,,outside\n1.0,1.0,1.0,1.0,0.0,ok\n")
    );
    let s = write(
        dir.path(),
        "q.scen",
        "version 1\n0\tm\t10\t10\t1\t5\t9\t5\t8.32\n",
    );
    let o = run(&[
        "distances",
        "--domain",
        f.to_str().unwrap(),
        "--scen",
        s.to_str().unwrap(),
        "--engine",
        "visibility",
    ]);
    assert_eq!(o.status.code(), Some(0));
    assert_eq!(
        stdout(&o),
        format!("sx,sy,tx,ty,length,status\n1.0,5.0,9.0,5.0,{l:?},ok\n")
    );
    let bad = write(dir.path(), "bad.csv", "sx,sy,tx,ty\n1,2,3\n");
    let o = run(&[
        "distances",
        "--domain",
        f.to_str().unwrap(),
        "--queries",
        bad.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("bad.csv: line 2: expected 4 comma-separated fields"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn demo_runs_and_engines_agree() {
    let o = run(&["demo", "--json"]);
    assert_eq!(o.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["schema"], 1);
    assert_eq!(v["status"], "ok");
}

#[test]
fn reproduce_quick_json_has_the_contract_keys_and_every_row_holds() {
    let dir = tempfile::tempdir().unwrap();
    let o = run(&[
        "reproduce",
        "--quick",
        "--json",
        "--out",
        dir.path().to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    // Not a terminal: a progress line per finished run, with the total.
    let total = "163";
    assert!(
        stderr(&o).contains(&format!("reproduce: run 1/{total} done: T1-"))
            && stderr(&o).contains(&format!("reproduce: run {total}/{total} done")),
        "{}",
        stderr(&o)
    );
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("only JSON on stdout");
    let rows = v.as_array().unwrap();
    let keys = [
        "id",
        "setting",
        "tracker",
        "target",
        "lambda",
        "sigma",
        "measured",
        "bound",
        "tolerance",
        "kind",
        "holds",
    ];
    for r in rows {
        for k in keys {
            assert!(r.get(k).is_some(), "row lacks {k}: {r}");
        }
        assert_eq!(r["holds"], true, "{r}");
        assert_eq!(r["schema"], 1);
    }
    for id in [
        "T1", "T1-slope", "T2", "T2-slope", "T1-3d", "T2-3d", "T3", "T4", "R",
    ] {
        assert!(rows.iter().any(|r| r["id"] == id), "{id}");
    }
    // rows.json holds the array --json prints.
    let file: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("rows.json")).unwrap())
            .unwrap();
    assert_eq!(file.as_array().map(Vec::len), Some(rows.len()));
    assert_eq!(file[0], rows[0]);
    assert!(dir
        .path()
        .join("runs/T1-tangent-greedy-lambda2.csv")
        .is_file());
}

#[test]
fn play_writes_trajectory_and_summary() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("g");
    let o = run(&[
        "play",
        "--tracker",
        "greedy",
        "--target",
        "phase",
        "--sensor",
        "relative",
        "--lambda",
        "4",
        "--time",
        "6",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    for k in [
        "schema",
        "version",
        "d0",
        "d_end",
        "rate",
        "phase_ends",
        "phase_rates",
        "steps_checked",
        "seed",
        "lambda",
        "sigma",
        "dt",
        "bounds",
    ] {
        assert!(v.get(k).is_some(), "summary lacks {k}");
    }
    assert_eq!(v["steps_checked"], 600);
    let csv = std::fs::read_to_string(out.join("trajectory.csv")).unwrap();
    assert!(csv.starts_with("t,px,py,qx,qy,ox,oy,d\n0.0,0.0,0.0,1.0,0.0,1.0,0.0,1.0\n"));
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(s, v);
    // 3D adds pz,qz,oz.
    let o = run(&[
        "play",
        "--tracker",
        "greedy",
        "--target",
        "tangent",
        "--sensor",
        "relative",
        "--dim",
        "3",
        "--time",
        "1",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0));
    assert!(std::fs::read_to_string(out.join("trajectory.csv"))
        .unwrap()
        .starts_with("t,px,py,qx,qy,ox,oy,d,pz,qz,oz\n"));
}

#[test]
fn play_rejects_bad_parameters_with_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    let base = [
        "play",
        "--tracker",
        "greedy",
        "--target",
        "tangent",
        "--sensor",
        "relative",
        "--out",
        out,
    ];
    let cases: &[(&[&str], &str)] = &[
        (&["--lambda", "0.5"], "lambda must be a finite number >= 1"),
        (
            &["--sigma", "0"],
            "sigma (tracker speed) must be a finite positive number",
        ),
        (
            &["--sigma", "-1"],
            "sigma (tracker speed) must be a finite positive number",
        ),
        (&["--dt", "0"], "dt must be a finite positive number"),
        (&["--dt", "500"], "no larger than the horizon"),
        (&["--lambda", "NaN"], "lambda must be a finite number >= 1"),
        (&["--dim", "4"], "--dim must be 2 or 3"),
    ];
    for (extra, msg) in cases {
        let mut a: Vec<&str> = base.to_vec();
        a.extend_from_slice(extra);
        let o = run(&a);
        assert_eq!(o.status.code(), Some(2), "{a:?}");
        assert!(stderr(&o).contains(msg), "{a:?}: {}", stderr(&o));
    }
    let o = run(&[
        "play",
        "--tracker",
        "nope",
        "--target",
        "tangent",
        "--sensor",
        "relative",
        "--out",
        out,
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("unknown tracker \"nope\""));
    let o = run(&[
        "play",
        "--tracker",
        "greedy",
        "--target",
        "tangent",
        "--sensor",
        "sonar",
        "--out",
        out,
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("unknown sensor \"sonar\""));
    let o = run(&[
        "play",
        "--tracker",
        "greedy",
        "--target",
        "tangent",
        "--sensor",
        "absolute",
        "--eps",
        "0",
        "--out",
        out,
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("eps must be a finite positive number"));
}

#[test]
fn sweep_runs_every_combination_with_run_ids() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s");
    let o = run(&[
        "sweep",
        "--tracker",
        "greedy,averaging",
        "--target",
        "phase,flee",
        "--lambda",
        "2,4",
        "--seed",
        "0,1",
        "--time",
        "4",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["runs"], 16);
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 17);
    // One schema for plane and obstacle sweeps.
    assert!(lines[0].starts_with(
        "run,fixture,tracker,target,sensor,lambda,eps,sigma,d0,time,dt,seed,dim,status,"
    ));
    let ids = |csv: &str| -> std::collections::BTreeSet<String> {
        csv.lines()
            .skip(1)
            .map(|l| l.split(',').next().unwrap().to_string())
            .collect()
    };
    let first = ids(&csv);
    assert_eq!(first.len(), 16);
    assert!(first.iter().all(|id| id.len() == 16));
    // Run ids follow the parameters: the same runs listed in another order
    // keep their ids.
    let o = run(&[
        "sweep",
        "--tracker",
        "averaging,greedy",
        "--target",
        "flee,phase",
        "--lambda",
        "4,2",
        "--seed",
        "1,0",
        "--time",
        "4",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(
        ids(&std::fs::read_to_string(out.join("sweep.csv")).unwrap()),
        first
    );
    let o = run(&["sweep", "--lambda", "2,0.3", "--out", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("lambda must be a finite number >= 1, got 0.3"));
}

#[test]
fn play_among_obstacles_with_a_domain_file() {
    let dir = tempfile::tempdir().unwrap();
    let d = write(dir.path(), "d.wkt", SQUARE_WITH_HOLE);
    let s = write(dir.path(), "s.csv", "x,y\n5,7\n9,9\n");
    let out = dir.path().join("o");
    let o = run(&[
        "play",
        "--domain",
        d.to_str().unwrap(),
        "--tracker",
        "greedy",
        "--target",
        "scripted",
        "--script",
        s.to_str().unwrap(),
        "--tracker-start",
        "5,3",
        "--sensor",
        "geodesic",
        "--lambda",
        "4",
        "--time",
        "3",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    // Geodesic around the hole: more than the straight 4 between (5,3) and (5,7).
    assert!(v["d0"].as_f64().unwrap() > 4.0 + 1e-6, "{v}");
    assert_eq!(v["sensor"], "geodesic");
    assert!(out.join("trajectory.csv").is_file() && out.join("game.svg").is_file());
    let o = run(&[
        "play",
        "--domain",
        d.to_str().unwrap(),
        "--tracker",
        "greedy",
        "--target",
        "scripted",
        "--script",
        s.to_str().unwrap(),
        "--tracker-start",
        "5,5",
        "--sensor",
        "geodesic",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("--tracker-start (5.0, 5.0) is not in free space"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn fixtures_regenerate_byte_identically_and_check_reports_differences() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let o = bin()
        .current_dir(&root)
        .args(["fixtures", "--check"])
        .output()
        .unwrap();
    assert_eq!(
        o.status.code(),
        Some(0),
        "fixtures/ is stale: {}",
        stdout(&o)
    );
    // A copy with one file changed, one missing and one extra.
    let dir = tempfile::tempdir().unwrap();
    let copy = dir.path().join("fx");
    let o = bin()
        .args(["fixtures", "--out", copy.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(o.status.success());
    let names: Vec<String> = std::fs::read_dir(&copy)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(names.len() >= 4);
    std::fs::write(copy.join(&names[0]), "tampered").unwrap();
    std::fs::remove_file(copy.join(&names[1])).unwrap();
    std::fs::write(copy.join("stray.txt"), "x").unwrap();
    let o = bin()
        .args(["fixtures", "--check", "--out", copy.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    let out = stdout(&o);
    assert!(
        out.contains("changed: ") && out.contains(&names[0]),
        "{out}"
    );
    assert!(
        out.contains("missing: ") && out.contains(&names[1]),
        "{out}"
    );
    assert!(
        out.contains("extra: ") && out.contains("stray.txt"),
        "{out}"
    );
    // Every fixture is itself a valid domain file, on which its recorded
    // paths have their recorded lengths.
    for n in names.iter().filter(|n| n.ends_with(".geojson")) {
        let f = root.join("fixtures").join(n);
        let doc: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&f).unwrap()).unwrap();
        let mut points = std::collections::BTreeMap::new();
        let mut paths = Vec::new();
        for feat in doc["features"].as_array().unwrap() {
            let props = &feat["properties"];
            let name = props["name"].as_str().unwrap_or("").to_string();
            match props["role"].as_str() {
                Some("point") => {
                    let c = &feat["geometry"]["coordinates"];
                    points.insert(name, (c[0].as_f64().unwrap(), c[1].as_f64().unwrap()));
                }
                Some("path") => {
                    if let Some(l) = props["length"].as_f64() {
                        paths.push((name, l));
                    }
                }
                _ => {}
            }
        }
        let (a, b) = {
            let mut it = points.values();
            (*it.next().unwrap(), *it.next().unwrap())
        };
        let pt = |p: (f64, f64)| format!("{:?},{:?}", p.0, p.1);
        let o = run(&[
            "path",
            "--domain",
            f.to_str().unwrap(),
            "--from",
            &pt(a),
            "--to",
            &pt(b),
            "--json",
        ]);
        assert_eq!(o.status.code(), Some(0), "{n}: {}", stderr(&o));
        // Tree fixtures: g<i>.a runs from g<i>.root to g<i>.q_a, and so on.
        for (name, length) in paths.iter().take(6) {
            let (g, end) = name.split_once('.').unwrap();
            let from = points[&format!("{g}.root")];
            let to = points[&format!("{g}.q_{end}")];
            let o = run(&[
                "path",
                "--domain",
                f.to_str().unwrap(),
                "--from",
                &pt(from),
                "--to",
                &pt(to),
                "--json",
            ]);
            let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
            let got = v["length"].as_f64().unwrap();
            assert!(
                (got - length).abs() <= 1e-9 * length,
                "{n}: {name} is {got} as a domain file, {length} in the fixture"
            );
        }
    }
}

#[test]
fn play_on_fixtures_runs_the_branch_adversaries_and_refuses_bad_combinations() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("g");
    let o = run(&[
        "play",
        "--fixture",
        "gadget-tree-k3-lambda4",
        "--tracker",
        "modified-greedy",
        "--target",
        "gadget",
        "--sensor",
        "geodesic",
        "--dt",
        "0.005",
        "--json",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["schema"], 1);
    assert_eq!(v["lambda"], 4.0);
    let rates = v["phase_rates"].as_array().unwrap();
    assert_eq!(rates.len(), 3);
    for r in rates {
        assert!(r.as_f64().unwrap() >= 0.1 - 0.01, "{v}");
    }
    assert!(out.join("trajectory.csv").exists() && out.join("game.svg").exists());
    let o = run(&[
        "play",
        "--fixture",
        "u-trap-lambda8",
        "--tracker",
        "greedy",
        "--target",
        "u-trap",
        "--sensor",
        "relative",
        "--dt",
        "0.005",
        "--json",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert!(v["rate"].as_f64().unwrap() >= 0.5 - 1e-3, "{v}");
    // The gadget target on a U-trap breaks the geodesic bound: exit 2 naming it.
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
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("exceeds the bound"), "{}", stderr(&o));
    for (args, needle) in [
        (
            vec!["--fixture", "no-such-thing", "--target", "gadget"],
            "unknown fixture",
        ),
        (
            vec!["--fixture", "decoy-comb-lambda4", "--target", "gadget"],
            "needs a tree fixture",
        ),
        (vec!["--target", "gadget"], "--fixture NAME"),
    ] {
        let mut all = vec!["play", "--tracker", "greedy", "--sensor", "geodesic"];
        all.extend(args);
        let o = run(&all);
        assert_eq!(o.status.code(), Some(2), "{all:?}");
        assert!(stderr(&o).contains(needle), "{all:?}: {}", stderr(&o));
    }
}

#[test]
fn sweep_over_fixtures_builds_each_once_and_writes_a_row_per_run() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s");
    let o = run(&[
        "sweep",
        "--fixture",
        "u-trap-lambda2,u-trap-lambda8",
        "--tracker",
        "greedy,modified-greedy",
        "--target",
        "u-trap",
        "--sensor",
        "relative",
        "--dt",
        "0.005",
        "--json",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["schema"], 1);
    assert_eq!(v["runs"], 4);
    assert!(v["rate"]["min"].as_f64().unwrap() >= 0.5 - 1e-3, "{v}");
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 5);
    assert!(lines[0].starts_with("run,fixture,tracker,target,sensor,lambda"));
    assert!(
        lines
            .iter()
            .any(|l| l.contains(",u-trap-lambda8,greedy,u-trap,relative,8.0,")),
        "{csv}"
    );
    let o = run(&[
        "sweep",
        "--fixture",
        "nope",
        "--target",
        "gadget",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("unknown fixture"), "{}", stderr(&o));
}

/// DESIGN: an optional `id` column of a query CSV is kept in the output
/// (it was refused as a bad header).
#[test]
fn distances_keep_the_query_ids() {
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "d.wkt", SQUARE_WITH_HOLE);
    let q = write(
        dir.path(),
        "q.csv",
        "sx,sy,tx,ty,id\n1,5,9,5,east\n5,5,1,1,inside-the-hole\n",
    );
    let o = run(&[
        "distances",
        "--domain",
        f.to_str().unwrap(),
        "--queries",
        q.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let l = 2.0 * 10f64.sqrt() + 2.0;
    assert_eq!(
        stdout(&o),
        format!("id,sx,sy,tx,ty,length,status\neast,1.0,5.0,9.0,5.0,{l:?},ok\ninside-the-hole,5.0,5.0,1.0,1.0,,blocked\n")
    );
}

/// `--version` names the crate's version and the git commit it was built
/// from (or says that it was not built from a checkout).
#[test]
fn version_names_the_commit() {
    let o = run(&["--version"]);
    assert_eq!(o.status.code(), Some(0));
    let v = stdout(&o);
    assert!(
        v.starts_with(&format!(
            "trackability {} (commit ",
            env!("CARGO_PKG_VERSION")
        )),
        "{v}"
    );
    if let Ok(git) = std::process::Command::new("git")
        .args(["rev-parse", "--short=12", "HEAD"])
        .output()
    {
        if git.status.success() {
            let head = String::from_utf8_lossy(&git.stdout).trim().to_string();
            assert!(v.contains(&head), "{v} does not name {head}");
        }
    }
}

/// The 10 x 10 square with the 2 x 2 hole as a GeoJSON FeatureCollection
/// (roles domain and obstacle) with the `crs` member given.
fn square_with_hole_in(crs: &serde_json::Value) -> String {
    serde_json::json!({
        "type": "FeatureCollection",
        "crs": crs,
        "features": [
            {"type": "Feature", "properties": {"role": "domain"},
             "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [10, 0], [10, 10], [0, 10], [0, 0]]]}},
            {"type": "Feature", "properties": {"role": "obstacle"},
             "geometry": {"type": "Polygon", "coordinates": [[[4, 4], [6, 4], [6, 6], [4, 6], [4, 4]]]}}
        ]
    })
    .to_string()
}

/// `--format geojson` on path and distances: the paths as LineStrings with
/// length, status and the query's id, parsed back; the input's `crs`
/// member carried through.
#[test]
fn geojson_output_carries_the_paths_and_the_crs() {
    let dir = tempfile::tempdir().unwrap();
    let crs =
        serde_json::json!({"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::32633"}});
    let f = write(dir.path(), "d.geojson", &square_with_hole_in(&crs));
    let o = run(&[
        "path",
        "--domain",
        f.to_str().unwrap(),
        "--from",
        "1,5",
        "--to",
        "9,5",
        "--format",
        "geojson",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(stdout(&o).trim()).unwrap();
    assert_eq!(v["type"], "FeatureCollection");
    assert_eq!(v["crs"], crs);
    let feature = &v["features"][0];
    assert_eq!(feature["geometry"]["type"], "LineString");
    assert_eq!(
        feature["geometry"]["coordinates"][0],
        serde_json::json!([1.0, 5.0])
    );
    assert_eq!(feature["properties"]["status"], "ok");
    let l = 2.0 * 10f64.sqrt() + 2.0;
    assert!((feature["properties"]["length"].as_f64().unwrap() - l).abs() < 1e-12);
    let q = write(
        dir.path(),
        "q.csv",
        "id,sx,sy,tx,ty\nacross,1,5,9,5\nin-the-hole,5,5,1,1\n",
    );
    let out = dir.path().join("paths.geojson");
    let o = run(&[
        "distances",
        "--domain",
        f.to_str().unwrap(),
        "--queries",
        q.to_str().unwrap(),
        "--format",
        "geojson",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(v["crs"], crs);
    let fs = v["features"].as_array().unwrap();
    assert_eq!(fs.len(), 2);
    assert_eq!(fs[0]["properties"]["id"], "across");
    assert_eq!(fs[0]["geometry"]["type"], "LineString");
    assert_eq!(fs[1]["properties"]["id"], "in-the-hole");
    assert_eq!(fs[1]["properties"]["status"], "blocked");
    assert!(fs[1]["geometry"].is_null() && fs[1]["properties"]["length"].is_null());
    // The output reads back as GeoJSON.
    assert!(geojson::GeoJson::from_json_value(v).is_ok());
    // A game on the domain: game.geojson carries the crs too.
    let game = dir.path().join("game");
    let script = write(dir.path(), "flee.csv", "x,y\n9,9\n");
    let o = run(&[
        "play",
        "--domain",
        f.to_str().unwrap(),
        "--tracker",
        "greedy",
        "--target",
        "flee",
        "--script",
        script.to_str().unwrap(),
        "--sensor",
        "relative",
        "--tracker-start",
        "1,1",
        "--time",
        "0.5",
        "--format",
        "geojson",
        "--out",
        game.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(game.join("game.geojson")).unwrap()).unwrap();
    assert_eq!(v["crs"], crs);
}

/// `play --format geojson` writes game.geojson beside trajectory.csv: the
/// players' paths as LineStrings and the reports as a MultiPoint, one
/// position per recorded step (z in three dimensions).
#[test]
fn play_writes_the_game_as_geojson() {
    let dir = tempfile::tempdir().unwrap();
    for dim in ["2", "3"] {
        let out = dir.path().join(format!("game{dim}"));
        let o = run(&[
            "play",
            "--tracker",
            "greedy",
            "--target",
            "phase",
            "--sensor",
            "relative",
            "--lambda",
            "2",
            "--time",
            "2",
            "--dim",
            dim,
            "--format",
            "geojson",
            "--out",
            out.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let rows = std::fs::read_to_string(out.join("trajectory.csv"))
            .unwrap()
            .lines()
            .count()
            - 1;
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("game.geojson")).unwrap())
                .unwrap();
        let fs = v["features"].as_array().unwrap();
        assert_eq!(fs.len(), 3);
        assert_eq!(fs[0]["properties"]["player"], "tracker");
        assert_eq!(fs[0]["geometry"]["type"], "LineString");
        assert_eq!(fs[2]["geometry"]["type"], "MultiPoint");
        let coords = fs[1]["geometry"]["coordinates"].as_array().unwrap();
        assert_eq!(coords.len(), rows);
        assert_eq!(
            coords[0].as_array().unwrap().len(),
            dim.parse::<usize>().unwrap()
        );
        assert!(geojson::GeoJson::from_json_value(v.clone()).is_ok());
    }
}

/// `render --out X.geojson`: the domain, its triangulation and visibility
/// graph and the queries' paths as GeoJSON, with the input's crs; the
/// document reads back as the same domain; another extension is refused.
#[test]
fn render_writes_the_structures_as_geojson() {
    let dir = tempfile::tempdir().unwrap();
    let crs = serde_json::json!({"type": "name", "properties": {"name": "EPSG:25832"}});
    let f = write(dir.path(), "d.geojson", &square_with_hole_in(&crs));
    let q = write(dir.path(), "q.csv", "sx,sy,tx,ty\n1,5,9,5\n");
    let out = dir.path().join("structures.geojson");
    let o = run(&[
        "render",
        "--domain",
        f.to_str().unwrap(),
        "--queries",
        q.to_str().unwrap(),
        "--triangulation",
        "--visibility-graph",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let text = std::fs::read_to_string(&out).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["crs"], crs);
    let fs = v["features"].as_array().unwrap();
    let role = |k: usize| fs[k]["properties"]["role"].as_str().unwrap().to_string();
    assert_eq!(
        (0..fs.len()).map(role).collect::<Vec<_>>(),
        ["domain", "triangulation", "visibility-graph", "path"]
    );
    // A square with a square hole: 8 free triangles.
    assert_eq!(fs[1]["properties"]["triangles"], 8);
    assert_eq!(
        fs[1]["geometry"]["coordinates"].as_array().unwrap().len(),
        8
    );
    // The graph joins the hole's four corners (its turning vertices) along
    // the hole's sides; the diagonals cross the hole.
    assert_eq!(fs[2]["properties"]["edges"], 4);
    assert_eq!(fs[3]["geometry"]["type"], "LineString");
    assert!(geojson::GeoJson::from_json_value(v.clone()).is_ok());
    let again = trackability_geometry::io::geojson_format::parse(&text).unwrap();
    assert_eq!(again.polygons()[0].holes.len(), 1);
    let o = run(&[
        "render",
        "--domain",
        f.to_str().unwrap(),
        "--out",
        dir.path().join("x.png").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains(".svg or .geojson"));
}

#[test]
fn index_saves_the_oracle_and_path_and_distances_read_it() {
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "d.wkt", SQUARE_WITH_HOLE);
    let idx = dir.path().join("d.idx");
    let (fs, is) = (f.to_str().unwrap(), idx.to_str().unwrap());
    let o = run(&["index", "--domain", fs, "--out", is]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        stdout(&o).contains("turning-vertex nodes"),
        "{}",
        stdout(&o)
    );
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        2,
        "no temporary left"
    );
    let expected = 2.0 * 10f64.sqrt() + 2.0;
    let args = [
        "path", "--domain", fs, "--from", "1,5", "--to", "9,5", "--json",
    ];
    for extra in [
        &["--engine", "oracle", "--index", is][..],
        &["--engine", "oracle"],
    ] {
        let o = run(&[&args[..], extra].concat());
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
        assert_eq!(v["length"].as_f64().unwrap(), expected);
        assert_eq!(v["points"].as_array().unwrap().len(), 4);
    }
    let q = write(
        dir.path(),
        "q.csv",
        "sx,sy,tx,ty\n1,5,9,5\n5,5,1,1\n1,1,1,4\n",
    );
    let o = run(&[
        "distances",
        "--domain",
        fs,
        "--queries",
        q.to_str().unwrap(),
        "--engine",
        "oracle",
        "--index",
        is,
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(
        stdout(&o),
        format!("sx,sy,tx,ty,length,status\n1.0,5.0,9.0,5.0,{expected:?},ok\n5.0,5.0,1.0,1.0,,blocked\n1.0,1.0,1.0,4.0,3.0,ok\n")
    );
    // The index of another domain, a budget too small, --index without the
    // oracle: exit 2, naming the file and what is wrong.
    let other = write(
        dir.path(),
        "e.wkt",
        &SQUARE_WITH_HOLE.replace("4 4", "4.5 4"),
    );
    let o = run(&[
        "path",
        "--domain",
        other.to_str().unwrap(),
        "--from",
        "1,5",
        "--to",
        "9,5",
        "--engine",
        "oracle",
        "--index",
        is,
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("d.idx") && stderr(&o).contains("another domain"),
        "{}",
        stderr(&o)
    );
    let o = run(&[
        &args[..],
        &[
            "--engine",
            "oracle",
            "--index",
            is,
            "--memory-budget",
            "100",
        ],
    ]
    .concat());
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("memory budget of 100 bytes"),
        "{}",
        stderr(&o)
    );
    let o = run(&[&args[..], &["--index", is]].concat());
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("--index is read by --engine oracle only"),
        "{}",
        stderr(&o)
    );
    let o = run(&[
        "index",
        "--domain",
        fs,
        "--out",
        is,
        "--memory-budget",
        "10",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("passed the memory budget of 10 bytes"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn below_the_tables_size_the_index_holds_hub_labels_with_the_same_answers() {
    // A square with a 6 x 6 grid of square holes: 144 turning vertices,
    // 249 KB of tables.
    let mut holes = String::new();
    for i in 0..6 {
        for j in 0..6 {
            let (x, y) = (1.0 + 3.0 * i as f64, 1.0 + 3.0 * j as f64);
            holes.push_str(&format!(
                ",({x} {y},{} {y},{} {},{x} {},{x} {y})",
                x + 1.0,
                x + 1.0,
                y + 1.0,
                y + 1.0
            ));
        }
    }
    let wkt = format!("POLYGON((0 0,19 0,19 19,0 19,0 0){holes})");
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "grid.wkt", &wkt);
    let idx = dir.path().join("grid.idx");
    let (fs, is) = (f.to_str().unwrap(), idx.to_str().unwrap());
    let budget = "100000";
    let o = run(&[
        "index",
        "--domain",
        fs,
        "--out",
        is,
        "--memory-budget",
        budget,
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stdout(&o).contains("of hub labels"), "{}", stdout(&o));
    let q = write(
        dir.path(),
        "q.csv",
        "sx,sy,tx,ty\n0.5,0.5,18.5,18.5\n2.5,0.2,15.5,17.5\n0.2,18.8,18.8,0.2\n",
    );
    let distances = |extra: &[&str]| {
        let o = run(&[
            &[
                "distances",
                "--domain",
                fs,
                "--queries",
                q.to_str().unwrap(),
            ][..],
            extra,
        ]
        .concat());
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        stdout(&o)
    };
    let labels = distances(&[
        "--engine",
        "oracle",
        "--index",
        is,
        "--memory-budget",
        budget,
    ]);
    let visibility = distances(&["--engine", "visibility"]);
    let lengths = |csv: &str| -> Vec<f64> {
        csv.lines()
            .skip(1)
            .map(|l| l.split(',').nth(4).unwrap().parse().unwrap())
            .collect()
    };
    for (a, b) in lengths(&labels).iter().zip(lengths(&visibility)) {
        assert!((a - b).abs() <= 1e-9 * b, "{labels} against {visibility}");
    }
    // The tables' index is refused under that budget; the labels' under a
    // smaller one.
    let tables = dir.path().join("tables.idx");
    let o = run(&["index", "--domain", fs, "--out", tables.to_str().unwrap()]);
    assert!(stdout(&o).contains("of all-pairs tables"), "{}", stdout(&o));
    for (index, budget) in [(tables.to_str().unwrap(), budget), (is, "5000")] {
        let o = run(&[
            "path",
            "--domain",
            fs,
            "--from",
            "0.5,0.5",
            "--to",
            "18.5,18.5",
            "--engine",
            "oracle",
            "--index",
            index,
            "--memory-budget",
            budget,
        ]);
        assert_eq!(o.status.code(), Some(2));
        assert!(
            stderr(&o).contains("more than the memory budget"),
            "{}",
            stderr(&o)
        );
    }
}
