//! The sun's shadow map (Williams 1978, "Casting curved shadows on curved surfaces"): each frame the
//! ground mesh and the bodies are drawn depth-only from the sun through an orthographic projection
//! around the rover; the lit pipelines compare against it through a linear comparison sampler, a 2 × 2
//! percentage-closer filter (Reeves, Salesin & Cook 1987).

use glam::camera::rh::{proj::directx, view};
use glam::{Mat4, Vec3};

use super::frame::Frame;
use super::instances::LIGHT_DIR;

/// Side of the shadow map, texels.
pub const SHADOW_SIZE: u32 = 1024;
/// Format of the shadow map.
pub const SHADOW_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
/// Half the side of the square the shadow map covers around the rover, m (1024 texels: 6 mm each).
const HALF_EXTENT_M: f32 = 3.0;
/// Distance of the sun's eye from the focus along the light direction, and its far plane, m.
const SUN_DISTANCE_M: f32 = 15.0;
const SUN_FAR_M: f32 = 30.0;

/// World → the sun's clip space for `frame` (an orthographic box centred on the focus).
pub fn light_view_proj(frame: &Frame) -> Mat4 {
    let l = LIGHT_DIR.normalize();
    let eye = frame.focus + l * SUN_DISTANCE_M;
    let up = if l.cross(Vec3::Z).length() < 1e-3 {
        Vec3::X
    } else {
        Vec3::Z
    };
    let h = HALF_EXTENT_M;
    directx::orthographic(-h, h, -h, h, 0.1, SUN_FAR_M) * view::look_at_mat4(eye, frame.focus, up)
}

/// The shadow map and what binds it to the lit pipelines (bind group 1).
pub struct ShadowMap {
    pub view: wgpu::TextureView,
    pub layout: wgpu::BindGroupLayout,
    pub bind_group: wgpu::BindGroup,
}

impl ShadowMap {
    pub fn new(device: &wgpu::Device) -> Self {
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("shadow map"),
            size: wgpu::Extent3d {
                width: SHADOW_SIZE,
                height: SHADOW_SIZE,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: SHADOW_FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
            view_formats: &[],
        });
        let view = texture.create_view(&Default::default());
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("shadow comparison"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            compare: Some(wgpu::CompareFunction::LessEqual),
            ..Default::default()
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("shadow"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Depth,
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Comparison),
                    count: None,
                },
            ],
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("shadow"),
            layout: &layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(&view),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::Sampler(&sampler),
                },
            ],
        });
        Self {
            view,
            layout,
            bind_group,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_focus_is_at_the_centre_of_the_sun_view_and_nearer_points_toward_the_sun_are_shallower() {
        let frame = Frame::default();
        let m = light_view_proj(&frame);
        let c = m.project_point3(frame.focus);
        assert!(c.x.abs() < 1e-5 && c.y.abs() < 1e-5, "{c}");
        let up = m.project_point3(frame.focus + LIGHT_DIR.normalize() * 1.0);
        assert!(up.z < c.z && c.z > 0.0 && c.z < 1.0, "{} vs {}", up.z, c.z);
    }
}
