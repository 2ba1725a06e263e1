//! A guard on how the WGSL models read their inputs, walked on naga's IR.
//!
//! A model that takes the 480-byte `Lights` by value and indexes
//! `lights.items[i]` with its loop counter makes every backend copy the
//! struct into function memory and index that copy: lavapipe spilled it on
//! every fragment (the shiny frame at 1024x1024 took 3.4 times as long), and
//! real GPUs spill such arrays to local memory. The models read the
//! module-scope uniform in place instead; this test keeps it so, for the
//! built-in models and for any model added to `all_models`.

use lucent_light::wgsl;
use naga::proc::Layouter;
use naga::valid::{Capabilities, FunctionInfo, ValidationFlags, Validator};
use naga::{AddressSpace, Expression, Function, Handle, Module, TypeInner};

/// The largest struct or array a function may take by value. The models'
/// own inputs are `Surface` (80 bytes) and `Material` (64 bytes); `Lights`
/// (480 bytes) and anything holding an array of lights is over it.
const MAX_PARAMETER_BYTES: u32 = 128;

/// How the render passes declare the lights (lucent-gpu's forward pass).
const UNIFORM_LIGHTS: &str = "@group(0) @binding(1) var<uniform> lights: Lights;";

/// Every by-value parameter over [`MAX_PARAMETER_BYTES`] and every array
/// indexed dynamically anywhere but in place in a uniform, storage or
/// workgroup variable, as `"function: what"`.
fn violations(source: &str) -> (usize, Vec<String>) {
    let module = naga::front::wgsl::parse_str(source).unwrap_or_else(|e| panic!("{}", e.emit_to_string(source)));
    let info = Validator::new(ValidationFlags::all(), Capabilities::default())
        .validate(&module)
        .unwrap_or_else(|e| panic!("{}", e.emit_to_string(source)));
    let mut layouter = Layouter::default();
    layouter.update(module.to_ctx()).expect("layouts");
    let mut found = Vec::new();
    let mut checked = 0;
    let functions = module.functions.iter().map(|(h, f)| (f, &info[h]));
    let entries = module.entry_points.iter().enumerate().map(|(i, e)| (&e.function, info.get_entry_point(i)));
    for (function, function_info) in functions.chain(entries) {
        checked += 1;
        let name = function.name.as_deref().unwrap_or("?");
        for arg in &function.arguments {
            let ty = &module.types[arg.ty];
            let size = layouter[arg.ty].size;
            if matches!(ty.inner, TypeInner::Struct { .. } | TypeInner::Array { .. }) && size > MAX_PARAMETER_BYTES {
                let arg_name = arg.name.as_deref().unwrap_or("?");
                let ty_name = ty.name.as_deref().unwrap_or("an array");
                found.push(format!("{name}: parameter {arg_name} takes {ty_name} ({size} bytes) by value"));
            }
        }
        found.extend(copied_array_indexing(&module, function, function_info).map(|what| format!("{name}: {what}")));
    }
    (checked, found)
}

/// Dynamic indices (`a[i]`, `i` not a constant) into an array that is not
/// read in place from a uniform, storage or workgroup variable: a function
/// argument, a local variable, a private variable, or a loaded copy.
fn copied_array_indexing<'a>(
    module: &'a Module,
    function: &'a Function,
    info: &'a FunctionInfo,
) -> impl Iterator<Item = String> + 'a {
    function.expressions.iter().filter_map(move |(_, expr)| {
        let Expression::Access { base, .. } = *expr else { return None };
        let indexed = info[base].ty.inner_with(&module.types);
        let is_array = match *indexed {
            TypeInner::Array { .. } => true,
            TypeInner::Pointer { base, .. } => matches!(module.types[base].inner, TypeInner::Array { .. }),
            _ => false,
        };
        if !is_array {
            return None;
        }
        match *root(function, base) {
            Expression::GlobalVariable(g) => {
                let space = module.global_variables[g].space;
                let in_place =
                    matches!(space, AddressSpace::Uniform | AddressSpace::Storage { .. } | AddressSpace::WorkGroup);
                let var = module.global_variables[g].name.as_deref().unwrap_or("?");
                (!in_place).then(|| format!("indexes an array of {var} ({space:?}) with a dynamic index"))
            }
            Expression::LocalVariable(_) => Some("indexes a function-local array with a dynamic index".into()),
            Expression::FunctionArgument(i) => {
                let arg = function.arguments[i as usize].name.as_deref().unwrap_or("?");
                Some(format!("indexes an array in its by-value parameter {arg} with a dynamic index"))
            }
            ref other => Some(format!("indexes a copied array ({other:?}) with a dynamic index")),
        }
    })
}

/// The expression an access chain starts from: the variable indexed in
/// place, or the value (argument, load, call result) that was copied.
fn root(function: &Function, mut e: Handle<Expression>) -> &Expression {
    loop {
        match function.expressions[e] {
            Expression::Access { base, .. } | Expression::AccessIndex { base, .. } => e = base,
            ref other => return other,
        }
    }
}

#[test]
fn every_model_reads_its_lights_in_place() {
    let source = [wgsl::all_models().as_str(), UNIFORM_LIGHTS].join("\n");
    let (checked, found) = violations(&source);
    // Not vacuous: every model file's functions were walked.
    assert!(checked >= 40, "only {checked} functions walked");
    assert!(found.is_empty(), "models that copy their inputs:\n{}", found.join("\n"));
}

/// `diffuse` as every model was written before the guard: `Lights` by value,
/// indexed by the loop counter.
const BY_VALUE_DIFFUSE: &str = "
fn diffuse_by_value(normal: vec3<f32>, position: vec3<f32>, material: Material, lights: Lights) -> vec3<f32> {
    let n = safe_normalize(normal);
    var light = lights.ambient.rgb;
    for (var i = 0u; i < min(lights.count, MAX_LIGHTS); i++) {
        let l = lights.items[i];
        light += l.color.rgb * lambert(n, to_light(l, position));
    }
    return material.color * light;
}
";

#[test]
fn the_guard_rejects_the_old_by_value_signature() {
    let source = [wgsl::COMMON, wgsl::DIFFUSE, UNIFORM_LIGHTS, BY_VALUE_DIFFUSE].join("\n");
    let (_, found) = violations(&source);
    assert_eq!(
        found,
        [
            "diffuse_by_value: parameter lights takes Lights (672 bytes) by value",
            "diffuse_by_value: indexes an array in its by-value parameter lights with a dynamic index",
        ]
    );
}

#[test]
fn the_guard_rejects_copies_and_local_arrays_indexed_dynamically() {
    let cases = [
        // A local copy of the uniform, then indexed.
        (
            "fn copied(i: u32) -> vec4<f32> { let all = lights; return all.items[i].color; }",
            "copied: indexes a copied array",
        ),
        // A function-local table.
        (
            "fn table(i: u32) -> f32 { var t = array<f32, 4>(1.0, 2.0, 3.0, 4.0); return t[i]; }",
            "table: indexes a function-local array with a dynamic index",
        ),
        // A private copy (what a compute probe does: fine for tests, never for a pass).
        (
            "var<private> mine: Lights; fn private_copy(i: u32) -> vec4<f32> { return mine.items[i].color; }",
            "private_copy: indexes an array of mine (Private) with a dynamic index",
        ),
    ];
    for (function, expected) in cases {
        let source = [wgsl::COMMON, UNIFORM_LIGHTS, function].join("\n");
        let (_, found) = violations(&source);
        assert!(
            found.len() == 1 && found[0].starts_with(expected),
            "{function}\nexpected {expected:?}, found {found:?}"
        );
    }
    // Fixed indices and in-place uniform reads pass.
    let fine = "fn fine(i: u32) -> vec4<f32> { return lights.items[0].color + lights.items[i].color; }";
    assert_eq!(violations(&[wgsl::COMMON, UNIFORM_LIGHTS, fine].join("\n")).1, Vec::<String>::new());
}
