// Terrain: a square in the plane through `terrain_origin` spanned by `terrain_u`, `terrain_v`, shaded as
// procedural regolith.

// `Globals` and its binding come from globals.wgsl, prepended when the shader is embedded.

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    // In-plane coordinates from the terrain centre, m.
    @location(0) plane: vec2<f32>,
};

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> VertexOut {
    // Two triangles, counter-clockwise seen from the normal's side.
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, -1.0), vec2<f32>(1.0, 1.0),
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, 1.0), vec2<f32>(-1.0, 1.0),
    );
    let half = globals.terrain_origin.w;
    let plane = corners[index] * half;
    let world = globals.terrain_origin.xyz + plane.x * globals.terrain_u.xyz + plane.y * globals.terrain_v.xyz;
    var out: VertexOut;
    out.clip = globals.view_proj * vec4<f32>(world, 1.0);
    out.plane = plane;
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    // Regolith at the world point (world-fixed, so a sliding rover is seen moving over it).
    let world = globals.terrain_origin.xyz + in.plane.x * globals.terrain_u.xyz + in.plane.y * globals.terrain_v.xyz;
    let diffuse = max(dot(globals.terrain_n.xyz, globals.light_dir.xyz), 0.0);
    let lit = 0.35 + 0.65 * diffuse * sunlit(world, globals.terrain_n.xyz);
    return vec4<f32>(to_srgb(regolith(world.xy) * lit), 1.0);
}
