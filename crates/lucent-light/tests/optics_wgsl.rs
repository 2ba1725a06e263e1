//! The optics WGSL files (Fresnel, CIE colour, thin film) validate with naga
//! on the prerequisites they document, beside every lighting model, and
//! keep their CPU twins' names and argument order.

use lucent_light::wgsl;
use naga::valid::{Capabilities, ValidationFlags, Validator};
use std::fmt::Write;

fn validate(name: &str, source: &str) -> naga::Module {
    let module =
        naga::front::wgsl::parse_str(source).unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(source)));
    Validator::new(ValidationFlags::all(), Capabilities::default())
        .validate(&module)
        .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(source)));
    module
}

#[test]
fn each_optics_file_validates_with_its_prerequisites() {
    for (name, parts) in [
        ("fresnel", vec![wgsl::COMMON, wgsl::PRIVATE_LIGHTS, wgsl::FRESNEL]),
        ("cie alone", vec![wgsl::CIE]),
        ("cie", vec![wgsl::COMMON, wgsl::PRIVATE_LIGHTS, wgsl::CIE]),
        ("thin film", vec![wgsl::COMMON, wgsl::PRIVATE_LIGHTS, wgsl::CIE, wgsl::THIN_FILM]),
        ("all optics", vec![wgsl::COMMON, wgsl::PRIVATE_LIGHTS, wgsl::FRESNEL, wgsl::CIE, wgsl::THIN_FILM]),
    ] {
        validate(name, &parts.join("\n"));
    }
    // Called from a fragment and a compute entry point, with the texture
    // and sampler as bindings: usable from both stages.
    let entry = r#"
@group(0) @binding(0) var fringes: texture_2d<f32>;
@group(0) @binding(1) var fringe_sampler: sampler;
@group(0) @binding(2) var<storage, read_write> out: array<vec4<f32>>;

fn everything(x: f32) -> vec4<f32> {
    let f = fresnel_dielectric(x, 1.0, 1.5) + fresnel_schlick(x, 1.5, 1.0) + fresnel_polarized(x, 1.0, 1.33).y;
    let r = refract_dir(vec3<f32>(x, -1.0, 0.0), vec3<f32>(0.0, 1.0, 0.0), 1.0 / 1.5);
    let c = xyz_to_linear_srgb(cie_cmf(400.0 + 300.0 * x));
    let t = thin_film_rgb(x, 300.0, 1.33, 1.0) + thin_film_spectral(x, 300.0, 1.33, 1.0, 32u)
        + thin_film_texture_lookup(fringes, fringe_sampler, 300.0, x, 2000.0);
    return vec4<f32>(c + t, f) + r;
}

@fragment
fn fs(@location(0) x: f32) -> @location(0) vec4<f32> {
    return everything(x);
}

@compute @workgroup_size(64)
fn cs(@builtin(global_invocation_id) id: vec3<u32>) {
    out[id.x] = everything(f32(id.x) / 64.0);
}
"#;
    validate(
        "entry points",
        &[wgsl::COMMON, wgsl::PRIVATE_LIGHTS, wgsl::FRESNEL, wgsl::CIE, wgsl::THIN_FILM, entry].join("\n"),
    );
    // Every model in one module (the optics included): no name is declared twice.
    validate("all models", &[wgsl::all_models().as_str(), wgsl::PRIVATE_LIGHTS].join("\n"));
    validate(
        "film",
        &[wgsl::COMMON, wgsl::PRIVATE_LIGHTS, wgsl::DIFFUSE, wgsl::SHINY, wgsl::CIE, wgsl::THIN_FILM, wgsl::FILM]
            .join("\n"),
    );
}

/// `(name, argument names)` of every `fn` in a Rust source, `pub` or not.
fn rust_functions(source: &str) -> Vec<(String, Vec<String>)> {
    let mut out = Vec::new();
    let mut rest = source;
    while let Some(at) = rest.find("fn ") {
        let after = &rest[at + 3..];
        let is_decl = rest[..at].ends_with('\n') || rest[..at].ends_with("pub ");
        rest = after;
        let Some(open) = after.find('(') else { break };
        let name = after[..open].trim();
        if !is_decl || name.is_empty() || !name.chars().all(|c| c.is_alphanumeric() || c == '_') {
            continue;
        }
        let close = after[open..].find(')').map(|c| open + c).expect("a closing parenthesis");
        let args = after[open + 1..close]
            .split(',')
            .filter_map(|a| a.split(':').next())
            .map(|a| a.trim().to_string())
            .filter(|a| !a.is_empty())
            .collect();
        out.push((name.to_string(), args));
    }
    out
}

#[test]
fn wgsl_functions_keep_their_twins_names_and_arguments() {
    let module = validate(
        "all optics",
        &[wgsl::COMMON, wgsl::PRIVATE_LIGHTS, wgsl::FRESNEL, wgsl::CIE, wgsl::THIN_FILM].join("\n"),
    );
    let wgsl_fns: Vec<(String, Vec<String>)> = module
        .functions
        .iter()
        .map(|(_, f)| {
            (
                f.name.clone().unwrap_or_default(),
                f.arguments.iter().map(|a| a.name.clone().unwrap_or_default()).collect(),
            )
        })
        .collect();
    let rust: Vec<(String, Vec<String>)> =
        [include_str!("../src/fresnel.rs"), include_str!("../src/cie.rs"), include_str!("../src/thin_film.rs")]
            .iter()
            .flat_map(|s| rust_functions(s))
            .collect();
    // CPU-only: two take or return slices, which WGSL functions cannot; the
    // cosine clamp is WGSL's builtin `clamp` (which needs no NaN guard there).
    let cpu_only = ["spectrum_to_rgb", "fringe_texture", "clamp_cos"];
    let mut checked = 0;
    for (name, args) in &rust {
        if cpu_only.contains(&name.as_str()) {
            continue;
        }
        let (_, wargs) = wgsl_fns.iter().find(|(n, _)| n == name).unwrap_or_else(|| panic!("no WGSL twin of {name}"));
        // The texture lookup takes the texture and its sampler where the CPU takes the texels.
        let expected: Vec<String> = args
            .iter()
            .flat_map(|a| if a == "texture" { vec!["tex".to_string(), "samp".to_string()] } else { vec![a.clone()] })
            .collect();
        assert_eq!(wargs, &expected, "{name}: WGSL arguments differ from the CPU twin's");
        checked += 1;
    }
    assert!(checked >= 17, "only {checked} twins found; is the parser broken?");
    let common: Vec<String> = validate("common", &[wgsl::COMMON, wgsl::PRIVATE_LIGHTS].join("\n"))
        .functions
        .iter()
        .filter_map(|(_, f)| f.name.clone())
        .collect();
    for (name, _) in &wgsl_fns {
        let known = common.contains(name) || rust.iter().any(|(n, _)| n == name);
        assert!(known, "WGSL function {name} has no CPU twin");
    }
}

#[test]
fn optics_shader_reflection() {
    let source = [wgsl::FRESNEL, wgsl::CIE, wgsl::THIN_FILM].join("\n");
    let module = validate("all optics", &[wgsl::COMMON, wgsl::PRIVATE_LIGHTS, source.as_str()].join("\n"));
    let own: Vec<&str> =
        source.lines().filter_map(|l| l.strip_prefix("fn ")).filter_map(|l| l.split('(').next()).collect();
    let mut s = String::new();
    for (_, f) in module.functions.iter() {
        let name = f.name.as_deref().unwrap_or("?");
        if !own.contains(&name) {
            continue;
        }
        let args: Vec<String> = f
            .arguments
            .iter()
            .map(|a| format!("{}: {}", a.name.as_deref().unwrap_or("?"), type_name(&module, a.ty)))
            .collect();
        let ret = f.result.as_ref().map(|r| type_name(&module, r.ty)).unwrap_or_default();
        writeln!(s, "fn {name}({}) -> {ret}", args.join(", ")).unwrap();
    }
    insta::assert_snapshot!(s);
}

fn type_name(module: &naga::Module, ty: naga::Handle<naga::Type>) -> String {
    use naga::{ScalarKind, TypeInner, VectorSize};
    let scalar = |s: naga::Scalar| match s.kind {
        ScalarKind::Float => "f32",
        ScalarKind::Uint => "u32",
        ScalarKind::Sint => "i32",
        ScalarKind::Bool => "bool",
        _ => "?",
    };
    match &module.types[ty].inner {
        TypeInner::Scalar(s) => scalar(*s).to_string(),
        TypeInner::Vector { size, scalar: s } => {
            let n = match size {
                VectorSize::Bi => 2,
                VectorSize::Tri => 3,
                VectorSize::Quad => 4,
            };
            format!("vec{n}<{}>", scalar(*s))
        }
        TypeInner::Image { .. } => "texture_2d<f32>".to_string(),
        TypeInner::Sampler { .. } => "sampler".to_string(),
        other => format!("{other:?}"),
    }
}
