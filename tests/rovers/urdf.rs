//! URDF rovers (written by the URDF work).
