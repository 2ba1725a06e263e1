//! Environment mapping (the lecture's e-map shader): the lookup of a cube
//! map along an eye-space direction, the mirror that looks it up along the
//! bounce vector `B(v)`, and the skybox that looks it up along the view ray;
//! twin of `mirror.wgsl`.
//!
//! # The frame change
//!
//! The models shade in the eye frame, but a cube map stores the
//! surroundings by *world* direction: its +Y face is up in the world, not
//! up on the screen. So every lookup turns its eye-space direction into the
//! world frame first, with [`Lights::environment`] (the eye -> world
//! rotation, which `lucent_scene::Scene::eye_lights` fills from the camera).
//! The lecture's shader looks the cube map up with the eye-space vector
//! directly ("here we assume eye-coordinates, but frame changes may be
//! needed"); that is right only while the camera is not rotated, and once
//! it turns the reflection stays glued to the screen instead of to the world.
//! [`EnvironmentFrame::Eye`] reproduces it, to show the difference.
//!
//! # Parallax correction
//!
//! A cube map holds the surroundings seen from one point, the probe. A
//! mirror elsewhere sees them from elsewhere, so near walls slide. With a
//! box proxy in [`Lights::proxy`] (Lagarde 2012, "Local image-based
//! lighting with parallax-corrected cubemaps"), the mirror follows its
//! reflected ray from the point to the box's wall and looks up the
//! direction from the probe to that wall point instead: exact for
//! surroundings that lie on the box, better than nothing for others.
//!
//! # Guards
//!
//! A zero direction (the eye on the surface, where `v = 0`) has no cube-map
//! texel: WGSL leaves the lookup undefined. It looks along the eye's -z (the
//! centre of the screen) instead. A zero normal makes `B(v) = -v`, the view
//! ray straight through.

use crate::wgsl::Part;
use crate::{CubeSampler, Lights, Material, ModelDef, ModelParams, Slots, bounce, safe_normalize};
use glam::DVec3;

/// The mirror model, registered as [`crate::Model::MIRROR`].
pub(crate) static MIRROR: ModelDef = ModelDef::new(
    "Mirror",
    "mirror(s.normal, s.position, m, environment_texture, environment_sampler)",
    &[Part::Mirror],
    |s, m, l, t| mirror(s.normal, s.position, m, l, t.environment),
)
.reading_environment();

/// The skybox model, registered as [`crate::Model::SKYBOX`].
pub(crate) static SKYBOX: ModelDef = ModelDef::new(
    "Skybox",
    "skybox(s.position, m, environment_texture, environment_sampler)",
    &[Part::Mirror],
    |s, m, l, t| skybox(s.position, m, l, t.environment),
)
.reading_environment();

/// The frame a cube-map lookup is made in: the parameter of [`mirror`]
/// and [`skybox`]. The codes are `mirror.wgsl`'s constants `ENV_FRAME_WORLD`
/// and `ENV_FRAME_EYE`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[repr(u32)]
pub enum EnvironmentFrame {
    /// The direction is turned from the eye frame to the world frame
    /// before the lookup (correct).
    #[default]
    World = 0,
    /// The eye-space direction is used as it is, as the lecture's e-map
    /// shader does (wrong once the camera turns).
    Eye = 1,
}

/// Slots: `options.x` the frame's code (any code but the eye's is the
/// world, as in `mirror.wgsl`).
impl ModelParams for EnvironmentFrame {
    fn to_slots(self) -> Slots {
        Slots::code(self as u32)
    }
    fn from_slots(slots: &Slots) -> Self {
        if slots.codes[0] == EnvironmentFrame::Eye as u32 { EnvironmentFrame::Eye } else { EnvironmentFrame::World }
    }
}

/// The world direction a cube-map lookup along the eye-space `dir_eye` reads:
/// `lights.environment * normalize(dir_eye)`, or the eye-space direction
/// itself in [`EnvironmentFrame::Eye`]. A zero `dir_eye` looks along the eye's -z.
pub fn environment_direction(dir_eye: DVec3, lights: &Lights, frame: EnvironmentFrame) -> DVec3 {
    let d = safe_normalize(dir_eye);
    let d = if d == DVec3::ZERO { DVec3::NEG_Z } else { d };
    if frame == EnvironmentFrame::Eye { d } else { lights.environment * d }
}

/// Larger than any real distance to a wall (the WGSL twin's f32 limit).
const PARALLAX_NO_WALL: f64 = 3.0e38;

/// Distance along one axis to the wall the ray is heading for; an axis it
/// does not move along never ends it.
fn parallax_far(d: f64, p: f64, lo: f64, hi: f64) -> f64 {
    if d > 0.0 {
        (hi - p) / d
    } else if d < 0.0 {
        (lo - p) / d
    } else {
        3.4e38
    }
}

/// The world direction from the probe to where the ray from the eye-space
/// point `p_eye` along the world direction `dir` leaves the proxy box; the
/// direction itself when there is no proxy or the point is outside the box.
pub fn parallax_direction(p_eye: DVec3, dir: DVec3, lights: &Lights) -> DVec3 {
    let Some(proxy) = lights.proxy else { return dir };
    let p = lights.environment * p_eye + lights.eye_world;
    let inside = p.cmpge(proxy.min).all() && p.cmple(proxy.max).all();
    if !inside {
        return dir;
    }
    // The nearest wall ahead.
    let t = parallax_far(dir.x, p.x, proxy.min.x, proxy.max.x)
        .min(parallax_far(dir.y, p.y, proxy.min.y, proxy.max.y))
        .min(parallax_far(dir.z, p.z, proxy.min.z, proxy.max.z));
    if t >= PARALLAX_NO_WALL {
        return dir;
    }
    let to_wall = p + t * dir - proxy.probe;
    let d = safe_normalize(to_wall);
    if d == DVec3::ZERO { dir } else { d }
}

/// The environment's linear RGB seen along the eye-space `dir_eye`
/// ([`environment_direction`]), level 0 of the cube map.
pub fn environment_sample(env: &dyn CubeSampler, dir_eye: DVec3, lights: &Lights, frame: EnvironmentFrame) -> DVec3 {
    env.sample_dir(environment_direction(dir_eye, lights, frame)).truncate()
}

/// The lecture's mirror: `color * env(B(v))`, the cube map looked up along
/// the bounce vector of the view vector, tinted by `material.color` (white
/// is a perfect mirror), in the material's [`EnvironmentFrame`]. No light but the environment reaches it: the
/// lights' highlights are not added.
pub fn mirror(normal: DVec3, position: DVec3, material: &Material, lights: &Lights, env: &dyn CubeSampler) -> DVec3 {
    let n = safe_normalize(normal);
    let v = safe_normalize(-position);
    let frame: EnvironmentFrame = material.params();
    let dir = environment_direction(bounce(v, n), lights, frame);
    let dir = if frame == EnvironmentFrame::Eye { dir } else { parallax_direction(position, dir, lights) };
    material.color * env.sample_dir(dir).truncate()
}

/// The background: `color * env(p)`, the cube map looked up along the view
/// ray through the point (the point's eye-space position), so any
/// geometry behind the scene (a large inward-facing sphere) shows the
/// surroundings at infinity, in the material's [`EnvironmentFrame`] as for
/// [`mirror`].
pub fn skybox(position: DVec3, material: &Material, lights: &Lights, env: &dyn CubeSampler) -> DVec3 {
    material.color * environment_sample(env, position, lights, material.params())
}

impl Material {
    /// A mirror tinted by `tint` (white reflects everything), looking the
    /// environment up in `frame`. Also the material of [`skybox`].
    pub fn mirror(tint: DVec3, frame: EnvironmentFrame) -> Result<Self, crate::LightError> {
        Material::new(tint, DVec3::ZERO, 1.0)?.with(frame)
    }
}
