// Chromatic dispersion by environment mapping: refraction with an index per
// wavelength, for three wavelengths (one per channel) or N weighted by the
// CIE functions, mixed with the reflection by (1 - n.v)^p; twin of
// dispersion.rs, which documents the slots and units. Needs common.wgsl,
// fresnel.wgsl, cie.wgsl and mirror.wgsl.
// params.xyz: per-channel eta = n_outside / n_inside; params.w: Fresnel power;
// options.x: 0 per channel, 1 spectral; options.y: wavelength count.

const DISPERSION_RGB: u32 = 0u;
const DISPERSION_SPECTRAL: u32 = 1u;
const DISPERSION_MAX_SAMPLES: u32 = 128u;
const DISPERSION_RGB_WAVELENGTHS_NM: vec3<f32> = vec3<f32>(650.0, 510.0, 475.0);
const DISPERSION_MIN_ETA: f32 = 1e-3;
const DISPERSION_MAX_ETA: f32 = 1e3;

// (A, B) of n(lambda) = A + B / lambda^2, lambda in micrometres.
fn dispersion_cauchy(eta: vec3<f32>) -> vec2<f32> {
    let e = clamp(eta, vec3<f32>(DISPERSION_MIN_ETA), vec3<f32>(DISPERSION_MAX_ETA));
    let n = vec3<f32>(1.0) / e;
    let l = DISPERSION_RGB_WAVELENGTHS_NM;
    let x = vec3<f32>(1e6) / (l * l);
    let mx = (x.x + x.y + x.z) / 3.0;
    let mn = (n.x + n.y + n.z) / 3.0;
    let dx = x - vec3<f32>(mx);
    let b = dot(dx, n - vec3<f32>(mn)) / dot(dx, dx);
    return vec2<f32>(mn - b * mx, b);
}

fn dispersion_eta(lambda_nm: f32, cauchy: vec2<f32>) -> f32 {
    let l = max(lambda_nm, 1.0) * 1e-3;
    let n = cauchy.x + cauchy.y / (l * l);
    return clamp(1.0 / max(n, 1.0 / DISPERSION_MAX_ETA), DISPERSION_MIN_ETA, DISPERSION_MAX_ETA);
}

fn dispersion_ray(v: vec3<f32>, n: vec3<f32>, eta: f32) -> vec3<f32> {
    let t = refract_dir(-v, n, eta);
    if (t.w > 0.0) {
        return t.xyz;
    }
    return bounce(v, n);
}

fn dispersion_refracted(
    v: vec3<f32>,
    n: vec3<f32>,
    material: Material,
    env: texture_cube<f32>,
    env_sampler: sampler,
) -> vec3<f32> {
    let eta = clamp(material.params.xyz, vec3<f32>(DISPERSION_MIN_ETA), vec3<f32>(DISPERSION_MAX_ETA));
    if (material.options.x != DISPERSION_SPECTRAL) {
        let r = environment_sample(env, env_sampler, dispersion_ray(v, n, eta.x), ENV_FRAME_WORLD).x;
        let g = environment_sample(env, env_sampler, dispersion_ray(v, n, eta.y), ENV_FRAME_WORLD).y;
        let b = environment_sample(env, env_sampler, dispersion_ray(v, n, eta.z), ENV_FRAME_WORLD).z;
        return vec3<f32>(r, g, b);
    }
    let count = clamp(material.options.y, 1u, DISPERSION_MAX_SAMPLES);
    let cauchy = dispersion_cauchy(eta);
    var xr = vec3<f32>(0.0);
    var xg = vec3<f32>(0.0);
    var xb = vec3<f32>(0.0);
    var white = vec3<f32>(0.0);
    for (var k = 0u; k < count; k++) {
        let lambda = spectral_wavelength(k, count);
        let cmf = cie_cmf(lambda);
        let dir = dispersion_ray(v, n, dispersion_eta(lambda, cauchy));
        let c = environment_sample(env, env_sampler, dir, ENV_FRAME_WORLD);
        xr += c.x * cmf;
        xg += c.y * cmf;
        xb += c.z * cmf;
        white += cmf;
    }
    let rgb = vec3<f32>(
        xyz_to_srgb_white_balanced(xr, white).x,
        xyz_to_srgb_white_balanced(xg, white).y,
        xyz_to_srgb_white_balanced(xb, white).z,
    );
    return max(rgb, vec3<f32>(0.0));
}

fn dispersion(
    normal: vec3<f32>,
    position: vec3<f32>,
    material: Material,
    env: texture_cube<f32>,
    env_sampler: sampler,
) -> vec3<f32> {
    let n = safe_normalize(normal);
    let v = safe_normalize(-position);
    let cos = clamp(dot(n, v), 0.0, 1.0);
    let f = clamp(safe_pow(1.0 - cos, max(material.params.w, 0.0)), 0.0, 1.0);
    let reflected = environment_sample(env, env_sampler, bounce(v, n), ENV_FRAME_WORLD);
    let refracted = material.color * dispersion_refracted(v, n, material, env, env_sampler);
    return refracted * (1.0 - f) + reflected * f;
}
