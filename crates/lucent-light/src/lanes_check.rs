//! [`Model::shade_lanes`] against [`Model::shade`], bit for bit, for any
//! [`Lanes`]: what lucent-light's own tests run on its arrays and a crate
//! with its own lanes (lucent-reference's AVX2) runs on those.
//! Scaffolding, not API: behind the `test-util` feature.

use crate::{
    Light, Lights, Material, Model, ModelDef, ModelInput, ModelTextures, Slots, SplitMix64, SurfacePoint,
    lanes::{LANES, Lanes, PointColumns},
    random_inputs,
};
use glam::{DVec3, DVec4};

/// A model of another crate: shaded a point at a time inside a batch.
static FLAT: ModelDef = ModelDef::new("flat", "flat(m)", &[crate::wgsl::Part::Common], |s, m, _, _| m.color * s.normal)
    .with_wgsl("fn flat(m: Material) -> vec3<f32> { return m.color; }");

/// The first lane where `L`'s batch and the scalar model differ in any
/// bit, described; else how many lanes were compared. Run on every model
/// (and a custom one) at:
/// - random points whose four lights sit in the same places, each lane
///   with its own ambient and colours and some lights dark, as the
///   reference tracer's shadow rays leave them (the path in lanes);
/// - random unrelated points (a point at a time);
/// - degenerate points: zero normals, a point on a point light, the eye
///   on the point (a zero view vector), a directional light with a zero
///   component (no fixed direction), exponent 0 (`0^0`), and points at
///   infinity on one axis, which turn the fixed directions off for their lanes alone.
///
/// Each batch is shaded from rows ([`Model::shade_lanes`]) and, where the
/// model runs in lanes, from columns ([`Model::shade_columns`]).
pub fn lanes_against_scalar<L: Lanes>(token: L::Token, seed: u64) -> Result<Compared, String> {
    let mut compared = Compared::default();
    let mut rng = SplitMix64(seed);
    let models = || Model::ALL.into_iter().chain([Model::new(&FLAT)]);
    let inputs = random_inputs(800, seed, (0.0, 200.0));
    for (b, four) in inputs.chunks_exact(LANES).enumerate() {
        let lights = same_places(&four[0].lights, &mut rng);
        let points = std::array::from_fn(|k| four[k].surface);
        for model in models() {
            compared.add(compare::<L>(token, model, &points, &four[b % LANES].material, lights.each_ref())?);
        }
    }
    let unrelated = random_inputs(400, seed ^ 1, (0.0, 200.0));
    for four in unrelated.chunks_exact(LANES) {
        let four: &[ModelInput; LANES] = four.try_into().expect("chunks of LANES");
        let points = four.each_ref().map(|i| i.surface);
        for model in models() {
            compared.add(compare::<L>(token, model, &points, &four[0].material, four.each_ref().map(|i| &i.lights))?);
        }
    }
    let (lights, cases) = degenerate();
    let mut m = Material::lecture_plastic(DVec3::new(0.8, 0.4, 0.2))
        .with(Slots { reals: DVec4::new(0.2, 0.3, 0.4, 0.5), codes: [0; 4] })
        .expect("finite params");
    for exponent in [0.0, 1.0, 64.0] {
        m.exponent = exponent;
        for points in &cases {
            for model in models() {
                compared.add(compare::<L>(token, model, points, &m, [&lights; LANES])?);
            }
        }
    }
    Ok(compared)
}

/// How many lanes [`lanes_against_scalar`] compared with the scalar model.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Compared {
    /// Shaded from rows ([`Model::shade_lanes`]).
    pub rows: usize,
    /// Shaded from columns ([`Model::shade_columns`], where it gave a result).
    pub columns: usize,
}

impl Compared {
    fn add(&mut self, o: Compared) {
        (self.rows, self.columns) = (self.rows + o.rows, self.columns + o.columns);
    }
}

fn compare<L: Lanes>(
    token: L::Token,
    model: Model,
    points: &[SurfacePoint; LANES],
    m: &Material,
    lights: [&Lights; LANES],
) -> Result<Compared, String> {
    let textures = ModelTextures::default();
    let batch = model.shade_lanes::<L>(token, points, m, lights, &textures);
    let columns = model.shade_columns::<L>(token, &PointColumns::of(points), m, lights);
    let bits = |v: DVec3| v.to_array().map(f64::to_bits);
    for k in 0..LANES {
        let scalar = model.shade(&points[k], m, lights[k], &textures);
        for (how, got) in [("batch", Some(batch[k])), ("columns", columns.map(|c| c[k]))] {
            if let Some(got) = got
                && bits(got) != bits(scalar)
            {
                return Err(format!(
                    "{model:?} lane {k}: {how} {got:?}, scalar {scalar:?}\npoint {:?}\nlights {:?}",
                    points[k], lights[k]
                ));
            }
        }
    }
    Ok(Compared { rows: LANES, columns: if columns.is_some() { LANES } else { 0 } })
}

/// Four sets of the lights of `base` in their places, each with its own
/// ambient and colours and some lights dark (colour zero).
fn same_places(base: &Lights, rng: &mut SplitMix64) -> [Lights; LANES] {
    std::array::from_fn(|_| {
        let items = base
            .items()
            .iter()
            .map(|l| {
                let color = if rng.next_f64() < 0.3 { DVec3::ZERO } else { rng.color() };
                Light { color, ..*l }
            })
            .collect();
        Lights::new(rng.color() * 0.3, items).expect("as many finite lights as before")
    })
}

fn degenerate() -> (Lights, [[SurfacePoint; LANES]; 4]) {
    let at = DVec3::new(0.5, -0.25, -3.0);
    let lights = Lights::new(
        DVec3::splat(0.1),
        vec![
            Light::point(at, DVec3::ONE),
            Light::directional(DVec3::new(1.0, 2.0, 3.0), DVec3::splat(0.5)),
            Light::directional(DVec3::new(0.0, 1.0, 1.0), DVec3::splat(0.25)),
        ],
    )
    .expect("three finite lights");
    let cases = [
        [
            SurfacePoint::new(DVec3::new(0.0, 0.0, -2.0), DVec3::ZERO),
            SurfacePoint::new(at, DVec3::Y),
            SurfacePoint::new(DVec3::ZERO, DVec3::new(0.0, 0.3, 0.4)),
            SurfacePoint::new(DVec3::new(1.0, 1.0, -5.0), DVec3::new(-0.0, 0.0, -0.0)),
        ],
        [
            SurfacePoint::new(DVec3::new(f64::INFINITY, 0.0, -1.0), DVec3::Y),
            SurfacePoint::new(DVec3::new(0.2, 0.1, -1.0), DVec3::new(1e-20, 0.0, 0.0)),
            SurfacePoint::new(DVec3::new(0.2, 0.1, -1.0), DVec3::new(0.0, 0.0, 1.0)),
            SurfacePoint::new(DVec3::new(-0.2, 0.3, -2.0), DVec3::new(0.0, -1.0, 0.0)),
        ],
        [SurfacePoint::new(DVec3::new(0.0, 0.5, -2.0), DVec3::new(0.3, 1.0, 0.2)); LANES],
        // Infinite in y or z alone: a lane's finiteness takes every component.
        [
            SurfacePoint::new(DVec3::new(0.3, 0.2, f64::NEG_INFINITY), DVec3::Y),
            SurfacePoint::new(DVec3::new(0.0, f64::INFINITY, -2.0), DVec3::Z),
            SurfacePoint::new(DVec3::new(0.1, 0.2, -1.0), DVec3::new(0.0, 1.0, 1.0)),
            SurfacePoint::new(DVec3::new(-0.4, 0.1, -3.0), DVec3::X),
        ],
    ];
    (lights, cases)
}
