//! The scene description.

use crate::{Camera, Mesh};
use glam::{DVec3, Mat4, Vec3};
use lucent_light::{Light, LightError, Lights, Material, Model, ShadowBiasKind, ShadowFilterKind};

/// A mesh of one [`Scene`]: its index in [`Scene::meshes`] and the scene it
/// was added to, so that a handle carried to another scene is an error
/// ([`SceneError::ForeignMesh`](crate::SceneError::ForeignMesh)) rather
/// than whatever mesh that scene holds at the index. Made only by
/// [`Scene::add_mesh`] and [`Scene::find_mesh`]; a clone of a scene takes
/// the handles of the scene it was cloned from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct MeshId {
    scene: u64,
    index: usize,
}

impl MeshId {
    /// The mesh's index in its scene's [`Scene::meshes`].
    pub fn index(self) -> usize {
        self.index
    }
}

/// Every scene's identity, unique in the process.
static NEXT_SCENE: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);

/// How light leaves a surface beyond the local lighting model.
///
/// The GPU forward pass shades every surface with its [`Model`] and ignores
/// this; the CPU reference (lucent-reference) traces the mirror and glass
/// rays, so that a later technique has a ground truth to be compared with.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Surface {
    /// Shaded by the object's model, lights occluded by shadows.
    #[default]
    Lit,
    /// A perfect mirror, tinted by the material's colour (as
    /// `lucent_light::Material::mirror` tints the cube map on the GPU).
    Mirror,
    /// A smooth dielectric (glass, water) that reflects and refracts.
    Dielectric {
        /// Index of refraction, > 0 (1.5 for glass).
        ior: f32,
    },
}

/// A mesh placed in the world with a material.
#[derive(Clone, Debug, PartialEq)]
pub struct Object {
    /// Which mesh.
    pub mesh: MeshId,
    /// Object -> world; may scale non-uniformly.
    pub transform: Mat4,
    /// Which lighting model shades it.
    pub model: Model,
    /// Its reflectance.
    pub material: Material,
    /// Mirror or glass for the CPU reference; [`Surface::Lit`] for the rest.
    pub surface: Surface,
}

impl Object {
    /// A grey diffuse object at the origin.
    pub fn new(mesh: MeshId) -> Self {
        Self {
            mesh,
            transform: Mat4::IDENTITY,
            model: Model::DIFFUSE,
            material: Material::matte(DVec3::splat(0.8)),
            surface: Surface::Lit,
        }
    }

    /// A lit object: `mesh` placed by `transform`, shaded by `model` with
    /// `material` (what most scenes are made of, one line each).
    pub fn lit(mesh: MeshId, transform: Mat4, model: Model, material: Material) -> Self {
        Self { mesh, transform, model, material, surface: Surface::Lit }
    }
}

/// A light in world coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum WorldLight {
    /// A point light.
    Point {
        /// World position.
        position: Vec3,
        /// RGB intensity.
        color: Vec3,
    },
    /// A light infinitely far away.
    Directional {
        /// World direction *towards* the light.
        to_light: Vec3,
        /// RGB intensity.
        color: Vec3,
    },
}

impl WorldLight {
    /// A point light.
    pub fn point(position: Vec3, color: Vec3) -> Self {
        Self::Point { position, color }
    }

    /// A directional light shining from `to_light`.
    pub fn directional(to_light: Vec3, color: Vec3) -> Self {
        Self::Directional { to_light, color }
    }

    /// The light in eye coordinates, as the shading models take it.
    pub fn to_eye(&self, view: &Mat4) -> Light {
        match *self {
            Self::Point { position, color } => {
                Light::point(view.transform_point3(position).as_dvec3(), color.as_dvec3())
            }
            Self::Directional { to_light, color } => {
                Light::directional(view.transform_vector3(to_light).as_dvec3(), color.as_dvec3())
            }
        }
    }
}

/// Everything one frame draws. Two scenes are equal when what they hold is;
/// which scene a [`MeshId`] belongs to is not compared.
#[derive(Clone, Debug)]
pub struct Scene {
    /// Which scene the [`MeshId`]s it hands out belong to.
    id: u64,
    /// Mesh storage; objects refer to it by [`MeshId`] so instances share data.
    pub meshes: Vec<Mesh>,
    /// What is drawn.
    pub objects: Vec<Object>,
    /// World-space lights.
    pub lights: Vec<WorldLight>,
    /// Ambient light colour (reflected by each material's colour).
    pub ambient: Vec3,
    /// The viewer.
    pub camera: Camera,
    /// The box an environment cube map's surroundings are corrected to
    /// (parallax-corrected reflections), if the scene has one.
    pub environment_proxy: Option<lucent_light::EnvironmentProxy>,
    /// The slide projector the `Projected` model reads, if the scene has one.
    pub slide: Option<Slide>,
    /// The shadow map the `Shadowed` model reads for the first light, if the
    /// scene has one.
    pub shadow: Option<ShadowLight>,
}

impl PartialEq for Scene {
    fn eq(&self, other: &Self) -> bool {
        (&self.meshes, &self.objects, &self.lights, self.ambient, &self.camera)
            == (&other.meshes, &other.objects, &other.lights, other.ambient, &other.camera)
            && (self.environment_proxy, self.slide, self.shadow) == (other.environment_proxy, other.slide, other.shadow)
    }
}

/// A light that casts shadows through a depth map: where the map is drawn
/// from and how the eye pass reads it. The light itself is the scene's
/// first [`WorldLight`], which should stand at the projector's position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShadowLight {
    /// The light's pose and frustum (the depth pass's `Ps * Ms`).
    pub projector: lucent_projector::Projector,
    /// Texels per side of the map.
    pub size: u32,
    /// How the eye pass filters the map's depth comparisons.
    pub filter: ShadowFilter,
    /// How a receiver is kept from shadowing itself.
    pub bias: ShadowBias,
    /// Off: the light's cone without the depth test.
    pub depth_test: bool,
}

/// How the eye pass filters a shadow map's depth comparisons. Each filter
/// carries the amounts only it reads, so a setting cannot name an amount
/// its filter ignores.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ShadowFilter {
    /// One texel: hard, aliased edges.
    Nearest,
    /// The comparison sampler's 2x2 taps, bilinearly weighted.
    Hardware,
    /// Percentage-closer filtering over `taps` x `taps` texels (1 to
    /// `lucent_light::shadow::SHADOW_MAX_KERNEL`; more is clamped).
    Pcf {
        /// Taps per side.
        taps: u32,
    },
    /// Percentage-closer soft shadows: a blocker search, then a PCF up to
    /// 7x7 sized by the penumbra of an area light of `light_radius`.
    Pcss {
        /// The area light's radius, world units.
        light_radius: f64,
    },
    /// Variance shadow maps: the depth's first two moments, box-blurred,
    /// bounded by Chebyshev's inequality.
    Vsm {
        /// The moments' blur radius in texels (0: only the bilinear fetch).
        blur: u32,
        /// The part of the bound cut away as light bleeding, in [0, 1).
        bleed_reduction: f64,
    },
}

/// How a receiver is kept from shadowing itself (shadow acne).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ShadowBias {
    /// The receiver's depth moved towards the light, world units.
    Constant(f64),
    /// The map drawn with the rasteriser's polygon offset, which the
    /// shadow pass applies (the lookup adds nothing).
    Slope {
        /// Constant offset, in the depth format's smallest steps.
        units: i32,
        /// Factor on the depth slope.
        slope_scale: f32,
    },
    /// The lookup point moved along the surface normal, texels.
    NormalOffset(f64),
    /// The receiver's plane depth at the texel, with a margin in world units.
    Adaptive(f64),
}

impl ShadowFilter {
    /// lucent-light's filter and taps per side for the models.
    pub fn mode(&self) -> (ShadowFilterKind, u32) {
        match *self {
            ShadowFilter::Nearest => (ShadowFilterKind::Nearest, 1),
            ShadowFilter::Hardware => (ShadowFilterKind::Hardware, 1),
            ShadowFilter::Pcf { taps } => (ShadowFilterKind::Pcf, taps),
            // The search and the filter with up to 7x7 taps.
            ShadowFilter::Pcss { .. } => (ShadowFilterKind::Pcss, 7),
            ShadowFilter::Vsm { .. } => (ShadowFilterKind::Vsm, 1),
        }
    }
}

impl ShadowBias {
    /// lucent-light's bias scheme and its amount for the models: the slope
    /// scheme's amount is 0, its offset is in the map.
    pub fn scheme(&self) -> (ShadowBiasKind, f64) {
        match *self {
            ShadowBias::Constant(a) => (ShadowBiasKind::Constant, a),
            ShadowBias::Slope { .. } => (ShadowBiasKind::Slope, 0.0),
            ShadowBias::NormalOffset(a) => (ShadowBiasKind::NormalOffset, a),
            ShadowBias::Adaptive(a) => (ShadowBiasKind::Adaptive, a),
        }
    }
}

impl ShadowLight {
    /// How the models see this light from the eye at `eye`.
    pub fn lookup(&self, eye: &lucent_math::Frame) -> lucent_light::ShadowLookup {
        use lucent_projector::Lens;
        let eye_to_shadow = self.projector.eye_texture_matrix(eye).as_dmat4();
        let size = f64::from(self.size.max(1));
        let lens = match self.projector.lens() {
            Lens::Perspective { fov_y, near, far, .. } => lucent_light::ShadowLens {
                perspective: true,
                near: f64::from(near),
                far: f64::from(far),
                texel: 2.0 * (f64::from(fov_y) * 0.5).tan() / size,
            },
            Lens::Orthographic { bottom, top, near, far, .. } => lucent_light::ShadowLens {
                perspective: false,
                near: f64::from(near),
                far: f64::from(far),
                texel: f64::from(top - bottom) / size,
            },
        };
        let ((filter, kernel), (scheme, bias)) = (self.filter.mode(), self.bias.scheme());
        lucent_light::ShadowLookup {
            eye_to_shadow,
            shadow_to_eye: eye_to_shadow.inverse(),
            lens,
            size: self.size.max(1),
            filter,
            kernel,
            scheme,
            bias,
            light_radius: if let ShadowFilter::Pcss { light_radius } = self.filter { light_radius } else { 0.0 },
            depth_test: self.depth_test,
            bleed_reduction: if let ShadowFilter::Vsm { bleed_reduction, .. } = self.filter {
                bleed_reduction
            } else {
                0.0
            },
        }
    }
}

/// A slide projector in the world: where it throws its image from, and
/// whether points behind it are spared the back-projection.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Slide {
    /// The projector's pose and lens.
    pub projector: lucent_projector::Projector,
    /// Points behind the projector (w <= 0) get no slide.
    pub reject_behind: bool,
}

impl Scene {
    /// An empty scene seen by `camera`.
    pub fn new(camera: Camera) -> Self {
        Self {
            id: NEXT_SCENE.fetch_add(1, std::sync::atomic::Ordering::Relaxed),
            meshes: Vec::new(),
            objects: Vec::new(),
            lights: Vec::new(),
            ambient: Vec3::ZERO,
            camera,
            environment_proxy: None,
            slide: None,
            shadow: None,
        }
    }

    /// Stores a mesh and returns its handle.
    pub fn add_mesh(&mut self, mesh: Mesh) -> MeshId {
        self.meshes.push(mesh);
        MeshId { scene: self.id, index: self.meshes.len() - 1 }
    }

    /// The mesh `id` names: an error if the handle is another scene's, or
    /// if [`Scene::meshes`] no longer holds its index.
    pub fn mesh(&self, id: MeshId) -> Result<&Mesh, crate::SceneError> {
        if id.scene != self.id {
            return Err(crate::SceneError::ForeignMesh { index: id.index });
        }
        self.meshes.get(id.index).ok_or(crate::SceneError::MissingMesh { index: id.index, meshes: self.meshes.len() })
    }

    /// `object` of `other` as an object of this scene: its mesh handle
    /// turned into this scene's handle at the same index, which must hold an
    /// equal mesh (else [`SceneError::ForeignMesh`](crate::SceneError::ForeignMesh)).
    /// What a scene rebuilt from new settings uses to keep the meshes, and
    /// their uploads, that this one already has.
    pub fn adopt(&self, other: &Scene, object: Object) -> Result<Object, crate::SceneError> {
        let theirs = other.mesh(object.mesh)?;
        let mine = MeshId { scene: self.id, index: object.mesh.index };
        match self.mesh(mine) {
            Ok(m) if m == theirs => Ok(Object { mesh: mine, ..object }),
            _ => Err(crate::SceneError::ForeignMesh { index: object.mesh.index }),
        }
    }

    /// Checks that every object's mesh is one of this scene's.
    pub fn check_meshes(&self) -> Result<(), crate::SceneError> {
        for (object, o) in self.objects.iter().enumerate() {
            self.mesh(o.mesh).map_err(|source| crate::SceneError::Object { object, source: Box::new(source) })?;
        }
        Ok(())
    }

    /// The first mesh named `name`, if the scene holds one: what a scene
    /// that makes meshes on demand looks up before making one again.
    pub fn find_mesh(&self, name: &str) -> Option<MeshId> {
        self.meshes.iter().position(|m| m.name == name).map(|index| MeshId { scene: self.id, index })
    }

    /// Every vertex of every object in world space: what a light's
    /// frustum fitted to the scene must hold
    /// (`lucent_projector::Projector::with_fitted_depth`).
    pub fn world_vertices(&self) -> Vec<Vec3> {
        self.objects
            .iter()
            .filter_map(|o| Some((o, self.mesh(o.mesh).ok()?)))
            .flat_map(|(o, mesh)| mesh.vertices.iter().map(move |v| o.transform.transform_point3(v.position.into())))
            .collect()
    }

    /// Whether anything in the scene can cast a shadow on anything: false
    /// when it holds at most one object and that one is flat (a floor on
    /// its own), so a renderer can leave the shadow pass out. Conservative:
    /// a lone convex object casts none either but counts as a caster.
    pub fn may_cast_shadows(&self) -> bool {
        match self.objects.as_slice() {
            [] => false,
            [only] => self.mesh(only.mesh).is_ok_and(|m| !m.is_flat()),
            _ => true,
        }
    }

    /// The lights in eye space, ready for the models, with the camera's eye
    /// -> world rotation in [`Lights::environment`] (for the models that
    /// look up a cube map stored by world direction).
    pub fn eye_lights(&self) -> Result<Lights, LightError> {
        let view = self.camera.view();
        let mut lights = Lights::new(self.ambient.as_dvec3(), self.lights.iter().map(|l| l.to_eye(&view)).collect())?;
        lights.environment = glam::DMat3::from_quat(self.camera.frame.rotation.as_dquat());
        lights.eye_world = self.camera.frame.origin.as_dvec3();
        lights.proxy = self.environment_proxy;
        // The eye-linear texture matrix: the models have eye-space positions.
        lights.projector = self.slide.map(|s| lucent_light::SlideProjector {
            eye_to_texture: s.projector.eye_texture_matrix(&self.camera.frame).as_dmat4(),
            reject_behind: s.reject_behind,
        });
        lights.shadow = self.shadow.map(|s| s.lookup(&self.camera.frame));
        Ok(lights)
    }
}
