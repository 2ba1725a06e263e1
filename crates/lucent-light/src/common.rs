//! Types and numeric guards shared by every model; twin of `common.wgsl`.

use crate::{LightError, ModelParams, Slots};
use glam::{DMat3, DMat4, DVec2, DVec3, DVec4};

/// How many lights the shaders' uniform array holds.
pub const MAX_LIGHTS: usize = 8;

/// Squared lengths at or below this are treated as zero by [`safe_normalize`].
///
/// The same constant appears in `common.wgsl`. It is far below any length a
/// mesh produces, yet far above f32's smallest normal number, so
/// `inverseSqrt` of a length that passes it cannot overflow.
pub(crate) const NORMALIZE_EPSILON: f64 = 1e-30;

/// A light as the shaders see it, in eye coordinates.
///
/// `position` is homogeneous, which lets one formula serve both kinds of
/// light: a point light has `w = 1` and the vector to the light is
/// `position.xyz - p`; a directional light has `w = 0` and `position.xyz` is
/// the (constant) direction towards it, as the lecture's "toLight" uniform.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    /// Eye-space position (w = 1) or direction towards the light (w = 0).
    pub position: DVec4,
    /// RGB intensity; the lecture's implicit white light is `(1, 1, 1)`.
    pub color: DVec3,
}

impl Light {
    /// A directional light's unit direction where it is
    /// [`Light::to_light`] of every finite point, bit for bit: `xyz - p * 0`
    /// is `xyz` only where no component is zero (else the zero's sign
    /// depends on `p`). `None` for a point light and for such a direction.
    pub fn fixed_direction(&self) -> Option<DVec3> {
        let xyz = self.position.truncate();
        (self.position.w == 0.0 && xyz.cmpne(DVec3::ZERO).all()).then(|| safe_normalize(xyz))
    }

    /// A point light at `position` (eye space).
    pub fn point(position: DVec3, color: DVec3) -> Self {
        Self { position: position.extend(1.0), color }
    }

    /// A directional light shining from direction `to_light` (eye space).
    pub fn directional(to_light: DVec3, color: DVec3) -> Self {
        Self { position: to_light.extend(0.0), color }
    }

    /// Unit vector from the surface point `p` towards the light, or zero if
    /// the light sits on the point.
    #[inline]
    pub fn to_light(&self, p: DVec3) -> DVec3 {
        safe_normalize(self.position.truncate() - p * self.position.w)
    }
}

/// The lights of a scene plus its ambient term.
#[derive(Clone, Debug, PartialEq)]
pub struct Lights {
    /// Ambient light colour. The models reflect it by the surface colour,
    /// which is the lecture's "crude" model of indirect light: with one
    /// white light and `ambient = 0.2`, `shiny` is exactly the lecture's
    /// `uColor * (diffuse + 0.2)`.
    ambient: DVec3,
    items: Vec<Light>,
    /// Each directional light's unit direction (`to_light` from any
    /// finite point), worked out once: every shaded point needs it.
    directions: [Option<DVec3>; MAX_LIGHTS],
    /// Eye to world rotation, for models that look up an environment map
    /// stored in world directions (the mirror, glass): the lecture's "frame
    /// changes may be needed". The identity unless a scene sets it.
    pub environment: DMat3,
    /// The eye's position in the world, so that models can place a point in
    /// the world (parallax-corrected environment lookups need it).
    pub eye_world: DVec3,
    /// A box standing in for the surroundings a cube map was captured in,
    /// for parallax correction (Lagarde 2012); `None` looks cube maps up as
    /// if the surroundings were infinitely far.
    pub proxy: Option<EnvironmentProxy>,
    /// The slide projector the `projected` model reads, if the scene has one.
    pub projector: Option<SlideProjector>,
    /// The shadow map the `shadowed` model reads for the first light, if
    /// the scene has one.
    pub shadow: Option<crate::ShadowLookup>,
}

/// A slide projector as the models see it: one matrix from the eye-space
/// position they already have to the slide's texture coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlideProjector {
    /// `remap * Ps * Ms * inverse(view)`: eye-space position -> `(u w, v w,
    /// depth, w)` (`lucent_projector::Projector::eye_texture_matrix`).
    pub eye_to_texture: DMat4,
    /// Points behind the projector (w <= 0) get no slide. Off divides
    /// anyway, which throws a mirrored copy of the slide behind the
    /// projector: the back-projection the lecture warns about.
    pub reject_behind: bool,
}

/// The box a cube map's surroundings are approximated by, in world
/// coordinates, and the point the cube map was captured from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnvironmentProxy {
    /// Smallest corner of the box.
    pub min: DVec3,
    /// Largest corner.
    pub max: DVec3,
    /// Where the six faces were rendered from.
    pub probe: DVec3,
}

impl Lights {
    /// Up to [`MAX_LIGHTS`] lights; each input must be finite.
    pub fn new(ambient: DVec3, items: Vec<Light>) -> Result<Self, LightError> {
        if items.len() > MAX_LIGHTS {
            return Err(LightError::TooManyLights { count: items.len(), max: MAX_LIGHTS });
        }
        check_finite("ambient", ambient.extend(0.0))?;
        for l in &items {
            check_finite("light position", l.position)?;
            check_finite("light colour", l.color.extend(0.0))?;
        }
        let mut directions = [None; MAX_LIGHTS];
        for (d, l) in directions.iter_mut().zip(&items) {
            *d = l.fixed_direction();
        }
        Ok(Self {
            ambient,
            items,
            directions,
            environment: DMat3::IDENTITY,
            eye_world: DVec3::ZERO,
            proxy: None,
            projector: None,
            shadow: None,
        })
    }

    /// Each light with its unit direction from `position`
    /// ([`Light::to_light`], the same bits): a directional light's is
    /// worked out once, when the lights are made.
    #[inline]
    pub fn towards(&self, position: DVec3) -> impl Iterator<Item = (&Light, DVec3)> {
        let finite = position.is_finite();
        self.items.iter().zip(&self.directions).map(move |(l, d)| match d {
            Some(d) if finite => (l, *d),
            _ => (l, l.to_light(position)),
        })
    }

    /// Light `i`'s fixed direction ([`Light::fixed_direction`]), worked
    /// out when the lights were made.
    #[inline(always)]
    pub(crate) fn direction(&self, i: usize) -> Option<DVec3> {
        self.directions[i]
    }

    /// The ambient light colour (finite: [`Lights::new`] and
    /// [`Lights::set_ambient`] check it).
    #[inline]
    pub fn ambient(&self) -> DVec3 {
        self.ambient
    }

    /// Replaces the ambient light colour, which must be finite.
    pub fn set_ambient(&mut self, ambient: DVec3) -> Result<(), LightError> {
        check_finite("ambient", ambient.extend(0.0))?;
        self.ambient = ambient;
        Ok(())
    }

    /// The lights, without the ambient term.
    pub fn items(&self) -> &[Light] {
        &self.items
    }
}

/// A surface's reflectance, shared by the models (each uses what it needs).
///
/// One struct serves every model so that one uniform layout and one
/// pipeline layout serve every forward pipeline. What only one model reads
/// (glass's index, a film's thickness) is that model's parameter type,
/// given with [`Material::with`] and read with [`Material::params`]; the
/// constructors (`Material::classic`, `Material::glass`, ...) give it too.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Diffuse colour, the lecture's `uColor`.
    pub color: DVec3,
    /// Specular colour; the lecture's plastic uses white 0.4, independent of
    /// `color`, because plastic highlights take the light's colour.
    pub specular: DVec3,
    /// Phong exponent, >= 0; larger is shinier (the lecture uses 64).
    pub exponent: f64,
    /// The model's parameters, packed ([`crate::ModelParams`]); private so
    /// that they are only set through a model's type, finite.
    slots: Slots,
}

impl Default for Material {
    /// Matte light grey.
    fn default() -> Self {
        Self::matte(DVec3::splat(0.8))
    }
}

/// A point being shaded, as the fragment stage sees it: eye-space position,
/// interpolated (unnormalised) normal and tangent, and texture coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfacePoint {
    /// Eye-space position; the view vector is `-position`.
    pub position: DVec3,
    /// Eye-space normal, any length.
    pub normal: DVec3,
    /// Eye-space tangent in xyz (any length), handedness in w.
    pub tangent: DVec4,
    /// Texture coordinates.
    pub uv: DVec2,
    /// Screen-space derivatives of `uv`: xy along x, zw along y. They pick
    /// the mip level; zero reads level 0.
    pub uv_grad: DVec4,
}

impl SurfacePoint {
    /// A point with a normal only (tangent +x, uv 0), for the isotropic models.
    pub fn new(position: DVec3, normal: DVec3) -> Self {
        Self { position, normal, tangent: DVec4::new(1.0, 0.0, 0.0, 1.0), uv: DVec2::ZERO, uv_grad: DVec4::ZERO }
    }
}

impl Material {
    /// A checked material.
    pub fn new(color: DVec3, specular: DVec3, exponent: f64) -> Result<Self, LightError> {
        check_finite("material colour", color.extend(0.0))?;
        check_finite("specular colour", specular.extend(0.0))?;
        if !(exponent.is_finite() && exponent >= 0.0) {
            return Err(LightError::Exponent(exponent));
        }
        Ok(Self { color, specular, exponent, slots: Slots::default() })
    }

    /// Checks what [`Material::new`] checks, for a material whose public
    /// fields were set directly: finite colours, an exponent that is finite
    /// and not negative (the parameters were checked by [`Material::with`]).
    /// The renderers call it on every object before drawing.
    pub fn validate(&self) -> Result<(), LightError> {
        check_finite("material colour", self.color.extend(0.0))?;
        check_finite("specular colour", self.specular.extend(0.0))?;
        if !(self.exponent.is_finite() && self.exponent >= 0.0) {
            return Err(LightError::Exponent(self.exponent));
        }
        Ok(())
    }

    /// This material with a model's parameters (its reals checked to be
    /// finite). A material holds one model's parameters at a time: giving
    /// another's replaces them.
    pub fn with<P: ModelParams>(mut self, params: P) -> Result<Self, LightError> {
        let slots = params.to_slots();
        check_finite("material params", slots.reals)?;
        self.slots = slots;
        Ok(self)
    }

    /// The parameters of the model `P` belongs to, as that model reads them
    /// (a material never given any reads as all slots zero).
    #[inline(always)]
    pub fn params<P: ModelParams>(&self) -> P {
        P::from_slots(&self.slots)
    }

    /// The packed parameters, as the GPU material carries them.
    pub fn slots(&self) -> Slots {
        self.slots
    }

    /// A diffuse-only material (no highlight).
    pub fn matte(color: DVec3) -> Self {
        Self { color, specular: DVec3::ZERO, exponent: 1.0, slots: Slots::default() }
    }

    /// The lecture's shiny plastic: white 0.4 highlights, exponent 64.
    pub fn lecture_plastic(color: DVec3) -> Self {
        Self { color, specular: DVec3::splat(0.4), exponent: 64.0, slots: Slots::default() }
    }
}

fn check_finite(what: &'static str, v: DVec4) -> Result<(), LightError> {
    if v.is_finite() { Ok(()) } else { Err(LightError::NonFinite { what, value: v.to_array() }) }
}

/// `v / |v|`, or zero when `v` is (nearly) zero.
///
/// GLSL's and WGSL's `normalize` of a zero vector is undefined (NaN on most
/// hardware). An interpolated normal can be zero where opposite vertex normals
/// meet, and the light vector is zero when the light sits on the surface; both
/// then contribute no light instead of a NaN pixel.
#[inline]
pub fn safe_normalize(v: DVec3) -> DVec3 {
    let len2 = v.length_squared();
    if len2 > NORMALIZE_EPSILON { v / len2.sqrt() } else { DVec3::ZERO }
}

/// `x^e` for `x >= 0` and `e >= 0`, with `0^0 = 1` and `0^e = 0`.
///
/// WGSL leaves `pow(0, e)` undefined because it is computed as
/// `exp2(e * log2(x))`, and `log2(0) = -inf` gives `0 * -inf = NaN` for
/// `e = 0`. The guard makes both halves agree with f64's `powf`.
pub fn safe_pow(x: f64, e: f64) -> f64 {
    if x <= 0.0 { if e == 0.0 { 1.0 } else { 0.0 } } else { x.powf(e) }
}

/// `t` made perpendicular to the unit normal `n` and unit length.
///
/// Interpolated tangents drift off the surface plane, and a tangent given
/// parallel to the normal has no perpendicular part at all; then any unit
/// vector perpendicular to `n` is used, so anisotropic models stay finite.
pub fn orthonormal_tangent(t: DVec3, n: DVec3) -> DVec3 {
    let projected = safe_normalize(t - n * n.dot(t));
    if projected != DVec3::ZERO {
        return projected;
    }
    // Any perpendicular: cross with the axis least aligned with n.
    let axis = if n.x.abs() < 0.5 { DVec3::X } else { DVec3::Y };
    safe_normalize(n.cross(axis))
}

/// The lecture's bounce vector, equation (1); see [`lucent_math::bounce`].
pub fn bounce(w: DVec3, n: DVec3) -> DVec3 {
    lucent_math::bounce_f64(w, n)
}
