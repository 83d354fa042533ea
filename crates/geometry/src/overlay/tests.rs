use super::*;
use crate::shortest_path::{MeshEngine, ShortestPathEngine, VisibilityEngine};
use crate::PointLocation;
use proptest::prelude::*;
use std::sync::Arc;

fn p(x: f64, y: f64) -> Point {
    Point::new(x, y)
}

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> PolygonWithHoles {
    PolygonWithHoles::new(vec![p(x0, y0), p(x1, y0), p(x1, y1), p(x0, y1)], Vec::new())
}

fn length(d: Domain, a: Point, b: Point) -> f64 {
    let d = Arc::new(d);
    let mesh = MeshEngine::new(d.clone())
        .shortest_path(a, b)
        .unwrap()
        .unwrap();
    let vis = VisibilityEngine::new(d)
        .shortest_path(a, b)
        .unwrap()
        .unwrap();
    assert!((mesh.length - vis.length).abs() <= 1e-9 * mesh.length.max(1.0));
    mesh.length
}

/// Whether a domain keeps every vertex of `ring` bit for bit.
fn keeps(d: &Domain, ring: &[Point]) -> bool {
    let all: Vec<Point> = d
        .polygons()
        .iter()
        .flat_map(|q| q.outer.iter().chain(q.holes.iter().flatten()))
        .copied()
        .collect();
    ring.iter().all(|v| {
        all.iter()
            .any(|w| w.x.to_bits() == v.x.to_bits() && w.y.to_bits() == v.y.to_bits())
    })
}

/// Guards the coarse grid: an obstacle vertex far outside the domain made
/// the boolean operations' grid so coarse that the obstacles vanished and
/// paths ran straight through them.
#[test]
fn far_obstacle_vertices_do_not_erase_obstacles() {
    let room = rect(0.0, 0.0, 100.0, 100.0);
    // A wall from the right boundary reaching out to 1e50, and a block
    // overlapping it.
    let far = PolygonWithHoles::new(
        vec![p(30.0, 40.0), p(1e50, 40.0), p(1e50, 60.0), p(30.0, 60.0)],
        Vec::new(),
    );
    let block = rect(20.0, 45.0, 35.0, 55.0);
    let d = free_space(std::slice::from_ref(&room), &[far, block]).unwrap();
    assert!(!d.contains(p(90.0, 50.0)) && !d.contains(p(25.0, 50.0)));
    // The same free space written out by hand.
    let by_hand = Domain::new(
        vec![
            p(0.0, 0.0),
            p(100.0, 0.0),
            p(100.0, 40.0),
            p(30.0, 40.0),
            p(30.0, 45.0),
            p(20.0, 45.0),
            p(20.0, 55.0),
            p(30.0, 55.0),
            p(30.0, 60.0),
            p(100.0, 60.0),
            p(100.0, 100.0),
            p(0.0, 100.0),
        ],
        Vec::new(),
    )
    .unwrap();
    let (a, b) = (p(90.0, 10.0), p(90.0, 90.0));
    let expected = length(by_hand, a, b);
    assert!((length(d, a, b) - expected).abs() < 1e-9, "{expected}");
}

/// Guards the grid snap: two unrelated rectangles 1e-12 apart merged, so
/// the gap a path runs through closed, and vertices moved by 7.5e-8.
#[test]
fn a_narrow_gap_between_obstacles_stays_open_and_vertices_stay_put() {
    let room = rect(0.0, 0.0, 10.0, 10.0);
    let a = rect(2.0, 2.0, 5.0, 8.0);
    let b = rect(5.0 + 1e-12, 2.0, 8.0, 8.0);
    // A third obstacle across the corner forces the overlay.
    let corner = rect(-1.0, -1.0, 1.0, 1.0);
    let d = free_space(&[room], &[a.clone(), b.clone(), corner]).unwrap();
    assert!(keeps(&d, &a.outer) && keeps(&d, &b.outer));
    let x = 5.0 + 0.5e-12;
    assert_eq!(length(d, p(x, 1.0), p(x, 9.0)), 8.0);
}

/// Guards the open overlap: obstacles overlapping by one ulp stayed apart
/// (a path slipped between them).
#[test]
fn obstacles_overlapping_by_one_ulp_are_one_obstacle() {
    let room = rect(0.0, 0.0, 10.0, 10.0);
    let a = rect(2.0, 2.0, 5.0, 8.0);
    let b = rect(ulp_step(5.0, -1), 2.0, 8.0, 8.0);
    let d = free_space(&[room], &[a, b]).unwrap();
    assert_eq!(d.polygons()[0].holes.len(), 1);
    assert!(length(d, p(5.0, 1.0), p(5.0, 9.0)) > 8.5);
}

/// Crossing obstacles (an X of two bars at an angle whose crossing points
/// are not representable): every new vertex lies in closed free space, and
/// every vertex of the bars that is not cut stays bit for bit.
#[test]
fn crossing_points_are_rounded_into_free_space() {
    let room = rect(-10.0, -10.0, 10.0, 10.0);
    let bar = |angle: f64| {
        let (s, c) = angle.sin_cos();
        let q = |x: f64, y: f64| p(x * c - y * s, x * s + y * c);
        PolygonWithHoles::new(
            vec![q(-5.0, -0.3), q(5.0, -0.3), q(5.0, 0.3), q(-5.0, 0.3)],
            Vec::new(),
        )
    };
    let (a, b) = (bar(0.1), bar(1.3));
    let d = free_space(std::slice::from_ref(&room), &[a.clone(), b.clone()]).unwrap();
    let regions = vec![
        Region::new(&room, 0, true).unwrap(),
        Region::new(&a, 0, false).unwrap(),
        Region::new(&b, 1, false).unwrap(),
    ];
    let hole = &d.polygons()[0].holes[0];
    assert_eq!(hole.len(), 12);
    for &v in hole {
        assert!(in_closed_free(&regions, &grid_of(&regions), v), "{v:?}");
    }
    assert!(keeps(&d, &a.outer) && keeps(&d, &b.outer));
}

/// The rounding tolerance at its edge: two slanted obstacle edges crossing
/// at an angle of about 2^-k radians. At a moderate angle the crossing is
/// rounded into the free wedge; at 2^-20 the wedge holds no f64 point
/// within CROSSING_ROUNDING_ULPS, and the answer is the typed error, never
/// a vertex inside an obstacle.
#[test]
fn a_crossing_too_shallow_to_round_is_a_typed_error() {
    let (s, c) = 0.5f64.sin_cos();
    let turn = |x: f64, y: f64| p(x * c - y * s, x * s + y * c);
    let poly = |v: Vec<Point>| PolygonWithHoles::new(v, Vec::new());
    let room = poly(vec![
        turn(-4.0, -4.0),
        turn(4.0, -4.0),
        turn(4.0, 4.0),
        turn(-4.0, 4.0),
    ]);
    let mut outcomes = Vec::new();
    for k in [2, 10, 14, 20, 50] {
        let tilt = 2f64.powi(-k);
        let a = poly(vec![
            turn(-3.0, -1.0),
            turn(3.0, -1.0),
            turn(3.0, 0.0),
            turn(-3.0, 0.0),
        ]);
        let b = poly(vec![
            turn(-3.0, -tilt),
            turn(3.3, 2.0 * tilt),
            turn(3.3, 1.0),
            turn(-3.0, 1.0),
        ]);
        let regions = vec![
            Region::new(&room, 0, true).unwrap(),
            Region::new(&a, 0, false).unwrap(),
            Region::new(&b, 1, false).unwrap(),
        ];
        match free_space(std::slice::from_ref(&room), &[a, b]) {
            Ok(d) => {
                for q in &d.polygons()[0].holes[0] {
                    assert!(
                        in_closed_free(&regions, &grid_of(&regions), *q),
                        "2^-{k}: {q:?}"
                    );
                }
                outcomes.push(true);
            }
            Err(OverlayError::Rounding { .. }) => outcomes.push(false),
            Err(e) => panic!("2^-{k}: {e}"),
        }
    }
    assert_eq!(outcomes, [true, true, true, false, false]);
}

#[test]
fn overlapping_domain_polygons_are_an_error_naming_both() {
    let e = free_space(
        &[rect(0.0, 0.0, 4.0, 4.0), rect(2.0, 2.0, 6.0, 6.0)],
        &[rect(1.0, 1.0, 1.5, 1.5)],
    )
    .unwrap_err();
    assert!(
        matches!(e, OverlayError::DomainsOverlap { a: 0, b: 1, .. }),
        "{e}"
    );
    // Pieces of a union may overlap.
    let u = union(&[rect(0.0, 0.0, 4.0, 4.0), rect(2.0, 2.0, 6.0, 6.0)]).unwrap();
    assert_eq!(u.polygons().len(), 1);
    assert_eq!(u.polygons()[0].outer.len(), 8);
}

#[test]
fn an_obstacle_with_a_hole_leaves_an_island_of_free_space() {
    let room = rect(0.0, 0.0, 10.0, 10.0);
    let annulus = PolygonWithHoles::new(
        rect(1.0, 1.0, 9.0, 9.0).outer,
        vec![rect(3.0, 3.0, 7.0, 7.0).outer],
    );
    let bar = rect(0.5, 4.0, 2.0, 5.0);
    let d = free_space(&[room], &[annulus, bar]).unwrap();
    assert_eq!(d.polygons().len(), 2);
    assert_eq!(d.locate(p(5.0, 5.0)), PointLocation::Free);
    assert_eq!(d.locate(p(2.0, 2.0)), PointLocation::Blocked);
    assert_eq!(d.locate(p(0.75, 4.5)), PointLocation::Blocked);
}

#[test]
fn obstacles_covering_everything_leave_nothing() {
    let e = free_space(
        &[rect(0.0, 0.0, 4.0, 4.0)],
        &[rect(-1.0, -1.0, 3.0, 5.0), rect(2.0, -1.0, 5.0, 5.0)],
    )
    .unwrap_err();
    assert_eq!(e, OverlayError::Empty);
}

fn shape() -> impl Strategy<Value = PolygonWithHoles> {
    (
        -8i32..8,
        -8i32..8,
        1i32..8,
        1i32..8,
        0u8..3,
        0.0f64..std::f64::consts::PI,
    )
        .prop_map(|(x, y, w, h, kind, angle)| {
            let (x, y, w, h) = (f64::from(x), f64::from(y), f64::from(w), f64::from(h));
            match kind {
                0 => rect(x, y, x + w, y + h),
                1 => PolygonWithHoles::new(vec![p(x, y), p(x + w, y), p(x, y + h)], Vec::new()),
                _ => {
                    let (s, c) = angle.sin_cos();
                    let q = |u: f64, v: f64| p(x + u * c - v * s, y + u * s + v * c);
                    PolygonWithHoles::new(
                        vec![q(0.0, 0.0), q(w, 0.0), q(w, h * 0.5), q(0.0, h * 0.5)],
                        Vec::new(),
                    )
                }
            }
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// Free space of the overlay agrees with the definition (in the domain,
    /// in no obstacle) at sample points, and both engines agree on it.
    #[test]
    fn overlay_agrees_with_the_definition(obstacles in prop::collection::vec(shape(), 1..7), seed in 0u64..1000) {
        let room = rect(-6.0, -6.0, 6.0, 6.0);
        let regions: Vec<Region> = std::iter::once(Region::new(&room, 0, true).unwrap())
            .chain(obstacles.iter().enumerate().map(|(i, o)| Region::new(o, i, false).unwrap()))
            .collect();
        let d = match free_space(std::slice::from_ref(&room), &obstacles) {
            Ok(d) => d,
            Err(OverlayError::Empty) => return Ok(()),
            Err(e) => return Err(TestCaseError::fail(e.to_string())),
        };
        d.triangulation().sanity_check().map_err(TestCaseError::fail)?;
        let mut rng = crate::seeded::Xorshift::new(seed);
        let mut next = || rng.next_f64();
        for _ in 0..200 {
            let q = p(-7.0 + 14.0 * next(), -7.0 + 14.0 * next());
            let truth_free = regions[0].locate(q) == Some(true)
                && regions[1..].iter().all(|r| r.locate(q) == Some(false));
            let truth_blocked = regions[0].locate(q) != Some(true)
                || regions[1..].iter().any(|r| r.locate(q) == Some(true));
            let got = d.locate(q);
            if truth_free {
                prop_assert_eq!(got, PointLocation::Free, "{:?}", q);
            } else if truth_blocked {
                prop_assert!(got != PointLocation::Free, "{:?}", q);
            }
        }
        let d = Arc::new(d);
        let pts = d.random_free_points(6, seed);
        let (mesh, vis) = (MeshEngine::new(d.clone()), VisibilityEngine::new(d.clone()));
        for w in pts.windows(2) {
            let a = mesh.shortest_path(w[0], w[1]).unwrap().map(|x| x.length);
            let b = vis.shortest_path(w[0], w[1]).unwrap().map(|x| x.length);
            match (a, b) {
                (Some(a), Some(b)) => prop_assert!((a - b).abs() <= 1e-9 * a.max(1.0), "{} {}", a, b),
                (a, b) => prop_assert_eq!(a.is_some(), b.is_some()),
            }
        }
    }
}

#[test]
fn ulp_steps_walk_the_f64_line() {
    assert_eq!(ulp_step(1.0, 1), 1.0 + f64::EPSILON);
    assert_eq!(ulp_step(1.0, -1), 1.0 - f64::EPSILON / 2.0);
    assert_eq!(ulp_step(0.0, -1), -f64::from_bits(1));
    assert_eq!(ulp_step(-f64::from_bits(1), 1).to_bits(), 0);
    assert_eq!(ulp_step(-2.0, 1), -2.0 + f64::EPSILON);
}

/// Guards the lost pinch vertex: an obstacle corner touching the domain's
/// edge is on both the outer loop and the hole; the outer loop runs
/// straight through it, and dropping it there made the hole's vertex lie on
/// the outer edge (an invalid domain). Found by the proptest.
#[test]
fn an_obstacle_corner_touching_the_boundary_keeps_its_vertex_on_both_loops() {
    let room = rect(-6.0, -6.0, 6.0, 6.0);
    let tilted = PolygonWithHoles::new(
        vec![
            p(1.0, -6.0),
            p(1.3850358702488481, -5.077098391689714),
            p(0.9235850660937053, -4.88458045656529),
            p(0.5385491958448572, -5.807482064875576),
        ],
        Vec::new(),
    );
    let across =
        PolygonWithHoles::new(vec![p(-1.0, -7.0), p(0.0, -7.0), p(-1.0, -2.0)], Vec::new());
    let d = free_space(std::slice::from_ref(&room), &[tilted, across]).unwrap();
    d.triangulation().sanity_check().unwrap();
    assert!(d.polygons()[0].outer.contains(&p(1.0, -6.0)));
    assert_eq!(d.locate(p(1.0, -5.9)), PointLocation::Blocked);
}

/// Found by the overlay fuzz target after 189,000 runs: three sheared
/// triangles whose edges are collinear only up to rounding leave a sliver
/// (a crossing point 1.5e-15 from a vertex) in the merged hole, and the
/// goal is the centroid of a needle triangle (about 1e-15 wide) of free
/// space at it. The mesh engine answered 68.5419 where the visibility
/// engine's 68.3789 path is valid and shorter: its goal heuristic, rounding
/// the goal off the needle's edge, went through an end of the interval and
/// stopped the search early ([`crate::HEURISTIC_MARGIN`]).
#[test]
fn engines_agree_next_to_a_sliver_of_the_overlay() {
    let room = rect(-40.0, -40.0, 40.0, 40.0);
    let shape = |cx: f64, cy: f64, w: f64, h: f64, tri: bool| {
        let k = -1.0 / 97.0;
        let q = |u: f64, v: f64| p(cx + u + k * v, cy + v);
        let ring = if tri {
            vec![q(0.0, 0.0), q(w, 0.0), q(0.0, h)]
        } else {
            vec![q(0.0, 0.0), q(w, 0.0), q(w, h), q(0.0, h)]
        };
        PolygonWithHoles::new(ring, Vec::new())
    };
    let obs = [
        shape(-35.0, 35.0, 35.0, 1.0, false),
        shape(-1.0, -1.0, 16.0, 16.0, true),
        shape(-35.0, -35.0, 14.0, 22.0, true),
        shape(-1.0, -1.0, 16.0, 39.0, true),
    ];
    let d = Arc::new(free_space(std::slice::from_ref(&room), &obs).unwrap());
    let (a, b) = (p(-40.0, -40.0), p(-1.1099656357388323, 9.666666666666666));
    assert!((length(Arc::try_unwrap(d).unwrap(), a, b) - 68.3788500295246).abs() < 1e-9);
}

/// The overlay's grid over some regions' boxes.
fn grid_of(regions: &[Region]) -> BoxGrid {
    BoxGrid::new(regions.iter().map(|r| (r.lo, r.hi)).collect())
}
