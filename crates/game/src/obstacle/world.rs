//! What strategies among obstacles see: the domain and a shortest-path
//! engine (any [`ShortestPathEngine`]; the mesh engine by default), and the
//! one way players move: along the shortest path toward a goal.

use std::sync::Arc;
use trackability_geometry::{Domain, MeshEngine, Path, Point, QueryError, ShortestPathEngine};

/// The state seen by strategies among obstacles.
pub struct World {
    /// The domain.
    pub domain: Arc<Domain>,
    /// The engine measuring geodesic distances and paths.
    pub engine: Box<dyn ShortestPathEngine + Send + Sync>,
    /// What the environment tells trackers beyond their observations, if
    /// anything (a gadget tree's junctions and branch ends).
    pub knowledge: Option<Knowledge>,
}

/// What an environment may tell a tracker beyond its observations: trackers
/// that know more than the paper's make the lower-bound rows stronger.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Knowledge {
    /// The junctions of a gadget tree (each branch's root).
    pub junctions: Vec<Point>,
    /// Each branch's ends q_a, q_b, q_c.
    pub ends: Vec<[Point; 3]>,
    /// The tree's initial distance d0.
    pub d0: f64,
}

impl Knowledge {
    /// What a gadget tree tells: its junctions and branch ends.
    pub fn of_tree(tree: &trackability_gadgets::BranchTree) -> Self {
        Self {
            junctions: tree.branches.iter().map(|b| b.root).collect(),
            ends: tree.branches.iter().map(|b| b.ends).collect(),
            d0: tree.d0,
        }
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

    /// A world measured by any engine over the same domain.
    pub fn with_engine(
        domain: Arc<Domain>,
        engine: Box<dyn ShortestPathEngine + Send + Sync>,
    ) -> Self {
        Self {
            domain,
            engine,
            knowledge: None,
        }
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
    /// ends, bend by bend (the goal itself if it is nearer).
    ///
    /// # Errors
    /// A point not in free space, or a goal in another component.
    pub fn walk(&self, p: Point, goal: Point, len: f64) -> Result<Point, MoveError> {
        match self.path(p, goal)? {
            Some(path) => Ok(path.point_at(len)),
            None => Err(MoveError::Unreachable {
                x: goal.x,
                y: goal.y,
            }),
        }
    }
}
