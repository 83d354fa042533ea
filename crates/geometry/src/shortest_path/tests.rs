//! Hand-computed cases for both engines.
use super::*;
use crate::domain::PolygonWithHoles;
use crate::predicates::CoordinateError;
use crate::Sight;
use crate::{MeshEngine, VisibilityEngine};
use approx::assert_relative_eq;
use std::sync::Arc;

fn p(x: f64, y: f64) -> Point {
    Point::new(x, y)
}

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Vec<Point> {
    vec![p(x0, y0), p(x1, y0), p(x1, y1), p(x0, y1)]
}

fn engines(d: Domain) -> (Arc<Domain>, MeshEngine, VisibilityEngine) {
    let d = Arc::new(d);
    (
        d.clone(),
        MeshEngine::new(d.clone()),
        VisibilityEngine::new(d),
    )
}

/// Both engines' lengths, checked to agree.
fn both(m: &MeshEngine, v: &VisibilityEngine, a: Point, b: Point) -> Option<f64> {
    let x = m.shortest_path(a, b).unwrap();
    let y = v.shortest_path(a, b).unwrap();
    match (&x, &y) {
        (Some(x), Some(y)) => {
            assert_relative_eq!(x.length, y.length, max_relative = 1e-12);
            for w in x.points.windows(2).chain(y.points.windows(2)) {
                assert!(
                    m.domain().sight(w[0], w[1]).is_visible(),
                    "segment {w:?} leaves free space"
                );
            }
            assert_eq!(x.start(), a);
            assert_eq!(x.goal(), b);
            Some(x.length)
        }
        (None, None) => None,
        _ => panic!("engines disagree on reachability: {x:?} vs {y:?}"),
    }
}

#[test]
fn square_hole() {
    let (_, m, v) =
        engines(Domain::new(rect(0.0, 0.0, 10.0, 10.0), vec![rect(4.0, 4.0, 6.0, 6.0)]).unwrap());
    let l = both(&m, &v, p(1.0, 5.0), p(9.0, 5.0)).unwrap();
    assert_relative_eq!(l, 2.0 * 10f64.sqrt() + 2.0, max_relative = 1e-15);
    let path = m.shortest_path(p(1.0, 5.0), p(9.0, 5.0)).unwrap().unwrap();
    assert_eq!(path.points.len(), 4);
}

#[test]
fn l_shaped_room() {
    let l_room = vec![
        p(0.0, 0.0),
        p(10.0, 0.0),
        p(10.0, 4.0),
        p(4.0, 4.0),
        p(4.0, 10.0),
        p(0.0, 10.0),
    ];
    let (_, m, v) = engines(Domain::new(l_room, vec![]).unwrap());
    let l = both(&m, &v, p(9.0, 1.0), p(1.0, 9.0)).unwrap();
    // Around the reflex corner (4, 4).
    assert_relative_eq!(l, (25.0f64 + 9.0).sqrt() * 2.0, max_relative = 1e-15);
}

#[test]
fn endpoints_on_edges_and_vertices() {
    let (_, m, v) =
        engines(Domain::new(rect(0.0, 0.0, 10.0, 10.0), vec![rect(4.0, 4.0, 6.0, 6.0)]).unwrap());
    // On a hole's edge to the opposite edge.
    let l = both(&m, &v, p(4.0, 5.0), p(6.0, 5.0)).unwrap();
    assert_relative_eq!(l, 2.0 + 2.0, max_relative = 1e-15);
    // From a hole vertex along its own edge, and to the outer corner.
    assert_relative_eq!(both(&m, &v, p(4.0, 4.0), p(6.0, 4.0)).unwrap(), 2.0);
    assert_relative_eq!(
        both(&m, &v, p(4.0, 4.0), p(0.0, 0.0)).unwrap(),
        32f64.sqrt()
    );
    assert_relative_eq!(both(&m, &v, p(4.0, 4.0), p(6.0, 6.0)).unwrap(), 4.0);
}

#[test]
fn start_equals_goal() {
    let (_, m, v) = engines(Domain::new(rect(0.0, 0.0, 1.0, 1.0), vec![]).unwrap());
    assert_eq!(both(&m, &v, p(0.5, 0.5), p(0.5, 0.5)), Some(0.0));
    assert_eq!(both(&m, &v, p(0.0, 0.0), p(0.0, 0.0)), Some(0.0));
}

#[test]
fn pinch_point_is_passable_in_polygons_and_closed_in_meshes() {
    // Two holes touching at (5, 5), each also touching the outer ring: the
    // pinch point is the only passage from the bottom to the top.
    let outer = rect(0.0, 0.0, 10.0, 10.0);
    let holes = vec![rect(0.0, 5.0, 5.0, 9.0), rect(5.0, 1.0, 10.0, 5.0)];
    let (_, m, v) = engines(Domain::new(outer.clone(), holes.clone()).unwrap());
    let l = both(&m, &v, p(9.0, 0.5), p(1.0, 9.5)).unwrap();
    // (9, 0.5) -> (5, 1) -> up x = 5 through the pinch -> (5, 9) -> (1, 9.5).
    assert_relative_eq!(l, 2.0 * 16.25f64.sqrt() + 8.0, max_relative = 1e-12);
    let closed = Domain::from_polygons_with(
        vec![PolygonWithHoles::new(outer, holes)],
        crate::PinchPoints::Closed,
    )
    .unwrap();
    let (_, m, v) = engines(closed);
    assert_eq!(
        both(&m, &v, p(9.0, 0.5), p(1.0, 9.5)),
        None,
        "a closed pinch point separates the two sides"
    );
    // Regression: a point at a closed pinch point belongs to both sides'
    // components (it once took the first face of its fan only).
    assert!(both(&m, &v, p(5.0, 5.0), p(1.0, 9.5)).is_some());
    assert!(both(&m, &v, p(5.0, 5.0), p(9.0, 0.5)).is_some());
    // Touching the pinch point from one side is still allowed.
    assert_relative_eq!(
        both(&m, &v, p(9.0, 0.5), p(5.0, 5.0)).unwrap(),
        16.25f64.sqrt() + 4.0,
        max_relative = 1e-12
    );
}

#[test]
fn unreachable_and_outside() {
    let d = Domain::from_polygons(vec![
        PolygonWithHoles::new(rect(0.0, 0.0, 1.0, 1.0), vec![]),
        PolygonWithHoles::new(rect(2.0, 0.0, 3.0, 1.0), vec![]),
    ])
    .unwrap();
    let (_, m, v) = engines(d);
    assert_eq!(both(&m, &v, p(0.5, 0.5), p(2.5, 0.5)), None);
    for e in [&m as &dyn ShortestPathEngine, &v] {
        let err = e.shortest_path(p(1.5, 0.5), p(0.5, 0.5)).unwrap_err();
        assert!(matches!(
            err,
            QueryError::NotInFreeSpace {
                endpoint: Endpoint::Start,
                location: PointLocation::Outside,
                ..
            }
        ));
        assert_eq!(
            err.to_string(),
            "start point (1.5, 0.5) is not in free space: it is outside the domain"
        );
        let err = e.shortest_path(p(0.5, 0.5), p(f64::NAN, 0.5)).unwrap_err();
        assert!(matches!(
            err,
            QueryError::BadCoordinate {
                endpoint: Endpoint::Goal,
                reason: CoordinateError::NotFinite,
                ..
            }
        ));
        // Guards the spade panic "Failed to locate position" on an endpoint
        // near f64::MAX: it is a coordinate error, like a domain vertex's.
        let err = e.shortest_path(p(0.5, 0.5), p(3.0, 1e308)).unwrap_err();
        assert!(matches!(
            err,
            QueryError::BadCoordinate {
                reason: CoordinateError::TooLarge,
                ..
            }
        ));
        assert_eq!(e.domain().locate(p(3.0, 1e308)), PointLocation::Outside);
        assert_eq!(
            e.domain().try_locate(p(1e-300, 0.5)),
            Err(CoordinateError::TooSmall)
        );
        assert_eq!(
            e.domain().sight(p(0.5, 0.5), p(-1e308, 0.5)),
            Sight::Blocked
        );
    }
    let (_, m, _) =
        engines(Domain::new(rect(0.0, 0.0, 4.0, 4.0), vec![rect(1.0, 1.0, 2.0, 2.0)]).unwrap());
    let err = m.shortest_path(p(0.5, 0.5), p(1.5, 1.5)).unwrap_err();
    assert!(
        err.to_string()
            .contains("goal point (1.5, 1.5) is not in free space: it is inside an obstacle"),
        "{err}"
    );
}

#[test]
fn one_source_many_targets_matches_single_queries() {
    let (_, m, v) = engines(
        Domain::new(
            rect(0.0, 0.0, 10.0, 10.0),
            vec![rect(2.0, 2.0, 4.0, 8.0), rect(6.0, 1.0, 8.0, 9.0)],
        )
        .unwrap(),
    );
    let targets = vec![
        p(9.0, 5.0),
        p(5.0, 5.0),
        p(1.0, 1.0),
        p(4.0, 5.0),
        p(0.5, 0.5),
    ];
    let src = p(0.5, 0.5);
    for e in [&m as &dyn ShortestPathEngine, &v] {
        let many = e.distances_from(src, &targets).unwrap();
        for (t, d) in targets.iter().zip(many) {
            let single = both(&m, &v, src, *t);
            assert_relative_eq!(
                d.unwrap(),
                single.unwrap(),
                max_relative = 1e-12,
                epsilon = 1e-15
            );
        }
    }
}

#[test]
fn one_source_many_targets_by_exploration_matches_single_queries() {
    // Enough targets for the one-exploration path (ONE_TO_MANY_MIN_TARGETS).
    let holes = (0..4)
        .flat_map(|i| {
            (0..3).map(move |j| {
                rect(
                    2.0 + 5.0 * i as f64,
                    2.0 + 5.0 * j as f64,
                    4.0 + 5.0 * i as f64,
                    5.0 + 5.0 * j as f64,
                )
            })
        })
        .collect();
    let (d, m, v) = engines(Domain::new(rect(0.0, 0.0, 22.0, 17.0), holes).unwrap());
    let targets = d.random_free_points(super::mesh_engine::ONE_TO_MANY_MIN_TARGETS + 50, 3);
    let src = p(0.5, 0.5);
    let many = m.distances_from(src, &targets).unwrap();
    let by_graph = v.distances_from(src, &targets).unwrap();
    for ((t, a), b) in targets.iter().zip(&many).zip(&by_graph) {
        let single = m.distance(src, *t).unwrap().unwrap();
        assert_relative_eq!(a.unwrap(), single, max_relative = 1e-12);
        assert_relative_eq!(b.unwrap(), single, max_relative = 1e-9);
    }
}

/// Guards the -0.0 bug: in the square (0,0)-(10,10) the visibility engine
/// answered "unreachable" from (0, 1) to (-0, 9) (lex_cmp ordered -0.0
/// before 0.0, so the goal on the left wall was "outside" its edge).
#[test]
fn negative_zero_endpoint_is_the_same_point_as_zero() {
    let (_, m, v) = engines(Domain::new(rect(0.0, 0.0, 10.0, 10.0), vec![]).unwrap());
    for (a, b) in [
        (p(0.0, 1.0), p(-0.0, 9.0)),
        (p(-0.0, 1.0), p(0.0, 9.0)),
        (p(-0.0, -0.0), p(10.0, 10.0)),
        (p(5.0, -0.0), p(-0.0, 5.0)),
    ] {
        let expected = (b - a).norm();
        assert_eq!(both(&m, &v, a, b), Some(expected), "{a:?} -> {b:?}");
        let path = v.shortest_path(a, b).unwrap().unwrap();
        assert!(path
            .points
            .iter()
            .all(|q| !q.x.is_sign_negative() || q.x != 0.0));
        assert_eq!(v.distances_from(a, &[b]).unwrap(), vec![Some(expected)]);
        assert_eq!(m.distances_from(a, &[b]).unwrap(), vec![Some(expected)]);
    }
}

#[test]
fn distance_without_a_path_skips_collinear_waypoints_as_the_path_does() {
    // Eighth steps along a line of slope 3 (exactly collinear): the
    // pieces' lengths sum to other bits than the one segment the path keeps.
    let pts: Vec<Point> = (0..=5)
        .map(|i| p(0.125 * f64::from(i), 0.375 * f64::from(i)))
        .chain([p(0.625, 5.0)])
        .collect();
    for (points, kept) in [(&pts[..6], 2), (&pts[..], 3)] {
        let path = Path::from_points(points.to_vec()).without_collinear_waypoints();
        assert_eq!(path.points.len(), kept);
        assert_eq!(super::kept_length(points).to_bits(), path.length.to_bits());
    }
    assert_ne!(
        super::kept_length(&pts[..6]).to_bits(),
        super::polyline_length(&pts[..6]).to_bits()
    );
    assert_eq!(
        super::kept_length(&pts[..2]),
        super::polyline_length(&pts[..2])
    );
    assert_eq!(super::kept_length(&[]), 0.0);
}

#[test]
fn dead_ends_cover_all_faces_but_one_of_a_simple_polygon() {
    // A comb of three pockets: the free faces' adjacency is a tree.
    let comb = vec![
        p(0.0, 0.0),
        p(9.0, 0.0),
        p(9.0, 6.0),
        p(8.0, 6.0),
        p(8.0, 2.0),
        p(6.0, 2.0),
        p(6.0, 6.0),
        p(5.0, 6.0),
        p(5.0, 2.0),
        p(3.0, 2.0),
        p(3.0, 6.0),
        p(2.0, 6.0),
        p(2.0, 2.0),
        p(0.0, 2.0),
    ];
    let d = Domain::new(comb.clone(), vec![]).unwrap();
    let t = d.triangulation();
    assert_eq!(t.num_dead_end_faces(), t.num_free_faces() - 1);
    // The search still reaches into the pockets, from pocket to pocket.
    let (_, m, v) = engines(d);
    let l = both(&m, &v, p(2.5, 5.5), p(8.5, 5.5)).unwrap();
    assert!(l > 6.0 + 6.0, "down and up each pocket's side: {l}");
    assert!(both(&m, &v, p(8.5, 5.9), p(8.0, 6.0)).is_some());
    // A hole makes a cycle: its faces are not dead ends.
    let with_hole = Domain::new(comb, vec![rect(0.5, 0.5, 1.5, 1.5)]).unwrap();
    let t = with_hole.triangulation();
    assert!(t.num_dead_end_faces() < t.num_free_faces() - 1);
}

#[test]
fn a_passable_pinch_point_is_never_inside_a_dead_end() {
    // Two rings (a square hole in each) with a tip triangle hanging off
    // each, the tips touching at (2, 2): each tip triangle has one free
    // neighbour and the pinch point opposite it. Closed, it is a dead end;
    // passable (as in polygons), it is not: the other ring lies beyond.
    let polygons = || {
        vec![
            PolygonWithHoles::new(
                vec![
                    p(0.0, -4.0),
                    p(4.0, -4.0),
                    p(4.0, 0.0),
                    p(2.0, 2.0),
                    p(0.0, 0.0),
                ],
                vec![rect(1.0, -3.5, 3.0, -2.5)],
            ),
            PolygonWithHoles::new(
                vec![
                    p(2.0, 2.0),
                    p(4.0, 4.0),
                    p(4.0, 8.0),
                    p(0.0, 8.0),
                    p(0.0, 4.0),
                ],
                vec![rect(1.0, 6.5, 3.0, 7.5)],
            ),
        ]
    };
    let open = Domain::from_polygons_with(polygons(), crate::PinchPoints::Passable).unwrap();
    let closed = Domain::from_polygons_with(polygons(), crate::PinchPoints::Closed).unwrap();
    let peeled_at = |t: &crate::Triangulation, v: u32| {
        (0..t.tri.len())
            .filter(|&f| t.exit[f] != crate::triangulation::NONE)
            .filter(|&f| {
                let i = (0..3).find(|&i| t.adj[f][i] == t.exit[f]).unwrap();
                t.tri[f][(i + 2) % 3] == v
            })
            .count()
    };
    let (o, c) = (open.triangulation(), closed.triangulation());
    let pinch = o.vertex_at(p(2.0, 2.0)).unwrap() as u32;
    assert!(o.is_pinch(pinch as usize));
    assert_eq!(peeled_at(o, pinch), 0);
    assert_eq!(peeled_at(c, pinch), 2);
    // The path through the pinch point is found from deep on either side.
    let (_, m, v) = engines(open);
    let l = both(&m, &v, p(0.5, -0.5), p(3.5, 4.5)).unwrap();
    assert_relative_eq!(l, 2.0 * 8.5f64.sqrt(), max_relative = 1e-12);
    let (_, m, v) = engines(closed);
    assert_eq!(both(&m, &v, p(0.5, -0.5), p(3.5, 4.5)), None);
}

proptest::proptest! {
    /// The heap key orders as `f64::total_cmp` on non-negative priorities
    /// (then the smaller id first), `-0.0` as `0.0`, and gives its priority
    /// back unchanged.
    #[test]
    fn min_key_orders_non_negative_priorities_as_floats(
        a in 0.0f64..1e300,
        b in 0.0f64..1e300,
        i: u32,
        j: u32,
        same in proptest::bool::ANY,
    ) {
        let b = if same { a } else { b };
        let (x, y) = (MinKey::new(a, i), MinKey::new(b, j));
        // A max-heap of keys pops the least priority first.
        let expected = b.total_cmp(&a).then(j.cmp(&i));
        proptest::prop_assert_eq!(x.cmp(&y), expected);
        proptest::prop_assert_eq!(x.priority(), a);
        proptest::prop_assert_eq!(x.id(), i);
    }
}

#[test]
fn min_key_takes_negative_zero_as_zero() {
    assert_eq!(MinKey::new(-0.0, 3), MinKey::new(0.0, 3));
    assert!(MinKey::new(0.0, 3) > MinKey::new(f64::MIN_POSITIVE, 0));
    assert!(MinKey::new(1e308, 0) > MinKey::new(f64::INFINITY, 0));
}
