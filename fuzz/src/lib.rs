//! What every fuzz target checks once an input is accepted: the
//! triangulation's invariants, and both shortest-path engines agreeing on
//! queries between free points (lengths to 1e-9, paths starting and ending
//! at the query points).

use std::sync::Arc;
use trackability_geometry::io::{parse_domain_with, Format, ReadLimits};
use trackability_geometry::FaceClass;
use trackability_geometry::{Domain, MeshEngine, Point, ShortestPathEngine, VisibilityEngine};

/// The vertex cap of the fuzz targets: keeps each execution fast (the
/// visibility graph is quadratic) while any format's structure fits.
pub const FUZZ_MAX_VERTICES: usize = 400;

/// Reads `data` as a domain file of `format` (UTF-8 only) and checks an
/// accepted domain.
pub fn parse_and_check(data: &[u8], format: Format) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let limits = ReadLimits {
        max_vertices: FUZZ_MAX_VERTICES,
    };
    if let Ok(domain) = parse_domain_with(text, format, &limits) {
        check_domain(domain, &[]);
    }
}

/// Checks a domain: the triangulation's invariants, and both engines on
/// queries among `extra` points, three ring vertices and the centroids of
/// the first two free triangles (a vertex is in closed free space, so the
/// degenerate cases are met often).
pub fn check_domain(domain: Domain, extra: &[Point]) {
    if let Err(e) = domain.triangulation().sanity_check() {
        panic!("triangulation invariant: {e}");
    }
    let domain = Arc::new(domain);
    let mut points: Vec<Point> = extra.to_vec();
    let ring = &domain.polygons()[0].outer;
    points.extend(ring.iter().step_by((ring.len() / 3).max(1)).take(3));
    points.extend(
        domain
            .triangulation()
            .triangles()
            .filter(|(_, class)| *class == FaceClass::Free)
            .take(2)
            .map(|([a, b, c], _)| Point::new((a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0))
            .filter(|&p| domain.contains(p)),
    );
    let mesh = MeshEngine::new(domain.clone());
    let vis = VisibilityEngine::new(domain.clone());
    for (i, &a) in points.iter().enumerate() {
        for &b in &points[i + 1..] {
            let m = mesh.shortest_path(a, b);
            let v = vis.shortest_path(a, b);
            match (m, v) {
                (Ok(Some(m)), Ok(Some(v))) => {
                    let tol = 1e-9 * m.length.max(v.length).max(1.0);
                    assert!(
                        (m.length - v.length).abs() <= tol,
                        "{a:?} -> {b:?}: mesh {} visibility {}",
                        m.length,
                        v.length
                    );
                    for p in [&m, &v] {
                        assert_eq!(p.points.first(), Some(&a));
                        assert_eq!(p.points.last(), Some(&b));
                    }
                }
                (Ok(None), Ok(None)) | (Err(_), Err(_)) => {}
                (m, v) => panic!(
                    "{a:?} -> {b:?}: the engines disagree: mesh {:?}, visibility {:?}",
                    m.map(|p| p.map(|p| p.length)),
                    v.map(|p| p.map(|p| p.length))
                ),
            }
        }
    }
}
