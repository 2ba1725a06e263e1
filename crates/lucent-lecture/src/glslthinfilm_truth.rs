//! The `glslthinfilm` demo's methods against the exact film: the
//! reflectance of the film of the knobs' thickness and indices summed every
//! 1 nm with the tabulated CIE 1931 functions (lucent-reference's
//! `thin_film_color`), against each method's colour as lucent-light's f64
//! twin of its WGSL gives it, by CIEDE2000 over the view cosines the sphere
//! shows. The thin-film chart judges its methods the same way over a
//! range of thicknesses; automatic quality judges them at the demo's one.

use crate::{DemoError, GlslThinFilm, Knobs, Quality, QualitySpace, ThinFilmKnobs, frame_ms};
use glam::DVec3;
use lucent_eval::{delta_e2000, linear_srgb_to_lab};
use lucent_light::film_color;
use lucent_reference::{Spectrum, thin_film_color};

/// The view cosines the error is averaged over.
pub const FILM_VIEW_COSINES: [f64; 4] = [1.0, 0.8, 0.6, 0.4];

/// Mean CIEDE2000 of the film of `knobs` by its method against the exact
/// film, over [`FILM_VIEW_COSINES`] (white light reflected, no highlight).
pub fn film_error(knobs: &Knobs) -> Result<f64, DemoError> {
    let knobs: ThinFilmKnobs = knobs.typed();
    let spectrum = Spectrum::cie_1931(1.0)?;
    let mut material = GlslThinFilm::material(&knobs)?;
    // The film's colour alone: white reflected light, nothing underneath.
    material.color = DVec3::ZERO;
    material.specular = DVec3::ONE;
    let fringes = GlslThinFilm::fringe_table(GlslThinFilm::indices(&knobs));
    let (thickness, (n_film, n_substrate)) = (knobs.thickness, GlslThinFilm::indices(&knobs));
    let lab = |c: DVec3| linear_srgb_to_lab(c.to_array());
    let sum: f64 = FILM_VIEW_COSINES
        .iter()
        .map(|&c| {
            let exact = thin_film_color(c, thickness, n_film, n_substrate, &spectrum);
            delta_e2000(lab(film_color(c, &material, &fringes)), lab(exact))
        })
        .sum();
    Ok(sum / FILM_VIEW_COSINES.len() as f64)
}

/// `glslthinfilm`'s automatic quality: RGB, the fringe texture, or a number
/// of wavelengths, judged by the mean CIEDE2000 against the exact film.
pub const FILM_QUALITY: Quality =
    Quality { space: film_space, errors: film_quality_errors, cost: frame_ms::<GlslThinFilm> };

fn film_space(_: &Knobs) -> QualitySpace {
    let wavelengths: &[&str] =
        &["wavelengths=4", "wavelengths=8", "wavelengths=16", "wavelengths=32", "wavelengths=64", "wavelengths=128"];
    let mut space = QualitySpace::grid(
        &[&["method=spectral"], wavelengths],
        "mean CIEDE2000 against the exact film (CIE 1931 table)",
    );
    space.candidates.splice(0..0, [vec!["method=rgb".into()], vec!["method=texture".into()]]);
    space
}

fn film_quality_errors(_: &lucent_gpu::GpuContext, _: &Knobs, candidates: &[Knobs]) -> Result<Vec<f64>, DemoError> {
    candidates.iter().map(film_error).collect()
}
