//! The `hwshadowmap` demo's scene and the shadow light its knobs describe:
//! the spot light's place, its projector's depth fit, filter and bias. The
//! demo draws it; its ground truth (`hwshadowmap_truth`), the shadow charts and
//! the frame bench trace or sweep the same scene from the same knobs.

use crate::hwshadowmap::{
    Casters, DepthFit, HwShadowMapKnobs, ShadowMapBias, ShadowMapFilter, ShadowMapView, SpotSlide,
};
use crate::{DemoError, HwShadowMap};
use glam::{DVec3, Mat4, Vec3};
use lucent_light::{Material, Model, ShadowedOutput};
use lucent_projector::{Projector, ProjectorError};
use lucent_scene::{Camera, Mesh, Object, Scene, ShadowBias, ShadowFilter, ShadowLight, Slide, WorldLight};

/// Where the spot light aims.
pub const SHADOW_TARGET: Vec3 = Vec3::new(0.0, 0.3, 0.0);
/// The light's azimuth about the vertical, radians (its elevation and
/// distance are knobs).
const LIGHT_AZIMUTH: f32 = 2.5;
/// The original's fixed frustum depths.
pub const FIXED_NEAR: f32 = 0.5;
/// See [`FIXED_NEAR`].
pub const FIXED_FAR: f32 = 5.0;

impl HwShadowMap {
    /// The light's position for the `elevation` (degrees) and `distance` knobs.
    pub fn light_position(knobs: &HwShadowMapKnobs) -> Vec3 {
        let elevation = (knobs.elevation as f32).to_radians();
        let distance = knobs.distance as f32;
        let horizontal = Vec3::new(LIGHT_AZIMUTH.cos(), 0.0, LIGHT_AZIMUTH.sin());
        SHADOW_TARGET + (horizontal * elevation.cos() + Vec3::Y * elevation.sin()) * distance
    }

    /// The light's projector: a square spot of the `fov` knob aimed at the
    /// scene, its near and far fitted to the scene's vertices, the
    /// original's fixed 0.5 and 5, or (`fit=ratio`) the fitted far with the
    /// near plane pulled in to far / `far_over_near`, which spends the depth
    /// buffer's precision near the light where nothing is.
    pub fn projector(knobs: &HwShadowMapKnobs, scene: &Scene) -> Result<Projector, DemoError> {
        // Straight down, the up vector must not be the view direction.
        let up = if knobs.elevation > 89.0 { Vec3::Z } else { Vec3::Y };
        let (position, fov) = (Self::light_position(knobs), (knobs.fov as f32).to_radians());
        let fail = |e: ProjectorError| DemoError::Usage(format!("{e} (knobs elevation, distance, fov, fit)"));
        let spot =
            Projector::perspective(position, SHADOW_TARGET, up, fov, 1.0, FIXED_NEAR, FIXED_FAR).map_err(fail)?;
        let fitted = || spot.with_fitted_depth(&scene.world_vertices()).map_err(fail);
        match knobs.fit {
            DepthFit::Fixed => Ok(spot),
            DepthFit::Ratio => fitted()?.with_depth_ratio(knobs.far_over_near as f32).map_err(fail),
            DepthFit::Fitted => fitted(),
        }
    }

    /// The [`ShadowLight`] the knobs describe for `scene`: each filter
    /// and bias scheme with the amounts it reads.
    pub fn shadow_light(knobs: &HwShadowMapKnobs, scene: &Scene) -> Result<ShadowLight, DemoError> {
        let filter = match knobs.filter {
            ShadowMapFilter::None => ShadowFilter::Nearest,
            ShadowMapFilter::Hardware => ShadowFilter::Hardware,
            ShadowMapFilter::Pcf3 => ShadowFilter::Pcf { taps: 3 },
            ShadowMapFilter::Pcf5 => ShadowFilter::Pcf { taps: 5 },
            ShadowMapFilter::Pcf7 => ShadowFilter::Pcf { taps: 7 },
            ShadowMapFilter::Pcss => ShadowFilter::Pcss { light_radius: knobs.light_radius },
            ShadowMapFilter::Vsm => ShadowFilter::Vsm { blur: knobs.vsm_blur, bleed_reduction: knobs.vsm_bleed },
        };
        let bias = match knobs.bias {
            ShadowMapBias::Constant => ShadowBias::Constant(knobs.constant_bias),
            ShadowMapBias::Slope => {
                ShadowBias::Slope { units: knobs.slope_units, slope_scale: knobs.slope_scale as f32 }
            }
            ShadowMapBias::NormalOffset => ShadowBias::NormalOffset(knobs.normal_offset),
            ShadowMapBias::Adaptive => ShadowBias::Adaptive(knobs.adaptive_epsilon),
        };
        let (projector, size) = (Self::projector(knobs, scene)?, knobs.map_size);
        Ok(ShadowLight { projector, size, filter, bias, depth_test: knobs.view != ShadowMapView::Camera })
    }

    /// A floor, a box standing on it, a sphere and a floating torus, all
    /// `Shadowed`, lit by the spot light (the first light) and a dim ambient.
    /// Without the `slide` knob's `none`, the spot projects that slide.
    pub fn scene(knobs: &HwShadowMapKnobs) -> Result<Scene, DemoError> {
        let mut scene = Scene::new(Camera::looking_at(Vec3::new(4.5, 4.0, 5.5), Vec3::new(0.0, 0.4, 0.0), 1.0));
        let floor = scene.add_mesh(Mesh::plane(8.0, 8.0, 1));
        let cube = scene.add_mesh(Mesh::cube(1.0));
        let sphere = scene.add_mesh(Mesh::sphere(0.5, 40, 20));
        let torus = scene.add_mesh(Mesh::torus(0.45, 0.12, 48, 16));
        let view_only =
            if knobs.view == ShadowMapView::Visibility { ShadowedOutput::Visibility } else { ShadowedOutput::Lit };
        let objects = [
            (floor, Mat4::IDENTITY, DVec3::splat(0.85)),
            (cube, Mat4::from_translation(Vec3::new(-0.3, 0.5, 0.4)), DVec3::new(0.85, 0.6, 0.45)),
            (sphere, Mat4::from_translation(Vec3::new(1.1, 0.5, -0.6)), DVec3::new(0.5, 0.7, 0.9)),
            (
                torus,
                Mat4::from_translation(Vec3::new(0.2, 1.6, -0.9)) * Mat4::from_rotation_x(1.2),
                DVec3::new(0.6, 0.85, 0.5),
            ),
        ];
        // Every mesh is added whatever `casters` says, so a renderer that saw
        // one scene keeps the same mesh indices for the other.
        let kept = if knobs.casters == Casters::None { 1 } else { objects.len() };
        for (mesh, transform, color) in objects.into_iter().take(kept) {
            let material = Material::matte(color).with(view_only)?;
            scene.objects.push(Object::lit(mesh, transform, Model::SHADOWED, material));
        }
        crate::user_files::put_model(&mut scene, &knobs.model, &[cube, sphere, torus])?;
        scene.lights.push(WorldLight::point(Self::light_position(knobs), Vec3::splat(1.0)));
        scene.ambient = Vec3::splat(0.12);
        scene.shadow = Some(Self::shadow_light(knobs, &scene)?);
        scene.slide = (knobs.slide != SpotSlide::None)
            .then(|| scene.shadow.map(|s| Slide { projector: s.projector, reject_behind: true }))
            .flatten();
        Ok(scene)
    }
}
