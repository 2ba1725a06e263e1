// Projector texture mapping; twin of projector.rs, which documents the
// states and the back-projection. Needs common.wgsl and diffuse.wgsl.

const PROJECTION_BEHIND: f32 = 0.0;
const PROJECTION_OUTSIDE: f32 = 1.0;
const PROJECTION_INSIDE: f32 = 2.0;

fn projective_lookup(q_in: vec4<f32>, reject_behind: bool) -> vec4<f32> {
    var q = q_in;
    if (!reject_behind && q.w < 0.0) {
        q = -q;
    }
    // w <= 0 is behind; the divide must also stay finite.
    if (!(q.w > 0.0)) {
        return vec4<f32>(0.0, 0.0, 0.0, PROJECTION_BEHIND);
    }
    let p = q.xyz / q.w;
    if (any(abs(p) > vec3<f32>(3.0e38))) {
        return vec4<f32>(0.0, 0.0, 0.0, PROJECTION_BEHIND);
    }
    let inside = all(p.xy >= vec2<f32>(0.0)) && all(p.xy <= vec2<f32>(1.0));
    return vec4<f32>(p, select(PROJECTION_OUTSIDE, PROJECTION_INSIDE, inside));
}

fn slide_color(position: vec3<f32>, slide: texture_2d<f32>, slide_sampler: sampler) -> vec3<f32> {
    if (lights.projector_flags.x == 0u) {
        return vec3<f32>(0.0);
    }
    let hit = projective_lookup(lights.projector * vec4<f32>(position, 1.0), lights.projector_flags.y == 1u);
    // Sampled everywhere (uniform control flow), kept only on the slide.
    let texel = textureSampleLevel(slide, slide_sampler, clamp(hit.xy, vec2<f32>(0.0), vec2<f32>(1.0)), 0.0).rgb;
    return select(vec3<f32>(0.0), texel, hit.w == PROJECTION_INSIDE);
}

fn projected(
    normal: vec3<f32>,
    position: vec3<f32>,
    material: Material,
    slide: texture_2d<f32>,
    slide_sampler: sampler,
) -> vec3<f32> {
    let shaded = diffuse(normal, position, material);
    let blend = clamp(material.params.x, 0.0, 1.0);
    return shaded * (1.0 - blend) + slide_color(position, slide, slide_sampler) * blend;
}
