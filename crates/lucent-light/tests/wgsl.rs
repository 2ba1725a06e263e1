//! The WGSL twins compile with naga, and their uniform layouts match the
//! Rust structs byte for byte.

use lucent_light::wgsl::Part;
use lucent_light::{
    DispersionMethod, DispersionParams, EnvironmentFrame, FilmMethod, GlassFresnel, GpuLight, GpuLights, GpuMaterial,
    Model, ModelDef, ModelParams, NormalMapGreen, ShadowBiasKind, ShadowFilterKind, ShadowedOutput, SpecularSum,
    ThinFilmParams, glam::DVec3, wgsl,
};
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
    assert!(!Model::DIFFUSE.wgsl().contains("fn shiny("));
    assert!(Model::DIFFUSE.wgsl().lines().count() * 3 < all);
    insta::assert_snapshot!(table);
}

#[test]
fn a_custom_model_brings_its_own_wgsl_after_the_parts_it_names() {
    static HALF: ModelDef = ModelDef {
        name: "half_lambert",
        wgsl: "fn half_lambert(n: vec3<f32>, p: vec3<f32>, m: Material) -> vec3<f32> {\n    \
               return m.color * (0.5 + 0.5 * dot(safe_normalize(n), safe_normalize(-p)));\n}",
        call: "half_lambert(s.normal, s.position, m)",
        needs: &[Part::Common],
        shade: |_, m, _, _| m.color * 0.5,
        uses_texture: false,
        uses_environment: false,
        lanes: None,
    };
    let model = Model::new(&HALF);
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

/// The value of the WGSL constant `name` (a `u32`) in `module`.
fn wgsl_u32(module: &naga::Module, name: &str) -> u32 {
    let (_, c) = module
        .constants
        .iter()
        .find(|(_, c)| c.name.as_deref() == Some(name))
        .unwrap_or_else(|| panic!("no WGSL constant {name}"));
    match module.global_expressions[c.init] {
        naga::Expression::Literal(naga::Literal::U32(v)) => v,
        ref e => panic!("{name} is {e:?}, not a u32 literal"),
    }
}

#[test]
fn every_parameter_code_is_the_wgsl_constant_of_its_name() {
    // The CPU twins' parameter types and the WGSL twins read the same
    // option slots; a code that drifted on one side would shade a material
    // one way on the CPU and another on the GPU.
    let m = module();
    let code = |p: &dyn Fn() -> lucent_light::Slots| p().codes[0];
    let film =
        |method| move || ThinFilmParams { thickness_nm: 1.0, film_index: 1.3, substrate_index: 1.0, method }.to_slots();
    let dispersion = |method| move || DispersionParams { eta: DVec3::ONE, fresnel_power: 1.0, method }.to_slots();
    let cases: [(&str, u32); 22] = [
        ("SHADOW_FILTER_NONE", ShadowFilterKind::Nearest as u32),
        ("SHADOW_FILTER_HARDWARE", ShadowFilterKind::Hardware as u32),
        ("SHADOW_FILTER_PCF", ShadowFilterKind::Pcf as u32),
        ("SHADOW_FILTER_PCSS", ShadowFilterKind::Pcss as u32),
        ("SHADOW_FILTER_VSM", ShadowFilterKind::Vsm as u32),
        ("SHADOW_BIAS_CONSTANT", ShadowBiasKind::Constant as u32),
        ("SHADOW_BIAS_SLOPE", ShadowBiasKind::Slope as u32),
        ("SHADOW_BIAS_NORMAL_OFFSET", ShadowBiasKind::NormalOffset as u32),
        ("SHADOW_BIAS_ADAPTIVE", ShadowBiasKind::Adaptive as u32),
        ("GLASS_EXACT", GlassFresnel::Exact as u32),
        ("GLASS_SCHLICK", GlassFresnel::Schlick as u32),
        ("ENV_FRAME_WORLD", EnvironmentFrame::World as u32),
        ("ENV_FRAME_EYE", EnvironmentFrame::Eye as u32),
        ("NORMAL_MAP_OPENGL", NormalMapGreen::OpenGl as u32),
        ("SHADOWED_VISIBILITY", ShadowedOutput::Visibility as u32),
        ("SPECULAR_SUM_SINGLE", SpecularSum::Single as u32),
        ("SPECULAR_SUM_SEPARATE", SpecularSum::Separate as u32),
        ("FILM_RGB", code(&film(FilmMethod::Rgb))),
        ("FILM_SPECTRAL", code(&film(FilmMethod::Spectral { wavelengths: 3 }))),
        ("FILM_TEXTURE", code(&film(FilmMethod::Texture { max_view_depth_nm: 1.0 }))),
        ("DISPERSION_RGB", code(&dispersion(DispersionMethod::Rgb))),
        ("DISPERSION_SPECTRAL", code(&dispersion(DispersionMethod::Spectral { wavelengths: 3 }))),
    ];
    for (name, cpu) in cases {
        assert_eq!(wgsl_u32(&m, name), cpu, "{name}");
    }
    // The one code without a constant: DirectX is any other.
    assert_ne!(NormalMapGreen::DirectX as u32, wgsl_u32(&m, "NORMAL_MAP_OPENGL"));
}

#[test]
fn each_parameter_type_reads_back_what_it_packs() {
    use lucent_light::{BrushParams, ClassicParams, GlassParams, NormalMapParams, ProjectedParams};
    fn round_trip<P: ModelParams + PartialEq + std::fmt::Debug>(p: P) {
        assert_eq!(P::from_slots(&p.to_slots()), p);
    }
    round_trip(GlassParams { ior: 1.5, fresnel: GlassFresnel::Schlick });
    round_trip(EnvironmentFrame::Eye);
    round_trip(NormalMapParams { strength: 0.3, green: NormalMapGreen::DirectX });
    round_trip(ShadowedOutput::Visibility);
    round_trip(SpecularSum::Separate);
    round_trip(ClassicParams { ambient: DVec3::new(0.1, 0.2, 0.3) });
    round_trip(BrushParams { angle: 0.7 });
    round_trip(ProjectedParams { blend: 0.25 });
    for method in
        [FilmMethod::Rgb, FilmMethod::Spectral { wavelengths: 17 }, FilmMethod::Texture { max_view_depth_nm: 4e3 }]
    {
        round_trip(ThinFilmParams { thickness_nm: 350.0, film_index: 1.33, substrate_index: 1.5, method });
    }
    for method in [DispersionMethod::Rgb, DispersionMethod::Spectral { wavelengths: 64 }] {
        round_trip(DispersionParams { eta: DVec3::new(0.65, 0.67, 0.69), fresnel_power: 5.0, method });
    }
}
