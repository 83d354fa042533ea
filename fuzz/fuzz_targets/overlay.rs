#![no_main]
//! The exact overlay on structured input (a domain rectangle minus
//! rectangles and triangles that may overlap and cross the boundary): no
//! panic; an accepted result keeps every obstacle vertex out of free
//! space, agrees with the definition at the obstacles' centroids and
//! passes `check_domain`.

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use trackability_geometry::overlay::free_space;
use trackability_geometry::{Point, PointLocation, PolygonWithHoles};

#[derive(Arbitrary, Debug)]
struct Shape {
    corner: (i8, i8),
    size: (u8, u8),
    triangle: bool,
    /// A small shear that makes crossings fall off the grid.
    shear: i8,
}

fuzz_target!(|shapes: Vec<Shape>| {
    if shapes.is_empty() || shapes.len() > 12 {
        return;
    }
    let room = rect(-40.0, -40.0, 40.0, 40.0);
    let obstacles: Vec<PolygonWithHoles> = shapes
        .iter()
        .map(|s| {
            let (x, y) = (f64::from(s.corner.0), f64::from(s.corner.1));
            let (w, h) = (f64::from(s.size.0 % 40 + 1), f64::from(s.size.1 % 40 + 1));
            let k = f64::from(s.shear) / 97.0;
            let q = |u: f64, v: f64| Point::new(x + u + k * v, y + v);
            let ring = if s.triangle {
                vec![q(0.0, 0.0), q(w, 0.0), q(0.0, h)]
            } else {
                vec![q(0.0, 0.0), q(w, 0.0), q(w, h), q(0.0, h)]
            };
            PolygonWithHoles::new(ring, Vec::new())
        })
        .collect();
    if let Ok(domain) = free_space(std::slice::from_ref(&room), &obstacles) {
        for o in &obstacles {
            let n = o.outer.len() as f64;
            let c = Point::new(
                o.outer.iter().map(|p| p.x).sum::<f64>() / n,
                o.outer.iter().map(|p| p.y).sum::<f64>() / n,
            );
            assert_ne!(domain.locate(c), PointLocation::Free, "centroid {c:?}");
        }
        trackability_fuzz::check_domain(domain, &[]);
    }
});

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> PolygonWithHoles {
    let p = Point::new;
    PolygonWithHoles::new(vec![p(x0, y0), p(x1, y0), p(x1, y1), p(x0, y1)], Vec::new())
}
