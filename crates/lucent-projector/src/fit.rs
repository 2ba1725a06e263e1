//! Light frusta fitted to what they must see.
//!
//! A shadow map stores depth between its near and far planes; every unit of
//! range spent on empty space is precision lost where the shadows are. So a
//! light's frustum is fitted to the geometry that casts and receives shadows:
//! near and far touch it, and (when asked) the field of view or the
//! orthographic window just contains it.

use crate::{Lens, Projector, ProjectorError};
use glam::Vec3;

/// An axis-aligned box in world space: what a frustum is fitted to when the
/// vertices themselves are too many to pass.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    /// The smallest corner.
    pub min: Vec3,
    /// The largest corner.
    pub max: Vec3,
}

impl Bounds {
    /// The box around `points`; `None` for no points.
    pub fn of(points: &[Vec3]) -> Option<Bounds> {
        let first = *points.first()?;
        Some(
            points
                .iter()
                .fold(Bounds { min: first, max: first }, |b, &p| Bounds { min: b.min.min(p), max: b.max.max(p) }),
        )
    }

    /// The eight corners.
    pub fn corners(&self) -> [Vec3; 8] {
        std::array::from_fn(|i| {
            Vec3::new(
                if i & 1 == 0 { self.min.x } else { self.max.x },
                if i & 2 == 0 { self.min.y } else { self.max.y },
                if i & 4 == 0 { self.min.z } else { self.max.z },
            )
        })
    }
}

/// The smallest depth span a fitted frustum gets, relative to the scene's
/// size: points all at one depth (a wall facing the light) still need
/// `near < far`.
const MIN_RELATIVE_SPAN: f32 = 1e-4;

/// For a perspective light, the near plane is kept at least this fraction
/// of the far one: points at (or behind) the light would otherwise pull
/// near to 0, where a perspective depth buffer has no precision at all.
const MIN_NEAR_OVER_FAR: f32 = 1e-3;

/// How much a fitted window or cone is widened, relative to the scene's
/// size (or to the cone's tangent), so that points on its edge stay inside.
const WINDOW_MARGIN: f32 = 1e-5;

/// Projector-space coordinates of `points`: (x, y, depth along the view).
fn in_light_space(frame: &lucent_math::Frame, points: &[Vec3]) -> Result<Vec<Vec3>, ProjectorError> {
    if points.is_empty() {
        return Err(ProjectorError::NothingToFit("no points were given"));
    }
    let to_light = frame.inverse();
    points
        .iter()
        .map(|&p| {
            if !p.is_finite() {
                return Err(ProjectorError::NotFinite { what: "point to fit", value: p });
            }
            let q = to_light.transform_point(p);
            Ok(Vec3::new(q.x, q.y, -q.z))
        })
        .collect()
}

/// How far a fitted near and far plane stand outside the points, relative
/// to the depth span: a point exactly on the far plane (a floor seen
/// straight down by a light fitted to it) lands at depth 1 only up to f32
/// rounding, on either side, and would be clipped by the depth pass. 0.1%
/// costs 0.2% of the depth precision.
const DEPTH_MARGIN: f32 = 1e-3;

/// `near`, `far` over the depths `d`, with the minimum span and the margin.
fn span(depths: impl Iterator<Item = f32>, scale: f32) -> (f32, f32) {
    let (near, far) = depths.fold((f32::INFINITY, f32::NEG_INFINITY), |(n, f), d| (n.min(d), f.max(d)));
    let min_span = MIN_RELATIVE_SPAN * scale.max(far.abs()).max(f32::MIN_POSITIVE);
    let (near, far) = if far - near < min_span { (near - 0.5 * min_span, far + 0.5 * min_span) } else { (near, far) };
    let margin = DEPTH_MARGIN * (far - near);
    (near - margin, far + margin)
}

fn scene_scale(points: &[Vec3]) -> f32 {
    points.iter().map(|p| p.abs().max_element()).fold(0.0, f32::max).max(1e-6)
}

/// The near and far distances of a perspective light over `local` points
/// (projector space), or an error when nothing is in front.
fn perspective_depths(local: &[Vec3], scale: f32) -> Result<(f32, f32), ProjectorError> {
    let far_depth = local.iter().map(|p| p.z).fold(f32::NEG_INFINITY, f32::max);
    if far_depth <= 0.0 {
        return Err(ProjectorError::NothingToFit("every point is behind the light"));
    }
    let floor = MIN_NEAR_OVER_FAR * far_depth;
    let (near, far) = span(local.iter().map(|p| p.z.max(floor)), scale);
    Ok((near.max(floor), far))
}

impl Projector {
    /// The same pose and field of view with near and far fitted to `points`
    /// (world space): near at the closest point in front of the light, far at
    /// the farthest. An orthographic lens keeps its window; a perspective one
    /// keeps its field of view and aspect, and its near plane stays at least
    /// 1/1000 of the far one.
    pub fn with_fitted_depth(&self, points: &[Vec3]) -> Result<Projector, ProjectorError> {
        let local = in_light_space(&self.frame(), points)?;
        let scale = scene_scale(points);
        let lens = match self.lens() {
            Lens::Perspective { fov_y, aspect, .. } => {
                let (near, far) = perspective_depths(&local, scale)?;
                Lens::Perspective { fov_y, aspect, near, far }
            }
            Lens::Orthographic { left, right, bottom, top, .. } => {
                let (near, far) = span(local.iter().map(|p| p.z), scale);
                Lens::Orthographic { left, right, bottom, top, near, far }
            }
        };
        Projector::new(self.frame(), lens)
    }

    /// The same pose, lens and far plane with the near plane pulled to
    /// `far / far_over_near`: a perspective depth map spends its precision
    /// near the light, so a smaller ratio (a near plane farther out) puts
    /// more of it where the receivers are. An orthographic lens, whose depth
    /// is linear, keeps its range. A ratio that is not finite and above 1 is
    /// [`ProjectorError::DepthRange`] naming the near plane it would give.
    pub fn with_depth_ratio(&self, far_over_near: f32) -> Result<Projector, ProjectorError> {
        let Lens::Perspective { fov_y, aspect, far, .. } = self.lens() else {
            return Ok(*self);
        };
        let near = far / far_over_near;
        if !(far_over_near.is_finite() && far_over_near > 1.0) {
            return Err(ProjectorError::DepthRange { near, far });
        }
        Projector::new(self.frame(), Lens::Perspective { fov_y, aspect, near, far })
    }

    /// A spot light at `position` aimed at `target`, fitted to `points`: the
    /// narrowest symmetric field of view (for the slide's `aspect`) that
    /// contains every point in front of the light, and near and far touching
    /// them. Points behind the light cannot be contained by any perspective
    /// frustum; they are left out of the field of view.
    pub fn fit_spot(
        position: Vec3,
        target: Vec3,
        up: Vec3,
        aspect: f32,
        points: &[Vec3],
    ) -> Result<Projector, ProjectorError> {
        if !(aspect.is_finite() && aspect > 0.0) {
            return Err(ProjectorError::Aspect(aspect));
        }
        let frame = Projector::pose(position, target, up)?;
        let local = in_light_space(&frame, points)?;
        let (near, far) = perspective_depths(&local, scene_scale(points))?;
        // tan(fov/2) >= |y| / d and >= |x| / (aspect d) for every point.
        let tan_half = local
            .iter()
            .filter(|p| p.z > 0.0)
            .map(|p| (p.y.abs() / p.z).max(p.x.abs() / (aspect * p.z)))
            .fold(0.0f32, f32::max);
        // Rounding margin so points on the edge stay inside; a cone that
        // would need 180 degrees is an error (the light is among the points).
        let fov_y = 2.0 * (tan_half * (1.0 + WINDOW_MARGIN)).max(1e-6).atan();
        Projector::new(frame, Lens::Perspective { fov_y, aspect, near, far })
    }

    /// A directional light shining along `direction`, fitted to `points`:
    /// an orthographic window that just contains them (off-centre where
    /// they are), with near and far touching them.
    pub fn fit_directional(direction: Vec3, up: Vec3, points: &[Vec3]) -> Result<Projector, ProjectorError> {
        let frame = Projector::pose_along(Vec3::ZERO, direction, up)?;
        let local = in_light_space(&frame, points)?;
        let scale = scene_scale(points);
        let (near, far) = span(local.iter().map(|p| p.z), scale);
        // The window is widened by a rounding margin, so points on its edge
        // still land inside the unit square after the f32 matrix products.
        let margin = WINDOW_MARGIN * scale;
        let (left, right) = span(local.iter().map(|p| p.x), scale);
        let (bottom, top) = span(local.iter().map(|p| p.y), scale);
        let lens = Lens::Orthographic {
            left: left - margin,
            right: right + margin,
            bottom: bottom - margin,
            top: top + margin,
            near,
            far,
        };
        Projector::new(frame, lens)
    }
}
