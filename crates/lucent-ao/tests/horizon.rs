//! The GTAO horizon integral against closed forms, and its WGSL twins
//! against naga.

use glam::Vec3;
use lucent_ao::{DISC_PASSES_WGSL, DISC_WGSL, HORIZON_WGSL, slice_frame, slice_visibility};
use naga::valid::{Capabilities, ValidationFlags, Validator};
use std::f32::consts::PI;

/// The average over `k` slices spread evenly around `v`.
fn average(n: Vec3, v: Vec3, k: u32, horizon: impl Fn(Vec3) -> [f32; 2]) -> f32 {
    let (t, b) = v.any_orthonormal_pair();
    (0..k)
        .map(|i| {
            let phi = (i as f32 + 0.5) / k as f32 * PI;
            let d = t * phi.cos() + b * phi.sin();
            slice_visibility(&slice_frame(n, v, d), horizon(d))
        })
        .sum::<f32>()
        / k as f32
}

#[test]
fn an_open_surface_is_fully_visible_whatever_its_normal() {
    // The tangent plane alone must integrate to exactly 1 over the slices:
    // the projected-normal weighting is what makes it cosine-weighted AO.
    let v = Vec3::Z;
    for n in [Vec3::Z, Vec3::new(0.5, 0.0, 0.866), Vec3::new(0.6, 0.6, 0.53), Vec3::new(0.99, 0.0, 0.141)] {
        let n = n.normalize();
        let open = average(n, v, 4096, |_| [-1.0, -1.0]);
        assert!((open - 1.0).abs() < 2e-3, "normal {n}: {open}");
    }
}

#[test]
fn a_pit_of_constant_elevation_leaves_cos_squared_open() {
    // Looking straight down into a pit whose walls rise to elevation a in
    // every direction: the open cone has half-angle pi/2 - a, and its
    // cosine-weighted fraction is cos(a)^2.
    for a in [0.1f32, 0.4, 0.8, 1.2] {
        let c = a.sin(); // the horizon's cosine against v = n
        let got = average(Vec3::Z, Vec3::Z, 64, |_| [c, c]);
        assert!((got - a.cos().powi(2)).abs() < 1e-4, "elevation {a}: {got} vs {}", a.cos().powi(2));
    }
}

#[test]
fn degenerate_slices_count_for_nothing_and_stay_finite() {
    // A slice direction along the view vector, and a normal along the slice's axis.
    let f = slice_frame(Vec3::Z, Vec3::Z, Vec3::Z);
    assert_eq!(f.projected, 0.0);
    assert_eq!(slice_visibility(&f, [1.0, 1.0]), 0.0);
    let f = slice_frame(Vec3::Y, Vec3::Z, Vec3::X);
    assert_eq!(f.projected, 0.0);
    // Horizons outside [-1, 1] (rounding) and a normal facing away.
    let f = slice_frame(-Vec3::Z, Vec3::Z, Vec3::X);
    for h in [[2.0, 2.0], [-3.0, 0.5], [f32::MAX, -f32::MAX]] {
        let v = slice_visibility(&f, h);
        assert!(v.is_finite() && (0.0..=std::f32::consts::FRAC_PI_2).contains(&v), "{h:?}: {v}");
    }
}

fn validate(name: &str, source: &str) -> naga::Module {
    let module =
        naga::front::wgsl::parse_str(source).unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(source)));
    Validator::new(ValidationFlags::all(), Capabilities::default())
        .validate(&module)
        .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(source)));
    module
}

#[test]
fn the_wgsl_twins_validate_and_disc_node_matches_the_rust_layout() {
    validate("horizon.wgsl", HORIZON_WGSL);
    validate("disc.wgsl", DISC_WGSL);
    let module = validate("disc.wgsl + disc_passes.wgsl", &[DISC_WGSL, DISC_PASSES_WGSL].join("\n"));
    let mut s = String::new();
    for (_, ty) in module.types.iter() {
        if let naga::TypeInner::Struct { members, span } = &ty.inner {
            let name = ty.name.clone().unwrap_or_default();
            let fields: Vec<String> =
                members.iter().map(|m| format!("{} @ {}", m.name.clone().unwrap_or_default(), m.offset)).collect();
            s += &format!("struct {name} ({span} bytes): {}\n", fields.join(", "));
        }
    }
    for v in module.global_variables.iter().map(|(_, v)| v) {
        if let Some(b) = &v.binding {
            s += &format!(
                "@group({}) @binding({}) {} {:?}\n",
                b.group,
                b.binding,
                v.name.clone().unwrap_or_default(),
                v.space
            );
        }
    }
    for e in &module.entry_points {
        s += &format!("entry {} {:?} workgroup {:?}\n", e.name, e.stage, e.workgroup_size);
    }
    assert!(s.contains(&format!("struct DiscNode ({} bytes)", std::mem::size_of::<lucent_ao::DiscNode>())));
    insta::assert_snapshot!(s);
}

/// The walk's constants are the same on both sides: a `DISC_STRADDLE` or
/// `DISC_COINCIDENT` that drifted from lucent-ao's would walk the tree one
/// way on the CPU and another on the GPU, where only a GPU test would see
/// it, and only near the maximum distance.
#[test]
fn the_disc_walk_constants_are_lucent_aos() {
    let module = validate("disc.wgsl", DISC_WGSL);
    let f32_of = |name: &str| {
        let (_, c) = module
            .constants
            .iter()
            .find(|(_, c)| c.name.as_deref() == Some(name))
            .unwrap_or_else(|| panic!("no WGSL constant {name}"));
        match module.global_expressions[c.init] {
            naga::Expression::Literal(naga::Literal::F32(v)) => v,
            ref e => panic!("{name} is {e:?}, not an f32 literal"),
        }
    };
    assert_eq!(f32_of("DISC_STRADDLE"), lucent_ao::STRADDLE);
    assert_eq!(f32_of("DISC_COINCIDENT"), lucent_ao::COINCIDENT);
}
