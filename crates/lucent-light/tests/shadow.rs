//! The shadow lookup's CPU half at its edges: depth conversions that
//! invert, Chebyshev's bound and its guards, the receiver plane seen edge
//! on, and lookups at points the map cannot answer for (behind the light,
//! off the map, not numbers), which must be lit and finite.

use lucent_light::glam::{DMat4, DVec2, DVec3, DVec4};
use lucent_light::{
    Light, Lights, ShadowBiasKind, ShadowFilterKind, ShadowLens, ShadowLookup, ShadowMaps,
    shadow::{
        ConstantDepth, FAR_MOMENTS, VSM_MIN_VARIANCE, shadow_depth, shadow_linear, shadow_moment_depth,
        shadow_plane_depth, shadow_visibility, vsm_visibility,
    },
};
use std::fmt::Write;

const LENS: ShadowLens = ShadowLens { perspective: true, near: 0.5, far: 20.0, texel: 2.0 / 1024.0 };

/// A light at the eye looking down -z with a 90-degree square frustum.
fn lookup(filter: ShadowFilterKind, scheme: ShadowBiasKind) -> ShadowLookup {
    // wgpu's perspective (depth 0 at near, 1 at far) for a 90-degree square lens.
    let (n, f) = (LENS.near, LENS.far);
    let projection = DMat4::from_cols(
        DVec4::new(1.0, 0.0, 0.0, 0.0),
        DVec4::new(0.0, 1.0, 0.0, 0.0),
        DVec4::new(0.0, 0.0, f / (n - f), -1.0),
        DVec4::new(0.0, 0.0, n * f / (n - f), 0.0),
    );
    let remap = DMat4::from_cols(
        DVec4::new(0.5, 0.0, 0.0, 0.0),
        DVec4::new(0.0, -0.5, 0.0, 0.0),
        DVec4::new(0.0, 0.0, 1.0, 0.0),
        DVec4::new(0.5, 0.5, 0.0, 1.0),
    );
    let eye_to_shadow = remap * projection;
    ShadowLookup {
        eye_to_shadow,
        shadow_to_eye: eye_to_shadow.inverse(),
        lens: LENS,
        size: 1024,
        filter,
        kernel: 3,
        scheme,
        bias: 0.01,
        light_radius: 0.2,
        depth_test: true,
        bleed_reduction: 0.2,
    }
}

#[test]
fn depth_conversions_invert_and_hit_the_planes() {
    for lens in [LENS, ShadowLens { perspective: false, ..LENS }] {
        assert!(shadow_depth(&lens, lens.near).abs() < 1e-12);
        assert!((shadow_depth(&lens, lens.far) - 1.0).abs() < 1e-12);
        for z in [0.6, 1.0, 3.0, 19.0] {
            assert!((shadow_linear(&lens, shadow_depth(&lens, z)) - z).abs() < 1e-9 * z, "{lens:?} at {z}");
        }
        assert!(shadow_moment_depth(&lens, lens.near).abs() < 1e-12);
        assert!((shadow_moment_depth(&lens, lens.far) - 1.0).abs() < 1e-12);
    }
    // Behind a perspective light there is no depth.
    assert_eq!(shadow_depth(&LENS, 0.0), -1.0);
}

#[test]
fn chebyshev_bound_values_and_guards() {
    let mut s = String::new();
    for (m1, m2, t, r) in [
        (0.5, 0.25, 0.4, 0.0),
        (0.5, 0.25, 0.5, 0.0),
        (0.5, 0.25, 0.52, 0.0),
        (0.5, 0.26, 0.6, 0.0),
        (0.5, 0.26, 0.6, 0.2),
        (0.3, 0.1, 0.9, 0.5),
        (0.5, 0.25, 1.0, 0.99),
        (0.5, 0.25, 1.0, 5.0),
        (f64::NAN, 0.25, 0.6, 0.0),
        (0.5, f64::INFINITY, 0.6, 0.0),
        (0.5, 0.25, f64::NAN, 0.0),
    ] {
        let v = vsm_visibility(m1, m2, t, r);
        assert!(v.is_finite() && (0.0..=1.0).contains(&v), "{m1} {m2} {t} {r}: {v}");
        writeln!(s, "m1 {m1} m2 {m2} t {t} reduction {r}: {v:.6}").unwrap();
    }
    // The variance floor: a flat receiver (m2 = m1^2) just behind the mean is
    // not shadowed by rounding.
    let just_behind = vsm_visibility(0.5, 0.25, 0.5 + VSM_MIN_VARIANCE.sqrt() * 0.1, 0.0);
    assert!(just_behind > 0.98, "{just_behind}");
    insta::assert_snapshot!(s);
}

#[test]
fn the_receiver_plane_seen_edge_on_falls_back() {
    let shadow = lookup(ShadowFilterKind::Pcf, ShadowBiasKind::Adaptive);
    let p = DVec3::new(0.0, 0.0, -5.0);
    // A plane facing the light: its depth at the centre is the point's.
    let facing = shadow_plane_depth(&shadow, DVec2::splat(0.5), p, DVec3::Z, -7.0);
    assert!((facing - shadow_depth(&LENS, 5.0)).abs() < 1e-9, "{facing}");
    // A plane containing the light's central ray: no intersection, the fallback.
    assert_eq!(shadow_plane_depth(&shadow, DVec2::splat(0.5), p, DVec3::X, -7.0), -7.0);
}

#[test]
fn points_the_map_cannot_answer_for_are_lit_and_finite() {
    let map = ConstantDepth(0.0); // a caster at the near plane everywhere
    let maps = ShadowMaps { depth: &map, moments: &FAR_MOMENTS };
    for filter in [ShadowFilterKind::Pcf, ShadowFilterKind::Pcss, ShadowFilterKind::Vsm] {
        for scheme in [ShadowBiasKind::Constant, ShadowBiasKind::Adaptive] {
            let mut lights = Lights::new(DVec3::ZERO, vec![Light::point(DVec3::ZERO, DVec3::ONE)]).unwrap();
            lights.shadow = Some(lookup(filter, scheme));
            let v = |p: DVec3, n: DVec3| shadow_visibility(p, n, &lights, &maps);
            // In front, on the map: shadowed by the near caster (not VSM,
            // whose far moments say nothing is there).
            let inside = v(DVec3::new(0.0, 0.0, -5.0), DVec3::Z);
            assert!(filter == ShadowFilterKind::Vsm || inside < 0.01, "{filter:?} {scheme:?}: {inside}");
            for (p, n) in [
                (DVec3::new(0.0, 0.0, 5.0), DVec3::Z),     // behind the light
                (DVec3::new(50.0, 0.0, -5.0), DVec3::Z),   // off the map
                (DVec3::new(0.0, 0.0, -40.0), DVec3::Z),   // beyond far
                (DVec3::ZERO, DVec3::Z),                   // at the light
                (DVec3::new(0.0, 0.0, -5.0), DVec3::ZERO), // no normal
                (DVec3::splat(f64::NAN), DVec3::Z),        // not a number
                (DVec3::new(0.0, 0.0, f64::INFINITY), DVec3::Z),
            ] {
                let lit = v(p, n);
                assert!(lit.is_finite() && (0.0..=1.0).contains(&lit), "{filter:?} {scheme:?} {p} {n}: {lit}");
                if p.z > 0.0 || p.x > 10.0 || p.z < -30.0 || p.is_nan() || p.z.is_infinite() {
                    assert_eq!(lit, 1.0, "{filter:?} {scheme:?} {p}: the map does not cover it, yet {lit}");
                }
            }
        }
    }
}
