//! The WGSL twins compile with naga, and their uniform layouts match the
//! Rust structs byte for byte.

use lucent_light::wgsl::Part;
use lucent_light::{CustomModel, GpuLight, GpuLights, GpuMaterial, Model, wgsl};
use naga::{
    TypeInner,
    valid::{Capabilities, ValidationFlags, Validator},
};
use std::fmt::Write;

fn module() -> naga::Module {
    let source = [wgsl::all_models().as_str(), wgsl::PRIVATE_LIGHTS].join("\n");
    let module = naga::front::wgsl::parse_str(&source).unwrap_or_else(|e| panic!("{}", e.emit_to_string(&source)));
    Validator::new(ValidationFlags::all(), Capabilities::default())
        .validate(&module)
        .unwrap_or_else(|e| panic!("{}", e.emit_to_string(&source)));
    module
}

fn struct_layout(module: &naga::Module, name: &str) -> (u32, Vec<(String, u32)>) {
    let ty = module
        .types
        .iter()
        .find(|(_, t)| t.name.as_deref() == Some(name))
        .unwrap_or_else(|| panic!("no struct {name}"))
        .1;
    match &ty.inner {
        TypeInner::Struct { members, span } => {
            (*span, members.iter().map(|m| (m.name.clone().unwrap_or_default(), m.offset)).collect())
        }
        other => panic!("{name} is {other:?}"),
    }
}

fn validates(source: &str) -> Result<naga::Module, String> {
    let module = naga::front::wgsl::parse_str(source).map_err(|e| e.emit_to_string(source))?;
    Validator::new(ValidationFlags::all(), Capabilities::default())
        .validate(&module)
        .map_err(|e| e.emit_to_string(source))?;
    Ok(module)
}

/// The parts in `parts` and their closure, without `left_out`, in order.
fn closure_without(parts: &[Part], left_out: Option<Part>) -> Vec<Part> {
    let mut wanted = Vec::new();
    let mut stack = parts.to_vec();
    while let Some(p) = stack.pop() {
        if Some(p) != left_out && !wanted.contains(&p) {
            wanted.push(p);
            stack.extend_from_slice(p.needs());
        }
    }
    Part::ALL.into_iter().filter(|p| wanted.contains(p)).collect()
}

fn text(parts: &[Part]) -> String {
    let mut s: Vec<&str> = parts.iter().map(|p| p.source()).collect();
    s.push(wgsl::PRIVATE_LIGHTS);
    s.join("\n")
}

#[test]
fn each_part_validates_with_what_it_needs_and_not_without() {
    let mut checked = 0;
    for part in Part::ALL {
        let source = wgsl::assemble(&[part]);
        validates(&[source.as_str(), wgsl::PRIVATE_LIGHTS].join("\n")).unwrap_or_else(|e| panic!("{part:?}: {e}"));
        // Each need that nothing else brings in must be needed: the part
        // without it does not compile.
        for &need in part.needs() {
            let without = closure_without(&[part], Some(need));
            if part != Part::Cie && !without.contains(&need) && need != Part::Common {
                assert!(
                    validates(&text(&without)).is_err(),
                    "{part:?} compiles without {need:?}, which it says it needs"
                );
                checked += 1;
            }
        }
    }
    // Shiny, Classic, Textured, NormalMapped, ThinFilm, Film, Glass and
    // Dispersion (twice each where two needs are their own).
    assert!(checked >= 10, "only {checked} needs were checked");
    validates(&[wgsl::all_models().as_str(), wgsl::PRIVATE_LIGHTS].join("\n")).unwrap();
}

#[test]
fn a_model_compiles_only_the_parts_it_needs() {
    let all = wgsl::all_models().lines().count();
    let mut table = String::new();
    for model in Model::ALL {
        let source = model.wgsl();
        validates(&[source.as_str(), wgsl::PRIVATE_LIGHTS].join("\n")).unwrap_or_else(|e| panic!("{model:?}: {e}"));
        writeln!(table, "{model:?}: {} of {all} lines", source.lines().count()).unwrap();
    }
    assert!(!Model::Diffuse.wgsl().contains("fn shiny("));
    assert!(Model::Diffuse.wgsl().lines().count() * 3 < all);
    insta::assert_snapshot!(table);
}

#[test]
fn a_custom_model_brings_its_own_wgsl_after_the_parts_it_names() {
    static HALF: CustomModel = CustomModel {
        name: "half_lambert",
        wgsl: "fn half_lambert(n: vec3<f32>, p: vec3<f32>, m: Material) -> vec3<f32> {\n    \
               return m.color * (0.5 + 0.5 * dot(safe_normalize(n), safe_normalize(-p)));\n}",
        call: "half_lambert(s.normal, s.position, m)",
        needs: &[Part::Common],
        shade: |_, m, _, _| m.color * 0.5,
        uses_texture: false,
        uses_environment: false,
    };
    let model = Model::Custom(&HALF);
    let source = model.wgsl();
    assert!(source.ends_with(HALF.wgsl) && source.starts_with(wgsl::COMMON), "{source}");
    validates(&[source.as_str(), wgsl::PRIVATE_LIGHTS].join("\n")).unwrap();
    assert_eq!(model.wgsl_call(), HALF.call);
    assert_eq!(model.name(), "half_lambert");
    assert!(!model.uses_texture() && !model.uses_environment());
    // Without the part it names, its WGSL does not compile.
    assert!(validates(&[HALF.wgsl, wgsl::PRIVATE_LIGHTS].join("\n")).is_err());
}

#[test]
fn uniform_layouts_match_the_rust_structs() {
    let m = module();
    let (size, members) = struct_layout(&m, "Light");
    assert_eq!(size as usize, std::mem::size_of::<GpuLight>());
    assert_eq!(members, [("position".into(), 0), ("color".into(), 16)]);
    let (size, members) = struct_layout(&m, "Lights");
    assert_eq!(size as usize, std::mem::size_of::<GpuLights>());
    assert_eq!(
        members,
        [
            ("reserved".into(), 0),
            ("ambient".into(), 16),
            ("count".into(), 32),
            ("items".into(), std::mem::offset_of!(GpuLights, items) as u32),
            ("environment".into(), std::mem::offset_of!(GpuLights, environment) as u32),
            ("eye_world".into(), std::mem::offset_of!(GpuLights, eye_world) as u32),
            ("proxy_min".into(), std::mem::offset_of!(GpuLights, proxy_min) as u32),
            ("proxy_max".into(), std::mem::offset_of!(GpuLights, proxy_max) as u32),
            ("probe".into(), std::mem::offset_of!(GpuLights, probe) as u32),
            ("projector".into(), std::mem::offset_of!(GpuLights, projector) as u32),
            ("projector_flags".into(), std::mem::offset_of!(GpuLights, projector_flags) as u32),
            ("shadow".into(), std::mem::offset_of!(GpuLights, shadow) as u32),
            ("shadow_inverse".into(), std::mem::offset_of!(GpuLights, shadow_inverse) as u32),
            ("shadow_lens".into(), std::mem::offset_of!(GpuLights, shadow_lens) as u32),
            ("shadow_params".into(), std::mem::offset_of!(GpuLights, shadow_params) as u32),
            ("shadow_flags".into(), std::mem::offset_of!(GpuLights, shadow_flags) as u32),
        ]
    );
    let (size, members) = struct_layout(&m, "Material");
    assert_eq!(size as usize, std::mem::size_of::<GpuMaterial>());
    assert_eq!(
        members,
        [
            ("color".into(), std::mem::offset_of!(GpuMaterial, color) as u32),
            ("exponent".into(), std::mem::offset_of!(GpuMaterial, exponent) as u32),
            ("specular".into(), std::mem::offset_of!(GpuMaterial, specular) as u32),
            ("params".into(), std::mem::offset_of!(GpuMaterial, params) as u32),
            ("options".into(), std::mem::offset_of!(GpuMaterial, options) as u32),
        ]
    );
}

#[test]
fn shader_reflection() {
    let m = module();
    let mut s = String::new();
    for name in ["Light", "Lights", "Material", "Surface"] {
        let (size, members) = struct_layout(&m, name);
        let fields: Vec<String> = members.iter().map(|(n, o)| format!("{n}@{o}")).collect();
        writeln!(s, "struct {name} (size {size}): {}", fields.join(", ")).unwrap();
    }
    for (_, f) in m.functions.iter() {
        let args: Vec<String> = f.arguments.iter().map(|a| a.name.clone().unwrap_or_default()).collect();
        writeln!(s, "fn {}({})", f.name.as_deref().unwrap_or("?"), args.join(", ")).unwrap();
    }
    insta::assert_snapshot!(s);
}
