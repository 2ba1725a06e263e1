//! Rendered into a float target at the lighting models' failure points,
//! no pixel is NaN or infinite.

mod common;

use common::render_f32;
use lucent_demos::{Diffuse, GlslThinFilm, HlslAnis, MaterialChart, SeparateSpecular, Shiny};

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_no_nan_or_inf_pixels_at_the_failure_points() {
    let cases: [(&str, Vec<f32>); 12] = [
        // pow(0, 0) on every pixel whose bounce vector faces away.
        ("shiny exponent 0", render_f32::<Shiny>(&["exponent=0"])),
        // A point light at the centre of the sphere: every sphere pixel has
        // the light behind it, and the light is at distance zero from no
        // pixel but close to many.
        (
            "shiny light at centre",
            render_f32::<Shiny>(&["light_distance=0.5", "light_elevation=0", "light_azimuth=-90"]),
        ),
        // Light from straight above: grazing on every silhouette.
        ("diffuse grazing", render_f32::<Diffuse>(&["light=directional", "light_elevation=90"])),
        // The brightest rig: several lights at full intensity.
        ("diffuse bright rig", render_f32::<Diffuse>(&["lights=4", "light_color=4,4,4", "ambient=1"])),
        // A sphere with shininess 0 in the material chart: pow(0, 0) again.
        ("material shininess 0", render_f32::<MaterialChart>(&["selected=0", "shininess=0"])),
        // Brushing along every direction: somewhere the tangent is parallel
        // to the light or the view, on the ball it turns through the normal.
        ("hlslanis analytic", render_f32::<HlslAnis>(&["brush_angle=90", "exponent=512"])),
        ("hlslanis tiny table", render_f32::<HlslAnis>(&["method=lut", "lut_size=2"])),
        ("separate specular", render_f32::<SeparateSpecular>(&["exponent=1"])),
        // No film at all: it must reduce to the bare substrate, not divide by zero.
        ("thin film 0 nm", render_f32::<GlslThinFilm>(&["thickness=0"])),
        ("thin film 0 nm rgb", render_f32::<GlslThinFilm>(&["thickness=0", "method=rgb"])),
        ("thin film thick texture", render_f32::<GlslThinFilm>(&["thickness=2000", "method=texture"])),
        ("thin film one wavelength", render_f32::<GlslThinFilm>(&["wavelengths=1", "n_film=2.5", "n_substrate=2.5"])),
    ];
    for (name, pixels) in cases {
        let bad = pixels.iter().filter(|v| !v.is_finite()).count();
        assert_eq!(bad, 0, "{name}: {bad} non-finite channel values");
        assert!(pixels.iter().any(|v| *v > 0.05), "{name}: image is black, nothing was drawn");
    }
}
