//! Four surface points shaded at once: [`Model::shade4`], the batch entry
//! the reference tracer shades through.
//!
//! The scalar models stay the definition. A batch is the same IEEE
//! operations on each point, in the same order, laid out as structures of
//! arrays (`[f64; 4]` a component) so that the compiler can run the four
//! points' additions, multiplications, divisions and square roots as
//! vector instructions. Each lane's result is then the scalar model's,
//! bit for bit: Rust never contracts `a * b + c` into a fused
//! multiply-add, lane-wise division and square root round as the scalar
//! ones do, and `powf` is called once a lane. What differs is only which
//! work is done for lanes whose result is then thrown away (both sides of
//! a branch are computed, and one is selected), which cannot change the
//! lane that is kept.
//!
//! Diffuse, shiny and classic are batched: they are what the tracer's
//! lit surfaces spend their shading time in (two lights: a normalisation
//! of the normal and of each point light's direction, a dot product and a
//! multiply-add a light, all dependent divisions and square roots in the
//! scalar code). Every other model is shaded one point at a time inside
//! the batch: each samples a texture or the environment through a trait
//! object per point ([`ModelTextures`]), where four lanes would only
//! gather and scatter around four scalar calls; their batch is that.

use crate::common::NORMALIZE_EPSILON;
use crate::{Lights, Material, Model, ModelTextures, SurfacePoint, safe_pow};
use glam::DVec3;
use std::ops::{Add, Div, Mul, Sub};

/// How many points a batch shades.
pub const LANES: usize = 4;

/// What the batch models compute with: one `f64` a lane and lane masks,
/// each operation the scalar one in every lane (IEEE addition,
/// subtraction, multiplication, division and square root, rounded as
/// the scalar ones; no fused multiply-add). [`Model::shade4`] uses plain
/// arrays, which the compiler vectorises as far as the CPU features it
/// compiles for allow; a caller that runs with wider registers enabled
/// (lucent-reference under its AVX2 token) brings its own type through
/// [`Model::shade_lanes`], and `tests/lanes.rs`-style checks against the
/// scalar models are what show it computes the same.
pub trait Lanes: Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self> {
    /// What making a value needs (a CPU-feature token, or nothing).
    type Token: Copy;
    /// A mask of lanes.
    type Mask: Copy;
    /// `v` in every lane.
    fn splat(token: Self::Token, v: f64) -> Self;
    /// Lane `k` is `v[k]`.
    fn from_array(token: Self::Token, v: [f64; LANES]) -> Self;
    /// Each lane's value.
    fn to_array(self) -> [f64; LANES];
    /// `f64::sqrt` a lane.
    fn sqrt(self) -> Self;
    /// `f64::max(x, 0.0)` a lane, as [`crate::lambert`] and [`crate::phong`] clamp.
    fn max0(self) -> Self;
    /// `-x` a lane.
    fn neg(self) -> Self;
    /// `self > o` a lane.
    fn gt(self, o: Self) -> Self::Mask;
    /// `self == o` a lane.
    fn eq(self, o: Self) -> Self::Mask;
    /// Both masks.
    fn and(a: Self::Mask, b: Self::Mask) -> Self::Mask;
    /// `a` where `mask`, else `b`: the bits of one or the other.
    fn select(mask: Self::Mask, a: Self, b: Self) -> Self;
    /// The first three columns of four rows (lane `k` of column `c` is
    /// `rows[k][c]`): for a caller that gathers each lane's vector as a
    /// row, where a transpose in registers costs less than a column
    /// gathered a lane at a time.
    #[inline(always)]
    fn columns(token: Self::Token, rows: &[[f64; LANES]; LANES]) -> [Self; 3] {
        let column = |c: usize| Self::from_array(token, [rows[0][c], rows[1][c], rows[2][c], rows[3][c]]);
        [column(0), column(1), column(2)]
    }
}

/// One `f64` a lane, as arrays: the [`Lanes`] every CPU has.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct F64x4(pub [f64; LANES]);

impl F64x4 {
    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> Self {
        let a = self.0;
        Self([f(a[0]), f(a[1]), f(a[2]), f(a[3])])
    }

    #[inline(always)]
    fn zip(self, o: Self, f: impl Fn(f64, f64) -> f64) -> Self {
        let (a, b) = (self.0, o.0);
        Self([f(a[0], b[0]), f(a[1], b[1]), f(a[2], b[2]), f(a[3], b[3])])
    }
}

/// All ones where a lane is true: a select is then bit operations the
/// compiler keeps in vector registers (a `bool` a lane becomes a branch).
#[inline(always)]
fn bits(b: [bool; LANES]) -> [u64; LANES] {
    b.map(|b| if b { u64::MAX } else { 0 })
}

impl Lanes for F64x4 {
    type Token = ();
    type Mask = [u64; LANES];

    #[inline(always)]
    fn splat((): (), v: f64) -> Self {
        Self([v; LANES])
    }

    #[inline(always)]
    fn from_array((): (), v: [f64; LANES]) -> Self {
        Self(v)
    }

    #[inline(always)]
    fn to_array(self) -> [f64; LANES] {
        self.0
    }

    #[inline(always)]
    fn sqrt(self) -> Self {
        self.map(f64::sqrt)
    }

    #[inline(always)]
    fn max0(self) -> Self {
        self.map(|x| x.max(0.0))
    }

    #[inline(always)]
    fn neg(self) -> Self {
        self.map(|x| -x)
    }

    #[inline(always)]
    fn gt(self, o: Self) -> Self::Mask {
        let (a, b) = (self.0, o.0);
        bits([a[0] > b[0], a[1] > b[1], a[2] > b[2], a[3] > b[3]])
    }

    #[inline(always)]
    fn eq(self, o: Self) -> Self::Mask {
        let (a, b) = (self.0, o.0);
        bits([a[0] == b[0], a[1] == b[1], a[2] == b[2], a[3] == b[3]])
    }

    #[inline(always)]
    fn and(a: Self::Mask, b: Self::Mask) -> Self::Mask {
        [a[0] & b[0], a[1] & b[1], a[2] & b[2], a[3] & b[3]]
    }

    #[inline(always)]
    fn select(m: Self::Mask, a: Self, b: Self) -> Self {
        let (x, y) = (a.0.map(f64::to_bits), b.0.map(f64::to_bits));
        Self([0, 1, 2, 3].map(|k| f64::from_bits((x[k] & m[k]) | (y[k] & !m[k]))))
    }
}

macro_rules! lane_op {
    ($trait:ident, $f:ident, $op:tt) => {
        impl $trait for F64x4 {
            type Output = F64x4;
            #[inline(always)]
            fn $f(self, o: F64x4) -> F64x4 {
                self.zip(o, |a, b| a $op b)
            }
        }
    };
}
lane_op!(Add, add, +);
lane_op!(Sub, sub, -);
lane_op!(Mul, mul, *);
lane_op!(Div, div, /);

/// One [`DVec3`] a lane, a component at a time.
#[derive(Clone, Copy, Debug)]
pub(crate) struct DVec3x4<L> {
    pub(crate) x: L,
    pub(crate) y: L,
    pub(crate) z: L,
}

impl<L: Lanes> DVec3x4<L> {
    #[inline(always)]
    pub(crate) fn splat(t: L::Token, v: DVec3) -> Self {
        Self { x: L::splat(t, v.x), y: L::splat(t, v.y), z: L::splat(t, v.z) }
    }

    #[inline(always)]
    pub(crate) fn zero(t: L::Token) -> Self {
        Self::splat(t, DVec3::ZERO)
    }

    #[inline(always)]
    pub(crate) fn from_lanes(t: L::Token, v: [DVec3; LANES]) -> Self {
        Self {
            x: L::from_array(t, [v[0].x, v[1].x, v[2].x, v[3].x]),
            y: L::from_array(t, [v[0].y, v[1].y, v[2].y, v[3].y]),
            z: L::from_array(t, [v[0].z, v[1].z, v[2].z, v[3].z]),
        }
    }

    #[inline(always)]
    pub(crate) fn from_columns(t: L::Token, c: &[[f64; LANES]; 3]) -> Self {
        Self { x: L::from_array(t, c[0]), y: L::from_array(t, c[1]), z: L::from_array(t, c[2]) }
    }

    #[inline(always)]
    pub(crate) fn lanes(self) -> [DVec3; LANES] {
        let (x, y, z) = (self.x.to_array(), self.y.to_array(), self.z.to_array());
        [0, 1, 2, 3].map(|k| DVec3::new(x[k], y[k], z[k]))
    }

    /// `DVec3::dot`: `(x * x' + y * y') + z * z'`.
    #[inline(always)]
    pub(crate) fn dot(self, o: Self) -> L {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// Each component times the lane's `s`, as `DVec3 * f64`.
    #[inline(always)]
    pub(crate) fn scale(self, s: L) -> Self {
        Self { x: self.x * s, y: self.y * s, z: self.z * s }
    }

    /// `s * v` (`f64 * DVec3`): the scalar on the left.
    #[inline(always)]
    fn scaled_by(s: L, v: Self) -> Self {
        Self { x: s * v.x, y: s * v.y, z: s * v.z }
    }

    /// Lane-wise `a` where `mask`, else `b`.
    #[inline(always)]
    fn select(mask: L::Mask, a: Self, b: Self) -> Self {
        Self { x: L::select(mask, a.x, b.x), y: L::select(mask, a.y, b.y), z: L::select(mask, a.z, b.z) }
    }

    /// `v == DVec3::ZERO` a lane (`-0.0` counts as zero, as there).
    #[inline(always)]
    fn is_zero(self, zero: L) -> L::Mask {
        L::and(L::and(self.x.eq(zero), self.y.eq(zero)), self.z.eq(zero))
    }

    #[inline(always)]
    pub(crate) fn neg(self) -> Self {
        Self { x: self.x.neg(), y: self.y.neg(), z: self.z.neg() }
    }

    /// [`crate::safe_normalize`] a lane.
    #[inline(always)]
    pub(crate) fn safe_normalize(self, t: L::Token) -> Self {
        let len2 = self.dot(self);
        let len = len2.sqrt();
        let unit = Self { x: self.x / len, y: self.y / len, z: self.z / len };
        Self::select(len2.gt(L::splat(t, NORMALIZE_EPSILON)), unit, Self::zero(t))
    }

    /// [`crate::bounce`] a lane: `2 (w . n) n - w`.
    #[inline(always)]
    fn bounce(t: L::Token, w: Self, n: Self) -> Self {
        Self::scaled_by(L::splat(t, 2.0) * w.dot(n), n) - w
    }
}

impl<L: Lanes> Add for DVec3x4<L> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Self { x: self.x + o.x, y: self.y + o.y, z: self.z + o.z }
    }
}

impl<L: Lanes> Sub for DVec3x4<L> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Self { x: self.x - o.x, y: self.y - o.y, z: self.z - o.z }
    }
}

/// Component by component, as `DVec3 * DVec3`.
impl<L: Lanes> Mul for DVec3x4<L> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        Self { x: self.x * o.x, y: self.y * o.y, z: self.z * o.z }
    }
}

/// Four points' lights whose lights sit in the same places (the reference
/// tracer's: one scene's lights, those a point's shadow rays did not
/// reach with no colour): the directions are the same formulas on the
/// same positions, so they are worked out in lanes, with each lane's own
/// colours and ambient.
#[derive(Clone, Copy)]
pub(crate) struct LightLanes<'a> {
    lights: [&'a Lights; LANES],
    /// Whether the four are one set (the tracer's points that reach the
    /// same lights share one): then a colour is one value for every lane.
    one: bool,
}

impl<'a> LightLanes<'a> {
    /// `None` unless the four have the same number of lights with the same
    /// position bits (then [`Lights::towards`] takes the same branch and
    /// the same operands for every lane).
    #[inline(always)]
    pub(crate) fn new(lights: [&'a Lights; LANES]) -> Option<Self> {
        let one = lights[1..].iter().all(|l| std::ptr::eq(*l, lights[0]));
        if one {
            return Some(Self { lights, one });
        }
        let first = lights[0].items();
        let same = lights[1..].iter().all(|l| {
            // The same lights (the tracer's points that reach the same
            // lights share one set): nothing to compare.
            if std::ptr::eq(*l, lights[0]) {
                return true;
            }
            let items = l.items();
            items.len() == first.len()
                && items
                    .iter()
                    .zip(first)
                    .all(|(a, b)| a.position.to_array().map(f64::to_bits) == b.position.to_array().map(f64::to_bits))
        });
        same.then_some(Self { lights, one })
    }

    /// Each lane's ambient.
    #[inline(always)]
    pub(crate) fn ambient<L: Lanes>(&self, t: L::Token) -> DVec3x4<L> {
        if self.one {
            return DVec3x4::splat(t, self.lights[0].ambient());
        }
        DVec3x4::from_lanes(t, self.lights.map(Lights::ambient))
    }

    /// How many lights.
    #[inline(always)]
    pub(crate) fn len(&self) -> usize {
        self.lights[0].items().len()
    }

    /// Light `i`'s colour in each lane and its unit direction from each
    /// lane's `position` ([`Lights::towards`], the same bits): a
    /// directional light's fixed direction where the lane's position is
    /// finite, else [`crate::Light::to_light`].
    #[inline(always)]
    pub(crate) fn towards<L: Lanes>(&self, t: L::Token, i: usize, at: &Points<L>) -> (DVec3x4<L>, DVec3x4<L>) {
        let color = if self.one {
            DVec3x4::splat(t, self.lights[0].items()[i].color)
        } else {
            DVec3x4::from_lanes(t, self.lights.map(|l| l.items()[i].color))
        };
        let light = &self.lights[0].items()[i];
        let fixed = self.lights[0].direction(i);
        let dir = match fixed {
            Some(d) if at.all_finite => DVec3x4::splat(t, d),
            _ => {
                let p = light.position;
                let to = DVec3x4::splat(t, p.truncate()) - at.position.scale(L::splat(t, p.w));
                let computed = to.safe_normalize(t);
                match fixed {
                    Some(d) => DVec3x4::select(at.finite_mask, DVec3x4::splat(t, d), computed),
                    None => computed,
                }
            }
        };
        (color, dir)
    }
}

/// Four points' positions and normals as columns (lane `k` of
/// `position[c]` is point `k`'s position on axis `c`): what the batch
/// models read of a [`SurfacePoint`], for a caller that keeps its points
/// in columns ([`Model::shade_columns`]) and so need not make rows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointColumns {
    /// Eye-space positions.
    pub position: [[f64; LANES]; 3],
    /// Normals, not necessarily unit (the models normalise them).
    pub normal: [[f64; LANES]; 3],
}

impl PointColumns {
    /// The columns of four rows.
    #[inline(always)]
    pub fn of(points: &[SurfacePoint; LANES]) -> Self {
        let mut out = Self { position: [[0.0; LANES]; 3], normal: [[0.0; LANES]; 3] };
        for (k, p) in points.iter().enumerate() {
            for c in 0..3 {
                (out.position[c][k], out.normal[c][k]) = (p.position[c], p.normal[c]);
            }
        }
        out
    }
}

/// Four points as the isotropic models read them.
pub(crate) struct Points<L: Lanes> {
    pub(crate) normal: DVec3x4<L>,
    pub(crate) position: DVec3x4<L>,
    /// Whether every lane's position is finite, and which are, as
    /// [`Lights::towards`] asks.
    all_finite: bool,
    finite_mask: L::Mask,
}

impl<L: Lanes> Points<L> {
    #[inline(always)]
    fn new(t: L::Token, at: &PointColumns) -> Self {
        let position = DVec3x4::from_columns(t, &at.position);
        // `DVec3::is_finite` a lane: `v - v` is 0 for a finite `v` and NaN
        // for an infinite or NaN one, and so is their sum; over the lanes
        // too.
        let p: DVec3x4<L> = position;
        #[allow(clippy::eq_op)] // `v - v` is the point: NaN where `v` is not finite.
        let spread: L = (p.x - p.x) + (p.y - p.y) + (p.z - p.z);
        let lanes = spread.to_array();
        Self {
            normal: DVec3x4::from_columns(t, &at.normal),
            position,
            all_finite: lanes[0] + lanes[1] + lanes[2] + lanes[3] == 0.0,
            finite_mask: spread.eq(L::splat(t, 0.0)),
        }
    }
}

/// What a model's lane version reads: four points, their material and
/// lights, and the token its lanes are made with.
pub(crate) struct Batch<'a, L: Lanes> {
    pub(crate) t: L::Token,
    at: Points<L>,
    pub(crate) material: &'a Material,
    lights: LightLanes<'a>,
}

impl<L: Lanes> Batch<'_, L> {
    /// The unit normals ([`crate::safe_normalize`] of the points').
    #[inline(always)]
    pub(crate) fn normal(&self) -> DVec3x4<L> {
        self.at.normal.safe_normalize(self.t)
    }

    /// The unit view vectors, `safe_normalize(-position)`.
    #[inline(always)]
    pub(crate) fn view(&self) -> DVec3x4<L> {
        self.at.position.neg().safe_normalize(self.t)
    }

    /// Each lane's ambient.
    #[inline(always)]
    pub(crate) fn ambient(&self) -> DVec3x4<L> {
        self.lights.ambient(self.t)
    }

    /// A material colour in every lane.
    #[inline(always)]
    pub(crate) fn splat(&self, v: DVec3) -> DVec3x4<L> {
        DVec3x4::splat(self.t, v)
    }

    /// Each light's colour in each lane and its unit direction from each
    /// point, in [`Lights::towards`]'s order.
    #[inline(always)]
    pub(crate) fn towards(&self) -> impl Iterator<Item = (DVec3x4<L>, DVec3x4<L>)> + '_ {
        (0..self.lights.len()).map(|i| self.lights.towards(self.t, i, &self.at))
    }
}

/// [`crate::lambert`] a lane.
#[inline(always)]
pub(crate) fn lambert4<L: Lanes>(n: DVec3x4<L>, l: DVec3x4<L>) -> L {
    n.dot(l).max0()
}

/// [`crate::phong`] a lane.
#[inline(always)]
pub(crate) fn phong4<L: Lanes>(t: L::Token, n: DVec3x4<L>, l: DVec3x4<L>, v: DVec3x4<L>, exponent: f64) -> L {
    let r = DVec3x4::bounce(t, l, n).safe_normalize(t);
    let x = r.dot(v).max0().to_array();
    // `powf` a lane: the same library call as the scalar model makes.
    let pow = L::from_array(t, x.map(|x| safe_pow(x, exponent)));
    let zero = L::splat(t, 0.0);
    L::select(n.is_zero(zero), zero, pow)
}

/// A model's version in lanes, for [`crate::ModelDef::lanes`]: only
/// lucent-light's own models have one (their lane functions use the
/// crate's private lane vectors). A custom model says `None` and
/// [`Model::shade4`] shades its points one at a time.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LaneShade(LaneModel);

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum LaneModel {
    Diffuse,
    Shiny,
    Classic,
}

impl LaneShade {
    pub(crate) const DIFFUSE: LaneShade = LaneShade(LaneModel::Diffuse);
    pub(crate) const SHINY: LaneShade = LaneShade(LaneModel::Shiny);
    pub(crate) const CLASSIC: LaneShade = LaneShade(LaneModel::Classic);
}

impl Model {
    /// Whether [`Model::shade4`] runs this model in lanes (where the
    /// points' lights share their places); otherwise it shades the four
    /// points one at a time, and a caller gains nothing by batching them.
    pub fn shades_in_lanes(self) -> bool {
        self.def().lanes.is_some()
    }

    /// [`Model::shade`] of four points, each with its own lights: the
    /// scalar model's result for each, bit for bit.
    ///
    /// Diffuse, shiny and classic run in lanes where the four points'
    /// lights sit in the same places (see the module's doc); every other
    /// model, and lights that differ in place, are shaded a point at a time.
    pub fn shade4(
        self,
        points: &[SurfacePoint; LANES],
        material: &Material,
        lights: [&Lights; LANES],
        textures: &ModelTextures<'_>,
    ) -> [DVec3; LANES] {
        self.shade_lanes::<F64x4>((), points, material, lights, textures)
    }

    /// [`Model::shade4`] computed with the lanes `L`: a caller running
    /// with CPU features of its own enabled brings a type that uses them
    /// (inlined, this compiles under the caller's features).
    #[inline(always)]
    pub fn shade_lanes<L: Lanes>(
        self,
        token: L::Token,
        points: &[SurfacePoint; LANES],
        material: &Material,
        lights: [&Lights; LANES],
        textures: &ModelTextures<'_>,
    ) -> [DVec3; LANES] {
        if self.def().lanes.is_some()
            && let Some(out) = self.shade_columns::<L>(token, &PointColumns::of(points), material, lights)
        {
            return out;
        }
        [0, 1, 2, 3].map(|k| self.shade(&points[k], material, lights[k], textures))
    }

    /// [`Model::shade_lanes`] of four points given as columns, where it
    /// runs in lanes: for a model that [shades in
    /// lanes](Model::shades_in_lanes), with lights that sit in the same
    /// places. `None` otherwise, and the caller shades its points one at a
    /// time (those models read more of a point than its position and normal).
    #[inline(always)]
    pub fn shade_columns<L: Lanes>(
        self,
        token: L::Token,
        at: &PointColumns,
        material: &Material,
        lights: [&Lights; LANES],
    ) -> Option<[DVec3; LANES]> {
        let LaneShade(kind) = self.def().lanes?;
        let lanes = LightLanes::new(lights)?;
        let batch = Batch { t: token, at: Points::<L>::new(token, at), material, lights: lanes };
        let out = match kind {
            LaneModel::Diffuse => crate::diffuse::diffuse4(&batch),
            LaneModel::Shiny => crate::shiny::shiny4(&batch),
            LaneModel::Classic => crate::classic::classic4(&batch),
        };
        Some(out.lanes())
    }
}
