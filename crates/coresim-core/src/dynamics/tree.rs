//! The kinematic tree: bodies, their joints and which coordinates move them. Its sizes are the model's,
//! known when a run starts; the arrays the tick works in have fixed capacities ([`MAX_BODIES`],
//! [`MAX_DOFS`]) so the step allocates nothing, and a description that needs more is refused when it
//! is compiled.

use crate::math::{DMat3, DVec3, Pose};

/// Most dynamic bodies a tree may have (rigid groups: the chassis, each suspension link, each arm link).
pub const MAX_BODIES: usize = 16;
/// Most joint coordinates a tree may have (suspension joints plus arm joints).
pub const MAX_DOFS: usize = 14;
/// Capacity of a generalised velocity: 6 for the floating chassis plus [`MAX_DOFS`] joint rates.
pub const MAX_NV: usize = 6 + MAX_DOFS;
/// Most joints on one body's path from the root (a 7-joint arm on a mount with one more).
pub const MAX_CHAIN_JOINTS: usize = 8;
/// Most non-zero columns of a point's Jacobian: the chassis' six and the joints on its path.
pub const MAX_CHAIN_COLS: usize = 6 + MAX_CHAIN_JOINTS;

/// Joint coordinates, rad; the first `Tree::dofs` are valid, the rest zero.
pub type Coords = [f64; MAX_DOFS];

/// A configuration of a rover: the chassis pose and the joint coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Configuration {
    /// Chassis frame pose (origin at the chassis centre of mass), m, world.
    pub base: Pose,
    /// Joint coordinates, rad, in the tree's coordinate order (`Model::joint_names`).
    pub q: Coords,
}

/// One rigid body of the tree, described at zero joint angles.
#[derive(Clone, Copy, Debug)]
pub struct DynBody {
    /// Parent body index; `None` for the floating root (the chassis).
    pub parent: Option<usize>,
    /// Joint point (and this body's frame origin) in the parent's frame, m. Frames are parallel at zero
    /// joint angles.
    pub origin: DVec3,
    /// Joint axis, unit, in this body's frame.
    pub axis: DVec3,
    /// Joint coordinate index and the sense in which it turns this joint (the coupling ratio: ±1 for
    /// the rocker differential); `None` for the root.
    pub dof: Option<(usize, f64)>,
    /// Mass, kg.
    pub mass_kg: f64,
    /// Centre of mass in this body's frame, m.
    pub com: DVec3,
    /// Inertia about the centre of mass in this body's frame, kg·m².
    pub inertia: DMat3,
}

/// A tree in topological order (every parent before its children).
#[derive(Clone, Debug)]
pub struct Tree {
    pub bodies: Vec<DynBody>,
    /// Number of joint coordinates.
    pub dofs: usize,
    /// For each body, the bodies on the path from the root to it (itself included) whose joints move it.
    pub chain: Vec<Vec<usize>>,
}

/// Why a list of bodies is not a tree the dynamics can step.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum TreeError {
    #[error("has no bodies: the first is the root (the chassis)")]
    NoBodies,
    #[error("has {0} rigid bodies; at most {MAX_BODIES} are supported")]
    TooManyBodies(usize),
    #[error("has {0} joint coordinates; at most {MAX_DOFS} are supported")]
    TooManyDofs(usize),
    #[error(
        "body {0} has no parent before it: the first body is the root, every other needs an earlier parent"
    )]
    NotTopological(usize),
    #[error("body {0} is a root but not the first body")]
    SecondRoot(usize),
    #[error("joint coordinate {0} moves no body")]
    UnusedDof(usize),
    #[error(
        "body {0} hangs from the root through {1} joints; at most {MAX_CHAIN_JOINTS} are supported"
    )]
    TooDeep(usize, usize),
}

impl Tree {
    /// Builds the ancestor chains and checks the sizes and the order.
    pub fn new(bodies: Vec<DynBody>) -> Result<Self, TreeError> {
        if bodies.is_empty() {
            return Err(TreeError::NoBodies);
        }
        if bodies.len() > MAX_BODIES {
            return Err(TreeError::TooManyBodies(bodies.len()));
        }
        let dofs = bodies
            .iter()
            .filter_map(|b| b.dof.map(|(k, _)| k + 1))
            .max()
            .unwrap_or(0);
        if dofs > MAX_DOFS {
            return Err(TreeError::TooManyDofs(dofs));
        }
        for k in 0..dofs {
            if !bodies.iter().any(|b| b.dof.is_some_and(|(d, _)| d == k)) {
                return Err(TreeError::UnusedDof(k));
            }
        }
        let mut chain = Vec::with_capacity(bodies.len());
        for (i, b) in bodies.iter().enumerate() {
            match b.parent {
                None if i > 0 => return Err(TreeError::SecondRoot(i)),
                Some(p) if p >= i => return Err(TreeError::NotTopological(i)),
                _ => {}
            }
            let mut path = Vec::new();
            let mut at = Some(i);
            while let Some(b) = at {
                if bodies[b].dof.is_some() {
                    path.push(b);
                }
                at = bodies[b].parent;
            }
            path.reverse();
            let joints = path
                .iter()
                .filter_map(|&b| bodies[b].dof.map(|d| d.0))
                .collect::<std::collections::BTreeSet<_>>()
                .len();
            if joints > MAX_CHAIN_JOINTS {
                return Err(TreeError::TooDeep(i, joints));
            }
            chain.push(path);
        }
        Ok(Self {
            bodies,
            dofs,
            chain,
        })
    }

    /// Length of the generalised velocity: 6 for the floating chassis plus the joint rates.
    #[inline]
    pub fn nv(&self) -> usize {
        6 + self.dofs
    }

    /// Total mass, kg.
    pub fn mass_kg(&self) -> f64 {
        self.bodies.iter().map(|b| b.mass_kg).sum()
    }
}
