//! Writing the compiled rover out for other simulators.

pub mod mjcf;
