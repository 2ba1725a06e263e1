//! The lecture's shiny (Phong) model; twin of `shiny.wgsl`.

use crate::ModelDef;
use crate::lanes::{Batch, DVec3x4, Lanes, lambert4, phong4};
use crate::wgsl::Part;
use crate::{Lights, Material, bounce, lambert, safe_normalize, safe_pow};
use glam::DVec3;

/// The Shiny model, registered as [`crate::Model::SHINY`].
pub(crate) static SHINY: ModelDef =
    ModelDef::new("Shiny", "shiny(s.normal, s.position, m)", &[Part::Shiny], |s, m, l, _| {
        shiny(s.normal, s.position, m, l)
    })
    .in_lanes(crate::lanes::LaneShade::SHINY);

/// `pow(max(0, B(l) . v), e)`: how well the light's bounce vector lines up
/// with the view vector. `n`, `l` and `v` are unit (or zero).
///
/// As in the lecture, the highlight is not masked where `n . l < 0`; there
/// the bounce vector points below the surface and the term is nearly zero.
/// A zero normal (where opposite vertex normals cancel) has no bounce
/// vector and no highlight.
pub fn phong(n: DVec3, l: DVec3, v: DVec3, exponent: f64) -> f64 {
    if n == DVec3::ZERO {
        return 0.0;
    }
    let r = safe_normalize(bounce(l, n));
    safe_pow(r.dot(v).max(0.0), exponent)
}

/// Shiny colour at eye-space `position` with (interpolated) `normal`.
///
/// ```text
/// color * (ambient + sum light.color * max(0, n.l)) + specular * sum light.color * phong(n, l, v, exponent)
/// ```
/// with `v = -position`. With one white light, `ambient = 0.2`, `specular = 0.4` and exponent 64
/// this is the lecture's shader exactly.
pub fn shiny(normal: DVec3, position: DVec3, material: &Material, lights: &Lights) -> DVec3 {
    let n = safe_normalize(normal);
    let v = safe_normalize(-position);
    let mut diffuse = lights.ambient();
    let mut specular = DVec3::ZERO;
    for (light, l) in lights.towards(position) {
        diffuse += light.color * lambert(n, l);
        specular += light.color * phong(n, l, v, material.exponent);
    }
    material.color * diffuse + material.specular * specular
}

/// [`shiny`] of four points in lanes ([`crate::Model::shade4`]): the same
/// operations in the same order a lane.
#[inline(always)]
pub(crate) fn shiny4<L: Lanes>(b: &Batch<'_, L>) -> DVec3x4<L> {
    let (n, v) = (b.normal(), b.view());
    let mut diffuse = b.ambient();
    let mut specular = b.splat(DVec3::ZERO);
    for (color, l) in b.towards() {
        diffuse = diffuse + color.scale(lambert4(n, l));
        specular = specular + color.scale(phong4(b.t, n, l, v, b.material.exponent));
    }
    b.splat(b.material.color) * diffuse + b.splat(b.material.specular) * specular
}
