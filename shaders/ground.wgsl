// The ground mesh: a heightfield's triangles and the rocks' hulls, lit by the sun (Lambert plus an
// ambient share of the sky), regolith or rock by the vertex's material.

// `Globals` and its binding come from globals.wgsl, prepended when the shader is embedded.

struct GroundIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    // 0: regolith, 1: rock.
    @location(2) material: f32,
};

struct GroundOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) material: f32,
};

@vertex
fn vs_main(in: GroundIn) -> GroundOut {
    var out: GroundOut;
    out.clip = globals.view_proj * vec4<f32>(in.position, 1.0);
    out.world = in.position;
    out.normal = in.normal;
    out.material = in.material;
    return out;
}

@fragment
fn fs_main(in: GroundOut) -> @location(0) vec4<f32> {
    let n = normalize(in.normal);
    // Rock: grey-brown basalt with a fine speckle, on the same lattice noise as the regolith.
    let speckle = value_noise(in.world.xy / 0.02 + in.world.z * 7.0);
    let rock = vec3<f32>(0.13, 0.10, 0.085) * (0.8 + 0.4 * speckle);
    let albedo = select(regolith(in.world.xy), rock, in.material > 0.5);
    let diffuse = max(dot(n, globals.light_dir.xyz), 0.0) * sunlit(in.world, n);
    return vec4<f32>(to_srgb(albedo * (0.35 + 0.65 * diffuse)), 1.0);
}

// Depth from the sun, for the shadow map.
@vertex
fn vs_shadow(in: GroundIn) -> @builtin(position) vec4<f32> {
    return globals.light_view_proj * vec4<f32>(in.position, 1.0);
}
