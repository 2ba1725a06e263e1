//! The environment-mapping demos rendered into a float target at their
//! extreme knobs: no pixel is NaN or infinite (the pattern of stability.rs).

mod common;

use common::render_f32;
use lucent_demos::{EnvMap, Fresnel, GlslDispersion};

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_no_nan_or_inf_pixels_at_the_extreme_knobs() {
    let cases: Vec<(&str, Vec<f32>)> = vec![
        // Every cube map, both frames, black and white mirrors.
        ("envmap faces eye", render_f32::<EnvMap>(&["cubemap=faces", "frame=eye"])),
        ("envmap checker black", render_f32::<EnvMap>(&["cubemap=checker", "tint=0"])),
        ("envmap sky white", render_f32::<EnvMap>(&["cubemap=sky", "tint=1"])),
        // Index 1 (no interface; Schlick's rim) and the densest glass.
        ("fresnel ior 1", render_f32::<Fresnel>(&["ior=1"])),
        ("fresnel ior 2.5 schlick", render_f32::<Fresnel>(&["ior=2.5", "method=schlick"])),
        ("fresnel ior 2.5 exact checker", render_f32::<Fresnel>(&["ior=2.5", "method=exact", "cubemap=checker"])),
        // Ratios of 0 (clamped), above 1 (total internal reflection beyond
        // the critical angle), Fresnel powers 0 (all reflection) and 10,
        // and 1 and 128 wavelengths.
        ("dispersion eta 0", render_f32::<GlslDispersion>(&["eta=0", "method=spectral", "wavelengths=1"])),
        ("dispersion eta 1.5", render_f32::<GlslDispersion>(&["eta=1.5,1.2,1.0", "fresnel_power=10"])),
        (
            "dispersion 128 wavelengths",
            render_f32::<GlslDispersion>(&["method=spectral", "wavelengths=128", "eta=1.5,0.3,0.9"]),
        ),
        ("dispersion power 0", render_f32::<GlslDispersion>(&["fresnel_power=0", "cubemap=sky"])),
    ];
    for (name, pixels) in cases {
        let bad = pixels.iter().filter(|v| !v.is_finite()).count();
        assert_eq!(bad, 0, "{name}: {bad} non-finite channel values");
        assert!(pixels.iter().any(|v| *v > 0.05), "{name}: image is black, nothing was drawn");
    }
}
