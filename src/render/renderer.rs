//! [`Renderer`]: owns the device, pipelines, buffers and targets; draws frames and reads them back.

use wgpu::util::DeviceExt;

use super::camera::ViewCamera;
use super::gpu::{self, Gpu};
use super::instances::{Globals, Instance, InstanceList};
use super::mesh::{MeshKind, MeshSet};
use super::overlay::Overlay;
use super::pipeline::Pipelines;
use super::readback::{COLOR_FORMAT, DEPTH_FORMAT, Targets};
use super::{Frame, Image, RenderError};

/// Background colour, sRGB #9ea3ab (a hazy neutral sky), written as-is to the sRGB-encoded target.
const CLEAR: wgpu::Color = wgpu::Color {
    r: 158.0 / 255.0,
    g: 163.0 / 255.0,
    b: 171.0 / 255.0,
    a: 1.0,
};

/// How to open the renderer.
#[derive(Clone, Copy, Debug, Default)]
pub struct RenderOptions {
    /// Backends to consider; `None`: those named by `WGPU_BACKEND` (e.g. `vulkan`, `gl`), else all.
    pub backends: Option<wgpu::Backends>,
}

/// A headless renderer for images of one size. Create once; [`Renderer::render`] re-uses every GPU object.
pub struct Renderer {
    gpu: Gpu,
    pipelines: Pipelines,
    meshes: MeshSet,
    vertex_buffer: wgpu::Buffer,
    index_buffer: wgpu::Buffer,
    instance_buffer: wgpu::Buffer,
    /// Instances the instance buffer holds.
    instance_capacity: usize,
    globals_buffer: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    targets: Targets,
    instances: InstanceList,
    overlay: Overlay,
}

fn instance_buffer(device: &wgpu::Device, capacity: usize) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("instances"),
        size: (capacity * size_of::<Instance>()) as u64,
        usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

/// Turns an error caught by a wgpu error scope into a [`RenderError::Device`].
fn gpu_result(gpu: &Gpu, error: Option<wgpu::Error>) -> Result<(), RenderError> {
    error.map_or(Ok(()), |e| {
        Err(RenderError::Device {
            adapter: gpu.info.name.clone(),
            message: e.to_string(),
        })
    })
}

impl Renderer {
    /// Opens the best adapter (a GPU, else the CPU one) for `width` × `height` images.
    pub fn new(width: u32, height: u32) -> Result<Self, RenderError> {
        Self::with_options(width, height, RenderOptions::default())
    }

    /// As [`Renderer::new`], choosing among `options.backends`.
    pub fn with_options(
        width: u32,
        height: u32,
        options: RenderOptions,
    ) -> Result<Self, RenderError> {
        for (field, value) in [("width", width), ("height", height)] {
            if value == 0 || value > 16384 {
                return Err(RenderError::Size {
                    field,
                    value,
                    max: 16384,
                });
            }
        }
        let gpu = gpu::open(options.backends, COLOR_FORMAT, DEPTH_FORMAT)?;
        let max = gpu.device.limits().max_texture_dimension_2d;
        for (field, value) in [("width", width), ("height", height)] {
            if value > max {
                return Err(RenderError::Size { field, value, max });
            }
        }
        let bytes = Targets::readback_bytes(width, height);
        let max_bytes = gpu.device.limits().max_buffer_size;
        if bytes > max_bytes {
            return Err(RenderError::TooLarge {
                width,
                height,
                bytes,
                max_bytes,
            });
        }
        let device = &gpu.device;
        // wgpu panics on errors outside an error scope; inside one they become a `RenderError`.
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let pipelines = Pipelines::new(device, COLOR_FORMAT, DEPTH_FORMAT, gpu.samples);
        let meshes = MeshSet::new();
        let vertex_buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("mesh vertices"),
            contents: bytemuck::cast_slice(&meshes.vertices),
            usage: wgpu::BufferUsages::VERTEX,
        });
        // Pad to a multiple of 4 bytes, as buffer sizes require.
        let mut indices = meshes.indices.clone();
        indices.resize(indices.len().next_multiple_of(2), 0);
        let index_buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("mesh indices"),
            contents: bytemuck::cast_slice(&indices),
            usage: wgpu::BufferUsages::INDEX,
        });
        let instance_capacity = 64;
        let globals_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("globals"),
            size: size_of::<Globals>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("globals"),
            layout: &pipelines.layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: globals_buffer.as_entire_binding(),
            }],
        });
        gpu_result(&gpu, pollster::block_on(scope.pop()))?;
        Ok(Self {
            instance_buffer: instance_buffer(device, instance_capacity),
            targets: Targets::new(device, width, height, gpu.samples),
            gpu,
            pipelines,
            meshes,
            vertex_buffer,
            index_buffer,
            instance_capacity,
            globals_buffer,
            bind_group,
            instances: InstanceList::default(),
            overlay: Overlay::new(),
        })
    }

    /// The adapter in use (name, backend, device type).
    pub fn adapter_info(&self) -> &wgpu::AdapterInfo {
        &self.gpu.info
    }

    /// MSAA samples per pixel (4 unless the adapter cannot).
    pub fn samples(&self) -> u32 {
        self.gpu.samples
    }

    /// Image size, pixels.
    pub fn size(&self) -> (u32, u32) {
        (self.targets.width, self.targets.height)
    }

    /// Renders `frame` into a new image.
    pub fn render(&mut self, frame: &Frame) -> Result<Image, RenderError> {
        let mut image = Image {
            width: 0,
            height: 0,
            rgba: Vec::new(),
        };
        self.render_into(frame, &mut image)?;
        Ok(image)
    }

    /// Renders `frame` into `image`, re-using its pixel buffer (no allocation once sizes are stable).
    pub fn render_into(&mut self, frame: &Frame, image: &mut Image) -> Result<(), RenderError> {
        frame.validate()?;
        let (width, height) = self.size();
        let camera = ViewCamera::new(frame, width, height);
        self.instances.build(frame);
        let device = &self.gpu.device;
        if self.instances.instances.len() > self.instance_capacity {
            self.instance_capacity = self.instances.instances.len().next_power_of_two();
            self.instance_buffer = instance_buffer(device, self.instance_capacity);
        }
        let queue = &self.gpu.queue;
        queue.write_buffer(
            &self.instance_buffer,
            0,
            bytemuck::cast_slice(&self.instances.instances),
        );
        queue.write_buffer(
            &self.globals_buffer,
            0,
            bytemuck::bytes_of(&Globals::new(frame, &camera)),
        );

        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("frame"),
        });
        {
            let t = &self.targets;
            // With MSAA only the resolved image is kept; the multisampled one is discarded.
            let (view, resolve_target, store) = match &t.msaa {
                Some(msaa) => (msaa, Some(&t.resolve_view), wgpu::StoreOp::Discard),
                None => (&t.resolve_view, None, wgpu::StoreOp::Store),
            };
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("scene"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view,
                    depth_slice: None,
                    resolve_target,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(CLEAR),
                        store,
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &t.depth_view,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Discard,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_bind_group(0, &self.bind_group, &[]);
            pass.set_pipeline(&self.pipelines.terrain);
            pass.draw(0..6, 0..1);
            pass.set_vertex_buffer(0, self.vertex_buffer.slice(..));
            pass.set_vertex_buffer(1, self.instance_buffer.slice(..));
            pass.set_index_buffer(self.index_buffer.slice(..), wgpu::IndexFormat::Uint16);
            let ranges = &self.instances.ranges;
            let draws = [
                (MeshKind::Box, ranges.boxes.clone()),
                (MeshKind::Cylinder, ranges.cylinders.clone()),
                (MeshKind::Cone, ranges.arrow_heads.clone()),
            ];
            let ghosts = [
                (MeshKind::Cylinder, ranges.arrow_shafts.clone()),
                (MeshKind::Cone, ranges.arrow_heads.clone()),
            ];
            for (pipeline, list) in [
                (&self.pipelines.mesh, &draws[..]),
                (&self.pipelines.ghost, &ghosts[..]),
            ] {
                pass.set_pipeline(pipeline);
                for (kind, instances) in list.iter().filter(|(_, r)| !r.is_empty()) {
                    let m = self.meshes.ranges[*kind as usize];
                    pass.draw_indexed(
                        m.first_index..m.first_index + m.index_count,
                        m.base_vertex,
                        instances.clone(),
                    );
                }
            }
        }
        self.targets.encode_copy(&mut encoder);
        queue.submit([encoder.finish()]);
        gpu_result(&self.gpu, pollster::block_on(scope.pop()))?;
        self.targets.read(device, image)?;
        self.overlay.draw(image, frame, &camera);
        Ok(())
    }
}
