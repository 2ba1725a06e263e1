//! Each demo's ground truth for any view: the window's live error traces
//! these for the camera, knobs and size it shows (`Demo::TRUTH`). They are
//! the truths the charts and automatic quality measure with, seen from
//! wherever the user has turned the camera.

use crate::live_truth::{Albedo, Sky, Truth, forward_truth};
use crate::user_files::EnvironmentFile;
use crate::{
    CubeMapName, DemoError, DepthOfFieldDemo, DepthOfFieldKnobs, DispersionKnobs, DynamicAo, DynamicAoKnobs,
    GlslThinFilm, HlslAnis, HlslAnisKnobs, HwShadowMap, HwShadowMapKnobs, Knobs, LitDemo, LitRecipe, MaterialChart,
    MaterialKnobs, NormalMap, Orbit, ProjectorDemo, ProjectorKnobs, Reflection, ReflectionKnobs, SHADOW_TARGET,
    SeparateSpecular, SeparateSpecularKnobs, ShadowMapFilter, ThinFilmKnobs,
};
use lucent_reference::glam::DVec3;
use lucent_reference::{AoSettings, Background, DiscLight, Lens, RenderSettings, Uniform};
use lucent_scene::{Camera, Scene};
use lucent_texture::SamplerPreset;

/// A demo's ground truth for the view `view` at `size`, with the knobs it
/// shows.
pub type TruthFn = fn(&Knobs, &Orbit, (u32, u32)) -> Result<Truth, DemoError>;

fn camera(view: &Orbit, (w, h): (u32, u32)) -> Camera {
    view.camera(w as f32 / h.max(1) as f32)
}

/// `diffuse` and `shiny`.
pub fn lit<R: LitRecipe>(knobs: &Knobs, view: &Orbit, size: (u32, u32)) -> Result<Truth, DemoError> {
    Ok(forward_truth(LitDemo::<R>::scene(&knobs.typed())?, view, size, Albedo::White))
}

/// `material`: the chart as the knobs left it.
pub fn material(knobs: &Knobs, view: &Orbit, size: (u32, u32)) -> Result<Truth, DemoError> {
    let (entries, selected) = MaterialChart::entries(knobs);
    let mut scene = MaterialChart::scene(&entries, selected)?;
    let sphere = scene.objects[0].mesh;
    crate::user_files::put_model(&mut scene, &knobs.typed::<MaterialKnobs>().model, &[sphere])?;
    Ok(forward_truth(scene, view, size, Albedo::White))
}

/// `hlslanis`: the lookup method reads its table as the object's texture.
pub fn hlslanis(knobs: &Knobs, view: &Orbit, size: (u32, u32)) -> Result<Truth, DemoError> {
    let knobs: HlslAnisKnobs = knobs.typed();
    let lut = HlslAnis::model(&knobs) == lucent_light::Model::ANISO_LUT;
    let albedo = if lut { Albedo::Table(HlslAnis::table(&knobs)) } else { Albedo::White };
    Ok(forward_truth(HlslAnis::scene(&knobs)?, view, size, albedo))
}

/// `separatespecular`: the checker, repeating.
pub fn separate_specular(knobs: &Knobs, view: &Orbit, size: (u32, u32)) -> Result<Truth, DemoError> {
    let knobs: SeparateSpecularKnobs = knobs.typed();
    let albedo = Albedo::Texture(SeparateSpecular::albedo(knobs.texture)?, SeparateSpecular::SAMPLER);
    Ok(forward_truth(SeparateSpecular::scene(&knobs)?, view, size, albedo))
}

/// `glslthinfilm`: the texture method reads its fringes as the texture.
pub fn thin_film(knobs: &Knobs, view: &Orbit, size: (u32, u32)) -> Result<Truth, DemoError> {
    let knobs: ThinFilmKnobs = knobs.typed();
    let albedo = Albedo::Table(GlslThinFilm::fringe_table(GlslThinFilm::indices(&knobs)));
    Ok(forward_truth(GlslThinFilm::scene(&knobs)?, view, size, albedo))
}

/// `normalmap`: the bricks traced at their texels (level 0), in passes of
/// four jittered samples a pixel, so that the passes average the shading
/// over each pixel: the integral the GPU's trilinear mips approximate by
/// averaging the map's normals before shading with them (where the bricks
/// shrink, an averaged normal is shorter and points elsewhere than the
/// normals it stands for, and a highlight's average is not the highlight of
/// the average). Sixteen passes, 64 samples a pixel.
pub fn normal_map(knobs: &Knobs, view: &Orbit, size: (u32, u32)) -> Result<Truth, DemoError> {
    let mut scene = NormalMap::scene(&knobs.typed())?;
    scene.camera = camera(view, size);
    let (albedo, normals) = NormalMap::textures()?;
    let settings = RenderSettings { shadows: false, samples_per_pixel: 4, ..RenderSettings::new(size.0, size.1) };
    let name = "lucent-reference: the map's texels traced in f64 by the model's CPU twin, 64 jittered samples a pixel";
    let maps = Albedo::Mapped { albedo, normals, preset: crate::normalmap::PRESET };
    Ok(Truth::traced(name, (scene, settings), Uniform(DVec3::ZERO), maps, 16))
}

/// `projector`: the slide is the texture the `Projected` model throws.
pub fn projector(knobs: &Knobs, view: &Orbit, size: (u32, u32)) -> Result<Truth, DemoError> {
    let knobs: ProjectorKnobs = knobs.typed();
    let slide = ProjectorDemo::slide(&ProjectorDemo::slide_source(&knobs))?;
    Ok(forward_truth(ProjectorDemo::scene(&knobs)?, view, size, Albedo::Texture(slide, SamplerPreset::LINEAR_CLAMP)))
}

/// `envmap` and `fresnel`: the mirrors and the glass traced (the scene in
/// itself, exact Fresnel, both interfaces of the glass) under the same sky.
pub fn environment(
    scene: Result<Scene, DemoError>,
    (cubemap, environment): (CubeMapName, &EnvironmentFile),
    view: &Orbit,
    size: (u32, u32),
) -> Result<Truth, DemoError> {
    let mut scene = scene?;
    scene.camera = camera(view, size);
    scene.objects[0].transform = crate::skybox_transform(&scene.camera);
    let cube = crate::environment::surroundings(cubemap, environment)?;
    let settings =
        RenderSettings { shadows: false, background: Background::Environment, ..RenderSettings::new(size.0, size.1) };
    let name = "lucent-reference: mirrors and glass traced (exact Fresnel, both interfaces, each object seen in the \
                others) under the same cube map, through each pixel's centre";
    Ok(Truth::traced(name, (scene, settings), Sky(cube), Albedo::White, 1))
}

/// `glsldispersion`: the spectral trace of the glass, one pass per wavelength.
pub fn dispersion(knobs: &Knobs, view: &Orbit, size: (u32, u32)) -> Result<Truth, DemoError> {
    let (knobs, camera) = (knobs.typed::<DispersionKnobs>(), camera(view, size));
    let name = "lucent-reference: the glass traced spectrally, its Cauchy index every 5 nm, CIE 1931 colours";
    Ok(Truth::new(name, Vec::new(), 1, move |_| {
        crate::glsldispersion_truth::traced_dispersion_seen(&knobs, camera, size, crate::DISPERSION_STEP_NM, 0)
    }))
}

/// `reflection`: the mirror traced among the room's real walls and objects.
pub fn reflection(knobs: &Knobs, view: &Orbit, size: (u32, u32)) -> Result<Truth, DemoError> {
    let knobs: ReflectionKnobs = knobs.typed();
    let at = Reflection::mirror_at(&knobs);
    let mut scene = Reflection::scene(0.0, at, false);
    let mirror = scene.objects[scene.objects.len() - 1].mesh;
    crate::user_files::put_model(&mut scene, &knobs.model, &[mirror])?;
    scene.camera = camera(view, size);
    // The orbit circles the mirror, wherever it stands.
    scene.camera.frame.origin += at;
    let settings = RenderSettings { shadows: false, max_depth: 2, ..RenderSettings::new(size.0, size.1) };
    let name = "lucent-reference: the mirror traced among the room's walls and moving objects (their first frame)";
    Ok(Truth::traced(name, (scene, settings), Uniform(DVec3::ZERO), Albedo::White, 1))
}

/// `hwshadowmap`: the light's visibility in every pixel, from the point
/// light, or (PCSS) from a disc of the light's radius, 16 rays a pass.
pub fn hwshadowmap(knobs: &Knobs, view: &Orbit, size: (u32, u32)) -> Result<Truth, DemoError> {
    let knobs: HwShadowMapKnobs = knobs.typed();
    let mut scene = HwShadowMap::scene(&knobs)?;
    scene.camera = camera(view, size);
    let center = HwShadowMap::light_position(&knobs).as_dvec3();
    let area = knobs.filter == ShadowMapFilter::Pcss;
    let (radius, samples, passes) = if area { (knobs.light_radius, 16, 16) } else { (0.0, 1, 1) };
    let light = DiscLight { center, axis: SHADOW_TARGET.as_dvec3() - center, radius, samples };
    let name = if area {
        "lucent-reference: the spot light's visibility traced from a disc of its radius (PCSS's area light)"
    } else {
        "lucent-reference: the spot light's visibility traced by one shadow ray a pixel"
    };
    let mut prepared = crate::live_truth::Prepare::new(scene);
    Ok(Truth::new(name, vec!["view=visibility".into()], passes, move |k| {
        let settings = RenderSettings { seed: u64::from(k), ..RenderSettings::new(size.0, size.1) };
        let mut image = prepared.get()?.light_visibility(&settings, &light)?;
        // Red is the visibility, green the object seen plus one (0: none).
        // The GPU's visibility view is grey over its clear colour.
        let sky = [0.02, 0.02, 0.03];
        image.linear.iter_mut().for_each(|p| *p = if p[1] == 0.0 { sky } else { [p[0]; 3] });
        Ok(image)
    }))
}

/// `depthoffield`: the thin lens traced, 16 lens and pixel samples a pass.
pub fn depth_of_field(knobs: &Knobs, view: &Orbit, size: (u32, u32)) -> Result<Truth, DemoError> {
    let knobs: DepthOfFieldKnobs = knobs.typed();
    let lens = DepthOfFieldDemo::lens(&knobs)?;
    let mut scene = DepthOfFieldDemo::scene_for(&knobs)?;
    scene.camera = lens.camera(&camera(view, size));
    let settings = RenderSettings {
        shadows: false,
        background: Background::Color(DVec3::new(0.55, 0.65, 0.8)),
        lens: Some(Lens { aperture_radius: lens.aperture_radius(), focus_distance: lens.focus_distance }),
        samples_per_pixel: 16,
        ..RenderSettings::new(size.0, size.1)
    };
    let name = "lucent-reference: the thin lens traced (the same aperture and focal plane), 16 samples a pass";
    Ok(Truth::traced(name, (scene, settings), Uniform(DVec3::ZERO), Albedo::White, 16))
}

/// `dynamicao`: the traced AO of the first frame, 64 rays a pixel a pass.
pub fn dynamic_ao(knobs: &Knobs, view: &Orbit, size: (u32, u32)) -> Result<Truth, DemoError> {
    let knobs: DynamicAoKnobs = knobs.typed();
    let mut scene = DynamicAo::scene_for(&knobs)?;
    scene.camera = camera(view, size);
    let ao = AoSettings { samples: 64, max_distance: knobs.max_distance };
    let name =
        "lucent-reference: the AO traced (the cosine-weighted open hemisphere within max_distance), 64 rays a pass";
    let mut prepared = crate::live_truth::Prepare::new(scene);
    Ok(Truth::new(name, vec!["view=ao".into()], 16, move |k| {
        let settings = RenderSettings { ao: Some(ao), seed: u64::from(k), ..RenderSettings::new(size.0, size.1) };
        Ok(prepared.get()?.ambient_occlusion(&settings)?)
    }))
}
