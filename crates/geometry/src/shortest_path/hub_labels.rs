//! Hub labels over the visibility graph: the distance oracle's layout when
//! the all-pairs tables do not fit its memory budget.
//!
//! Every node u keeps a label, a list of (hub h, D(u, h), the node after u
//! on a shortest way to h), such that any two nodes u, v share a hub on a
//! shortest way between them: D(u, v) = min over the common hubs h of
//! D(u, h) + D(h, v) (the 2-hop cover property). The labels come from
//! pruned Dijkstra searches (pruned landmark labeling, Akiba, Iwata and
//! Yoshida 2013): hubs are taken in order of falling coverage of sampled
//! shortest-path trees ([`hub_order`]), and the
//! search from hub h adds h to the label of each node v it settles at
//! length d unless the labels built so far already give D(h, v) <= d; it
//! stops expanding there. Cover: among the nodes of all shortest ways
//! from u to v, take the one earliest in the order, h, on such a way W.
//! The search from h is not pruned at any node w of W: that would need an
//! earlier hub h' with D(h, h') + D(h', w) = D(h, w), and replacing W's
//! part from h to w by a way through h' gives a shortest way from u to v
//! through h', earlier than h. So h lands in the labels of u and of v with
//! the exact lengths (up to rounding: a sum that rounds equal prunes as an
//! exact tie would, through a hub whose sum is as short).
//!
//! A query over the nodes seen from s and from t is then the least
//! `|s u| + D(u, h) + D(h, v) + |v t|` over hubs h in the labels of u and
//! of v: the same minimum as the tables' `|s u| + D(u, v) + |v t|`, by
//! the cover property. Memory: 16 bytes per entry; time: the entries of
//! the labels of the seen nodes, instead of one lookup per pair.

use super::oracle::{Adjacency, NodeHeap, NO_NODE};
use super::pair_band::node_distance;
use crate::Point;

/// Bytes per label entry: the hub (`u32`), the length (`f64`), the next
/// node toward the hub (`u32`).
const BYTES_PER_ENTRY: u64 = 16;

/// The bytes of the labels of `nodes` nodes with `entries` entries in all:
/// the hub order (4 per node), the label ranges (8 per node, and 8) and the
/// entries.
pub(super) fn labels_bytes(nodes: u64, entries: u64) -> u64 {
    nodes
        .saturating_mul(12)
        .saturating_add(8)
        .saturating_add(entries.saturating_mul(BYTES_PER_ENTRY))
}

/// The labels in flat arrays: node u's entries are `start[u]..start[u +
/// 1]`, hubs by rank in increasing order.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct HubLabels {
    /// The nodes in hub order (rank -> node).
    pub(super) order: Vec<u32>,
    /// Where each node's entries start (n + 1 values).
    pub(super) start: Vec<u64>,
    /// Each entry's hub, by its rank.
    pub(super) hub: Vec<u32>,
    /// Each entry's shortest length from the node to the hub.
    pub(super) length: Vec<f64>,
    /// Each entry's next node toward the hub (the node itself at its own
    /// hub entry).
    pub(super) toward: Vec<u32>,
}

/// The labels passed the budget while they were built.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct OverBudget {
    /// Entries made when the budget was passed.
    pub(super) entries: u64,
}

/// The least `|s u| + D(u, v) + |v t|` found, and where: u, v and (for
/// labels) the hub's rank on the way.
#[derive(Clone, Copy, Debug)]
pub(super) struct Best {
    pub(super) length: f64,
    pub(super) u: u32,
    pub(super) v: u32,
    pub(super) hub: u32,
}

/// Per-thread scratch of a query: the best `|s u| + D(u, h)` per hub rank,
/// valid where its stamp is the query's.
#[derive(Default)]
struct Scratch {
    value: Vec<f64>,
    from: Vec<u32>,
    stamp: Vec<u32>,
    now: u32,
}

thread_local! {
    static SCRATCH: std::cell::RefCell<Scratch> = std::cell::RefCell::new(Scratch::default());
}

impl HubLabels {
    /// Builds the labels of the graph `adjacency`, refusing to pass
    /// `budget` bytes (fixed arrays included); `progress(hubs done, n)`
    /// after each 64 hubs. The budget bounds the labels kept: while they
    /// grow, each node's list may hold up to twice its entries' room, and
    /// the search's arrays take 28 bytes per node more.
    pub(super) fn build(
        adjacency: &Adjacency,
        budget: u64,
        progress: &(dyn Fn(usize, usize) + Sync),
    ) -> Result<Self, OverBudget> {
        let n = adjacency.start.len() - 1;
        let order = hub_order(adjacency);
        let mut labels: Vec<Vec<(u32, f64, u32)>> = vec![Vec::new(); n];
        let mut entries = 0u64;
        let mut hub_length = vec![f64::INFINITY; n];
        let mut dist = vec![f64::INFINITY; n];
        let mut parent = vec![NO_NODE; n];
        let mut touched: Vec<u32> = Vec::new();
        let mut heap = NodeHeap::new(n);
        progress(0, n);
        for (rank, &h) in order.iter().enumerate() {
            for &(r, l, _) in &labels[h as usize] {
                hub_length[r as usize] = l;
            }
            dist[h as usize] = 0.0;
            parent[h as usize] = h;
            touched.push(h);
            heap.push_or_lower(h, &dist);
            while let Some(v) = heap.pop(&dist) {
                let d = dist[v as usize];
                let known = labels[v as usize]
                    .iter()
                    .map(|&(r, l, _)| hub_length[r as usize] + l)
                    .fold(f64::INFINITY, f64::min);
                if known <= d {
                    continue;
                }
                labels[v as usize].push((rank as u32, d, parent[v as usize]));
                entries += 1;
                if labels_bytes(n as u64, entries) > budget {
                    return Err(OverBudget { entries });
                }
                let edges =
                    adjacency.start[v as usize] as usize..adjacency.start[v as usize + 1] as usize;
                for (&w, &l) in adjacency.to[edges.clone()]
                    .iter()
                    .zip(&adjacency.len[edges])
                {
                    let nd = d + l;
                    if nd < dist[w as usize] {
                        if dist[w as usize] == f64::INFINITY {
                            touched.push(w);
                        }
                        dist[w as usize] = nd;
                        parent[w as usize] = v;
                        heap.push_or_lower(w, &dist);
                    }
                }
            }
            for &t in &touched {
                dist[t as usize] = f64::INFINITY;
                parent[t as usize] = NO_NODE;
            }
            touched.clear();
            for &(r, _, _) in &labels[h as usize] {
                hub_length[r as usize] = f64::INFINITY;
            }
            if (rank + 1) % 64 == 0 || rank + 1 == n {
                progress(rank + 1, n);
            }
        }
        let mut out = Self {
            order,
            start: Vec::with_capacity(n + 1),
            hub: Vec::with_capacity(entries as usize),
            length: Vec::with_capacity(entries as usize),
            toward: Vec::with_capacity(entries as usize),
        };
        out.start.push(0);
        for label in labels {
            for (r, l, t) in label {
                out.hub.push(r);
                out.length.push(l);
                out.toward.push(t);
            }
            out.start.push(out.hub.len() as u64);
        }
        Ok(out)
    }

    /// The nodes.
    pub(super) fn nodes(&self) -> usize {
        self.order.len()
    }

    /// The bytes the labels take.
    pub(super) fn bytes(&self) -> u64 {
        labels_bytes(self.nodes() as u64, self.hub.len() as u64)
    }

    fn entries_of(&self, u: u32) -> std::ops::Range<usize> {
        self.start[u as usize] as usize..self.start[u as usize + 1] as usize
    }

    /// The least `|s u| + D(u, h) + D(h, v) + |v t|` over the nodes u seen
    /// from s (`from`: node and position, at `start`), v seen from t (`to`,
    /// at `goal`) and the hubs h of both labels.
    pub(super) fn best(
        &self,
        (start, from): (Point, &[(u32, Point)]),
        (goal, to): (Point, &[(u32, Point)]),
    ) -> Option<Best> {
        SCRATCH.with(|scratch| {
            let mut s = scratch.borrow_mut();
            let n = self.nodes();
            if s.value.len() < n {
                s.value.resize(n, f64::INFINITY);
                s.from.resize(n, NO_NODE);
                s.stamp.resize(n, 0);
            }
            s.now = s.now.wrapping_add(1);
            if s.now == 0 {
                s.stamp.iter_mut().for_each(|x| *x = 0);
                s.now = 1;
            }
            let now = s.now;
            for &(u, at) in from {
                let du = node_distance(at, start);
                for k in self.entries_of(u) {
                    let (h, l) = (self.hub[k] as usize, du + self.length[k]);
                    if s.stamp[h] != now || l < s.value[h] {
                        s.stamp[h] = now;
                        s.value[h] = l;
                        s.from[h] = u;
                    }
                }
            }
            let mut best: Option<Best> = None;
            for &(v, at) in to {
                let dv = node_distance(at, goal);
                for k in self.entries_of(v) {
                    let h = self.hub[k] as usize;
                    if s.stamp[h] != now {
                        continue;
                    }
                    let l = s.value[h] + self.length[k] + dv;
                    if l < best.map_or(f64::INFINITY, |b| b.length) {
                        best = Some(Best {
                            length: l,
                            u: s.from[h],
                            v,
                            hub: h as u32,
                        });
                    }
                }
            }
            best
        })
    }

    /// The entry of hub `rank` in node u's label.
    fn entry(&self, u: u32, rank: u32) -> Option<usize> {
        let range = self.entries_of(u);
        let at = self.hub[range.clone()].binary_search(&rank).ok()?;
        Some(range.start + at)
    }

    /// Appends the nodes of a shortest way from u to the hub of rank
    /// `rank` (both included), following `toward` (strictly nearer the hub
    /// at every step, by [`check_labels`], so the walk ends).
    fn way_to_hub(&self, mut u: u32, rank: u32, out: &mut Vec<u32>) {
        let hub = self.order[rank as usize];
        out.push(u);
        while u != hub {
            match self.entry(u, rank) {
                Some(k) => u = self.toward[k],
                // Unreachable for checked labels: every node on a hub's
                // way carries the hub.
                None => return,
            }
            out.push(u);
        }
    }

    /// The nodes of the way of `best`: from u to its hub, then to v.
    pub(super) fn way(&self, best: &Best, out: &mut Vec<u32>) {
        self.way_to_hub(best.u, best.hub, out);
        let mut back = Vec::new();
        self.way_to_hub(best.v, best.hub, &mut back);
        back.pop();
        out.extend(back.into_iter().rev());
    }
}

/// Where and why labels break an invariant.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct LabelFault {
    /// The node.
    pub(super) node: usize,
    /// The entry's index in the node's label.
    pub(super) entry: usize,
    /// What is wrong.
    pub(super) reason: &'static str,
}

/// How many shortest-path trees [`hub_order`] samples.
pub(super) const ORDER_SAMPLES: usize = 32;

/// The hub order: nodes by falling coverage, the number of (sampled root,
/// node) pairs whose shortest way passes through the node, counted on the
/// full shortest-path trees of [`ORDER_SAMPLES`] roots spread evenly over
/// the node ids (a node's subtree size in each tree; ties by falling
/// degree, then id). A node that many shortest ways pass, such as a
/// junction of corridors, is a hub that covers many pairs, and taking it
/// early prunes the later searches; falling degree alone takes the nodes
/// of long straight corridors first, which see many nodes but cover few
/// ways. Any order gives exact labels (the cover argument above); the
/// order decides their size.
fn hub_order(adjacency: &Adjacency) -> Vec<u32> {
    use rayon::prelude::*;
    let n = adjacency.start.len() - 1;
    let samples = ORDER_SAMPLES.min(n);
    let roots: Vec<u32> = (0..samples).map(|i| (i * n / samples) as u32).collect();
    let coverage = roots
        .par_iter()
        .map(|&root| subtree_sizes(adjacency, root))
        .reduce(
            || vec![0u64; n],
            |mut a, b| {
                a.iter_mut().zip(&b).for_each(|(x, y)| *x += y);
                a
            },
        );
    let degree = |v: u32| adjacency.start[v as usize + 1] - adjacency.start[v as usize];
    let mut order: Vec<u32> = (0..n as u32).collect();
    order.sort_by_key(|&v| {
        (
            std::cmp::Reverse(coverage[v as usize]),
            std::cmp::Reverse(degree(v)),
            v,
        )
    });
    order
}

/// Each node's subtree size in the shortest-path tree of `root` (0 for
/// nodes it does not reach).
fn subtree_sizes(adjacency: &Adjacency, root: u32) -> Vec<u64> {
    let n = adjacency.start.len() - 1;
    let mut dist = vec![f64::INFINITY; n];
    let mut parent = vec![NO_NODE; n];
    let mut settled: Vec<u32> = Vec::new();
    adjacency.dijkstra(
        root as usize,
        &mut dist,
        |v| settled.push(v as u32),
        |w, v| parent[w] = v as u32,
    );
    let mut size = vec![0u64; n];
    for &v in settled.iter().rev() {
        size[v as usize] += 1;
        if v != root {
            let p = parent[v as usize] as usize;
            size[p] += size[v as usize];
        }
    }
    size
}

/// The labels' invariants, which a loaded index must pass: the order a
/// permutation of the nodes; entry ranges increasing and within the
/// arrays; hubs by strictly increasing rank; each node its own hub at
/// length 0 (toward itself); every other entry's length finite and
/// positive, and its next node carrying the same hub strictly nearer (so
/// that walking toward a hub ends, at the hub).
pub(super) fn check_labels(l: &HubLabels) -> Result<(), LabelFault> {
    let n = l.order.len();
    let whole = |reason| {
        Err(LabelFault {
            node: 0,
            entry: 0,
            reason,
        })
    };
    let mut seen = vec![false; n];
    for &v in &l.order {
        if v as usize >= n || std::mem::replace(&mut seen[v as usize], true) {
            return whole("the hub order is not a permutation of the nodes");
        }
    }
    let total = l.hub.len() as u64;
    if l.start.len() != n + 1
        || l.start[0] != 0
        || l.start[n] != total
        || l.length.len() != l.hub.len()
        || l.toward.len() != l.hub.len()
        || l.start.windows(2).any(|w| w[0] > w[1])
    {
        return whole("the label ranges do not cover the entries in order");
    }
    let mut rank = vec![0u32; n];
    for (r, &v) in l.order.iter().enumerate() {
        rank[v as usize] = r as u32;
    }
    for u in 0..n as u32 {
        let range = l.entries_of(u);
        let mut own = false;
        for (i, k) in range.clone().enumerate() {
            let fault = |reason| {
                Err(LabelFault {
                    node: u as usize,
                    entry: i,
                    reason,
                })
            };
            let (h, len, t) = (l.hub[k], l.length[k], l.toward[k]);
            if h as usize >= n || (i > 0 && l.hub[k - 1] >= h) {
                return fault("hubs not by strictly increasing rank");
            }
            if t as usize >= n {
                return fault("a next node that is not a node");
            }
            if h == rank[u as usize] {
                if len != 0.0 || t != u {
                    return fault("a node's entry for itself is not empty");
                }
                own = true;
                continue;
            }
            if !(len.is_finite() && len > 0.0) {
                return fault("a length not finite and positive");
            }
            match l.entry(t, h) {
                Some(j) if l.length[j] < len => {}
                _ => return fault("a next node that does not carry the hub nearer"),
            }
        }
        if !own {
            return Err(LabelFault {
                node: u as usize,
                entry: range.len(),
                reason: "a node without its own entry",
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A path of `n` nodes with unit edges, both directions.
    fn path_graph(n: u32) -> Adjacency {
        let mut start = vec![0u32];
        let (mut to, mut len) = (Vec::new(), Vec::new());
        for v in 0..n {
            for w in [v.wrapping_sub(1), v + 1] {
                if w < n {
                    to.push(w);
                    len.push(1.0);
                }
            }
            start.push(to.len() as u32);
        }
        Adjacency { start, to, len }
    }

    #[test]
    fn the_hub_order_takes_the_node_most_shortest_ways_pass_first() {
        // On a path every inner node has degree 2; the middle one lies on
        // the most shortest ways, and the ends on the fewest.
        let g = path_graph(9);
        let order = hub_order(&g);
        assert_eq!(order[0], 4);
        assert_eq!(&order[7..], &[0, 8]);
        // Labels in that order: the middle is everyone's hub, and each
        // half is labelled as a path of its own (at most log-many hubs).
        let labels = HubLabels::build(&g, u64::MAX, &|_, _| {}).unwrap();
        assert!(labels.hub.len() <= 9 * 4, "{} entries", labels.hub.len());
        for u in 0..9 {
            let own: Vec<u32> = labels.hub[labels.entries_of(u)].to_vec();
            assert_eq!(own[0], 0, "node {u} keeps the first hub");
        }
    }
}
