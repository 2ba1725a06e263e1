//! The texture models on the CPU: `unlit`, `textured` with gradients and
//! `normal_mapped`. A flat normal map gives exactly the geometric shading,
//! the tangent-space decoding keeps its conventions, and no input makes
//! either model NaN or infinite. Their WGSL validates on the prerequisites
//! it documents.

use lucent_light::glam::{DVec2, DVec3, DVec4};
use lucent_light::{
    ConstantTexture, FLAT_NORMAL, Light, Lights, Lut2d, Material, Model, ModelTextures, NormalMapGreen,
    NormalMapParams, SpecularSum, SurfacePoint, TextureSampler, WHITE, normal_mapped, perturbed_normal, random_inputs,
    shiny, tangent_space_normal, textured, unlit, wgsl,
};
use naga::valid::{Capabilities, ValidationFlags, Validator};

/// A coloured pattern (the albedo of these tests).
fn pattern() -> Lut2d {
    Lut2d::from_fn(16, 16, |u, v| [u as f32, v as f32, ((u * 7.0).sin() * 0.5 + 0.5) as f32, 1.0])
}

/// A bumpy normal map: tilted texels in every direction.
fn bumps() -> Lut2d {
    Lut2d::from_fn(8, 8, |u, v| {
        let n = DVec3::new((u * 9.0).sin() * 0.7, (v * 5.0).cos() * 0.7, 0.6).normalize() * 0.5 + 0.5;
        [n.x as f32, n.y as f32, n.z as f32, 1.0]
    })
}

#[test]
fn the_wgsl_validates_on_its_prerequisites() {
    for (name, source) in [
        ("unlit", [wgsl::COMMON, wgsl::PRIVATE_LIGHTS, wgsl::UNLIT].join("\n")),
        (
            "normal_mapped",
            [wgsl::COMMON, wgsl::PRIVATE_LIGHTS, wgsl::DIFFUSE, wgsl::SHINY, wgsl::NORMAL_MAPPED].join("\n"),
        ),
        ("textured", [wgsl::COMMON, wgsl::PRIVATE_LIGHTS, wgsl::DIFFUSE, wgsl::SHINY, wgsl::TEXTURED].join("\n")),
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
fn the_new_models_read_textures_and_are_listed() {
    for model in [Model::UNLIT, Model::NORMAL_MAPPED, Model::TEXTURED] {
        assert!(Model::ALL.contains(&model) && model.uses_texture(), "{model:?}");
    }
    assert!(Model::NORMAL_MAPPED.wgsl_call().contains("normal_texture, normal_sampler"));
    assert!(Model::TEXTURED.wgsl_call().contains("s.uv, s.uv_grad"));
}

#[test]
fn a_flat_normal_map_gives_exactly_the_geometric_shading() {
    // On 10,000 random inputs (1 to 8 lights, normals and tangents of any
    // length, both green conventions, any strength), bit for bit.
    for (i, case) in random_inputs(10_000, 0x0F1A7, (1.0, 200.0)).iter().enumerate() {
        let s = &case.surface;
        let flat = case.shade(Model::NORMAL_MAPPED, &ModelTextures::default());
        let geometric = shiny(s.normal, s.position, &case.material, &case.lights);
        assert_eq!(
            flat,
            geometric,
            "case {i}: flat map, strength {}",
            case.material.params::<NormalMapParams>().strength
        );
        // Strength 0 ignores any map.
        let map: NormalMapParams = case.material.params();
        let off = case.material.with(NormalMapParams { strength: 0.0, ..map }).unwrap();
        let bumpy = bumps();
        let textures = ModelTextures { normal: &bumpy, ..ModelTextures::default() };
        assert_eq!(Model::NORMAL_MAPPED.shade(s, &off, &case.lights, &textures), geometric, "case {i}: strength 0");
        // With an albedo and one light, the flat map is textured's separate
        // specular bit for bit (the same sum in the same order).
        let one = Lights::new(case.lights.ambient(), case.lights.items()[..1].to_vec()).unwrap();
        let albedo = pattern();
        let separate = off.with(SpecularSum::Separate).unwrap();
        let mapped = normal_mapped(
            s.normal,
            s.tangent,
            s.position,
            s.uv,
            s.uv_grad,
            &case.material,
            &one,
            &albedo,
            &FLAT_NORMAL,
        );
        assert_eq!(mapped, textured(s.normal, s.position, s.uv, s.uv_grad, &separate, &one, &albedo), "case {i}");
    }
}

#[test]
fn tangent_space_normals_are_unit_and_keep_the_conventions() {
    let z = DVec3::Z;
    // Flat, and strength 0, are +z exactly.
    for green in [NormalMapGreen::OpenGl, NormalMapGreen::DirectX] {
        assert_eq!(tangent_space_normal(DVec3::new(0.5, 0.5, 1.0), 1.0, green), z);
        assert_eq!(tangent_space_normal(DVec3::new(0.9, 0.1, 0.3), 0.0, green), z);
    }
    // Green up the image (OpenGL) is -v; green down the image (DirectX) is +v.
    let green_full = DVec3::new(0.5, 1.0, 0.5);
    assert!((tangent_space_normal(green_full, 1.0, NormalMapGreen::OpenGl) + DVec3::Y).length() < 1e-12);
    assert!((tangent_space_normal(green_full, 1.0, NormalMapGreen::DirectX) - DVec3::Y).length() < 1e-12);
    // Red is +u in both.
    for green in [NormalMapGreen::OpenGl, NormalMapGreen::DirectX] {
        assert!((tangent_space_normal(DVec3::new(1.0, 0.5, 0.5), 1.0, green) - DVec3::X).length() < 1e-12);
    }
    // Half strength is halfway in angle between +z and the map's normal.
    let tilted = tangent_space_normal(DVec3::new(1.0, 0.5, 0.5), 0.5, NormalMapGreen::OpenGl);
    assert!((tilted - DVec3::new(1.0, 0.0, 1.0).normalize()).length() < 1e-12);
    // Every 8-bit texel and strength (beyond [0, 1] included) gives a unit
    // normal; mid-grey, which decodes to about zero, gives +z.
    for r in (0..=255u32).step_by(5) {
        for g in (0..=255u32).step_by(5) {
            for b in [0u32, 1, 127, 128, 200, 255] {
                let texel = DVec3::new(r as f64, g as f64, b as f64) / 255.0;
                for strength in [-1.0, 0.0, 0.3, 0.5, 1.0, 7.0] {
                    for green in [NormalMapGreen::OpenGl, NormalMapGreen::DirectX] {
                        let n = tangent_space_normal(texel, strength, green);
                        assert!(n.is_finite() && (n.length() - 1.0).abs() < 1e-12, "{texel} {strength}: {n}");
                    }
                }
            }
        }
    }
    for grey in [127.0, 128.0] {
        assert_eq!(tangent_space_normal(DVec3::splat(grey / 255.0), 1.0, NormalMapGreen::OpenGl), z);
    }
    // Straight into the surface, half blended: no direction left, so +z.
    assert_eq!(tangent_space_normal(DVec3::new(0.5, 0.5, 0.0), 0.5, NormalMapGreen::OpenGl), z);
}

#[test]
fn the_tangent_frame_is_right_handed_with_the_bitangent_along_w() {
    let (n, t) = (DVec3::Z * 3.0, DVec3::new(2.0, 0.0, 0.5)); // unnormalised, t off the plane
    // x follows the tangent, y the bitangent w * cross(n, t), z the normal.
    assert!((perturbed_normal(n, t.extend(1.0), DVec3::X) - DVec3::X).length() < 1e-12);
    assert!((perturbed_normal(n, t.extend(1.0), DVec3::Y) - DVec3::Y).length() < 1e-12);
    assert!((perturbed_normal(n, t.extend(-1.0), DVec3::Y) + DVec3::Y).length() < 1e-12);
    assert_eq!(perturbed_normal(n, t.extend(1.0), DVec3::Z), DVec3::Z);
    // Degenerate frames: no normal gives no normal; a zero tangent, one
    // along the normal and w = 0 still give a unit, perpendicular frame.
    let m = DVec3::new(0.6, 0.0, 0.8);
    assert_eq!(perturbed_normal(DVec3::ZERO, t.extend(1.0), m), DVec3::ZERO);
    for tangent in [DVec4::ZERO, (n * 2.0).extend(1.0), t.extend(0.0), DVec4::new(1e-20, 0.0, 0.0, -1.0)] {
        let p = perturbed_normal(n, tangent, m);
        assert!(p.is_finite() && (p.length() - 1.0).abs() < 1e-12 && (p.z - 0.8).abs() < 1e-12, "{tangent}: {p}");
    }
}

#[test]
fn degenerate_inputs_stay_finite() {
    let m = Material::normal_mapped(DVec3::new(0.8, 0.5, 0.3), DVec3::splat(0.4), 64.0, NormalMapParams::default())
        .unwrap();
    let lights = Lights::new(DVec3::splat(0.1), vec![Light::point(DVec3::new(0.0, 3.0, 0.0), DVec3::ONE)]).unwrap();
    let p = DVec3::new(0.0, 0.0, -2.0);
    let zero_texel = ConstantTexture(DVec4::new(128.0 / 255.0, 128.0 / 255.0, 128.0 / 255.0, 1.0));
    let black = ConstantTexture(DVec4::ZERO);
    let normals: [&dyn TextureSampler; 4] = [&FLAT_NORMAL, &zero_texel, &black, &WHITE];
    for normal in [DVec3::ZERO, DVec3::Z, DVec3::splat(1e-20), DVec3::new(0.0, 1.0, 1e-9)] {
        for tangent in
            [DVec4::ZERO, normal.extend(1.0), DVec4::new(1.0, 0.0, 0.0, -1.0), DVec4::new(0.0, 0.0, 5.0, 0.0)]
        {
            for map in normals {
                for uv_grad in [DVec4::ZERO, DVec4::splat(1e30), DVec4::splat(f64::MAX)] {
                    let s = SurfacePoint { position: p, normal, tangent, uv: DVec2::new(0.3, 0.7), uv_grad };
                    let textures = ModelTextures { albedo: &WHITE, normal: map, ..ModelTextures::default() };
                    for model in [Model::NORMAL_MAPPED, Model::UNLIT, Model::TEXTURED] {
                        let c = model.shade(&s, &m, &lights, &textures);
                        assert!(c.is_finite() && c.min_element() >= 0.0, "{model:?} {normal} {tangent}: {c}");
                    }
                }
            }
        }
    }
    // The zero texel reads as +z: the geometric shading.
    let s = SurfacePoint::new(p, DVec3::new(0.0, 1.0, 1.0));
    let geometric = shiny(s.normal, s.position, &m, &lights);
    let textures = ModelTextures { normal: &zero_texel, ..ModelTextures::default() };
    assert_eq!(Model::NORMAL_MAPPED.shade(&s, &m, &lights, &textures), geometric);
}

#[test]
fn unlit_is_the_texel_tinted_and_ignores_the_light() {
    let albedo = pattern();
    let m = Material::matte(DVec3::new(1.0, 0.5, 0.25));
    let uv = DVec2::new(0.4, 0.6);
    let expect = m.color * albedo.sample(uv).truncate();
    assert_eq!(unlit(uv, DVec4::ZERO, &m, &albedo), expect);
    let dark = Lights::new(DVec3::ZERO, vec![]).unwrap();
    let s = SurfacePoint { uv, ..SurfacePoint::new(DVec3::new(0.0, 0.0, -3.0), DVec3::ZERO) };
    assert_eq!(Model::UNLIT.shade(&s, &m, &dark, &ModelTextures::albedo(&albedo)), expect);
}

#[test]
fn lookup_tables_are_never_empty_short_or_overflowing() {
    use lucent_light::LightError;
    for (w, h, n) in [(0, 4, 0), (4, 0, 0), (2, 2, 3), (2, 2, 5), (usize::MAX, 2, 1)] {
        let e = Lut2d::new(w, h, vec![[0.0; 4]; n]).expect_err("a bad table");
        assert!(matches!(e, LightError::LutSize { .. }), "{w}x{h} with {n}: {e}");
        assert!(e.to_string().contains(&format!("a {w}x{h} lookup table")), "{e}");
    }
    // A good one samples anywhere, edges clamped, without indexing out of bounds.
    let t = Lut2d::new(2, 1, vec![[0.0; 4], [1.0; 4]]).unwrap();
    assert_eq!((t.width(), t.height(), t.texels().len()), (2, 1, 2));
    assert_eq!(t.sample(DVec2::new(0.5, 0.5)).x, 0.5);
    for uv in [DVec2::new(-5.0, 9.0), DVec2::new(1.0, 1.0), DVec2::new(f64::MAX, f64::MIN)] {
        assert!(t.sample(uv).is_finite(), "{uv}");
    }
    assert_eq!(t.map(|v| v.map(|c| c * 2.0)).texels()[1], [2.0; 4]);
}
