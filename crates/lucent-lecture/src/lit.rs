//! What the `diffuse` and `shiny` demos share: a sphere and a torus under
//! a light rig, drawn by the forward-lit pass and cut as finely as the
//! screen shows; each demo gives its model and its knobs.

use crate::user_files::ModelFile;
use crate::view::ForwardView;
use crate::{Demo, DemoError, Frame, KnobSet, Knobs};
use glam::{Mat4, Quat, Vec3};
use lucent_gpu::{GpuContext, wgpu};
use lucent_light::{Material, Model};
use lucent_scene::{Camera, Mesh, Object, Scene, ScreenTolerance, WorldLight, pixels_per_unit};
use std::marker::PhantomData;

crate::knob_choice! {
    /// The `light` knob: what the key light is.
    pub enum KeyLight { Point = "point", Directional = "directional" }
}

crate::knob_table! {
    /// The light rig both lit demos start their knobs with.
    pub struct LightRig {
        choice light: KeyLight(Point) "the key light: a point, or a direction at infinity";
        float light_azimuth(-180.0, 180.0, 15.0, 35.0) "key light angle about +y, degrees";
        float light_elevation(-90.0, 90.0, 10.0, 40.0) "key light angle above the horizon, degrees";
        float light_distance(0.5, 20.0, 0.5, 5.0) "point light distance from the centre";
        color light_color(4.0, [1.0, 1.0, 1.0]) "key light colour and intensity";
        int lights: usize(1, 4, 1) "number of lights: the key light plus up to 3 coloured fill lights";
    }
}

/// The world-space lights the rig describes.
fn light_rig(rig: &LightRig) -> Vec<WorldLight> {
    let (az, el) = (rig.light_azimuth.to_radians() as f32, rig.light_elevation.to_radians() as f32);
    let dir = Vec3::new(az.sin() * el.cos(), el.sin(), az.cos() * el.cos());
    let color = Vec3::from_array(rig.light_color.map(|c| c as f32));
    let key = match rig.light {
        KeyLight::Directional => WorldLight::directional(dir, color),
        KeyLight::Point => WorldLight::point(dir * rig.light_distance as f32, color),
    };
    // Fill lights: fixed, coloured, from the other side, so that "several
    // lights" and "light colour" are visible at a glance.
    let fills = [
        WorldLight::point(Vec3::new(-4.0, 1.0, 2.0), Vec3::new(0.5, 0.1, 0.1)),
        WorldLight::point(Vec3::new(0.0, -3.0, 3.0), Vec3::new(0.1, 0.4, 0.1)),
        WorldLight::directional(Vec3::new(0.3, 0.2, -1.0), Vec3::new(0.15, 0.2, 0.6)),
    ];
    std::iter::once(key).chain(fills.into_iter().take(rig.lights.saturating_sub(1))).collect()
}

/// A sphere on the left and a tilted torus on the right, shaded by `model`.
fn lit_scene(model: Model, material: Material, lit: &LitKnobs<'_>) -> Scene {
    let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 2.0, 6.0), Vec3::ZERO, 1.0));
    let sphere = scene.add_mesh(Mesh::sphere(SPHERE.0, 48, 24));
    // What `LitDemo::tessellate` cuts for screens up to about 800 pixels tall.
    let torus = scene.add_mesh(Mesh::torus(TORUS.0, TORUS.1, 48, 48));
    scene.objects.push(Object::lit(sphere, Mat4::from_translation(SPHERE.1), model, material));
    let tilted = Mat4::from_rotation_translation(Quat::from_rotation_x(1.1), TORUS.2);
    scene.objects.push(Object::lit(torus, tilted, model, material));
    scene.lights = light_rig(lit.rig);
    scene.ambient = Vec3::splat(lit.ambient as f32);
    scene
}

/// The knobs every lit demo has, whatever else its recipe adds: the rig,
/// the grey ambient (whose default differs between the demos, so each
/// declares its own) and the user's model.
pub struct LitKnobs<'a> {
    /// The key and fill lights.
    pub rig: &'a LightRig,
    /// The `ambient` knob.
    pub ambient: f64,
    /// The `model` knob.
    pub model: &'a ModelFile,
}

/// What tells the lit demos apart: a name, knobs, and a model with its
/// material.
pub trait LitRecipe: 'static {
    /// Demo name.
    const NAME: &'static str;
    /// Every knob of the demo.
    type Knobs: KnobSet;
    /// The knobs the lit scene reads of every lit demo.
    fn lit(knobs: &Self::Knobs) -> LitKnobs<'_>;
    /// The model and material the knobs describe.
    fn material(knobs: &Self::Knobs) -> Result<(Model, Material), DemoError>;
}

/// A demo that is one [`Scene`] drawn by the forward pass.
pub struct LitDemo<R> {
    view: ForwardView,
    recipe: PhantomData<R>,
    /// The sphere's and the torus's triangle counts as last cut for the
    /// screen (see [`LitDemo::tessellate`]).
    pub triangles: [usize; 2],
    /// Whether the `model` knob put a user's model in place of the sphere
    /// and the torus.
    user_model: bool,
}

/// The sphere's radius and centre, the torus's radii and centre.
const SPHERE: (f32, Vec3) = (1.0, Vec3::new(-1.2, 0.0, 0.0));
const TORUS: (f32, f32, Vec3) = (0.8, 0.32, Vec3::new(1.3, 0.0, 0.0));

impl<R: LitRecipe> LitDemo<R> {
    /// The scene for the given knobs (what the demo draws, for tests and
    /// for the reference renderer).
    pub fn scene(knobs: &R::Knobs) -> Result<Scene, DemoError> {
        let (lit, (model, material)) = (R::lit(knobs), R::material(knobs)?);
        let mut scene = lit_scene(model, material, &lit);
        let meshes: Vec<_> = scene.objects.iter().map(|o| o.mesh).collect();
        crate::user_files::put_model(&mut scene, lit.model, &meshes)?;
        Ok(scene)
    }

    /// Cuts the sphere and the torus as finely as `camera` at a viewport
    /// `height` pixels tall needs for their silhouettes to stay within half
    /// a pixel of the true surfaces (`lucent_scene::ScreenTolerance`), and
    /// uploads them where that changed: no finer than the screen shows,
    /// nor coarser. Returns the triangle counts.
    pub fn tessellate(&mut self, ctx: &GpuContext, camera: &Camera, height: u32) -> Result<[usize; 2], DemoError> {
        if self.user_model {
            // A user's model is drawn as it was made.
            return Ok(self.triangles);
        }
        let tol = ScreenTolerance::default();
        let sphere = Mesh::sphere_on_screen(SPHERE.0, pixels_per_unit(camera, height, SPHERE.1, SPHERE.0), tol);
        let outer = TORUS.0 + TORUS.1;
        let torus = Mesh::torus_on_screen(TORUS.0, TORUS.1, pixels_per_unit(camera, height, TORUS.2, outer), tol);
        for (i, mesh) in [sphere, torus].into_iter().enumerate() {
            if self.view.scene.meshes[i].triangle_count() != mesh.triangle_count() {
                if self.view.renderer.mesh(i).is_some() {
                    self.view.renderer.replace_mesh(ctx, i, &mesh)?;
                }
                self.view.scene.meshes[i] = mesh;
            }
        }
        self.triangles = [self.view.scene.meshes[0].triangle_count(), self.view.scene.meshes[1].triangle_count()];
        Ok(self.triangles)
    }
}

impl<R: LitRecipe> Demo for LitDemo<R> {
    const NAME: &'static str = R::NAME;
    #[cfg(feature = "truth")]
    const TRUTH: Option<crate::view_truths::TruthFn> = Some(crate::view_truths::lit::<R>);

    type Knobs = R::Knobs;

    fn new(ctx: &GpuContext, format: wgpu::TextureFormat, knobs: &Knobs) -> Result<Self, DemoError> {
        let knobs: R::Knobs = knobs.typed();
        let user_model = R::lit(&knobs).model.path().is_some();
        Ok(Self {
            view: ForwardView::new(ctx, format, Self::scene(&knobs)?),
            recipe: PhantomData,
            triangles: [0; 2],
            user_model,
        })
    }

    /// Rebuilds lights and materials from the knobs; meshes stay uploaded.
    fn knobs_changed(&mut self, knobs: &mut Knobs) -> Result<(), DemoError> {
        let fresh = Self::scene(&knobs.typed())?;
        let scene = &mut self.view.scene;
        scene.lights = fresh.lights;
        scene.ambient = fresh.ambient;
        for (o, f) in scene.objects.iter_mut().zip(fresh.objects) {
            o.material = f.material;
        }
        Ok(())
    }

    fn render(&mut self, camera: &Camera, frame: Frame<'_>) -> Result<(), DemoError> {
        self.tessellate(frame.ctx, camera, frame.target.size.1)?;
        self.view.draw(camera, frame)
    }
}
