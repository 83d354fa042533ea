use super::*;
use crate::predicates::CoordinateError;
use crate::Meeting;

fn p(x: f64, y: f64) -> Point {
    Point::new(x, y)
}

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Vec<Point> {
    vec![p(x0, y0), p(x1, y0), p(x1, y1), p(x0, y1)]
}

#[test]
fn orientation_is_normalized() {
    let mut outer = rect(0.0, 0.0, 10.0, 10.0);
    outer.reverse();
    let d = Domain::new(outer, vec![rect(2.0, 2.0, 4.0, 4.0)]).unwrap();
    assert!(ring_is_ccw(&d.polygons()[0].outer));
    assert!(!ring_is_ccw(&d.polygons()[0].holes[0]));
}

#[test]
fn repeated_and_collinear_vertices_are_accepted() {
    let outer = vec![
        p(0.0, 0.0),
        p(0.0, 0.0),
        p(5.0, 0.0),
        p(10.0, 0.0),
        p(10.0, 10.0),
        p(0.0, 10.0),
        p(0.0, 0.0),
    ];
    let d = Domain::new(outer, vec![]).unwrap();
    assert_eq!(d.polygons()[0].outer.len(), 5);
}

#[test]
fn non_finite_and_out_of_range_coordinates_name_the_vertex() {
    let mut outer = rect(0.0, 0.0, 1.0, 1.0);
    outer[2].x = f64::NAN;
    let e = Domain::new(outer, vec![]).unwrap_err();
    assert_eq!(
        e,
        DomainError::BadCoordinate {
            ring: RingId {
                polygon: 0,
                role: RingRole::Outer
            },
            vertex: 2,
            reason: CoordinateError::NotFinite
        }
    );
    assert_eq!(
        e.to_string(),
        "exterior ring of polygon 0, vertex 2: coordinate is not finite"
    );
    let mut hole = rect(0.2, 0.2, 0.4, 0.4);
    hole[1].y = 1e300;
    let e = Domain::new(rect(0.0, 0.0, 1.0, 1.0), vec![hole]).unwrap_err();
    assert!(
        e.to_string()
            .starts_with("interior ring 0 of polygon 0, vertex 1"),
        "{e}"
    );
}

#[test]
fn too_few_vertices_and_zero_area() {
    let e = Domain::new(
        vec![p(0.0, 0.0), p(1.0, 0.0), p(0.0, 0.0), p(1.0, 0.0)],
        vec![],
    )
    .unwrap_err();
    assert!(
        matches!(e, DomainError::TooFewVertices { distinct: 2, .. }),
        "{e}"
    );
    let e = Domain::new(vec![p(0.0, 0.0), p(1.0, 1.0), p(2.0, 2.0)], vec![]).unwrap_err();
    assert!(matches!(e, DomainError::ZeroArea { .. }), "{e}");
}

#[test]
fn self_intersections_are_found() {
    let bowtie = vec![p(0.0, 0.0), p(2.0, 2.0), p(2.0, 0.0), p(0.0, 2.0)];
    let e = Domain::new(bowtie, vec![]).unwrap_err();
    assert!(
        matches!(
            e,
            DomainError::SelfIntersection {
                how: Meeting::Cross,
                ..
            }
        ),
        "{e}"
    );
    // A spike back along an edge overlaps itself.
    let spike = vec![
        p(0.0, 0.0),
        p(4.0, 0.0),
        p(4.0, 4.0),
        p(2.0, 4.0),
        p(2.0, 6.0),
        p(2.0, 4.0),
        p(0.0, 4.0),
    ];
    let e = Domain::new(spike, vec![]).unwrap_err();
    assert!(
        matches!(
            e,
            DomainError::SelfIntersection {
                how: Meeting::Overlap,
                ..
            }
        ),
        "{e}"
    );
}

#[test]
fn holes_outside_crossing_or_overlapping_are_rejected() {
    let outer = rect(0.0, 0.0, 10.0, 10.0);
    let e = Domain::new(outer.clone(), vec![rect(20.0, 20.0, 21.0, 21.0)]).unwrap_err();
    assert!(matches!(e, DomainError::HoleOutside { .. }), "{e}");
    let e = Domain::new(outer.clone(), vec![rect(8.0, 8.0, 12.0, 9.0)]).unwrap_err();
    assert!(matches!(e, DomainError::RingsCross { .. }), "{e}");
    assert!(
        e.to_string().contains("interior ring 0 of polygon 0"),
        "{e}"
    );
    let e = Domain::new(
        outer.clone(),
        vec![rect(1.0, 1.0, 4.0, 4.0), rect(3.0, 3.0, 6.0, 6.0)],
    )
    .unwrap_err();
    assert!(matches!(e, DomainError::RingsCross { .. }), "{e}");
    let e = Domain::new(
        outer.clone(),
        vec![rect(1.0, 1.0, 6.0, 6.0), rect(2.0, 2.0, 3.0, 3.0)],
    )
    .unwrap_err();
    assert!(matches!(e, DomainError::HolesOverlap { .. }), "{e}");
    let e = Domain::new(
        outer,
        vec![rect(1.0, 1.0, 2.0, 2.0), rect(1.0, 1.0, 2.0, 2.0)],
    )
    .unwrap_err();
    assert!(matches!(e, DomainError::HolesOverlap { .. }), "{e}");
}

#[test]
fn overlapping_components_are_rejected() {
    let e = Domain::from_polygons(vec![
        PolygonWithHoles::new(rect(0.0, 0.0, 2.0, 2.0), vec![]),
        PolygonWithHoles::new(rect(1.0, 1.0, 3.0, 3.0), vec![]),
    ])
    .unwrap_err();
    assert!(matches!(e, DomainError::RingsCross { .. }), "{e}");
    let e = Domain::from_polygons(vec![
        PolygonWithHoles::new(rect(0.0, 0.0, 4.0, 4.0), vec![]),
        PolygonWithHoles::new(rect(1.0, 1.0, 2.0, 2.0), vec![]),
    ])
    .unwrap_err();
    assert!(matches!(e, DomainError::PolygonsOverlap { .. }), "{e}");
    // An island inside a hole is fine.
    let d = Domain::from_polygons(vec![
        PolygonWithHoles::new(rect(0.0, 0.0, 10.0, 10.0), vec![rect(2.0, 2.0, 8.0, 8.0)]),
        PolygonWithHoles::new(rect(4.0, 4.0, 6.0, 6.0), vec![]),
    ])
    .unwrap();
    assert_eq!(d.locate(p(5.0, 5.0)), PointLocation::Free);
    assert_eq!(d.locate(p(3.0, 3.0)), PointLocation::Blocked);
}

#[test]
fn touching_holes_make_pinch_points_on_the_boundary() {
    let d = Domain::new(
        rect(0.0, 0.0, 10.0, 10.0),
        vec![rect(2.0, 2.0, 5.0, 5.0), rect(5.0, 5.0, 8.0, 8.0)],
    )
    .unwrap();
    assert_eq!(d.locate(p(5.0, 5.0)), PointLocation::Boundary);
    let v = d.triangulation().vertex_at(p(5.0, 5.0)).unwrap();
    assert!(d.triangulation().is_pinch(v));
    // A hole touching the outer ring at a point.
    let hole = vec![p(0.0, 5.0), p(3.0, 4.0), p(3.0, 6.0)];
    let d = Domain::new(rect(0.0, 0.0, 10.0, 10.0), vec![hole]).unwrap();
    assert_eq!(d.locate(p(0.0, 5.0)), PointLocation::Boundary);
}

#[test]
fn even_odd_rings_make_islands() {
    let d = Domain::from_rings_even_odd(vec![
        rect(0.0, 0.0, 10.0, 10.0),
        rect(2.0, 2.0, 8.0, 8.0),
        rect(4.0, 4.0, 6.0, 6.0),
    ])
    .unwrap();
    assert_eq!(d.polygons().len(), 2);
    assert_eq!(d.locate(p(5.0, 5.0)), PointLocation::Free);
    assert_eq!(d.locate(p(3.0, 5.0)), PointLocation::Blocked);
}
