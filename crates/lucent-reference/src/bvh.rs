//! A bounding volume hierarchy over triangles.
//!
//! Built top-down with the surface area heuristic over 16 centroid bins per
//! axis, flattened depth-first (the left child follows its parent, the
//! parent stores the right child's index), collapsed four-wide, and
//! traversed near child first for closest hits and in any order for shadow
//! rays, which stop at the first hit; one ray at a time, four together
//! (`intersect4`, `occluded4`), or up to 32 coherent rays as a beam that
//! tests each node once for all of them (`intersect_coherent`,
//! `occluded_coherent`, or `intersect_fours` and `occluded_fours` for rays
//! made four at a time, `Rays4`): the same answers, for coherent rays faster.
//!
//! Robustness is what a ground truth needs most, so both tests are
//! conservative: triangles use the watertight test of Woop, Benthin and Wald
//! (JCGT 2013), which never lets a ray slip between two triangles that share
//! an edge, and boxes widen the far distance by `1 + 2 gamma(3)` (Ize 2013),
//! which keeps rounding from culling a box that the ray touches. Together
//! they make a closed mesh closed: no ray from inside escapes.

use crate::Ray;
use crate::ray::{Probe, Rays4};
use glam::Vec3;

pub(crate) mod beam;
mod lanes;
mod packet;
mod wide;

#[cfg(target_arch = "x86_64")]
pub(crate) use lanes::Eight;
pub use lanes::LaneWidth;
pub(crate) use lanes::{Lanes, Mask, Simd};

/// A triangle as its three vertices.
pub type Triangle = [Vec3; 3];

/// A coordinate axis, as the triangle test's permutation names them: below
/// 3 by its type, so that an array of three read at one needs no bounds
/// check (the packets' edge functions read nine a triangle).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
enum Axis {
    X = 0,
    Y = 1,
    Z = 2,
}

impl Axis {
    /// The axis of index `k` (0, 1 or 2; anything else is z).
    const fn of(k: u8) -> Axis {
        match k {
            0 => Axis::X,
            1 => Axis::Y,
            _ => Axis::Z,
        }
    }

    /// [`crate::ray::axes_of`] as axes, by table (a packet's shared
    /// permutation is made every walk, and three [`Axis::of`] cost more
    /// than the lookup).
    #[inline(always)]
    fn permutation(on_x: bool, on_y: bool, swap: bool) -> [Axis; 3] {
        const TABLE: [[Axis; 3]; 6] = {
            let mut table = [[Axis::X; 3]; 6];
            let mut i = 0;
            while i < 6 {
                let k = crate::ray::AXES[i];
                table[i] = [Axis::of(k[0]), Axis::of(k[1]), Axis::of(k[2])];
                i += 1;
            }
            table
        };
        TABLE[crate::ray::axes_index(on_x, on_y, swap)]
    }
}

/// Centroid bins per axis; more bins find slightly better splits for
/// slightly longer builds, and 16 is past the point of diminishing returns.
const BINS: usize = 16;
/// Leaves larger than this are always split.
const MAX_LEAF: usize = 8;
/// Cost of visiting a node, in units of one triangle test.
const TRAVERSAL_COST: f32 = 1.0;
/// Below this depth splits are SAH; deeper ones take the object median,
/// which bounds the depth (and so the traversal stack) by 64 + 32.
const SAH_DEPTH: usize = 64;
/// `1 + 2 gamma(3)` for f32: widening a slab test's far distance by this
/// covers the rounding of its subtractions and multiplications.
const ROBUST: f32 = 1.0 + 2.0 * (3.0 * (f32::EPSILON * 0.5)) / (1.0 - 3.0 * (f32::EPSILON * 0.5));

#[derive(Clone, Copy, Debug, PartialEq)]
struct Bounds {
    min: Vec3,
    max: Vec3,
}

impl Bounds {
    const EMPTY: Bounds = Bounds { min: Vec3::splat(f32::INFINITY), max: Vec3::splat(f32::NEG_INFINITY) };

    fn of(t: &Triangle) -> Self {
        Bounds { min: t[0].min(t[1]).min(t[2]), max: t[0].max(t[1]).max(t[2]) }
    }

    fn union(self, o: Bounds) -> Bounds {
        Bounds { min: self.min.min(o.min), max: self.max.max(o.max) }
    }

    fn grow(self, p: Vec3) -> Bounds {
        Bounds { min: self.min.min(p), max: self.max.max(p) }
    }

    /// Half the surface area; 0 for an empty box.
    fn half_area(&self) -> f32 {
        let d = (self.max - self.min).max(Vec3::ZERO);
        d.x * d.y + d.y * d.z + d.z * d.x
    }
}

/// One node of the binary tree as built; the traversals walk its
/// four-wide collapse (`wide.rs`).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Node {
    min: Vec3,
    /// Interior: index of the right child (the left one is the next node).
    /// Leaf: index of the first triangle.
    offset: u32,
    max: Vec3,
    /// Number of triangles; 0 marks an interior node.
    count: u32,
}

#[derive(Clone, Copy)]
struct Prim {
    bounds: Bounds,
    centroid: Vec3,
    id: u32,
}

/// The closest intersection found along a ray.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// Distance along the ray, in units of its direction.
    pub t: f64,
    /// The triangle, as an index into [`Bvh::triangles`] (BVH order; see [`Bvh::original_index`]).
    pub prim: u32,
    /// Barycentric weights of the triangle's three vertices, summing to 1.
    pub bary: [f64; 3],
}

/// Shape statistics of a built hierarchy, for tests and tuning.
#[derive(Clone, Debug, PartialEq)]
pub struct BvhStats {
    /// Triangles stored.
    pub triangles: usize,
    /// Nodes, interior and leaf.
    pub nodes: usize,
    /// Leaf nodes.
    pub leaves: usize,
    /// Length of the longest root-to-leaf path (the root alone has depth 1).
    pub depth: usize,
    /// `leaf_sizes[k]` leaves hold `k` triangles.
    pub leaf_sizes: Vec<usize>,
    /// Expected cost of a random ray under the SAH, in triangle tests:
    /// `sum over nodes of area / root area * (traversal cost or triangle count)`.
    pub sah_cost: f64,
}

/// A bounding volume hierarchy over a triangle soup.
#[derive(Clone, Debug)]
pub struct Bvh {
    /// The binary tree as built (kept for [`Bvh::stats`]).
    nodes: Vec<Node>,
    /// The same tree collapsed four-wide, which the traversals walk.
    wide: Vec<wide::Node4>,
    triangles: Vec<Triangle>,
    ids: Vec<u32>,
    /// The lane width of the coherent walks' leaf tests.
    simd: Simd,
}

impl Bvh {
    /// Builds the hierarchy. Deterministic: the same triangles give the
    /// same tree. Degenerate (zero-area) triangles are kept and never hit.
    ///
    /// Panics if there are more than `u32::MAX` triangles.
    pub fn build(triangles: &[Triangle]) -> Bvh {
        let count = u32::try_from(triangles.len()).expect("at most u32::MAX triangles");
        let mut prims: Vec<Prim> = triangles
            .iter()
            .zip(0..count)
            .map(|(t, id)| {
                let bounds = Bounds::of(t);
                Prim { bounds, centroid: 0.5 * (bounds.min + bounds.max), id }
            })
            .collect();
        let mut nodes = Vec::with_capacity(2 * triangles.len().max(1));
        if prims.is_empty() {
            nodes.push(Node { min: Bounds::EMPTY.min, offset: 0, max: Bounds::EMPTY.max, count: 0 });
        } else {
            build(&mut nodes, &mut prims, 0, 0);
        }
        let ids: Vec<u32> = prims.iter().map(|p| p.id).collect();
        let triangles = ids.iter().map(|&i| triangles[i as usize]).collect();
        let wide = wide::collapse(&nodes);
        Bvh { nodes, wide, triangles, ids, simd: Simd::of(LaneWidth::detect()) }
    }

    /// This hierarchy walking its coherent rays (`intersect_coherent`,
    /// `occluded_coherent`) `width` lanes at a time: the same answers, bit
    /// for bit, at either width. Eight where the CPU has no AVX2 gives four.
    pub fn with_lanes(mut self, width: LaneWidth) -> Self {
        self.simd = Simd::of(width);
        self
    }

    /// The lane width the coherent walks run at.
    pub fn lanes(&self) -> LaneWidth {
        self.simd.width()
    }

    /// How its walks run: the token the tracer's batch shading runs under too.
    pub(crate) fn simd(&self) -> Simd {
        self.simd
    }

    /// The triangles in traversal order; [`Hit::prim`] indexes this.
    pub fn triangles(&self) -> &[Triangle] {
        &self.triangles
    }

    /// The index, in the slice given to [`Bvh::build`], of the triangle
    /// stored at `prim`.
    pub fn original_index(&self, prim: u32) -> usize {
        self.ids[prim as usize] as usize
    }

    /// The closest hit with `t_min < t < t_max`, if any. Where two
    /// triangles are hit at the same distance (a ray through a shared edge)
    /// the lower [`Hit::prim`] wins, so the answer does not depend on the
    /// order the tree is walked in.
    pub fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<Hit> {
        if !ray.valid || self.triangles.is_empty() {
            return None;
        }
        wide::intersect(&self.wide, &self.triangles, ray, t_min, t_max)
    }

    /// Whether anything lies strictly between `t_min` and `t_max`: the
    /// shadow-ray query, which stops at the first hit it finds.
    pub fn occluded(&self, ray: &Ray, t_min: f32, t_max: f32) -> bool {
        if !ray.valid || self.triangles.is_empty() {
            return false;
        }
        wide::occluded(&self.wide, &self.triangles, ray, t_min, t_max)
    }

    /// [`Self::intersect`] of four rays at once (lane `i` is ray `i`, with
    /// its own `t_min[i]` and `t_max[i]`), walked together: the same four
    /// hits, faster when the rays are coherent.
    pub fn intersect4(&self, rays: &[Ray; 4], t_min: [f32; 4], t_max: [f32; 4]) -> [Option<Hit>; 4] {
        let active = (0..4).filter(|&i| rays[i].valid).fold(0u32, |m, i| m | 1 << i);
        if active == 0 || self.triangles.is_empty() {
            return [None; 4];
        }
        packet::intersect(&self.wide, &self.triangles, rays, t_min, t_max, active)
    }

    /// [`Self::occluded`] of four rays at once (lane `i` is ray `i`, with
    /// its own `t_min[i]` and `t_max[i]`), walked together: the same four
    /// answers, faster when the rays are coherent.
    pub fn occluded4(&self, rays: &[Ray; 4], t_min: [f32; 4], t_max: [f32; 4]) -> [bool; 4] {
        let active = (0..4).filter(|&i| rays[i].valid).fold(0u32, |m, i| m | 1 << i);
        if active == 0 || self.triangles.is_empty() {
            return [false; 4];
        }
        let hit = packet::occluded(&self.wide, &self.triangles, rays, t_min, t_max, active);
        std::array::from_fn(|i| hit >> i & 1 == 1)
    }

    /// [`Self::intersect`] of any number of rays (ray `i` with its own
    /// `t_min[i]` and `t_max[i]`, its hit written to `hits[i]`), walked
    /// together up to 32 at a time as beams: each node is tested once
    /// against the interval bounding the beam's rays, and each ray gets its
    /// own exact answer at the leaves, the one-ray answer bit for bit. Made
    /// for coherent rays, a pixel's samples and their shadow rays, which
    /// share almost all of their walk; rays whose directions differ in sign
    /// on an axis are walked four at a time instead.
    ///
    /// Panics if the four slices differ in length.
    pub fn intersect_coherent(&self, rays: &[Ray], t_min: &[f32], t_max: &[f32], hits: &mut [Option<Hit>]) {
        assert!(hits.len() == rays.len(), "one hit per ray");
        hits.fill(None);
        Walk { bvh: self, rays: Source::Rows(rays), t_min, t_max, kept: None }.run(Job::Intersect(hits));
    }

    /// [`Self::intersect_coherent`] of rays in fours, as the tracer makes
    /// them: ray `i` is lane `i % 4` of `rays[i / 4]`, for `i` below
    /// `t_min.len()` (lanes past the last ray are not read). Made for rays
    /// made four at a time ([`Rays4::new`]), which this walks without
    /// gathering rows into packets.
    ///
    /// Panics unless `rays` holds `t_min.len()` rays and `t_max` and
    /// `hits` one entry per ray.
    pub fn intersect_fours(&self, rays: &[Rays4], t_min: &[f32], t_max: &[f32], hits: &mut [Option<Hit>]) {
        self.intersect_fours_kept(None, rays, (t_min, t_max), hits);
    }

    /// [`Self::intersect_fours`] with its beam kept in `kept`, if given.
    pub(crate) fn intersect_fours_kept(
        &self,
        kept: Option<&mut WalkScratch>,
        rays: &[Rays4],
        (t_min, t_max): (&[f32], &[f32]),
        hits: &mut [Option<Hit>],
    ) {
        assert!(hits.len() == t_min.len() && rays.len() == t_min.len().div_ceil(4), "one hit per ray, in fours");
        hits.fill(None);
        Walk { bvh: self, rays: Source::Fours(rays), t_min, t_max, kept }.run(Job::Intersect(hits));
    }

    /// [`Self::occluded`] of any number of rays (ray `i` with its own
    /// `t_min[i]` and `t_max[i]`, its answer written to `occluded[i]`),
    /// walked together up to 32 at a time as beams; see
    /// [`Self::intersect_coherent`].
    ///
    /// Panics if the four slices differ in length.
    pub fn occluded_coherent(&self, rays: &[Ray], t_min: &[f32], t_max: &[f32], occluded: &mut [bool]) {
        assert!(occluded.len() == rays.len(), "one answer per ray");
        occluded.fill(false);
        Walk { bvh: self, rays: Source::Rows(rays), t_min, t_max, kept: None }.run(Job::Occluded(occluded));
    }

    /// [`Self::occluded_coherent`] of rays in fours; see
    /// [`Self::intersect_fours`].
    ///
    /// Panics unless `rays` holds `t_min.len()` rays and `t_max` and
    /// `occluded` one entry per ray.
    pub fn occluded_fours(&self, rays: &[Rays4], t_min: &[f32], t_max: &[f32], occluded: &mut [bool]) {
        self.occluded_fours_kept(None, rays, (t_min, t_max), occluded);
    }

    /// [`Self::occluded_fours`] with its beam kept in `kept`, if given.
    pub(crate) fn occluded_fours_kept(
        &self,
        kept: Option<&mut WalkScratch>,
        rays: &[Rays4],
        (t_min, t_max): (&[f32], &[f32]),
        occluded: &mut [bool],
    ) {
        assert!(occluded.len() == t_min.len() && rays.len() == t_min.len().div_ceil(4), "one answer per ray, in fours");
        occluded.fill(false);
        Walk { bvh: self, rays: Source::Fours(rays), t_min, t_max, kept }.run(Job::Occluded(occluded));
    }

    /// Does `job` for each run of up to 32 rays that holds a valid one:
    /// with their beam (`None` where their directions differ in sign on an
    /// axis), where they lie in `rays`, the run and its ranges, and its
    /// valid lanes.
    #[inline(always)]
    fn each_beam<'r, L: Lanes>(
        &self,
        token: L::Token,
        (rays, t_min, t_max): (Source<'r>, &'r [f32], &'r [f32]),
        kept: Option<&mut WalkScratch>,
        job: &mut Job<'_>,
    ) {
        let n = t_min.len();
        assert!(t_max.len() == n && rays.holds(n), "one range per ray");
        if self.triangles.is_empty() {
            return;
        }
        let mut made;
        let beam: &mut beam::Beam<L> = match kept {
            Some(kept) => L::kept_beam(token, kept),
            None => {
                made = beam::Beam::<L>::empty(token);
                &mut made
            }
        };
        // Rows gathered into fours, set only for them (filling it for every
        // call cost the render's fours as much as the gathering).
        let mut buffer: [Rays4; beam::LANES / 4];
        for start in (0..n).step_by(beam::LANES) {
            let at = start..n.min(start + beam::LANES);
            let fours = match rays {
                Source::Fours(all) => &all[start / 4..at.end.div_ceil(4)],
                Source::Rows(all) => {
                    let run = &all[at.clone()];
                    buffer = [Rays4::NONE; beam::LANES / 4];
                    for (four, rows) in buffer.iter_mut().zip(run.chunks(4)) {
                        *four = Rays4::of(rows);
                    }
                    &buffer[..run.len().div_ceil(4)]
                }
            };
            let run = ((fours, at.len()), &t_min[at.clone()], &t_max[at.clone()]);
            let active = valid_lanes(run.0);
            if active != 0 {
                let coherent = beam.fill(token, run.0, active);
                job.walk::<L>(self, coherent.then_some(&*beam), at, run, active);
            }
        }
    }

    /// Shape statistics.
    pub fn stats(&self) -> BvhStats {
        let root_area = f64::from(self.node_bounds(0).half_area());
        let mut s = BvhStats {
            triangles: self.triangles.len(),
            nodes: self.nodes.len(),
            leaves: 0,
            depth: 0,
            leaf_sizes: vec![0; MAX_LEAF + 1],
            sah_cost: 0.0,
        };
        if self.triangles.is_empty() {
            return s;
        }
        let mut stack = vec![(0usize, 1usize)];
        while let Some((i, depth)) = stack.pop() {
            let n = &self.nodes[i];
            let area = if root_area > 0.0 { f64::from(self.node_bounds(i).half_area()) / root_area } else { 1.0 };
            s.depth = s.depth.max(depth);
            if n.count > 0 {
                s.leaves += 1;
                let k = n.count as usize;
                if s.leaf_sizes.len() <= k {
                    s.leaf_sizes.resize(k + 1, 0);
                }
                s.leaf_sizes[k] += 1;
                s.sah_cost += area * f64::from(n.count);
            } else {
                s.sah_cost += area * f64::from(TRAVERSAL_COST);
                stack.push((n.offset as usize, depth + 1));
                stack.push((i + 1, depth + 1));
            }
        }
        s
    }

    fn node_bounds(&self, i: usize) -> Bounds {
        Bounds { min: self.nodes[i].min, max: self.nodes[i].max }
    }
}

/// A coherent walk's rays: as rows (the public calls), or in fours as the
/// tracer makes them.
#[derive(Clone, Copy)]
enum Source<'a> {
    Rows(&'a [Ray]),
    Fours(&'a [Rays4]),
}

impl Source<'_> {
    /// Whether these are `n` rays: `n` rows, or the fours that hold them.
    fn holds(self, n: usize) -> bool {
        match self {
            Source::Rows(r) => r.len() == n,
            Source::Fours(f) => f.len() == n.div_ceil(4),
        }
    }
}

/// One call of the coherent walks: its hierarchy and rays, and where its
/// beam is kept between calls, if anywhere.
struct Walk<'a> {
    bvh: &'a Bvh,
    rays: Source<'a>,
    t_min: &'a [f32],
    t_max: &'a [f32],
    kept: Option<&'a mut WalkScratch>,
}

/// A beam of each width kept between walks (made at the first), for a
/// caller that walks many: a beam is over a kilobyte, and making an empty
/// one for every walk cost three `memcpy` calls (the tracer walks three
/// beams a pixel).
#[derive(Default)]
pub(crate) struct WalkScratch {
    four: Option<Box<beam::Beam<glam::Vec4>>>,
    #[cfg(target_arch = "x86_64")]
    eight: Option<Box<beam::Beam<lanes::Eight>>>,
}

impl<'a> Walk<'a> {
    /// The walk of `job`, at the lanes the hierarchy walks with.
    fn run(self, job: Job<'a>) {
        match self.bvh.simd {
            Simd::Four => self.beams::<glam::Vec4>((), job),
            #[cfg(target_arch = "x86_64")]
            Simd::Eight(v3) => v3.vectorize(EightWide { walk: self, token: v3, job }),
        }
    }

    /// `job` with `L`'s leaf tests. Always inlined, as everything it calls
    /// in `beam.rs`: at eight lanes it must be compiled inside the AVX2
    /// function `pulp` runs it in.
    #[inline(always)]
    fn beams<L: Lanes>(self, token: L::Token, mut job: Job<'_>) {
        self.bvh.each_beam::<L>(token, (self.rays, self.t_min, self.t_max), self.kept, &mut job);
    }
}

/// What a coherent walk answers into.
enum Job<'a> {
    Intersect(&'a mut [Option<Hit>]),
    Occluded(&'a mut [bool]),
}

impl Job<'_> {
    /// The answers for the run of rays at `at`, through their beam or, where
    /// they have none, four at a time. A method, not a closure: a closure
    /// the compiler may leave a function of its own, compiled without AVX2,
    /// whose eight-lane operations are then calls (a render took 38% more
    /// instructions so).
    #[inline(always)]
    fn walk<'r, L: Lanes>(
        &mut self,
        bvh: &Bvh,
        beam: Option<&beam::Beam<L>>,
        at: std::ops::Range<usize>,
        (rays, t_min, t_max): ((&'r [Rays4], usize), &'r [f32], &'r [f32]),
        active: u32,
    ) {
        match (self, beam) {
            (Job::Intersect(hits), Some(b)) => {
                beam::intersect(&bvh.wide, &bvh.triangles, (b, rays.0), (t_min, t_max), active, &mut hits[at]);
            }
            (Job::Intersect(hits), None) => {
                for (k, four) in fours(rays, t_min, t_max).enumerate() {
                    let found = bvh.intersect4(&four.0, four.1, four.2);
                    let out = &mut hits[at.start + 4 * k..at.end.min(at.start + 4 * k + 4)];
                    out.copy_from_slice(&found[..out.len()]);
                }
            }
            (Job::Occluded(occluded), beam) => {
                let hit = match beam {
                    Some(b) => beam::occluded(&bvh.wide, &bvh.triangles, (b, rays.0), (t_min, t_max), active),
                    None => fours(rays, t_min, t_max).enumerate().fold(0, |hit, (k, four)| {
                        let found = bvh.occluded4(&four.0, four.1, four.2);
                        (0..4).fold(hit, |h, i| h | u32::from(found[i]) << (4 * k + i))
                    }),
                };
                for (k, o) in occluded[at].iter_mut().enumerate() {
                    *o = hit >> k & 1 == 1;
                }
            }
        }
    }
}

/// A coherent walk at eight lanes, for `pulp` to run compiled for AVX2.
#[cfg(target_arch = "x86_64")]
struct EightWide<'a> {
    walk: Walk<'a>,
    token: pulp::x86::V3,
    job: Job<'a>,
}

#[cfg(target_arch = "x86_64")]
impl pulp::NullaryFnOnce for EightWide<'_> {
    type Output = ();

    #[inline(always)]
    fn call(self) {
        self.walk.beams::<lanes::Eight>(self.token, self.job);
    }
}

/// The distance past which boxes are culled once a hit at `t` is found.
///
/// A box that holds an equally near triangle (a tie on a shared edge or
/// vertex, which the lower index must win) has its entry at or before `t`
/// exactly, but its f32 entry distance may round past `t` rounded to f32:
/// the next f32 up, widened like the slab test's far distance, keeps that
/// box, so which of two tied triangles a walk finds first cannot decide
/// the answer.
fn cull_distance(t: f64) -> f32 {
    (t as f32).next_up() * ROBUST
}

/// The lanes of the first `n` of `rays` (at most 32) that hold a valid ray.
fn valid_lanes((rays, n): (&[Rays4], usize)) -> u32 {
    let mut mask = 0;
    for (j, four) in rays.iter().enumerate() {
        mask |= four.valid << (4 * j);
    }
    if n < 32 { mask & ((1 << n) - 1) } else { mask }
}

/// `rays` (the first `n`, at most 32) and their ranges cut into fours, the
/// last padded with rays that hit nothing.
fn fours<'a>(
    (rays, n): (&'a [Rays4], usize),
    t_min: &'a [f32],
    t_max: &'a [f32],
) -> impl Iterator<Item = ([Ray; 4], [f32; 4], [f32; 4])> + 'a {
    let none = Ray::new(Vec3::ZERO, Vec3::ZERO);
    (0..n.div_ceil(4)).map(move |g| {
        let pick = |k: usize| 4 * g + k;
        (
            std::array::from_fn(|k| if pick(k) < n { rays[g].ray(k) } else { none }),
            std::array::from_fn(|k| t_min.get(pick(k)).copied().unwrap_or(0.0)),
            std::array::from_fn(|k| t_max.get(pick(k)).copied().unwrap_or(0.0)),
        )
    })
}

/// Builds the subtree of `prims` (whose first element is global index
/// `start`) and returns nothing: its root is the node pushed first.
fn build(nodes: &mut Vec<Node>, prims: &mut [Prim], start: usize, depth: usize) {
    let index = nodes.len();
    let bounds = prims.iter().fold(Bounds::EMPTY, |b, p| b.union(p.bounds));
    nodes.push(Node { min: bounds.min, offset: start as u32, max: bounds.max, count: prims.len() as u32 });
    let n = prims.len();
    if n == 1 {
        return;
    }
    let centroids = prims.iter().fold(Bounds::EMPTY, |b, p| b.grow(p.centroid));
    let extent = centroids.max - centroids.min;

    let sah = if depth < SAH_DEPTH {
        match best_split(prims, &centroids) {
            Some((axis, bin, cost)) => {
                let area = bounds.half_area();
                let split_cost = TRAVERSAL_COST + if area > 0.0 { cost / area } else { n as f32 };
                if split_cost >= n as f32 && n <= MAX_LEAF {
                    return; // testing every triangle is cheaper than splitting
                }
                let scale = BINS as f32 / extent[axis];
                let m = partition(prims, |p| bin_of(p.centroid[axis], centroids.min[axis], scale) < bin);
                (m > 0 && m < n).then_some(m)
            }
            None => None, // every centroid coincides: no plane separates them
        }
    } else {
        None
    };
    let mid = match sah {
        Some(m) => m,
        None if n <= MAX_LEAF => return,
        None => {
            // Object median along the widest centroid axis (index order where
            // centroids coincide): always halves the range, bounding the depth.
            let axis = if extent.x >= extent.y && extent.x >= extent.z {
                0
            } else if extent.y >= extent.z {
                1
            } else {
                2
            };
            let m = n / 2;
            prims.select_nth_unstable_by(m, |a, b| a.centroid[axis].total_cmp(&b.centroid[axis]).then(a.id.cmp(&b.id)));
            m
        }
    };
    let (left, right) = prims.split_at_mut(mid);
    let right_index = if n >= PARALLEL_PRIMS {
        // The two halves are built on two threads into trees of their own,
        // then appended in the order the sequential build pushes them, so
        // the tree is the same node for node.
        let subtree = |prims: &mut [Prim], start: usize| {
            let mut own = Vec::new();
            build(&mut own, prims, start, depth + 1);
            own
        };
        let (l, r) = rayon::join(|| subtree(left, start), || subtree(right, start + mid));
        append(nodes, l);
        let right_index = nodes.len();
        append(nodes, r);
        right_index
    } else {
        build(nodes, left, start, depth + 1);
        let right_index = nodes.len();
        build(nodes, right, start + mid, depth + 1);
        right_index
    };
    nodes[index] = Node { min: bounds.min, offset: right_index as u32, max: bounds.max, count: 0 };
}

/// Subtrees with at least this many triangles build their halves in
/// parallel; below it the threads' hand-off costs more than it saves.
const PARALLEL_PRIMS: usize = 4096;

/// Appends a subtree built on its own (root at its index 0) to `nodes`:
/// its interior nodes' child indices move by where it lands.
fn append(nodes: &mut Vec<Node>, subtree: Vec<Node>) {
    let base = nodes.len() as u32;
    nodes.extend(subtree.into_iter().map(|mut n| {
        if n.count == 0 {
            n.offset += base;
        }
        n
    }));
}

fn bin_of(c: f32, min: f32, scale: f32) -> usize {
    (((c - min) * scale) as usize).min(BINS - 1)
}

/// The cheapest binned split: `(axis, first bin of the right side, cost)`
/// with cost `area_left * count_left + area_right * count_right`, or `None`
/// when every centroid coincides.
fn best_split(prims: &[Prim], centroids: &Bounds) -> Option<(usize, usize, f32)> {
    let mut best: Option<(usize, usize, f32)> = None;
    for axis in 0..3 {
        let extent = centroids.max[axis] - centroids.min[axis];
        if extent.is_nan() || extent <= 0.0 {
            continue;
        }
        let scale = BINS as f32 / extent;
        let mut counts = [0usize; BINS];
        let mut boxes = [Bounds::EMPTY; BINS];
        for p in prims {
            let b = bin_of(p.centroid[axis], centroids.min[axis], scale);
            counts[b] += 1;
            boxes[b] = boxes[b].union(p.bounds);
        }
        // right_cost[i]: area * count of bins i.. (i >= 1).
        let mut right_cost = [0f32; BINS];
        let (mut acc, mut acc_n) = (Bounds::EMPTY, 0usize);
        for i in (1..BINS).rev() {
            acc = acc.union(boxes[i]);
            acc_n += counts[i];
            right_cost[i] = acc.half_area() * acc_n as f32;
        }
        let (mut acc, mut acc_n) = (Bounds::EMPTY, 0usize);
        for i in 1..BINS {
            acc = acc.union(boxes[i - 1]);
            acc_n += counts[i - 1];
            if acc_n == 0 || acc_n == prims.len() {
                continue;
            }
            let cost = acc.half_area() * acc_n as f32 + right_cost[i];
            if best.is_none_or(|(_, _, c)| cost < c) {
                best = Some((axis, i, cost));
            }
        }
    }
    best
}

/// Moves the elements satisfying `left` to the front and returns how many there are.
fn partition(prims: &mut [Prim], left: impl Fn(&Prim) -> bool) -> usize {
    let (mut i, mut j) = (0, prims.len());
    while i < j {
        if left(&prims[i]) {
            i += 1;
        } else {
            j -= 1;
            prims.swap(i, j);
        }
    }
    i
}

/// Woop, Benthin and Wald's watertight ray-triangle test.
///
/// The vertices are translated to the ray origin and sheared so that the
/// ray becomes the +z axis; the 2D edge functions then decide inside or
/// outside. An edge shared by two triangles gives exactly opposite values in
/// both (IEEE products commute and `a - b == -(b - a)`), so a ray on the
/// edge is inside one of them; a value that rounds to zero is recomputed in
/// f64, where the products are exact. Distance and barycentrics are then
/// computed in f64. Both windings are hit.
#[inline]
fn intersect_triangle(ray: &Probe, tri: &Triangle, t_min: f64, t_max: f64) -> Option<Crossing> {
    let [kx, ky, kz] = ray.k.map(usize::from);
    // Arrays, which a varying axis indexes with a load: glam's `Vec3`
    // indexes with a `match`, a branch that mispredicts from ray to ray.
    let a = (tri[0] - ray.origin).to_array();
    let b = (tri[1] - ray.origin).to_array();
    let c = (tri[2] - ray.origin).to_array();
    let s = ray.shear;
    let (ax, ay) = (a[kx] - s.x * a[kz], a[ky] - s.y * a[kz]);
    let (bx, by) = (b[kx] - s.x * b[kz], b[ky] - s.y * b[kz]);
    let (cx, cy) = (c[kx] - s.x * c[kz], c[ky] - s.y * c[kz]);
    let edges = [cx * by - cy * bx, ax * cy - ay * cx, bx * ay - by * ax];
    let sheared = Sheared { x: [ax, bx, cx], y: [ay, by, cy], z: [a[kz], b[kz], c[kz]], edges, sz: s.z };
    finish_triangle(&sheared, t_min, t_max)
}

/// A triangle in a ray's sheared frame, as [`intersect_triangle`] (or the
/// packet walks, four or eight rays at a time with the same operations)
/// computes it: each vertex's x and y after the shear, its z before the
/// scale, the three f32 edge functions, and the ray's z scale.
#[derive(Clone, Copy, Debug)]
struct Sheared {
    x: [f32; 3],
    y: [f32; 3],
    z: [f32; 3],
    edges: [f32; 3],
    sz: f32,
}

/// The rest of [`intersect_triangle`] from the triangle in the ray's
/// sheared frame: the exact recomputation where an edge function is zero,
/// the inside test, and the distance and barycentrics in f64.
#[inline(always)]
fn finish_triangle(s: &Sheared, t_min: f64, t_max: f64) -> Option<Crossing> {
    let [mut u, mut v, mut w] = s.edges.map(f64::from);
    if u == 0.0 || v == 0.0 || w == 0.0 {
        let ([ax, bx, cx], [ay, by, cy]) = (s.x, s.y);
        let d = |p: f32, q: f32, r: f32, s: f32| f64::from(p) * f64::from(q) - f64::from(r) * f64::from(s);
        u = d(cx, by, cy, bx);
        v = d(ax, cy, ay, cx);
        w = d(bx, ay, by, ax);
    }
    if (u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0) {
        return None;
    }
    let det = u + v + w;
    if det == 0.0 {
        return None;
    }
    let z = u * f64::from(s.z[0]) + v * f64::from(s.z[1]) + w * f64::from(s.z[2]);
    let t = f64::from(s.sz) * z / det;
    if !(t > t_min && t < t_max) {
        return None;
    }
    Some(Crossing { t, v, w, det })
}

/// Where a ray crosses a triangle: its distance, and what its barycentric
/// weights are made from, which only a hit that is kept needs.
#[derive(Clone, Copy, Debug)]
struct Crossing {
    t: f64,
    v: f64,
    w: f64,
    det: f64,
}

impl Crossing {
    /// The hit on triangle `prim`.
    #[inline]
    fn hit(self, prim: u32) -> Hit {
        let inv = 1.0 / self.det;
        let (b1, b2) = (self.v * inv, self.w * inv);
        Hit { t: self.t, prim, bary: [1.0 - b1 - b2, b1, b2] }
    }
}
