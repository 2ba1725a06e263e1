// The multisampled present pass of ambient occlusion, appended to
// gbuffer.wgsl (its objects, `vs_gbuffer` and `facing_normal`): the scene's
// objects drawn again at several samples a pixel and lit as fs_present in
// ao.wgsl lights the G-buffer, by the AO image the single-sample passes
// made. Coverage and depth are tested per sample, the shading runs once a
// pixel, so the silhouettes are smoothed by the resolve and the inside of
// each surface is shaded as the single-sample image is.

struct AoPresent {
    // background colour, linear; w: 1 to show the AO alone
    sky: vec4<f32>,
}

@group(1) @binding(0) var<uniform> present: AoPresent;
// AO in r, the view depth of the surface it was computed for in g (0 where
// no surface is), one texel a pixel.
@group(1) @binding(1) var present_ao: texture_2d<f32>;

// The AO at pixel `px` for a surface at view depth `depth`. Inside a
// surface the pixel's own texel is that surface's. At a silhouette the
// pixel's centre may have seen another surface (or none) than this
// fragment's, so the texel of its 3x3 neighbourhood nearest in depth is
// taken: the AO of this surface one pixel away.
fn present_ao_at(px: vec2<i32>, depth: f32) -> f32 {
    let own = textureLoad(present_ao, px, 0);
    if abs(own.y - depth) <= 0.05 * depth {
        return own.x;
    }
    let last = vec2<i32>(textureDimensions(present_ao)) - vec2<i32>(1);
    var best = own;
    for (var y = -1; y <= 1; y += 1) {
        for (var x = -1; x <= 1; x += 1) {
            let t = textureLoad(present_ao, clamp(px + vec2<i32>(x, y), vec2<i32>(0), last), 0);
            if abs(t.y - depth) < abs(best.y - depth) {
                best = t;
            }
        }
    }
    return best.x;
}

// `x` rounded to the nearest half float (10 bits of mantissa; below the
// smallest normal one, steps of 2^-24), as an Rgba16Float target stores it.
// By hand: pack2x16float needs a capability downlevel devices lack.
fn round_to_half(x: f32) -> f32 {
    let a = abs(x);
    if a < 6.103515625e-5 {
        return round(x * 16777216.0) / 16777216.0;
    }
    let step = exp2(floor(log2(a)) - 10.0);
    return round(x / step) * step;
}

@fragment
fn fs_present_msaa(in: GVarying, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    // The normal and the albedo rounded as the G-buffer stores them
    // (half floats, 8-bit unorm), so that inside the silhouettes the pixels
    // are lit as the single-sample present pass lights them.
    let f = facing_normal(in, front);
    let n = vec3<f32>(round_to_half(f.x), round_to_half(f.y), round_to_half(f.z));
    let albedo = round(clamp(object.albedo.xyz, vec3<f32>(0.0), vec3<f32>(1.0)) * 255.0) / 255.0;
    let ao = present_ao_at(vec2<i32>(in.clip.xy), -in.view_position.z);
    if present.sky.w == 1.0 {
        return vec4<f32>(vec3<f32>(ao), 1.0);
    }
    // Ambient light that reaches the point, plus a little headlight to show
    // shape: fs_present's lighting.
    let headlight = max(dot(n, normalize(-in.view_position)), 0.0);
    return vec4<f32>(albedo * (0.85 * ao + 0.15 * headlight), 1.0);
}
