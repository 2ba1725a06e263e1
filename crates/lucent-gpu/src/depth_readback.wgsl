// A depth map copied bit for bit into an R32Uint target: how depths are
// read back where a depth texture cannot be copied to a buffer and float
// targets cannot be rendered to (GL).

// Bound as plain floats: GLSL has no textureLoad of a depth texture.
@group(0) @binding(1) var depth_map: texture_2d<f32>;

@vertex
fn vs_fullscreen(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let xy = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u)) * 2.0 - 1.0;
    return vec4<f32>(xy, 0.0, 1.0);
}

@fragment
fn fs_copy_depth(@builtin(position) pixel: vec4<f32>) -> @location(0) vec4<u32> {
    return vec4<u32>(bitcast<u32>(textureLoad(depth_map, vec2<i32>(pixel.xy), 0).r), 0u, 0u, 1u);
}
