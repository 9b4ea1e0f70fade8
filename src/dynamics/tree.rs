//! The kinematic tree: bodies, their joints and which coordinates move them.

use crate::math::{DMat3, DVec3};

pub use crate::model::layout::{DOF_COUNT, DYN_BODY_COUNT};
/// Length of the generalised velocity: 6 for the floating chassis plus the joint rates.
pub const NV: usize = 6 + DOF_COUNT;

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
    /// Joint coordinate index and the sense in which it turns this joint (±1); `None` for the root.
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
    pub bodies: [DynBody; DYN_BODY_COUNT],
    /// For each body, the bodies on the path from the root to it (itself included) whose joints move it.
    pub chain: [[usize; DYN_BODY_COUNT]; DYN_BODY_COUNT],
    /// Number of valid entries in each `chain` row.
    pub chain_len: [usize; DYN_BODY_COUNT],
}

impl Tree {
    /// Builds the ancestor chains. Panics only on a malformed tree, which `Model` compilation never builds.
    pub fn new(bodies: [DynBody; DYN_BODY_COUNT]) -> Self {
        let mut chain = [[0; DYN_BODY_COUNT]; DYN_BODY_COUNT];
        let mut chain_len = [0; DYN_BODY_COUNT];
        for i in 0..DYN_BODY_COUNT {
            let mut path = [0; DYN_BODY_COUNT];
            let mut n = 0;
            let mut at = Some(i);
            while let Some(b) = at {
                if bodies[b].dof.is_some() {
                    path[n] = b;
                    n += 1;
                }
                assert!(
                    bodies[b].parent.is_none_or(|p| p < b),
                    "tree not in topological order"
                );
                at = bodies[b].parent;
            }
            path[..n].reverse();
            chain[i] = path;
            chain_len[i] = n;
        }
        Self {
            bodies,
            chain,
            chain_len,
        }
    }

    /// Total mass, kg.
    pub fn mass_kg(&self) -> f64 {
        self.bodies.iter().map(|b| b.mass_kg).sum()
    }
}
