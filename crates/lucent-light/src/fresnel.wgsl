// Fresnel reflectance of smooth dielectrics (exact and Schlick's) and Snell
// refraction; twin of fresnel.rs, which documents the formulas and guards.
// Needs common.wgsl (safe_normalize).

// Cosines below this are grazing: every reflectance is 1 there.
const FRESNEL_GRAZING_COS: f32 = 1e-18;
// Index ratios below this (or above its inverse) reflect everything.
const FRESNEL_MIN_INDEX_RATIO: f32 = 1e-6;

// The indices divided by the larger of them (xy), and z = 1 where they are
// usable, 0 where the reflectance is 1 (an index <= 0, or too large a ratio).
fn fresnel_scaled_indices(eta_i: f32, eta_t: f32) -> vec3<f32> {
    if (!(eta_i > 0.0 && eta_t > 0.0)) {
        return vec3<f32>(1.0, 1.0, 0.0);
    }
    let m = max(eta_i, eta_t);
    let a = eta_i / m;
    let b = eta_t / m;
    return vec3<f32>(a, b, select(0.0, 1.0, min(a, b) >= FRESNEL_MIN_INDEX_RATIO));
}

fn fresnel_polarized(cos_i: f32, eta_i: f32, eta_t: f32) -> vec2<f32> {
    let c = clamp(cos_i, 0.0, 1.0);
    let ab = fresnel_scaled_indices(eta_i, eta_t);
    if (ab.z == 0.0 || c < FRESNEL_GRAZING_COS) {
        return vec2<f32>(1.0);
    }
    let a = ab.x;
    let b = ab.y;
    let k = (b - a) * (b + a) + a * a * c * c;
    if (k <= 0.0) {
        return vec2<f32>(1.0);
    }
    let q = sqrt(k);
    let rs = (a * c - q) / (a * c + q);
    let rp = (b * b * c - a * q) / (b * b * c + a * q);
    return vec2<f32>(rs * rs, rp * rp);
}

fn fresnel_dielectric(cos_i: f32, eta_i: f32, eta_t: f32) -> f32 {
    let r = fresnel_polarized(cos_i, eta_i, eta_t);
    return clamp(0.5 * (r.x + r.y), 0.0, 1.0);
}

// Schlick with the cosine on the less dense side: cos_t coming out of the
// denser medium, and 1 past its critical angle.
fn fresnel_schlick(cos_i: f32, eta_i: f32, eta_t: f32) -> f32 {
    let c = clamp(cos_i, 0.0, 1.0);
    let ab = fresnel_scaled_indices(eta_i, eta_t);
    if (ab.z == 0.0) {
        return 1.0;
    }
    let a = ab.x;
    let b = ab.y;
    let r0 = (a - b) / (a + b);
    let r00 = r0 * r0;
    var cos_rare = c;
    if (a > b) {
        let k = (b - a) * (b + a) + a * a * c * c;
        if (k <= 0.0) {
            return 1.0;
        }
        cos_rare = min(sqrt(k) / b, 1.0);
    }
    let x = 1.0 - cos_rare;
    let x2 = x * x;
    return clamp(r00 + (1.0 - r00) * (x2 * x2 * x), 0.0, 1.0);
}

// WGSL's refract(i, n, eta) with i towards the surface and n on its side,
// both normalised first, written so that eta only scales the tangential part.
// xyz: the refracted direction; w: 1, or 0 (and xyz = 0) under total internal
// reflection, for a zero i or n, or for eta <= 0.
fn refract_dir(i: vec3<f32>, n: vec3<f32>, eta: f32) -> vec4<f32> {
    let e1 = safe_normalize(i);
    let e2 = safe_normalize(n);
    if (dot(e1, e1) == 0.0 || dot(e2, e2) == 0.0 || !(eta > 0.0)) {
        return vec4<f32>(0.0);
    }
    let d = dot(e2, e1);
    let t = e1 - d * e2;
    let s = eta * length(t);
    let k = 1.0 - s * s;
    if (k < 0.0) {
        return vec4<f32>(0.0);
    }
    return vec4<f32>(eta * t - sqrt(k) * e2, 1.0);
}
