//! The `material` demo (gldemos.material): the classic material chart, a
//! grid of spheres whose rows vary ambient, diffuse and specular
//! reflectance and shininess, with the selected sphere editable.

use crate::view::ForwardView;
use crate::{Demo, DemoError, Frame, KnobSpec, Knobs, Orbit};
use glam::{DVec3, Mat4, Vec3};
use lucent_gpu::{GpuContext, wgpu};
use lucent_light::{Material, Model};
use lucent_scene::{Camera, Mesh, Object, Scene, WorldLight};

/// Spheres per row and rows.
pub const GRID: usize = 4;

/// What each row varies, with the four values along it.
const ROWS: [(&str, [f64; GRID]); GRID] = [
    ("ambient", [0.0, 0.25, 0.5, 1.0]),
    ("diffuse", [0.1, 0.4, 0.7, 1.0]),
    ("specular", [0.0, 0.25, 0.5, 1.0]),
    ("shininess", [4.0, 16.0, 64.0, 256.0]),
];

/// The base of every sphere: the row's parameter replaces one of these.
const BASE: [f64; 4] = [0.2, 0.7, 0.5, 32.0];

/// The hue of each row, so that rows read apart.
const HUES: [[f64; 3]; GRID] = [[0.9, 0.35, 0.2], [0.25, 0.6, 0.9], [0.35, 0.8, 0.35], [0.85, 0.75, 0.3]];

/// The four edited parameters of one sphere.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChartEntry {
    /// Ambient reflectance, times the row's hue.
    pub ambient: f64,
    /// Diffuse reflectance, times the row's hue.
    pub diffuse: f64,
    /// Specular reflectance (white).
    pub specular: f64,
    /// Phong exponent.
    pub shininess: f64,
    /// The row's hue.
    pub hue: DVec3,
}

impl ChartEntry {
    fn at(index: usize) -> Self {
        let (row, col) = (index / GRID, index % GRID);
        let mut p = BASE;
        p[row] = ROWS[row].1[col];
        Self { ambient: p[0], diffuse: p[1], specular: p[2], shininess: p[3], hue: DVec3::from_array(HUES[row]) }
    }

    fn material(&self) -> Result<Material, DemoError> {
        Material::classic(self.hue * self.ambient, self.hue * self.diffuse, DVec3::splat(self.specular), self.shininess)
            .map_err(|e| DemoError::Usage(e.to_string()))
    }

    fn show(&self, knobs: &mut Knobs) {
        knobs.put_float("ambient", self.ambient);
        knobs.put_float("diffuse", self.diffuse);
        knobs.put_float("specular", self.specular);
        knobs.put_float("shininess", self.shininess);
    }

    fn edit(&mut self, knobs: &Knobs, only_set: bool) {
        let take = |name: &str| !only_set || knobs.was_set(name);
        if take("ambient") {
            self.ambient = knobs.float("ambient");
        }
        if take("diffuse") {
            self.diffuse = knobs.float("diffuse");
        }
        if take("specular") {
            self.specular = knobs.float("specular");
        }
        if take("shininess") {
            self.shininess = knobs.float("shininess");
        }
    }
}

/// The material chart.
pub struct MaterialChart {
    entries: Vec<ChartEntry>,
    selected: usize,
    view: ForwardView,
}

fn sphere_transform(index: usize, selected: usize) -> Mat4 {
    let (row, col) = (index / GRID, index % GRID);
    let spacing = 2.3;
    let offset = (GRID as f32 - 1.0) * 0.5;
    let at = Vec3::new((col as f32 - offset) * spacing, (offset - row as f32) * spacing, 0.0);
    // The selected sphere stands out a little, so that editing shows where.
    let scale = if index == selected { 1.12 } else { 1.0 };
    Mat4::from_scale_rotation_translation(Vec3::splat(scale), glam::Quat::IDENTITY, at)
}

impl MaterialChart {
    /// The chart's materials after the knobs: the selected sphere takes the
    /// knobs the user set.
    pub fn entries(knobs: &Knobs) -> (Vec<ChartEntry>, usize) {
        let mut entries: Vec<ChartEntry> = (0..GRID * GRID).map(ChartEntry::at).collect();
        let selected = knobs.int("selected") as usize;
        entries[selected].edit(knobs, true);
        (entries, selected)
    }

    /// The scene for the given entries.
    pub fn scene(entries: &[ChartEntry], selected: usize) -> Result<Scene, DemoError> {
        let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 0.0, 14.0), Vec3::ZERO, 1.0));
        let sphere = scene.add_mesh(Mesh::sphere(0.95, 40, 20));
        for (i, e) in entries.iter().enumerate() {
            scene.objects.push(Object::lit(sphere, sphere_transform(i, selected), Model::Classic, e.material()?));
        }
        scene.lights.push(WorldLight::point(Vec3::new(-6.0, 7.0, 9.0), Vec3::ONE));
        scene.ambient = Vec3::splat(0.5);
        Ok(scene)
    }
}

impl Demo for MaterialChart {
    const NAME: &'static str = "material";

    fn knob_specs() -> Vec<KnobSpec> {
        let base = ChartEntry::at(0);
        crate::knob_table! {
            int selected(0, 15, 0) "which sphere the other knobs edit: row-major, 0 top left to 15";
            float ambient(0.0, 1.0, 0.05, base.ambient) "ambient reflectance of the selected sphere";
            float diffuse(0.0, 1.0, 0.05, base.diffuse) "diffuse reflectance of the selected sphere";
            float specular(0.0, 1.0, 0.05, base.specular) "specular reflectance of the selected sphere";
            float shininess(0.0, 512.0, 8.0, base.shininess) "Phong exponent of the selected sphere";
        }
    }

    fn initial_view() -> Orbit {
        Orbit { pitch: 0.0, distance: 14.0, ..Orbit::default() }
    }

    fn extra_keys() -> &'static str {
        "select `selected` and press Up/Down to pick a sphere; the other knobs then show and edit it"
    }

    fn new(ctx: &GpuContext, format: wgpu::TextureFormat, knobs: &Knobs) -> Result<Self, DemoError> {
        let (entries, selected) = Self::entries(knobs);
        let scene = Self::scene(&entries, selected)?;
        Ok(Self { entries, selected, view: ForwardView::new(ctx, format, scene) })
    }

    fn knobs_changed(&mut self, knobs: &mut Knobs) -> Result<(), DemoError> {
        let selected = knobs.int("selected") as usize;
        if selected != self.selected {
            // A new selection: the knobs now show that sphere.
            self.selected = selected;
            self.entries[selected].show(knobs);
        } else {
            self.entries[selected].edit(knobs, false);
        }
        for (i, (object, entry)) in self.view.scene.objects.iter_mut().zip(&self.entries).enumerate() {
            object.material = entry.material()?;
            object.transform = sphere_transform(i, self.selected);
        }
        Ok(())
    }

    fn render(&mut self, camera: &Camera, frame: Frame<'_>) -> Result<(), DemoError> {
        let Frame { ctx, target, encoder, timer } = frame;
        self.view.draw(ctx, camera, target, encoder, timer)
    }
}
