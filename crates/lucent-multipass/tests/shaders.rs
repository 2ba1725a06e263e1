//! The techniques' WGSL, validated by naga on the CPU: each file parses and
//! validates, its uniform structs have the size and layout the Rust side
//! writes (with the bindings in a snapshot), and each can be counted (`GpuContext::count_operations` builds
//! them so). The snapshot lists the entry points that count and those
//! whose depth test is forced early.

use lucent_multipass::dof::{DOF_ACCUMULATE_WGSL, DOF_WGSL, DofUniforms};
use std::fmt::Write as _;

#[path = "../../lucent-gpu/tests/wgsl_check/mod.rs"]
mod wgsl_check;
use wgsl_check::{struct_size, validate};

#[test]
fn the_depth_of_field_uniforms_are_what_the_rust_side_writes() {
    let (size, members) = struct_size(&validate("dof", DOF_WGSL), "Dof");
    assert_eq!((size as usize, members.len()), (std::mem::size_of::<DofUniforms>(), 3), "{members:?}");
    validate("dof accumulate", DOF_ACCUMULATE_WGSL);
}

#[test]
fn the_ao_shaders_validate_and_match_their_rust_structs() {
    use lucent_multipass::ao::{AoScreen, DiscUniforms, GBUFFER_WGSL, ao_element_wgsl, ao_screen_wgsl};
    let mut s = String::new();
    for (name, source) in
        [("gbuffer", GBUFFER_WGSL.to_string()), ("ao screen", ao_screen_wgsl()), ("ao elements", ao_element_wgsl())]
    {
        let module = validate(name, &source);
        let entries: Vec<String> = module.entry_points.iter().map(|e| format!("{:?} {}", e.stage, e.name)).collect();
        writeln!(s, "{name}: {}", entries.join(", ")).unwrap();
        for (_, v) in module.global_variables.iter() {
            if let Some(b) = &v.binding {
                writeln!(s, "  @group({}) @binding({}) {}", b.group, b.binding, v.name.as_deref().unwrap_or("?"))
                    .unwrap();
            }
        }
    }
    let screen = validate("ao screen", &ao_screen_wgsl());
    let (size, members) = struct_size(&screen, "AoScreen");
    assert_eq!(size as usize, std::mem::size_of::<AoScreen>());
    writeln!(s, "struct AoScreen (size {size}): {}", members.join(", ")).unwrap();
    let (size, members) = struct_size(&screen, "DiscParams");
    assert_eq!(size as usize, std::mem::size_of::<DiscUniforms>());
    writeln!(s, "struct DiscParams (size {size}): {}", members.join(", ")).unwrap();
    let gbuffer = validate("gbuffer", GBUFFER_WGSL);
    let (size, members) = struct_size(&gbuffer, "GObject");
    writeln!(s, "struct GObject (size {size}): {}", members.join(", ")).unwrap();
    insta::assert_snapshot!(s);
}

/// The multisampled present pass: the G-buffer's module and its own
/// fragment entry point, its uniforms as the Rust side writes them, its two
/// bindings after the objects' group, and it can be counted (at group 2).
#[test]
fn the_multisampled_ao_present_validates_and_matches_its_uniforms() {
    use lucent_multipass::ao::{AoPresent, ao_present_wgsl};
    let module = validate("ao present", &ao_present_wgsl());
    let entries: Vec<&str> = module.entry_points.iter().map(|e| e.name.as_str()).collect();
    assert_eq!(entries, ["vs_gbuffer", "fs_gbuffer", "fs_present_msaa"]);
    let (size, members) = struct_size(&module, "AoPresent");
    assert_eq!((size as usize, members.len()), (std::mem::size_of::<AoPresent>(), 1), "{members:?}");
    let mut bindings: Vec<(u32, u32, String)> = module
        .global_variables
        .iter()
        .filter_map(|(_, v)| v.binding.as_ref().map(|b| (b.group, b.binding, v.name.clone().unwrap_or_default())))
        .collect();
    bindings.sort();
    let expected = [(0, 0, "object"), (1, 0, "present"), (1, 1, "present_ao")];
    assert_eq!(bindings, expected.map(|(g, b, n)| (g, b, n.to_string())));
    lucent_gpu::counted_entry_points(&ao_present_wgsl(), 2).unwrap();
}

#[test]
fn every_pipeline_shader_can_be_counted() {
    let mut s = String::new();
    use lucent_multipass::ao::{GBUFFER_WGSL, ao_element_wgsl, ao_screen_wgsl};
    let shaders = [
        ("dof", DOF_WGSL.to_string(), 1),
        ("dof accumulate", DOF_ACCUMULATE_WGSL.to_string(), 1),
        ("gbuffer", GBUFFER_WGSL.to_string(), 1),
        ("ao screen", ao_screen_wgsl(), 2),
        ("ao elements", ao_element_wgsl(), 1),
        ("shadow", lucent_multipass::shadow::SHADOW_WGSL.to_string(), 1),
    ];
    for (name, source, group) in &shaders {
        let entries = lucent_gpu::counted_entry_points(source, *group).unwrap_or_else(|e| panic!("{name}: {e}"));
        writeln!(s, "{name}: {}", entries.join(", ")).unwrap();
    }
    insta::assert_snapshot!(s);
}

#[test]
fn the_cube_face_readback_shader_validates_and_matches_its_uniforms() {
    let module = validate("cube face readback", lucent_multipass::reflection::CUBE_FACE_WGSL);
    let (size, members) = struct_size(&module, "Face");
    // capture.rs writes four vec4s: axis, s, t and the size.
    assert_eq!((size, members.len()), (64, 4), "{members:?}");
    let entries: Vec<&str> = module.entry_points.iter().map(|e| e.name.as_str()).collect();
    assert_eq!(entries, ["vs_fullscreen", "fs_face"]);
}
