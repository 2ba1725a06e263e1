//! naga on the CPU, for the shader tests of lucent-gpu and of the crates
//! built on it (included by path): a file validates, and a uniform struct
//! has the size and layout the Rust side writes.

use naga::valid::{Capabilities, ValidationFlags, Validator};

/// `source` parsed and validated with the default capabilities; a failure
/// panics with naga's message placed in the source.
pub fn validate(name: &str, source: &str) -> naga::Module {
    validate_with(name, source, Capabilities::default())
}

/// [`validate`] with `capabilities`.
pub fn validate_with(name: &str, source: &str, capabilities: Capabilities) -> naga::Module {
    let module =
        naga::front::wgsl::parse_str(source).unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(source)));
    Validator::new(ValidationFlags::all(), capabilities)
        .validate(&module)
        .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(source)));
    module
}

/// Struct `name`'s size and its members as `name@offset`.
pub fn struct_size(module: &naga::Module, name: &str) -> (u32, Vec<String>) {
    let ty = module.types.iter().find(|(_, t)| t.name.as_deref() == Some(name)).expect(name).1;
    match &ty.inner {
        naga::TypeInner::Struct { members, span } => {
            (*span, members.iter().map(|m| format!("{}@{}", m.name.as_deref().unwrap_or("?"), m.offset)).collect())
        }
        _ => panic!("{name} is not a struct"),
    }
}
