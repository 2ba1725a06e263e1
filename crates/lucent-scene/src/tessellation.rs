//! How finely to cut a curved procedural mesh for the size it has on
//! screen: no finer than its silhouette needs to stay within a stated
//! distance, in pixels, of the true surface.
//!
//! A circle of radius `r` cut into `n` equal chords departs from them by at
//! most the sagitta `r (1 - cos(pi / n))`, at each chord's middle. So a
//! sphere or torus whose radius covers `r_px` pixels stays within `e`
//! pixels of its triangles with the smallest `n` for which
//! `r_px (1 - cos(pi / n)) <= e`: `n` grows as `pi sqrt(r_px / (2 e))`, so a
//! sphere four times as large on screen needs twice the segments.

use crate::{Camera, MAX_DIVISIONS, Mesh};
use glam::Vec3;

/// How far a tessellated surface may depart from the true one: its
/// silhouette by at most `max_error_px` pixels on screen, and neighbouring
/// vertex normals by at most `max_normal_step` radians.
///
/// The second bound is there because the silhouette is not all a viewer
/// sees: shading interpolates the vertex normals across each facet, and
/// wide facets shade visibly differently from the true surface. Cut for
/// half a pixel alone, the `shiny` sphere at 256x256 drops from 48 to 22
/// segments and its image moves from FLIP mean 0.0022 to 0.0155 against the
/// traced 48-segment sphere, a facet grid in the difference image.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScreenTolerance {
    /// Pixels; values that are not above zero or not finite are taken as
    /// half a pixel.
    pub max_error_px: f32,
    /// Radians between neighbouring vertex normals around a circle; values
    /// that are not above zero or not finite are taken as the default.
    pub max_normal_step: f32,
}

/// The default normal step: 7.5 degrees, 48 segments to a circle, where
/// lucent's goldens and their traced references agree.
const NORMAL_STEP: f32 = std::f32::consts::TAU / 48.0;

impl Default for ScreenTolerance {
    /// Half a pixel (below what rasterisation's own sampling shows) and
    /// 7.5 degrees between normals.
    fn default() -> Self {
        Self { max_error_px: 0.5, max_normal_step: NORMAL_STEP }
    }
}

impl ScreenTolerance {
    /// A tolerance of `max_error_px` pixels with the default normal step.
    pub fn pixels(max_error_px: f32) -> Self {
        Self { max_error_px, ..Self::default() }
    }

    fn error_px(self) -> f32 {
        if self.max_error_px.is_finite() && self.max_error_px > 0.0 { self.max_error_px } else { 0.5 }
    }

    fn normal_step(self) -> f32 {
        let s = self.max_normal_step;
        if s.is_finite() && s > 0.0 { s } else { NORMAL_STEP }
    }

    /// The fewest equal chords (3 to [`MAX_DIVISIONS`]) that keep a circle
    /// of `radius_px` pixels within both bounds.
    pub fn circle_segments(self, radius_px: f32) -> u32 {
        let by_normals = (std::f64::consts::TAU / f64::from(self.normal_step())).ceil();
        let e = self.error_px();
        let by_silhouette = if !radius_px.is_finite() {
            f64::from(MAX_DIVISIONS)
        } else if radius_px <= e {
            3.0
        } else {
            // 1 - cos(pi / n) <= e / r  <=>  n >= pi / acos(1 - e / r).
            (std::f64::consts::PI / (1.0 - f64::from(e) / f64::from(radius_px)).acos()).ceil()
        };
        (by_silhouette.max(by_normals).min(f64::from(MAX_DIVISIONS)) as u32).clamp(3, MAX_DIVISIONS)
    }
}

/// The largest distance between a circle of `radius` and `n` equal chords
/// of it.
pub fn chord_error(radius: f32, n: u32) -> f32 {
    radius * (1.0 - (std::f32::consts::PI / n.max(1) as f32).cos())
}

/// Pixels per world unit at the point `at`, nearest `within` of it to the
/// eye, seen by `camera` in a viewport `height` pixels tall: what a length
/// there covers on screen at most (the nearest point of an object's bound is
/// where it looks largest). Points at or behind the eye give the largest
/// finite scale, so a mesh around the camera is cut as finely as allowed.
pub fn pixels_per_unit(camera: &Camera, height: u32, at: Vec3, within: f32) -> f32 {
    let distance = (at - camera.frame.origin).length() - within.max(0.0);
    let focal = height as f32 / (2.0 * (camera.lens.fov_y * 0.5).tan().max(1e-6));
    if distance > camera.lens.near { focal / distance } else { focal / camera.lens.near.max(1e-6) }
}

/// The farthest, in a mesh's own units, its surface may move and stay
/// within `tolerance_px` pixels of where it was on a target `height`
/// pixels tall, for a mesh inside `bounds` drawn with `to_clip` (object to
/// clip space): the bound a level of detail must meet
/// ([`crate::LevelsOfDetail::choose`]). Any projection: a unit displacement
/// moves normalised device y by at most `(|row1| + |y/w| |row3|) / w`, and
/// `|y/w| <= 1` where it is seen, so the nearest `w` of the bounding sphere
/// gives the largest scale (x likewise, with a square pixel). Zero, full
/// detail, where the sphere reaches the eye plane or the input is not
/// finite.
pub fn allowed_error(to_clip: glam::Mat4, height: u32, bounds: crate::Aabb, tolerance_px: f32) -> f32 {
    let center = (bounds.min + bounds.max) * 0.5;
    let radius = (bounds.max - bounds.min).length() * 0.5;
    let row = |i: usize| to_clip.row(i);
    let w_gradient = row(3).truncate().length();
    let nearest_w = row(3).dot(center.extend(1.0)) - radius * w_gradient;
    let scale = row(0).truncate().length().max(row(1).truncate().length()) + w_gradient;
    let pixels_per_unit = 0.5 * height as f32 * scale / nearest_w;
    let allowed = tolerance_px / pixels_per_unit;
    if nearest_w > 0.0 && allowed.is_finite() && allowed > 0.0 { allowed } else { 0.0 }
}

impl Mesh {
    /// A sphere cut as finely as `pixels_per_unit` (from [`pixels_per_unit`])
    /// and `tolerance` need: segments around, half as many rings.
    pub fn sphere_on_screen(radius: f32, pixels_per_unit: f32, tolerance: ScreenTolerance) -> Mesh {
        let segments = tolerance.circle_segments(radius.abs() * pixels_per_unit);
        Mesh::sphere(radius, segments, segments.div_ceil(2))
    }

    /// A torus cut as finely as its screen size needs: segments around the
    /// ring for the outer radius `major + minor`, sides around the tube for
    /// `minor`.
    pub fn torus_on_screen(major: f32, minor: f32, pixels_per_unit: f32, tolerance: ScreenTolerance) -> Mesh {
        let segments = tolerance.circle_segments((major.abs() + minor.abs()) * pixels_per_unit);
        let sides = tolerance.circle_segments(minor.abs() * pixels_per_unit);
        Mesh::torus(major, minor, segments, sides)
    }
}
