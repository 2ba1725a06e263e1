//! Exact Fresnel, Schlick's approximation and refraction: the textbook
//! values, the physics (total internal reflection, reciprocity, Brewster),
//! Schlick's measured error, and finite output at every degenerate input.

use lucent_light::{
    SplitMix64,
    glam::DVec3,
    optics::{FRESNEL_GRAZING_COS, fresnel_dielectric, fresnel_polarized, fresnel_schlick, refract_dir},
};
use std::fmt::Write;

/// The textbook form, through `sin_t` (as lucent-reference's tracer has it),
/// for comparison with lucent-light's `sin`-free one.
fn textbook(cos_i: f64, eta_i: f64, eta_t: f64) -> (f64, f64) {
    let sin_i = (1.0 - cos_i * cos_i).max(0.0).sqrt();
    let sin_t = eta_i / eta_t * sin_i;
    if sin_t >= 1.0 {
        return (1.0, 1.0);
    }
    let cos_t = (1.0 - sin_t * sin_t).sqrt();
    let rs = (eta_i * cos_i - eta_t * cos_t) / (eta_i * cos_i + eta_t * cos_t);
    let rp = (eta_t * cos_i - eta_i * cos_t) / (eta_t * cos_i + eta_i * cos_t);
    (rs * rs, rp * rp)
}

fn cos_deg(deg: f64) -> f64 {
    deg.to_radians().cos()
}

#[test]
fn normal_incidence_on_glass_reflects_four_percent() {
    assert!((fresnel_dielectric(1.0, 1.0, 1.5) - 0.04).abs() < 1e-15);
    // The same from inside: reflectance at normal incidence is symmetric.
    assert!((fresnel_dielectric(1.0, 1.5, 1.0) - 0.04).abs() < 1e-15);
    let p = fresnel_polarized(1.0, 1.0, 1.5);
    assert!((p.x - p.y).abs() < 1e-15, "s and p agree head on: {p}");
    // Water.
    let water = ((1.33f64 - 1.0) / 2.33).powi(2);
    assert!((fresnel_dielectric(1.0, 1.0, 1.33) - water).abs() < 1e-15);
}

#[test]
fn grazing_incidence_reflects_everything() {
    for (ei, et) in [(1.0, 1.5), (1.5, 1.0), (1.0, 1.0), (1.0, 2.4), (1.33, 1.5)] {
        assert_eq!(fresnel_dielectric(0.0, ei, et), 1.0, "{ei} -> {et}");
        assert_eq!(fresnel_dielectric(FRESNEL_GRAZING_COS / 2.0, ei, et), 1.0);
        assert_eq!(fresnel_schlick(0.0, ei, et), 1.0, "{ei} -> {et}");
        // Negative cosines are clamped to 0, i.e. grazing.
        assert_eq!(fresnel_dielectric(-0.3, ei, et), 1.0);
    }
    // Just above the grazing guard the formula takes over, continuously.
    let r = fresnel_dielectric(1e-9, 1.0, 1.5);
    assert!(r < 1.0 && r > 1.0 - 1e-7, "{r}");
    // And it approaches 1 smoothly: 89.9 degrees on glass.
    assert!(fresnel_dielectric(cos_deg(89.9), 1.0, 1.5) > 0.98);
}

#[test]
fn total_internal_reflection_above_the_critical_angle() {
    let critical = (1.0f64 / 1.5).asin().to_degrees(); // 41.81 degrees
    assert!((critical - 41.810_314_895_778_6).abs() < 1e-9);
    for k in 1..=480 {
        let deg = critical + 1e-7 + (90.0 - critical) * f64::from(k) / 480.0;
        let c = cos_deg(deg).max(0.0);
        assert_eq!(fresnel_dielectric(c, 1.5, 1.0), 1.0, "{deg} degrees inside glass");
        assert_eq!(fresnel_polarized(c, 1.5, 1.0).to_array(), [1.0, 1.0]);
        assert_eq!(fresnel_schlick(c, 1.5, 1.0), 1.0, "Schlick at {deg} degrees");
        assert!(refract_dir(DVec3::new(deg.to_radians().sin(), -c, 0.0), DVec3::Y, 1.5).is_none());
    }
    // Just below it light still gets out, and the reflectance climbs steeply to 1.
    let below = fresnel_dielectric(cos_deg(critical - 0.01), 1.5, 1.0);
    assert!(below < 1.0 && below > 0.7, "{below}");
    let five_below = fresnel_dielectric(cos_deg(critical - 5.0), 1.5, 1.0);
    assert!((0.1..0.12).contains(&five_below), "{five_below}");
    // From outside there is no critical angle.
    assert!(fresnel_dielectric(cos_deg(60.0), 1.0, 1.5) < 0.1);
}

#[test]
fn reflectance_is_reciprocal() {
    // Light that refracts from angle i into angle t reflects the same
    // fraction as light going back from t to i (Stokes).
    let mut rng = SplitMix64(7);
    for _ in 0..20_000 {
        let (n1, n2) = (rng.range(1.0, 2.5), rng.range(1.0, 2.5));
        let cos_i = rng.range(0.0, 1.0);
        // cos_t = sqrt(1 - sin_t^2), written so that it does not cancel.
        let k = (n2 - n1) * (n2 + n1) + n1 * n1 * cos_i * cos_i;
        if k <= 0.0 {
            continue;
        }
        let cos_t = k.sqrt() / n2;
        let (a, b) = (fresnel_polarized(cos_i, n1, n2), fresnel_polarized(cos_t, n2, n1));
        // 1e-10: near grazing from outside, cos_t is close to the critical
        // angle inside, where the reflectance is steep (ill-conditioned).
        assert!((a - b).abs().max_element() < 1e-10, "{n1} -> {n2} at cos {cos_i}: {a} vs {b}");
        let (sa, sb) = (fresnel_schlick(cos_i, n1, n2), fresnel_schlick(cos_t, n2, n1));
        assert!((sa - sb).abs() < 1e-10, "Schlick {n1} -> {n2} at cos {cos_i}: {sa} vs {sb}");
    }
}

#[test]
fn p_polarised_light_is_not_reflected_at_brewsters_angle() {
    for (ei, et) in [(1.0, 1.5), (1.5, 1.0), (1.0, 1.33), (1.33, 1.0), (1.0, 2.4), (1.2, 1.7)] {
        let brewster = f64::atan2(et, ei);
        let r = fresnel_polarized(brewster.cos(), ei, et);
        assert!(r.y < 1e-28, "{ei} -> {et}: R_p = {}", r.y);
        assert!(r.x > 1e-3, "{ei} -> {et}: R_s = {}", r.x);
        // Away from it, R_p is not zero.
        assert!(fresnel_polarized((brewster - 0.1).cos(), ei, et).y > 1e-5);
    }
    // Air to glass: 56.31 degrees, where R_s = 0.1479.
    let r = fresnel_polarized(f64::atan2(1.5, 1.0).cos(), 1.0, 1.5);
    assert!((r.x - 0.147_928_994).abs() < 1e-8, "{}", r.x);
}

#[test]
fn the_sin_free_form_equals_the_textbook_form() {
    let mut rng = SplitMix64(11);
    for _ in 0..50_000 {
        let (ei, et) = (rng.range(0.5, 3.0), rng.range(0.5, 3.0));
        let c = rng.range(1e-6, 1.0);
        let (rs, rp) = textbook(c, ei, et);
        let ours = fresnel_polarized(c, ei, et);
        // Near the critical angle the textbook form loses digits (its sin_t
        // cancels), so allow it some.
        assert!((ours.x - rs).abs() < 1e-9 && (ours.y - rp).abs() < 1e-9, "{ei} -> {et} at {c}: {ours} vs {rs} {rp}");
        assert!((fresnel_dielectric(c, ei, et) - 0.5 * (rs + rp)).abs() < 1e-9);
        // Only the ratio of the indices matters: exactly for a power of two.
        assert_eq!(fresnel_polarized(c, ei * 4096.0, et * 4096.0), ours);
        assert!((fresnel_polarized(c, ei * 1e5, et * 1e5) - ours).abs().max_element() < 1e-9);
    }
}

#[test]
fn schlick_is_exact_head_on_and_uses_the_transmitted_cosine_inside() {
    for n in [1.1f64, 1.33, 1.5, 1.8, 2.4] {
        let r0 = ((n - 1.0) / (n + 1.0)).powi(2);
        assert!((fresnel_schlick(1.0, 1.0, n) - r0).abs() < 1e-15);
        assert!((fresnel_schlick(1.0, n, 1.0) - r0).abs() < 1e-15);
        assert!((fresnel_schlick(1.0, 1.0, n) - fresnel_dielectric(1.0, 1.0, n)).abs() < 1e-15);
    }
    // 40 degrees inside glass (below the critical 41.8): the transmitted ray
    // leaves at asin(1.5 sin 40) = 74.6 degrees, and Schlick evaluates there.
    let cos_t = (1.0 - (1.5 * 40f64.to_radians().sin()).powi(2)).sqrt();
    let r0 = 0.04;
    let expected = r0 + (1.0 - r0) * (1.0 - cos_t).powi(5);
    assert!((fresnel_schlick(cos_deg(40.0), 1.5, 1.0) - expected).abs() < 1e-14);
    // The naive form with cos_i inside would give 0.045 at 60 degrees, where
    // all the light is reflected.
    let naive = r0 + (1.0 - r0) * (1.0 - cos_deg(60.0)).powi(5);
    assert!(naive < 0.1);
    assert_eq!(fresnel_schlick(cos_deg(60.0), 1.5, 1.0), 1.0);
}

/// `(max abs error, angle of the max in degrees, mean abs error)` of
/// Schlick against exact over 0 to 90 degrees in 0.01 degree steps.
fn schlick_error(eta_i: f64, eta_t: f64) -> (f64, f64, f64) {
    let steps = 9000;
    let (mut max, mut at, mut sum) = (0.0f64, 0.0, 0.0);
    for k in 0..=steps {
        let deg = 90.0 * f64::from(k) / f64::from(steps);
        let c = cos_deg(deg).max(0.0);
        let e = (fresnel_schlick(c, eta_i, eta_t) - fresnel_dielectric(c, eta_i, eta_t)).abs();
        if e > max {
            (max, at) = (e, deg);
        }
        sum += e;
    }
    (max, at, sum / f64::from(steps + 1))
}

#[test]
fn schlick_error_table() {
    // From outside (air into n) and from inside (n into air); inside, the
    // angles past the critical one are exact for both (1), and count in the mean.
    let mut s = String::from("    n  side     max abs err  at deg  mean abs err  critical deg\n");
    for n in [1.1, 1.33, 1.5, 1.8, 2.4] {
        let outside = schlick_error(1.0, n);
        for (side, ei, et) in [("outside", 1.0, n), ("inside ", n, 1.0)] {
            let (max, at, mean) = schlick_error(ei, et);
            // Both are reciprocal, so the worst error is the same on both
            // sides (at angles related by Snell's law), up to the grid.
            assert!((max - outside.0).abs() < 1e-4, "n = {n}: {max} inside, {} outside", outside.0);
            let critical = if ei > et { format!("{:.2}", (et / ei).asin().to_degrees()) } else { "-".into() };
            writeln!(s, "{n:>5.2}  {side}  {max:.6}     {at:>6.2}  {mean:.6}      {critical}").unwrap();
        }
    }
    println!("{s}");
    // Water: the worst error is 0.06, near 84 degrees from outside; Schlick
    // is worst for low contrast (n = 1.1: 0.21) and high (2.4: 0.07).
    let water = schlick_error(1.0, 1.33);
    assert!((0.055..0.065).contains(&water.0) && (82.0..86.0).contains(&water.1), "{water:?}");
    assert!(schlick_error(1.0, 1.1).0 > 0.2);
    insta::assert_snapshot!(s);
}

/// WGSL's builtin `refract(e1, e2, e3)`, transcribed from the WGSL
/// specification.
fn wgsl_builtin_refract(e1: DVec3, e2: DVec3, e3: f64) -> DVec3 {
    let k = 1.0 - e3 * e3 * (1.0 - e2.dot(e1) * e2.dot(e1));
    if k < 0.0 { DVec3::ZERO } else { e3 * e1 - (e3 * e2.dot(e1) + k.sqrt()) * e2 }
}

fn unit(rng: &mut SplitMix64) -> DVec3 {
    loop {
        let v = rng.vec3(1.0);
        if v.length() > 0.1 {
            return v.normalize();
        }
    }
}

#[test]
fn refract_dir_is_the_wgsl_builtin_for_unit_vectors() {
    let mut rng = SplitMix64(3);
    let (mut refracted, mut total) = (0, 0);
    for _ in 0..50_000 {
        let n = unit(&mut rng);
        let mut i = unit(&mut rng);
        if i.dot(n) > 0.0 {
            i = -i; // towards the surface
        }
        let eta = rng.range(0.3, 3.0);
        let builtin = wgsl_builtin_refract(i, n, eta);
        let k = 1.0 - eta * eta * (1.0 - i.dot(n).powi(2));
        match refract_dir(i, n, eta) {
            Some(t) => {
                assert!(k >= -1e-12, "refracted where the builtin reflects: k = {k}");
                assert!((t - builtin).length() < 1e-12, "{t} vs {builtin}");
                // Unit, on the far side, and Snell's law: sin_t = eta sin_i.
                assert!((t.length() - 1.0).abs() < 1e-12);
                assert!(t.dot(n) <= 1e-12);
                let (sin_i, sin_t) = (i.cross(n).length(), t.cross(n).length());
                assert!((sin_t - eta * sin_i).abs() < 1e-9, "{sin_t} vs {}", eta * sin_i);
                // Incident ray, normal and refracted ray are coplanar.
                assert!(i.cross(n).dot(t).abs() < 1e-12);
                refracted += 1;
            }
            None => {
                assert!(k <= 1e-12, "total internal reflection where the builtin refracts: k = {k}");
                assert!(builtin == DVec3::ZERO || k > -1e-12);
                total += 1;
            }
        }
    }
    assert!(refracted > 10_000 && total > 5_000, "{refracted} refracted, {total} reflected");
    // Head on the ray goes straight through; with eta = 1 it never bends.
    assert!((refract_dir(-DVec3::Y, DVec3::Y, 1.0 / 1.5).unwrap() + DVec3::Y).length() < 1e-15);
    let i = DVec3::new(0.6, -0.8, 0.0);
    assert!((refract_dir(i, DVec3::Y, 1.0).unwrap() - i).length() < 1e-15);
    // Vectors of any length are normalised first.
    let a = refract_dir(i * 7.0, DVec3::Y * 0.01, 1.0 / 1.33).unwrap();
    assert!((a - refract_dir(i, DVec3::Y, 1.0 / 1.33).unwrap()).length() < 1e-15);
    // 60 degrees inside glass: total internal reflection.
    assert!(refract_dir(DVec3::new(60f64.to_radians().sin(), -0.5, 0.0), DVec3::Y, 1.5).is_none());
}

const AWKWARD: [f64; 21] = [
    0.0,
    -0.0,
    1e-300,
    1e-40,
    1e-19,
    1e-18,
    1e-10,
    1e-6,
    0.5,
    1.0,
    1.5,
    -1.0,
    -1e-300,
    2.0,
    1e6,
    1e300,
    f64::MAX,
    -f64::MAX,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
];

#[test]
fn every_input_gives_a_finite_reflectance_in_zero_to_one() {
    for c in AWKWARD {
        for ei in AWKWARD {
            for et in AWKWARD {
                let p = fresnel_polarized(c, ei, et);
                let (d, s) = (fresnel_dielectric(c, ei, et), fresnel_schlick(c, ei, et));
                for (what, v) in [("R_s", p.x), ("R_p", p.y), ("exact", d), ("Schlick", s)] {
                    assert!((0.0..=1.0).contains(&v), "{what}({c}, {ei}, {et}) = {v}");
                }
            }
        }
    }
    // Indices that are not positive and finite reflect everything.
    for bad in [0.0, -1.5, f64::NAN, f64::INFINITY] {
        assert_eq!(fresnel_dielectric(0.7, bad, 1.5), 1.0);
        assert_eq!(fresnel_dielectric(0.7, 1.5, bad), 1.0);
        assert_eq!(fresnel_schlick(0.7, 1.0, bad), 1.0);
    }
    assert_eq!(fresnel_dielectric(f64::NAN, 1.0, 1.5), 1.0);
    // Matched indices: no interface, nothing reflected (except exactly at grazing).
    assert_eq!(fresnel_dielectric(0.3, 1.5, 1.5), 0.0);
    assert_eq!(fresnel_dielectric(1e-12, 1.0, 1.0), 0.0);
    // A ratio beyond 1e6 is a perfect mirror; just inside it, nearly one.
    assert_eq!(fresnel_dielectric(1.0, 1.0, 1e7), 1.0);
    assert!(fresnel_dielectric(1.0, 1.0, 1e5) > 0.9999);
}

#[test]
fn refract_dir_is_finite_or_none_for_every_input() {
    let vectors = [
        DVec3::ZERO,
        DVec3::splat(1e-300),
        DVec3::splat(1e-16),
        DVec3::new(0.0, -1.0, 0.0),
        DVec3::new(1.0, -1.0, 0.0),
        DVec3::new(1.0, 0.0, 0.0),
        DVec3::new(0.0, 1.0, 0.0),
        DVec3::new(1e300, -1e300, 1e300),
        DVec3::new(f64::MAX, f64::MAX, 0.0),
    ];
    for i in vectors {
        for n in vectors {
            for eta in AWKWARD {
                if let Some(t) = refract_dir(i, n, eta) {
                    assert!(t.is_finite(), "refract_dir({i}, {n}, {eta}) = {t}");
                    assert!((t.length() - 1.0).abs() < 1e-9, "refract_dir({i}, {n}, {eta}) = {t}");
                }
            }
        }
    }
    assert!(refract_dir(DVec3::ZERO, DVec3::Y, 1.0).is_none());
    assert!(refract_dir(-DVec3::Y, DVec3::ZERO, 1.0).is_none());
    assert!(refract_dir(-DVec3::Y, DVec3::Y, 0.0).is_none());
    assert!(refract_dir(-DVec3::Y, DVec3::Y, f64::NAN).is_none());
    // Head on, even an absurd eta passes straight through (eta^2 would overflow).
    assert_eq!(refract_dir(-DVec3::Y, DVec3::Y, 1e300), Some(-DVec3::Y));
}

#[test]
fn reference_values() {
    let mut s = String::new();
    for (ei, et) in [(1.0, 1.5), (1.5, 1.0), (1.0, 1.33), (1.33, 1.0), (1.0, 2.4)] {
        writeln!(s, "{ei} -> {et}").unwrap();
        for deg in [0.0, 30.0, 45.0, 60.0, 75.0, 85.0, 89.0] {
            let c = cos_deg(deg);
            let p = fresnel_polarized(c, ei, et);
            writeln!(
                s,
                "  {deg:>4} deg: R_s {:.9}  R_p {:.9}  exact {:.9}  schlick {:.9}",
                p.x,
                p.y,
                fresnel_dielectric(c, ei, et),
                fresnel_schlick(c, ei, et)
            )
            .unwrap();
        }
    }
    let i = DVec3::new(0.6, -0.8, 0.0);
    for eta in [1.0 / 1.5, 1.5, 1.0 / 1.33] {
        writeln!(s, "refract_dir({i}, Y, {eta:.6}) = {:?}", refract_dir(i, DVec3::Y, eta).map(|t| format!("{t:.9}")))
            .unwrap();
    }
    insta::assert_snapshot!(s);
}
