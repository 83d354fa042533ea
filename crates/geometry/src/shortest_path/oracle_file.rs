//! The distance oracle's index file: its tables saved once and loaded for
//! the same domain, so that the expensive part of the build is paid once.
//!
//! Layout (little endian, version 2):
//!
//! | bytes | what |
//! |---|---|
//! | 8 | magic `TRKORACL` |
//! | 4 | version (2) |
//! | 4 | layout: 0 all-pairs tables, 1 hub labels |
//! | 8 | the domain's fingerprint ([`domain_fingerprint`]) |
//! | 8 | n, the visibility graph's nodes |
//! | 4 n | each node's vertex id |
//! | then, tables: | |
//! | 8 n² | the lengths, row by row (`f64`) |
//! | 4 n² | the first hops, row by row (`u32`, `u32::MAX` for none) |
//! | or, labels: | |
//! | 8 | E, the label entries |
//! | 4 n | the nodes in hub order |
//! | 8 (n + 1) | where each node's entries start (`u64`) |
//! | 4 E, 8 E, 4 E | the entries' hub ranks, lengths and next nodes |
//! | 8 | checksum of every byte before it ([`index_checksum`]) |
//!
//! The loader is a parser of untrusted input: it checks the header, the
//! domain, the size against the memory budget before it allocates, the
//! checksum, and the invariants a build checks (`check_tables`: a length
//! non-negative or infinite, zero on the diagonal, a hop where and only
//! where there is a way, each hop strictly nearer the goal, so that
//! following hops ends; `check_labels`: likewise for the labels), and
//! rebuilds the visibility graph from the domain to check the nodes; a
//! file that passes them all is taken as written.

use super::hub_labels::{check_labels, labels_bytes, HubLabels};
use super::oracle::{check_tables, tables_bytes, DistanceOracle, Store};
use crate::visibility::VisibilityGraph;
use crate::{Domain, PinchPoints};
use std::io::{self, Read, Write};
use std::sync::Arc;

const MAGIC: &[u8; 8] = b"TRKORACL";

/// The index file's version; a file of another version is refused.
pub const INDEX_VERSION: u32 = 2;

/// The layout word of an index of all-pairs tables.
const LAYOUT_TABLES: u32 = 0;
/// The layout word of an index of hub labels.
const LAYOUT_LABELS: u32 = 1;

/// Bytes before the nodes' vertex ids.
const HEADER_BYTES: usize = 32;

/// Why an index file was not loaded.
#[derive(Debug, thiserror::Error)]
pub enum IndexError {
    /// Reading failed.
    #[error("cannot read the index: {0}")]
    Io(#[from] io::Error),
    /// The file does not start as an index does.
    #[error("not a trackability index file (no TRKORACL magic)")]
    NotAnIndex,
    /// The file is of another version.
    #[error("index version {found}, this build reads version {expected}: rebuild it with `trackability index`")]
    Version {
        /// The file's version.
        found: u32,
        /// The version read.
        expected: u32,
    },
    /// The layout word is neither tables nor labels.
    #[error("the index's layout is {found}, neither tables (0) nor hub labels (1)")]
    Layout {
        /// The file's layout word.
        found: u32,
    },
    /// The file was built for another domain.
    #[error("the index was built for another domain (fingerprint {file:016x}, this domain {domain:016x}): rebuild it with `trackability index`")]
    DomainMismatch {
        /// The file's fingerprint.
        file: u64,
        /// The domain's.
        domain: u64,
    },
    /// The tables or labels would exceed the memory budget.
    #[error("the index holds {nodes} nodes, {needed} bytes of tables or labels, more than the memory budget of {budget} bytes")]
    OverBudget {
        /// The file's nodes.
        nodes: u64,
        /// The bytes its tables take.
        needed: u64,
        /// The budget given.
        budget: u64,
    },
    /// The file ends early.
    #[error("the index ends after {read} bytes, {expected} expected")]
    Truncated {
        /// Bytes read.
        read: u64,
        /// Bytes the header announces.
        expected: u64,
    },
    /// Bytes follow the checksum.
    #[error("the index has bytes after its checksum (at byte {at})")]
    TrailingBytes {
        /// Where they start.
        at: u64,
    },
    /// The checksum does not match the content.
    #[error("the index is corrupt: checksum {file:016x}, content {computed:016x}")]
    Checksum {
        /// The file's checksum.
        file: u64,
        /// The content's.
        computed: u64,
    },
    /// The domain's visibility graph has other nodes than the file.
    #[error("the index's nodes differ from the domain's visibility graph ({what}): rebuild it with `trackability index`")]
    GraphMismatch {
        /// What differs.
        what: String,
    },
    /// An entry out of its range (tables: its row and column; labels: its
    /// node and its place in the node's label).
    #[error("the index's entry ({row}, {column}) is invalid: {reason}")]
    BadEntry {
        /// The row (from-node).
        row: usize,
        /// The column (to-node).
        column: usize,
        /// What is wrong.
        reason: &'static str,
    },
}

const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
const FNV_PRIME: u64 = 0x0100_0000_01b3;

/// FNV-1a over bytes, 64 bits (the domain's fingerprint).
#[derive(Clone, Copy)]
struct Fnv(u64);

impl Fnv {
    const fn new() -> Self {
        Self(FNV_OFFSET)
    }

    fn update(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0 ^ u64::from(b)).wrapping_mul(FNV_PRIME);
        }
    }
}

/// The index's checksum: FNV-1a's step over 64-bit little-endian words,
/// the bytes in groups of eight and the last group padded with zeros (a
/// multiplication per eight bytes, not per byte: the checksum of a 600 MiB
/// index was most of its load). Each step is a bijection of the running
/// value, so a change of any one word changes the sum.
#[derive(Clone, Copy)]
struct WordSum {
    h: u64,
    pending: [u8; 8],
    len: usize,
}

impl WordSum {
    const fn new() -> Self {
        Self {
            h: FNV_OFFSET,
            pending: [0; 8],
            len: 0,
        }
    }

    fn mix(h: u64, word: [u8; 8]) -> u64 {
        (h ^ u64::from_le_bytes(word)).wrapping_mul(FNV_PRIME)
    }

    fn update(&mut self, mut bytes: &[u8]) {
        if self.len > 0 {
            let k = (8 - self.len).min(bytes.len());
            self.pending[self.len..self.len + k].copy_from_slice(&bytes[..k]);
            self.len += k;
            bytes = &bytes[k..];
            if self.len < 8 {
                return;
            }
            self.h = Self::mix(self.h, self.pending);
            self.len = 0;
        }
        let mut words = bytes.chunks_exact(8);
        for w in &mut words {
            let mut word = [0u8; 8];
            word.copy_from_slice(w);
            self.h = Self::mix(self.h, word);
        }
        let rest = words.remainder();
        self.pending[..rest.len()].copy_from_slice(rest);
        self.len = rest.len();
    }

    fn value(&self) -> u64 {
        if self.len == 0 {
            return self.h;
        }
        let mut word = [0u8; 8];
        word[..self.len].copy_from_slice(&self.pending[..self.len]);
        Self::mix(self.h, word)
    }
}

/// The checksum an index file ends with, of the bytes before it.
pub fn index_checksum(bytes: &[u8]) -> u64 {
    let mut s = WordSum::new();
    s.update(bytes);
    s.value()
}

/// A stable 64-bit fingerprint of a domain: FNV-1a over its pinch-point
/// rule and its rings' coordinates (their bits), in order.
pub fn domain_fingerprint(domain: &Domain) -> u64 {
    let mut h = Fnv::new();
    let rule = match domain.triangulation().pinch_points {
        PinchPoints::Passable => 0u8,
        PinchPoints::Closed => 1,
    };
    h.update(&[rule]);
    let mut ring = |r: &[crate::Point]| {
        h.update(&(r.len() as u64).to_le_bytes());
        for p in r {
            h.update(&p.x.to_bits().to_le_bytes());
            h.update(&p.y.to_bits().to_le_bytes());
        }
    };
    for poly in domain.polygons() {
        ring(&poly.outer);
        for hole in &poly.holes {
            ring(hole);
        }
    }
    h.0
}

/// A writer that checksums what passes through it.
struct Summing<W> {
    inner: W,
    sum: WordSum,
}

impl<W: Write> Summing<W> {
    fn put(&mut self, bytes: &[u8]) -> io::Result<()> {
        self.sum.update(bytes);
        self.inner.write_all(bytes)
    }
}

/// A reader that checksums what passes through it and counts it.
struct Checked<R> {
    inner: R,
    sum: WordSum,
    read: u64,
    expected: u64,
}

impl<R: Read> Checked<R> {
    fn take(&mut self, buf: &mut [u8]) -> Result<(), IndexError> {
        match self.inner.read_exact(buf) {
            Ok(()) => {
                self.sum.update(buf);
                self.read += buf.len() as u64;
                Ok(())
            }
            Err(e) if e.kind() == io::ErrorKind::UnexpectedEof => Err(IndexError::Truncated {
                read: self.read,
                expected: self.expected,
            }),
            Err(e) => Err(e.into()),
        }
    }
}

/// Rows read or written per chunk.
const CHUNK_ENTRIES: usize = 1 << 16;

impl DistanceOracle {
    /// Writes the index file (see the module's documentation). Buffer `w`
    /// (a `BufWriter`); the command line writes to a temporary name and
    /// renames it into place.
    ///
    /// # Errors
    /// The writer's.
    pub fn write_index(&self, w: impl Write) -> io::Result<()> {
        let mut out = Summing {
            inner: w,
            sum: WordSum::new(),
        };
        out.put(MAGIC)?;
        out.put(&INDEX_VERSION.to_le_bytes())?;
        let layout = match self.store {
            Store::Tables { .. } => LAYOUT_TABLES,
            Store::Labels(_) => LAYOUT_LABELS,
        };
        out.put(&layout.to_le_bytes())?;
        out.put(&domain_fingerprint(&self.domain).to_le_bytes())?;
        out.put(&(self.n as u64).to_le_bytes())?;
        for node in self.graph.graph.node_weights() {
            out.put(&node.to_le_bytes())?;
        }
        match &self.store {
            Store::Tables { length, next } => {
                put_all(&mut out, length, |l| l.to_le_bytes())?;
                put_all(&mut out, next, |h| h.to_le_bytes())?;
            }
            Store::Labels(l) => {
                out.put(&(l.hub.len() as u64).to_le_bytes())?;
                put_all(&mut out, &l.order, |v| v.to_le_bytes())?;
                put_all(&mut out, &l.start, |v| v.to_le_bytes())?;
                put_all(&mut out, &l.hub, |v| v.to_le_bytes())?;
                put_all(&mut out, &l.length, |v| v.to_le_bytes())?;
                put_all(&mut out, &l.toward, |v| v.to_le_bytes())?;
            }
        }
        let sum = out.sum.value();
        out.inner.write_all(&sum.to_le_bytes())?;
        out.inner.flush()
    }

    /// Loads an index file written by [`DistanceOracle::write_index`] for
    /// `domain`, its tables within `memory_budget` bytes.
    ///
    /// # Errors
    /// [`IndexError`]: another format, version or domain, a file over the
    /// budget, truncated, corrupt or with entries out of range.
    pub fn read_index(
        domain: Arc<Domain>,
        r: impl Read,
        memory_budget: u64,
    ) -> Result<Self, IndexError> {
        let mut input = Checked {
            inner: r,
            sum: WordSum::new(),
            read: 0,
            expected: HEADER_BYTES as u64,
        };
        let mut header = [0u8; HEADER_BYTES];
        input.take(&mut header[..8]).map_err(|e| match e {
            IndexError::Truncated { .. } => IndexError::NotAnIndex,
            e => e,
        })?;
        if &header[..8] != MAGIC {
            return Err(IndexError::NotAnIndex);
        }
        input.take(&mut header[8..])?;
        let word =
            |i: usize| u32::from_le_bytes([header[i], header[i + 1], header[i + 2], header[i + 3]]);
        let long = |i: usize| {
            let mut b = [0u8; 8];
            b.copy_from_slice(&header[i..i + 8]);
            u64::from_le_bytes(b)
        };
        if word(8) != INDEX_VERSION {
            return Err(IndexError::Version {
                found: word(8),
                expected: INDEX_VERSION,
            });
        }
        let (file, own) = (long(16), domain_fingerprint(&domain));
        if file != own {
            return Err(IndexError::DomainMismatch { file, domain: own });
        }
        let nodes = long(24);
        let layout = word(12);
        if layout != LAYOUT_TABLES && layout != LAYOUT_LABELS {
            return Err(IndexError::Layout { found: layout });
        }
        let over = |needed: u64| {
            (needed > memory_budget).then_some(IndexError::OverBudget {
                nodes,
                needed,
                budget: memory_budget,
            })
        };
        let tables = tables_bytes(nodes);
        if layout == LAYOUT_TABLES {
            if let Some(e) = over(tables) {
                return Err(e);
            }
        } else if let Some(e) = over(labels_bytes(nodes, 0)) {
            return Err(e);
        }
        // Within the budget, so n (and for tables n²) fits in memory.
        let n = nodes as usize;
        input.expected = HEADER_BYTES as u64 + 4 * nodes + 8;
        let graph = VisibilityGraph::build(&domain);
        if graph.num_nodes() != n {
            return Err(IndexError::GraphMismatch {
                what: format!("{n} nodes in the file, {} in the graph", graph.num_nodes()),
            });
        }
        let mut b4 = [0u8; 4];
        for (i, &v) in graph.graph.node_weights().enumerate() {
            input.take(&mut b4)?;
            let file_v = u32::from_le_bytes(b4);
            if file_v != v {
                return Err(IndexError::GraphMismatch {
                    what: format!("node {i} is vertex {file_v} in the file, {v} in the graph"),
                });
            }
        }
        let store = if layout == LAYOUT_TABLES {
            input.expected += tables;
            let length = take_all(&mut input, n * n, f64::from_le_bytes)?;
            let next = take_all(&mut input, n * n, u32::from_le_bytes)?;
            Store::Tables { length, next }
        } else {
            input.expected += 8;
            let mut b8 = [0u8; 8];
            input.take(&mut b8)?;
            let entries = u64::from_le_bytes(b8);
            let needed = labels_bytes(nodes, entries);
            if let Some(e) = over(needed) {
                return Err(e);
            }
            input.expected += needed;
            let e = entries as usize;
            Store::Labels(HubLabels {
                order: take_all(&mut input, n, u32::from_le_bytes)?,
                start: take_all(&mut input, n + 1, u64::from_le_bytes)?,
                hub: take_all(&mut input, e, u32::from_le_bytes)?,
                length: take_all(&mut input, e, f64::from_le_bytes)?,
                toward: take_all(&mut input, e, u32::from_le_bytes)?,
            })
        };
        let computed = input.sum.value();
        let mut b8 = [0u8; 8];
        input.take(&mut b8)?;
        let file_sum = u64::from_le_bytes(b8);
        if file_sum != computed {
            return Err(IndexError::Checksum {
                file: file_sum,
                computed,
            });
        }
        if input.inner.read(&mut b4)? > 0 {
            return Err(IndexError::TrailingBytes { at: input.read });
        }
        match &store {
            Store::Tables { length, next } => {
                check_tables(n, length, next).map_err(|f| IndexError::BadEntry {
                    row: f.row,
                    column: f.column,
                    reason: f.reason,
                })?
            }
            Store::Labels(l) => check_labels(l).map_err(|f| IndexError::BadEntry {
                row: f.node,
                column: f.entry,
                reason: f.reason,
            })?,
        }
        Ok(Self::from_store(domain, graph, store))
    }
}

/// Writes `items` little endian, in chunks of [`CHUNK_ENTRIES`].
fn put_all<W: Write, T: Copy, const B: usize>(
    out: &mut Summing<W>,
    items: &[T],
    bytes: impl Fn(T) -> [u8; B],
) -> io::Result<()> {
    let mut buf = Vec::with_capacity(B * CHUNK_ENTRIES.min(items.len()));
    for chunk in items.chunks(CHUNK_ENTRIES) {
        buf.clear();
        for &x in chunk {
            buf.extend_from_slice(&bytes(x));
        }
        out.put(&buf)?;
    }
    Ok(())
}

/// Reads `count` little-endian items of `B` bytes, in chunks of
/// [`CHUNK_ENTRIES`] (the count is within the memory budget, checked
/// before).
fn take_all<R: Read, T, const B: usize>(
    input: &mut Checked<R>,
    count: usize,
    from: impl Fn([u8; B]) -> T,
) -> Result<Vec<T>, IndexError> {
    let mut buf = vec![0u8; B * CHUNK_ENTRIES.min(count.max(1))];
    let mut out = Vec::with_capacity(count);
    while out.len() < count {
        let k = (count - out.len()).min(CHUNK_ENTRIES);
        input.take(&mut buf[..B * k])?;
        for b in buf[..B * k].chunks_exact(B) {
            let mut e = [0u8; B];
            e.copy_from_slice(b);
            out.push(from(e));
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::super::oracle::NO_NODE;
    use super::*;
    use crate::test_shapes::rect;
    use crate::OracleLayout;
    use crate::{Point, ShortestPathEngine, DEFAULT_MEMORY_BUDGET};

    fn domain(wall_x: f64) -> Arc<Domain> {
        Arc::new(
            Domain::new(
                rect(0.0, 0.0, 10.0, 10.0),
                vec![
                    rect(wall_x, 2.0, wall_x + 2.0, 8.0),
                    rect(6.0, 1.0, 8.0, 9.0),
                ],
            )
            .unwrap(),
        )
    }

    fn index_of(d: &Arc<Domain>) -> (DistanceOracle, Vec<u8>) {
        bytes_of(DistanceOracle::build(d.clone(), DEFAULT_MEMORY_BUDGET).unwrap())
    }

    fn labels_index_of(d: &Arc<Domain>) -> (DistanceOracle, Vec<u8>) {
        bytes_of(
            DistanceOracle::build_labels(d.clone(), DEFAULT_MEMORY_BUDGET, &|_, _| {}).unwrap(),
        )
    }

    fn bytes_of(o: DistanceOracle) -> (DistanceOracle, Vec<u8>) {
        let mut bytes = Vec::new();
        o.write_index(&mut bytes).unwrap();
        (o, bytes)
    }

    fn tables(o: &DistanceOracle) -> (&[f64], &[u32]) {
        match &o.store {
            Store::Tables { length, next } => (length, next),
            Store::Labels(_) => panic!("not tables"),
        }
    }

    /// `bytes` with its checksum made right again (for edits that must be
    /// caught by the checks after it).
    fn resummed(mut bytes: Vec<u8>) -> Vec<u8> {
        let end = bytes.len() - 8;
        let sum = index_checksum(&bytes[..end]);
        bytes[end..].copy_from_slice(&sum.to_le_bytes());
        bytes
    }

    fn load(d: &Arc<Domain>, bytes: &[u8]) -> Result<DistanceOracle, IndexError> {
        DistanceOracle::read_index(d.clone(), bytes, DEFAULT_MEMORY_BUDGET)
    }

    #[test]
    fn an_index_loads_back_to_the_same_answers() {
        let d = domain(2.0);
        let (o, bytes) = index_of(&d);
        let n = o.graph().num_nodes();
        assert_eq!(bytes.len(), HEADER_BYTES + 4 * n + 12 * n * n + 8);
        let back = load(&d, &bytes).unwrap();
        assert_eq!(tables(&back), tables(&o));
        let (a, b) = (Point::new(0.5, 0.5), Point::new(9.5, 9.5));
        assert_eq!(
            back.shortest_path(a, b).unwrap(),
            o.shortest_path(a, b).unwrap()
        );
    }

    #[test]
    fn a_labels_index_loads_back_to_the_same_labels_and_answers() {
        let d = domain(2.0);
        let (o, bytes) = labels_index_of(&d);
        let Store::Labels(l) = &o.store else {
            panic!("not labels")
        };
        let (n, e) = (l.order.len(), l.hub.len());
        assert_eq!(
            bytes.len(),
            HEADER_BYTES + 4 * n + 8 + 12 * n + 8 + 16 * e + 8
        );
        let back = load(&d, &bytes).unwrap();
        assert_eq!(back.layout(), OracleLayout::HubLabels);
        let Store::Labels(bl) = &back.store else {
            panic!("not labels")
        };
        assert_eq!(bl, l);
        let (a, b) = (Point::new(0.5, 0.5), Point::new(9.5, 9.5));
        assert_eq!(
            back.shortest_path(a, b).unwrap(),
            o.shortest_path(a, b).unwrap()
        );
        // Over the budget: refused from the entry count, before the entries.
        let e = DistanceOracle::read_index(d.clone(), &bytes[..], o.table_bytes() - 1).unwrap_err();
        assert!(matches!(e, IndexError::OverBudget { .. }), "{e}");
        let mut layout = bytes.clone();
        layout[12] = 7;
        assert!(matches!(
            load(&d, &layout),
            Err(IndexError::Layout { found: 7 })
        ));
    }

    #[test]
    fn labels_out_of_range_are_refused_even_with_a_right_checksum() {
        let d = domain(2.0);
        let (o, bytes) = labels_index_of(&d);
        let Store::Labels(l) = &o.store else {
            panic!("not labels")
        };
        let (n, e) = (l.order.len(), l.hub.len());
        let order = HEADER_BYTES + 4 * n + 8;
        let start = order + 4 * n;
        let hubs = start + 8 * (n + 1);
        let lengths = hubs + 4 * e;
        let toward = lengths + 8 * e;
        // The first entry that is not a node's own, and its node.
        let node_of = |k: usize| (l.start.partition_point(|&s| s <= k as u64) - 1) as u32;
        let k = (0..e).find(|&k| l.toward[k] != node_of(k)).unwrap();
        for (at, value, reason) in [
            (order, (n as u32).to_le_bytes().to_vec(), "permutation"),
            (start + 8, u64::MAX.to_le_bytes().to_vec(), "ranges"),
            (hubs + 4 * k, (n as u32).to_le_bytes().to_vec(), "rank"),
            (
                lengths + 8 * k,
                (-1.0f64).to_le_bytes().to_vec(),
                "positive",
            ),
            (toward + 4 * k, node_of(k).to_le_bytes().to_vec(), "nearer"),
            (
                toward + 4 * k,
                (n as u32).to_le_bytes().to_vec(),
                "not a node",
            ),
        ] {
            let mut bad = bytes.clone();
            bad[at..at + value.len()].copy_from_slice(&value);
            let err = load(&d, &resummed(bad)).unwrap_err();
            assert!(
                matches!(err, IndexError::BadEntry { .. }) && err.to_string().contains(reason),
                "{reason}: {err}"
            );
        }
    }

    #[test]
    fn an_index_of_another_domain_version_or_format_is_refused() {
        let d = domain(2.0);
        let (_, bytes) = index_of(&d);
        let other = domain(2.5);
        assert!(matches!(
            load(&other, &bytes),
            Err(IndexError::DomainMismatch { .. })
        ));
        let mut v1 = bytes.clone();
        v1[8] = 1;
        let e = load(&d, &v1).unwrap_err();
        assert!(
            matches!(
                e,
                IndexError::Version {
                    found: 1,
                    expected: 2
                }
            ),
            "{e}"
        );
        assert!(e.to_string().contains("rebuild it"));
        assert!(matches!(
            load(&d, b"PK\x03\x04 a zip"),
            Err(IndexError::NotAnIndex)
        ));
        assert!(matches!(load(&d, b""), Err(IndexError::NotAnIndex)));
    }

    #[test]
    fn an_index_over_the_budget_is_refused_before_its_tables_are_read() {
        let d = domain(2.0);
        let (o, bytes) = index_of(&d);
        let e = DistanceOracle::read_index(d.clone(), &bytes[..HEADER_BYTES], o.table_bytes() - 1)
            .unwrap_err();
        assert!(matches!(e, IndexError::OverBudget { .. }), "{e}");
        // A header announcing 2^32 nodes: refused by the budget, not allocated.
        let mut huge = bytes.clone();
        huge[24..32].copy_from_slice(&(1u64 << 32).to_le_bytes());
        assert!(matches!(
            load(&d, &huge),
            Err(IndexError::OverBudget { .. })
        ));
    }

    #[test]
    fn a_cut_padded_or_corrupt_index_is_refused() {
        let d = domain(2.0);
        let (_, bytes) = index_of(&d);
        let cut = load(&d, &bytes[..bytes.len() - 3]).unwrap_err();
        assert!(matches!(cut, IndexError::Truncated { .. }), "{cut}");
        let mut padded = bytes.clone();
        padded.push(0);
        assert!(matches!(
            load(&d, &padded),
            Err(IndexError::TrailingBytes { .. })
        ));
        let mut flipped = bytes.clone();
        let mid = bytes.len() / 2;
        flipped[mid] ^= 1;
        assert!(matches!(
            load(&d, &flipped),
            Err(IndexError::Checksum { .. })
        ));
    }

    #[test]
    fn entries_out_of_range_are_refused_even_with_a_right_checksum() {
        let d = domain(2.0);
        let (o, bytes) = index_of(&d);
        let n = o.graph().num_nodes();
        let lengths = HEADER_BYTES + 4 * n;
        let hops = lengths + 8 * n * n;
        // A negative length, a hop to no node, a hop back (a cycle).
        let first_pair = tables(&o).1[1..]
            .iter()
            .position(|&h| h != NO_NODE)
            .unwrap()
            + 1;
        for (at, value, reason) in [
            (
                lengths + 8 * first_pair,
                (-1.0f64).to_le_bytes().to_vec(),
                "negative",
            ),
            (
                hops + 4 * first_pair,
                (n as u32).to_le_bytes().to_vec(),
                "not a node",
            ),
            (
                hops + 4 * first_pair,
                0u32.to_le_bytes().to_vec(),
                "no nearer",
            ),
        ] {
            let mut bad = bytes.clone();
            bad[at..at + value.len()].copy_from_slice(&value);
            let e = load(&d, &resummed(bad)).unwrap_err();
            assert!(
                matches!(e, IndexError::BadEntry { .. }) && e.to_string().contains(reason),
                "{e}"
            );
        }
        // Another node's vertex: the graph check.
        let mut bad = bytes.clone();
        bad[HEADER_BYTES..HEADER_BYTES + 4].copy_from_slice(&9999u32.to_le_bytes());
        assert!(matches!(
            load(&d, &resummed(bad)),
            Err(IndexError::GraphMismatch { .. })
        ));
    }

    proptest::proptest! {
        /// The checksum does not depend on how the bytes are cut into
        /// pieces (the writer and the reader feed it in chunks of their
        /// own), and a change of one byte changes it.
        #[test]
        fn the_checksum_is_the_same_however_the_bytes_arrive(
            bytes in proptest::collection::vec(proptest::prelude::any::<u8>(), 0..80),
            cuts in proptest::collection::vec(0usize..80, 0..6),
            flip in 0usize..80,
        ) {
            let mut s = WordSum::new();
            let mut at = 0;
            let mut cuts: Vec<usize> = cuts.into_iter().filter(|&c| c <= bytes.len()).collect();
            cuts.sort_unstable();
            for c in cuts.into_iter().chain([bytes.len()]) {
                s.update(&bytes[at..c]);
                at = c;
            }
            proptest::prop_assert_eq!(s.value(), index_checksum(&bytes));
            if flip < bytes.len() {
                let mut other = bytes.clone();
                other[flip] ^= 0x80;
                proptest::prop_assert_ne!(index_checksum(&other), index_checksum(&bytes));
            }
        }
    }

    #[test]
    fn the_fingerprint_sees_every_coordinate_and_the_pinch_rule() {
        let (a, b) = (domain(2.0), domain(2.0));
        assert_eq!(domain_fingerprint(&a), domain_fingerprint(&b));
        assert_ne!(
            domain_fingerprint(&a),
            domain_fingerprint(&domain(2.0 + 1e-12))
        );
        let closed = Arc::try_unwrap(b)
            .unwrap()
            .with_pinch_points(PinchPoints::Closed)
            .unwrap();
        assert_ne!(domain_fingerprint(&a), domain_fingerprint(&closed));
    }
}
