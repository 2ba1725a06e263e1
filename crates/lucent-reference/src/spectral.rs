//! Rendering per wavelength: the hook for dispersion and thin films.
//!
//! A spectral render traces the whole image once per wavelength of a
//! [`Spectrum`], with every dielectric's index of refraction taken from a
//! [`Dispersion`] model at that wavelength, and sums the passes, each
//! multiplied by its sample's RGB weight. Lit surfaces keep their RGB
//! models, so with weights that sum to 1 per channel and an index that does
//! not vary, the result is the RGB render (up to rounding): that is what
//! makes the path testable before any surface depends on the wavelength.
//! Every pass sees the same random numbers, so noise does not turn into
//! colour fringes.
//!
//! What depends on the wavelength: every dielectric's index (a
//! [`Dispersion`] model), and every thin-film surface
//! (`Model::THIN_FILM`), whose film is shaded by its exact reflectance at the
//! pass's wavelength whatever colour method its material names. With
//! [`Spectrum::cie_1931`] the passes' colours come from the tabulated CIE
//! functions ([`crate::cie_1931`]), so the render is the ground truth of a
//! real-time method's spectral sampling and of its fitted matching
//! functions alike. [`thin_film_color`] is the same sum for one flat film.

use crate::cie::{CIE_TABLE_MAX_NM, CIE_TABLE_MIN_NM, cie_1931};
use crate::render::{Mode, Pass, run};
use crate::{Environment, Image, ReferenceError, RenderSettings};
use glam::DVec3;
use lucent_scene::{Scene, Surface};

/// One wavelength and what its radiance adds to the pixel's RGB.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpectralSample {
    /// Wavelength in nanometres, > 0.
    pub wavelength_nm: f64,
    /// RGB contribution of unit radiance at this wavelength.
    pub weight: DVec3,
}

/// The wavelengths a spectral render traces, with their weights.
#[derive(Clone, Debug, PartialEq)]
pub struct Spectrum {
    samples: Vec<SpectralSample>,
}

impl Spectrum {
    /// A spectrum of the given samples: at least one, with finite weights
    /// and positive finite wavelengths.
    pub fn new(samples: Vec<SpectralSample>) -> Result<Self, ReferenceError> {
        if samples.is_empty() {
            return Err(ReferenceError::Spectrum("has no samples; give at least one wavelength".into()));
        }
        for (i, s) in samples.iter().enumerate() {
            if !(s.wavelength_nm.is_finite() && s.wavelength_nm > 0.0 && s.weight.is_finite()) {
                return Err(ReferenceError::Spectrum(format!(
                    "sample {i} (wavelength {} nm, weight {:?}) is invalid; use a finite wavelength > 0 and finite weights",
                    s.wavelength_nm,
                    s.weight.to_array()
                )));
            }
        }
        Ok(Self { samples })
    }

    /// A crude three-band spectrum over 400-700 nm: `per_band` (at least 1)
    /// evenly spaced wavelengths in each of blue (400-500), green (500-600)
    /// and red (600-700), each adding `1 / per_band` to its own channel, so
    /// the weights of each channel sum to 1. Enough to see dispersion;
    /// for colour use [`Spectrum::cie_1931`].
    pub fn rgb_bands(per_band: usize) -> Self {
        let n = per_band.max(1);
        let w = 1.0 / n as f64;
        let bands =
            [(400.0, DVec3::new(0.0, 0.0, w)), (500.0, DVec3::new(0.0, w, 0.0)), (600.0, DVec3::new(w, 0.0, 0.0))];
        let samples = bands
            .iter()
            .flat_map(|&(start, weight)| {
                (0..n)
                    .map(move |k| SpectralSample { wavelength_nm: start + 100.0 * (k as f64 + 0.5) / n as f64, weight })
            })
            .collect();
        Self { samples }
    }

    /// Every `step_nm` nanometres from 360 to 830 nm (the CIE table's
    /// range; the last sample at or below 830), each weighted by its colour
    /// under an equal-energy illuminant: the tabulated CIE 1931 functions
    /// ([`crate::cie_1931`]) to XYZ, scaled so that the sum of all samples
    /// is D65 white, to linear sRGB (lucent-light's
    /// `xyz_to_srgb_white_balanced`). So the weights of each channel sum to
    /// 1, a grey scene renders as its RGB render, and a reflectance of 1 at
    /// every wavelength gives (1, 1, 1). A step of 1 nm uses the table's own
    /// rows; `step_nm` must be finite and in [0.05, 470].
    pub fn cie_1931(step_nm: f64) -> Result<Self, ReferenceError> {
        let span = CIE_TABLE_MAX_NM - CIE_TABLE_MIN_NM;
        if !(step_nm.is_finite() && (0.05..=span).contains(&step_nm)) {
            return Err(ReferenceError::Spectrum(format!(
                "cie_1931 step {step_nm} nm is out of range; use a step from 0.05 to {span} nm (1 nm is the table's own)"
            )));
        }
        let count = (span / step_nm + 1e-9).floor() as usize + 1;
        let wavelengths: Vec<f64> = (0..count).map(|k| CIE_TABLE_MIN_NM + k as f64 * step_nm).collect();
        let white: DVec3 = wavelengths.iter().map(|&l| cie_1931(l)).sum();
        let samples = wavelengths
            .into_iter()
            .map(|l| SpectralSample {
                wavelength_nm: l,
                weight: lucent_light::optics::xyz_to_srgb_white_balanced(cie_1931(l), white),
            })
            .collect();
        Ok(Self { samples })
    }

    /// The samples.
    pub fn samples(&self) -> &[SpectralSample] {
        &self.samples
    }

    /// The linear sRGB of a spectrum `f(wavelength_nm)`: `sum_k w_k f(l_k)`.
    /// With [`Spectrum::cie_1931`] that is the colour of a reflectance `f`.
    /// Non-finite values of `f` count as 0.
    pub fn integrate(&self, f: impl Fn(f64) -> f64) -> DVec3 {
        self.samples
            .iter()
            .map(|s| {
                let v = f(s.wavelength_nm);
                s.weight * if v.is_finite() { v } else { 0.0 }
            })
            .sum()
    }
}

/// The colour of a flat thin film (index `n_film`, `thickness_nm` thick, on
/// a substrate of index `n_substrate`, in air) seen at incidence cosine
/// `cos_i`: its exact reflectance (lucent-light's
/// `thin_film_reflectance`, Airy's sum for each polarisation) at every
/// wavelength of `spectrum`, summed with the spectrum's colours. With
/// [`Spectrum::cie_1931`]`(1.0)` this is what [`render_spectral`] shades a
/// thin-film surface's film with, pixel for pixel (a test checks the
/// rendered sphere against it), and the ground truth of the thin-film
/// chart.
pub fn thin_film_color(cos_i: f64, thickness_nm: f64, n_film: f64, n_substrate: f64, spectrum: &Spectrum) -> DVec3 {
    spectrum.integrate(|l| lucent_light::optics::thin_film_reflectance(cos_i, thickness_nm, n_film, n_substrate, l))
}

/// How a dielectric's index of refraction varies with wavelength.
///
/// Any `Fn(object, base_ior, wavelength_nm) -> ior` closure is one.
pub trait Dispersion: Sync {
    /// The index of refraction of object `object` (its index in
    /// `Scene::objects`) at `wavelength_nm`, where `base_ior` is the value
    /// of its [`Surface::Dielectric`].
    fn ior(&self, object: usize, base_ior: f64, wavelength_nm: f64) -> f64;
}

/// Every wavelength sees the dielectric's own index.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct NoDispersion;

impl Dispersion for NoDispersion {
    fn ior(&self, _object: usize, base_ior: f64, _wavelength_nm: f64) -> f64 {
        base_ior
    }
}

impl<F: Fn(usize, f64, f64) -> f64 + Sync> Dispersion for F {
    fn ior(&self, object: usize, base_ior: f64, wavelength_nm: f64) -> f64 {
        self(object, base_ior, wavelength_nm)
    }
}

/// [`crate::render`] once per wavelength of `spectrum`, with indices of
/// refraction from `dispersion`, summed with the spectrum's weights.
///
/// Costs one RGB render per sample. A dispersion model that returns an
/// index that is not positive and finite is reported as
/// [`ReferenceError::Ior`], naming the object.
pub fn render_spectral(
    scene: &Scene,
    settings: &RenderSettings,
    env: &dyn Environment,
    spectrum: &Spectrum,
    dispersion: &dyn Dispersion,
) -> Result<Image, ReferenceError> {
    run(scene, settings, env, crate::Textures::NONE, Mode::Shade, |objects| {
        spectrum
            .samples()
            .iter()
            .map(|s| {
                let iors = objects
                    .iter()
                    .enumerate()
                    .map(|(i, o)| match o.surface {
                        Surface::Dielectric { ior } => {
                            let n = dispersion.ior(i, f64::from(ior), s.wavelength_nm);
                            if n.is_finite() && n > 0.0 {
                                Ok(n)
                            } else {
                                Err(ReferenceError::Ior { object: i, ior: n })
                            }
                        }
                        _ => Ok(1.0),
                    })
                    .collect::<Result<Vec<_>, _>>()?;
                Ok(Pass { wavelength_nm: Some(s.wavelength_nm), iors, weight: s.weight })
            })
            .collect()
    })
}
