//! Up to 32 coherent rays walked as one beam: a node's four boxes are
//! tested once against the interval that bounds every ray of the beam
//! (their origins' box and their inverse directions' box), not once per
//! ray, so the walk's cost is about one ray's however many rays share it.
//!
//! The interval test is conservative: rounding is monotonic, so a ray whose
//! origin and inverse direction lie inside the beam's boxes computes slab
//! distances inside the beam's distance interval, and a box any ray's own
//! slab test passes, the beam's passes too. The walk therefore visits every
//! leaf each ray's own walk would visit (and perhaps a few more), and the
//! leaves are where each ray gets its exact answer: its own slab test of the
//! leaf's box, then the triangles, lane by lane the one-ray arithmetic
//! (`packet.rs`). The closest hit is the nearest over the leaves visited,
//! ties to the lower triangle index, so visiting more leaves changes
//! nothing: each ray's answer is its one-ray answer, bit for bit.
//!
//! Where the rays' directions differ in sign on an axis the interval of
//! inverse directions spans nearly all of f32 and the beam would visit
//! most of the tree; such rays are walked four at a time instead.

use super::lanes::Lanes;
use super::packet::{Packet, consider, lane_hit};
use super::wide::{Node4, Stack, WIDTH, insert_farthest_first};
use super::{Hit, ROBUST, Triangle};
use crate::ray::Rays4;
use glam::Vec4;

/// Rays a beam holds; a lane mask is a `u32`.
pub(super) const LANES: usize = 32;
/// Groups of four rays a beam holds (of eight lanes, half are used).
const GROUPS: usize = LANES / 4;
/// The rays of a beam, `L::N` to a [`Packet`], and the interval bounding
/// them. The interval and the node tests are four-wide whatever `L` is
/// (a wide node has four boxes); the packets' leaf tests are `L::N` wide.
pub(crate) struct Beam<L: Lanes> {
    packets: L::Packets,
    /// Packets in use.
    groups: usize,
    /// Per axis, 0 where every direction is positive (the lower plane is
    /// met first), 1 where every one is negative.
    near: [usize; 3],
    /// Per axis, the origin bound that gives the near plane's smallest
    /// distance (the largest origin for positive directions) and the one
    /// that gives the far plane's largest distance, splatted.
    origin_for_near: [Vec4; 3],
    origin_for_far: [Vec4; 3],
    /// Per axis, the smallest and largest inverse direction, splatted.
    inv_lo: [Vec4; 3],
    inv_hi: [Vec4; 3],
}

/// The bit mask of one packet's lanes.
#[inline(always)]
fn lane_bits<L: Lanes>() -> u32 {
    (1 << L::N) - 1
}

impl<L: Lanes> Beam<L> {
    /// A beam of nothing, to be [`Beam::fill`]ed.
    #[inline(always)]
    pub(super) fn empty(token: L::Token) -> Self {
        Beam {
            packets: L::packets(Packet::empty(token)),
            groups: 0,
            near: [0; 3],
            origin_for_near: [Vec4::ZERO; 3],
            origin_for_far: [Vec4::ZERO; 3],
            inv_lo: [Vec4::ZERO; 3],
            inv_hi: [Vec4::ZERO; 3],
        }
    }

    /// Makes this the beam of `rays` (at most [`LANES`]), whose lanes in
    /// `active` are valid rays; false, and unusable, where their directions
    /// differ in sign on an axis. Filled in place: a beam is over a
    /// kilobyte, and returning one copied it for every walk.
    #[inline(always)]
    pub(super) fn fill(&mut self, token: L::Token, (rays, n): (&[Rays4], usize), active: u32) -> bool {
        debug_assert!(n > 0 && n <= LANES && rays.len() == n.div_ceil(4) && active != 0);
        let first = active.trailing_zeros() as usize;
        let lead = rays[first / 4].ray(first % 4);
        self.groups = n.div_ceil(L::N);
        // A partial last packet repeats the lead ray, and so does every
        // lane not in `active`; those lanes are never walked, and their
        // values bound nothing the active rays do not. Packets past the
        // rays are not read.
        if active == u32::MAX {
            // A whole beam, as most are: every packet whole.
            for g in 0..LANES / L::N {
                self.packets.as_mut()[g] = Packet::of_whole_fours(token, &rays[L::N / 4 * g..L::N / 4 * (g + 1)]);
            }
        } else {
            for g in 0..self.groups {
                let bits = active >> (L::N * g) & lane_bits::<L>();
                self.packets.as_mut()[g] = Packet::of_fours(token, rays, g, bits, &lead);
            }
        }
        // The interval: lane-wise over the packets, then across the lanes.
        let (inf, neg) = (L::splat(token, f32::INFINITY), L::splat(token, f32::NEG_INFINITY));
        let mut bounds = [[inf; 3], [neg; 3], [inf; 3], [neg; 3]];
        for packet in &self.packets.as_ref()[..self.groups] {
            packet.widen(&mut bounds);
        }
        let across = |v: &[L; 3], f: fn(L) -> f32| glam::Vec3::new(f(v[0]), f(v[1]), f(v[2]));
        let (o_lo, o_hi) = (across(&bounds[0], L::min_element), across(&bounds[1], L::max_element));
        let (i_lo, i_hi) = (across(&bounds[2], L::min_element), across(&bounds[3], L::max_element));
        // The inverse direction is never zero (see `Ray::inv_dir`).
        let positive = i_lo.cmpgt(glam::Vec3::ZERO);
        let negative = i_hi.cmplt(glam::Vec3::ZERO);
        if (positive | negative).bitmask() != 0b111 {
            return false;
        }
        let pos = positive.bitmask();
        let pick = |axis: usize, when_positive: f32, when_negative: f32| {
            Vec4::splat(if pos >> axis & 1 == 1 { when_positive } else { when_negative })
        };
        self.near = [0, 1, 2].map(|axis| usize::from(pos >> axis & 1 == 0));
        self.origin_for_near = [0, 1, 2].map(|a| pick(a, o_hi[a], o_lo[a]));
        self.origin_for_far = [0, 1, 2].map(|a| pick(a, o_lo[a], o_hi[a]));
        self.inv_lo = [0, 1, 2].map(|a| Vec4::splat(i_lo[a]));
        self.inv_hi = [0, 1, 2].map(|a| Vec4::splat(i_hi[a]));
        true
    }

    /// The smallest entry distance any ray can have into each of `n`'s
    /// boxes, and the boxes some ray may meet within `(t_min, t_max)`.
    ///
    /// On an axis a ray's near-plane distance is `(b - o) * inv`, rounded;
    /// over the beam's boxes of `o` and `inv` the exact product is smallest
    /// at a corner, and rounding keeps that order, so the smaller of the
    /// two corner products (at the origin bound that makes `b - o` least
    /// favourable) is at most every ray's value. The far plane likewise.
    #[inline(always)]
    fn slab(&self, n: &Node4, t_min: f32, t_max: f32) -> (Vec4, u32) {
        let near_axis = |axis: usize| {
            let d = n.bounds[self.near[axis]][axis] - self.origin_for_near[axis];
            (d * self.inv_lo[axis]).min(d * self.inv_hi[axis])
        };
        let far_axis = |axis: usize| {
            let d = n.bounds[1 - self.near[axis]][axis] - self.origin_for_far[axis];
            (d * self.inv_lo[axis]).max(d * self.inv_hi[axis])
        };
        let near = near_axis(0).max(near_axis(1)).max(near_axis(2)).max(Vec4::splat(t_min));
        let far = (far_axis(0).min(far_axis(1)).min(far_axis(2)) * ROBUST).min(Vec4::splat(t_max));
        (near, near.cmple(far).bitmask() & n.valid)
    }
}

impl<L: Lanes> Beam<L> {
    /// The lanes of `active` whose rays meet leaf `slot` of `n` within
    /// their own ranges: the one-ray slab test, `L::N` lanes at a time.
    /// Where leaves are small against the beam (dense meshes), most rays
    /// miss most of the leaves the beam's interval meets.
    #[inline(always)]
    fn leaf_lanes(&self, n: &Node4, slot: usize, ranges: &Ranges<L>, active: u32) -> u32 {
        let mut lanes = 0;
        for g in 0..self.groups {
            let open = active >> (L::N * g) & lane_bits::<L>();
            if open != 0 {
                let (t_min, t_far) = ranges.of(g);
                lanes |= (self.packets.as_ref()[g].slab(n, slot, t_min, t_far) & open) << (L::N * g);
            }
        }
        lanes
    }
}

/// What the walks keep of the rays' ranges: the smallest `t_min` (the
/// beam's lower limit) and each ray's far limit, `L::N` to a vector, which
/// for closest hits shrinks to the nearest hit found.
struct Ranges<L: Lanes> {
    token: L::Token,
    lo: f32,
    t_min: [L; GROUPS],
    t_far: [L; GROUPS],
}

impl<L: Lanes> Ranges<L> {
    #[inline(always)]
    fn new(token: L::Token, t_min: &[f32], t_max: &[f32], active: u32) -> Self {
        let (mut lo, mut hi) = ([L::splat(token, 0.0); GROUPS], [L::splat(token, 0.0); GROUPS]);
        if active == u32::MAX {
            // A whole beam, as most are: the ranges as they lie.
            for g in 0..LANES / L::N {
                lo[g] = L::from_slice(token, &t_min[L::N * g..]);
                hi[g] = L::from_slice(token, &t_max[L::N * g..]);
            }
        } else {
            // Lanes past the rays, or not in `active`, get an empty range.
            let (mut near, mut far) = ([f32::INFINITY; LANES], [f32::NEG_INFINITY; LANES]);
            for k in 0..t_min.len() {
                if active >> k & 1 == 1 {
                    (near[k], far[k]) = (t_min[k], t_max[k]);
                }
            }
            for g in 0..LANES / L::N {
                lo[g] = L::from_slice(token, &near[L::N * g..]);
                hi[g] = L::from_slice(token, &far[L::N * g..]);
            }
        }
        let (t_min, t_far) = (lo, hi);
        // Lane by lane over the packets, then across the lanes: a NaN lane
        // (as `f32::min` would) drops out, being `v` in `v.min(m)`.
        // (A loop, not a fold: a closure is compiled without AVX.)
        let mut lanes = L::splat(token, f32::INFINITY);
        for &v in &t_min[..LANES / L::N] {
            lanes = v.min(lanes);
        }
        Self { token, lo: lanes.min_element(), t_min, t_far }
    }

    /// The largest `t_far` of the first `groups` packets' lanes: those of
    /// rays the walk does not answer hold minus infinity from the start.
    #[inline(always)]
    fn hi(&self, groups: usize) -> f32 {
        let mut lanes = L::splat(self.token, f32::NEG_INFINITY);
        for &v in &self.t_far[..groups] {
            lanes = v.max(lanes);
        }
        lanes.max_element()
    }

    /// Packet `g`'s `(t_min, t_far)`.
    #[inline(always)]
    fn of(&self, g: usize) -> (L, L) {
        (self.t_min[g], self.t_far[g])
    }

    #[inline(always)]
    fn far(&self, lane: usize) -> f32 {
        self.t_far[lane / L::N].lane(lane % L::N)
    }

    #[inline(always)]
    fn set_far(&mut self, lane: usize, t: f32) {
        self.t_far[lane / L::N].set_lane(lane % L::N, t);
    }
}

/// For each ray of `rays` in `active`, whether anything lies in its
/// `(t_min, t_max)`, as a lane mask; see [`super::Bvh::occluded`].
#[inline(always)]
pub(super) fn occluded<L: Lanes>(
    wide: &[Node4],
    triangles: &[Triangle],
    (beam, rays): (&Beam<L>, &[Rays4]),
    (t_min, t_max): (&[f32], &[f32]),
    mut active: u32,
) -> u32 {
    let ranges = Ranges::new(beam.packets.as_ref()[0].token(), t_min, t_max, active);
    let hi = ranges.hi(beam.groups);
    let mut hit = 0u32;
    let mut stack: Stack<u32> = Stack::new();
    stack.push(0);
    while let Some(node) = stack.pop() {
        let n = &wide[node as usize];
        let (_, mut mask) = beam.slab(n, ranges.lo, hi);
        while mask != 0 {
            let slot = mask.trailing_zeros() as usize;
            mask &= mask - 1;
            let count = n.count[slot] as usize;
            if count == 0 {
                stack.push(n.child[slot]);
                continue;
            }
            let first = n.child[slot] as usize;
            let lanes = beam.leaf_lanes(n, slot, &ranges, active);
            for tri in &triangles[first..first + count] {
                for g in 0..beam.groups {
                    let open = (lanes & !hit) >> (L::N * g) & lane_bits::<L>();
                    if open == 0 {
                        continue;
                    }
                    let (edges, mut todo) = beam.packets.as_ref()[g].candidates(tri, open, ranges.of(g));
                    while todo != 0 {
                        let lane = todo.trailing_zeros() as usize;
                        todo &= todo - 1;
                        let k = L::N * g + lane;
                        let range = (f64::from(t_min[k]), f64::from(t_max[k]));
                        if lane_hit((rays, k), lane, tri, edges.as_ref(), range).is_some() {
                            hit |= 1 << k;
                        }
                    }
                }
                active &= !hit;
                if active == 0 {
                    return hit;
                }
            }
        }
    }
    hit
}

/// For each ray of `rays` in `active`, the closest hit in its `(t_min,
/// t_max)`, written to `best`; see [`super::Bvh::intersect`].
#[inline(always)]
pub(super) fn intersect<L: Lanes>(
    wide: &[Node4],
    triangles: &[Triangle],
    (beam, rays): (&Beam<L>, &[Rays4]),
    (t_min, t_max): (&[f32], &[f32]),
    active: u32,
    best: &mut [Option<Hit>],
) {
    let mut ranges = Ranges::new(beam.packets.as_ref()[0].token(), t_min, t_max, active);
    let mut hi = ranges.hi(beam.groups);
    // (wide node, or a leaf's first triangle; triangle count, 0 for a
    // node; entry distance; for a leaf, the lanes whose rays meet it).
    let mut stack: Stack<(u32, u32, f32, u32)> = Stack::new();
    let mut current = (0u32, 0u32, active);
    loop {
        let (child, count, lanes) = current;
        if count > 0 {
            let first = child as usize;
            for (i, tri) in triangles[first..first + count as usize].iter().enumerate() {
                let prim = (first + i) as u32;
                for g in 0..beam.groups {
                    let open = lanes >> (L::N * g) & lane_bits::<L>();
                    if open == 0 {
                        continue;
                    }
                    let (edges, mut todo) = beam.packets.as_ref()[g].candidates(tri, open, ranges.of(g));
                    while todo != 0 {
                        let lane = todo.trailing_zeros() as usize;
                        todo &= todo - 1;
                        let k = L::N * g + lane;
                        let t_best = best[k].map_or(f64::from(t_max[k]), |h| h.t.next_up());
                        let found = lane_hit((rays, k), lane, tri, edges.as_ref(), (f64::from(t_min[k]), t_best));
                        let mut t_far = ranges.far(k);
                        consider(&mut best[k], &mut t_far, prim, found);
                        ranges.set_far(k, t_far);
                    }
                }
            }
            hi = ranges.hi(beam.groups);
        } else {
            let n = &wide[child as usize];
            let (near, mut mask) = beam.slab(n, ranges.lo, hi);
            // As the one-ray walk: the boxes met, sorted farthest first, all
            // but the nearest pushed, the nearest walked next; leaves only
            // with the lanes that meet them, and none that no lane meets.
            let mut hits = [(0f32, (0usize, 0u32)); WIDTH];
            let near = near.to_array();
            let mut k = 0;
            while mask != 0 {
                let slot = mask.trailing_zeros() as usize;
                mask &= mask - 1;
                let lanes = if n.count[slot] > 0 { beam.leaf_lanes(n, slot, &ranges, active) } else { active };
                if lanes == 0 {
                    continue;
                }
                k = insert_farthest_first(&mut hits, k, (near[slot], (slot, lanes)));
            }
            if k > 0 {
                for &(t, (slot, lanes)) in &hits[..k - 1] {
                    stack.push((n.child[slot], u32::from(n.count[slot]), t, lanes));
                }
                let (_, (slot, lanes)) = hits[k - 1];
                current = (n.child[slot], u32::from(n.count[slot]), lanes);
                continue;
            }
        }
        // Pop the next subtree that can still hold a closer hit for some ray.
        loop {
            let Some((child, count, entry, lanes)) = stack.pop() else {
                return;
            };
            if entry <= hi * ROBUST {
                current = (child, count, lanes);
                break;
            }
        }
    }
}
