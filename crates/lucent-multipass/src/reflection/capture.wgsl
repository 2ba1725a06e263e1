// Copies one face of a cube map into a 2D target by sampling it at each
// texel's centre with a nearest sampler: the exact texels, on every
// backend (wgpu 30's GL backend cannot copy out of a cube map, nor view a
// cube as a 2D array). Twin of capture.rs's `CubeTarget::read_face`.

struct Face {
    // The face's axis, and the world directions its s and t grow along.
    axis: vec4<f32>,
    s: vec4<f32>,
    t: vec4<f32>,
    // Texels a side in x.
    size: vec4<f32>,
}

@group(0) @binding(0) var cube: texture_cube<f32>;
@group(0) @binding(1) var nearest: sampler;
@group(0) @binding(2) var<uniform> face: Face;

@vertex
fn vs_fullscreen(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let p = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));
    return vec4<f32>(p * 2.0 - 1.0, 0.0, 1.0);
}

@fragment
fn fs_face(@builtin(position) frag: vec4<f32>) -> @location(0) vec4<f32> {
    // frag.xy is the texel's centre (x + 0.5, y + 0.5); row 0 is t = 0.
    let st = frag.xy / face.size.x * 2.0 - 1.0;
    let dir = face.axis.xyz + st.x * face.s.xyz + st.y * face.t.xyz;
    return textureSampleLevel(cube, nearest, dir, 0.0);
}
