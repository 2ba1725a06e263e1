// Thin-film interference: the Airy reflectance of one film on a substrate, in
// air, and three ways of turning it into colour; twin of thin_film.rs, which
// documents the formulas and guards. Needs cie.wgsl.

const THIN_FILM_GRAZING_COS: f32 = 1e-5;
const THIN_FILM_MAX_INDEX: f32 = 10.0;
const THIN_FILM_MAX_THICKNESS_NM: f32 = 1e7;
const THIN_FILM_MAX_SAMPLES: u32 = 128u;
const THIN_FILM_RGB_WAVELENGTHS_NM: vec3<f32> = vec3<f32>(650.0, 510.0, 475.0);
const THIN_FILM_LOOKUP_EPSILON: f32 = 1e-6;
const THIN_FILM_TAU: f32 = 6.283185307179586;

fn thin_film_clamp_index(n: f32) -> f32 {
    return select(1.0, min(n, THIN_FILM_MAX_INDEX), n >= 1.0);
}

fn thin_film_clamp_thickness(d: f32) -> f32 {
    return select(0.0, min(d, THIN_FILM_MAX_THICKNESS_NM), d > 0.0);
}

// |(r12 + r23 e^(i delta)) / (1 + r12 r23 e^(i delta))|^2 as sums of squares.
fn thin_film_airy(r12: f32, r23: f32, cos_delta: f32, sin_delta: f32) -> f32 {
    let x = r12 * r23;
    let nr = r12 + r23 * cos_delta;
    let ni = r23 * sin_delta;
    let dr = 1.0 + x * cos_delta;
    let di = x * sin_delta;
    return (nr * nr + ni * ni) / max(dr * dr + di * di, 1e-30);
}

fn thin_film_reflectance(cos_i: f32, thickness_nm: f32, n_film: f32, n_substrate: f32, lambda_nm: f32) -> f32 {
    let c = clamp(cos_i, 0.0, 1.0);
    if (!(c >= THIN_FILM_GRAZING_COS)) {
        return 1.0;
    }
    let n2 = thin_film_clamp_index(n_film);
    let n3 = thin_film_clamp_index(n_substrate);
    let d = thin_film_clamp_thickness(thickness_nm);
    let lambda = select(1.0, lambda_nm, lambda_nm > 1.0);
    let n2s = n2 * n2;
    let n3s = n3 * n3;
    let q2 = sqrt((n2 - 1.0) * (n2 + 1.0) + c * c);
    let q3 = sqrt((n3 - 1.0) * (n3 + 1.0) + c * c);
    // The path difference in wavelengths, and the phase reduced to [-pi, pi).
    let t = 2.0 * d * q2 / lambda;
    let delta = THIN_FILM_TAU * (fract(t + 0.5) - 0.5);
    let cos_delta = cos(delta);
    let sin_delta = sin(delta);
    let s = thin_film_airy((c - q2) / (c + q2), (q2 - q3) / (q2 + q3), cos_delta, sin_delta);
    let p = thin_film_airy(
        (n2s * c - q2) / (n2s * c + q2),
        (n3s * q2 - n2s * q3) / (n3s * q2 + n2s * q3),
        cos_delta,
        sin_delta,
    );
    return clamp(0.5 * (s + p), 0.0, 1.0);
}

fn thin_film_rgb(cos_i: f32, thickness_nm: f32, n_film: f32, n_substrate: f32) -> vec3<f32> {
    let l = THIN_FILM_RGB_WAVELENGTHS_NM;
    return vec3<f32>(
        thin_film_reflectance(cos_i, thickness_nm, n_film, n_substrate, l.x),
        thin_film_reflectance(cos_i, thickness_nm, n_film, n_substrate, l.y),
        thin_film_reflectance(cos_i, thickness_nm, n_film, n_substrate, l.z),
    );
}

fn thin_film_spectral(cos_i: f32, thickness_nm: f32, n_film: f32, n_substrate: f32, n_samples: u32) -> vec3<f32> {
    let n = clamp(n_samples, 1u, THIN_FILM_MAX_SAMPLES);
    var xyz = vec3<f32>(0.0);
    var white = vec3<f32>(0.0);
    for (var k = 0u; k < n; k++) {
        let lambda = spectral_wavelength(k, n);
        let cmf = cie_cmf(lambda);
        xyz += thin_film_reflectance(cos_i, thickness_nm, n_film, n_substrate, lambda) * cmf;
        white += cmf;
    }
    return xyz_to_srgb_white_balanced(xyz, white);
}

// The original method: a width x 1 fringe texture (fringe_texture in
// thin_film.rs; filterable, e.g. Rgba16Float) read at the view depth
// thickness / n.v with a linear, clamp-to-edge sampler.
fn thin_film_texture_lookup(
    tex: texture_2d<f32>,
    samp: sampler,
    thickness_nm: f32,
    n_dot_v: f32,
    max_view_depth_nm: f32,
) -> vec3<f32> {
    let w = f32(textureDimensions(tex).x);
    let last = max(w - 1.0, 0.0);
    let d = thin_film_clamp_thickness(thickness_nm);
    let nv = select(THIN_FILM_LOOKUP_EPSILON, min(n_dot_v, 1.0), n_dot_v > THIN_FILM_LOOKUP_EPSILON);
    let max_depth = select(THIN_FILM_LOOKUP_EPSILON, max_view_depth_nm, max_view_depth_nm > THIN_FILM_LOOKUP_EPSILON);
    let x = clamp(d / (nv * max_depth) * last, 0.0, last);
    return textureSampleLevel(tex, samp, vec2<f32>((x + 0.5) / max(w, 1.0), 0.5), 0.0).rgb;
}
