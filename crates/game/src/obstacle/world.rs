//! What strategies among obstacles see: the domain and a shortest-path
//! engine (any [`ShortestPathEngine`]: the mesh engine, or the distance
//! oracle where many games share a domain), and the one way players move:
//! along the shortest path toward a goal.

use super::walk_log::{self, WalkQuestion};
use std::sync::Arc;
use trackability_geometry::{
    DistanceOracle, Domain, MeshEngine, OracleError, Path, Point, QueryError, ShortestPathEngine,
    DEFAULT_MEMORY_BUDGET,
};

/// The state seen by strategies among obstacles.
pub struct World {
    /// The domain.
    pub domain: Arc<Domain>,
    /// The engine measuring geodesic distances and paths (shared: worlds
    /// over one domain may hold the same engine).
    engine: Arc<dyn ShortestPathEngine + Send + Sync>,
    /// This world's key in the threads' logs of walks (one per engine a
    /// world was made with: the engine cannot be swapped afterwards).
    id: u64,
    /// What the environment tells trackers beyond their observations, if
    /// anything (a gadget tree's junctions and branch ends).
    pub knowledge: Option<Knowledge>,
}

static NEXT_WORLD: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);

/// What an environment may tell a tracker beyond its observations: trackers
/// that know more than the paper's make the lower-bound rows stronger.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Knowledge {
    /// The tree's initial distance d0.
    pub d0: f64,
    /// The tree's ribbons, parents before children (index 0 is the first
    /// phase's).
    pub branches: Vec<KnownBranch>,
}

/// What a tracker is told of one ribbon of a tree or trap chain.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct KnownBranch {
    /// Its depth: the phase played in it.
    pub depth: usize,
    /// The junction where its phase starts.
    pub root: Point,
    /// Its ends q_a, q_b, q_c.
    pub ends: [Point; 3],
    /// The shortest paths from the junction to q_a and to q_b, as
    /// polylines.
    pub paths: [Vec<Point>; 2],
    /// The ribbons that start at q_a and at q_b.
    pub children: [Option<usize>; 2],
    /// The longer of the paths to q_a and q_b: the time a target needs for
    /// the phase.
    pub phase_length: f64,
    /// Points near the junction at which a tracker may end the phase
    /// (the gadget certificate's P3 sample set within `length - d` of the
    /// junction, which is d/lambda on a gadget tree), at most
    /// [`MAX_BRANCH_SAMPLES`], thinned evenly.
    pub samples: Vec<Point>,
}

/// The most sample points a [`KnownBranch`] keeps (so that a tracker
/// reading them costs a bounded number of queries per phase).
pub const MAX_BRANCH_SAMPLES: usize = 96;

impl Knowledge {
    /// What a gadget tree or U-trap chain tells: its ribbons (junctions,
    /// ends, paths, children, phase lengths and P3's sample points).
    pub fn of_tree(tree: &trackability_gadgets::BranchTree) -> Self {
        let branches = tree
            .branches
            .iter()
            .enumerate()
            .map(|(i, b)| {
                let samples = tree.near_root_samples(i, b.length - b.d);
                let stride = samples.len().div_ceil(MAX_BRANCH_SAMPLES).max(1);
                KnownBranch {
                    depth: b.depth,
                    root: b.root,
                    ends: b.ends,
                    paths: [b.paths[0].points.clone(), b.paths[1].points.clone()],
                    children: b.children,
                    phase_length: b.phase_length(),
                    samples: samples.into_iter().step_by(stride).collect(),
                }
            })
            .collect();
        Self {
            d0: tree.d0,
            branches,
        }
    }

    /// How long the first phase lasts: the longest phase length at depth 0
    /// (on a gadget tree (1 + 1/lambda) d0, on a trap chain 2 d0); told no
    /// ribbons, the gadget tree's (1 + 1/lambda) d0.
    pub fn first_phase_length(&self, lambda: f64) -> f64 {
        self.branches
            .iter()
            .filter(|b| b.depth == 0)
            .map(|b| b.phase_length)
            .reduce(f64::max)
            .unwrap_or((1.0 + 1.0 / lambda) * self.d0)
    }

    /// The steps after which each phase ends, for steps of `dt`: phase k
    /// lasts the longest phase length at depth k, rounded up to whole steps
    /// (as the branch targets walk it and `BranchTree::horizon` counts it).
    pub fn phase_end_steps(&self, dt: f64) -> Vec<u64> {
        let depth = self.branches.iter().map(|b| b.depth + 1).max().unwrap_or(0);
        let mut steps = vec![0u64; depth];
        for b in &self.branches {
            steps[b.depth] =
                steps[b.depth].max(trackability_gadgets::phase_steps(b.phase_length, dt));
        }
        let mut total = 0;
        steps
            .into_iter()
            .map(|s| {
                total += s;
                total
            })
            .collect()
    }

    /// The ribbon of depth `depth` whose junction is nearest to `point`
    /// along shortest paths (the first of equals); `None` if there is none
    /// or none can be reached.
    ///
    /// # Errors
    /// `point` not in free space.
    pub fn nearest_branch(
        &self,
        world: &World,
        depth: usize,
        point: Point,
    ) -> Result<Option<usize>, QueryError> {
        let mut best: Option<(usize, f64)> = None;
        for (i, b) in self.branches.iter().enumerate() {
            if b.depth != depth {
                continue;
            }
            if let Some(d) = world.distance(point, b.root)? {
                if best.is_none_or(|(_, bd)| d < bd) {
                    best = Some((i, d));
                }
            }
        }
        Ok(best.map(|(i, _)| i))
    }
}

/// Why a move among obstacles cannot be made.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum MoveError {
    /// A point not in free space (or beyond the coordinate range).
    #[error(transparent)]
    Query(#[from] QueryError),
    /// The goal lies in another component of free space.
    #[error("({x:?}, {y:?}) cannot be reached from where the player stands")]
    Unreachable {
        /// The goal.
        x: f64,
        /// The goal.
        y: f64,
    },
}

impl World {
    /// A world over a domain, measured by the mesh engine.
    pub fn new(domain: Arc<Domain>) -> Self {
        let engine = MeshEngine::new(domain.clone());
        Self::with_engine(domain, Box::new(engine))
    }

    /// A world measured by the distance oracle: its tables cost a build
    /// (about a second for a 2,000-vertex gadget tree), then each question
    /// a few microseconds where the mesh engine searches for a millisecond;
    /// for the many games of one domain.
    ///
    /// # Errors
    /// Tables over [`DEFAULT_MEMORY_BUDGET`].
    pub fn with_oracle(domain: Arc<Domain>) -> Result<Self, OracleError> {
        let oracle = DistanceOracle::build(domain.clone(), DEFAULT_MEMORY_BUDGET)?;
        Ok(Self::with_shared_engine(domain, Arc::new(oracle)))
    }

    /// A world measured by any engine over the same domain.
    pub fn with_engine(
        domain: Arc<Domain>,
        engine: Box<dyn ShortestPathEngine + Send + Sync>,
    ) -> Self {
        Self::with_shared_engine(domain, Arc::from(engine))
    }

    /// A world measured by an engine shared with other worlds.
    pub fn with_shared_engine(
        domain: Arc<Domain>,
        engine: Arc<dyn ShortestPathEngine + Send + Sync>,
    ) -> Self {
        Self {
            domain,
            engine,
            id: NEXT_WORLD.fetch_add(1, std::sync::atomic::Ordering::Relaxed),
            knowledge: None,
        }
    }

    /// The engine measuring geodesic distances and paths.
    pub fn engine(&self) -> &Arc<dyn ShortestPathEngine + Send + Sync> {
        &self.engine
    }

    /// The same world, telling trackers `knowledge`.
    pub fn with_knowledge(mut self, knowledge: Knowledge) -> Self {
        self.knowledge = Some(knowledge);
        self
    }

    /// The geodesic distance; `None` if the points are in different
    /// components.
    ///
    /// # Errors
    /// A point not in free space.
    pub fn distance(&self, a: Point, b: Point) -> Result<Option<f64>, QueryError> {
        self.engine.distance(a, b)
    }

    /// The shortest path; `None` if the points are in different components.
    ///
    /// # Errors
    /// A point not in free space.
    pub fn path(&self, a: Point, b: Point) -> Result<Option<Path>, QueryError> {
        self.engine.shortest_path(a, b)
    }

    /// Where walking `len` along the shortest path from `p` toward `goal`
    /// ends, bend by bend (the goal itself if it is nearer). The next walk
    /// of this thread's latest forward simulation in this world, if it is
    /// this one to the bit, is answered from its log (the same answer, see
    /// `walk_log`): a branch target's forward simulation asks the walks
    /// the game then asks again, in the same order.
    ///
    /// # Errors
    /// A point not in free space, or a goal in another component.
    pub fn walk(&self, p: Point, goal: Point, len: f64) -> Result<Point, MoveError> {
        let question = WalkQuestion::new(self.id, p, goal, len);
        if let Some(at) = walk_log::recall(question) {
            // Every answer from the log is checked against the query in
            // the crate's tests, bit for bit.
            #[cfg(test)]
            {
                let fresh = self
                    .walk_from_scratch(p, goal, len)
                    .expect("it was answered before");
                assert_eq!(
                    (at.x.to_bits(), at.y.to_bits()),
                    (fresh.x.to_bits(), fresh.y.to_bits()),
                    "the log's walk from {p:?} toward {goal:?} is not the query's"
                );
            }
            return Ok(at);
        }
        self.walk_from_scratch(p, goal, len)
    }

    /// Starts a forward simulation on this thread: the walks
    /// [`World::walk_ahead`] makes from now are answered again, in the same
    /// order, to [`World::walk`] (what an earlier simulation left unasked
    /// is dropped).
    pub fn begin_walks_ahead(&self) {
        walk_log::begin();
    }

    /// [`World::walk`] in a forward simulation: the walk by a query, kept
    /// for the game to ask again.
    ///
    /// # Errors
    /// As [`World::walk`].
    pub fn walk_ahead(&self, p: Point, goal: Point, len: f64) -> Result<Point, MoveError> {
        let at = self.walk_from_scratch(p, goal, len)?;
        walk_log::keep(WalkQuestion::new(self.id, p, goal, len), at);
        Ok(at)
    }

    /// [`World::walk`] by a query, whatever the log holds.
    fn walk_from_scratch(&self, p: Point, goal: Point, len: f64) -> Result<Point, MoveError> {
        self.engine
            .point_toward(p, goal, len)?
            .ok_or(MoveError::Unreachable {
                x: goal.x,
                y: goal.y,
            })
    }
}
