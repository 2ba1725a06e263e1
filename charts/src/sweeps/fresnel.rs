//! Fresnel (9.d3d.fresnel): Schlick's approximation against the exact
//! unpolarised reflectance over every angle and every index of the demo's
//! `ior` knob, 1.0 to 2.5, from outside (air into the medium) and from inside (the medium into
//! air, with total internal reflection beyond the critical angle), against
//! the cost of evaluating each on the GPU.
//!
//! The grid: incidence angles 0 to 90 degrees every 0.05 degrees, indices
//! 1.0 to 2.5 every 0.005, both sides: 1801 x 301 x 2 = 1,084,202 inputs.
//! Every point of the cost chart is a worst error over the grid (the means
//! are in the CSV), so its front compares like with like; `fresnel-index`
//! draws the worst and the mean error against the index, one line each.
//! The errors of Schlick's are computed in f64 (`fresnel_schlick` against
//! `fresnel_dielectric`); the exact formula has no error of its own, so its
//! point shows what the GPU's f32 costs it instead: the WGSL
//! `fresnel_dielectric` on the same inputs against f64 (and so the log axis
//! has something to draw). The cost of each is the wall time of a compute
//! dispatch evaluating it on all the inputs, submit to idle
//! (`WgslProbe::time_dispatch`: lavapipe's timestamps do not bracket a
//! compute dispatch); median of 9 runs, of [`super::INTERVAL_ROUNDS`]
//! interleaved rounds.
//!
//! The naive Schlick, `R0 + (1 - R0)(1 - cos_i)^5` with the incident
//! cosine even inside the medium, is drawn too, for what it gets wrong:
//! it never reflects totally.

use super::interleaved_times;
use lucent_eval::Sweep;
use lucent_gpu::{GpuContext, WgslProbe};
use lucent_light::{
    optics::{fresnel_dielectric, fresnel_schlick},
    wgsl,
};

/// Angle step of the grid, degrees.
pub const ANGLE_STEP_DEG: f64 = 0.05;
/// The smallest index of the grid: the demo's knob goes down to 1, where
/// there is no interface and Schlick's `(1 - cos)^5` is all error.
pub const MIN_INDEX: f64 = 1.0;
/// The largest index of the grid (the demo's knob's top).
pub const MAX_INDEX: f64 = 2.5;
/// Index step of the grid.
pub const INDEX_STEP: f64 = 0.005;
/// Runs per timing measurement (the median is taken).
pub const RUNS: usize = 9;

/// One grid point as the GPU reads it: `(cos_i, eta_i, eta_t, 0)`.
pub type Input = [f32; 4];

/// The grid: every angle, every index, from outside then from inside.
/// Each value is rounded to f32, and the CPU evaluates the rounded values.
pub fn grid() -> Vec<Input> {
    let angles = (90.0 / ANGLE_STEP_DEG).round() as usize;
    let indices = ((MAX_INDEX - MIN_INDEX) / INDEX_STEP).round() as usize;
    let mut out = Vec::with_capacity(2 * (angles + 1) * (indices + 1));
    for inside in [false, true] {
        for k in 0..=indices {
            let n = MIN_INDEX + k as f64 * INDEX_STEP;
            for a in 0..=angles {
                let cos = (a as f64 * ANGLE_STEP_DEG).to_radians().cos().max(0.0);
                let (ei, et) = if inside { (n, 1.0) } else { (1.0, n) };
                out.push([cos as f32, ei as f32, et as f32, 0.0]);
            }
        }
    }
    out
}

/// The naive Schlick: the incident cosine on either side, so no total
/// internal reflection.
pub fn schlick_naive(cos_i: f64, eta_i: f64, eta_t: f64) -> f64 {
    let r0 = ((eta_i - eta_t) / (eta_i + eta_t)).powi(2);
    r0 + (1.0 - r0) * (1.0 - cos_i.clamp(0.0, 1.0)).powi(5)
}

const NAIVE_WGSL: &str = "
fn schlick_naive(cos_i: f32, eta_i: f32, eta_t: f32) -> f32 {
    let r0 = (eta_i - eta_t) / (eta_i + eta_t);
    let x = 1.0 - clamp(cos_i, 0.0, 1.0);
    let x2 = x * x;
    return r0 * r0 + (1.0 - r0 * r0) * (x2 * x2 * x);
}
";

/// The compute shader evaluating `function(cos_i, eta_i, eta_t)` on every input.
fn shader(function: &str) -> String {
    format!(
        "{common}\n{fresnel}\n{NAIVE_WGSL}
@group(0) @binding(0) var<storage, read> inputs: array<vec4<f32>>;
@group(0) @binding(1) var<storage, read_write> outputs: array<vec4<f32>>;
@compute @workgroup_size(64)
fn cs_main(@builtin(global_invocation_id) id: vec3<u32>) {{
    if (id.x >= arrayLength(&inputs)) {{ return; }}
    let f = inputs[id.x];
    outputs[id.x] = vec4<f32>({function}(f.x, f.y, f.z), 0.0, 0.0, 0.0);
}}",
        common = wgsl::COMMON,
        fresnel = wgsl::FRESNEL,
    )
}

/// [`shader`] made to count what `function` executes per evaluation
/// (lucent-gpu's `instrument_wgsl`): it writes `(alu, fetches)` instead.
fn cost_shader(function: &str) -> Result<String, String> {
    let result = format!("outputs[id.x] = vec4<f32>({function}(f.x, f.y, f.z), 0.0, 0.0, 0.0);");
    if !shader(function).contains(&result) {
        return Err(format!("the fresnel sweep's shader no longer writes `{result}`; update cost_shader"));
    }
    let source = shader(function)
        .replace(
            "@group(0) @binding(0)",
            "var<private> lucent_alu_ops: u32;\nvar<private> lucent_fetches: u32;\n@group(0) @binding(0)",
        )
        .replace(
            &result,
            &format!(
                "let r = {function}(f.x, f.y, f.z);\n    outputs[id.x] = vec4<f32>(f32(lucent_alu_ops), f32(lucent_fetches), r, 0.0);"
            ),
        );
    lucent_gpu::instrument_wgsl(&source).map_err(|e| e.to_string())
}

/// The mean operations per evaluation of `function` over `inputs`.
pub fn ops(ctx: &GpuContext, function: &str, inputs: &[Input]) -> Result<lucent_eval::Ops, String> {
    let probe = WgslProbe::new(ctx, &format!("fresnel cost: {function}"), &cost_shader(function)?, inputs, None)
        .map_err(|e| e.to_string())?;
    let out = probe.run(ctx, None).map_err(|e| e.to_string())?;
    let n = out.len().max(1) as f64;
    let (alu, fetches) = out.iter().fold((0.0, 0.0), |(a, f), o| (a + f64::from(o[0]), f + f64::from(o[1])));
    Ok(lucent_eval::Ops { alu: alu / n, fetches: fetches / n, invocations: None })
}

/// Largest and mean absolute difference of `f` from the exact reflectance
/// over `inputs`, and the (angle in degrees, eta_i, eta_t) of the largest.
pub fn error_of(inputs: &[Input], f: impl Fn(f64, f64, f64) -> f64) -> (f64, f64, (f64, f64, f64)) {
    let (mut max, mut sum, mut at) = (0.0f64, 0.0, (0.0, 0.0, 0.0));
    for i in inputs {
        let (c, a, b) = (f64::from(i[0]), f64::from(i[1]), f64::from(i[2]));
        let e = (f(c, a, b) - fresnel_dielectric(c, a, b)).abs();
        sum += e;
        if e > max {
            max = e;
            at = (c.clamp(-1.0, 1.0).acos().to_degrees(), a, b);
        }
    }
    (max, sum / inputs.len() as f64, at)
}

/// `fresnel`: Schlick's max and mean error, the naive Schlick's max error,
/// and the exact formula's f32 error on the GPU, against the GPU time of a
/// compute pass evaluating each on the 940k inputs.
pub fn run(ctx: &GpuContext) -> Result<Sweep, String> {
    let err = |e: lucent_gpu::GpuError| e.to_string();
    let inputs = grid();
    let functions = ["fresnel_dielectric", "fresnel_schlick", "schlick_naive"];
    let probes = functions
        .iter()
        .map(|f| WgslProbe::new(ctx, &format!("fresnel sweep: {f}"), &shader(f), &inputs, None).map_err(err))
        .collect::<Result<Vec<_>, _>>()?;
    let exact_gpu = probes[0].run(ctx, None).map_err(err)?;
    let times = interleaved_times(probes.len(), |i| {
        let mut runs = Vec::with_capacity(RUNS);
        for _ in 0..RUNS {
            runs.push(probes[i].time_dispatch(ctx).map_err(err)?.as_secs_f64() * 1e3);
        }
        lucent_eval::median_after_warmup(&runs, 1).ok_or_else(|| "no finite time".to_string())
    })?;
    let (f32_max, f32_mean) = {
        let (mut max, mut sum) = (0.0f64, 0.0);
        for (i, g) in inputs.iter().zip(&exact_gpu) {
            let e = (f64::from(g[0]) - fresnel_dielectric(f64::from(i[0]), f64::from(i[1]), f64::from(i[2]))).abs();
            max = max.max(e);
            sum += e;
        }
        (max, sum / inputs.len() as f64)
    };
    let half = inputs.len() / 2;
    let (outside, inside) = inputs.split_at(half);
    let (s_max, s_mean, s_at) = error_of(&inputs, fresnel_schlick);
    let (out_max, out_mean, out_at) = error_of(outside, fresnel_schlick);
    let (in_max, in_mean, in_at) = error_of(inside, fresnel_schlick);
    let (naive_max, naive_mean, naive_at) = error_of(inside, schlick_naive);

    let mut sweep = Sweep::new(
        "fresnel",
        "Fresnel: Schlick vs exact, n 1.0-2.5, both sides",
        "largest |R - exact| over the grid",
        "dispatch wall time, 1.08M inputs",
    );
    let at = |a: (f64, f64, f64)| format!("{:.2} deg, {:.3} -> {:.3}", a.0, a.1, a.2);
    sweep.push(
        "exact in f32 on the GPU",
        &[("function", "fresnel_dielectric".into()), ("mean", format!("{f32_mean:.3e}"))],
        times[0],
        f32_max,
    );
    sweep.set_last_ops(ops(ctx, functions[0], &inputs)?);
    sweep.push(
        "Schlick",
        &[
            ("function", "fresnel_schlick".into()),
            ("mean", format!("{s_mean:.5}")),
            ("at", at(s_at)),
            ("outside_max", format!("{out_max:.4} at {}", at(out_at))),
            ("inside_max", format!("{in_max:.4} at {}", at(in_at))),
            ("outside_mean", format!("{out_mean:.5}")),
            ("inside_mean", format!("{in_mean:.5}")),
        ],
        times[1],
        s_max,
    );
    sweep.set_last_ops(ops(ctx, functions[1], &inputs)?);
    sweep.push(
        "naive Schlick inside",
        &[("function", "schlick_naive".into()), ("at", at(naive_at)), ("inside_mean", format!("{naive_mean:.4}"))],
        times[2],
        naive_max,
    );
    sweep.set_last_ops(ops(ctx, functions[2], &inputs)?);
    Ok(sweep)
}

/// Schlick's error at each index of the knob's range (every 0.01), from
/// outside, over every angle of the grid: its worst and its mean, one line
/// each. The exact formula has no error here (it is the reference).
pub fn index_series() -> Vec<(String, Vec<(f64, f64)>)> {
    let angles = (90.0 / ANGLE_STEP_DEG).round() as usize;
    let steps = ((MAX_INDEX - MIN_INDEX) / 0.01).round() as usize;
    let (mut worst, mut mean) = (Vec::new(), Vec::new());
    for k in 0..=steps {
        let n = MIN_INDEX + k as f64 * 0.01;
        let errors: Vec<f64> = (0..=angles)
            .map(|a| {
                let c = (a as f64 * ANGLE_STEP_DEG).to_radians().cos().max(0.0);
                (fresnel_schlick(c, 1.0, n) - fresnel_dielectric(c, 1.0, n)).abs()
            })
            .collect();
        worst.push((n, errors.iter().copied().fold(0.0, f64::max)));
        mean.push((n, errors.iter().sum::<f64>() / errors.len() as f64));
    }
    vec![("Schlick, worst over 0-90 degrees".into(), worst), ("Schlick, mean over 0-90 degrees".into(), mean)]
}

/// `fresnel-index`: [`index_series`] as a chart.
pub fn run_index() -> Result<crate::SeriesChart, String> {
    Ok(crate::SeriesChart {
        name: "fresnel-index".into(),
        title: "Fresnel: Schlick against the exact reflectance, air into the medium".into(),
        x_label: "index of refraction n (the fresnel demo's ior knob)".into(),
        y_label: "|R_Schlick - R_exact| over 0-90 degrees".into(),
        series: index_series(),
        log_y: true,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_grid_covers_both_sides_and_every_angle() {
        let g = grid();
        assert_eq!(g.len(), 2 * 1801 * 301);
        assert_eq!(g[0], [1.0, 1.0, 1.0, 0.0]);
        assert!(g[1800][0].abs() < 1e-6, "the last angle is 90 degrees");
        assert_eq!((g[g.len() - 1][1], g[g.len() - 1][2]), (2.5, 1.0));
    }

    #[test]
    fn schlick_errors_have_the_documented_size() {
        // Outside, n = 1.33 near 85 degrees: Schlick's known error, about 0.06.
        let c = 85f64.to_radians().cos();
        let e = (fresnel_schlick(c, 1.0, 1.33) - fresnel_dielectric(c, 1.0, 1.33)).abs();
        assert!((0.03..0.08).contains(&e), "{e}");
        // Inside, beyond the critical angle, both reflect totally; the
        // naive form does not.
        let c = 60f64.to_radians().cos();
        assert_eq!(fresnel_schlick(c, 1.5, 1.0), 1.0);
        assert!(schlick_naive(c, 1.5, 1.0) < 0.1);
    }
}
