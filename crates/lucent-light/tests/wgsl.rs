//! The WGSL twins compile with naga, and their uniform layouts match the
//! Rust structs byte for byte.

use lucent_light::{GpuLight, GpuLights, GpuMaterial, wgsl};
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

#[test]
fn each_model_file_validates_with_its_prerequisites() {
    // Each file must also stand on the files it documents as prerequisites.
    for (name, source) in [
        ("common", [wgsl::COMMON, wgsl::PRIVATE_LIGHTS].join("\n")),
        ("diffuse", [wgsl::COMMON, wgsl::PRIVATE_LIGHTS, wgsl::DIFFUSE].join("\n")),
        ("shiny", [wgsl::COMMON, wgsl::PRIVATE_LIGHTS, wgsl::DIFFUSE, wgsl::SHINY].join("\n")),
        ("classic", [wgsl::COMMON, wgsl::PRIVATE_LIGHTS, wgsl::DIFFUSE, wgsl::SHINY, wgsl::CLASSIC].join("\n")),
        ("textured", [wgsl::COMMON, wgsl::PRIVATE_LIGHTS, wgsl::DIFFUSE, wgsl::SHINY, wgsl::TEXTURED].join("\n")),
        ("kajiya_kay", [wgsl::COMMON, wgsl::PRIVATE_LIGHTS, wgsl::KAJIYA_KAY].join("\n")),
        ("all", [wgsl::all_models().as_str(), wgsl::PRIVATE_LIGHTS].join("\n")),
    ] {
        let module =
            naga::front::wgsl::parse_str(&source).unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(&source)));
        Validator::new(ValidationFlags::all(), Capabilities::default())
            .validate(&module)
            .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(&source)));
    }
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
            ("ambient".into(), 0),
            ("count".into(), 16),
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
