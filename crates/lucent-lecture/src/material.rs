//! The `material` demo (gldemos.material): the classic material chart, spheres whose
//! rows vary ambient, diffuse, specular and shininess, the selected one editable.

use crate::user_files::ModelFile;
use crate::view::ForwardView;
use crate::{Demo, DemoError, Frame, KnobId, Knobs, Orbit};
use glam::{DVec3, Mat4, Vec3};
use lucent_gpu::{GpuContext, wgpu};
use lucent_light::{Material, Model};
use lucent_scene::{Camera, Mesh, Object, Scene, WorldLight};

/// Spheres per row and rows.
pub(crate) const GRID: usize = 4;
/// The four values along each row: row r varies the r-th of [`PARAMETERS`].
const ROWS: [[f64; GRID]; GRID] =
    [[0.0, 0.25, 0.5, 1.0], [0.1, 0.4, 0.7, 1.0], [0.0, 0.25, 0.5, 1.0], [4.0, 16.0, 64.0, 256.0]];

/// The base of every sphere: the row's parameter replaces one of these.
const BASE: [f64; 4] = [0.2, 0.7, 0.5, 32.0];
/// The hue of each row, so that rows read apart.
const HUES: [[f64; 3]; GRID] = [[0.9, 0.35, 0.2], [0.25, 0.6, 0.9], [0.35, 0.8, 0.35], [0.85, 0.75, 0.3]];

/// The knobs that edit the selected sphere, in [`ChartEntry::values`] order.
const PARAMETERS: [KnobId; 4] =
    [MaterialKnobs::ambient, MaterialKnobs::diffuse, MaterialKnobs::specular, MaterialKnobs::shininess];

/// One sphere of the chart.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChartEntry {
    /// Ambient and diffuse reflectance (times the hue), specular (white), Phong exponent.
    pub values: [f64; 4],
    /// The row's hue.
    pub hue: DVec3,
}

impl ChartEntry {
    fn at(index: usize) -> Self {
        let (row, col) = (index / GRID, index % GRID);
        let mut values = BASE;
        values[row] = ROWS[row][col];
        Self { values, hue: DVec3::from_array(HUES[row]) }
    }

    fn material(&self) -> Result<Material, DemoError> {
        let [ambient, diffuse, specular, shininess] = self.values;
        Ok(Material::classic(self.hue * ambient, self.hue * diffuse, DVec3::splat(specular), shininess)?)
    }

    /// The knobs show this sphere's values.
    fn show(&self, knobs: &mut Knobs) {
        PARAMETERS.iter().zip(self.values).for_each(|(&knob, v)| knobs.put_float(knob, v));
    }

    /// This sphere takes the values of `knobs` that `take` picks.
    fn edit(&mut self, knobs: &MaterialKnobs, take: impl Fn(KnobId) -> bool) {
        let values = [knobs.ambient, knobs.diffuse, knobs.specular, knobs.shininess];
        for ((&knob, v), new) in PARAMETERS.iter().zip(&mut self.values).zip(values) {
            if take(knob) {
                *v = new;
            }
        }
    }
}

/// The material chart: its spheres, the one selected, and their view.
pub struct MaterialChart {
    entries: Vec<ChartEntry>,
    selected: usize,
    view: ForwardView,
}

/// Where sphere `index` stands, 2.3 apart in the grid.
fn sphere_transform(index: usize, selected: usize) -> Mat4 {
    let (row, col, spacing, offset) = (index / GRID, index % GRID, 2.3, (GRID as f32 - 1.0) * 0.5);
    let at = Vec3::new((col as f32 - offset) * spacing, (offset - row as f32) * spacing, 0.0);
    // The selected sphere stands out a little, so that editing shows where.
    let scale = if index == selected { 1.12 } else { 1.0 };
    Mat4::from_scale_rotation_translation(Vec3::splat(scale), glam::Quat::IDENTITY, at)
}

impl MaterialChart {
    /// The chart's materials after the knobs: the selected sphere takes those set.
    pub fn entries(knobs: &Knobs) -> (Vec<ChartEntry>, usize) {
        let mut entries: Vec<ChartEntry> = (0..GRID * GRID).map(ChartEntry::at).collect();
        let typed: MaterialKnobs = knobs.typed();
        entries[typed.selected].edit(&typed, |knob| knobs.was_set(knob));
        (entries, typed.selected)
    }

    /// The scene for the given entries.
    pub fn scene(entries: &[ChartEntry], selected: usize) -> Result<Scene, DemoError> {
        let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 0.0, 14.0), Vec3::ZERO, 1.0));
        let sphere = scene.add_mesh(Mesh::sphere(0.95, 40, 20));
        for (i, e) in entries.iter().enumerate() {
            scene.objects.push(Object::lit(sphere, sphere_transform(i, selected), Model::CLASSIC, e.material()?));
        }
        scene.lights.push(WorldLight::point(Vec3::new(-6.0, 7.0, 9.0), Vec3::ONE));
        scene.ambient = Vec3::splat(0.5);
        Ok(scene)
    }
}

crate::knob_table! {
    /// The `material` demo's knobs: the selected sphere, and its values
    /// (the first sphere's by default).
    pub struct MaterialKnobs {
        int selected: usize(0, 15, 0) "which sphere the other knobs edit: row-major, 0 top left to 15";
        float ambient(0.0, 1.0, 0.05, ChartEntry::at(0).values[0]) "ambient reflectance of the selected sphere";
        float diffuse(0.0, 1.0, 0.05, ChartEntry::at(0).values[1]) "diffuse reflectance of the selected sphere";
        float specular(0.0, 1.0, 0.05, ChartEntry::at(0).values[2]) "specular reflectance of the selected sphere";
        float shininess(0.0, 512.0, 8.0, ChartEntry::at(0).values[3]) "Phong exponent of the selected sphere";
        knobs model: ModelFile "a user's model in place of the spheres";
    }
}

impl Demo for MaterialChart {
    const NAME: &'static str = "material";
    #[cfg(feature = "truth")]
    const TRUTH: Option<crate::view_truths::TruthFn> = Some(crate::view_truths::material);

    type Knobs = MaterialKnobs;

    fn initial_view() -> Orbit {
        Orbit { pitch: 0.0, distance: 14.0, ..Orbit::default() }
    }

    fn extra_keys() -> &'static str {
        "select `selected` and press Up/Down to pick a sphere; the other knobs then show and edit it"
    }

    fn new(ctx: &GpuContext, format: wgpu::TextureFormat, knobs: &Knobs) -> Result<Self, DemoError> {
        let (entries, selected) = Self::entries(knobs);
        let mut scene = Self::scene(&entries, selected)?;
        let sphere = scene.objects[0].mesh;
        crate::user_files::put_model(&mut scene, &knobs.typed::<MaterialKnobs>().model, &[sphere])?;
        Ok(Self { view: ForwardView::new(ctx, format, scene), entries, selected })
    }

    fn knobs_changed(&mut self, knobs: &mut Knobs) -> Result<(), DemoError> {
        let typed: MaterialKnobs = knobs.typed();
        let selected = typed.selected;
        if selected != self.selected {
            // A new selection: the knobs now show that sphere.
            self.selected = selected;
            self.entries[selected].show(knobs);
        } else {
            self.entries[selected].edit(&typed, |_| true);
        }
        for (i, (object, entry)) in self.view.scene.objects.iter_mut().zip(&self.entries).enumerate() {
            object.material = entry.material()?;
            object.transform = sphere_transform(i, self.selected);
        }
        Ok(())
    }

    fn render(&mut self, camera: &Camera, frame: Frame<'_>) -> Result<(), DemoError> {
        self.view.draw(camera, frame)
    }
}
