//! A lighting model lucent does not ship, added from outside lucent:
//! Oren and Nayar's rough diffuse surface (the qualitative model of their
//! 1994 paper), as an f64 CPU function beside its WGSL twin.
//!
//! Nothing in lucent was edited to add it. A [`ModelDef`] names the WGSL,
//! the call that shades a fragment and the CPU twin, exactly as each of
//! lucent-light's own models does, its parameter is a type of its own
//! ([`Roughness`]), and objects use it as `Model::new(&OREN_NAYAR)`: the
//! forward renderer builds its
//! pipeline from lucent-light's common part and this file alone, the
//! compute probe evaluates it, and lucent-reference shades with the CPU
//! twin.
//!
//! ```
//! use lucent_example_oren_nayar::{OREN_NAYAR, Roughness, rough};
//! use lucent_light::{Model, glam::DVec3};
//! let model = Model::new(&OREN_NAYAR); // put it on a lucent_scene::Object
//! let clay = rough(DVec3::new(0.7, 0.4, 0.3), 0.5)?;
//! assert_eq!((model.name(), clay.params::<Roughness>().radians), ("oren_nayar", 0.5));
//! # Ok::<(), lucent_light::LightError>(())
//! ```

use glam::{DVec3, DVec4};
use lucent_light::wgsl::Part;
use lucent_light::{
    LightError, Lights, Material, ModelDef, ModelParams, ModelTextures, Slots, SurfacePoint, safe_normalize,
};

/// The model; its parameter is [`Roughness`].
pub static OREN_NAYAR: ModelDef =
    ModelDef::new("oren_nayar", "oren_nayar(s.normal, s.position, m)", &[Part::Common], shade)
        .with_wgsl(include_str!("oren_nayar.wgsl"));

/// The model's parameter: the standard deviation of the facets' slope
/// angle (0 is Lambert).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Roughness {
    /// In radians.
    pub radians: f64,
}

/// Slots: `params.x` the roughness (`oren_nayar.wgsl`).
impl ModelParams for Roughness {
    fn to_slots(self) -> Slots {
        Slots { reals: DVec4::new(self.radians, 0.0, 0.0, 0.0), codes: [0; 4] }
    }
    fn from_slots(slots: &Slots) -> Self {
        Self { radians: slots.reals.x }
    }
}

/// A rough material of `color` with facet slopes of `roughness` radians
/// (finite, or the error says which).
pub fn rough(color: DVec3, roughness: f64) -> Result<Material, LightError> {
    Material::matte(color).with(Roughness { radians: roughness })
}

/// The model's A and B for a roughness `sigma` (radians).
pub fn oren_nayar_terms(roughness: f64) -> (f64, f64) {
    let s2 = roughness * roughness;
    (1.0 - 0.5 * s2 / (s2 + 0.33), 0.45 * s2 / (s2 + 0.09))
}

/// Rough diffuse colour at eye-space `position` with (interpolated)
/// `normal`: `color * (ambient + sum of light * n.l * (A + B max(0,
/// cos(phi)) sin(alpha) tan(beta)))`, the last product written without
/// trigonometry as `max(0, l.v - (n.l)(n.v)) / max(n.l, n.v)`, which is
/// exact and has no pole at grazing view. Lucent's convention: no 1/pi, so
/// roughness 0 is [`lucent_light::diffuse`].
pub fn oren_nayar(normal: DVec3, position: DVec3, material: &Material, lights: &Lights) -> DVec3 {
    let n = safe_normalize(normal);
    let v = safe_normalize(-position);
    let (a, b) = oren_nayar_terms(material.params::<Roughness>().radians.max(0.0));
    let nv = n.dot(v).clamp(0.0, 1.0);
    let mut light = lights.ambient();
    for item in lights.items() {
        let l = item.to_light(position);
        let nl = n.dot(l).max(0.0);
        let s = (l.dot(v) - nl * nv).max(0.0);
        let t = nl.max(nv).max(1e-6);
        light += item.color * nl * (a + b * s / t);
    }
    material.color * light
}

/// [`oren_nayar`] with [`lucent_light::Model::shade`]'s signature.
fn shade(s: &SurfacePoint, material: &Material, lights: &Lights, _: &ModelTextures<'_>) -> DVec3 {
    oren_nayar(s.normal, s.position, material, lights)
}

/// A clay sphere and a plane under a grazing light, where roughness shows
/// most: Lambert darkens towards the terminator, a rough surface does not.
pub fn scene(roughness: f64) -> Result<lucent_scene::Scene, LightError> {
    use glam::{Mat4, Vec3};
    use lucent_scene::{Camera, Mesh, Object, Scene, Surface, WorldLight};
    let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 1.0, 4.0), Vec3::ZERO, 1.0));
    let sphere = scene.add_mesh(Mesh::sphere(1.0, 64, 32));
    let plane = scene.add_mesh(Mesh::plane(6.0, 6.0, 4));
    let model = lucent_light::Model::new(&OREN_NAYAR);
    for (mesh, transform, color) in [
        (sphere, Mat4::IDENTITY, DVec3::new(0.75, 0.45, 0.3)),
        (plane, Mat4::from_translation(Vec3::new(0.0, -1.0, 0.0)), DVec3::splat(0.5)),
    ] {
        let material = rough(color, roughness)?;
        scene.objects.push(Object { mesh, transform, model, material, surface: Surface::Lit });
    }
    scene.lights.push(WorldLight::point(Vec3::new(-4.0, 2.0, 1.0), Vec3::ONE));
    scene.ambient = Vec3::splat(0.05);
    Ok(scene)
}
