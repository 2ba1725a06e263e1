// The shadow pass: depth only, from the light (the lecture's first shadow
// mapping pass), and a view of the map it draws.

struct Caster {
    // Object -> the light's clip space (Ps * Ms * model).
    light_clip: mat4x4<f32>,
    // x near, y far, z 1 for a perspective lens.
    lens: vec4<f32>,
}

@group(0) @binding(0) var<uniform> caster: Caster;

@vertex
fn vs_depth(@location(0) position: vec3<f32>) -> @builtin(position) vec4<f32> {
    return caster.light_clip * vec4<f32>(position, 1.0);
}

// Only on a counting context (GpuContext::count_operations): the depth-only
// pass's fragment stage, so that the fragments it rasterises are counted.
// It writes nothing; the depth is the rasteriser's either way.
@fragment
fn fs_depth_only() {}

struct MomentsOut {
    @builtin(position) clip: vec4<f32>,
    // lucent-light's shadow_moment_depth: linear from near (0) to far (1).
    @location(0) depth: f32,
}

@vertex
fn vs_moments(@location(0) position: vec3<f32>) -> MomentsOut {
    var out: MomentsOut;
    out.clip = caster.light_clip * vec4<f32>(position, 1.0);
    // Perspective: w is the distance along the light's axis; orthographic:
    // z is already linear in it.
    let z = select(caster.lens.x + out.clip.z * (caster.lens.y - caster.lens.x), out.clip.w, caster.lens.z == 1.0);
    out.depth = (z - caster.lens.x) / (caster.lens.y - caster.lens.x);
    return out;
}

// VSM's moments (z, z^2), the second widened by the depth's slope across
// the texel (Lauritzen's bias), so that a sloped receiver does not shadow
// itself once the moments are filtered.
@fragment
fn fs_moments(in: MomentsOut) -> @location(0) vec4<f32> {
    let z = in.depth;
    let dx = dpdx(z);
    let dy = dpdy(z);
    return vec4<f32>(z, z * z + 0.25 * (dx * dx + dy * dy), 0.0, 1.0);
}

// A box blur of 2 r + 1 texels along one axis: the prefilter of VSM's
// moments, run once along x and once along y.
struct Blur {
    // xy the axis (1, 0) or (0, 1), z the radius r in texels.
    step: vec4<f32>,
}

@group(0) @binding(0) var<uniform> blur: Blur;
@group(0) @binding(1) var blur_source: texture_2d<f32>;

@fragment
fn fs_blur(@builtin(position) pixel: vec4<f32>) -> @location(0) vec4<f32> {
    let r = i32(blur.step.z);
    let axis = vec2<i32>(blur.step.xy);
    let last = vec2<i32>(textureDimensions(blur_source)) - 1;
    var sum = vec4<f32>(0.0);
    for (var k = -r; k <= r; k++) {
        sum += textureLoad(blur_source, clamp(vec2<i32>(pixel.xy) + axis * k, vec2<i32>(0), last), 0);
    }
    return sum / f32(2 * r + 1);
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
