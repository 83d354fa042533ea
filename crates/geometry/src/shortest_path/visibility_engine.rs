//! The reference engine: the visibility graph plus A*.

use super::{
    anchor_source_and_targets, open_query, MinKey, Opening, Path, QueryError, ShortestPathEngine,
};
use crate::triangulation::Anchor;
use crate::visibility::{segment_sight, visible_nodes, VisibilityGraph};
use crate::{Domain, Point};
use petgraph::visit::EdgeRef;
use std::collections::BinaryHeap;
use std::sync::Arc;

/// Shortest paths by A* over the visibility graph of the turning vertices,
/// with the start and goal joined to the vertices they see (found by
/// triangular expansion per query). The reference engine: simple, exact,
/// quadratic memory in the worst case.
#[derive(Debug, Clone)]
pub struct VisibilityEngine {
    domain: Arc<Domain>,
    graph: VisibilityGraph,
}

const NO_NODE: u32 = u32::MAX;

impl VisibilityEngine {
    /// Builds the visibility graph of the domain.
    pub fn new(domain: Arc<Domain>) -> Self {
        let graph = VisibilityGraph::build(&domain);
        Self { domain, graph }
    }

    /// The visibility graph.
    pub fn graph(&self) -> &VisibilityGraph {
        &self.graph
    }

    fn endpoints_visible(&self, p: Point, anchor: Anchor) -> Vec<(usize, f64)> {
        let t = self.domain.triangulation();
        visible_nodes(&self.graph, t, p, anchor, false)
            .into_iter()
            .map(|(n, v)| (n.index(), (t.vertex(v as usize) - p).norm()))
            .collect()
    }

    /// Dijkstra/A* from `s` over the graph; `goal_links` are the nodes that
    /// see the goal with their distance to it. Returns the best length and
    /// the node sequence.
    fn search(
        &self,
        start_links: &[(usize, f64)],
        goal_links: &[(usize, f64)],
        goal: Point,
    ) -> Option<(f64, Vec<usize>)> {
        let g = &self.graph.graph;
        let t = self.domain.triangulation();
        let n = g.node_count();
        let mut dist = vec![f64::INFINITY; n];
        let mut prev = vec![NO_NODE; n];
        let mut to_goal = vec![f64::INFINITY; n];
        for &(v, d) in goal_links {
            to_goal[v] = to_goal[v].min(d);
        }
        let h = |v: usize| (t.vertex(g[petgraph::graph::NodeIndex::new(v)] as usize) - goal).norm();
        let mut heap = BinaryHeap::new();
        for &(v, d) in start_links {
            if d < dist[v] {
                dist[v] = d;
                heap.push(MinKey::new(d + h(v), v as u32));
            }
        }
        let mut best = (f64::INFINITY, NO_NODE);
        while let Some(key) = heap.pop() {
            let (f, v) = (key.priority(), key.id());
            if f >= best.0 {
                break;
            }
            let v = v as usize;
            let dv = dist[v];
            if f > dv + h(v) {
                continue;
            }
            if dv + to_goal[v] < best.0 {
                best = (dv + to_goal[v], v as u32);
            }
            for e in g.edges(petgraph::graph::NodeIndex::new(v)) {
                let w = if e.source().index() == v {
                    e.target().index()
                } else {
                    e.source().index()
                };
                let nd = dv + e.weight();
                if nd < dist[w] {
                    dist[w] = nd;
                    prev[w] = v as u32;
                    heap.push(MinKey::new(nd + h(w), w as u32));
                }
            }
        }
        if best.1 == NO_NODE {
            return None;
        }
        let mut seq = vec![best.1 as usize];
        while prev[*seq.last()?] != NO_NODE {
            let p = prev[*seq.last()?] as usize;
            seq.push(p);
        }
        seq.reverse();
        Some((best.0, seq))
    }
}

impl ShortestPathEngine for VisibilityEngine {
    fn domain(&self) -> &Domain {
        &self.domain
    }

    fn shortest_path(&self, from: Point, to: Point) -> Result<Option<Path>, QueryError> {
        let ((from, a), (to, b)) = match open_query(&self.domain, from, to)? {
            Opening::Apart => return Ok(None),
            Opening::Straight(from, to) => return Ok(Some(Path::from_points(vec![from, to]))),
            Opening::Search(from, to) => (from, to),
        };
        let start_links = self.endpoints_visible(from, a);
        let goal_links = self.endpoints_visible(to, b);
        let Some((_, seq)) = self.search(&start_links, &goal_links, to) else {
            return Ok(None);
        };
        let t = self.domain.triangulation();
        let mut points = vec![from];
        points.extend(
            seq.iter()
                .map(|&n| t.vertex(self.graph.graph[petgraph::graph::NodeIndex::new(n)] as usize)),
        );
        points.push(to);
        Ok(Some(
            Path::from_points(points).without_collinear_waypoints(),
        ))
    }

    fn distances_from(
        &self,
        from: Point,
        targets: &[Point],
    ) -> Result<Vec<Option<f64>>, QueryError> {
        let t = self.domain.triangulation();
        let ((from, a), anchored) = anchor_source_and_targets(&self.domain, from, targets)?;
        // Dijkstra from the source over the whole graph.
        let g = &self.graph.graph;
        let n = g.node_count();
        let mut dist = vec![f64::INFINITY; n];
        let mut heap = BinaryHeap::new();
        for (v, d) in self.endpoints_visible(from, a) {
            if d < dist[v] {
                dist[v] = d;
                heap.push(MinKey::new(d, v as u32));
            }
        }
        while let Some(key) = heap.pop() {
            let (d, v) = (key.priority(), key.id());
            let v = v as usize;
            if d > dist[v] {
                continue;
            }
            for e in g.edges(petgraph::graph::NodeIndex::new(v)) {
                let w = if e.source().index() == v {
                    e.target().index()
                } else {
                    e.source().index()
                };
                let nd = d + e.weight();
                if nd < dist[w] {
                    dist[w] = nd;
                    heap.push(MinKey::new(nd, w as u32));
                }
            }
        }

        Ok(anchored
            .into_iter()
            .map(|(p, b)| {
                if !t.connected(a, b) {
                    return None;
                }
                if segment_sight(t, from, p).is_visible() {
                    return Some((p - from).norm());
                }
                self.endpoints_visible(p, b)
                    .into_iter()
                    .map(|(v, d)| dist[v] + d)
                    .min_by(f64::total_cmp)
                    .filter(|d| d.is_finite())
            })
            .collect())
    }
}
