//! The window's own WGSL validates with naga and binds what the window
//! binds (CPU only).
#![cfg(feature = "window")]

#[test]
fn the_overlay_composite_validates_and_reads_one_texture() {
    let source = lucent_demos::COMPOSITE_WGSL;
    let module = naga::front::wgsl::parse_str(source).unwrap_or_else(|e| panic!("{}", e.emit_to_string(source)));
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::default())
        .validate(&module)
        .unwrap_or_else(|e| panic!("{}", e.emit_to_string(source)));
    let entries: Vec<String> = module.entry_points.iter().map(|e| format!("{:?} {}", e.stage, e.name)).collect();
    let bindings: Vec<String> = module
        .global_variables
        .iter()
        .filter_map(|(_, g)| {
            let b = g.binding.as_ref()?;
            Some(format!("@group({}) @binding({}) {}", b.group, b.binding, g.name.as_deref().unwrap_or("?")))
        })
        .collect();
    insta::assert_snapshot!(format!("entry points: {}\nbindings: {}", entries.join(", "), bindings.join(", ")));
}
