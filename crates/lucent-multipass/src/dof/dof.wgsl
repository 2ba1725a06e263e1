// Depth of field after the scene pass: the circle of confusion from the
// depth buffer (twin of lucent-scene's thin_lens.rs), and the filters that
// blur by it. Every pass is a full-screen triangle.

struct Dof {
    // x coc scale (ThinLens::coc_scale), y focus distance, z the largest
    // radius gathered (pixels), w the camera's near plane.
    lens: vec4<f32>,
    // x the camera's far plane, y samples (gather), z 1 / N (accumulation
    // weight), w the view: 0 the image, 1 distance, 2 blurriness.
    options: vec4<f32>,
    // xy the blur's axis (original), zw source texels per output pixel (gather).
    axis: vec4<f32>,
}

@group(0) @binding(0) var<uniform> dof: Dof;
// The colour (rgb) with the signed circle of confusion in alpha after the
// coc pass; the scene's colour before it.
@group(0) @binding(1) var source: texture_2d<f32>;
// The scene's depth buffer, read as floats (and the sharp image, for the
// original's composite).
@group(0) @binding(2) var depth_buffer: texture_2d<f32>;
@group(0) @binding(3) var sharp: texture_2d<f32>;
@group(0) @binding(4) var linear_sampler: sampler;

@vertex
fn vs_fullscreen(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let xy = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u)) * 2.0 - 1.0;
    return vec4<f32>(xy, 0.0, 1.0);
}

fn circle_of_confusion(scale: f32, focus: f32, depth: f32) -> f32 {
    if (!(depth > 0.0)) {
        return 0.0;
    }
    return scale * abs(depth - focus) / depth;
}

// Eye depth (distance along the view axis) of wgpu depth d for the
// camera's near and far planes; lucent_math::perspective_wgpu inverted.
fn eye_depth(d: f32) -> f32 {
    let near = dof.lens.w;
    let far = dof.options.x;
    return far * near / max(far - d * (far - near), 1e-30);
}

fn texel(t: texture_2d<f32>, p: vec2<i32>) -> vec4<f32> {
    return textureLoad(t, clamp(p, vec2<i32>(0), vec2<i32>(textureDimensions(t)) - 1), 0);
}

// The blurriness next to the colour: rgb, and the circle of confusion in
// pixels, negative in front of the focal plane (the near field spreads
// over what is behind it; the far field must not).
@fragment
fn fs_coc(@builtin(position) pixel: vec4<f32>) -> @location(0) vec4<f32> {
    let p = vec2<i32>(pixel.xy);
    let z = eye_depth(texel(depth_buffer, p).r);
    let c = min(circle_of_confusion(dof.lens.x, dof.lens.y, z), dof.lens.z);
    return vec4<f32>(texel(source, p).rgb, select(c, -c, z < dof.lens.y));
}

// The original's filter: a box blur of the largest radius along one axis,
// the same everywhere; the composite then mixes it in by blurriness.
@fragment
fn fs_blur(@builtin(position) pixel: vec4<f32>) -> @location(0) vec4<f32> {
    let r = i32(dof.lens.z);
    let axis = vec2<i32>(dof.axis.xy);
    var sum = vec4<f32>(0.0);
    for (var k = -r; k <= r; k++) {
        sum += texel(source, vec2<i32>(pixel.xy) + axis * k);
    }
    return sum / f32(2 * r + 1);
}

@fragment
fn fs_composite(@builtin(position) pixel: vec4<f32>) -> @location(0) vec4<f32> {
    let s = texel(sharp, vec2<i32>(pixel.xy));
    let b = texel(source, vec2<i32>(pixel.xy));
    let blurriness = clamp(abs(s.a) / max(dof.lens.z, 1e-6), 0.0, 1.0);
    return vec4<f32>(mix(s.rgb, b.rgb, blurriness), 1.0);
}

// Scatter as gather: every sample on a golden-angle spiral out to the
// largest radius counts where its own disc covers this pixel. A sample in
// front (more negative, or nearer) spreads with its own circle; one behind
// the pixel spreads only as far as the pixel's own circle, so a sharp
// foreground keeps its edge over a blurred background. Each sample stands
// for the 1 / density pixels around it and spreads its light over its
// disc, so it weighs `1 / max(density * pi c^2, 1)`: a blurred foreground
// then covers half of a sharp pixel at its disc's edge, as it does through
// a real lens, instead of being outvoted by the pixel itself.
fn gather_weight(coc: f32, count: u32) -> f32 {
    let density_area = f32(count) * coc * coc / max(dof.lens.z * dof.lens.z, 1e-6);
    return 1.0 / max(density_area, 1.0);
}

@fragment
fn fs_gather(@builtin(position) pixel: vec4<f32>) -> @location(0) vec4<f32> {
    // Source texels per output pixel: 1, or 2 at half resolution.
    let scale = dof.axis.zw;
    let here = texel(source, vec2<i32>(pixel.xy * scale));
    let here_coc = abs(here.a);
    let count = u32(dof.options.y);
    let own = gather_weight(here_coc, count);
    var sum = vec4<f32>(here.rgb * own, own);
    for (var i = 1u; i < count; i++) {
        let t = (f32(i) + 0.5) / f32(count);
        let radius = sqrt(t) * dof.lens.z;
        let angle = f32(i) * 2.39996323;
        let offset = vec2<f32>(cos(angle), sin(angle)) * radius;
        let s = texel(source, vec2<i32>(pixel.xy * scale + offset));
        let s_coc = abs(s.a);
        // In front of the pixel (or both near-field): its own circle.
        // Behind: no farther than the pixel's own circle.
        let reach = select(min(s_coc, here_coc), s_coc, s.a < here.a);
        // Coverage of the pixel by the sample's disc, softened over a pixel;
        // nothing at all from a sharp sample, so a pinhole is exact.
        let w = select(0.0, clamp(reach - radius + 0.5, 0.0, 1.0), reach > 0.0) * gather_weight(s_coc, count);
        sum += vec4<f32>(s.rgb * w, w);
    }
    return vec4<f32>(sum.rgb / sum.a, here.a);
}

// Half resolution back to full: the blurred colour, bilinearly.
@fragment
fn fs_upsample(@builtin(position) pixel: vec4<f32>) -> @location(0) vec4<f32> {
    let uv = pixel.xy / vec2<f32>(textureDimensions(sharp));
    return vec4<f32>(textureSampleLevel(source, linear_sampler, uv, 0.0).rgb, 1.0);
}

// One pinhole frame of the accumulation, weighted 1 / N, added by blending.
@fragment
fn fs_accumulate(@builtin(position) pixel: vec4<f32>) -> @location(0) vec4<f32> {
    return vec4<f32>(texel(source, vec2<i32>(pixel.xy)).rgb * dof.options.z, dof.options.z);
}

// The result to the screen, or a debug view: distance (near black, far
// white) or blurriness (the circle over the largest radius).
@fragment
fn fs_present(@builtin(position) pixel: vec4<f32>) -> @location(0) vec4<f32> {
    let p = vec2<i32>(pixel.xy);
    let view = u32(dof.options.w);
    if (view == 1u) {
        let z = eye_depth(texel(depth_buffer, p).r);
        return vec4<f32>(vec3<f32>(clamp((z - dof.lens.w) / (dof.options.x - dof.lens.w), 0.0, 1.0)), 1.0);
    }
    if (view == 2u) {
        return vec4<f32>(vec3<f32>(clamp(abs(texel(sharp, p).a) / max(dof.lens.z, 1e-6), 0.0, 1.0)), 1.0);
    }
    return vec4<f32>(texel(source, p).rgb, 1.0);
}
