//! Primary rays, pinhole and thin lens.

use crate::ReferenceError;
use glam::{DQuat, DVec2, DVec3};
use lucent_scene::Camera;

/// A thin lens in front of the pinhole: points at `focus_distance` are sharp,
/// others blur into discs that grow with `aperture_radius`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lens {
    /// Radius of the aperture in scene units; 0 is a pinhole.
    pub aperture_radius: f64,
    /// Eye-space depth (distance along the view axis) of the plane in focus.
    pub focus_distance: f64,
}

impl Lens {
    /// Checks the parameters, naming them if they are unusable.
    pub fn validate(&self) -> Result<(), ReferenceError> {
        let ok = self.aperture_radius.is_finite()
            && self.aperture_radius >= 0.0
            && self.focus_distance.is_finite()
            && self.focus_distance > 0.0;
        if ok {
            Ok(())
        } else {
            Err(ReferenceError::Lens { aperture_radius: self.aperture_radius, focus_distance: self.focus_distance })
        }
    }
}

/// A ray in eye space together with the distances it may hit within.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CameraRay {
    /// Start: the eye (the origin) for a pinhole, a point on the lens otherwise.
    pub origin: DVec3,
    /// Unit direction.
    pub dir: DVec3,
    /// Distance at which the ray crosses the near plane.
    pub t_min: f64,
    /// Distance at which the ray crosses the far plane.
    pub t_max: f64,
}

/// The primary rays of a camera for an image of a given size: the rays the
/// renderer traces, exposed so that tests can intersect them analytically.
///
/// Pixel `(x, y)` has its top-left corner at `(x, y)`, y down, and its centre
/// at `(x + 0.5, y + 0.5)`, as a rasteriser samples it. The direction comes
/// from the same f32 matrix the GPU uses (`lucent_math::perspective_wgpu`):
/// NDC `(2 px / w - 1, 1 - 2 py / h)` divided by its x and y scales, at depth
/// -1. Hits are clipped to eye depths between the near and far planes, as
/// the GPU clips them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CameraRays {
    scale: DVec2,
    size: DVec2,
    near: f64,
    far: f64,
    lens: Option<Lens>,
    rotation: DQuat,
    position: DVec3,
}

impl CameraRays {
    /// Rays of `camera` for a `width x height` image, through `lens` if given.
    pub fn new(camera: &Camera, width: u32, height: u32, lens: Option<Lens>) -> Result<Self, ReferenceError> {
        let projection = camera.projection().map_err(ReferenceError::Camera)?;
        let frame = camera.frame;
        if !(frame.rotation.is_finite() && frame.origin.is_finite() && frame.rotation.length_squared() > 0.0) {
            return Err(ReferenceError::CameraFrame {
                rotation: frame.rotation.to_array(),
                origin: frame.origin.to_array(),
            });
        }
        if let Some(l) = lens {
            l.validate()?;
        }
        if width == 0 || height == 0 {
            return Err(ReferenceError::ImageSize { width, height, max: crate::render::MAX_PIXELS });
        }
        // The GPU's own matrix (lucent_math::perspective_wgpu), so the same
        // rounding of its f32 entries.
        let p = projection;
        Ok(Self {
            scale: DVec2::new(f64::from(p.x_axis.x), f64::from(p.y_axis.y)),
            size: DVec2::new(f64::from(width), f64::from(height)),
            near: f64::from(camera.lens.near),
            far: f64::from(camera.lens.far),
            lens,
            rotation: frame.rotation.as_dquat().normalize(),
            position: frame.origin.as_dvec3(),
        })
    }

    /// The eye-space ray through image point `(px, py)` (pixel units, y
    /// down), through the lens point picked by `lens_sample` in [0, 1)^2.
    /// Without a lens, or with aperture 0, `lens_sample` is ignored and the
    /// ray is exactly the pinhole ray.
    pub fn eye_ray(&self, px: f64, py: f64, lens_sample: DVec2) -> CameraRay {
        let ndc = DVec2::new(2.0 * px / self.size.x - 1.0, 1.0 - 2.0 * py / self.size.y);
        let pinhole = (ndc / self.scale).extend(-1.0);
        let (origin, dir) = match self.lens {
            Some(lens) if lens.aperture_radius > 0.0 => {
                // Every ray through the lens meets the pinhole ray on the focal plane.
                let focus = pinhole * lens.focus_distance;
                let origin = (lens.aperture_radius * crate::sampling::concentric_disk(lens_sample)).extend(0.0);
                (origin, (focus - origin).normalize())
            }
            _ => (DVec3::ZERO, pinhole.normalize()),
        };
        // dir.z < 0 always: the focal plane lies in front of the lens.
        let depth_per_t = -dir.z;
        CameraRay { origin, dir, t_min: self.near / depth_per_t, t_max: self.far / depth_per_t }
    }

    /// [`Self::eye_ray`] in world coordinates: `(origin, unit direction)`.
    pub fn world_ray(&self, px: f64, py: f64, lens_sample: DVec2) -> (DVec3, DVec3) {
        let r = self.eye_ray(px, py, lens_sample);
        (self.position + self.rotation * r.origin, self.rotation * r.dir)
    }

    /// An eye-space direction in world coordinates.
    pub fn to_world(&self, dir_eye: DVec3) -> DVec3 {
        self.rotation * dir_eye
    }
}
