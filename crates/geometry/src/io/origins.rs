//! Where a domain's obstacles came from in the file read: a GeoJSON
//! feature (its index and `id`), or a cell of a grid map. Kept beside the
//! domain because the overlay merges overlapping obstacles into one hole:
//! a message about a point inside an obstacle names the input's features
//! that hold it, not the merged hole.

use crate::rings::point_in_ring;
use crate::{Point, PolygonWithHoles};

/// One obstacle polygon as the input gave it.
#[derive(Clone, Debug, PartialEq)]
pub struct ObstacleSource {
    /// Where it was read: `feature 3`, `feature 3, polygon 1`.
    pub place: String,
    /// The feature's `id` (the member, or an `id` property), if it has one.
    pub id: Option<String>,
    /// The polygon as read.
    pub polygon: PolygonWithHoles,
}

/// Where the obstacles of a loaded domain came from.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum Origins {
    /// The format keeps no origin beyond the domain's own rings (WKT,
    /// `.poly`, `.mesh`).
    #[default]
    Rings,
    /// The obstacle polygons of a GeoJSON file, in input order.
    Features(Vec<ObstacleSource>),
    /// The cells of a grid map: cell `(col, row)` covers
    /// `[x0 + col s, x0 + (col + 1) s]` and, counting rows from the top
    /// when `rows_from_top` (a ROS image) or from `y0` up otherwise (a
    /// Moving AI map, whose row index is y), the same in y.
    Cells {
        /// The corner of cell (0, 0) (or of the bottom row's first cell).
        origin: Point,
        /// A cell's side.
        resolution: f64,
        /// The number of rows.
        rows: usize,
        /// Whether row 0 is the top row (images) rather than y = y0.
        rows_from_top: bool,
    },
}

impl Origins {
    /// The input's obstacles that hold `p`, named (`feature 3 (id "B12")`,
    /// `cell (4, 7)`); `None` when the format keeps no origin or no input
    /// polygon holds `p` (a point enclosed by a ring of obstacles).
    pub fn obstacle_at(&self, p: Point) -> Option<String> {
        match self {
            Self::Rings => None,
            Self::Features(sources) => {
                let names: Vec<String> = sources
                    .iter()
                    .filter(|s| holds(&s.polygon, p))
                    .map(|s| match &s.id {
                        Some(id) => format!("{} (id {id:?})", s.place),
                        None => s.place.clone(),
                    })
                    .collect();
                (!names.is_empty()).then(|| names.join(" and "))
            }
            Self::Cells {
                origin,
                resolution,
                rows,
                rows_from_top,
            } => {
                let col = ((p.x - origin.x) / resolution).floor();
                let up = ((p.y - origin.y) / resolution).floor();
                let rows = *rows as f64;
                let row = if *rows_from_top { rows - 1.0 - up } else { up };
                (col >= 0.0 && row >= 0.0 && row < rows).then(|| format!("cell ({col}, {row})"))
            }
        }
    }
}

/// Whether `p` lies strictly inside the polygon (exact point-in-ring).
fn holds(polygon: &PolygonWithHoles, p: Point) -> bool {
    point_in_ring(&polygon.outer, p) == Some(true)
        && !polygon
            .holes
            .iter()
            .any(|h| point_in_ring(h, p) != Some(false))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(x: f64, y: f64, s: f64) -> PolygonWithHoles {
        PolygonWithHoles::new(
            vec![
                Point::new(x, y),
                Point::new(x + s, y),
                Point::new(x + s, y + s),
                Point::new(x, y + s),
            ],
            Vec::new(),
        )
    }

    #[test]
    fn overlapping_features_are_both_named_where_they_overlap() {
        let origins = Origins::Features(vec![
            ObstacleSource {
                place: "feature 1".into(),
                id: Some("B12".into()),
                polygon: square(0.0, 0.0, 2.0),
            },
            ObstacleSource {
                place: "feature 2".into(),
                id: None,
                polygon: square(1.0, 1.0, 2.0),
            },
        ]);
        assert_eq!(
            origins.obstacle_at(Point::new(0.5, 0.5)).as_deref(),
            Some("feature 1 (id \"B12\")")
        );
        assert_eq!(
            origins.obstacle_at(Point::new(1.5, 1.5)).as_deref(),
            Some("feature 1 (id \"B12\") and feature 2")
        );
        assert_eq!(origins.obstacle_at(Point::new(5.0, 5.0)), None);
    }

    #[test]
    fn grid_cells_are_named_by_column_and_row() {
        let map = Origins::Cells {
            origin: Point::new(0.0, 0.0),
            resolution: 1.0,
            rows: 4,
            rows_from_top: false,
        };
        assert_eq!(
            map.obstacle_at(Point::new(2.5, 1.5)).as_deref(),
            Some("cell (2, 1)")
        );
        let image = Origins::Cells {
            origin: Point::new(-1.0, -1.0),
            resolution: 0.5,
            rows: 4,
            rows_from_top: true,
        };
        // Bottom row of the image is row 3.
        assert_eq!(
            image.obstacle_at(Point::new(-0.9, -0.9)).as_deref(),
            Some("cell (0, 3)")
        );
        assert_eq!(
            image.obstacle_at(Point::new(-0.9, 0.9)).as_deref(),
            Some("cell (0, 0)")
        );
    }
}
