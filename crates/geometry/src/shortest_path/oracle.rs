//! The distance oracle: every shortest length between turning vertices
//! computed once, so that a query is two visibility expansions and a
//! minimum over pairs.
//!
//! Why it is exact: a shortest path between two points that do not see each
//! other bends only at turning vertices, and every maximal straight part of
//! it is a visibility-graph edge. So it is `s → u ⇝ v → t` with `u` seen
//! from `s`, `v` seen from `t` and `u ⇝ v` a shortest path in the graph:
//! its length is `|s u| + D(u, v) + |v t|` for the table `D` of the graph's
//! all-pairs shortest lengths, and every such sum is the length of a path
//! in free space, so the least of them over the pairs is the distance.
//!
//! Two layouts hold `D`: the all-pairs tables (12 bytes per ordered pair,
//! one lookup per pair of a query), and, when they do not fit the memory
//! budget, hub labels ([`super::hub_labels`]: 16 bytes per entry, a query
//! the entries of the seen nodes' labels), which give the same minimum.

use super::hub_labels::{check_labels, Best, HubLabels, LabelFault};
use super::latest::Latest;
#[cfg(doc)]
use super::open_query;
use super::pair_band::{self, Seen};
use super::{
    anchor_source_and_targets, checked_point, locate_endpoint, open_anchored_walled, point_along,
    point_along_kept, Endpoint, Opening, Path, QueryError, ShortestPathEngine,
};
use crate::side_record::SideRecord;
use crate::triangulation::Anchor;
use crate::triangulation::Triangulation;
use crate::visibility::{segment_sight, visible_nodes, visible_nodes_recorded, VisibilityGraph};
use crate::{Domain, Point};
use petgraph::visit::EdgeRef;
use std::sync::Arc;

/// The default memory budget of [`DistanceOracle::build`]: 1 GiB.
pub const DEFAULT_MEMORY_BUDGET: u64 = 1 << 30;

/// The bytes the tables take per ordered pair of graph nodes: a length
/// (`f64`) and the next node on the way (`u32`).
const BYTES_PER_PAIR: u64 = 12;

/// "No node": the entry of a pair in different components.
pub(super) const NO_NODE: u32 = u32::MAX;

/// Why an oracle was not built.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum OracleError {
    /// Neither layout fits the memory budget: the tables would exceed it,
    /// and the hub labels passed it while they were built.
    #[error("the distance oracle needs {needed} bytes of tables for {nodes} turning-vertex nodes ({BYTES_PER_PAIR} bytes per pair), and its hub labels passed the memory budget of {budget} bytes after {label_entries} entries")]
    OverBudget {
        /// The bytes the tables would take.
        needed: u64,
        /// The budget given.
        budget: u64,
        /// The visibility graph's nodes.
        nodes: usize,
        /// The label entries made when the labels passed the budget.
        label_entries: u64,
    },
    /// The tables came out without their invariants: a visibility-graph
    /// edge so short beside the lengths around it that rounding hides it
    /// (coordinates about 1e-16 apart relative to the domain's size).
    #[error("the distance oracle's tables are inconsistent at ({}, {}): {}; the domain has edges too short beside its size", .0.row, .0.column, .0.reason)]
    Inconsistent(TableFault),
    /// The hub labels came out without their invariants (as
    /// [`OracleError::Inconsistent`] for the tables).
    #[error("the distance oracle's hub labels are inconsistent at node {node}, entry {entry}: {reason}; the domain has edges too short beside its size")]
    InconsistentLabels {
        /// The node.
        node: usize,
        /// The entry of its label.
        entry: usize,
        /// What is wrong.
        reason: &'static str,
    },
}

/// How an oracle holds the graph's shortest lengths.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OracleLayout {
    /// All-pairs tables: 12 bytes per ordered pair of nodes, the fastest
    /// queries.
    Tables,
    /// Hub labels: 16 bytes per label entry, for graphs whose tables do
    /// not fit the budget; queries scan the seen nodes' labels.
    HubLabels,
}

/// The lengths and ways of an oracle, in one of its layouts.
#[derive(Debug, Clone)]
pub(super) enum Store {
    /// `length[u * n + v]`: the shortest length from node u to node v
    /// (infinite in different components); `next[u * n + v]`: the node
    /// after u on a shortest way from u to v (v itself for an edge, u for
    /// u = v, [`NO_NODE`] if none).
    Tables { length: Vec<f64>, next: Vec<u32> },
    /// Hub labels.
    Labels(HubLabels),
}

impl From<LabelFault> for OracleError {
    fn from(f: LabelFault) -> Self {
        OracleError::InconsistentLabels {
            node: f.node,
            entry: f.entry,
            reason: f.reason,
        }
    }
}

/// Where and why the tables break an invariant: each length non-negative
/// or infinite, zero on the diagonal, a hop where and only where there is
/// a way, each hop strictly nearer the goal.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TableFault {
    /// The row (from-node).
    pub row: usize,
    /// The column (to-node).
    pub column: usize,
    /// What is wrong.
    pub reason: &'static str,
}

/// The tables' invariants, which a build checks and a loaded index must
/// pass: each length non-negative or infinite, zero on the diagonal with
/// the node itself as hop; a hop where and only where the length is
/// finite, a node, and strictly nearer the goal than the node it leaves
/// (so that following hops from u to v ends, at v).
pub(super) fn check_tables(n: usize, length: &[f64], next: &[u32]) -> Result<(), TableFault> {
    use rayon::prelude::*;
    // Rows in parallel (each reads other rows at random: the pass is
    // bound by memory, not arithmetic); the first fault by row order.
    (0..n)
        .into_par_iter()
        .map(|row| check_row(n, length, next, row))
        .collect::<Vec<_>>()
        .into_iter()
        .collect()
}

/// [`check_tables`] for one row.
fn check_row(n: usize, length: &[f64], next: &[u32], row: usize) -> Result<(), TableFault> {
    for column in 0..n {
        let (l, h) = (length[row * n + column], next[row * n + column]);
        let fault = |reason| {
            Err(TableFault {
                row,
                column,
                reason,
            })
        };
        if l.is_nan() || l < 0.0 {
            return fault("a length negative or not a number");
        }
        if row == column {
            if l != 0.0 || h != row as u32 {
                return fault("a node's way to itself is not empty");
            }
            continue;
        }
        if (h == NO_NODE) != (l == f64::INFINITY) {
            return fault("a hop where there is no way, or none where there is");
        }
        if h == NO_NODE {
            continue;
        }
        if h as usize >= n {
            return fault("a hop that is not a node");
        }
        // (l is finite here, and no entry is NaN: row h's is checked in
        // its turn, and a NaN fails this test as well.)
        if length[h as usize * n + column].partial_cmp(&l) != Some(std::cmp::Ordering::Less) {
            return fault("a hop no nearer the goal");
        }
    }
    Ok(())
}

/// Which oracle a cached answer belongs to: a number per oracle built or
/// loaded (an address could be reused by the next one).
static NEXT_ID: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);

fn next_id() -> u64 {
    NEXT_ID.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
}

/// How many points' anchors and visible nodes a thread keeps.
const SEEN_CACHE_POINTS: usize = 8;

/// How many recorded expansions, nearest first, a point is checked
/// against. Two: a player walking a shortest path's segment between two
/// vertices is on the line through them, and its positions, rounded, fall
/// on either side of it step by step; an expansion tests that line (the
/// sight past one vertex grazes the other), so the record of the last
/// position fails and the one of the position before holds.
const RECORDS_CHECKED: usize = 2;

/// How many walls crossed by blocked segments a thread keeps: a game's
/// players, a step apart, are mostly kept apart by the wall of the step
/// before, and two players' segments (to each other and to a report)
/// are blocked by a few walls at a time.
const WALLS_KEPT: usize = 2;

/// The oracle's id and a point's bits: a [`SeenCache`] key.
type SeenKey = (u64, u64, u64);

/// What a thread knows of a point it was asked about: its anchor and,
/// once a search needed them, its visible nodes.
struct Known {
    anchor: Anchor,
    seen: Option<Seen>,
}

/// A point whose expansion was run and the record of its tests: every
/// point for which the record holds ([`SideRecord::holds_for`]) has the
/// same anchor and sees the same tangent nodes
/// ([`visible_nodes_recorded`]), so it gets its anchor and visible nodes
/// without a point location or an expansion, the same to the bit as from
/// scratch.
struct Recorded {
    /// The oracle whose graph the nodes are of.
    id: u64,
    center: Point,
    record: SideRecord,
    anchor: Anchor,
    /// The nodes seen, shared with every point the record holds for.
    nodes: Seen,
}

/// The anchors and visible nodes of the last few points asked about,
/// keyed by the oracle's id and the point's exact bits (the same point
/// gives the same answer, so the cache changes no result), replaced round
/// robin, and as many recorded expansions ([`Recorded`]). A game asks about
/// each player's position several times a step, and a player moves a
/// little each step, mostly seeing what it saw.
#[derive(Default)]
struct SeenCache {
    entries: Latest<(SeenKey, Known), SEEN_CACHE_POINTS>,
    recorded: Latest<Recorded, SEEN_CACHE_POINTS>,
    /// The walls the last blocked segments crossed, with their oracle's id.
    walls: Latest<(u64, [u32; 2]), WALLS_KEPT>,
    /// How many points got their nodes from a record (for tests).
    #[cfg(test)]
    reused: usize,
}

impl SeenCache {
    fn get(&self, key: SeenKey) -> Option<&Known> {
        self.entries.iter().find(|(k, _)| *k == key).map(|(_, v)| v)
    }

    /// Stores `known` for `key`, in place if the key is kept already, else
    /// in place of the oldest entry.
    fn put(&mut self, key: SeenKey, known: Known) {
        match self.entries.iter().position(|(k, _)| *k == key) {
            Some(i) => self.entries[i] = (key, known),
            None => {
                self.entries.keep((key, known));
            }
        }
    }

    /// The anchor of `p` (the point of `key`, which the cache does not
    /// keep) from a recorded expansion of oracle `id` that holds for it
    /// ([`SeenCache::recorded`]), kept with its visible nodes: the
    /// record's own list (no list is made).
    fn reuse_recorded(&mut self, id: u64, key: SeenKey, p: Point) -> Option<Anchor> {
        let d = &self.recorded[self.recorded(id, p)?];
        let anchor = d.anchor;
        self.entries.keep((
            key,
            Known {
                anchor,
                seen: Some(d.nodes.clone()),
            },
        ));
        #[cfg(test)]
        {
            self.reused += 1;
        }
        Some(anchor)
    }

    /// Whether a point the thread asked oracle `id` about lately (other
    /// than the one of `key`), or one whose expansion it recorded, lies in
    /// a face of `anchor` or one next to it (sharing an edge).
    fn near_recent(&self, id: u64, key: SeenKey, anchor: Anchor, t: &Triangulation) -> bool {
        let near = |other: Anchor| {
            t.anchor_faces(other).any(|g| {
                t.anchor_faces(anchor)
                    .any(|f| f == g || t.adj[f as usize].contains(&g))
            })
        };
        self.entries
            .iter()
            .filter(|(k, _)| k.0 == id && *k != key)
            .any(|(_, known)| near(known.anchor))
            || self.recorded.iter().any(|d| d.id == id && near(d.anchor))
    }

    /// The index of a recorded expansion of oracle `id` whose record holds
    /// for `p`: the nearest to `p` or the next nearest ([`RECORDS_CHECKED`]).
    fn recorded(&self, id: u64, p: Point) -> Option<usize> {
        // The nearest first, by squared distance (usize::MAX: none).
        let mut near = [(f64::INFINITY, usize::MAX); RECORDS_CHECKED];
        for (i, d) in self.recorded.iter().enumerate() {
            if d.id != id {
                continue;
            }
            let mut entry = ((d.center - p).norm_squared(), i);
            for slot in &mut near {
                if entry.0 < slot.0 {
                    std::mem::swap(slot, &mut entry);
                }
            }
        }
        near.into_iter()
            .map(|(_, i)| i)
            .filter(|&i| i != usize::MAX)
            .find(|&i| self.recorded[i].record.holds_for(p))
    }

    /// Whether segment `[a, b]` crosses a wall of oracle `id` kept by
    /// [`SeenCache::keep_wall`] (then it is blocked).
    fn crosses_wall(&self, id: u64, t: &Triangulation, a: Point, b: Point) -> bool {
        self.walls
            .iter()
            .any(|&(oracle, wall)| oracle == id && crate::visibility::crosses_wall(t, a, b, wall))
    }

    /// Keeps a wall a blocked segment of oracle `id` crossed.
    fn keep_wall(&mut self, id: u64, wall: [u32; 2]) {
        self.walls.keep((id, wall));
    }

    fn put_recorded(&mut self, recorded: Recorded) {
        self.recorded.keep(recorded);
    }
}

thread_local! {
    static SEEN: std::cell::RefCell<SeenCache> = std::cell::RefCell::new(SeenCache::default());
    /// A walk's buffers: the way's points, and those kept of them
    /// ([`ShortestPathEngine::point_toward`]).
    static WAY: std::cell::RefCell<(Vec<Point>, Vec<Point>)> = const { std::cell::RefCell::new((Vec::new(), Vec::new())) };
}

/// Exact shortest paths from a table of all-pairs shortest lengths between
/// the turning vertices (Dijkstra from every node of the visibility graph),
/// with the start and goal joined to the vertices they see. Builds in
/// O(n (m + n log n)) time and 12 n² bytes for n nodes and m edges of the
/// graph; a query costs two visibility expansions and one table lookup per
/// pair of vertices seen from the start and the goal. Where the tables
/// would pass the memory budget it holds hub labels instead
/// ([`OracleLayout::HubLabels`]: pruned landmark labeling, 16 bytes per
/// label entry, every pair of nodes sharing a hub on a shortest way), with
/// the same answers and queries that scan the seen vertices' labels.
#[derive(Debug, Clone)]
pub struct DistanceOracle {
    /// This oracle's key in the threads' caches.
    id: u64,
    pub(super) domain: Arc<Domain>,
    pub(super) graph: VisibilityGraph,
    /// Nodes of the graph.
    pub(super) n: usize,
    /// The lengths and ways.
    pub(super) store: Store,
}

impl DistanceOracle {
    /// Builds the visibility graph and its tables within `memory_budget`
    /// bytes ([`DEFAULT_MEMORY_BUDGET`] is the usual one): the all-pairs
    /// tables if they fit, else hub labels if they do.
    ///
    /// # Errors
    /// [`OracleError::OverBudget`] when neither fits (the tables' size is
    /// known before they are allocated; the labels stop when they pass the
    /// budget).
    pub fn build(domain: Arc<Domain>, memory_budget: u64) -> Result<Self, OracleError> {
        Self::build_observed(domain, memory_budget, &|_, _| {})
    }

    /// As [`DistanceOracle::build`], calling `progress(done, total)` as the
    /// tables' rows or the labels' hubs (one per graph node) are done, from
    /// any thread (first with 0 done).
    ///
    /// # Errors
    /// As [`DistanceOracle::build`].
    pub fn build_observed(
        domain: Arc<Domain>,
        memory_budget: u64,
        progress: &(dyn Fn(usize, usize) + Sync),
    ) -> Result<Self, OracleError> {
        let graph = VisibilityGraph::build(&domain);
        let n = graph.num_nodes();
        let needed = tables_bytes(n as u64);
        if needed <= memory_budget {
            let (length, next) = build_tables(&Adjacency::of(&graph), progress);
            check_tables(n, &length, &next).map_err(OracleError::Inconsistent)?;
            return Ok(Self::from_store(
                domain,
                graph,
                Store::Tables { length, next },
            ));
        }
        Self::labels_of(domain, graph, memory_budget, progress)
    }

    /// Builds the oracle in the hub-label layout whatever the tables would
    /// take (to compare the layouts on one domain).
    ///
    /// # Errors
    /// [`OracleError::OverBudget`] when the labels pass the budget.
    pub fn build_labels(
        domain: Arc<Domain>,
        memory_budget: u64,
        progress: &(dyn Fn(usize, usize) + Sync),
    ) -> Result<Self, OracleError> {
        let graph = VisibilityGraph::build(&domain);
        Self::labels_of(domain, graph, memory_budget, progress)
    }

    fn labels_of(
        domain: Arc<Domain>,
        graph: VisibilityGraph,
        memory_budget: u64,
        progress: &(dyn Fn(usize, usize) + Sync),
    ) -> Result<Self, OracleError> {
        let n = graph.num_nodes();
        let labels =
            HubLabels::build(&Adjacency::of(&graph), memory_budget, progress).map_err(|e| {
                OracleError::OverBudget {
                    needed: tables_bytes(n as u64),
                    budget: memory_budget,
                    nodes: n,
                    label_entries: e.entries,
                }
            })?;
        check_labels(&labels)?;
        Ok(Self::from_store(domain, graph, Store::Labels(labels)))
    }

    /// An oracle of a store that passed its check ([`check_tables`] or
    /// [`check_labels`]).
    pub(super) fn from_store(domain: Arc<Domain>, graph: VisibilityGraph, store: Store) -> Self {
        Self {
            id: next_id(),
            n: graph.num_nodes(),
            domain,
            graph,
            store,
        }
    }

    /// The visibility graph the tables are over.
    pub fn graph(&self) -> &VisibilityGraph {
        &self.graph
    }

    /// The layout of its lengths.
    pub fn layout(&self) -> OracleLayout {
        match self.store {
            Store::Tables { .. } => OracleLayout::Tables,
            Store::Labels(_) => OracleLayout::HubLabels,
        }
    }

    /// The bytes of its tables or labels (the memory the budget bounds).
    pub fn table_bytes(&self) -> u64 {
        match &self.store {
            Store::Tables { .. } => tables_bytes(self.n as u64),
            Store::Labels(l) => l.bytes(),
        }
    }

    fn key(&self, p: Point) -> SeenKey {
        (self.id, p.x.to_bits(), p.y.to_bits())
    }

    /// A query endpoint checked and anchored, its anchor from the thread's
    /// [`SeenCache`] when `p` was among the last points asked about or a
    /// recorded expansion holds for it (its visible nodes then too).
    fn anchored(&self, p: Point, endpoint: Endpoint) -> Result<(Point, Anchor), QueryError> {
        let p = checked_point(p, endpoint)?;
        let key = self.key(p);
        let known = SEEN.with(|cache| {
            let mut cache = cache.borrow_mut();
            match cache.get(key) {
                Some(known) => Some(known.anchor),
                None => cache.reuse_recorded(self.id, key, p),
            }
        });
        if let Some(anchor) = known {
            return Ok((p, anchor));
        }
        let anchor = locate_endpoint(&self.domain, p, endpoint)?;
        SEEN.with(|cache| cache.borrow_mut().put(key, Known { anchor, seen: None }));
        Ok((p, anchor))
    }

    /// Both ends of a query anchored ([`DistanceOracle::anchored`]) and
    /// sorted as [`open_query`] sorts them; a segment that crosses a wall
    /// this thread's last blocked queries found is blocked without a walk.
    fn open(&self, from: Point, to: Point) -> Result<Opening, QueryError> {
        let t = self.domain.triangulation();
        Ok(open_anchored_walled(
            &self.domain,
            self.anchored(from, Endpoint::Start)?,
            self.anchored(to, Endpoint::Goal)?,
            |(a, b)| SEEN.with(|cache| cache.borrow().crosses_wall(self.id, t, a, b)),
            |wall| SEEN.with(|cache| cache.borrow_mut().keep_wall(self.id, wall)),
        ))
    }

    /// The graph nodes seen from `p` (at `anchor`), from the thread's
    /// [`SeenCache`] when `p` was among the last points asked about.
    fn seen(&self, p: Point, anchor: Anchor) -> Seen {
        let key = self.key(p);
        if let Some(seen) = SEEN.with(|cache| cache.borrow().get(key).and_then(|k| k.seen.clone()))
        {
            return seen;
        }
        let t = self.domain.triangulation();
        // Only a point next to one asked about lately is recorded: a
        // player's next position is, a batch of unrelated queries is not
        // (and would pay for records no point reuses).
        let near = SEEN.with(|cache| cache.borrow().near_recent(self.id, key, anchor, t));
        let (nodes, record) = if near {
            visible_nodes_recorded(&self.graph, t, p, anchor)
        } else {
            (visible_nodes(&self.graph, t, p, anchor, true), None)
        };
        let seen: Seen = nodes
            .iter()
            .map(|&(node, v)| (node.index() as u32, t.vertex(v as usize)))
            .collect();
        SEEN.with(|cache| {
            let mut cache = cache.borrow_mut();
            cache.put(
                key,
                Known {
                    anchor,
                    seen: Some(seen.clone()),
                },
            );
            if let Some(record) = record {
                cache.put_recorded(Recorded {
                    id: self.id,
                    center: p,
                    record,
                    anchor,
                    nodes: seen.clone(),
                });
            }
        });
        seen
    }

    /// The least `|s u| + D(u, v) + |v t|` over the pairs of nodes seen
    /// from `s` and from `t`, with its pair: from the hub labels, or from
    /// the tables by [`pair_band::best_pair`] (the thread's band of the
    /// same node lists where it holds, else a scan).
    fn best_pair(&self, (s, from): (Point, &Seen), (t, to): (Point, &Seen)) -> Option<Best> {
        match &self.store {
            Store::Tables { length, next } => {
                pair_band::best_pair(self.id, &self.tables(length, next), (s, from), (t, to))
            }
            Store::Labels(labels) => labels.best((s, from), (t, to)),
        }
    }

    /// The tables as a pair scan reads them.
    fn tables<'a>(&'a self, length: &'a [f64], next: &'a [u32]) -> pair_band::Tables<'a> {
        pair_band::Tables {
            length,
            next,
            n: self.n,
        }
    }

    /// The points of the graph's shortest way of `best` (each hop strictly
    /// nearer its goal, by [`check_tables`] or [`check_labels`], so the
    /// walk ends).
    fn way(&self, best: &Best, out: &mut Vec<Point>) {
        let t = self.domain.triangulation();
        let at = |node: u32| {
            t.vertex(self.graph.graph[petgraph::graph::NodeIndex::new(node as usize)] as usize)
        };
        match &self.store {
            Store::Tables { next, .. } => {
                let (mut u, v) = (best.u, best.v);
                out.push(at(u));
                while u != v {
                    u = next[u as usize * self.n + v as usize];
                    out.push(at(u));
                }
            }
            Store::Labels(labels) => {
                let mut nodes = Vec::new();
                labels.way(best, &mut nodes);
                out.extend(nodes.into_iter().map(at));
            }
        }
    }
}

#[cfg(test)]
impl DistanceOracle {
    /// [`ShortestPathEngine::distance`] from scratch: the ends located and
    /// expanded without the thread's cache, as the first query of a
    /// thread would be.
    fn distance_from_scratch(&self, from: Point, to: Point) -> Result<Option<f64>, QueryError> {
        let end = |p: Point, e: Endpoint| -> Result<(Point, Anchor), QueryError> {
            let p = checked_point(p, e)?;
            Ok((p, locate_endpoint(&self.domain, p, e)?))
        };
        let seen = |(p, a): (Point, Anchor)| self.seen_from_scratch(p, a);
        Ok(
            match super::open_anchored(
                &self.domain,
                end(from, Endpoint::Start)?,
                end(to, Endpoint::Goal)?,
            ) {
                Opening::Apart => None,
                Opening::Straight(a, b) => Some((b - a).norm()),
                Opening::Search(a, b) => match &self.store {
                    Store::Tables { length, next } => pair_band::best_pair_scanned(
                        &self.tables(length, next),
                        (a.0, &seen(a)),
                        (b.0, &seen(b)),
                    ),
                    Store::Labels(labels) => labels.best((a.0, &seen(a)), (b.0, &seen(b))),
                }
                .map(|b| b.length),
            },
        )
    }

    /// The nodes seen from `p` (at `anchor`), by an expansion, whatever
    /// the thread's cache holds.
    fn seen_from_scratch(&self, p: Point, anchor: Anchor) -> Seen {
        let t = self.domain.triangulation();
        visible_nodes(&self.graph, t, p, anchor, true)
            .into_iter()
            .map(|(n, v)| (n.index() as u32, t.vertex(v as usize)))
            .collect()
    }

    /// How many points this thread has given their visible nodes from a
    /// recorded expansion.
    fn reused() -> usize {
        SEEN.with(|cache| cache.borrow().reused)
    }
}

/// The bytes of the all-pairs tables of `n` nodes.
pub(super) fn tables_bytes(n: u64) -> u64 {
    n.saturating_mul(n).saturating_mul(BYTES_PER_PAIR)
}

/// Dijkstra from every node, in parallel: the lengths and first hops, row
/// by row.
fn build_tables(
    adjacency: &Adjacency,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> (Vec<f64>, Vec<u32>) {
    use rayon::prelude::*;
    let n = adjacency.start.len() - 1;
    let mut length = vec![f64::INFINITY; n * n];
    let mut next = vec![NO_NODE; n * n];
    progress(0, n);
    let done = std::sync::atomic::AtomicUsize::new(0);
    length
        .par_chunks_mut(n.max(1))
        .zip(next.par_chunks_mut(n.max(1)))
        .enumerate()
        .for_each(|(u, (row, hops))| {
            adjacency.single_source(u, row, hops);
            let k = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
            if k % 64 == 0 || k == n {
                progress(k, n);
            }
        });
    (length, next)
}

/// The graph's edges in flat arrays (compressed rows): node u's
/// neighbours are `to[start[u]..start[u + 1]]`, at lengths `len[..]`.
pub(super) struct Adjacency {
    pub(super) start: Vec<u32>,
    pub(super) to: Vec<u32>,
    pub(super) len: Vec<f64>,
}

impl Adjacency {
    pub(super) fn of(graph: &VisibilityGraph) -> Self {
        let g = &graph.graph;
        let n = g.node_count();
        let mut degree = vec![0u32; n + 1];
        for e in g.edge_references() {
            degree[e.source().index() + 1] += 1;
            degree[e.target().index() + 1] += 1;
        }
        for i in 0..n {
            degree[i + 1] += degree[i];
        }
        let start = degree;
        let mut fill = start.clone();
        let m = start[n] as usize;
        let (mut to, mut len) = (vec![0u32; m], vec![0.0f64; m]);
        for e in g.edge_references() {
            let (a, b) = (e.source().index(), e.target().index());
            for (x, y) in [(a, b), (b, a)] {
                let k = fill[x] as usize;
                to[k] = y as u32;
                len[k] = *e.weight();
                fill[x] += 1;
            }
        }
        Self { start, to, len }
    }

    /// Dijkstra from node `u` over the whole graph: `row[v]` the shortest
    /// length to v, `hops[v]` the first node after u on the way.
    fn single_source(&self, u: usize, row: &mut [f64], hops: &mut [u32]) {
        hops[u] = u as u32;
        // The first hop: w itself when leaving u, else v's.
        self.dijkstra(
            u,
            row,
            |_| {},
            |w, v| hops[w] = if v == u { w as u32 } else { hops[v] },
        );
    }

    /// Dijkstra from node `u` over the whole graph into `row` (every entry
    /// infinite on entry): `settled(v)` as each node is taken, in order of
    /// length, and `lowered(w, v)` whenever v gives w a shorter length (the
    /// last call for w names its parent in the shortest-path tree).
    pub(super) fn dijkstra(
        &self,
        u: usize,
        row: &mut [f64],
        mut settled: impl FnMut(usize),
        mut lowered: impl FnMut(usize, usize),
    ) {
        let mut heap = NodeHeap::new(row.len());
        row[u] = 0.0;
        heap.push_or_lower(u as u32, row);
        while let Some(v) = heap.pop(row) {
            let (v, d) = (v as usize, row[v as usize]);
            settled(v);
            let edges = self.start[v] as usize..self.start[v + 1] as usize;
            for (&w, &l) in self.to[edges.clone()].iter().zip(&self.len[edges]) {
                let (w, nd) = (w as usize, d + l);
                if nd < row[w] {
                    row[w] = nd;
                    lowered(w, v);
                    heap.push_or_lower(w as u32, row);
                }
            }
        }
    }
}

/// A binary min-heap of nodes keyed by their tentative lengths (the row
/// being filled), each node in it at most once: a shorter length moves
/// its node up (decrease-key) instead of adding an entry, so a source's
/// Dijkstra pops each node once. A dense visibility graph (70 edges per
/// node in a gadget tree) otherwise pushes and pops every relaxation.
pub(super) struct NodeHeap {
    heap: Vec<u32>,
    /// Each node's index in `heap` (`NO_NODE`: not in it).
    at: Vec<u32>,
}

impl NodeHeap {
    pub(super) fn new(n: usize) -> Self {
        Self {
            heap: Vec::new(),
            at: vec![NO_NODE; n],
        }
    }

    /// Adds `v`, or moves it up after its key was lowered.
    pub(super) fn push_or_lower(&mut self, v: u32, key: &[f64]) {
        let i = match self.at[v as usize] {
            NO_NODE => {
                self.heap.push(v);
                self.heap.len() - 1
            }
            i => i as usize,
        };
        self.up(i, key);
    }

    /// Removes and returns the node of least key.
    pub(super) fn pop(&mut self, key: &[f64]) -> Option<u32> {
        let top = *self.heap.first()?;
        let last = self.heap.pop()?;
        self.at[top as usize] = NO_NODE;
        if !self.heap.is_empty() {
            self.heap[0] = last;
            self.down(0, key);
        }
        Some(top)
    }

    fn up(&mut self, mut i: usize, key: &[f64]) {
        let v = self.heap[i];
        while i > 0 {
            let parent = (i - 1) / 2;
            let p = self.heap[parent];
            if key[p as usize] <= key[v as usize] {
                break;
            }
            self.heap[i] = p;
            self.at[p as usize] = i as u32;
            i = parent;
        }
        self.heap[i] = v;
        self.at[v as usize] = i as u32;
    }

    fn down(&mut self, mut i: usize, key: &[f64]) {
        let v = self.heap[i];
        let n = self.heap.len();
        loop {
            let mut child = 2 * i + 1;
            if child >= n {
                break;
            }
            if child + 1 < n && key[self.heap[child + 1] as usize] < key[self.heap[child] as usize]
            {
                child += 1;
            }
            let c = self.heap[child];
            if key[v as usize] <= key[c as usize] {
                break;
            }
            self.heap[i] = c;
            self.at[c as usize] = i as u32;
            i = child;
        }
        self.heap[i] = v;
        self.at[v as usize] = i as u32;
    }
}

impl ShortestPathEngine for DistanceOracle {
    fn domain(&self) -> &Domain {
        &self.domain
    }

    fn shortest_path(&self, from: Point, to: Point) -> Result<Option<Path>, QueryError> {
        let ((from, a), (to, b)) = match self.open(from, to)? {
            Opening::Apart => return Ok(None),
            Opening::Straight(from, to) => return Ok(Some(Path::from_points(vec![from, to]))),
            Opening::Search(from, to) => (from, to),
        };
        let Some(best) = self.best_pair((from, &self.seen(from, a)), (to, &self.seen(to, b)))
        else {
            return Ok(None);
        };
        let mut points = vec![from];
        self.way(&best, &mut points);
        points.push(to);
        Ok(Some(
            Path::from_points(points).without_collinear_waypoints(),
        ))
    }

    /// The path's points gathered into the thread's buffers, not a new
    /// path: the same point as `shortest_path(from, to)?.point_at(len)`.
    fn point_toward(&self, from: Point, to: Point, len: f64) -> Result<Option<Point>, QueryError> {
        let ((from, a), (to, b)) = match self.open(from, to)? {
            Opening::Apart => return Ok(None),
            Opening::Straight(from, to) => return Ok(Some(point_along(&[from, to], len))),
            Opening::Search(from, to) => (from, to),
        };
        let Some(best) = self.best_pair((from, &self.seen(from, a)), (to, &self.seen(to, b)))
        else {
            return Ok(None);
        };
        WAY.with(|buffers| {
            let (points, kept) = &mut *buffers.borrow_mut();
            points.clear();
            points.push(from);
            self.way(&best, points);
            points.push(to);
            Ok(Some(point_along_kept(points, len, kept)))
        })
    }

    fn distances_from(
        &self,
        from: Point,
        targets: &[Point],
    ) -> Result<Vec<Option<f64>>, QueryError> {
        let t = self.domain.triangulation();
        let ((from, a), anchored) = anchor_source_and_targets(&self.domain, from, targets)?;
        let seen = self.seen(from, a);
        Ok(anchored
            .into_iter()
            .map(|(p, b)| {
                if !t.connected(a, b) {
                    None
                } else if segment_sight(t, from, p).is_visible() {
                    Some((p - from).norm())
                } else {
                    self.best_pair((from, &seen), (p, &self.seen(p, b)))
                        .map(|b| b.length)
                }
            })
            .collect())
    }

    /// The table's sum, without building the path: the same segments as
    /// the path's length, added in another order (so equal to rounding).
    fn distance(&self, from: Point, to: Point) -> Result<Option<f64>, QueryError> {
        let ((from, a), (to, b)) = match self.open(from, to)? {
            Opening::Apart => return Ok(None),
            Opening::Straight(from, to) => return Ok(Some((to - from).norm())),
            Opening::Search(from, to) => (from, to),
        };
        Ok(self
            .best_pair((from, &self.seen(from, a)), (to, &self.seen(to, b)))
            .map(|b| b.length))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_shapes::rect;
    use crate::VisibilityEngine;

    fn two_walls() -> Arc<Domain> {
        Arc::new(
            Domain::new(
                rect(0.0, 0.0, 10.0, 10.0),
                vec![rect(2.0, 2.0, 4.0, 8.0), rect(6.0, 1.0, 8.0, 9.0)],
            )
            .unwrap(),
        )
    }

    #[test]
    fn a_path_around_a_hole_goes_through_the_tables_way() {
        let d = Arc::new(
            Domain::new(rect(0.0, 0.0, 10.0, 10.0), vec![rect(4.0, 4.0, 6.0, 6.0)]).unwrap(),
        );
        let o = DistanceOracle::build(d, DEFAULT_MEMORY_BUDGET).unwrap();
        let (a, b) = (Point::new(1.0, 5.0), Point::new(9.0, 5.0));
        let path = o.shortest_path(a, b).unwrap().unwrap();
        assert_eq!(path.points.len(), 4);
        assert!((path.length - (2.0 * 10f64.sqrt() + 2.0)).abs() < 1e-14);
        assert_eq!(o.distance(a, b).unwrap(), Some(path.length));
        // A pair in sight: the straight segment, no table.
        let c = Point::new(1.0, 1.0);
        assert_eq!(o.distance(a, c).unwrap(), Some(4.0));
    }

    #[test]
    fn one_source_many_targets_are_the_single_queries() {
        let d = two_walls();
        let (o, v) = (
            DistanceOracle::build(d.clone(), DEFAULT_MEMORY_BUDGET).unwrap(),
            VisibilityEngine::new(d),
        );
        let targets = [(9.0, 5.0), (5.0, 5.0), (1.0, 1.0), (4.0, 5.0), (0.5, 0.5)]
            .map(|(x, y)| Point::new(x, y));
        let src = Point::new(0.5, 0.5);
        let many = o.distances_from(src, &targets).unwrap();
        for (t, d) in targets.iter().zip(many) {
            let single = v.distance(src, *t).unwrap().unwrap();
            assert!((d.unwrap() - single).abs() <= 1e-12 * single.max(1.0));
        }
    }

    #[test]
    fn tables_over_the_memory_budget_are_refused_before_they_are_built() {
        let d = two_walls();
        let nodes = VisibilityGraph::build(&d).num_nodes();
        let needed = (nodes * nodes * 12) as u64;
        let err = DistanceOracle::build(d.clone(), 100).unwrap_err();
        assert!(
            matches!(err, OracleError::OverBudget { needed: n, budget: 100, nodes: k, .. }
                if n == needed && k == nodes),
            "{err:?}"
        );
        assert!(err.to_string().contains(&format!("needs {needed} bytes")));
        let o = DistanceOracle::build(d.clone(), needed).unwrap();
        assert_eq!(o.table_bytes(), needed);
        assert_eq!(o.layout(), OracleLayout::Tables);
        // Below the tables' size: the labels, within the budget.
        let o = DistanceOracle::build(d, needed - 1).unwrap();
        assert_eq!(o.layout(), OracleLayout::HubLabels);
        assert!(o.table_bytes() < needed);
    }

    proptest::proptest! {
        /// A walk's end from the thread's buffers is the point of the
        /// path the oracle returns, to the bit, in both layouts; and so is
        /// the default's of another engine.
        #[test]
        fn a_walk_ends_where_the_returned_path_does(
            ends in proptest::collection::vec((0.0f64..16.0, -4.0f64..4.0), 2),
            lens in proptest::collection::vec(0.0f64..30.0, 1..6),
        ) {
            let d = corridor_and_thin_walls();
            let [a, b] = [ends[0], ends[1]].map(|(x, y)| Point::new(x, y));
            let mesh = crate::MeshEngine::new(d.clone());
            let oracles = [
                DistanceOracle::build(d.clone(), DEFAULT_MEMORY_BUDGET).unwrap(),
                DistanceOracle::build_labels(d.clone(), DEFAULT_MEMORY_BUDGET, &|_, _| {}).unwrap(),
            ];
            let engines: [&dyn ShortestPathEngine; 3] = [&oracles[0], &oracles[1], &mesh];
            for e in engines {
                for &len in &lens {
                    let walked = e.point_toward(a, b, len);
                    let along = e.shortest_path(a, b).map(|p| p.map(|p| p.point_at(len)));
                    let bits = |r: Result<Option<Point>, QueryError>| r.map(|p| p.map(|p| (p.x.to_bits(), p.y.to_bits())));
                    proptest::prop_assert_eq!(bits(walked), bits(along));
                }
            }
        }

        /// The node heap pops every node pushed once, in the order of its
        /// final key, however often keys were lowered in between.
        #[test]
        fn the_node_heap_pops_in_key_order(
            steps in proptest::collection::vec((0u32..40, 0.0f64..100.0), 1..200),
        ) {
            let mut key = vec![f64::INFINITY; 40];
            let mut heap = NodeHeap::new(40);
            for (v, k) in steps {
                if k < key[v as usize] {
                    key[v as usize] = k;
                    heap.push_or_lower(v, &key);
                }
            }
            let mut popped = Vec::new();
            while let Some(v) = heap.pop(&key) {
                popped.push(v);
            }
            let mut expected: Vec<u32> = (0..40).filter(|&v| key[v as usize].is_finite()).collect();
            expected.sort_by(|a, b| key[*a as usize].total_cmp(&key[*b as usize]));
            let keys = |vs: &[u32]| vs.iter().map(|&v| key[v as usize]).collect::<Vec<_>>();
            proptest::prop_assert_eq!(keys(&popped), keys(&expected));
            popped.sort_unstable();
            expected.sort_unstable();
            proptest::prop_assert_eq!(popped, expected);
        }
    }

    #[test]
    fn the_seen_cache_keeps_oracles_apart() {
        // The same points asked of two oracles in turn, over domains where
        // they see different vertices: each answers for its own domain.
        let (a, b) = (Point::new(1.0, 5.0), Point::new(9.0, 5.0));
        let hole = |x0: f64| {
            Arc::new(
                Domain::new(
                    rect(0.0, 0.0, 10.0, 10.0),
                    vec![rect(x0, 3.0, x0 + 2.0, 7.0)],
                )
                .unwrap(),
            )
        };
        let (d1, d2) = (hole(4.0), hole(3.0));
        let (o1, o2) = (
            DistanceOracle::build(d1.clone(), DEFAULT_MEMORY_BUDGET).unwrap(),
            DistanceOracle::build(d2.clone(), DEFAULT_MEMORY_BUDGET).unwrap(),
        );
        let (v1, v2) = (VisibilityEngine::new(d1), VisibilityEngine::new(d2));
        for _ in 0..3 {
            for (o, v) in [(&o1, &v1), (&o2, &v2)] {
                let (x, y) = (
                    o.distance(a, b).unwrap().unwrap(),
                    v.distance(a, b).unwrap().unwrap(),
                );
                assert!((x - y).abs() < 1e-12, "{x} vs {y}");
            }
        }
        assert_ne!(o1.distance(a, b).unwrap(), o2.distance(a, b).unwrap());
    }

    /// A corridor whose walls have a vertex every 0.25 (collinear runs, as
    /// a gadget's ribbons have) opening into a room with two thin walls.
    fn corridor_and_thin_walls() -> Arc<Domain> {
        let mut outer = vec![Point::new(0.0, 0.0)];
        outer.extend((1..=40).map(|i| Point::new(0.25 * f64::from(i), 0.0)));
        outer.extend([
            Point::new(10.0, -4.0),
            Point::new(16.0, -4.0),
            Point::new(16.0, 4.0),
            Point::new(10.0, 4.0),
        ]);
        outer.extend((0..40).rev().map(|i| Point::new(0.25 * f64::from(i), 0.5)));
        outer.dedup();
        let walls = vec![rect(12.0, -3.0, 12.01, 2.0), rect(14.0, -2.0, 14.01, 3.99)];
        Arc::new(Domain::new(outer, walls).unwrap())
    }

    #[test]
    fn walking_points_reuse_recorded_expansions_and_get_the_answers_from_scratch() {
        // A game's two players: one walks the corridor and the room, the
        // other walks towards it along the oracle's paths; every answer
        // equals the one from scratch to the bit, most points got their
        // nodes from a recorded expansion, and many pair minima came from a
        // band of the last queries (the tables' layout).
        let d = corridor_and_thin_walls();
        let m = crate::MeshEngine::new(d.clone());
        for o in [
            DistanceOracle::build(d.clone(), DEFAULT_MEMORY_BUDGET).unwrap(),
            DistanceOracle::build_labels(d.clone(), DEFAULT_MEMORY_BUDGET, &|_, _| {}).unwrap(),
        ] {
            let before = DistanceOracle::reused();
            let banded = pair_band::answered();
            let route = [
                (0.1, 0.25),
                (9.9, 0.25),
                (13.0, 3.5),
                (13.0, -3.5),
                (15.5, -3.5),
            ]
            .map(|(x, y)| Point::new(x, y));
            let (mut p, mut q) = (Point::new(15.5, 3.5), route[0]);
            let mut steps = 0;
            for leg in route.windows(2) {
                while (q - leg[1]).norm() > 1e-9 {
                    let d_pq = o.distance(p, q).unwrap().unwrap();
                    assert_eq!(Some(d_pq), o.distance_from_scratch(p, q).unwrap());
                    let mesh = m.distance(p, q).unwrap().unwrap();
                    assert!(
                        (d_pq - mesh).abs() <= 1e-9 * mesh.max(1.0),
                        "{d_pq} vs {mesh}"
                    );
                    let path = o.shortest_path(p, q).unwrap().unwrap();
                    assert!(path
                        .points
                        .windows(2)
                        .all(|s| d.sight(s[0], s[1]).is_visible()));
                    p = path.point_at(0.03);
                    let step = leg[1] - q;
                    q += step * (0.05 / step.norm()).min(1.0);
                    steps += 1;
                }
            }
            let reused = DistanceOracle::reused() - before;
            assert!(
                steps > 300 && reused * 2 > steps,
                "{reused} of {steps} steps"
            );
            let banded = pair_band::answered() - banded;
            if o.layout() == OracleLayout::Tables {
                assert!(banded * 4 > steps, "{banded} of {steps} steps from a band");
            }
        }
    }

    #[test]
    fn a_walker_on_a_segment_between_two_corners_reuses_the_records_of_both_sides() {
        // Regression: a player walking a shortest path's segment from corner
        // a to corner b is on the line a b, and its rounded positions fall
        // on either side of it; the expansion tests that line, so the
        // record of the last position fails every other step. The record
        // of the position before holds.
        use crate::predicates::Orientation::{Left, Right};
        let blocks = vec![rect(0.0, -1.0, 1.0, 0.0), rect(0.0, 0.01, 1.0, 1.0)];
        let d = Arc::new(Domain::new(rect(-1.0, -1.5, 2.0, 1.5), blocks).unwrap());
        let o = DistanceOracle::build(d.clone(), DEFAULT_MEMORY_BUDGET).unwrap();
        let (a, b, goal) = (
            Point::new(0.0, 0.0),
            Point::new(1.0, 0.01),
            Point::new(1.5, 1.2),
        );
        let (mut sides, mut steps) = ([0usize; 3], 0);
        let before = DistanceOracle::reused();
        for k in 50..450 {
            let p = a + (b - a) * (f64::from(k) / 500.0);
            assert_eq!(o.distance(p, goal), o.distance_from_scratch(p, goal));
            sides[crate::predicates::orient(a, b, p) as usize] += 1;
            steps += 1;
        }
        let reused = DistanceOracle::reused() - before;
        assert!(
            sides[Left as usize] > 10 && sides[Right as usize] > 10,
            "the walk keeps to one side of the line: {sides:?}"
        );
        assert!(reused * 10 > steps * 9, "{reused} of {steps} steps");
    }

    #[test]
    fn the_pairs_left_out_by_their_ways_never_hold_the_least_sum() {
        // The scan leaves out a pair whose way starts (or ends) at another
        // seen node; the least over the rest is the least over every pair
        // to rounding, on a grid of point pairs among thin walls.
        let d = corridor_and_thin_walls();
        let o = DistanceOracle::build(d.clone(), DEFAULT_MEMORY_BUDGET).unwrap();
        let Store::Tables { length, next } = &o.store else {
            panic!("tables")
        };
        let seen =
            |p: Point| o.seen_from_scratch(p, locate_endpoint(&d, p, Endpoint::Start).unwrap());
        let points: Vec<Point> = (0..12)
            .flat_map(|i| {
                (0..5).map(move |j| Point::new(0.3 + 1.37 * i as f64, -3.9 + 1.9 * j as f64))
            })
            .filter(|&p| d.contains(p))
            .collect();
        let mut compared = 0;
        for &s in &points {
            for &g in &points {
                if d.sight(s, g).is_visible() {
                    continue;
                }
                let (a, b) = (seen(s), seen(g));
                let all = a
                    .iter()
                    .flat_map(|&(u, at_u)| b.iter().map(move |&(v, at_v)| (u, at_u, v, at_v)))
                    .map(|(u, at_u, v, at_v)| {
                        (at_u - s).norm()
                            + length[u as usize * o.n + v as usize]
                            + (at_v - g).norm()
                    })
                    .fold(f64::INFINITY, f64::min);
                let kept = pair_band::best_pair_scanned(&o.tables(length, next), (s, &a), (g, &b))
                    .map_or(f64::INFINITY, |b| b.length);
                assert!(
                    (kept - all).abs() <= 1e-12 * all.max(1.0),
                    "{s:?} to {g:?}: {kept} against {all}"
                );
                compared += 1;
            }
        }
        assert!(compared > 100, "{compared}");
    }

    #[test]
    fn points_in_other_components_have_no_distance() {
        use crate::PolygonWithHoles;
        // Two rooms, each with a pillar (so that both have turning vertices
        // and the tables hold pairs in different components).
        let room = |x: f64| {
            PolygonWithHoles::new(
                rect(x, 0.0, x + 4.0, 4.0),
                vec![rect(x + 1.5, 1.5, x + 2.5, 2.5)],
            )
        };
        let d = Arc::new(Domain::from_polygons(vec![room(0.0), room(10.0)]).unwrap());
        let o = DistanceOracle::build(d, DEFAULT_MEMORY_BUDGET).unwrap();
        let (a, b) = (Point::new(0.5, 2.0), Point::new(13.5, 2.0));
        assert_eq!(o.shortest_path(a, b).unwrap(), None);
        assert_eq!(o.distance(a, b).unwrap(), None);
        assert_eq!(o.distances_from(a, &[b]).unwrap(), vec![None]);
        let c = Point::new(3.5, 2.0);
        assert!(o.distance(a, c).unwrap().unwrap() > 3.0);
    }

    #[test]
    fn points_outside_free_space_are_query_errors() {
        let o = DistanceOracle::build(two_walls(), DEFAULT_MEMORY_BUDGET).unwrap();
        let inside_wall = Point::new(3.0, 5.0);
        assert!(o.shortest_path(Point::new(1.0, 1.0), inside_wall).is_err());
        assert!(o.distance(inside_wall, Point::new(1.0, 1.0)).is_err());
        assert!(o
            .distances_from(Point::new(1.0, 1.0), &[Point::new(11.0, 1.0)])
            .is_err());
    }
}
