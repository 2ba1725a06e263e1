//! The horizon integral of ground-truth-based AO (GTAO, Jimenez et al.
//! 2016, as XeGTAO writes it), twinned in `horizon.wgsl` with the same names.
//!
//! Screen-space AO walks the depth buffer along a few screen directions
//! ("slices"); each slice is the plane through the view vector `v` and a
//! direction `d`. In it, angles are measured from `v` towards `d`: the
//! normal projected into the slice sits at angle `gamma`, the surface's
//! tangent plane bounds what can be seen to `gamma +- pi/2`, and the
//! highest occluder found on each side lowers that bound to the horizon
//! angle `h`. The cosine-weighted visible arc between the two horizons has
//! the closed form [`slice_arc`], and averaging `|n_p|` times it over
//! slices spread evenly around `v` gives the cosine-weighted AO: the same
//! quantity lucent-reference traces, so the two can be compared directly.

use glam::Vec3;

/// One slice's frame: where the projected normal points and the horizons
/// of an open tangent plane, as cosines against `v`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SliceFrame {
    /// Angle of the projected normal from `v` towards `d`, in [-pi/2, pi/2]
    /// for a surface facing the camera.
    pub gamma: f32,
    /// Length of the normal projected into the slice, in [0, 1]: how much
    /// this slice counts.
    pub projected: f32,
    /// The cosine against `v` of the lowest horizon on the `+d` side
    /// (the tangent plane) and on the `-d` side.
    pub low_cos: [f32; 2],
}

/// The slice through unit `v` (towards the camera) and `d` (a view-space
/// direction across the screen) for unit normal `n`. A `d` along `v` or a
/// normal along the slice's axis gives `projected = 0`: the slice does not
/// count, rather than a NaN.
pub fn slice_frame(n: Vec3, v: Vec3, d: Vec3) -> SliceFrame {
    let none = SliceFrame { gamma: 0.0, projected: 0.0, low_cos: [0.0, 0.0] };
    // Within about 0.006 degrees of the view vector the slice's plane is
    // rounding noise, and so would be its answer.
    let o = d - v * d.dot(v);
    let o_len = o.length();
    if o_len.is_nan() || o_len <= 1e-4 {
        return none;
    }
    let ortho = o / o_len;
    let axis = v.cross(ortho);
    let n_p = n - axis * n.dot(axis);
    let projected = n_p.length();
    if projected.is_nan() || projected <= 1e-6 {
        return none;
    }
    let cos_gamma = (n_p.dot(v) / projected).clamp(-1.0, 1.0);
    let gamma = if n_p.dot(ortho) < 0.0 { -cos_gamma.acos() } else { cos_gamma.acos() };
    SliceFrame { gamma, projected: projected.min(1.0), low_cos: [-gamma.sin(), gamma.sin()] }
}

/// The cosine-weighted visible arc from the view vector to horizon angle
/// `h` (either sign): the integral of `cos(t - gamma) |sin t|` from 0 to `h`.
pub fn slice_arc(h: f32, gamma: f32) -> f32 {
    (gamma.cos() + 2.0 * h * gamma.sin() - (2.0 * h - gamma).cos()) * 0.25
}

/// A slice's visibility for the highest horizons found, as cosines against
/// `v` (`[+d side, -d side]`, raised to the frame's `low_cos`), in
/// [0, pi/2]. A single slice may exceed 1 (a normal tilted into the slice
/// sees more than half its hemisphere there); only the average over slices
/// is a visibility, so clamp that, never a slice.
pub fn slice_visibility(frame: &SliceFrame, horizon_cos: [f32; 2]) -> f32 {
    let h_plus = horizon_cos[0].max(frame.low_cos[0]).clamp(-1.0, 1.0).acos();
    let h_minus = -horizon_cos[1].max(frame.low_cos[1]).clamp(-1.0, 1.0).acos();
    (frame.projected * (slice_arc(h_plus, frame.gamma) + slice_arc(h_minus, frame.gamma))).max(0.0)
}
