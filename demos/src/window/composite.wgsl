// The overlay's cached image laid over the frame: one texel per pixel,
// premultiplied alpha over what the demo drew (the pass's blend state),
// only inside the scissor rectangle that holds the overlay.

@group(0) @binding(0) var overlay: texture_2d<f32>;

@vertex
fn vs_fullscreen(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let uv = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));
    return vec4<f32>(uv * 2.0 - 1.0, 0.0, 1.0);
}

@fragment
fn fs_composite(@builtin(position) p: vec4<f32>) -> @location(0) vec4<f32> {
    return textureLoad(overlay, vec2<i32>(p.xy), 0);
}
