//! Force input: force programs, haptic devices with a virtual coupling, the UDP device link.
pub mod coupling;
pub mod device;
pub mod program;
