//! Colours of the rover's parts, sRGB in 0..=1, shared by the simulation extraction and the demo scene.

pub const CHASSIS: [f32; 3] = [0.86, 0.86, 0.82];
/// Rockers and bogies.
pub const LINKAGE: [f32; 3] = [0.38, 0.39, 0.42];
pub const WHEEL: [f32; 3] = [0.20, 0.20, 0.22];
/// A wheel whose contact is sliding.
pub const SLIPPING: [f32; 3] = [0.90, 0.08, 0.08];
pub const ARM: [f32; 3] = [0.55, 0.60, 0.68];
pub const TOOL: [f32; 3] = [0.88, 0.80, 0.30];
pub const ROCK: [f32; 3] = [0.42, 0.36, 0.32];
/// Marker above a wheel that has left the ground.
pub const LIFTED: [f32; 3] = [1.00, 0.85, 0.10];
/// Cross on the ground where the rover started.
pub const START: [f32; 3] = [0.95, 0.95, 0.95];
