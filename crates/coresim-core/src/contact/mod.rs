//! Wheel–terrain contact: where a wheel touches the ground (plane or heightfield) or a rock, and the
//! stick/slip friction state of the contact. Pure functions of geometry and forces; the step wires them
//! to the dynamics. One file per query pair (after parry's layout).

mod friction;
mod geometry;
mod wheel_heightfield;
mod wheel_rock;

pub use friction::{FrictionLimits, FrictionState, TangentialLaw};
pub use geometry::{Touch, deepest_rim_point, wheel_touch};
