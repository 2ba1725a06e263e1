//! Golden images of the texture demos at 256x256, compared with FLIP:
//! `texture` (filtering, mipmaps, wrap modes on a receding checker plane)
//! and `normalmap` (a brick normal map beside the geometric normals).
//!
//! `cargo xtask bless` rewrites the references; look at each new image
//! before committing it.

mod common;

use common::golden;
use lucent_demos::{NormalMap, TextureDemo};

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_texture_trilinear() {
    // Unlit, trilinear: the far checker fades to its mean, grey.
    golden::<TextureDemo>("texture", &[]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_texture_nearest_without_mipmaps_aliases() {
    // Level 0 only, nearest texel: moiré towards the horizon.
    golden::<TextureDemo>("texture-nearest-nomips", &["filter=nearest", "mipmaps=off"]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_texture_clamp_wrap() {
    // One copy in front of the eye, its edge texels streaking away.
    golden::<TextureDemo>("texture-clamp", &["wrap=clamp"]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_texture_diffuse_brick_mirror() {
    // The texel as the diffuse colour, lit; mirrored tiles.
    golden::<TextureDemo>("texture-diffuse-brick", &["mode=diffuse", "pattern=brick", "wrap=mirror", "tiling=24"]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_normalmap() {
    golden::<NormalMap>("normalmap", &[]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_normalmap_strength_0() {
    // Both spheres lit by their geometric normals: they must look the same.
    golden::<NormalMap>("normalmap-strength-0", &["strength=0"]);
}
