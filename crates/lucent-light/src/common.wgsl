// Types and numeric guards shared by every model; twin of common.rs.

const MAX_LIGHTS: u32 = 8u;
// Squared lengths at or below this normalise to zero (see common.rs).
const NORMALIZE_EPSILON: f32 = 1e-30;

// position.w = 1: point light at position.xyz (eye space).
// position.w = 0: directional light shining from direction position.xyz.
struct Light {
    position: vec4<f32>,
    color: vec4<f32>,
}

// environment: eye -> world rotation for environment-map lookups.
//
// Models never take `Lights` as a parameter: they read the module-scope
// `lights`, which the entry point declares (the forward pass's uniform, a
// probe's private copy). A by-value copy of this 672-byte struct, indexed by
// the loop counter, is a function-local array indexed dynamically: lavapipe
// spills it to memory on every fragment (3.4x the frame time), and real GPUs
// spill it to local memory. The CPU twins take `lights` as their last
// light-related argument; the signatures are otherwise the same.
struct Lights {
    // Never read, and first: `GpuLights::reserved` says why.
    reserved: vec4<u32>,
    ambient: vec4<f32>,
    count: u32,
    items: array<Light, MAX_LIGHTS>,
    environment: mat3x3<f32>,
    // The eye's world position (xyz).
    eye_world: vec4<f32>,
    // The parallax proxy box (world); proxy_min.w = 1 when there is one.
    proxy_min: vec4<f32>,
    proxy_max: vec4<f32>,
    // Where the cube map was captured (world).
    probe: vec4<f32>,
    // The slide projector: eye-space position -> (u w, v w, depth, w).
    projector: mat4x4<f32>,
    // x = 1 when there is a projector; y = 1 to reject w <= 0.
    projector_flags: vec4<u32>,
    // The shadow light's projector: eye-space position -> (u w, v w, d w, w)
    // in its depth map, and the inverse (shadow.wgsl documents the rest).
    shadow: mat4x4<f32>,
    shadow_inverse: mat4x4<f32>,
    shadow_lens: vec4<f32>,
    shadow_params: vec4<f32>,
    shadow_flags: vec4<u32>,
}

// params and options are model-specific (see each model's file).
struct Material {
    color: vec3<f32>,
    exponent: f32,
    specular: vec3<f32>,
    params: vec4<f32>,
    options: vec4<u32>,
}

// The fragment's inputs: eye-space position, interpolated normal and
// tangent (any length), texture coordinates.
struct Surface {
    position: vec3<f32>,
    normal: vec3<f32>,
    tangent: vec4<f32>,
    uv: vec2<f32>,
    // d(uv)/dx in xy, d(uv)/dy in zw: they pick the mip level.
    uv_grad: vec4<f32>,
}

fn safe_normalize(v: vec3<f32>) -> vec3<f32> {
    let len2 = dot(v, v);
    if (len2 > NORMALIZE_EPSILON) {
        return v * inverseSqrt(len2);
    }
    return vec3<f32>(0.0);
}

fn safe_pow(x: f32, e: f32) -> f32 {
    if (x <= 0.0) {
        return select(0.0, 1.0, e == 0.0);
    }
    return pow(x, e);
}

fn orthonormal_tangent(t: vec3<f32>, n: vec3<f32>) -> vec3<f32> {
    let projected = safe_normalize(t - n * dot(n, t));
    if (any(projected != vec3<f32>(0.0))) {
        return projected;
    }
    let axis = select(vec3<f32>(0.0, 1.0, 0.0), vec3<f32>(1.0, 0.0, 0.0), abs(n.x) < 0.5);
    return safe_normalize(cross(n, axis));
}

fn bounce(w: vec3<f32>, n: vec3<f32>) -> vec3<f32> {
    return 2.0 * dot(w, n) * n - w;
}

fn to_light(light: Light, p: vec3<f32>) -> vec3<f32> {
    return safe_normalize(light.position.xyz - p * light.position.w);
}
