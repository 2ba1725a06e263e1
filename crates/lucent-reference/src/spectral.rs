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
//! Later issues fill this in: a dispersion model for glass (Cauchy or
//! Sellmeier) and thin-film surfaces, which will read the pass's wavelength.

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
    /// colour-accurate weights (CIE matching functions) are a later issue's.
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

    /// The samples.
    pub fn samples(&self) -> &[SpectralSample] {
        &self.samples
    }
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
    run(scene, settings, env, &lucent_light::WHITE, Mode::Shade, |objects| {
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
