//! A thin-lens camera: what a real lens adds to the pinhole, the blur of
//! everything off the plane in focus (depth of field).
//!
//! The model is the one lucent-reference traces (its `Lens`): the aperture
//! is a disc of radius `A = f / (2 N)` at the pinhole, every ray through it
//! meets the pinhole ray on the plane at `focus_distance`, and the image is
//! the pinhole image of that plane. The field of view follows from the
//! sensor and the image distance `f' = f F / (F - f)`, as in a camera
//! focused at `F`. The circle of confusion is written once here and once in
//! `lucent-multipass`'s `dof/dof.wgsl` (`circle_of_confusion`), and a test checks the
//! two against each other.

use crate::SceneError;
use glam::Vec2;

/// A lens in scene units of metres, its focal length and sensor in millimetres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThinLens {
    /// Focal length, millimetres (> 0).
    pub focal_length_mm: f64,
    /// Distance to the plane in focus, metres, along the view axis (> the focal length).
    pub focus_distance: f64,
    /// The f-number `N = f / D`; infinite is a pinhole.
    pub f_stop: f64,
    /// Sensor height, millimetres (> 0); 24 is full frame.
    pub sensor_height_mm: f64,
}

impl ThinLens {
    /// A 50 mm lens on a full-frame sensor.
    pub fn new(focal_length_mm: f64, focus_distance: f64, f_stop: f64) -> Result<Self, SceneError> {
        let lens = Self { focal_length_mm, focus_distance, f_stop, sensor_height_mm: 24.0 };
        lens.validate()?;
        Ok(lens)
    }

    /// Checks every parameter, naming the first that is unusable.
    pub fn validate(&self) -> Result<(), SceneError> {
        let bad = |what: &'static str, value: f64, expect: &'static str| Err(SceneError::Lens { what, value, expect });
        if !(self.focal_length_mm.is_finite() && self.focal_length_mm > 0.0) {
            return bad("focal_length", self.focal_length_mm, "a positive number of millimetres");
        }
        if !(self.sensor_height_mm.is_finite() && self.sensor_height_mm > 0.0) {
            return bad("sensor_height", self.sensor_height_mm, "a positive number of millimetres");
        }
        if !(self.focus_distance.is_finite() && self.focus_distance > self.focal_length_mm * 1e-3) {
            return bad("focus_distance", self.focus_distance, "a distance in metres beyond the focal length");
        }
        if self.f_stop.is_nan() || self.f_stop <= 0.0 {
            return bad("f_stop", self.f_stop, "a positive f-number (infinity is a pinhole)");
        }
        Ok(())
    }

    /// The aperture's radius `f / (2 N)` in metres (0 for an infinite f-stop).
    pub fn aperture_radius(&self) -> f64 {
        if self.f_stop.is_infinite() { 0.0 } else { self.focal_length_mm * 1e-3 / (2.0 * self.f_stop) }
    }

    /// The vertical field of view, radians: the sensor seen from the image
    /// distance `f F / (F - f)`.
    pub fn fov_y(&self) -> f64 {
        let f = self.focal_length_mm * 1e-3;
        let image_distance = f * self.focus_distance / (self.focus_distance - f);
        2.0 * (self.sensor_height_mm * 1e-3 / (2.0 * image_distance)).atan()
    }

    /// The radius, in pixels of an image `height` pixels tall, of the disc a
    /// point at eye depth `depth` (metres along the view axis) blurs into:
    /// `A |z - F| / (F z)` on the image plane at unit distance, scaled by the
    /// pixels per unit there. 0 on the focal plane and for a pinhole; grows
    /// without bound towards the lens, and to `A / F` of that scale at infinity.
    pub fn circle_of_confusion(&self, depth: f64, height: u32) -> f64 {
        circle_of_confusion(self.coc_scale(height), self.focus_distance, depth)
    }

    /// `A / F` times the pixels per unit at unit distance, `height / (2
    /// tan(fov / 2))`: the factor [`circle_of_confusion`] takes, which the
    /// GPU receives as a uniform.
    pub fn coc_scale(&self, height: u32) -> f64 {
        let pixels_per_unit = f64::from(height) / (2.0 * (self.fov_y() * 0.5).tan());
        self.aperture_radius() / self.focus_distance * pixels_per_unit
    }

    /// Point `sample` in [0, 1)^2 of the aperture (concentric disc mapping),
    /// metres in the lens plane: where an accumulation pass puts its pinhole.
    pub fn aperture_point(&self, sample: Vec2) -> Vec2 {
        concentric_disk(sample) * self.aperture_radius() as f32
    }

    /// `camera` with this lens's field of view (the sensor behind the lens
    /// sees what a pinhole at its centre would).
    pub fn camera(&self, camera: &crate::Camera) -> crate::Camera {
        let mut c = *camera;
        c.lens.fov_y = self.fov_y() as f32;
        c
    }

    /// `n` pinholes spread evenly over the aperture (metres in the lens
    /// plane) on a Fibonacci spiral, which covers the disc more evenly than
    /// random points for any `n`; the centre alone for a pinhole lens.
    pub fn aperture_spiral(&self, n: u32) -> Vec<Vec2> {
        /// The golden angle, radians: successive points of the spiral.
        const GOLDEN_ANGLE: f32 = 2.399_963_3;
        let radius = self.aperture_radius() as f32;
        if radius == 0.0 {
            return vec![Vec2::ZERO];
        }
        (0..n.max(1))
            .map(|k| {
                let r = ((k as f32 + 0.5) / n as f32).sqrt() * radius;
                let a = k as f32 * GOLDEN_ANGLE;
                Vec2::new(a.cos(), a.sin()) * r
            })
            .collect()
    }
}

/// The circle of confusion's radius in pixels for eye depth `depth`, focus
/// distance `focus` and `scale` ([`ThinLens::coc_scale`]): `scale |z - F| / z`.
/// Depths at or behind the eye (z <= 0) have no image; they get 0.
pub fn circle_of_confusion(scale: f64, focus: f64, depth: f64) -> f64 {
    if depth.is_nan() || depth <= 0.0 {
        return 0.0;
    }
    scale * (depth - focus).abs() / depth
}

/// Shirley and Chiu's concentric mapping of the unit square onto the unit
/// disc (the mapping lucent-reference samples its lens with).
pub fn concentric_disk(u: Vec2) -> Vec2 {
    let o = u * 2.0 - Vec2::ONE;
    if o == Vec2::ZERO {
        return Vec2::ZERO;
    }
    let (r, theta) = if o.x.abs() > o.y.abs() {
        (o.x, std::f32::consts::FRAC_PI_4 * (o.y / o.x))
    } else {
        (o.y, std::f32::consts::FRAC_PI_2 - std::f32::consts::FRAC_PI_4 * (o.x / o.y))
    };
    Vec2::new(theta.cos(), theta.sin()) * r
}
