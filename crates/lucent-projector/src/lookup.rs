//! The fragment side of projective texturing: the lecture's `texture2DProj`,
//! with the cases it leaves to the programmer made explicit.

use glam::{DVec2, DVec4};

/// Where a point lands on the slide, from its texture coordinates
/// `(u w, v w, z, w)` (the texture matrix times the point).
///
/// The WGSL twin is `projective_lookup` in lucent-light's `projector.wgsl`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ProjectiveLookup {
    /// `w <= 0` (or not finite): the point is behind the projector (or on
    /// its centre plane). Dividing anyway gives the back-projection the
    /// lecture warns about: a mirrored copy of the slide behind the projector.
    Behind,
    /// In front of the projector, but `(u, v)` lies outside the unit square:
    /// the slide does not reach the point (a border colour, or no light).
    Outside {
        /// The texture coordinates after the divide.
        uv: DVec2,
        /// Projector depth after the divide (wgpu [0, 1] inside the frustum).
        depth: f64,
    },
    /// On the slide: read the texture at `uv`.
    Inside {
        /// The texture coordinates after the divide, in [0, 1]^2.
        uv: DVec2,
        /// Projector depth after the divide (the shadow-map comparison value).
        depth: f64,
    },
}

impl ProjectiveLookup {
    /// Divides by w where that is meaningful.
    pub fn of(q: DVec4) -> Self {
        // A NaN w fails `is_finite`.
        if q.w <= 0.0 || !q.is_finite() {
            return ProjectiveLookup::Behind;
        }
        let uv = DVec2::new(q.x / q.w, q.y / q.w);
        let depth = q.z / q.w;
        // A tiny w over a finite numerator can still overflow.
        if !uv.is_finite() || !depth.is_finite() {
            return ProjectiveLookup::Behind;
        }
        let inside = (0.0..=1.0).contains(&uv.x) && (0.0..=1.0).contains(&uv.y);
        if inside { ProjectiveLookup::Inside { uv, depth } } else { ProjectiveLookup::Outside { uv, depth } }
    }

    /// The texture coordinates to read, if the point is on the slide.
    pub fn uv(&self) -> Option<DVec2> {
        match *self {
            ProjectiveLookup::Inside { uv, .. } => Some(uv),
            _ => None,
        }
    }
}
