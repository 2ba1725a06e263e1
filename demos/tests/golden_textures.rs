//! Golden images of the texture demos at 256x256, compared with FLIP:
//! `texture` (filtering, mipmaps, wrap modes on a receding checker plane),
//! `normalmap` (a brick normal map beside the geometric normals) and
//! `projector` (a slide thrown onto the scene, with and without the
//! back-projection).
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

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_projector() {
    // The checker slide on the floor, the box and the sphere; the slab
    // behind the projector stays unlit by it.
    golden::<lucent_demos::ProjectorDemo>("projector", &[]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_projector_back_projection() {
    // w <= 0 divided anyway: a mirrored slide on the slab behind.
    golden::<lucent_demos::ProjectorDemo>("projector-back-projection", &["reject_behind=false"]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_projector_grid_wide() {
    // A wide, short grid slide from the side, blended half with the shading.
    golden::<lucent_demos::ProjectorDemo>(
        "projector-grid-wide",
        &["image=grid", "aspect=2.5", "fov=30", "projector_x=3", "blend=0.5"],
    );
}
