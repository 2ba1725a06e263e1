//! Every composed shader validates with naga, and the forward pass's
//! uniform layout matches the Rust struct (CPU only).

use lucent_gpu::shader::{FORWARD, MODELS, PROBE, compose};
use lucent_gpu::{ModelSample, ObjectUniforms};
use std::fmt::Write;

mod wgsl_check;
use wgsl_check::{struct_size, validate};

#[test]
fn every_shader_validates_for_every_model() {
    let mut s = String::new();
    for model in MODELS {
        for (entry_name, entry) in [("forward", FORWARD), ("probe", PROBE)] {
            let module = validate(&format!("{entry_name} / {model:?}"), &compose(model, entry));
            let entries: Vec<String> =
                module.entry_points.iter().map(|e| format!("{:?} {}", e.stage, e.name)).collect();
            writeln!(s, "{entry_name} with {model:?}: {}", entries.join(", ")).unwrap();
        }
    }
    let forward = validate("forward", &compose(MODELS[0], FORWARD));
    let (size, members) = struct_size(&forward, "Object");
    assert_eq!(size as usize, std::mem::size_of::<ObjectUniforms>());
    writeln!(s, "struct Object (size {size}): {}", members.join(", ")).unwrap();
    let probe = validate("probe", &compose(MODELS[0], PROBE));
    let (size, members) = struct_size(&probe, "Sample");
    assert_eq!(size as usize, std::mem::size_of::<ModelSample>());
    writeln!(s, "struct Sample (size {size}): {}", members.join(", ")).unwrap();
    insta::assert_snapshot!(s);
}

#[test]
fn backend_names_are_checked() {
    use lucent_gpu::{AdapterRequest, parse_backends, wgpu::Backends};
    assert_eq!(parse_backends("vulkan").unwrap(), Backends::VULKAN);
    assert_eq!(parse_backends("GL").unwrap(), Backends::GL);
    assert_eq!(parse_backends("vk, gles").unwrap(), Backends::VULKAN | Backends::GL);
    let errors: Vec<String> = ["vulkn", "", " , "].iter().map(|b| parse_backends(b).unwrap_err().to_string()).collect();
    insta::assert_snapshot!(errors.join("\n"));
    assert!(AdapterRequest::default().with_backend("dx11").is_err());
}

/// Every shader lucent-gpu builds a pipeline from can be counted
/// (`GpuContext::count_operations` builds them so): the counted source
/// validates, and each fragment and compute entry point flushes its totals
/// into the group after the pipeline's own. The snapshot lists, per shader,
/// the entry points that count and those whose depth test is forced early.
#[test]
fn every_pipeline_shader_can_be_counted() {
    let mut shaders: Vec<(String, String, u32)> = lucent_gpu::shader::MODELS
        .iter()
        .map(|&model| (format!("forward / {model:?}"), compose(model, FORWARD), 3))
        .collect();
    shaders.extend([("depth readback".to_string(), lucent_gpu::DEPTH_READBACK_WGSL.to_string(), 1)]);
    let mut s = String::new();
    for (name, source, group) in &shaders {
        let entries = lucent_gpu::counted_entry_points(source, *group).unwrap_or_else(|e| panic!("{name}: {e}"));
        if !name.starts_with("forward") || name.ends_with("Diffuse") {
            writeln!(s, "{name}: {}", entries.join(", ")).unwrap();
        }
    }
    insta::assert_snapshot!(s);
}
