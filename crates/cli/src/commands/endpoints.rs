//! Query endpoints that are not in free space: the message that says where
//! they are and where to go, and `--snap`, which moves them there.

use crate::format::num;
use anyhow::Result;
use trackability_geometry::io::Origins;
use trackability_geometry::{Domain, Point, PointLocation, QueryError};

/// A query error, said so that a user knows where to go: the input's
/// obstacle that holds the endpoint (its feature and id, or its grid cell;
/// the domain's hole where the format keeps no origin), or the domain's
/// extent, and the nearest free point.
pub(crate) fn explain(
    err: QueryError,
    domain: &Domain,
    origins: &Origins,
    radius: Option<f64>,
) -> anyhow::Error {
    let QueryError::NotInFreeSpace {
        point, location, ..
    } = err
    else {
        return err.into();
    };
    let place = match location {
        PointLocation::Blocked => match (origins.obstacle_at(point), radius) {
            (Some(named), _) => format!(" ({named})"),
            (None, Some(r)) => format!(" (one grown by the robot radius {}: --radius)", num(r)),
            (None, None) => match domain.obstacle_at(point) {
                Some(o) => format!(" (hole {} of polygon {})", o.hole, o.polygon),
                None => String::new(),
            },
        },
        PointLocation::Outside => {
            let (lo, hi) = domain.bounding_box();
            format!(
                ", which spans x {} to {} and y {} to {}",
                num(lo.x),
                num(hi.x),
                num(lo.y),
                num(hi.y)
            )
        }
        PointLocation::Free | PointLocation::Boundary => String::new(),
    };
    let nearest = match domain.nearest_free_point(point) {
        Ok(s) => format!(
            "; the nearest free point is ({}, {}), {} away (--snap moves it there)",
            num(s.point.x),
            num(s.point.y),
            num(s.distance)
        ),
        Err(e) => format!("; {e}"),
    };
    anyhow::anyhow!("{err}{place}{nearest}")
}

/// With `--snap`: the endpoint moved to the nearest free point (said on
/// stderr), and how far.
pub(crate) fn snapped(domain: &Domain, p: Point, which: &str) -> Result<(Point, f64)> {
    let (q, moved) = snap_quietly(domain, p).map_err(|e| anyhow::anyhow!("{which}: {e}"))?;
    if moved > 0.0 {
        eprintln!(
            "snapped the {which} point ({}, {}) to ({}, {}), {} away",
            num(p.x),
            num(p.y),
            num(q.x),
            num(q.y),
            num(moved)
        );
    }
    Ok((q, moved))
}

/// The nearest free point and the distance to it, without a word (for
/// many queries, where the output records the distances).
pub(crate) fn snap_quietly(
    domain: &Domain,
    p: Point,
) -> Result<(Point, f64), trackability_geometry::SnapError> {
    domain.nearest_free_point(p).map(|s| (s.point, s.distance))
}
