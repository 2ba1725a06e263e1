//! What the environment-mapping demos (`envmap`, `fresnel`,
//! `glsldispersion`) share: the cube maps a `cubemap` knob chooses, and
//! their frame (lucent-scene's skybox, the cube bound to the forward pass
//! once, the pass), written once in [`EnvironmentView`].

use crate::user_files::EnvironmentFile;
use crate::view::ForwardView;
use crate::{DemoError, Frame};
use glam::{Vec3, Vec4};
use lucent_gpu::{GpuContext, GpuTexture, wgpu};
use lucent_scene::{Camera, Scene};
use lucent_texture::{CubeFace, CubeMap, Role, SamplerPreset, TexelFormat, sky_cube};

/// Texels per face of the demos' cube maps.
pub const CUBE_SIZE: u32 = 256;

crate::knob_choice! {
    /// The cube maps a `cubemap` knob offers ([`environment_cube`]).
    pub enum CubeMapName { Sky = "sky", Faces = "faces", Checker = "checker" }
}

/// The cube map called `name`: `sky` (lucent-texture's labelled sky, one
/// hue per face over a sky gradient), `faces` (one solid colour per face,
/// the colours of lucent-reference's `FaceColors`), or `checker` (grey and
/// white squares, 8 a face edge, with no colour of its own, so that every
/// colour a material shows is its own).
pub fn environment_cube(name: CubeMapName) -> Result<CubeMap, DemoError> {
    let bad = DemoError::Texture;
    match name {
        CubeMapName::Faces => {
            const FACES: [Vec3; 6] = [
                Vec3::new(0.9, 0.2, 0.2),
                Vec3::new(0.2, 0.9, 0.9),
                Vec3::new(0.2, 0.9, 0.2),
                Vec3::new(0.9, 0.2, 0.9),
                Vec3::new(0.2, 0.3, 0.9),
                Vec3::new(0.9, 0.8, 0.2),
            ];
            CubeMap::from_fn("faces", CUBE_SIZE, TexelFormat::Rgba8, Role::Color, |f: CubeFace, _, _| {
                FACES[f.index() as usize].extend(1.0)
            })
            .map_err(bad)
        }
        CubeMapName::Checker => {
            let cell = CUBE_SIZE / 8;
            CubeMap::from_fn("checker", CUBE_SIZE, TexelFormat::Rgba8, Role::Color, |_, x, y| {
                if (x / cell + y / cell).is_multiple_of(2) {
                    Vec4::new(0.9, 0.9, 0.9, 1.0)
                } else {
                    Vec4::new(0.05, 0.05, 0.05, 1.0)
                }
            })
            .map_err(bad)
        }
        CubeMapName::Sky => sky_cube(CUBE_SIZE).map_err(bad),
    }
}

/// The surroundings a cube-map demo shows: the `environment` knob's sky if
/// it names a file, else the cube map the `cubemap` knob names (what its
/// ground truth traces under).
#[cfg(feature = "truth")]
pub(crate) fn surroundings(cubemap: CubeMapName, environment: &EnvironmentFile) -> Result<CubeMap, DemoError> {
    match crate::user_files::user_environment(environment, CUBE_SIZE)? {
        Some(cube) => Ok(cube),
        None => environment_cube(cubemap),
    }
}

/// How the demos read their cube maps: bilinear, level 0 (the models read
/// level 0; cube maps wrap seamlessly whatever the preset says).
pub const CUBE_PRESET: SamplerPreset = SamplerPreset::LINEAR_CLAMP;

/// The skybox: lucent-scene's (re-exported for the demos' callers).
pub use lucent_scene::skybox_transform;

/// What `envmap`, `fresnel` and `glsldispersion` draw: a scene with the
/// skybox added, lit by the cube map the `cubemap` knob names.
pub(crate) struct EnvironmentView {
    pub view: ForwardView,
    skybox: usize,
    cube: BoundCube,
    /// The cube map the knobs ask for.
    pub wanted: CubeMapName,
}

impl EnvironmentView {
    /// `scene`, which holds a skybox ([`Scene::add_skybox`]), showing the
    /// `environment` knob's file or else the cube map `wanted` (the
    /// `cubemap` knob's).
    pub(crate) fn new(
        ctx: &GpuContext,
        format: wgpu::TextureFormat,
        scene: Scene,
        (wanted, environment): (CubeMapName, &EnvironmentFile),
    ) -> Result<Self, DemoError> {
        let skybox = scene
            .objects
            .iter()
            .position(|o| o.model == lucent_light::Model::SKYBOX)
            .ok_or(DemoError::Internal("an environment demo's scene has no skybox"))?;
        let cube = BoundCube { bound: None, user: crate::user_files::user_environment(environment, CUBE_SIZE)? };
        Ok(Self { view: ForwardView::new(ctx, format, scene), skybox, cube, wanted })
    }

    /// The skybox's object index.
    pub(crate) fn skybox(&self) -> usize {
        self.skybox
    }

    /// The skybox moved to the eye, the cube map bound, the forward pass recorded.
    pub(crate) fn render(&mut self, camera: &Camera, frame: Frame<'_>) -> Result<(), DemoError> {
        let ctx = frame.ctx;
        self.view.scene.objects[self.skybox].transform = skybox_transform(camera);
        self.view.prepare(ctx, camera, frame.target)?;
        self.cube.bind(ctx, &mut self.view, self.wanted)?;
        self.view.encode(frame)
    }
}

/// The cube map bound to a forward view, rebuilt only when the knob asking
/// for it changes.
#[derive(Default)]
pub(crate) struct BoundCube {
    /// What is bound: a named cube map, or (`None`) the user's sky.
    bound: Option<(Option<CubeMapName>, GpuTexture)>,
    /// A user's sky, which takes the place of every named cube map.
    pub user: Option<CubeMap>,
}

impl BoundCube {
    /// Uploads and binds the cube map `name` (one of [`CubeMapName`]'s) as the
    /// environment of every object of `view`, unless it already is. Call
    /// after [`ForwardView::prepare`].
    pub(crate) fn bind(
        &mut self,
        ctx: &GpuContext,
        view: &mut ForwardView,
        name: CubeMapName,
    ) -> Result<(), DemoError> {
        let shown = if self.user.is_some() { None } else { Some(name) };
        if self.bound.as_ref().is_some_and(|(n, _)| *n == shown) {
            return Ok(());
        }
        let texture = match &self.user {
            Some(cube) => GpuTexture::from_cube(ctx, cube, &CUBE_PRESET)?,
            None => GpuTexture::from_cube(ctx, &environment_cube(name)?, &CUBE_PRESET)?,
        };
        view.renderer.set_environment(ctx, &texture)?;
        self.bound = Some((shown, texture));
        Ok(())
    }
}
