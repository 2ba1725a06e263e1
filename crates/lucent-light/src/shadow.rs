//! Shadow mapping: the eye pass's lookup into a depth map drawn from the
//! light (the lecture's "Shadow Mapping"); twin of `shadow.wgsl`.
//!
//! The light is the first of [`Lights::items`]; its depth map was drawn
//! through the same projector matrix that [`ShadowLookup::eye_to_shadow`]
//! applies here, so a point and the texel that saw it meet in the map's
//! texture space `(u, v, depth)`. The comparison is the hardware's: 1 where
//! the point's reference depth is at or before the stored depth
//! (`LessEqual`), bilinearly weighted over the four nearest texels for the
//! filtered lookups.
//!
//! Every bias is in a unit that does not change with the map's size: world
//! units along the light's axis (constant, adaptive), shadow-map texels
//! (normal offset), or the hardware's per-texel depth slope (slope-scaled,
//! applied when the map is drawn, so the lookup adds nothing).

use crate::ModelDef;
use crate::wgsl::Part;
use crate::{Lights, Material, ModelParams, Slots, TextureSampler, lambert, safe_normalize, slide_color};
use glam::{DMat4, DVec2, DVec3, DVec4};

/// The Shadowed model, registered as [`crate::Model::SHADOWED`].
pub(crate) static SHADOWED: ModelDef = ModelDef::new(
    "Shadowed",
    "shadowed(s.normal, s.position, m, material_texture, material_sampler, shadow_map, shadow_sampler, \
           shadow_depths, shadow_moments, shadow_moments_sampler)",
    &[Part::Shadow],
    |s, m, l, t| {
        let maps = ShadowMaps { depth: t.shadow, moments: t.moments };
        shadowed(s.normal, s.position, m, l, t.albedo, &maps)
    },
)
.reading_texture();

/// How a shadow lookup filters its depth compares. The codes are
/// `shadow.wgsl`'s `SHADOW_FILTER_*` constants (`Nearest` is
/// `SHADOW_FILTER_NONE`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[repr(u32)]
pub enum ShadowFilterKind {
    /// One texel compare at the nearest texel: hard, aliased edges.
    Nearest = 0,
    /// The comparison sampler's 2x2 bilinear compare (percentage closer
    /// over four texels).
    #[default]
    Hardware = 1,
    /// N x N percentage-closer filtering (N is [`ShadowLookup::kernel`]):
    /// an (N + 1)-texel footprint from ((N + 1) / 2)^2 bilinear compares two
    /// texels apart.
    Pcf = 2,
    /// Percentage-closer soft shadows: a blocker search sizes the PCF kernel
    /// by the penumbra an area light of [`ShadowLookup::light_radius`] would
    /// cast.
    Pcss = 3,
    /// Variance shadow maps (Donnelly and Lauritzen 2006): the map also
    /// holds the first two moments of the normalised linear depth,
    /// prefiltered (a box blur of [`ShadowLookup::kernel`] texels), and the
    /// lookup is Chebyshev's upper bound on the lit fraction. Soft for the
    /// price of one filtered fetch, it bleeds light where two occluders
    /// overlap in depth; [`ShadowLookup::bleed_reduction`] trades that for
    /// darker penumbrae.
    Vsm = 4,
}

/// The smallest variance the VSM lookup believes, in normalised depth
/// squared: the moments are half floats (11 significant bits), so on a
/// flat receiver `E[z^2] - E[z]^2` is rounding noise of about this size and
/// would shadow the surface itself.
pub const VSM_MIN_VARIANCE: f64 = 2e-4;

/// How a shadow lookup keeps a surface from shadowing itself. The codes
/// are `shadow.wgsl`'s `SHADOW_BIAS_*` constants.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[repr(u32)]
pub enum ShadowBiasKind {
    /// The reference depth moved towards the light by
    /// [`ShadowLookup::bias`] world units.
    Constant = 0,
    /// The map was drawn with the hardware's slope-scaled depth bias
    /// (polygon offset); the lookup compares the point's own depth.
    #[default]
    Slope = 1,
    /// The lookup point moved along the surface normal by
    /// [`ShadowLookup::bias`] texels (at the point's distance from the light).
    NormalOffset = 2,
    /// Adaptive (receiver plane): each tap compares the depth at which the
    /// light's ray through that tap meets the receiver's tangent plane, less
    /// [`ShadowLookup::bias`] world units, so a flat receiver never shadows
    /// itself however coarse the map.
    Adaptive = 3,
}

/// Largest PCF or PCSS kernel side.
pub const SHADOW_MAX_KERNEL: u32 = 9;
/// Blocker-search taps per side of PCSS.
pub const SHADOW_PCSS_SEARCH: u32 = 5;
/// PCSS's blocker search covers at most this much of the map (in u or v):
/// a receiver far behind a near plane at the light would otherwise search
/// the whole map.
pub const SHADOW_PCSS_MAX_SEARCH_UV: f64 = 0.125;

/// The depth map as the CPU twin reads it: texel `(x, y)` (row 0 at v = 0)
/// holds the depth `z / w` in [0, 1] of the nearest caster.
pub trait DepthMap {
    /// Width and height in texels (both >= 1).
    fn size(&self) -> (usize, usize);
    /// The stored depth at texel `(x, y)`, both in range.
    fn depth(&self, x: usize, y: usize) -> f64;
}

/// A depth map of one value (the far plane, 1, is what the forward pass
/// binds when a scene has no shadow map).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConstantDepth(pub f64);

/// The depth map bound when there is none: everything at the far plane.
pub static FAR_DEPTH: ConstantDepth = ConstantDepth(1.0);

impl DepthMap for ConstantDepth {
    fn size(&self) -> (usize, usize) {
        (1, 1)
    }

    fn depth(&self, _x: usize, _y: usize) -> f64 {
        self.0
    }
}

/// A read-back depth map: `width * height` depths, row by row.
#[derive(Clone, Debug, PartialEq)]
pub struct DepthGrid {
    width: usize,
    height: usize,
    depths: Vec<f32>,
}

impl DepthGrid {
    /// `None` unless `depths` holds exactly `width * height >= 1` values.
    pub fn new(width: usize, height: usize, depths: Vec<f32>) -> Option<Self> {
        (width.checked_mul(height).is_some_and(|n| n > 0 && n == depths.len())).then_some(Self {
            width,
            height,
            depths,
        })
    }
}

impl DepthMap for DepthGrid {
    fn size(&self) -> (usize, usize) {
        (self.width, self.height)
    }

    fn depth(&self, x: usize, y: usize) -> f64 {
        f64::from(self.depths[y * self.width + x])
    }
}

/// The light's lens, as far as depths and texel sizes go.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShadowLens {
    /// Perspective (a spot light) or orthographic (a directional light).
    pub perspective: bool,
    /// Near distance along the light's axis.
    pub near: f64,
    /// Far distance, > near.
    pub far: f64,
    /// How many world units one texel spans in v: at unit distance for a
    /// perspective lens (`2 tan(fov / 2) / size`), anywhere for an
    /// orthographic one (`window height / size`).
    pub texel: f64,
}

/// A shadow map as the models see it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShadowLookup {
    /// Eye-space position -> `(u w, v w, depth w, w)` in the map, the light's
    /// projector texture matrix (`lucent_projector::Projector::eye_texture_matrix`).
    pub eye_to_shadow: DMat4,
    /// Its inverse, for the adaptive bias's rays through texel centres.
    pub shadow_to_eye: DMat4,
    /// Depth range and texel size of the light's lens.
    pub lens: ShadowLens,
    /// Texels per side of the (square) map.
    pub size: u32,
    /// How the compares are filtered.
    pub filter: ShadowFilterKind,
    /// Taps per side of PCF and PCSS, odd, 1 to [`SHADOW_MAX_KERNEL`].
    pub kernel: u32,
    /// How self-shadowing is kept away.
    pub scheme: ShadowBiasKind,
    /// The scheme's amount, in its unit (world units or texels).
    pub bias: f64,
    /// PCSS: the area light's radius (world units for a spot light, the
    /// tangent of its angular radius for a directional one).
    pub light_radius: f64,
    /// Off: the light's cone without the depth test (the unshadowed view).
    pub depth_test: bool,
    /// VSM: the part of Chebyshev's bound cut away as light bleeding, in
    /// [0, 1): visibility is `(p - r) / (1 - r)`, clamped.
    pub bleed_reduction: f64,
}

/// The maps a shadow lookup reads: the depth map, and for VSM the moments
/// `(z, z^2)` of the normalised linear depth ([`shadow_moment_depth`]),
/// filtered bilinearly and clamped as the GPU samples them.
#[derive(Clone, Copy)]
pub struct ShadowMaps<'a> {
    /// The depth map (`z / w` per texel).
    pub depth: &'a dyn DepthMap,
    /// The moments map.
    pub moments: &'a dyn TextureSampler,
}

/// The moments bound when there are none: every texel at the far plane.
pub static FAR_MOMENTS: crate::ConstantTexture = crate::ConstantTexture(DVec4::new(1.0, 1.0, 0.0, 1.0));

/// The depth VSM's moments are taken of: distance along the light's axis
/// mapped linearly from near (0) to far (1), so that a variance means the
/// same anywhere in the range (the perspective `z / w` would crowd it at far).
pub fn shadow_moment_depth(lens: &ShadowLens, z: f64) -> f64 {
    (z - lens.near) / (lens.far - lens.near)
}

/// Chebyshev's upper bound on the fraction of a filtered texel's depths at
/// or beyond `t`, from its moments `(m1, m2)`, with `bleed_reduction` cut
/// away; 1 where `t` is at or before the mean.
pub fn vsm_visibility(m1: f64, m2: f64, t: f64, bleed_reduction: f64) -> f64 {
    // Moments or a depth that are not numbers (a corrupt map) read as lit,
    // never as NaN.
    if !(t.is_finite() && m1.is_finite() && m2.is_finite()) || t <= m1 {
        return 1.0;
    }
    let variance = (m2 - m1 * m1).max(VSM_MIN_VARIANCE);
    let d = t - m1;
    let p = variance / (variance + d * d);
    let r = bleed_reduction.clamp(0.0, 0.99);
    ((p - r) / (1.0 - r)).clamp(0.0, 1.0)
}

impl ShadowLookup {
    /// The map depth of linear distance `z` along the light's axis.
    pub fn depth_of(&self, z: f64) -> f64 {
        shadow_depth(&self.lens, z)
    }
}

/// wgpu depth of distance `z` along the light's axis: `far (z - near) / (z
/// (far - near))` through a perspective lens, `(z - near) / (far - near)`
/// through an orthographic one.
pub fn shadow_depth(lens: &ShadowLens, z: f64) -> f64 {
    let range = lens.far - lens.near;
    if lens.perspective {
        if z <= 0.0 {
            return -1.0;
        }
        lens.far * (z - lens.near) / (z * range)
    } else {
        (z - lens.near) / range
    }
}

/// Distance along the light's axis of map depth `d`; inverse of [`shadow_depth`].
pub fn shadow_linear(lens: &ShadowLens, d: f64) -> f64 {
    let range = lens.far - lens.near;
    if lens.perspective {
        // d = far (z - near) / (z range)  =>  z = far near / (far - d range).
        let denom = lens.far - d * range;
        if denom <= 0.0 { lens.far } else { lens.far * lens.near / denom }
    } else {
        lens.near + d * range
    }
}

/// World units one texel spans at distance `z` from the light.
pub fn shadow_texel_world(lens: &ShadowLens, z: f64) -> f64 {
    if lens.perspective { lens.texel * z.max(0.0) } else { lens.texel }
}

/// The hardware comparison at texel `(x, y)`, clamped to the edge: 1 where
/// `reference <= stored`, else 0.
pub fn shadow_compare_texel(map: &dyn DepthMap, x: i64, y: i64, reference: f64) -> f64 {
    let (w, h) = map.size();
    let (x, y) = (x.clamp(0, w as i64 - 1) as usize, y.clamp(0, h as i64 - 1) as usize);
    if reference <= map.depth(x, y) { 1.0 } else { 0.0 }
}

/// `textureSampleCompareLevel` with a linear comparison sampler: the four
/// nearest texels compared, then bilinearly weighted.
pub fn shadow_compare_linear(map: &dyn DepthMap, uv: DVec2, reference: f64) -> f64 {
    shadow_compare_bilinear(map, uv, |_| reference)
}

/// The four nearest texels each compared with its own reference depth
/// (`reference` of the texel centre's uv), then bilinearly weighted: what
/// the adaptive bias needs, since on a sloped receiver one reference for
/// four texels up to a texel apart is wrong by the slope.
pub fn shadow_compare_bilinear(map: &dyn DepthMap, uv: DVec2, reference: impl Fn(DVec2) -> f64) -> f64 {
    let (w, h) = map.size();
    let size = DVec2::new(w as f64, h as f64);
    let p = uv * size - 0.5;
    let base = p.floor();
    let f = p - base;
    let (x, y) = (base.x as i64, base.y as i64);
    let at = |dx: i64, dy: i64| {
        let centre = (DVec2::new((x + dx) as f64, (y + dy) as f64) + 0.5) / size;
        shadow_compare_texel(map, x + dx, y + dy, reference(centre))
    };
    lerp(lerp(at(0, 0), at(1, 0), f.x), lerp(at(0, 1), at(1, 1), f.x), f.y)
}

fn lerp(a: f64, b: f64, t: f64) -> f64 {
    a + (b - a) * t
}

/// Where `q = (u w, v w, d w, w)` lands: `(u, v, d)`, or `None` behind the
/// light (w <= 0) or where the divide is not finite.
fn divide(q: DVec4) -> Option<DVec3> {
    // NaN w is behind too.
    if q.w.is_nan() || q.w <= 0.0 {
        return None;
    }
    let p = q.truncate() / q.w;
    p.is_finite().then_some(p)
}

/// Whether eye-space `position` is inside the light's frustum (its cone):
/// in front of it, on the map's square, between near and far.
pub fn shadow_in_cone(shadow: &ShadowLookup, position: DVec3) -> bool {
    divide(shadow.eye_to_shadow * position.extend(1.0))
        .is_some_and(|p| p.x >= 0.0 && p.x <= 1.0 && p.y >= 0.0 && p.y <= 1.0 && p.z >= 0.0 && p.z <= 1.0)
}

/// The depth at which the light's ray through map point `uv` meets the
/// plane through `p` with normal `n` (eye space), or `fallback` where the
/// ray runs along the plane or meets it behind the light.
pub fn shadow_plane_depth(shadow: &ShadowLookup, uv: DVec2, p: DVec3, n: DVec3, fallback: f64) -> f64 {
    let unproject = |d: f64| {
        let e = shadow.shadow_to_eye * DVec4::new(uv.x, uv.y, d, 1.0);
        if e.w.abs() > 1e-30 { Some(e.truncate() / e.w) } else { None }
    };
    let (Some(a), Some(b)) = (unproject(0.0), unproject(1.0)) else { return fallback };
    let along = b - a;
    let denom = n.dot(along);
    if denom.is_nan() || denom.abs() <= 1e-9 * along.length() {
        return fallback;
    }
    let hit = a + along * (n.dot(p - a) / denom);
    divide(shadow.eye_to_shadow * hit.extend(1.0)).map_or(fallback, |q| q.z)
}

/// What the lookup compares at map point `uv` for the point `p` (normal
/// `n`, map depth `d`, distance `z` along the light's axis).
fn tap_reference(shadow: &ShadowLookup, uv: DVec2, p: DVec3, n: DVec3, d: f64, z: f64) -> f64 {
    match shadow.scheme {
        ShadowBiasKind::Constant => shadow.depth_of(z - shadow.bias),
        ShadowBiasKind::Adaptive => {
            let plane = shadow_plane_depth(shadow, uv, p, n, d);
            shadow.depth_of(shadow_linear(&shadow.lens, plane) - shadow.bias)
        }
        ShadowBiasKind::Slope | ShadowBiasKind::NormalOffset => d,
    }
}

/// Map u and v per world unit at distance `z` from the light.
fn uv_per_world(shadow: &ShadowLookup, z: f64) -> f64 {
    1.0 / (shadow_texel_world(&shadow.lens, z) * f64::from(shadow.size)).max(1e-30)
}

/// The fraction of the shadow light that reaches eye-space `position`
/// (normal `normal`), by the lookup's filter and bias: 1 where there is no
/// shadow map, behind the light, off the map or beyond its far plane.
pub fn shadow_visibility(position: DVec3, normal: DVec3, lights: &Lights, maps: &ShadowMaps<'_>) -> f64 {
    let map = maps.depth;
    let Some(shadow) = lights.shadow else { return 1.0 };
    if !shadow.depth_test {
        return 1.0;
    }
    let n = safe_normalize(normal);
    let Some(first) = divide(shadow.eye_to_shadow * position.extend(1.0)) else { return 1.0 };
    let mut p = position;
    let mut z = shadow_linear(&shadow.lens, first.z);
    let mut s = first;
    if shadow.scheme == ShadowBiasKind::NormalOffset {
        p += n * (shadow.bias * shadow_texel_world(&shadow.lens, z));
        let Some(moved) = divide(shadow.eye_to_shadow * p.extend(1.0)) else { return 1.0 };
        s = moved;
        z = shadow_linear(&shadow.lens, s.z);
    }
    if !(s.x >= 0.0 && s.x <= 1.0 && s.y >= 0.0 && s.y <= 1.0 && s.z <= 1.0) {
        return 1.0;
    }
    let uv = DVec2::new(s.x, s.y);
    let size = f64::from(shadow.size);
    let reference = |at: DVec2| tap_reference(&shadow, at, p, n, s.z, z);
    // One filtered compare at `at`: the hardware's, or per texel for the
    // adaptive bias, whose reference depends on where the texel is.
    let tap = |at: DVec2| {
        if shadow.scheme == ShadowBiasKind::Adaptive {
            shadow_compare_bilinear(map, at, reference)
        } else {
            shadow_compare_linear(map, at, reference(at))
        }
    };
    let kernel = shadow.kernel.clamp(1, SHADOW_MAX_KERNEL);
    let half = f64::from(kernel - 1) * 0.5;
    // `taps` x `taps` bilinear compares `step` apart, centred on the point.
    let grid = |taps: u32, step: f64| {
        let centre = f64::from(taps - 1) * 0.5;
        let mut sum = 0.0;
        for j in 0..taps {
            for i in 0..taps {
                sum += tap(uv + (DVec2::new(f64::from(i), f64::from(j)) - centre) * step);
            }
        }
        sum / f64::from(taps * taps)
    };
    match shadow.filter {
        ShadowFilterKind::Nearest => {
            let texel = (uv * size).floor().min(DVec2::splat(size - 1.0));
            let centre = (texel + 0.5) / size;
            shadow_compare_texel(map, texel.x as i64, texel.y as i64, reference(centre))
        }
        // An (N + 1)-texel footprint from ((N + 1) / 2)^2 bilinear compares two
        // texels apart: each already weighs four texels, so one texel apart
        // (N^2 compares) would sample every texel four times.
        ShadowFilterKind::Pcf => grid(kernel.div_ceil(2), 2.0 / size),
        ShadowFilterKind::Pcss => {
            let (near, r) = (shadow.lens.near, shadow.light_radius.max(0.0));
            // The cone from the point to the light's disc, where it leaves the
            // near plane (a blocker nearer the light would be outside the map).
            let search_world = if shadow.lens.perspective { r * (z - near) / z.max(1e-30) } else { r * (z - near) };
            let search =
                (search_world * uv_per_world(&shadow, near.max(1e-30))).clamp(0.5 / size, SHADOW_PCSS_MAX_SEARCH_UV);
            let steps = SHADOW_PCSS_SEARCH;
            let step_half = f64::from(steps - 1) * 0.5;
            let (mut blockers, mut count) = (0.0, 0u32);
            for j in 0..steps {
                for i in 0..steps {
                    let at = uv + DVec2::new(f64::from(i) - step_half, f64::from(j) - step_half) * (search / step_half);
                    let texel = (at * size).floor().clamp(DVec2::ZERO, DVec2::splat(size - 1.0));
                    let (w, h) = map.size();
                    let stored = map.depth((texel.x as usize).min(w - 1), (texel.y as usize).min(h - 1));
                    if stored < reference((texel + 0.5) / size) {
                        blockers += shadow_linear(&shadow.lens, stored);
                        count += 1;
                    }
                }
            }
            if count == 0 {
                return 1.0;
            }
            let blocker = blockers / f64::from(count);
            let penumbra = if shadow.lens.perspective {
                r * (z - blocker).max(0.0) / blocker.max(1e-30)
            } else {
                r * (z - blocker).max(0.0)
            };
            // N x N compares over the penumbra, at least one texel apart.
            let radius = (penumbra * uv_per_world(&shadow, z)).max(half / size);
            grid(kernel, if half > 0.0 { radius / half } else { 0.0 })
        }
        ShadowFilterKind::Vsm => {
            let m = maps.moments.sample(uv);
            let bias = if shadow.scheme == ShadowBiasKind::Constant { shadow.bias } else { 0.0 };
            vsm_visibility(m.x, m.y, shadow_moment_depth(&shadow.lens, z - bias), shadow.bleed_reduction)
        }
        ShadowFilterKind::Hardware => tap(uv),
    }
}

/// The spot light's share at `position`: 1 inside its cone, 0 outside, times
/// the slide where the scene has a projector; 1 without a shadow light.
pub fn spot_factor(position: DVec3, lights: &Lights, slide: &dyn TextureSampler) -> DVec3 {
    let Some(shadow) = lights.shadow else { return DVec3::ONE };
    if !shadow_in_cone(&shadow, position) {
        return DVec3::ZERO;
    }
    if lights.projector.is_some() { slide_color(position, lights, slide) } else { DVec3::ONE }
}

/// The names of `shadow.wgsl`'s pipeline-overridable constants, in the
/// order of [`shadow_pipeline_constants`].
pub const SHADOW_OVERRIDES: [&str; 4] = ["SHADOW_MODE", "SHADOW_METHOD", "SHADOW_SCHEME", "SHADOW_KERNEL"];

/// The values a forward pipeline fixes `shadow.wgsl`'s overrides to for
/// `lights` (mode 0 without a shadow light, 1 with the depth test, 2 for
/// the cone alone; the filter, the scheme, the kernel): a pipeline built
/// with them runs only its own configuration's code. A pipeline built
/// without them reads the same values from the uniform.
pub fn shadow_pipeline_constants(lights: &Lights) -> [u32; 4] {
    match lights.shadow {
        None => [0, ShadowFilterKind::Hardware as u32, ShadowBiasKind::Slope as u32, 1],
        Some(s) => {
            [if s.depth_test { 1 } else { 2 }, s.filter as u32, s.scheme as u32, s.kernel.clamp(1, SHADOW_MAX_KERNEL)]
        }
    }
}

/// What [`shadowed`] outputs: its one parameter. The codes are
/// `shadow.wgsl`'s (`SHADOWED_VISIBILITY` is 1).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[repr(u32)]
pub enum ShadowedOutput {
    /// The shaded surface.
    #[default]
    Lit = 0,
    /// The shadow visibility as grey, for measuring the lookup against
    /// ray-traced visibility.
    Visibility = 1,
}

/// Slots: `options.x` the code (1 is the visibility, anything else the
/// lit surface, as in `shadow.wgsl`).
impl ModelParams for ShadowedOutput {
    fn to_slots(self) -> Slots {
        Slots::code(self as u32)
    }
    fn from_slots(slots: &Slots) -> Self {
        if slots.codes[0] == ShadowedOutput::Visibility as u32 {
            ShadowedOutput::Visibility
        } else {
            ShadowedOutput::Lit
        }
    }
}

/// Diffuse lighting with the first light a shadowing spot light: its
/// Lambert term is scaled by [`spot_factor`] and [`shadow_visibility`]; the
/// other lights and the ambient term are unshadowed.
pub fn shadowed(
    normal: DVec3,
    position: DVec3,
    material: &Material,
    lights: &Lights,
    slide: &dyn TextureSampler,
    maps: &ShadowMaps<'_>,
) -> DVec3 {
    let visibility = shadow_visibility(position, normal, lights, maps);
    if material.params::<ShadowedOutput>() == ShadowedOutput::Visibility {
        return DVec3::splat(visibility);
    }
    let n = safe_normalize(normal);
    let mut light = lights.ambient();
    for (i, (l, to_light)) in lights.towards(position).enumerate() {
        let mut c = l.color * lambert(n, to_light);
        if i == 0 {
            c *= spot_factor(position, lights, slide) * visibility;
        }
        light += c;
    }
    material.color * light
}
