// Per-frame uniforms shared by every pipeline (mirrors `render::instances::Globals`) and the shading
// functions they share. Prepended to mesh.wgsl, terrain.wgsl and ground.wgsl when they are embedded:
// WGSL has no include.

struct Globals {
    view_proj: mat4x4<f32>,
    light_dir: vec4<f32>,
    terrain_origin: vec4<f32>,
    terrain_u: vec4<f32>,
    terrain_v: vec4<f32>,
    terrain_n: vec4<f32>,
    // World → the sun's clip space (the shadow map's projection).
    light_view_proj: mat4x4<f32>,
};

@group(0) @binding(0) var<uniform> globals: Globals;
// The sun's shadow map and its comparison sampler (lit pipelines only; the shadow pass binds group 0).
@group(1) @binding(0) var shadow_map: texture_depth_2d;
@group(1) @binding(1) var shadow_sampler: sampler_comparison;

// Share of sunlight reaching world point `p` with surface normal `n`: one comparison through the
// linear comparison sampler, a 2 × 2 percentage-closer filter (Reeves, Salesin & Cook 1987); 1 outside
// the map. The depth bias grows with the angle to the sun against self-shadowing.
fn sunlit(p: vec3<f32>, n: vec3<f32>) -> f32 {
    let clip = globals.light_view_proj * vec4<f32>(p, 1.0);
    let ndc = clip.xyz / clip.w;
    let uv = vec2<f32>(0.5 * ndc.x + 0.5, 0.5 - 0.5 * ndc.y);
    let cos_sun = clamp(dot(normalize(n), globals.light_dir.xyz), 0.05, 1.0);
    let bias = 0.0006 + 0.0015 * sqrt(1.0 - cos_sun * cos_sun) / cos_sun;
    let lit = textureSampleCompareLevel(shadow_map, shadow_sampler, uv, ndc.z - bias);
    let inside = all(uv >= vec2<f32>(0.0)) && all(uv <= vec2<f32>(1.0)) && ndc.z <= 1.0;
    return select(1.0, lit, inside);
}

// Linear → sRGB encoding (IEC 61966-2-1): the target is plain Rgba8Unorm holding display values.
fn to_srgb(c: vec3<f32>) -> vec3<f32> {
    let lo = c * 12.92;
    let hi = 1.055 * pow(max(c, vec3<f32>(0.0)), vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(hi, lo, c <= vec3<f32>(0.0031308));
}

// PCG hash (O'Neill 2014, as in Jarzynski & Olano 2020, "Hash Functions for GPU Rendering"): integer
// arithmetic only, so the regolith is the same on every backend.
fn pcg(v: u32) -> u32 {
    let state = v * 747796405u + 2891336453u;
    let word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

// Value noise in [0, 1) at `p` (cells of 1), smoothly interpolated between hashed lattice values.
fn value_noise(p: vec2<f32>) -> f32 {
    let cell = floor(p);
    let f = p - cell;
    let t = f * f * (3.0 - 2.0 * f);
    let c = vec2<i32>(cell);
    var v: array<f32, 4>;
    for (var k = 0; k < 4; k++) {
        let q = c + vec2<i32>(k & 1, k >> 1u);
        v[k] = f32(pcg(bitcast<u32>(q.x) ^ pcg(bitcast<u32>(q.y))) & 0xffffu) / 65536.0;
    }
    return mix(mix(v[0], v[1], t.x), mix(v[2], v[3], t.x), t.y);
}

// Procedural regolith (linear RGB) at world `xy` (m): dust patches at 0.8 m, clods at 0.15 m and
// grains at 3 cm, between a dark basaltic sand and a bright oxidised dust.
fn regolith(xy: vec2<f32>) -> vec3<f32> {
    let n = 0.5 * value_noise(xy / 0.8) + 0.3 * value_noise(xy / 0.15 + 17.0) + 0.2 * value_noise(xy / 0.03 + 41.0);
    let dark = vec3<f32>(0.20, 0.11, 0.065);
    let bright = vec3<f32>(0.44, 0.26, 0.15);
    return mix(dark, bright, smoothstep(0.2, 0.8, n));
}
