//! Four rays walked through the wide tree together, one ray per SIMD lane:
//! each visit loads a node once and tests its boxes against all four rays,
//! so coherent rays (one pixel's samples, their shadow rays to one light)
//! share the walk's memory traffic and bookkeeping.
//!
//! Each lane computes exactly what the one-ray walk computes for that ray:
//! the same slab arithmetic (the nearer plane is the smaller of the two,
//! which is the plane the one-ray test picks by the direction's sign), the
//! same widened far distance and the same triangle test. So a lane's answer
//! is the one-ray answer, bit for bit.

use super::wide::{Node4, WIDTH};
use std::cell::RefCell;

thread_local! {
    /// The walks' stacks, kept per thread: a packet's entries are four
    /// times a ray's, and an inline array that large costs its copy on
    /// every call. Taken for a walk and put back after.
    static OCCLUDED_STACK: RefCell<Vec<(u32, u32)>> = const { RefCell::new(Vec::new()) };
    static CLOSEST_STACK: RefCell<Vec<(u32, u32, u32, Vec4)>> = const { RefCell::new(Vec::new()) };
}
use super::lanes::{Lanes, Mask as _};
use super::{Axis, Crossing, Hit, ROBUST, Sheared, Triangle, finish_triangle, intersect_triangle};
use crate::Ray;
use crate::ray::{Probe, Rays4};
use glam::Vec4;

/// Columns of `L::N` lanes from two fours' (the second ignored at four lanes).
#[inline(always)]
fn joined<L: Lanes>(token: L::Token, x: &[Vec4; 3], y: &[Vec4; 3]) -> [L; 3] {
    [L::fours(token, &[x[0], y[0]]), L::fours(token, &[x[1], y[1]]), L::fours(token, &[x[2], y[2]])]
}

/// `L::N` rays in structure-of-arrays form: four for the four-ray walks
/// here, four or eight for a beam's groups (`beam.rs`).
#[derive(Clone, Copy)]
pub(crate) struct Packet<L: Lanes = Vec4> {
    origin: [L; 3],
    inv_dir: [L; 3],
    /// The triangle test's shear of each ray (`Ray::shear`).
    shear: [L; 3],
    /// The triangle test's axis permutation, when all the rays share it
    /// (coherent rays do): their edge functions are then computed together.
    shared_k: Option<[Axis; 3]>,
    token: L::Token,
}

impl Packet {
    pub(super) fn new(rays: &[Ray; 4]) -> Self {
        Self::of((), &rays.each_ref())
    }
}

impl<L: Lanes> Packet<L> {
    /// A packet of nothing, to fill a beam's unused places.
    #[inline(always)]
    pub(super) fn empty(token: L::Token) -> Self {
        let zero = [L::splat(token, 0.0); 3];
        Packet { origin: zero, inv_dir: zero, shear: zero, shared_k: None, token }
    }

    /// What making a vector of this width needs.
    #[inline(always)]
    pub(super) fn token(&self) -> L::Token {
        self.token
    }

    /// The packet of `L::N` rays held elsewhere (a beam's lanes), without
    /// copying them together first.
    #[inline(always)]
    pub(super) fn of(token: L::Token, rays: &[&Ray]) -> Self {
        let rays = &rays[..L::N];
        let k = rays[0].k;
        // Byte by byte, without branches (`all` over the arrays compared
        // whole was a call a ray).
        let mut shared = true;
        for r in rays {
            shared &= (r.k[0] == k[0]) & (r.k[1] == k[1]) & (r.k[2] == k[2]);
        }
        Self {
            origin: L::columns(token, rays, |r| r.origin),
            inv_dir: L::columns(token, rays, |r| r.inv_dir),
            shear: L::columns(token, rays, |r| r.shear),
            shared_k: shared.then_some(k.map(Axis::of)),
            token,
        }
    }

    /// The packet of a beam's lanes `L::N * g..` from its rays in fours
    /// (`groups`, from group `L::N / 4 * g`): lanes not in `active` (this
    /// packet's bits) or past the rays hold `lead`'s values, as a partial
    /// packet's lanes do; they are never walked, and bound nothing the
    /// active rays do not.
    #[inline(always)]
    pub(super) fn of_fours(token: L::Token, groups: &[Rays4], g: usize, active: u32, lead: &Ray) -> Self {
        // No closures: in the eight-lane walk one would be compiled without AVX.
        let (lo, li, ls) = (lead.origin.to_array(), lead.inv_dir.to_array(), lead.shear.to_array());
        // Per half of the packet: origin, inverse direction and shear columns.
        let mut parts = [[[Vec4::ZERO; 3]; 3]; 2];
        // The permutations' lane masks over the packet.
        let mut masks = [0u32; 3];
        for (j, part) in parts.iter_mut().enumerate().take(L::N / 4) {
            let bits = active >> (4 * j) & 0b1111;
            let four = groups.get(L::N / 4 * g + j).unwrap_or(&Rays4::NONE);
            for (mask, of) in masks.iter_mut().zip([four.kz_x, four.kz_y, four.swap]) {
                *mask |= (of & bits) << (4 * j);
            }
            if bits == 0b1111 {
                // Every lane a ray of the beam, as in most packets.
                (part[0], part[1], part[2]) = (four.origin, four.inv_dir, four.shear);
                continue;
            }
            let on = glam::BVec4A::new(bits & 1 != 0, bits & 2 != 0, bits & 4 != 0, bits & 8 != 0);
            for c in 0..3 {
                part[0][c] = Vec4::select(on, four.origin[c], Vec4::splat(lo[c]));
                part[1][c] = Vec4::select(on, four.inv_dir[c], Vec4::splat(li[c]));
                part[2][c] = Vec4::select(on, four.shear[c], Vec4::splat(ls[c]));
            }
        }
        // The rays share a permutation where each mask is all or none of
        // the active lanes; where some lane holds the lead ray, the lead's.
        let all = (1u32 << L::N) - 1;
        let lead_masks = Rays4::masks(lead.k);
        let mut shared = true;
        let mut first = [false; 3];
        for ((&mask, &of_lead), first) in masks.iter().zip(&lead_masks).zip(&mut first) {
            if active == all {
                shared &= mask == 0 || mask == all;
                *first = mask & 1 == 1;
            } else {
                shared &= mask == if of_lead { active } else { 0 };
                *first = of_lead;
            }
        }
        let mut fields = [[L::splat(token, 0.0); 3]; 3];
        for (f, field) in fields.iter_mut().enumerate() {
            for (c, column) in field.iter_mut().enumerate() {
                *column = L::fours(token, &[parts[0][f][c], parts[1][f][c]]);
            }
        }
        let [origin, inv_dir, shear] = fields;
        let k = Axis::permutation(first[0], first[1], first[2]);
        Self { origin, inv_dir, shear, shared_k: shared.then_some(k), token }
    }

    /// [`Packet::of_fours`] where every lane is a ray of the beam (`fours`
    /// holds the packet's `L::N / 4` groups, each whole), as in most
    /// packets: the columns as they lie, the permutation shared where each
    /// of its masks is all lanes or none.
    #[inline(always)]
    pub(super) fn of_whole_fours(token: L::Token, fours: &[Rays4]) -> Self {
        let (a, b) = (&fours[0], &fours[fours.len() - 1]);
        let all = (1u32 << L::N) - 1;
        let mut shared = true;
        for m in [a.kz_x | b.kz_x << 4, a.kz_y | b.kz_y << 4, a.swap | b.swap << 4] {
            let m = m & all;
            shared &= (m == 0) | (m == all);
        }
        let k = Axis::permutation(a.kz_x & 1 == 1, a.kz_y & 1 == 1, a.swap & 1 == 1);
        Self {
            origin: joined(token, &a.origin, &b.origin),
            inv_dir: joined(token, &a.inv_dir, &b.inv_dir),
            shear: joined(token, &a.shear, &b.shear),
            shared_k: shared.then_some(k),
            token,
        }
    }

    /// Widens `bounds` (per axis: the smallest and largest origin, the
    /// smallest and largest inverse direction, each lane by itself) by this
    /// packet's rays: a beam's interval before it is taken across lanes.
    #[inline(always)]
    pub(super) fn widen(&self, bounds: &mut [[L; 3]; 4]) {
        let [o_lo, o_hi, i_lo, i_hi] = bounds;
        for axis in 0..3 {
            o_lo[axis] = o_lo[axis].min(self.origin[axis]);
            o_hi[axis] = o_hi[axis].max(self.origin[axis]);
            i_lo[axis] = i_lo[axis].min(self.inv_dir[axis]);
            i_hi[axis] = i_hi[axis].max(self.inv_dir[axis]);
        }
    }

    /// The watertight test's three f32 edge functions of `tri` for all the
    /// rays, which share the permutation `k`, with the sheared vertices
    /// they are made of (what a lane's f64 finish reads): lane by lane the
    /// operations `intersect_triangle` does. Also the lanes of `lanes` worth finishing: an edge
    /// that rounds to zero must be recomputed exactly; otherwise the ray is
    /// inside only if no two edges have opposite signs, and its distance,
    /// estimated here in f32, must not be certainly outside `(t_min, t_far)`.
    ///
    /// The estimate is conservative: the f64 finish computes the distance
    /// from these same edges and coordinates, so the two differ only by
    /// their rounding, at most about 8 f32 epsilons of
    /// `|sz| (|u az| + |v bz| + |w cz|) / |det|`; a margin of 1e-5 times
    /// that (over 80 such bounds) rejects only lanes the finish rejects.
    ///
    /// Most triangles of a leaf are missed by every ray of a packet: where
    /// no lane of `lanes` is inside or on an edge, the distance estimate
    /// (and its division) is skipped, as no lane is worth finishing.
    #[inline(always)]
    fn edges(&self, tri: &Triangle, k: [Axis; 3], lanes: u32, (t_min, t_far): (L, L)) -> (Edges<L>, u32) {
        let sz = self.shear[2];
        let ((ax, ay, az), (bx, by, bz), (cx, cy, cz)) =
            (self.project(&tri[0], k), self.project(&tri[1], k), self.project(&tri[2], k));
        let (u, v, w) = (cx * by - cy * bx, ax * cy - ay * cx, bx * ay - by * ax);
        let edges = Edges { x: [ax, bx, cx], y: [ay, by, cy], z: [az, bz, cz], edges: [u, v, w], sz };
        let zero = L::splat(self.token, 0.0);
        let any_zero = u.cmpeq(zero) | v.cmpeq(zero) | w.cmpeq(zero);
        let negative = u.cmplt(zero) | v.cmplt(zero) | w.cmplt(zero);
        let positive = u.cmpgt(zero) | v.cmpgt(zero) | w.cmpgt(zero);
        let inside = !(negative & positive);
        if (any_zero | inside).bitmask() & lanes == 0 {
            return (edges, 0);
        }
        let (ua, vb, wc) = (u * az, v * bz, w * cz);
        let r = sz / (u + v + w);
        let t = (ua + vb + wc) * r;
        let margin = (ua.abs() + vb.abs() + wc.abs()) * r.abs() * L::splat(self.token, 1e-5);
        let outside = (t - margin).cmpge(t_far) | (t + margin).cmple(t_min);
        (edges, (any_zero | (inside & !outside)).bitmask() & lanes)
    }

    /// Vertex `v` in each ray's sheared frame (the watertight test's
    /// translate, permute and shear). A method, not a closure, as
    /// everything the eight-lane walk calls: a closure is compiled apart,
    /// without AVX, and calls the intrinsics instead of inlining them.
    #[inline(always)]
    fn project(&self, v: &glam::Vec3, [kx, ky, kz]: [Axis; 3]) -> (L, L, L) {
        let [sx, sy, _] = self.shear;
        let (x, y, z) = (self.relative(v, kx), self.relative(v, ky), self.relative(v, kz));
        (x - sx * z, y - sy * z, z)
    }

    /// `v[axis]` less each ray's origin on that axis.
    #[inline(always)]
    fn relative(&self, v: &glam::Vec3, axis: Axis) -> L {
        // A load where the vertex lies, not glam's `match` on the axis (see
        // `intersect_triangle`) nor an array copied to be read; `Axis` is
        // below 3 by its type, so neither index is checked.
        let axis = axis as usize;
        L::splat(self.token, v.as_ref()[axis]) - self.origin[axis]
    }

    /// Each ray's distance to the plane of child `slot`'s `side` on `axis`.
    #[inline(always)]
    fn plane(&self, n: &Node4, slot: usize, side: usize, axis: usize) -> L {
        // `slot & 3` is `slot` (a node has four), and needs no bounds check.
        (L::splat(self.token, n.bounds[side][axis].as_ref()[slot & 3]) - self.origin[axis]) * self.inv_dir[axis]
    }

    /// The lanes whose ray meets child `slot` of `n` within `(t_min, t_max)`.
    #[inline(always)]
    pub(super) fn slab(&self, n: &Node4, slot: usize, t_min: L, t_max: L) -> u32 {
        self.entry(n, slot, t_min, t_max).1
    }

    /// The lanes of `lanes` worth testing against `tri`, and the rays'
    /// edge functions where they share the permutation that computes them
    /// together; without it every lane is tested alone.
    #[inline(always)]
    pub(super) fn candidates(&self, tri: &Triangle, lanes: u32, (t_min, t_far): (L, L)) -> (Option<Edges<L>>, u32) {
        match self.shared_k {
            Some(k) => {
                let (edges, worth) = self.edges(tri, k, lanes, (t_min, t_far));
                (Some(edges), worth)
            }
            None => (None, lanes),
        }
    }

    /// The entry distance of each lane into child `slot` of `n`, and the
    /// lanes that meet it within `(t_min, t_max)`.
    #[inline(always)]
    fn entry(&self, n: &Node4, slot: usize, t_min: L, t_max: L) -> (L, u32) {
        let (x0, x1) = (self.plane(n, slot, 0, 0), self.plane(n, slot, 1, 0));
        let (y0, y1) = (self.plane(n, slot, 0, 1), self.plane(n, slot, 1, 1));
        let (z0, z1) = (self.plane(n, slot, 0, 2), self.plane(n, slot, 1, 2));
        // As the one-ray test: the near planes' maximum, then t_min; the far
        // planes' minimum, widened, then t_max.
        let near = x0.min(x1).max(y0.min(y1)).max(z0.min(z1)).max(t_min);
        let far = (x0.max(x1).min(y0.max(y1)).min(z0.max(z1)) * L::splat(self.token, ROBUST)).min(t_max);
        (near, near.cmple(far).bitmask())
    }
}

/// For each of the four rays in `active` (a lane mask), whether anything
/// lies in its `(t_min, t_max)`; see [`super::Bvh::occluded`].
pub(super) fn occluded(
    wide: &[Node4],
    triangles: &[Triangle],
    rays: &[Ray; 4],
    t_min: [f32; 4],
    t_max: [f32; 4],
    active: u32,
) -> u32 {
    let mut stack = OCCLUDED_STACK.take();
    stack.clear();
    let hit = walk_occluded(wide, triangles, rays, (t_min, t_max), active, &mut stack);
    OCCLUDED_STACK.set(stack);
    hit
}

fn walk_occluded(
    wide: &[Node4],
    triangles: &[Triangle],
    rays: &[Ray; 4],
    (t_min, t_max): ([f32; 4], [f32; 4]),
    mut active: u32,
    stack: &mut Vec<(u32, u32)>,
) -> u32 {
    let packet = Packet::new(rays);
    let (lo, hi) = (Vec4::from_array(t_min), Vec4::from_array(t_max));
    let mut hit = 0u32;
    stack.push((0, active));
    while let Some((node, mask)) = stack.pop() {
        let mask = mask & active;
        if mask == 0 {
            continue;
        }
        let n = &wide[node as usize];
        let mut slots = n.valid;
        while slots != 0 {
            let slot = slots.trailing_zeros() as usize;
            slots &= slots - 1;
            let lanes = packet.slab(n, slot, lo, hi) & active & mask;
            if lanes == 0 {
                continue;
            }
            let count = n.count[slot] as usize;
            if count == 0 {
                stack.push((n.child[slot], lanes));
                continue;
            }
            let first = n.child[slot] as usize;
            for tri in &triangles[first..first + count] {
                let (edges, mut todo) = packet.candidates(tri, lanes & !hit, (lo, hi));
                while todo != 0 {
                    let lane = todo.trailing_zeros() as usize;
                    todo &= todo - 1;
                    let range = (f64::from(t_min[lane]), f64::from(t_max[lane]));
                    if lane_hit((rays, lane), lane, tri, edges.as_ref(), range).is_some() {
                        hit |= 1 << lane;
                    }
                }
            }
            active &= !hit;
            if active == 0 {
                return hit;
            }
        }
    }
    hit
}

/// The watertight test's sheared triangle for each ray of a packet that
/// shares one permutation: [`Sheared`] in lanes.
#[derive(Clone, Copy)]
pub(super) struct Edges<L: Lanes> {
    x: [L; 3],
    y: [L; 3],
    z: [L; 3],
    edges: [L; 3],
    sz: L,
}

impl<L: Lanes> Edges<L> {
    /// Lane `i`, as the one-ray test computes it.
    #[inline(always)]
    fn lane(&self, i: usize) -> Sheared {
        // Loops, not a closure: in the eight-lane walk one would be compiled without AVX.
        let mut s = Sheared { x: [0.0; 3], y: [0.0; 3], z: [0.0; 3], edges: [0.0; 3], sz: self.sz.lane(i) };
        for v in 0..3 {
            (s.x[v], s.y[v], s.z[v], s.edges[v]) =
                (self.x[v].lane(i), self.y[v].lane(i), self.z[v].lane(i), self.edges[v].lane(i));
        }
        s
    }
}

/// Rays a walk reads one of where it tests a triangle alone.
pub(super) trait LaneRays {
    /// Ray `k`, as the triangle test reads it.
    fn probe(&self, k: usize) -> Probe;
}

impl LaneRays for [Ray; 4] {
    #[inline(always)]
    fn probe(&self, k: usize) -> Probe {
        self[k].probe()
    }
}

impl LaneRays for [Rays4] {
    #[inline(always)]
    fn probe(&self, k: usize) -> Probe {
        self[k / 4].probe(k % 4)
    }
}

/// `tri` against ray `k` of `rays`, lane `lane` of its packet, within
/// `(t_min, t_max)`: finished from the packet's sheared triangle where its
/// rays share one, else tested alone.
#[inline(always)]
pub(super) fn lane_hit<L: Lanes, R: LaneRays + ?Sized>(
    (rays, k): (&R, usize),
    lane: usize,
    tri: &Triangle,
    edges: Option<&Edges<L>>,
    (t_min, t_max): (f64, f64),
) -> Option<Crossing> {
    match edges {
        Some(e) => finish_triangle(&e.lane(lane), t_min, t_max),
        None => intersect_triangle(&rays.probe(k), tri, t_min, t_max),
    }
}

/// One lane's candidate hit: kept if nearer than its best, or as near with
/// a lower triangle index (the one-ray walk's rule).
#[inline]
pub(super) fn consider(best: &mut Option<Hit>, t_far: &mut f32, prim: u32, found: Option<Crossing>) {
    if let Some(c) = found
        && best.is_none_or(|h| c.t < h.t || prim < h.prim)
    {
        *best = Some(c.hit(prim));
        *t_far = t_far.min(super::cull_distance(c.t));
    }
}

/// For each of the four rays in `active`, the closest hit in its `(t_min,
/// t_max)`; see [`super::Bvh::intersect`].
pub(super) fn intersect(
    wide: &[Node4],
    triangles: &[Triangle],
    rays: &[Ray; 4],
    t_min: [f32; 4],
    t_max: [f32; 4],
    active: u32,
) -> [Option<Hit>; 4] {
    let mut stack = CLOSEST_STACK.take();
    stack.clear();
    let best = walk_closest(wide, triangles, rays, (t_min, t_max), active, &mut stack);
    CLOSEST_STACK.set(stack);
    best
}

fn walk_closest(
    wide: &[Node4],
    triangles: &[Triangle],
    rays: &[Ray; 4],
    (t_min, t_max): ([f32; 4], [f32; 4]),
    active: u32,
    stack: &mut Vec<(u32, u32, u32, Vec4)>,
) -> [Option<Hit>; 4] {
    let packet = Packet::new(rays);
    let lo = Vec4::from_array(t_min);
    let mut best: [Option<Hit>; 4] = [None; 4];
    let mut t_far = t_max;
    // (node or leaf, triangle count, lanes, their entry distances).
    stack.push((0, 0, active, Vec4::ZERO));
    while let Some((child, count, lanes, entry)) = stack.pop() {
        // Lanes whose closest hit so far lies before this box's entry drop out.
        let far = Vec4::from_array(t_far) * ROBUST;
        let lanes = lanes & entry.cmple(far).bitmask();
        if lanes == 0 {
            continue;
        }
        if count > 0 {
            let first = child as usize;
            let leaf = &triangles[first..first + count as usize];
            let t_best = |b: &Option<Hit>, lane: usize| b.map_or(f64::from(t_max[lane]), |h| h.t.next_up());
            for (i, tri) in leaf.iter().enumerate() {
                let prim = (first + i) as u32;
                let (edges, mut todo) = packet.candidates(tri, lanes, (lo, Vec4::from_array(t_far)));
                while todo != 0 {
                    let lane = todo.trailing_zeros() as usize;
                    todo &= todo - 1;
                    let range = (f64::from(t_min[lane]), t_best(&best[lane], lane));
                    let found = lane_hit((rays, lane), lane, tri, edges.as_ref(), range);
                    consider(&mut best[lane], &mut t_far[lane], prim, found);
                }
            }
            continue;
        }
        let n = &wide[child as usize];
        let hi = Vec4::from_array(t_far);
        // The children any lane meets, nearest (for the lowest lane) last.
        let mut hits = [(0f32, 0usize, 0u32, Vec4::ZERO); WIDTH];
        let mut k = 0;
        let mut slots = n.valid;
        let lead = lanes.trailing_zeros() as usize;
        while slots != 0 {
            let slot = slots.trailing_zeros() as usize;
            slots &= slots - 1;
            let (near, mask) = packet.entry(n, slot, lo, hi);
            let mask = mask & lanes;
            if mask == 0 {
                continue;
            }
            let key = if mask >> lead & 1 == 1 { near.to_array()[lead] } else { f32::INFINITY };
            let item = (key, slot, mask, near);
            let mut j = k;
            while j > 0 && hits[j - 1].0 < key {
                hits[j] = hits[j - 1];
                j -= 1;
            }
            hits[j] = item;
            k += 1;
        }
        for &(_, slot, mask, near) in &hits[..k] {
            stack.push((n.child[slot], u32::from(n.count[slot]), mask, near));
        }
    }
    best
}
