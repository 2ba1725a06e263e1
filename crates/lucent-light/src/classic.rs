//! The fixed-function "classic" material of OpenGL's material chart
//! (gldemos.material); twin of `classic.wgsl`.
//!
//! Unlike the lecture's shiny model, whose ambient is reflected by the
//! diffuse colour, the ambient reflectance here is its own colour, so that
//! the material chart can vary ambient, diffuse, specular and shininess
//! independently. Slots: `params.xyz` is the ambient reflectance `ka`,
//! `color` the diffuse `kd`, `specular` the specular `ks`, `exponent` the
//! shininess.

use crate::ModelDef;
use crate::lanes::{Batch, DVec3x4, Lanes, lambert4, phong4};
use crate::wgsl::Part;
use crate::{Lights, Material, ModelParams, Slots, lambert, phong, safe_normalize};
use glam::DVec3;

/// The Classic model, registered as [`crate::Model::CLASSIC`].
pub(crate) static CLASSIC: ModelDef =
    ModelDef::new("Classic", "classic(s.normal, s.position, m)", &[Part::Classic], |s, m, l, _| {
        classic(s.normal, s.position, m, l)
    })
    .in_lanes(crate::lanes::LaneShade::CLASSIC);

/// `ka * ambient + sum light.color * (kd * max(0, n.l) + ks * phong(n, l, v, e))`.
pub fn classic(normal: DVec3, position: DVec3, material: &Material, lights: &Lights) -> DVec3 {
    let n = safe_normalize(normal);
    let v = safe_normalize(-position);
    let mut out = material.params::<ClassicParams>().ambient * lights.ambient();
    for (light, l) in lights.towards(position) {
        out += light.color * (material.color * lambert(n, l) + material.specular * phong(n, l, v, material.exponent));
    }
    out
}

/// [`classic`] of four points in lanes ([`crate::Model::shade4`]): the
/// same operations in the same order a lane.
#[inline(always)]
pub(crate) fn classic4<L: Lanes>(b: &Batch<'_, L>) -> DVec3x4<L> {
    let (n, v) = (b.normal(), b.view());
    let m = b.material;
    let mut out = b.splat(m.params::<ClassicParams>().ambient) * b.ambient();
    for (color, l) in b.towards() {
        out = out
            + color
                * (b.splat(m.color).scale(lambert4(n, l))
                    + b.splat(m.specular).scale(phong4(b.t, n, l, v, m.exponent)));
    }
    out
}

impl Material {
    /// A classic material: ambient, diffuse and specular reflectance and a
    /// shininess exponent (checked: finite, exponent >= 0).
    pub fn classic(ambient: DVec3, diffuse: DVec3, specular: DVec3, shininess: f64) -> Result<Self, crate::LightError> {
        Material::new(diffuse, specular, shininess)?.with(ClassicParams { ambient })
    }
}

/// [`classic`]'s parameter: the ambient reflectance, `ka`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ClassicParams {
    /// Ambient reflectance per channel.
    pub ambient: DVec3,
}

/// Slots: `params.xyz` the ambient reflectance (`classic.wgsl`).
impl ModelParams for ClassicParams {
    fn to_slots(self) -> Slots {
        Slots { reals: self.ambient.extend(0.0), codes: [0; 4] }
    }
    fn from_slots(slots: &Slots) -> Self {
        Self { ambient: slots.reals.truncate() }
    }
}
