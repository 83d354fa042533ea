//! Shapes the unit tests share: axis-parallel rectangles and squares, and
//! a room with squares on a grid (one per cell, as a proptest draws them).

use crate::{Domain, Point};

/// The rectangle [x0, x1] x [y0, y1], counterclockwise.
pub(crate) fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Vec<Point> {
    vec![
        Point::new(x0, y0),
        Point::new(x1, y0),
        Point::new(x1, y1),
        Point::new(x0, y1),
    ]
}

/// The square with lower-left corner (x, y) and side s, counterclockwise.
pub(crate) fn square(x: f64, y: f64, s: f64) -> Vec<Point> {
    vec![
        Point::new(x, y),
        Point::new(x + s, y),
        Point::new(x + s, y + s),
        Point::new(x, y + s),
    ]
}

/// A 20 x 20 room with a square hole of side `s` at grid cell (i, j) of
/// 5 x 5 cells for each `(i, j, s)` (the first one drawn for a cell).
pub(crate) fn room_with_squares(holes: &[(u8, u8, f64)]) -> Domain {
    let mut rects = Vec::new();
    let mut used = std::collections::HashSet::new();
    for &(i, j, s) in holes {
        if used.insert((i, j)) {
            rects.push(square(
                1.0 + 5.0 * f64::from(i),
                1.0 + 5.0 * f64::from(j),
                s,
            ));
        }
    }
    Domain::new(square(0.0, 0.0, 20.0), rects).expect("disjoint squares in a room")
}
