//! Property tests of the invariants over random domains: the engines
//! agree, paths lie in free space, lengths are metric, a visible pair's
//! length is the straight-line distance, and the visibility graph connects
//! every pair that the brute-force oracle finds.
// Test helpers unwrap: a failure there is a failed test.
#![allow(clippy::unwrap_used)]

use petgraph::algo::dijkstra;
use proptest::prelude::*;
use std::sync::Arc;
use trackability_geometry::testing::{
    naive_visibility_edges, visible_turning_vertices_pruned, visible_vertices_two_ways,
};
use trackability_geometry::{
    seeded, DistanceOracle, Domain, MeshEngine, OracleLayout, Path, Point, ShortestPathEngine,
    VisibilityEngine, DEFAULT_MEMORY_BUDGET,
};

/// Star-shaped or convex holes, one per cell of a grid (so disjoint).
fn star_domain() -> impl Strategy<Value = Domain> {
    let cell = (
        any::<bool>(),
        1.0f64..4.5,
        3usize..9,
        any::<bool>(),
        0.0f64..1.0,
    );
    (2usize..5, 2usize..5, prop::collection::vec(cell, 25)).prop_map(|(nx, ny, cells)| {
        let s = 10.0;
        let outer = vec![
            Point::new(0.0, 0.0),
            Point::new(nx as f64 * s, 0.0),
            Point::new(nx as f64 * s, ny as f64 * s),
            Point::new(0.0, ny as f64 * s),
        ];
        let mut holes = Vec::new();
        for i in 0..nx {
            for j in 0..ny {
                let (present, r, k, star, phase) = cells[i * 5 + j];
                if !present {
                    continue;
                }
                let c = Point::new((i as f64 + 0.5) * s, (j as f64 + 0.5) * s);
                let n = if star { 2 * k } else { k };
                let ring = (0..n)
                    .map(|m| {
                        let a = (m as f64 + phase) / n as f64 * std::f64::consts::TAU;
                        let rr = if star && m % 2 == 1 { r * 0.45 } else { r };
                        Point::new(c.x + rr * a.cos(), c.y + rr * a.sin())
                    })
                    .collect();
                holes.push(ring);
            }
        }
        Domain::new(outer, holes).expect("cells keep holes disjoint")
    })
}

/// Rectilinear obstacles on an integer grid: rectangles in 4x4 cells with
/// margins 0 or 1, so that neighbours share edges and touch at corners
/// (pinch points), with extra collinear vertices on long lines.
fn grid_domain() -> impl Strategy<Value = Domain> {
    let cell = (0u8..3, 0u8..2, 0u8..2, 0u8..2, 0u8..2);
    (2usize..6, 2usize..5, prop::collection::vec(cell, 30)).prop_map(|(nx, ny, cells)| {
        let s = 4.0;
        let (w, h) = (nx as f64 * s, ny as f64 * s);
        let outer = vec![
            Point::new(-1.0, -1.0),
            Point::new(w / 2.0, -1.0),
            Point::new(w + 1.0, -1.0),
            Point::new(w + 1.0, h + 1.0),
            Point::new(-1.0, h + 1.0),
        ];
        let mut holes = Vec::new();
        for i in 0..nx {
            for j in 0..ny {
                let (kind, a, b, c, d) = cells[i * 5 + j];
                if kind == 0 {
                    continue;
                }
                let (x0, x1) = (
                    i as f64 * s + f64::from(a),
                    (i + 1) as f64 * s - f64::from(b),
                );
                let (y0, y1) = (
                    j as f64 * s + f64::from(c),
                    (j + 1) as f64 * s - f64::from(d),
                );
                let mut ring = vec![Point::new(x0, y0)];
                // Collinear vertices along the bottom edge.
                for x in (x0 as i64 + 1)..(x1 as i64) {
                    ring.push(Point::new(x as f64, y0));
                }
                ring.extend([Point::new(x1, y0), Point::new(x1, y1), Point::new(x0, y1)]);
                holes.push(ring);
            }
        }
        Domain::new(outer, holes).expect("grid obstacles form a valid domain")
    })
}

/// Thin walls: slanted needles of width 1e-6 to 1e-2 (the thin walls
/// through a cell that a label stored per cell must not see past), one per
/// row of a 20 x 20 room, each from a random x to another, with gaps
/// between them and at the room's sides.
fn thin_wall_domain() -> impl Strategy<Value = Domain> {
    let wall = (0.5f64..9.0, 1.0f64..10.0, -0.6f64..0.6, -6i32..-1);
    prop::collection::vec(wall, 2..6).prop_map(|walls| {
        let outer = vec![
            Point::new(0.0, 0.0),
            Point::new(20.0, 0.0),
            Point::new(20.0, 20.0),
            Point::new(0.0, 20.0),
        ];
        let rows = walls.len() as f64;
        let holes = walls
            .iter()
            .enumerate()
            .map(|(i, &(x, len, slope, exp))| {
                let y = 20.0 * (i as f64 + 0.5) / rows;
                let width = 10f64.powi(exp);
                let (x0, x1) = (x, x + len);
                let (y0, y1) = (y, y + slope);
                vec![
                    Point::new(x0, y0),
                    Point::new(x1, y1),
                    Point::new(x1, y1 + width),
                    Point::new(x0, y0 + width),
                ]
            })
            .collect();
        Domain::new(outer, holes).expect("thin walls in their own rows form a valid domain")
    })
}

/// A simple polygon of teeth from below and above (its free faces' adjacency
/// a tree: every face but one a dead end), optionally with a diamond hole
/// standing on a tooth's top (a pinch point inside a pocket) and a square
/// hole (a cycle).
fn comb_domain() -> impl Strategy<Value = (Domain, Vec<usize>)> {
    (
        prop::collection::vec((0u8..4, 5u8..9), 3..8),
        any::<bool>(),
        any::<bool>(),
        prop::collection::vec(any::<prop::sample::Index>(), 4),
    )
        .prop_map(|(cols, diamond, square, picks)| {
            let n = cols.len();
            let w = 2.0;
            let mut ring: Vec<Point> = Vec::new();
            let mut put = |p: Point| {
                if ring.last() != Some(&p) {
                    ring.push(p);
                }
            };
            // The diamond stands on the middle of the highest bottom tooth.
            let (tip, _) = cols
                .iter()
                .enumerate()
                .max_by_key(|(_, c)| c.0)
                .expect("three columns or more");
            for (i, &(b, _)) in cols.iter().enumerate() {
                let (x0, y) = (i as f64 * w, f64::from(b));
                put(Point::new(x0, y));
                if i == tip {
                    put(Point::new(x0 + w / 2.0, y));
                }
                put(Point::new(x0 + w, y));
            }
            for (i, &(_, t)) in cols.iter().enumerate().rev() {
                let (x1, y) = ((i + 1) as f64 * w, f64::from(t));
                put(Point::new(x1, y));
                put(Point::new(x1 - w, y));
            }
            if ring.first() == ring.last() {
                ring.pop();
            }
            let mut holes = Vec::new();
            if diamond {
                let (x, y) = (tip as f64 * w + w / 2.0, f64::from(cols[tip].0));
                holes.push(vec![
                    Point::new(x, y),
                    Point::new(x + 0.5, y + 0.5),
                    Point::new(x, y + 1.0),
                    Point::new(x - 0.5, y + 0.5),
                ]);
            }
            if square && n > 3 {
                let x = (if tip == 1 { 2.0 } else { 1.0 }) * w + 0.5;
                holes.push(vec![
                    Point::new(x, 3.8),
                    Point::new(x + 1.0, 3.8),
                    Point::new(x + 1.0, 4.6),
                    Point::new(x, 4.6),
                ]);
            }
            let d = Domain::new(ring, holes).expect("a comb is a valid domain");
            let nv = d.triangulation().num_vertices();
            let vertices = picks.iter().map(|i| i.index(nv)).collect();
            (d, vertices)
        })
}

fn free_points(d: &Domain, seed: u64, n: usize) -> Vec<Point> {
    let (lo, hi) = d.bounding_box();
    let mut rng = trackability_geometry::seeded::Xorshift::from_state(seed | 1);
    let mut rnd = || rng.next_f64();
    let mut out = Vec::new();
    // Some ring vertices, then random points.
    // (A vertex shared by obstacles all around it is not free: skip those.)
    let ring_pts: Vec<Point> = d
        .polygons()
        .iter()
        .flat_map(|p| p.holes.iter().flatten().copied())
        .filter(|&p| d.contains(p))
        .collect();
    for k in 0..ring_pts.len().min(2) {
        out.push(ring_pts[(seed as usize + 7 * k) % ring_pts.len()]);
    }
    let mut guard = 0;
    while out.len() < n && guard < 100_000 {
        guard += 1;
        let p = Point::new(lo.x + rnd() * (hi.x - lo.x), lo.y + rnd() * (hi.y - lo.y));
        if d.contains(p) {
            out.push(p);
        }
    }
    out
}

fn check_invariants(domain: Domain, seed: u64) -> Result<(), TestCaseError> {
    let pts = free_points(&domain, seed, 6);
    check_invariants_at(domain, pts)
}

fn check_invariants_at(domain: Domain, pts: Vec<Point>) -> Result<(), TestCaseError> {
    domain
        .triangulation()
        .sanity_check()
        .map_err(TestCaseError::fail)?;
    let domain = Arc::new(domain);
    let mesh = MeshEngine::new(domain.clone());
    let vis = VisibilityEngine::new(domain.clone());
    let oracle = DistanceOracle::build(domain.clone(), DEFAULT_MEMORY_BUDGET).unwrap();
    // The same oracle in its other layout, hub labels (what a budget below
    // the tables' size builds).
    let labels =
        DistanceOracle::build_labels(domain.clone(), DEFAULT_MEMORY_BUDGET, &|_, _| {}).unwrap();
    prop_assert_eq!(labels.layout(), OracleLayout::HubLabels);
    let n = pts.len();
    let mut dist = vec![vec![None; n]; n];
    for i in 0..n {
        for j in 0..n {
            let (a, b) = (pts[i], pts[j]);
            let m = mesh.shortest_path(a, b).unwrap();
            let v = vis.shortest_path(a, b).unwrap();
            // The domain says which pairs are joined, as the engines find
            // (every pair, where free space is one component).
            prop_assert_eq!(
                domain.connected(a, b).unwrap(),
                m.is_some(),
                "connected({:?}, {:?}) differs from the engines' reachability",
                a,
                b
            );
            prop_assert!(!domain.free_space_is_connected() || m.is_some());
            check_oracle(&domain, &oracle, a, b, v.as_ref())?;
            check_oracle(&domain, &labels, a, b, v.as_ref())?;
            // `distance` (which the mesh engine answers without building the
            // path) is the path's length to the bit.
            prop_assert_eq!(mesh.distance(a, b).unwrap(), m.as_ref().map(|p| p.length));
            prop_assert_eq!(vis.distance(a, b).unwrap(), v.as_ref().map(|p| p.length));
            match (&m, &v) {
                (Some(m), Some(v)) => {
                    let tol = 1e-9 * v.length.max(1.0);
                    prop_assert!(
                        (m.length - v.length).abs() <= tol,
                        "engines disagree {a:?}->{b:?}: {} vs {}",
                        m.length,
                        v.length
                    );
                    for path in [m, v] {
                        let sum: f64 = path.points.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
                        prop_assert!((sum - path.length).abs() <= 1e-12 * sum.max(1.0));
                        for w in path.points.windows(2) {
                            prop_assert!(
                                domain.sight(w[0], w[1]).is_visible(),
                                "segment {w:?} leaves free space"
                            );
                        }
                    }
                    let straight = (b - a).norm();
                    if domain.sight(a, b).is_visible() {
                        prop_assert_eq!(m.length, straight);
                        prop_assert_eq!(v.length, straight);
                    } else {
                        // A blocked pair's path bends; its length may round
                        // to the straight one or a few ulps below it (a
                        // corner cut by 1e-16 is still a wall: (10, 2) to
                        // (3.5, 4.6) past (5, 4); (11, 8.333...) to (-1, 11)
                        // past (8, 9), one ulp below).
                        let rounding = 4.0 * f64::EPSILON * straight;
                        prop_assert!(
                            m.points.len() > 2 && m.length >= straight - rounding,
                            "a blocked pair's path must bend and be no shorter than straight: \
                             {a:?} -> {b:?}, {:?} of length {} (straight {straight})",
                            m.points,
                            m.length
                        );
                    }
                    dist[i][j] = Some(m.length);
                }
                (None, None) => {}
                _ => prop_assert!(false, "reachability differs for {a:?}->{b:?}"),
            }
        }
    }
    for i in 0..n {
        for j in 0..n {
            if let (Some(x), Some(y)) = (dist[i][j], dist[j][i]) {
                prop_assert!((x - y).abs() <= 1e-9 * x.max(1.0), "asymmetric");
            }
            for k in 0..n {
                if let (Some(ik), Some(ij), Some(jk)) = (dist[i][k], dist[i][j], dist[j][k]) {
                    prop_assert!(ik <= ij + jk + 1e-9 * ik.max(1.0), "triangle inequality");
                }
            }
        }
    }
    Ok(())
}

fn check_graph_against_oracle(domain: Domain) -> Result<(), TestCaseError> {
    let vis = VisibilityEngine::new(Arc::new(domain));
    let d = vis.domain();
    let g = vis.graph();
    for (a, b) in g.segments(d) {
        prop_assert!(
            d.sight(a, b).is_visible(),
            "graph edge {a:?}-{b:?} is not visible"
        );
    }
    let t = d.triangulation();
    for (u, w) in naive_visibility_edges(d) {
        let (nu, nw) = (g.node(u).unwrap(), g.node(w).unwrap());
        let from_u = dijkstra(&g.graph, nu, Some(nw), |e| *e.weight());
        let direct = (t.vertex(u) - t.vertex(w)).norm();
        let got = from_u.get(&nw).copied().unwrap_or(f64::INFINITY);
        prop_assert!(
            got <= direct * (1.0 + 1e-12),
            "oracle pair {u}-{w}: graph {got} > direct {direct}"
        );
    }
    Ok(())
}

/// The expansion through convex pieces sees exactly the vertices that
/// triangular expansion sees, from every vertex and from free points (on
/// edges and inside faces alike), and the turning ones when it drops the
/// windows that can see none. (Vertices with no free face are skipped.)
fn check_pieces_see_as_triangles(domain: &Domain, seed: u64) -> Result<(), TestCaseError> {
    let t = domain.triangulation();
    let from = (0..t.num_vertices())
        .map(|v| t.vertex(v))
        .chain(free_points(domain, seed, 6));
    for p in from {
        // A vertex between two touching obstacles has no free face to look from.
        let Some((by_pieces, by_triangles)) = visible_vertices_two_ways(domain, p) else {
            continue;
        };
        prop_assert_eq!(by_pieces, by_triangles, "from {:?}", p);
        // Dropping the windows that hold no turning vertex (with an id from
        // the least, the middle or the last on) loses none of them.
        let n = t.num_vertices();
        for min_id in [0, n / 2, n.saturating_sub(1)] {
            let (pruned, by_triangles) = visible_turning_vertices_pruned(domain, p, min_id)
                .expect("a point with a free face above");
            prop_assert_eq!(pruned, by_triangles, "from {:?}, ids from {}", p, min_id);
        }
    }
    Ok(())
}

/// 128 cases by default; `PROPTEST_CASES=N` for a longer hunt.
/// The oracle against the visibility engine's path `v` from a to b: the
/// same reachability, lengths to 1e-9, its path in free space from a to b,
/// and its `distance` (the table's sum) the path's length to rounding.
fn check_oracle(
    domain: &Domain,
    oracle: &DistanceOracle,
    a: Point,
    b: Point,
    v: Option<&Path>,
) -> Result<(), TestCaseError> {
    let o = oracle.shortest_path(a, b).unwrap();
    let od = oracle.distance(a, b).unwrap();
    match (&o, v) {
        (Some(o), Some(v)) => {
            let tol = 1e-9 * v.length.max(1.0);
            prop_assert!(
                (o.length - v.length).abs() <= tol,
                "oracle disagrees {a:?}->{b:?}: {} vs {}",
                o.length,
                v.length
            );
            let od = od.expect("a distance where there is a path");
            prop_assert!((od - o.length).abs() <= 1e-12 * o.length.max(1.0));
            // Never shorter than the straight segment but by rounding (the
            // obstacle game measures no distance for capture between
            // players farther apart than the radius and its path slack).
            let straight = (b - a).norm();
            prop_assert!(
                od >= straight - 4.0 * f64::EPSILON * straight,
                "oracle's length {od} below the straight {straight} for {a:?}->{b:?}"
            );
            prop_assert_eq!((o.start(), o.goal()), (a, b));
            for w in o.points.windows(2) {
                prop_assert!(
                    domain.sight(w[0], w[1]).is_visible(),
                    "oracle's segment {w:?} leaves free space"
                );
            }
        }
        (None, None) => prop_assert!(od.is_none()),
        _ => prop_assert!(false, "oracle's reachability differs for {a:?}->{b:?}"),
    }
    Ok(())
}

fn cases() -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(128)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    #[test]
    fn invariants_hold_among_star_shaped_holes(d in star_domain(), seed in any::<u64>()) {
        check_invariants(d, seed)?;
    }

    /// Thin walls: the oracle's pairs through a wall's ends, and the
    /// sight tests beside walls a millionth wide.
    #[test]
    fn invariants_hold_beside_thin_walls(d in thin_wall_domain(), seed in any::<u64>()) {
        check_invariants(d, seed)?;
    }

    #[test]
    fn invariants_hold_among_rectilinear_grid_obstacles(d in grid_domain(), seed in any::<u64>()) {
        check_invariants(d, seed)?;
    }

    /// Dead ends (a tree of faces, a pinch point inside a pocket, a cycle):
    /// random points and vertices, which sit at the pockets' corners.
    #[test]
    fn invariants_hold_in_combs_of_dead_ends((d, vertices) in comb_domain(), seed in any::<u64>()) {
        let mut pts = free_points(&d, seed, 5);
        pts.extend(vertices.iter().map(|&v| d.triangulation().vertex(v)));
        check_invariants_at(d, pts)?;
    }

    /// Closed pinch points (no path through a corner where obstacles
    /// touch): both engines, and the visibility graph's sectors. A point at
    /// a pinch point itself is left out: it belongs to all its sectors, so
    /// distances through it need not obey the triangle inequality.
    #[test]
    fn invariants_hold_among_grid_obstacles_with_closed_pinch_points(d in grid_domain(), seed in any::<u64>()) {
        let closed = Domain::from_polygons_with(
            d.polygons().to_vec(),
            trackability_geometry::PinchPoints::Closed,
        )
        .expect("the same rings");
        let t = closed.triangulation();
        let pts = free_points(&closed, seed, 6)
            .into_iter()
            .filter(|&p| t.vertex_at(p).is_none_or(|v| !t.is_pinch(v)))
            .collect();
        check_invariants_at(closed, pts)?;
    }

    /// Points on the edges between free triangles (where the mesh
    /// search's intervals lie, so a goal there sits on an interval's line):
    /// a point a third of the way along some edges, and random points.
    #[test]
    fn invariants_hold_for_points_on_triangle_edges(d in grid_domain(), seed in any::<u64>()) {
        let mut pts = free_points(&d, seed, 3);
        let free: Vec<[Point; 3]> = d
            .triangulation()
            .triangles()
            .filter(|(_, c)| *c == trackability_geometry::FaceClass::Free)
            .map(|(t, _)| t)
            .collect();
        let step = (free.len() / 4).max(1);
        for (k, tri) in free.iter().step_by(step).enumerate() {
            let (a, b) = (tri[k % 3], tri[(k + 1) % 3]);
            let p = a + (b - a) / 3.0;
            if d.contains(p) {
                pts.push(p);
            }
        }
        check_invariants_at(d, pts)?;
    }

    #[test]
    fn visibility_graph_matches_brute_force_oracle_star(d in star_domain()) {
        check_graph_against_oracle(d)?;
    }

    #[test]
    fn visibility_graph_matches_brute_force_oracle_grid(d in grid_domain()) {
        check_graph_against_oracle(d)?;
    }

    #[test]
    fn convex_pieces_see_as_triangles_do_star(d in star_domain(), seed in any::<u64>()) {
        check_pieces_see_as_triangles(&d, seed)?;
    }

    #[test]
    fn convex_pieces_see_as_triangles_do_grid(d in grid_domain(), seed in any::<u64>()) {
        check_pieces_see_as_triangles(&d, seed)?;
    }

    /// Rings of squares in round and square frames: where windows leave
    /// the ring through the gaps and see nothing more, so dropping them
    /// matters most (the square frame's fans of thin triangles).
    #[test]
    fn convex_pieces_see_as_triangles_do_on_rings_of_squares(
        n in 8usize..160,
        square_frame in any::<bool>(),
        seed in any::<u64>(),
    ) {
        let frame = if square_frame { seeded::Frame::Square } else { seeded::Frame::Round };
        let d = seeded::squares_on_circle(n, frame).unwrap();
        check_pieces_see_as_triangles(&d, seed)?;
    }

    #[test]
    fn convex_pieces_see_as_triangles_do_in_combs((d, _) in comb_domain(), seed in any::<u64>()) {
        check_pieces_see_as_triangles(&d, seed)?;
    }
}
