// The shadow pass: depth only, from the light (the lecture's first shadow
// mapping pass), and a view of the map it draws.

struct Caster {
    // Object -> the light's clip space (Ps * Ms * model).
    light_clip: mat4x4<f32>,
}

@group(0) @binding(0) var<uniform> caster: Caster;

@vertex
fn vs_depth(@location(0) position: vec3<f32>) -> @builtin(position) vec4<f32> {
    return caster.light_clip * vec4<f32>(position, 1.0);
}

// The depth map seen as grey: the light's linear distance from near (black)
// to far (white), so the map reads the same whatever its depth precision.
struct DepthView {
    // x near, y far, z 1 for a perspective lens, w the square target's side in pixels.
    lens: vec4<f32>,
}

@group(0) @binding(0) var<uniform> depth_view: DepthView;
// Bound as plain floats: GLSL has no textureLoad of a depth texture.
@group(0) @binding(1) var depth_map: texture_2d<f32>;

@vertex
fn vs_fullscreen(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let xy = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u)) * 2.0 - 1.0;
    return vec4<f32>(xy, 0.0, 1.0);
}

@fragment
fn fs_depth_view(@builtin(position) pixel: vec4<f32>) -> @location(0) vec4<f32> {
    let size = vec2<f32>(textureDimensions(depth_map));
    let target_size = depth_view.lens.w;
    let texel = vec2<i32>(floor(pixel.xy / target_size * size));
    let d = textureLoad(depth_map, clamp(texel, vec2<i32>(0), vec2<i32>(size) - 1), 0).r;
    let near = depth_view.lens.x;
    let far = depth_view.lens.y;
    var z = near + d * (far - near);
    if (depth_view.lens.z == 1.0) {
        z = far * near / max(far - d * (far - near), 1e-30);
    }
    let grey = clamp((z - near) / (far - near), 0.0, 1.0);
    return vec4<f32>(vec3<f32>(grey), 1.0);
}

// A depth map copied bit for bit into an R32Uint target: how depths are
// read back where a depth texture cannot be copied to a buffer and float
// targets cannot be rendered to (GL).
@fragment
fn fs_copy_depth(@builtin(position) pixel: vec4<f32>) -> @location(0) vec4<u32> {
    return vec4<u32>(bitcast<u32>(textureLoad(depth_map, vec2<i32>(pixel.xy), 0).r), 0u, 0u, 1u);
}
