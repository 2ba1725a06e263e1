// Glass by environment mapping: reflection and refraction of the cube map
// mixed by Fresnel; twin of glass.rs, which documents the slots and that the
// back face is not traced. Needs common.wgsl, fresnel.wgsl and mirror.wgsl.
// params.x: index of refraction (viewer in air); options.x: 0 exact, 1 Schlick.

const GLASS_EXACT: u32 = 0u;
const GLASS_SCHLICK: u32 = 1u;
const GLASS_MIN_IOR: f32 = 1e-3;
const GLASS_MAX_IOR: f32 = 1e3;

fn glass_fresnel(cos_i: f32, ior: f32, method: u32) -> f32 {
    if (method == GLASS_SCHLICK) {
        return fresnel_schlick(cos_i, 1.0, ior);
    }
    return fresnel_dielectric(cos_i, 1.0, ior);
}

fn glass(
    normal: vec3<f32>,
    position: vec3<f32>,
    material: Material,
    env: texture_cube<f32>,
    env_sampler: sampler,
) -> vec3<f32> {
    let n = safe_normalize(normal);
    let v = safe_normalize(-position);
    let ior = clamp(material.params.x, GLASS_MIN_IOR, GLASS_MAX_IOR);
    let f = glass_fresnel(max(dot(n, v), 0.0), ior, material.options.x);
    let reflected = environment_sample(env, env_sampler, bounce(v, n), ENV_FRAME_WORLD);
    let t = refract_dir(-v, n, 1.0 / ior);
    var transmitted = vec3<f32>(0.0);
    if (t.w > 0.0) {
        transmitted = material.color * environment_sample(env, env_sampler, t.xyz, ENV_FRAME_WORLD);
    }
    return f * reflected + (1.0 - f) * transmitted;
}
