//! Golden images of the demos at 256x256, compared with FLIP.
//!
//! `cargo xtask bless` rewrites the references; look at each new image
//! before committing it.

mod common;

use common::golden;
use lucent_demos::{
    Diffuse, GlslThinFilm, HlslAnis, MaterialChart, PbufferToTexture, Reflection, SeparateSpecular, Shiny,
};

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

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_pbuffertotexture() {
    golden::<PbufferToTexture>("pbuffertotexture", &[]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_pbuffertotexture_small_nearest() {
    golden::<PbufferToTexture>("pbuffertotexture-32-nearest", &["size=32", "filter=nearest"]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_reflection() {
    golden::<Reflection>("reflection", &[]);
}

/// Four samples a pixel: the forward pass resolved into the image, every
/// backend's 4x pattern smoothing the silhouettes into one golden.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_diffuse_msaa_4() {
    golden::<Diffuse>("diffuse-msaa-4", &["msaa=4"]);
}

/// Four samples a pixel in the cube's faces (each resolved into its layer)
/// and on the screen.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_reflection_msaa_4() {
    golden::<Reflection>("reflection-msaa-4", &["msaa=4"]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_reflection_off_centre_with_and_without_parallax() {
    golden::<Reflection>("reflection-off-centre", &["mirror_x=2", "mirror_z=-1.5"]);
    golden::<Reflection>("reflection-off-centre-parallax", &["mirror_x=2", "mirror_z=-1.5", "parallax=box"]);
}
