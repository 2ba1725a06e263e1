//! Primary rays, pinhole and thin lens.

use crate::ReferenceError;
use glam::{DQuat, DVec2, DVec3};
use lucent_light::lanes::{LANES, Lanes};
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

    /// Whether every ray leaves the eye: no lens, or one of aperture 0
    /// (then [`Self::eye_ray`] ignores its lens sample).
    pub(crate) fn is_pinhole(&self) -> bool {
        !matches!(self.lens, Some(lens) if lens.aperture_radius > 0.0)
    }

    /// [`Self::eye_ray`] of four image points of a pinhole camera
    /// ([`Self::is_pinhole`]) in `L`'s lanes: the same IEEE operations in
    /// the same order, lane by lane (glam's `normalize` is one over the
    /// square root of the dot product, times each component), so the same
    /// bits, with its seven divisions and square root done four at a time.
    /// Returns the directions' components and the ranges lane by lane, for
    /// the caller to make the traversal's rays of them without gathering
    /// them again.
    #[inline(always)]
    pub(crate) fn pinhole_rays<L: Lanes>(
        &self,
        token: L::Token,
        (px, py): ([f64; LANES], [f64; LANES]),
        out: &mut [CameraRay],
    ) -> [[f64; LANES]; 5] {
        let s = |v| L::splat(token, v);
        let (px, py) = (L::from_array(token, px), L::from_array(token, py));
        let ndc_x = s(2.0) * px / s(self.size.x) - s(1.0);
        let ndc_y = s(1.0) - s(2.0) * py / s(self.size.y);
        let (x, y, z) = (ndc_x / s(self.scale.x), ndc_y / s(self.scale.y), s(-1.0));
        let recip = s(1.0) / (x * x + y * y + z * z).sqrt();
        let (dx, dy, dz) = (x * recip, y * recip, z * recip);
        let depth_per_t = dz.neg();
        let (t_min, t_max) = (s(self.near) / depth_per_t, s(self.far) / depth_per_t);
        let (dx, dy, dz, t_min, t_max) =
            (dx.to_array(), dy.to_array(), dz.to_array(), t_min.to_array(), t_max.to_array());
        for (i, ray) in out.iter_mut().enumerate().take(LANES) {
            *ray = CameraRay {
                origin: DVec3::ZERO,
                dir: DVec3::new(dx[i], dy[i], dz[i]),
                t_min: t_min[i],
                t_max: t_max[i],
            };
        }
        [dx, dy, dz, t_min, t_max]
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampling::Rng;

    /// `pinhole_rays` makes `eye_ray`'s rays bit for bit, in lucent-light's
    /// arrays and in AVX registers (where the CPU has them), with a lens of
    /// aperture 0 and without, at odd image sizes.
    #[test]
    fn pinhole_rays_in_lanes_are_eye_rays_bit_for_bit() {
        let camera = Camera::looking_at(glam::Vec3::new(0.3, 1.5, 4.0), glam::Vec3::ZERO, 0.9);
        let lens = Lens { aperture_radius: 0.0, focus_distance: 2.0 };
        let mut rng = Rng::new(7);
        for (w, h, lens) in [(256, 256, None), (31, 17, Some(lens)), (1, 1000, None)] {
            let rays = CameraRays::new(&camera, w, h, lens).unwrap();
            assert!(rays.is_pinhole());
            for _ in 0..200 {
                let px: [f64; LANES] = std::array::from_fn(|_| rng.next_f64() * f64::from(w));
                let py: [f64; LANES] = std::array::from_fn(|_| rng.next_f64() * f64::from(h));
                let want: Vec<CameraRay> = (0..LANES).map(|i| rays.eye_ray(px[i], py[i], DVec2::splat(0.5))).collect();
                let bits = |r: &CameraRay| [r.dir.x, r.dir.y, r.dir.z, r.t_min, r.t_max, r.origin.x].map(f64::to_bits);
                let mut got = [want[0]; LANES];
                rays.pinhole_rays::<lucent_light::lanes::F64x4>((), (px, py), &mut got);
                assert!(got.iter().zip(&want).all(|(a, b)| bits(a) == bits(b)), "arrays at {px:?} {py:?}");
                #[cfg(target_arch = "x86_64")]
                if let Some(v3) = pulp::x86::V3::try_new() {
                    let mut got = [want[0]; LANES];
                    v3.vectorize(|| rays.pinhole_rays::<crate::shade_lanes::Avx>(v3, (px, py), &mut got));
                    assert!(got.iter().zip(&want).all(|(a, b)| bits(a) == bits(b)), "AVX at {px:?} {py:?}");
                }
            }
        }
    }
}
