//! The ground truth of shadow mapping: how much of a light each pixel's
//! surface point sees, by shadow rays, in the eye pass's own pixels.

use crate::render::Mode;
use crate::{Image, Prepared, ReferenceError, RenderSettings};
use glam::DVec3;
use lucent_scene::Scene;

/// A disc light (a point light when `radius` is 0), in world space, facing
/// along `axis` (the spot light's direction).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiscLight {
    /// The disc's centre: where a point light stands.
    pub center: DVec3,
    /// The direction the light shines (the disc's normal), any length but zero.
    pub axis: DVec3,
    /// Radius in world units, >= 0.
    pub radius: f64,
    /// Shadow rays per point, >= 1, spread over the disc on a jittered
    /// grid (one ray, to the centre, for a point light).
    pub samples: u32,
}

impl DiscLight {
    /// A point light at `center`.
    pub fn point(center: DVec3) -> Self {
        Self { center, axis: DVec3::NEG_Y, radius: 0.0, samples: 1 }
    }

    fn validate(&self) -> Result<(), ReferenceError> {
        if !(self.center.is_finite() && self.axis.is_finite() && self.axis.length_squared() > 0.0) {
            return Err(ReferenceError::Light(format!(
                "disc light centre {:?} and axis {:?} must be finite, the axis not zero",
                self.center, self.axis
            )));
        }
        if !(self.radius.is_finite() && self.radius >= 0.0) {
            return Err(ReferenceError::Light(format!(
                "disc light radius {} must be finite and >= 0 (0 is a point light)",
                self.radius
            )));
        }
        if self.samples == 0 {
            return Err(ReferenceError::ZeroSamples { what: "DiscLight::samples" });
        }
        Ok(())
    }
}

/// For every pixel, in its red channel, the fraction of `light`'s shadow
/// rays that reach the surface point it sees (0 where the point faces away
/// from the light's centre and the disc is all below its plane); 1 where
/// the pixel sees nothing. Green holds the index + 1 of the object the pixel
/// sees (0 for none), blue 1 where the point is a receiver: it faces the
/// light's centre and, when the scene has a shadow light
/// (`Scene::shadow`), lies inside its cone.
///
/// Rays leave from the same surface points, through the same pixel centres,
/// as the GPU's eye pass (`settings.samples_per_pixel` should be 1), so the
/// result compares pixel for pixel with a shadow map's visibility.
pub fn light_visibility(scene: &Scene, settings: &RenderSettings, light: &DiscLight) -> Result<Image, ReferenceError> {
    light.validate()?;
    settings.validate()?;
    Prepared::new(scene)?.light_visibility(settings, light)
}

impl Prepared<'_> {
    /// [`light_visibility`] of the prepared scene.
    pub fn light_visibility(&self, settings: &RenderSettings, light: &DiscLight) -> Result<Image, ReferenceError> {
        light.validate()?;
        let view = self.scene().camera.view().as_dmat4();
        let eye = DiscLight {
            center: view.transform_point3(light.center),
            axis: view.transform_vector3(light.axis).normalize(),
            ..*light
        };
        self.run(settings, &crate::Uniform(DVec3::ZERO), crate::Textures::NONE, Mode::Visibility(eye))
    }
}
