// The full-screen passes of ambient occlusion, appended to lucent-ao's
// disc.wgsl and horizon.wgsl: Bunnell's per-pixel gather from the disc
// tree, GTAO's horizon search over the geometry pass, its denoise, and the
// present pass (the image, or the AO alone).

struct AoScreen {
    // Never read, and first: lucent-light's `GpuLights::reserved` says why.
    reserved: vec4<u32>,
    world_from_view: mat4x4<f32>,
    view_from_clip: mat4x4<f32>,
    // pixels per unit of view-space length at distance 1, width, height, max distance
    lens: vec4<f32>,
    // slices, steps per side, largest search radius in pixels, view (0 image, 1 AO only)
    gtao: vec4<f32>,
    // the per-pixel gather's walk and weights
    disc: DiscParams,
    // background colour, then whether the input was denoised (unused here)
    sky: vec4<f32>,
}

@group(1) @binding(0) var<uniform> screen: AoScreen;
@group(1) @binding(1) var g_depth: texture_2d<f32>;
@group(1) @binding(2) var g_normal: texture_2d<f32>;
@group(1) @binding(3) var g_albedo: texture_2d<f32>;
@group(1) @binding(4) var ao_input: texture_2d<f32>;

const AO_PI: f32 = 3.14159265358979;

@vertex
fn vs_fullscreen(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let uv = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));
    return vec4<f32>(uv * 2.0 - 1.0, 0.0, 1.0);
}

// The view-space position the geometry pass drew at pixel `px` (its centre),
// w = 1; all zero where the background shows (depth cleared to 1).
fn view_position(px: vec2<i32>) -> vec4<f32> {
    let depth = textureLoad(g_depth, px, 0).x;
    if depth >= 1.0 {
        return vec4<f32>(0.0);
    }
    let uv = (vec2<f32>(px) + 0.5) / vec2<f32>(screen.lens.y, screen.lens.z);
    let h = screen.view_from_clip * vec4<f32>(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0, depth, 1.0);
    return vec4<f32>(h.xyz / h.w, 1.0);
}

// What every AO target holds: the AO in r and the view depth in g (the
// denoise's edge test), 1 and 0 where no surface is.
fn ao_texel(ao: f32, depth: f32) -> vec4<f32> {
    return vec4<f32>(ao, depth, 0.0, 1.0);
}

@fragment
fn fs_disc_pixel(@builtin(position) frag: vec4<f32>) -> @location(0) vec4<f32> {
    let px = vec2<i32>(frag.xy);
    let g = view_position(px);
    if g.w == 0.0 {
        return ao_texel(1.0, 0.0);
    }
    let p = (screen.world_from_view * vec4<f32>(g.xyz, 1.0)).xyz;
    let n_view = textureLoad(g_normal, px, 0).xyz;
    let n = normalize((screen.world_from_view * vec4<f32>(n_view, 0.0)).xyz);
    return ao_texel(disc_ambient(disc_gather(p, n, DISC_NO_LEAF, screen.disc)), -g.z);
}

// The AO interpolated from the vertices, which the geometry pass kept in
// the normal's w.
@fragment
fn fs_vertex_ao(@builtin(position) frag: vec4<f32>) -> @location(0) vec4<f32> {
    let px = vec2<i32>(frag.xy);
    let g = view_position(px);
    if g.w == 0.0 {
        return ao_texel(1.0, 0.0);
    }
    return ao_texel(textureLoad(g_normal, px, 0).w, -g.z);
}

// A 4x4 ordered-dither value in [0, 1): neighbours differ as much as
// possible, so the 4x4 denoise averages every rotation once.
fn bayer4(px: vec2<i32>) -> f32 {
    let x = u32(px.x) & 3u;
    let y = u32(px.y) & 3u;
    var b = array<u32, 16>(0u, 8u, 2u, 10u, 12u, 4u, 14u, 6u, 3u, 11u, 1u, 9u, 15u, 7u, 13u, 5u);
    return (f32(b[y * 4u + x]) + 0.5) / 16.0;
}

@fragment
fn fs_gtao(@builtin(position) frag: vec4<f32>) -> @location(0) vec4<f32> {
    let px = vec2<i32>(frag.xy);
    let g = view_position(px);
    if g.w == 0.0 {
        return ao_texel(1.0, 0.0);
    }
    let p = g.xyz;
    let n = textureLoad(g_normal, px, 0).xyz;
    let v = normalize(-p);
    let size = vec2<f32>(screen.lens.y, screen.lens.z);
    let max_distance = screen.lens.w;
    let slices = u32(screen.gtao.x);
    let steps = u32(screen.gtao.y);
    // The maximum distance as seen at this depth, in pixels.
    let radius = min(max_distance * screen.lens.x / max(-p.z, 1e-6), screen.gtao.z);
    let noise = bayer4(px);
    let jitter = fract(noise * 5.0 + 0.25);
    var sum = 0.0;
    for (var s = 0u; s < slices; s += 1u) {
        let phi = (f32(s) + noise) / f32(slices) * AO_PI;
        let dir = vec2<f32>(cos(phi), sin(phi));
        // Screen y grows downwards, view y upwards.
        let frame = slice_frame(n, v, vec3<f32>(dir.x, -dir.y, 0.0));
        var horizon = frame.low_cos;
        for (var t = 0u; t < steps; t += 1u) {
            let reach = max((f32(t) + jitter) / f32(steps) * radius, f32(t) + 1.0);
            for (var side = 0u; side < 2u; side += 1u) {
                let side_sign = select(-1.0, 1.0, side == 0u);
                let at = frag.xy + side_sign * dir * reach;
                // Off screen there is nothing to find: the horizon stays
                // where it is, so the edge reads as open.
                if any(at < vec2<f32>(0.0)) || any(at >= size) {
                    continue;
                }
                let q = view_position(vec2<i32>(at));
                let delta = q.xyz - p;
                let d2 = dot(delta, delta);
                if q.w == 0.0 || d2 < 1e-12 || d2 > max_distance * max_distance {
                    continue;
                }
                let c = dot(delta, v) * inverseSqrt(d2);
                if side == 0u {
                    horizon.x = max(horizon.x, c);
                } else {
                    horizon.y = max(horizon.y, c);
                }
            }
        }
        sum += slice_visibility(frame, horizon);
    }
    return ao_texel(clamp(sum / f32(max(slices, 1u)), 0.0, 1.0), -p.z);
}

// The denoise: a 4x4 average of the raw AO (one of each noise value),
// leaving out neighbours on another surface (depth off by more than 5%, or
// a normal more than about 45 degrees away).
@fragment
fn fs_denoise(@builtin(position) frag: vec4<f32>) -> @location(0) vec4<f32> {
    let px = vec2<i32>(frag.xy);
    let centre = textureLoad(ao_input, px, 0);
    if centre.y == 0.0 {
        return centre;
    }
    let n = textureLoad(g_normal, px, 0).xyz;
    let last = vec2<i32>(i32(screen.lens.y) - 1, i32(screen.lens.z) - 1);
    var sum = 0.0;
    var weight = 0.0;
    for (var y = -2; y <= 1; y += 1) {
        for (var x = -2; x <= 1; x += 1) {
            let q = clamp(px + vec2<i32>(x, y), vec2<i32>(0), last);
            let a = textureLoad(ao_input, q, 0);
            let nq = textureLoad(g_normal, q, 0).xyz;
            let same = a.y > 0.0 && abs(a.y - centre.y) <= 0.05 * centre.y && dot(n, nq) > 0.7;
            let w = select(0.0, 1.0, same);
            sum += w * a.x;
            weight += w;
        }
    }
    return ao_texel(sum / max(weight, 1.0), centre.y);
}

@fragment
fn fs_present(@builtin(position) frag: vec4<f32>) -> @location(0) vec4<f32> {
    let px = vec2<i32>(frag.xy);
    let ao = textureLoad(ao_input, px, 0).x;
    let g = view_position(px);
    if screen.gtao.w == 1.0 {
        return vec4<f32>(vec3<f32>(ao), 1.0);
    }
    if g.w == 0.0 {
        return vec4<f32>(screen.sky.xyz, 1.0);
    }
    // Ambient light that reaches the point, plus a little headlight to show shape.
    let n = textureLoad(g_normal, px, 0).xyz;
    let headlight = max(dot(n, normalize(-g.xyz)), 0.0);
    let albedo = textureLoad(g_albedo, px, 0).xyz;
    return vec4<f32>(albedo * (0.85 * ao + 0.15 * headlight), 1.0);
}
