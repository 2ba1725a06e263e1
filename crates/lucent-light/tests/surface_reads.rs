//! What each model reads of the surface point, as its WGSL call says
//! (`Model::reads_surface`): a renderer that resolves only that (the
//! reference tracer skips a hit's tangent and texture coordinates for the
//! models that read neither) must get the same colour as one that resolves
//! everything, so the CPU twin may read no field its call does not pass.

use glam::{DVec2, DVec3, DVec4};
use lucent_light::{Model, ModelDef, ModelTextures, TextureSampler, random_inputs, wgsl::Part};

/// A texture that differs at every texture coordinate, so that a model
/// reading `uv` (through its albedo or its normal map) sees it move.
struct Ramp;

impl TextureSampler for Ramp {
    fn sample(&self, uv: DVec2) -> DVec4 {
        DVec4::new(uv.x.rem_euclid(1.0), uv.y.rem_euclid(1.0), 0.25 + 0.5 * (uv.x * uv.y).rem_euclid(1.0), 1.0)
    }

    fn dimensions(&self) -> (usize, usize) {
        (64, 64)
    }
}

/// Each model's reads, for the snapshot: `name: tangent uv uv_grad`.
fn reads() -> String {
    let flag = |m: Model, f: &'static str| if m.reads_surface(f) { f } else { "-" };
    Model::ALL
        .iter()
        .map(|&m| format!("{}: {} {} {}\n", m.name(), flag(m, "tangent"), flag(m, "uv"), flag(m, "uv_grad")))
        .collect()
}

#[test]
fn each_model_reads_of_the_surface_what_its_call_passes() {
    insta::assert_snapshot!(reads());
    let textures = ModelTextures { albedo: &Ramp, normal: &Ramp, ..ModelTextures::default() };
    let mut unread = 0;
    for input in random_inputs(300, 41, (0.0, 128.0)) {
        for model in Model::ALL {
            let mut s = input.surface;
            if !model.reads_surface("tangent") {
                s.tangent = DVec4::ZERO;
                unread += 1;
            }
            if !model.reads_surface("uv") {
                s.uv = DVec2::ZERO;
                unread += 1;
            }
            let (whole, resolved) = (
                model.shade(&input.surface, &input.material, &input.lights, &textures),
                model.shade(&s, &input.material, &input.lights, &textures),
            );
            let bits = |v: DVec3| v.to_array().map(f64::to_bits);
            assert_eq!(bits(whole), bits(resolved), "{model:?} reads a field its call does not pass: {s:?}");
        }
    }
    // Most models read neither field: the check covers them.
    assert!(unread > 300 * Model::ALL.len(), "{unread} fields left unresolved");
}

/// A call that hands `s` whole to a function reads every field; a name
/// that merely contains an `s`, or a field of another value, reads none.
#[test]
fn a_call_reads_the_fields_it_names_or_all_of_a_whole_surface() {
    fn def(call: &'static str) -> Model {
        let def: &'static ModelDef =
            Box::leak(Box::new(ModelDef::new("probe", call, &[Part::Common], |_, m, _, _| m.color)));
        Model::new(def)
    }
    let cases = [
        ("shiny(s.normal, s.position, m)", [false, false]),
        ("mine(s.normal, s.uv, m)", [false, true]),
        ("mine(s.uv_grad, m)", [false, false]),
        ("mine(s, m)", [true, true]),
        ("mine(m, s)", [true, true]),
        ("mine(s.tangent.xyz, m)", [true, false]),
        ("mine(ss.uv, s_uv, m.s, uvs, m)", [false, false]),
    ];
    for (call, [tangent, uv]) in cases {
        let m = def(call);
        assert_eq!((m.reads_surface("tangent"), m.reads_surface("uv")), (tangent, uv), "{call}");
    }
}
