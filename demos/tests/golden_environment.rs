//! Golden images of the environment-mapping demos at 256x256, compared with
//! FLIP: the mirrors in the world frame and in the lecture's eye frame, glass
//! by exact and Schlick Fresnel (and at index 1, where the exact sphere
//! vanishes), and dispersion per channel and with 16 wavelengths.
//!
//! `cargo xtask bless` rewrites the references; look at each new image
//! before committing it.

mod common;

use common::golden;
use lucent_demos::{EnvMap, Fresnel, GlslDispersion};

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_envmap() {
    golden::<EnvMap>("envmap", &[]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_envmap_in_the_eye_frame() {
    // The lecture's lookup: the mirrors reflect a sky turned with the camera.
    golden::<EnvMap>("envmap-eye-frame", &["frame=eye"]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_fresnel() {
    golden::<Fresnel>("fresnel", &[]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_fresnel_index_one() {
    // Exact: invisible. Schlick: a faint rim, (1 - cos)^5.
    golden::<Fresnel>("fresnel-ior-1", &["ior=1.0"]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_glsldispersion() {
    golden::<GlslDispersion>("glsldispersion", &[]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_glsldispersion_16_wavelengths() {
    golden::<GlslDispersion>("glsldispersion-16-wavelengths", &["method=spectral", "wavelengths=16"]);
}
