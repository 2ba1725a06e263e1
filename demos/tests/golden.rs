//! Golden images of the demos at 256x256, compared with FLIP.
//!
//! `cargo xtask bless` rewrites the references; look at each new image
//! before committing it.

use lucent_demos::{
    Demo, Diffuse, GlslThinFilm, HlslAnis, MaterialChart, SeparateSpecular, Shiny, knobs_for, render_image,
};
use lucent_eval::{GoldenReport, Tolerance, check_golden};
use lucent_gpu::{AdapterRequest, GpuContext};
use std::path::PathBuf;
use std::sync::OnceLock;

fn ctx() -> &'static GpuContext {
    static CTX: OnceLock<GpuContext> = OnceLock::new();
    CTX.get_or_init(|| {
        let req = AdapterRequest::from_env().unwrap_or_else(|e| panic!("{e}"));
        GpuContext::headless(&req).unwrap_or_else(|e| panic!("golden tests need a GPU adapter: {e}"))
    })
}

fn golden<D: Demo>(name: &str, sets: &[&str]) {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let knobs = knobs_for::<D>(&sets).unwrap();
    let (image, _, _) = render_image::<D>(ctx(), &knobs, (256, 256), 1).unwrap_or_else(|e| panic!("{e}"));
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden").join(format!("{name}.png"));
    match check_golden(&path, &image, Tolerance::default()) {
        Ok(GoldenReport::Matched(s)) => {
            eprintln!("{name}: FLIP mean {:.4}, p99 {:.4} on {}", s.mean, s.p99, ctx().describe())
        }
        Ok(GoldenReport::Blessed(p)) => eprintln!("{name}: blessed {}", p.display()),
        Err(e) => panic!("{e}"),
    }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_diffuse() {
    golden::<Diffuse>("diffuse", &[]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_diffuse_with_the_extensions() {
    // A directional key light in warm colour, three coloured fills and ambient.
    golden::<Diffuse>("diffuse-extensions", &["light=directional", "light_color=1,0.9,0.7", "lights=4", "ambient=0.1"]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_shiny() {
    golden::<Shiny>("shiny", &[]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_shiny_broad_coloured_highlight() {
    golden::<Shiny>("shiny-exponent-8", &["exponent=8", "specular=0.2,0.4,0.9"]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_material_chart() {
    golden::<MaterialChart>("material", &[]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_material_chart_with_an_edited_sphere() {
    golden::<MaterialChart>("material-edited", &["selected=6", "shininess=400", "specular=1", "ambient=0.6"]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_hlslanis_analytic() {
    golden::<HlslAnis>("hlslanis", &[]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_hlslanis_lookup_table_turned() {
    golden::<HlslAnis>("hlslanis-lut", &["method=lut", "lut_size=32", "brush_angle=30", "spin=20"]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_separatespecular() {
    golden::<SeparateSpecular>("separatespecular", &[]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_glslthinfilm_spectral() {
    golden::<GlslThinFilm>("glslthinfilm", &[]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_glslthinfilm_rgb_thick() {
    golden::<GlslThinFilm>("glslthinfilm-rgb-1500nm", &["method=rgb", "thickness=1500"]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_glslthinfilm_texture_oil() {
    golden::<GlslThinFilm>("glslthinfilm-texture-oil", &["method=texture", "n_film=1.47", "n_substrate=1.33"]);
}
