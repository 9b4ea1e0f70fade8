//! The render pipelines, created once: the terrain plane, the ground mesh (heightfield and rocks), lit
//! meshes, and see-through arrows (the parts of force arrows hidden behind bodies, drawn faintly so a
//! force is never lost inside a wheel).

use std::mem::size_of;

use super::ground::GroundVertex;
use super::instances::Instance;
use super::mesh::Vertex;
use super::shadow::SHADOW_FORMAT;

/// Embedded shaders, each with the shared `Globals` prepended (validated by naga in
/// `tests/it/render_shaders.rs`).
pub const MESH_WGSL: &str = concat!(
    include_str!("../../shaders/globals.wgsl"),
    include_str!("../../shaders/mesh.wgsl")
);
pub const TERRAIN_WGSL: &str = concat!(
    include_str!("../../shaders/globals.wgsl"),
    include_str!("../../shaders/terrain.wgsl")
);
pub const GROUND_WGSL: &str = concat!(
    include_str!("../../shaders/globals.wgsl"),
    include_str!("../../shaders/ground.wgsl")
);

/// Pipelines and the bind group layout they share.
pub struct Pipelines {
    pub layout: wgpu::BindGroupLayout,
    pub terrain: wgpu::RenderPipeline,
    pub ground: wgpu::RenderPipeline,
    pub mesh: wgpu::RenderPipeline,
    pub ghost: wgpu::RenderPipeline,
    /// Depth-only from the sun: the ground mesh and the instanced bodies.
    pub shadow_ground: wgpu::RenderPipeline,
    pub shadow_mesh: wgpu::RenderPipeline,
}

const VERTEX_ATTRS: [wgpu::VertexAttribute; 2] =
    wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3];
const GROUND_ATTRS: [wgpu::VertexAttribute; 3] =
    wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32];
const INSTANCE_ATTRS: [wgpu::VertexAttribute; 8] = wgpu::vertex_attr_array![
    2 => Float32x4, 3 => Float32x4, 4 => Float32x4, 5 => Float32x4,
    6 => Float32x4, 7 => Float32x4, 8 => Float32x4, 9 => Float32x4
];

/// Which pass a pipeline is for: its fragment entry point, depth test and blending.
struct PassKind {
    entry: &'static str,
    depth_compare: wgpu::CompareFunction,
    depth_write: bool,
    blend: Option<wgpu::BlendState>,
    cull: Option<wgpu::Face>,
}

impl Pipelines {
    /// Compiles the shaders and builds the pipelines for `color`/`depth` targets with `samples` MSAA;
    /// the lit ones read the shadow map through `shadow` (bind group 1).
    pub fn new(
        device: &wgpu::Device,
        color: wgpu::TextureFormat,
        depth: wgpu::TextureFormat,
        samples: u32,
        shadow: &wgpu::BindGroupLayout,
    ) -> Self {
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("globals"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("globals and shadow"),
            bind_group_layouts: &[Some(&layout), Some(shadow)],
            immediate_size: 0,
        });
        let sun_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("globals"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let module = |label, source: &'static str| {
            device.create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some(label),
                source: wgpu::ShaderSource::Wgsl(source.into()),
            })
        };
        let mesh_module = module("mesh.wgsl", MESH_WGSL);
        let terrain_module = module("terrain.wgsl", TERRAIN_WGSL);
        let ground_module = module("ground.wgsl", GROUND_WGSL);
        let mesh_buffers = [
            Some(wgpu::VertexBufferLayout {
                array_stride: size_of::<Vertex>() as u64,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: &VERTEX_ATTRS,
            }),
            Some(wgpu::VertexBufferLayout {
                array_stride: size_of::<Instance>() as u64,
                step_mode: wgpu::VertexStepMode::Instance,
                attributes: &INSTANCE_ATTRS,
            }),
        ];
        let build = |label,
                     module: &wgpu::ShaderModule,
                     buffers: &[Option<wgpu::VertexBufferLayout>],
                     kind: PassKind| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(label),
                layout: Some(&pipeline_layout),
                vertex: wgpu::VertexState {
                    module,
                    entry_point: Some("vs_main"),
                    compilation_options: Default::default(),
                    buffers,
                },
                primitive: wgpu::PrimitiveState {
                    cull_mode: kind.cull,
                    ..Default::default()
                },
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: depth,
                    depth_write_enabled: Some(kind.depth_write),
                    depth_compare: Some(kind.depth_compare),
                    stencil: Default::default(),
                    bias: Default::default(),
                }),
                multisample: wgpu::MultisampleState {
                    count: samples,
                    ..Default::default()
                },
                fragment: Some(wgpu::FragmentState {
                    module,
                    entry_point: Some(kind.entry),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format: color,
                        blend: kind.blend,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        let opaque = |entry| PassKind {
            entry,
            depth_compare: wgpu::CompareFunction::Less,
            depth_write: true,
            blend: None,
            cull: Some(wgpu::Face::Back),
        };
        let terrain = build(
            "terrain",
            &terrain_module,
            &[],
            PassKind {
                cull: None,
                ..opaque("fs_main")
            },
        );
        let ground_buffers = [Some(wgpu::VertexBufferLayout {
            array_stride: size_of::<GroundVertex>() as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &GROUND_ATTRS,
        })];
        let ground = build("ground", &ground_module, &ground_buffers, opaque("fs_main"));
        let mesh = build("mesh", &mesh_module, &mesh_buffers, opaque("fs_main"));
        let ghost = build(
            "arrows seen through bodies",
            &mesh_module,
            &mesh_buffers,
            PassKind {
                entry: "fs_ghost",
                depth_compare: wgpu::CompareFunction::Greater,
                depth_write: false,
                blend: Some(wgpu::BlendState::ALPHA_BLENDING),
                cull: Some(wgpu::Face::Back),
            },
        );
        let sun =
            |label, module: &wgpu::ShaderModule, buffers: &[Option<wgpu::VertexBufferLayout>]| {
                device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                    label: Some(label),
                    layout: Some(&sun_layout),
                    vertex: wgpu::VertexState {
                        module,
                        entry_point: Some("vs_shadow"),
                        compilation_options: Default::default(),
                        buffers,
                    },
                    primitive: Default::default(),
                    depth_stencil: Some(wgpu::DepthStencilState {
                        format: SHADOW_FORMAT,
                        depth_write_enabled: Some(true),
                        depth_compare: Some(wgpu::CompareFunction::Less),
                        stencil: Default::default(),
                        bias: Default::default(),
                    }),
                    multisample: Default::default(),
                    fragment: None,
                    multiview_mask: None,
                    cache: None,
                })
            };
        let shadow_ground = sun("ground from the sun", &ground_module, &ground_buffers);
        let shadow_mesh = sun("bodies from the sun", &mesh_module, &mesh_buffers);
        Self {
            layout,
            terrain,
            ground,
            mesh,
            ghost,
            shadow_ground,
            shadow_mesh,
        }
    }
}
