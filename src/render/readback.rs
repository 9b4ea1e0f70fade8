//! Render targets (MSAA colour, resolve, depth) and the copy back to the CPU with rows padded to 256 bytes.

use std::sync::{Arc, Mutex};

use super::{Image, RenderError};

/// The colour format: plain 8-bit RGBA holding sRGB-encoded values (the shaders encode), so the bytes read
/// back are display values. Not `Rgba8UnormSrgb`: on lavapipe its MSAA path cost ~40 % more CPU per frame
/// (26–32 ms vs 16–20 ms measured, 640×480, 4×); the price is that MSAA resolve and the see-through arrow
/// blending average encoded values (gamma-space anti-aliasing, as many renderers do).
pub const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// Targets and the staging buffer for one image size, created once.
pub struct Targets {
    pub width: u32,
    pub height: u32,
    /// Multisampled colour view (`None` when the adapter draws without MSAA).
    pub msaa: Option<wgpu::TextureView>,
    pub resolve: wgpu::Texture,
    pub resolve_view: wgpu::TextureView,
    pub depth_view: wgpu::TextureView,
    staging: wgpu::Buffer,
    /// Result of the last `map_async`, written by its callback (shared, so no channel per frame).
    mapped: Arc<Mutex<Option<Result<(), wgpu::BufferAsyncError>>>>,
    padded_row: u32,
}

fn texture(
    device: &wgpu::Device,
    label: &str,
    width: u32,
    height: u32,
    samples: u32,
    format: wgpu::TextureFormat,
    usage: wgpu::TextureUsages,
) -> wgpu::Texture {
    device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: samples,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage,
        view_formats: &[],
    })
}

impl Targets {
    /// Size of the staging buffer for `width` × `height` RGBA8 with rows padded to 256 bytes, bytes.
    pub fn readback_bytes(width: u32, height: u32) -> u64 {
        let padded_row =
            (u64::from(width) * 4).next_multiple_of(u64::from(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT));
        padded_row * u64::from(height)
    }

    /// Creates targets of `width` × `height` with `samples` MSAA.
    pub fn new(device: &wgpu::Device, width: u32, height: u32, samples: u32) -> Self {
        let attach = wgpu::TextureUsages::RENDER_ATTACHMENT;
        let msaa = (samples > 1).then(|| {
            texture(
                device,
                "msaa colour",
                width,
                height,
                samples,
                COLOR_FORMAT,
                attach,
            )
            .create_view(&Default::default())
        });
        let resolve = texture(
            device,
            "resolved colour",
            width,
            height,
            1,
            COLOR_FORMAT,
            attach | wgpu::TextureUsages::COPY_SRC,
        );
        let resolve_view = resolve.create_view(&Default::default());
        let depth_view = texture(
            device,
            "depth",
            width,
            height,
            samples,
            DEPTH_FORMAT,
            attach,
        )
        .create_view(&Default::default());
        let padded_row = (width * 4).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT)
            * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let staging = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("readback"),
            size: Self::readback_bytes(width, height),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        Self {
            width,
            height,
            msaa,
            resolve,
            resolve_view,
            depth_view,
            staging,
            padded_row,
            mapped: Arc::default(),
        }
    }

    /// Records the copy of the resolved image into the staging buffer.
    pub fn encode_copy(&self, encoder: &mut wgpu::CommandEncoder) {
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture: &self.resolve,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &self.staging,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(self.padded_row),
                    rows_per_image: Some(self.height),
                },
            },
            wgpu::Extent3d {
                width: self.width,
                height: self.height,
                depth_or_array_layers: 1,
            },
        );
    }

    /// Waits for the submitted copy, then copies the rows without padding into `image`.
    pub fn read(&self, device: &wgpu::Device, image: &mut Image) -> Result<(), RenderError> {
        let err = |message: String| RenderError::Readback { message };
        let done = self.mapped.clone();
        self.staging.map_async(wgpu::MapMode::Read, .., move |r| {
            *done.lock().unwrap_or_else(|e| e.into_inner()) = Some(r);
        });
        device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| err(e.to_string()))?;
        let status = self.mapped.lock().unwrap_or_else(|e| e.into_inner()).take();
        status
            .ok_or_else(|| err("the map callback did not run after waiting for the GPU".into()))?
            .map_err(|e| err(e.to_string()))?;
        let row = self.width as usize * 4;
        image.width = self.width;
        image.height = self.height;
        image.rgba.resize(row * self.height as usize, 0);
        let copied = self.staging.get_mapped_range(..).map(|mapped| {
            let rows = mapped.chunks_exact(self.padded_row as usize);
            for (dst, src) in image.rgba.chunks_exact_mut(row).zip(rows) {
                dst.copy_from_slice(&src[..row]);
            }
        });
        // Unmapped on every path, so the next frame can copy into it again.
        self.staging.unmap();
        copied.map_err(|e| err(e.to_string()))
    }
}
