//! Quasi-static analysis: the oracles the simulation is checked against and the quick answers a user
//! wants before running the dynamics.

mod slip_limit;

pub use slip_limit::{DeadLoad, PlanarContact, SlipLimit, planar_slip_limit};
