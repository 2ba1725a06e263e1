// Shadow mapping; twin of shadow.rs, which documents the filters, the bias
// schemes and their units. Needs common.wgsl, diffuse.wgsl and projector.wgsl.

const SHADOW_FILTER_NONE: u32 = 0u;
const SHADOW_FILTER_HARDWARE: u32 = 1u;
const SHADOW_FILTER_PCF: u32 = 2u;
const SHADOW_FILTER_PCSS: u32 = 3u;
const SHADOW_FILTER_VSM: u32 = 4u;
const VSM_MIN_VARIANCE: f32 = 2e-4;
const SHADOW_BIAS_CONSTANT: u32 = 0u;
const SHADOW_BIAS_SLOPE: u32 = 1u;
const SHADOW_BIAS_NORMAL_OFFSET: u32 = 2u;
const SHADOW_BIAS_ADAPTIVE: u32 = 3u;
const SHADOW_MAX_KERNEL: u32 = 9u;
const SHADOW_PCSS_SEARCH: u32 = 5u;
const SHADOW_PCSS_MAX_SEARCH_UV: f32 = 0.125;
const SHADOWED_VISIBILITY: u32 = 1u;

// A forward pipeline is built for one shadow configuration: these
// pipeline-overridable constants fix the mode, filter, bias scheme and
// kernel, so that the compiler drops every other path. Software
// rasterisers (llvmpipe) run both sides of a branch even when the uniform
// takes one; with every filter's code in the shader, the unshadowed pass
// cost 6.6 times the bare lit pass. Left at SHADOW_DYNAMIC (the default,
// as in the compute probe) each is read from lights.shadow_flags.
const SHADOW_DYNAMIC: u32 = 4294967295u;
override SHADOW_MODE: u32 = SHADOW_DYNAMIC;
override SHADOW_METHOD: u32 = SHADOW_DYNAMIC;
override SHADOW_SCHEME: u32 = SHADOW_DYNAMIC;
override SHADOW_KERNEL: u32 = SHADOW_DYNAMIC;

fn shadow_mode() -> u32 {
    return select(SHADOW_MODE, lights.shadow_flags.x, SHADOW_MODE == SHADOW_DYNAMIC);
}

fn shadow_method() -> u32 {
    return select(SHADOW_METHOD, lights.shadow_flags.y, SHADOW_METHOD == SHADOW_DYNAMIC);
}

fn shadow_scheme() -> u32 {
    return select(SHADOW_SCHEME, lights.shadow_flags.z, SHADOW_SCHEME == SHADOW_DYNAMIC);
}

fn shadow_kernel() -> u32 {
    return select(SHADOW_KERNEL, lights.shadow_flags.w, SHADOW_KERNEL == SHADOW_DYNAMIC);
}

// lights.shadow_lens: x near, y far, z texel (world units per texel at unit
// distance, or anywhere for an orthographic lens), w 1 for perspective.
// lights.shadow_params: x bias amount, y light radius, z map size, w VSM bleed reduction.
// lights.shadow_flags: x 1 with a shadow light (2: cone only, no depth
// test), y filter, z bias scheme, w kernel.

fn shadow_depth(z: f32) -> f32 {
    let near = lights.shadow_lens.x;
    let far = lights.shadow_lens.y;
    if (lights.shadow_lens.w == 1.0) {
        if (z <= 0.0) {
            return -1.0;
        }
        return far * (z - near) / (z * (far - near));
    }
    return (z - near) / (far - near);
}

fn shadow_linear(d: f32) -> f32 {
    let near = lights.shadow_lens.x;
    let far = lights.shadow_lens.y;
    if (lights.shadow_lens.w == 1.0) {
        let denom = far - d * (far - near);
        if (denom <= 0.0) {
            return far;
        }
        return far * near / denom;
    }
    return near + d * (far - near);
}

fn shadow_moment_depth(z: f32) -> f32 {
    return (z - lights.shadow_lens.x) / (lights.shadow_lens.y - lights.shadow_lens.x);
}

fn vsm_visibility(m1: f32, m2: f32, t: f32, bleed_reduction: f32) -> f32 {
    // Not-a-number or infinite moments read as lit (x - x is 0 only for finite x).
    if (!(t - t == 0.0 && m1 - m1 == 0.0 && m2 - m2 == 0.0) || t <= m1) {
        return 1.0;
    }
    let variance = max(m2 - m1 * m1, VSM_MIN_VARIANCE);
    let d = t - m1;
    let p = variance / (variance + d * d);
    let r = clamp(bleed_reduction, 0.0, 0.99);
    return clamp((p - r) / (1.0 - r), 0.0, 1.0);
}

fn shadow_texel_world(z: f32) -> f32 {
    if (lights.shadow_lens.w == 1.0) {
        return lights.shadow_lens.z * max(z, 0.0);
    }
    return lights.shadow_lens.z;
}

// (u, v, d, 1), or w = 0 behind the light or where the divide overflows.
fn shadow_divide(q: vec4<f32>) -> vec4<f32> {
    if (!(q.w > 0.0)) {
        return vec4<f32>(0.0);
    }
    let p = q.xyz / q.w;
    if (any(abs(p) > vec3<f32>(3.0e38))) {
        return vec4<f32>(0.0);
    }
    return vec4<f32>(p, 1.0);
}

fn shadow_in_cone(position: vec3<f32>) -> bool {
    let p = shadow_divide(lights.shadow * vec4<f32>(position, 1.0));
    return p.w == 1.0 && all(p.xyz >= vec3<f32>(0.0)) && all(p.xyz <= vec3<f32>(1.0));
}

fn shadow_plane_depth(uv: vec2<f32>, p: vec3<f32>, n: vec3<f32>, fallback: f32) -> f32 {
    let ea = lights.shadow_inverse * vec4<f32>(uv, 0.0, 1.0);
    let eb = lights.shadow_inverse * vec4<f32>(uv, 1.0, 1.0);
    if (!(abs(ea.w) > 1e-30) || !(abs(eb.w) > 1e-30)) {
        return fallback;
    }
    let a = ea.xyz / ea.w;
    let along = eb.xyz / eb.w - a;
    let denom = dot(n, along);
    if (!(abs(denom) > 1e-9 * length(along))) {
        return fallback;
    }
    let hit = a + along * (dot(n, p - a) / denom);
    let q = shadow_divide(lights.shadow * vec4<f32>(hit, 1.0));
    return select(fallback, q.z, q.w == 1.0);
}

fn shadow_tap_reference(uv: vec2<f32>, p: vec3<f32>, n: vec3<f32>, d: f32, z: f32) -> f32 {
    let scheme = shadow_scheme();
    if (scheme == SHADOW_BIAS_CONSTANT) {
        return shadow_depth(z - lights.shadow_params.x);
    }
    if (scheme == SHADOW_BIAS_ADAPTIVE) {
        let plane = shadow_plane_depth(uv, p, n, d);
        return shadow_depth(shadow_linear(plane) - lights.shadow_params.x);
    }
    return d;
}

// shadow.rs's `tap`: one bilinear compare at `at`, by the hardware, or per
// texel (through `depths`) for the adaptive bias.
fn shadow_tap(
    at: vec2<f32>,
    p: vec3<f32>,
    n: vec3<f32>,
    d: f32,
    z: f32,
    map: texture_depth_2d,
    compare: sampler_comparison,
    depths: texture_2d<f32>,
) -> f32 {
    if (shadow_scheme() != SHADOW_BIAS_ADAPTIVE) {
        return textureSampleCompareLevel(map, compare, at, shadow_tap_reference(at, p, n, d, z));
    }
    let size = vec2<f32>(textureDimensions(depths));
    let q = at * size - 0.5;
    let base = floor(q);
    let f = q - base;
    let c00 = shadow_texel_compare(base, size, p, n, d, z, depths);
    let c10 = shadow_texel_compare(base + vec2<f32>(1.0, 0.0), size, p, n, d, z, depths);
    let c01 = shadow_texel_compare(base + vec2<f32>(0.0, 1.0), size, p, n, d, z, depths);
    let c11 = shadow_texel_compare(base + vec2<f32>(1.0, 1.0), size, p, n, d, z, depths);
    return mix(mix(c00, c10, f.x), mix(c01, c11, f.x), f.y);
}

// Texel `texel` (clamped to the edge) compared with its own reference depth.
fn shadow_texel_compare(
    texel: vec2<f32>,
    size: vec2<f32>,
    p: vec3<f32>,
    n: vec3<f32>,
    d: f32,
    z: f32,
    depths: texture_2d<f32>,
) -> f32 {
    let dims = vec2<i32>(size) - vec2<i32>(1);
    let stored = textureLoad(depths, clamp(vec2<i32>(texel), vec2<i32>(0), dims), 0).r;
    let reference = shadow_tap_reference((texel + 0.5) / size, p, n, d, z);
    return select(0.0, 1.0, reference <= stored);
}

fn shadow_uv_per_world(z: f32) -> f32 {
    return 1.0 / max(shadow_texel_world(z) * lights.shadow_params.z, 1e-30);
}

fn shadow_grid(
    uv: vec2<f32>,
    taps: u32,
    step: f32,
    p: vec3<f32>,
    n: vec3<f32>,
    d: f32,
    z: f32,
    map: texture_depth_2d,
    compare: sampler_comparison,
    depths: texture_2d<f32>,
) -> f32 {
    let centre = f32(taps - 1u) * 0.5;
    var sum = 0.0;
    for (var j = 0u; j < taps; j++) {
        for (var i = 0u; i < taps; i++) {
            let at = uv + (vec2<f32>(f32(i), f32(j)) - centre) * step;
            sum += shadow_tap(at, p, n, d, z, map, compare, depths);
        }
    }
    return sum / f32(taps * taps);
}

fn shadow_visibility(
    position: vec3<f32>,
    normal: vec3<f32>,
    map: texture_depth_2d,
    compare: sampler_comparison,
    depths: texture_2d<f32>,
    moments: texture_2d<f32>,
    moments_sampler: sampler,
) -> f32 {
    if (shadow_mode() != 1u) {
        return 1.0;
    }
    let n = safe_normalize(normal);
    let first = shadow_divide(lights.shadow * vec4<f32>(position, 1.0));
    if (first.w != 1.0) {
        return 1.0;
    }
    var p = position;
    var z = shadow_linear(first.z);
    var s = first;
    if (shadow_scheme() == SHADOW_BIAS_NORMAL_OFFSET) {
        p += n * (lights.shadow_params.x * shadow_texel_world(z));
        s = shadow_divide(lights.shadow * vec4<f32>(p, 1.0));
        if (s.w != 1.0) {
            return 1.0;
        }
        z = shadow_linear(s.z);
    }
    if (!(s.x >= 0.0 && s.x <= 1.0 && s.y >= 0.0 && s.y <= 1.0 && s.z <= 1.0)) {
        return 1.0;
    }
    let uv = s.xy;
    let size = lights.shadow_params.z;
    let kernel = clamp(shadow_kernel(), 1u, SHADOW_MAX_KERNEL);
    let half = f32(kernel - 1u) * 0.5;
    let method = shadow_method();
    let dims = vec2<i32>(textureDimensions(depths)) - vec2<i32>(1);
    if (method == SHADOW_FILTER_NONE) {
        let texel = min(floor(uv * size), vec2<f32>(size - 1.0));
        let centre = (texel + 0.5) / size;
        let stored = textureLoad(depths, clamp(vec2<i32>(texel), vec2<i32>(0), dims), 0).r;
        return select(0.0, 1.0, shadow_tap_reference(centre, p, n, s.z, z) <= stored);
    }
    if (method == SHADOW_FILTER_PCF) {
        return shadow_grid(uv, (kernel + 1u) / 2u, 2.0 / size, p, n, s.z, z, map, compare, depths);
    }
    if (method == SHADOW_FILTER_PCSS) {
        let near = lights.shadow_lens.x;
        let r = max(lights.shadow_params.y, 0.0);
        var search_world = r * (z - near);
        if (lights.shadow_lens.w == 1.0) {
            search_world = r * (z - near) / max(z, 1e-30);
        }
        let search = clamp(search_world * shadow_uv_per_world(max(near, 1e-30)), 0.5 / size, SHADOW_PCSS_MAX_SEARCH_UV);
        let step_half = f32(SHADOW_PCSS_SEARCH - 1u) * 0.5;
        var blockers = 0.0;
        var count = 0u;
        for (var j = 0u; j < SHADOW_PCSS_SEARCH; j++) {
            for (var i = 0u; i < SHADOW_PCSS_SEARCH; i++) {
                let at = uv + vec2<f32>(f32(i) - step_half, f32(j) - step_half) * (search / step_half);
                let texel = clamp(floor(at * size), vec2<f32>(0.0), vec2<f32>(size - 1.0));
                let stored = textureLoad(depths, clamp(vec2<i32>(texel), vec2<i32>(0), dims), 0).r;
                if (stored < shadow_tap_reference((texel + 0.5) / size, p, n, s.z, z)) {
                    blockers += shadow_linear(stored);
                    count += 1u;
                }
            }
        }
        if (count == 0u) {
            return 1.0;
        }
        let blocker = blockers / f32(count);
        var penumbra = r * max(z - blocker, 0.0);
        if (lights.shadow_lens.w == 1.0) {
            penumbra = r * max(z - blocker, 0.0) / max(blocker, 1e-30);
        }
        let radius = max(penumbra * shadow_uv_per_world(z), half / size);
        return shadow_grid(uv, kernel, select(0.0, radius / half, half > 0.0), p, n, s.z, z, map, compare, depths);
    }
    if (method == SHADOW_FILTER_VSM) {
        let m = textureSampleLevel(moments, moments_sampler, uv, 0.0);
        let bias = select(0.0, lights.shadow_params.x, shadow_scheme() == SHADOW_BIAS_CONSTANT);
        return vsm_visibility(m.x, m.y, shadow_moment_depth(z - bias), lights.shadow_params.w);
    }
    return shadow_tap(uv, p, n, s.z, z, map, compare, depths);
}

fn spot_factor(position: vec3<f32>, slide: texture_2d<f32>, slide_sampler: sampler) -> vec3<f32> {
    if (shadow_mode() == 0u) {
        return vec3<f32>(1.0);
    }
    // Sampled everywhere (uniform control flow), kept only in the cone.
    let texel = slide_color(position, slide, slide_sampler);
    let cone = select(vec3<f32>(0.0), vec3<f32>(1.0), shadow_in_cone(position));
    return cone * select(vec3<f32>(1.0), texel, lights.projector_flags.x == 1u);
}

fn shadowed(
    normal: vec3<f32>,
    position: vec3<f32>,
    material: Material,
    slide: texture_2d<f32>,
    slide_sampler: sampler,
    map: texture_depth_2d,
    compare: sampler_comparison,
    depths: texture_2d<f32>,
    moments: texture_2d<f32>,
    moments_sampler: sampler,
) -> vec3<f32> {
    let visibility = shadow_visibility(position, normal, map, compare, depths, moments, moments_sampler);
    if (material.options.x == SHADOWED_VISIBILITY) {
        return vec3<f32>(visibility);
    }
    let n = safe_normalize(normal);
    let spot = spot_factor(position, slide, slide_sampler);
    var light = lights.ambient.rgb;
    for (var i = 0u; i < min(lights.count, MAX_LIGHTS); i++) {
        let l = lights.items[i];
        var c = l.color.rgb * lambert(n, to_light(l, position));
        if (i == 0u) {
            c *= spot * visibility;
        }
        light += c;
    }
    return material.color * light;
}
