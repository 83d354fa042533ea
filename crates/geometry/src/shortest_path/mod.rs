//! Exact Euclidean shortest paths in a domain: two independent engines
//! behind one trait, and a distance oracle (tables built once) behind the
//! same trait.
//!
//! "Exact" means exact combinatorics (every decision an exact predicate on
//! input points) with lengths as sums of `f64` square roots. Both engines
//! return the same [`Path`] type; "no path" (the endpoints lie in different
//! components of free space) is `Ok(None)`, an endpoint outside closed free
//! space is an `Err`.

mod hub_labels;
mod latest;
pub(crate) mod mesh_engine;
mod oracle;
mod oracle_file;
mod pair_band;
mod visibility_engine;

pub use mesh_engine::{
    MeshEngine, HEURISTIC_MARGIN, ONE_TO_MANY_MIN_TARGETS, ROOT_PRUNE_TOLERANCE,
};
pub use oracle::{DistanceOracle, OracleError, OracleLayout, TableFault, DEFAULT_MEMORY_BUDGET};
pub use oracle_file::{domain_fingerprint, index_checksum, IndexError, INDEX_VERSION};
pub use visibility_engine::VisibilityEngine;

use crate::triangulation::PointLocation;
use crate::{Domain, Point};
use std::fmt;

/// A shortest path: its waypoints (start and goal included) and its length.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Path {
    /// Waypoints from start to goal; consecutive points see each other.
    pub points: Vec<Point>,
    /// Euclidean length: the sum of the segment lengths.
    pub length: f64,
}

impl Path {
    /// A path through the given points, its length summed.
    pub fn from_points(points: Vec<Point>) -> Self {
        let length = polyline_length(&points);
        Self { points, length }
    }

    /// The path without waypoints that lie exactly on the straight segment
    /// between their neighbours (decided exactly); the length is summed anew.
    pub fn without_collinear_waypoints(self) -> Self {
        if self.points.len() <= 2 {
            return self;
        }
        let mut out = Vec::with_capacity(self.points.len());
        kept_waypoints(&self.points, |p| out.push(p));
        Self::from_points(out)
    }

    /// The point at arc length `s` from the start (clamped to `[0, length]`):
    /// players walk paths at unit speed.
    ///
    /// ```
    /// use trackability_geometry::{Path, Point};
    /// let p = Path::from_points(vec![Point::new(0.0, 0.0), Point::new(3.0, 0.0), Point::new(3.0, 4.0)]);
    /// assert_eq!(p.point_at(5.0), Point::new(3.0, 2.0));
    /// assert_eq!(p.point_at(-1.0), Point::new(0.0, 0.0));
    /// assert_eq!(p.point_at(99.0), Point::new(3.0, 4.0));
    /// ```
    pub fn point_at(&self, s: f64) -> Point {
        point_along(&self.points, s)
    }

    /// The start point.
    pub fn start(&self) -> Point {
        self.points[0]
    }

    /// The goal point.
    pub fn goal(&self) -> Point {
        self.points[self.points.len() - 1]
    }
}

/// The point at arc length `s` along a polyline ([`Path::point_at`]: the
/// one place of that rule).
pub(crate) fn point_along(points: &[Point], s: f64) -> Point {
    let mut rest = s.max(0.0);
    for w in points.windows(2) {
        let seg = (w[1] - w[0]).norm();
        if rest <= seg {
            if seg == 0.0 {
                return w[0];
            }
            return w[0] + (w[1] - w[0]) * (rest / seg);
        }
        rest -= seg;
    }
    points.last().copied().unwrap_or_else(Point::origin)
}

/// The point at arc length `s` along the path of waypoints `points`
/// without its collinear waypoints: `Path::from_points(points)
/// .without_collinear_waypoints().point_at(s)`, into a buffer the caller
/// keeps (`kept`, cleared first) instead of a new path.
pub(crate) fn point_along_kept(points: &[Point], s: f64, kept: &mut Vec<Point>) -> Point {
    kept.clear();
    if points.len() <= 2 {
        return point_along(points, s);
    }
    kept_waypoints(points, |p| kept.push(p));
    point_along(kept, s)
}

/// The waypoints [`Path::without_collinear_waypoints`] keeps, in order:
/// the one place of that rule, for the path and for a length summed
/// without building it.
fn kept_waypoints(points: &[Point], mut keep: impl FnMut(Point)) {
    use crate::predicates::{collinear_between, orient, Orientation};
    let Some((&first, rest)) = points.split_first() else {
        return;
    };
    keep(first);
    let Some((&last, inner)) = rest.split_last() else {
        return;
    };
    let mut kept = first;
    for (i, &b) in inner.iter().enumerate() {
        let c = rest[i + 1];
        if orient(kept, b, c) == Orientation::Collinear
            && kept != c
            && collinear_between(kept, c, b)
        {
            continue;
        }
        keep(b);
        kept = b;
    }
    keep(last);
}

/// The length of `Path::from_points(points).without_collinear_waypoints()`,
/// to the bit, without allocating.
pub(crate) fn kept_length(points: &[Point]) -> f64 {
    if points.len() <= 2 {
        return polyline_length(points);
    }
    let mut length = 0.0;
    let mut prev: Option<Point> = None;
    kept_waypoints(points, |p| {
        if let Some(q) = prev {
            length += (p - q).norm();
        }
        prev = Some(p);
    });
    length
}

/// Sum of the segment lengths of a polyline.
pub fn polyline_length(points: &[Point]) -> f64 {
    points.windows(2).map(|w| (w[1] - w[0]).norm()).sum()
}

/// Which endpoint of a query.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Endpoint {
    /// The start point.
    Start,
    /// The goal point.
    Goal,
    /// Target `i` of a one-to-many query.
    Target(usize),
}

impl fmt::Display for Endpoint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Endpoint::Start => write!(f, "start"),
            Endpoint::Goal => write!(f, "goal"),
            Endpoint::Target(i) => write!(f, "target {i}"),
        }
    }
}

/// A query that cannot be answered because of its input.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum QueryError {
    /// An endpoint lies outside closed free space.
    #[error("{endpoint} point ({:?}, {:?}) is not in free space: it is {}", point.x, point.y, location.description())]
    NotInFreeSpace {
        /// Which endpoint.
        endpoint: Endpoint,
        /// The point.
        point: Point,
        /// Where it lies.
        location: PointLocation,
    },
    /// An endpoint has a coordinate the exact predicates cannot handle
    /// (non-finite, beyond 2^201, or non-zero below 2^-142: the same limits
    /// as a domain's vertices).
    #[error("{endpoint} point ({:?}, {:?}): {reason}", point.x, point.y)]
    BadCoordinate {
        /// Which endpoint.
        endpoint: Endpoint,
        /// The point.
        point: Point,
        /// What is wrong with it.
        reason: crate::predicates::CoordinateError,
    },
}

/// A (start, goal) query as [`distances_batch`] reads it: a pair of points,
/// or four coordinates `[sx, sy, tx, ty]` (the rows of an `(n, 4)` array,
/// read in place).
pub trait QueryPair {
    /// The start and the goal.
    fn endpoints(&self) -> (Point, Point);
}

impl QueryPair for (Point, Point) {
    #[inline]
    fn endpoints(&self) -> (Point, Point) {
        *self
    }
}

impl QueryPair for [f64; 4] {
    #[inline]
    fn endpoints(&self) -> (Point, Point) {
        (Point::new(self[0], self[1]), Point::new(self[2], self[3]))
    }
}

/// The distances of many (start, goal) pairs, answered in parallel on
/// rayon's threads, in the pairs' order: one entry per pair, as
/// [`ShortestPathEngine::distance`] answers it. The command line's
/// `distances` and the Python package's `Domain.distances` both use it
/// (the latter through [`distances_batch_with`]).
///
/// ```
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// use std::sync::Arc;
/// use trackability_geometry::{distances_batch, Domain, MeshEngine, Point};
/// let sq = |x: f64, y: f64, s: f64| vec![Point::new(x, y), Point::new(x + s, y),
///     Point::new(x + s, y + s), Point::new(x, y + s)];
/// let e = MeshEngine::new(Arc::new(Domain::new(sq(0.0, 0.0, 10.0), vec![sq(4.0, 4.0, 2.0)])?));
/// let pairs = [(Point::new(1.0, 1.0), Point::new(1.0, 4.0)), (Point::new(5.0, 5.0), Point::new(1.0, 1.0))];
/// let d = distances_batch(&e, &pairs);
/// assert_eq!(d[0].as_ref().ok(), Some(&Some(3.0)));
/// assert!(d[1].is_err()); // (5, 5) is inside the hole
/// // Rows of coordinates serve as well.
/// assert_eq!(distances_batch(&e, &[[1.0, 1.0, 1.0, 4.0]])[0], d[0]);
/// # Ok(()) }
/// ```
pub fn distances_batch<E, Q>(engine: &E, pairs: &[Q]) -> Vec<Result<Option<f64>, QueryError>>
where
    E: ShortestPathEngine + Sync + ?Sized,
    Q: QueryPair + Sync,
{
    distances_batch_with(engine, pairs, |answer| answer)
}

/// As [`distances_batch`], each answer mapped by `map` on the thread that
/// found it: a caller that keeps less than the whole answer (a length and a
/// status) never holds the batch's answers in full.
pub fn distances_batch_with<E, Q, T, F>(engine: &E, pairs: &[Q], map: F) -> Vec<T>
where
    E: ShortestPathEngine + Sync + ?Sized,
    Q: QueryPair + Sync,
    T: Send,
    F: Fn(Result<Option<f64>, QueryError>) -> T + Sync,
{
    use rayon::prelude::*;
    pairs
        .par_iter()
        .map(|q| {
            let (from, to) = q.endpoints();
            map(engine.distance(from, to))
        })
        .collect()
}

impl QueryError {
    /// The status word `distances` writes for a query that failed so:
    /// `blocked` for an endpoint inside an obstacle, `outside` for one
    /// outside every outer ring or beyond the coordinate range any domain
    /// can reach.
    pub fn status(&self) -> &'static str {
        match self {
            QueryError::NotInFreeSpace {
                location: PointLocation::Blocked,
                ..
            } => "blocked",
            QueryError::NotInFreeSpace { .. } | QueryError::BadCoordinate { .. } => "outside",
        }
    }
}

/// An exact shortest-path engine over a domain.
pub trait ShortestPathEngine {
    /// The domain searched.
    fn domain(&self) -> &Domain;

    /// The shortest path from `from` to `to`: `Ok(None)` when they lie in
    /// different components of free space.
    ///
    /// # Errors
    /// [`QueryError`] when an endpoint is not in closed free space.
    fn shortest_path(&self, from: Point, to: Point) -> Result<Option<Path>, QueryError>;

    /// Shortest-path lengths from one source to many targets (`None` for an
    /// unreachable target). Cheaper per target than separate queries.
    ///
    /// # Errors
    /// [`QueryError`] when the source or a target is not in closed free space.
    fn distances_from(
        &self,
        from: Point,
        targets: &[Point],
    ) -> Result<Vec<Option<f64>>, QueryError>;

    /// The geodesic distance between two points (`None`: unreachable).
    ///
    /// # Errors
    /// As [`ShortestPathEngine::shortest_path`].
    fn distance(&self, from: Point, to: Point) -> Result<Option<f64>, QueryError> {
        Ok(self.shortest_path(from, to)?.map(|p| p.length))
    }

    /// Where walking `len` along the shortest path from `from` toward `to`
    /// ends: `shortest_path(from, to)` and [`Path::point_at`]`(len)`, the
    /// same point to the bit (an engine may skip building the path).
    ///
    /// # Errors
    /// As [`ShortestPathEngine::shortest_path`].
    fn point_toward(&self, from: Point, to: Point, len: f64) -> Result<Option<Point>, QueryError> {
        Ok(self.shortest_path(from, to)?.map(|p| p.point_at(len)))
    }
}

/// Validates and locates a query endpoint: the point with signed zeros
/// normalized (the engines use it in place of the input) and its anchor,
/// or an error if a coordinate is out of range or the point is not in
/// closed free space.
pub(crate) fn anchor_endpoint(
    domain: &Domain,
    p: Point,
    endpoint: Endpoint,
) -> Result<(Point, crate::triangulation::Anchor), QueryError> {
    let p = checked_point(p, endpoint)?;
    Ok((p, locate_endpoint(domain, p, endpoint)?))
}

/// A query endpoint's coordinates checked, signed zeros normalized.
pub(crate) fn checked_point(p: Point, endpoint: Endpoint) -> Result<Point, QueryError> {
    crate::predicates::validate_point(p).map_err(|reason| QueryError::BadCoordinate {
        endpoint,
        point: p,
        reason,
    })?;
    Ok(crate::predicates::normalize_point(p))
}

/// The anchor of a checked endpoint, or the error if it is not in closed
/// free space.
pub(crate) fn locate_endpoint(
    domain: &Domain,
    p: Point,
    endpoint: Endpoint,
) -> Result<crate::triangulation::Anchor, QueryError> {
    let anchor =
        domain
            .triangulation()
            .anchor_valid(p)
            .map_err(|location| QueryError::NotInFreeSpace {
                endpoint,
                point: p,
                location,
            })?;
    Ok(anchor)
}

/// A query point checked and anchored.
pub(crate) type Anchored = (Point, crate::triangulation::Anchor);

/// What a point-to-point query comes to before any search: the two ends
/// in different components, in sight of each other, or a search between
/// the anchored ends.
pub(crate) enum Opening {
    /// No path: the ends lie in different components of free space.
    Apart,
    /// The straight segment between the (normalized) ends.
    Straight(Point, Point),
    /// A search is needed from the first to the second.
    Search(Anchored, Anchored),
}

/// Checks and anchors both ends of a query and sorts it into an
/// [`Opening`] (the visibility engine and the oracle open every query so).
pub(crate) fn open_query(domain: &Domain, from: Point, to: Point) -> Result<Opening, QueryError> {
    Ok(open_anchored(
        domain,
        anchor_endpoint(domain, from, Endpoint::Start)?,
        anchor_endpoint(domain, to, Endpoint::Goal)?,
    ))
}

/// [`open_query`] of two ends anchored already.
pub(crate) fn open_anchored(domain: &Domain, from: Anchored, to: Anchored) -> Opening {
    open_anchored_walled(domain, from, to, |_| false, |_| {})
}

/// [`open_anchored`], asking `crosses_known_wall` first whether the segment
/// crosses a wall found by an earlier query (then it is blocked, without a
/// walk: [`crate::visibility::crosses_wall`]), and handing `found_wall` the
/// wall a blocked walk finds.
pub(crate) fn open_anchored_walled(
    domain: &Domain,
    from: Anchored,
    to: Anchored,
    crosses_known_wall: impl FnOnce((Point, Point)) -> bool,
    found_wall: impl FnOnce([u32; 2]),
) -> Opening {
    let t = domain.triangulation();
    if !t.connected(from.1, to.1) {
        return Opening::Apart;
    }
    if crosses_known_wall((from.0, to.0)) {
        return Opening::Search(from, to);
    }
    match crate::visibility::segment_sight_walled(t, from, to) {
        (sight, _) if sight.is_visible() => Opening::Straight(from.0, to.0),
        (_, wall) => {
            if let Some(wall) = wall {
                found_wall(wall);
            }
            Opening::Search(from, to)
        }
    }
}

impl Domain {
    /// Whether a path joins `a` and `b` in closed free space: whether they
    /// lie in one of its components (a closed pinch point joins the
    /// components of its sectors). The engines answer `None` for exactly
    /// the pairs this says `false` of; it costs two point locations, no
    /// search.
    ///
    /// ```
    /// # fn main() -> Result<(), Box<dyn std::error::Error>> {
    /// use trackability_geometry::{Domain, Point, PolygonWithHoles};
    /// let square = |x: f64| {
    ///     let ring = vec![Point::new(x, 0.0), Point::new(x + 1.0, 0.0), Point::new(x + 1.0, 1.0), Point::new(x, 1.0)];
    ///     PolygonWithHoles::new(ring, vec![])
    /// };
    /// let two = Domain::from_polygons(vec![square(0.0), square(2.0)])?;
    /// assert!(two.connected(Point::new(0.5, 0.5), Point::new(0.2, 0.9))?);
    /// assert!(!two.connected(Point::new(0.5, 0.5), Point::new(2.5, 0.5))?);
    /// assert!(two.connected(Point::new(1.5, 0.5), Point::new(0.5, 0.5)).is_err());
    /// assert!(!two.free_space_is_connected());
    /// let one = Domain::from_polygons(vec![square(0.0)])?;
    /// assert!(one.free_space_is_connected());
    /// # Ok(()) }
    /// ```
    ///
    /// # Errors
    /// A point with a bad coordinate or not in free space (`a` named the
    /// start, `b` the goal).
    pub fn connected(&self, a: Point, b: Point) -> Result<bool, QueryError> {
        let (_, from) = anchor_endpoint(self, a, Endpoint::Start)?;
        let (_, to) = anchor_endpoint(self, b, Endpoint::Goal)?;
        Ok(self.triangulation().connected(from, to))
    }

    /// Whether closed free space is one component: then any two of its
    /// points are [`Domain::connected`], with no location needed.
    pub fn free_space_is_connected(&self) -> bool {
        self.triangulation().is_one_component()
    }
}

/// The source and the targets of a one-to-many query, checked and anchored
/// (a target's error names its index).
pub(crate) fn anchor_source_and_targets(
    domain: &Domain,
    from: Point,
    targets: &[Point],
) -> Result<(Anchored, Vec<Anchored>), QueryError> {
    let source = anchor_endpoint(domain, from, Endpoint::Start)?;
    let anchored = targets
        .iter()
        .enumerate()
        .map(|(i, &p)| anchor_endpoint(domain, p, Endpoint::Target(i)))
        .collect::<Result<Vec<_>, _>>()?;
    Ok((source, anchored))
}

/// A fast hasher for small integer keys (FxHash's multiply-rotate).
#[derive(Default, Clone, Copy)]
pub(crate) struct FxHasher(u64);

impl std::hash::Hasher for FxHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(u64::from(b));
        }
    }
    fn write_u32(&mut self, i: u32) {
        self.write_u64(u64::from(i));
    }
    fn write_u64(&mut self, i: u64) {
        self.0 = (self.0.rotate_left(5) ^ i).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
    fn write_usize(&mut self, i: usize) {
        self.write_u64(i as u64);
    }
}

pub(crate) type FxMap<K, V> =
    std::collections::HashMap<K, V, std::hash::BuildHasherDefault<FxHasher>>;

/// A min-heap key: a priority and an id, smallest priority first, ties by
/// the smaller id. Priorities are lengths or lengths plus lower bounds, never
/// negative: the key keeps the priority's bits, whose order as integers is
/// the order of non-negative floats, above the id in one 128-bit integer,
/// so a comparison is one integer comparison (`-0.0` is stored as `0.0`; a
/// negative or NaN priority is a bug, checked in debug builds).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct MinKey {
    /// The priority's bits in the high 64 bits, the id in the low 32.
    key: u128,
}

impl MinKey {
    /// The key of `id` at priority `f` (non-negative).
    #[inline]
    pub(crate) fn new(f: f64, id: u32) -> Self {
        debug_assert!(f >= 0.0, "negative or NaN heap priority {f}");
        Self {
            key: (u128::from((f + 0.0).to_bits()) << 64) | u128::from(id),
        }
    }

    /// The priority.
    #[inline]
    pub(crate) fn priority(self) -> f64 {
        f64::from_bits((self.key >> 64) as u64)
    }

    /// The id.
    #[inline]
    pub(crate) fn id(self) -> u32 {
        self.key as u32
    }
}

impl PartialOrd for MinKey {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for MinKey {
    #[inline]
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        other.key.cmp(&self.key)
    }
}

#[cfg(test)]
mod tests;
