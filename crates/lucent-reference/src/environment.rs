//! What a ray sees when it leaves the scene.

use glam::DVec3;

/// Radiance arriving from infinitely far away along a world-space direction.
///
/// Mirror and glass rays that escape end here, and so do primary rays when
/// [`crate::Background::Environment`] asks for it. `Sync` because every
/// render thread looks it up.
pub trait Environment: Sync {
    /// Linear RGB radiance arriving from the unit world-space direction `dir_world`
    /// (pointing away from the scene, towards the environment).
    fn radiance(&self, dir_world: DVec3) -> DVec3;
}

/// The same radiance from every direction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Uniform(pub DVec3);

impl Environment for Uniform {
    fn radiance(&self, _dir_world: DVec3) -> DVec3 {
        self.0
    }
}

/// Surroundings read from a cube map that lighting models also read (any
/// `lucent_light::CubeSampler`, such as lucent-texture's `CubeMap`): the
/// reverse of [`EnvironmentCube`]. Escaping rays see the map's colour along
/// their direction, so a reference render of an environment-mapped scene
/// and the GPU's image share the surroundings exactly.
#[derive(Clone, Copy)]
pub struct CubeEnvironment<'a>(pub &'a (dyn lucent_light::CubeSampler + Sync));

impl Environment for CubeEnvironment<'_> {
    fn radiance(&self, dir_world: DVec3) -> DVec3 {
        self.0.sample_dir(dir_world).truncate()
    }
}

/// A procedural cube map: one colour per face of the direction cube, with
/// a gradient across each face.
///
/// The face is picked by the dominant axis of the direction, exactly as a
/// cube-map lookup does, which makes it a closed-form stand-in for a
/// texture-backed cube map in tests. The gradient makes directions within a
/// face distinguishable, so a reflection that points the wrong way within a
/// face is seen, not only one that lands on the wrong face.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FaceColors {
    /// Colours of the +x, -x, +y, -y, +z and -z faces.
    pub faces: [DVec3; 6],
    /// Relative brightness change across a face, in [0, 1): a face's colour
    /// is scaled by `1 + gradient * (2 s + t) / 3`, where `s, t` in [-1, 1]
    /// are the face coordinates (the other two components divided by the
    /// dominant one's magnitude, in x, y, z order).
    pub gradient: f64,
}

impl Default for FaceColors {
    fn default() -> Self {
        Self {
            faces: [
                DVec3::new(0.9, 0.2, 0.2),
                DVec3::new(0.2, 0.9, 0.9),
                DVec3::new(0.2, 0.9, 0.2),
                DVec3::new(0.9, 0.2, 0.9),
                DVec3::new(0.2, 0.3, 0.9),
                DVec3::new(0.9, 0.8, 0.2),
            ],
            gradient: 0.4,
        }
    }
}

impl FaceColors {
    /// The face (index into [`Self::faces`]) and face coordinates of `dir`.
    ///
    /// Ties between axes go to the lower axis (x before y before z), and the
    /// zero vector maps to the centre of the +x face, so every input has an
    /// answer.
    pub fn face(dir: DVec3) -> (usize, f64, f64) {
        let a = dir.abs();
        let (axis, major) = if a.x >= a.y && a.x >= a.z {
            (0, dir.x)
        } else if a.y >= a.z {
            (1, dir.y)
        } else {
            (2, dir.z)
        };
        let m = major.abs();
        if m.is_nan() || m <= 0.0 {
            return (0, 0.0, 0.0);
        }
        let others = match axis {
            0 => (dir.y, dir.z),
            1 => (dir.x, dir.z),
            _ => (dir.x, dir.y),
        };
        let face = 2 * axis + usize::from(major < 0.0);
        (face, others.0 / m, others.1 / m)
    }
}

impl Environment for FaceColors {
    fn radiance(&self, dir_world: DVec3) -> DVec3 {
        let (face, s, t) = Self::face(dir_world);
        self.faces[face] * (1.0 + self.gradient * (2.0 * s + t) / 3.0)
    }
}

/// An [`Environment`] seen as a cube map, for the environment-mapped
/// lighting models (`lucent_light::Model::MIRROR`, `Glass`, ...), which look
/// their surroundings up through `lucent_light::CubeSampler`: the radiance
/// along the normalised direction, alpha 1. A zero direction reads the
/// radiance along +z. Lit surfaces shaded by such a model in a reference
/// render see exactly the environment that escaping rays see.
#[derive(Clone, Copy)]
pub struct EnvironmentCube<'a>(pub &'a dyn Environment);

impl lucent_light::CubeSampler for EnvironmentCube<'_> {
    fn sample_dir(&self, dir: DVec3) -> glam::DVec4 {
        let d = lucent_light::safe_normalize(dir);
        let l = self.0.radiance(if d == DVec3::ZERO { DVec3::Z } else { d });
        if l.is_finite() { l.extend(1.0) } else { glam::DVec4::new(0.0, 0.0, 0.0, 1.0) }
    }
}
