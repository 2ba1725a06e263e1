// The horizon integral of GTAO: the WGSL twin of lucent-ao's horizon.rs,
// with the same names.

struct SliceFrame {
    gamma: f32,
    projected: f32,
    low_cos: vec2<f32>,
}

fn slice_frame(n: vec3<f32>, v: vec3<f32>, d: vec3<f32>) -> SliceFrame {
    let none = SliceFrame(0.0, 0.0, vec2<f32>(0.0));
    let o = d - v * dot(d, v);
    let o_len = length(o);
    if !(o_len > 1e-4) {
        return none;
    }
    let ortho = o / o_len;
    let axis = cross(v, ortho);
    let n_p = n - axis * dot(n, axis);
    let projected = length(n_p);
    if !(projected > 1e-6) {
        return none;
    }
    let cos_gamma = clamp(dot(n_p, v) / projected, -1.0, 1.0);
    var gamma = acos(cos_gamma);
    if dot(n_p, ortho) < 0.0 {
        gamma = -gamma;
    }
    return SliceFrame(gamma, min(projected, 1.0), vec2<f32>(-sin(gamma), sin(gamma)));
}

fn slice_arc(h: f32, gamma: f32) -> f32 {
    return (cos(gamma) + 2.0 * h * sin(gamma) - cos(2.0 * h - gamma)) * 0.25;
}

fn slice_visibility(frame: SliceFrame, horizon_cos: vec2<f32>) -> f32 {
    let h_plus = acos(clamp(max(horizon_cos.x, frame.low_cos.x), -1.0, 1.0));
    let h_minus = -acos(clamp(max(horizon_cos.y, frame.low_cos.y), -1.0, 1.0));
    return max(frame.projected * (slice_arc(h_plus, frame.gamma) + slice_arc(h_minus, frame.gamma)), 0.0);
}
