//! The techniques' WGSL, validated by naga on the CPU: each file parses and
//! validates, its uniform struct has the size and layout the Rust side
//! writes, and each can be counted (`GpuContext::count_operations` builds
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
fn every_pipeline_shader_can_be_counted() {
    let mut s = String::new();
    for (name, source) in [("dof", DOF_WGSL), ("dof accumulate", DOF_ACCUMULATE_WGSL)] {
        let entries = lucent_gpu::counted_entry_points(source, 1).unwrap_or_else(|e| panic!("{name}: {e}"));
        writeln!(s, "{name}: {}", entries.join(", ")).unwrap();
    }
    insta::assert_snapshot!(s);
}
