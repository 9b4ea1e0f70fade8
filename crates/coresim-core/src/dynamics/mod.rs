//! Reduced-coordinate rigid multibody dynamics for the rover: a floating chassis and a tree of revolute
//! joints, one of them coupled (the rocker differential drives both rockers, in opposite senses, from one
//! coordinate).
//!
//! The equations of motion are formed by projecting each body's Newton–Euler equations through its
//! Jacobian (Kane's method): `M(q)·v̇ + b(q, v) = Σ Jᵀ·F`, with `M = Σ mᵢ·Jcᵢᵀ·Jcᵢ + Jωᵢᵀ·Iᵢ·Jωᵢ`,
//! which [`assemble`] evaluates by composite rigid bodies (each subtree's inertia summed once).
//! Sizes come from the tree (any number of bodies and coordinates within [`MAX_BODIES`] and
//! [`MAX_DOFS`]); the arrays are of fixed capacity, so a tick allocates nothing. Nothing here knows which
//! rover it steps.
//!
//! Generalised velocity layout (`nv = 6 + dofs`): chassis linear velocity (world, m/s), chassis angular
//! velocity (world, rad/s), then the joint rates in coordinate order (rad/s). For Rocky 8: `[differential,
//! bogie left, bogie right, arm 1..5]`, nv = 14.

mod effective_mass;
mod kinematics;
mod linalg;
mod mass;
mod tree;

pub use effective_mass::effective_mass;
pub use kinematics::{Kinematics, center_of_mass, forward};
pub use linalg::{Mat, Vector, cholesky_factor, cholesky_solve, cholesky_substitute};
pub use mass::{BodyJacobian, assemble};
pub use tree::{
    Configuration, Coords, DynBody, MAX_BODIES, MAX_CHAIN_COLS, MAX_DOFS, MAX_NV, Tree, TreeError,
};
