//! The lecture's diffuse (Lambert) model; twin of `diffuse.wgsl`.

use crate::ModelDef;
use crate::lanes::{Batch, DVec3x4, Lanes, lambert4};
use crate::wgsl::Part;
use crate::{Lights, Material, safe_normalize};
use glam::DVec3;

/// The Diffuse model, registered as [`crate::Model::DIFFUSE`].
pub(crate) static DIFFUSE: ModelDef =
    ModelDef::new("Diffuse", "diffuse(s.normal, s.position, m)", &[Part::Diffuse], |s, m, l, _| {
        diffuse(s.normal, s.position, m, l)
    })
    .in_lanes(crate::lanes::LaneShade::DIFFUSE);

/// `max(0, n . l)`: the fraction of a light's photons that a patch facing
/// `n` intercepts from direction `l` (both unit, or zero).
#[inline]
pub fn lambert(n: DVec3, l: DVec3) -> f64 {
    n.dot(l).max(0.0)
}

/// Diffuse colour at eye-space `position` with (interpolated) `normal`.
///
/// `ambient * color + sum over lights of light.color * color * max(0, n.l)`.
/// With one white light and no ambient this is the lecture's shader exactly.
/// The view vector is not used: a diffuse surface looks the same from
/// everywhere.
#[inline]
pub fn diffuse(normal: DVec3, position: DVec3, material: &Material, lights: &Lights) -> DVec3 {
    let n = safe_normalize(normal);
    let mut light = lights.ambient();
    for (l, to_light) in lights.towards(position) {
        light += l.color * lambert(n, to_light);
    }
    material.color * light
}

/// [`diffuse`] of four points in lanes ([`crate::Model::shade4`]): the same
/// operations in the same order a lane.
#[inline(always)]
pub(crate) fn diffuse4<L: Lanes>(b: &Batch<'_, L>) -> DVec3x4<L> {
    let n = b.normal();
    let mut light = b.ambient();
    for (color, to_light) in b.towards() {
        light = light + color.scale(lambert4(n, to_light));
    }
    b.splat(b.material.color) * light
}
