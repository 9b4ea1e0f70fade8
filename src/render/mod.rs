//! Offscreen wgpu renderer: draws a [`Frame`] (plain data) into an RGBA8 [`Image`].
//!
//! Layout: [`frame`] is the contract with the simulation side; [`camera`] turns a camera into matrices;
//! `mesh` and `instances` build the geometry, [`ground`] the heightfield and rock mesh; `gpu`, `pipeline` and `renderer` own the wgpu objects
//! (created once, re-used every frame); `readback` copies the resolved target to the CPU; `overlay` draws the
//! legend on the read-back image; [`compare`] and [`snapshot`] are the perceptual image tests; [`demo`]
//! builds rover-like frames by hand for tests, benchmarks and checking the renderer without physics.

pub mod camera;
pub mod compare;
pub mod demo;
pub mod extract;
pub mod frame;
mod gpu;
pub mod ground;
mod image;
mod instances;
mod mesh;
pub(crate) mod overlay;
pub mod palette;
mod pipeline;
mod readback;
mod renderer;
mod shadow;
pub mod snapshot;
mod validate;
#[cfg(feature = "window")]
pub mod window;

pub use frame::{Arrow, ArrowKind, Camera, CameraPreset, Frame, Primitive, Shape, Terrain};
pub use image::Image;
pub use pipeline::{GROUND_WGSL, MESH_WGSL, TERRAIN_WGSL};
pub use renderer::{RenderOptions, Renderer};

/// What can go wrong when rendering; messages name the field/value or what to install.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// No Vulkan/GL adapter among the allowed backends.
    #[error(
        "no graphics adapter found for backends {backends}: install a GPU driver, or the CPU one with \
         `apt-get install mesa-vulkan-drivers libegl1 libegl-mesa0 libgl1-mesa-dri` (WGPU_BACKEND=vulkan pins \
         the backend)"
    )]
    NoAdapter { backends: String },
    /// The device could not be opened, or wgpu reported a validation error.
    #[error("GPU error on adapter `{adapter}`: {message}")]
    Device { adapter: String, message: String },
    /// Width or height is 0 or beyond the adapter's texture limit.
    #[error("image size {field} = {value}: must be in 1..={max}")]
    Size {
        field: &'static str,
        value: u32,
        max: u32,
    },
    /// The image's readback buffer is larger than the adapter allows.
    #[error(
        "image size {width}x{height}: its readback buffer needs {bytes} bytes, more than the \
         adapter's limit of {max_bytes} bytes"
    )]
    TooLarge {
        width: u32,
        height: u32,
        bytes: u64,
        max_bytes: u64,
    },
    /// A frame field is not finite or out of range (see `Frame::validate`).
    #[error(transparent)]
    InvalidFrame(#[from] coresim_core::check::FieldError),
    /// A camera string did not parse (`iso|side|top|follow|world` or `eye=x,y,z;target=x,y,z[;fov=deg]`).
    #[error("{input:?}: {reason}")]
    ParseCamera { input: String, reason: &'static str },
    /// Mapping the staging buffer failed.
    #[error("reading the rendered image back from the GPU: {message}")]
    Readback { message: String },
    /// Reading or writing a PNG failed.
    #[error("image file {path}: {source}")]
    Io {
        path: String,
        #[source]
        source: std::io::Error,
    },
}
