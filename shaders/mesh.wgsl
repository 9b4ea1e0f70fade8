// Lit, instanced unit meshes (boxes, cylinders, arrow shafts and heads).
// Lambert diffuse from one directional light plus an ambient share per instance, lit in linear RGB and
// encoded to sRGB on output.

// `Globals` and its binding come from globals.wgsl, prepended when the shader is embedded.

struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) model_0: vec4<f32>,
    @location(3) model_1: vec4<f32>,
    @location(4) model_2: vec4<f32>,
    @location(5) model_3: vec4<f32>,
    @location(6) normal_0: vec4<f32>,
    @location(7) normal_1: vec4<f32>,
    @location(8) normal_2: vec4<f32>,
    @location(9) color: vec4<f32>,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) normal: vec3<f32>,
    @location(1) color: vec4<f32>,
    @location(2) world: vec3<f32>,
};

@vertex
fn vs_main(in: VertexIn) -> VertexOut {
    let model = mat4x4<f32>(in.model_0, in.model_1, in.model_2, in.model_3);
    let normal_m = mat3x3<f32>(in.normal_0.xyz, in.normal_1.xyz, in.normal_2.xyz);
    let world = model * vec4<f32>(in.position, 1.0);
    var out: VertexOut;
    out.clip = globals.view_proj * world;
    out.normal = normal_m * in.normal;
    out.color = in.color;
    out.world = world.xyz;
    return out;
}

// Depth from the sun, for the shadow map.
@vertex
fn vs_shadow(in: VertexIn) -> @builtin(position) vec4<f32> {
    let model = mat4x4<f32>(in.model_0, in.model_1, in.model_2, in.model_3);
    return globals.light_view_proj * model * vec4<f32>(in.position, 1.0);
}

// Shared by the opaque pass and the see-through pass for occluded arrows (alpha 0.5).
fn shade(in: VertexOut) -> vec3<f32> {
    let n = normalize(in.normal);
    let diffuse = max(dot(n, globals.light_dir.xyz), 0.0) * sunlit(in.world, n);
    let ambient = in.color.w;
    return to_srgb(in.color.rgb * (ambient + (1.0 - ambient) * diffuse));
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    return vec4<f32>(shade(in), 1.0);
}

@fragment
fn fs_ghost(in: VertexOut) -> @location(0) vec4<f32> {
    return vec4<f32>(shade(in), 0.5);
}
