//! Where the AO methods fail, on the `dynamicao` scene against
//! lucent-reference's traced AO (1024 rays per pixel, the same maximum
//! distance): Bunnell's second pass, which should undo the first pass's
//! double shadowing, makes this scene worse, and says why; GTAO darkens the
//! floor behind silhouettes (screen-space haloes), where the discs do not.

use lucent_charts::sweeps::ao;
use lucent_lecture::AoFrame;
use std::sync::OnceLock;

const SIZE: u32 = 128;

fn sets(s: &[&str]) -> Vec<String> {
    s.iter().map(|s| s.to_string()).chain(["animate=false".to_string()]).collect()
}

fn ctx() -> &'static lucent_gpu::GpuContext {
    static CTX: OnceLock<lucent_gpu::GpuContext> = OnceLock::new();
    CTX.get_or_init(|| {
        lucent_gpu::GpuContext::headless(&lucent_gpu::AdapterRequest::from_env().unwrap())
            .unwrap_or_else(|e| panic!("needs a GPU adapter: {e}"))
    })
}

fn reference() -> &'static [f32] {
    static REFERENCE: OnceLock<Vec<f32>> = OnceLock::new();
    REFERENCE.get_or_init(|| ao::reference(&sets(&[]), SIZE, ao::REFERENCE_RAYS).unwrap())
}

fn mean_error(sets_: &[&str]) -> f64 {
    ao::error(&ao::gpu(ctx(), &sets(sets_), SIZE).unwrap(), reference(), SIZE).unwrap().0
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn bunnells_second_pass_does_not_help_a_scene_of_objects_over_a_floor() {
    let e: Vec<f64> = (1..=3).map(|p| mean_error(&["method=disc", &format!("passes={p}")])).collect();
    eprintln!("disc mean |AO error| by passes 1, 2, 3: {e:.4?}");
    // The first pass is close to the truth (0.0087 measured; the
    // reference's own noise at 1024 rays is about 0.002): one object seldom
    // hides another here.
    assert!(e[0] < 0.02, "{e:?}");
    // The second is worse, not better: the torus's underside and the
    // sphere's lower half are shadowed by the floor, so the second pass
    // counts them as weak occluders of that same floor, and the floor under
    // them brightens. It discounts an occluder for shadow it casts on the
    // receiver itself (lucent-ao's thin-plate test shows it in isolation);
    // the double shadowing it corrects needs occluders stacked above one
    // another. The third pass swings back between the two.
    assert!(e[1] > 1.5 * e[0], "{e:?}");
    assert!(e[0] < e[2] && e[2] < e[1], "{e:?}");
}

/// The floor pixels just behind a silhouette: within 4 pixels of a pixel
/// more than 10% nearer (in wgpu depth, which grows with distance).
fn behind_silhouettes(frame: &AoFrame) -> Vec<bool> {
    let n = SIZE as i32;
    (0..n * n)
        .map(|i| {
            let (x, y) = (i % n, i / n);
            let d = frame.depth[i as usize];
            frame.surface[i as usize]
                && (-4..=4).any(|dy| {
                    (-4..=4).any(|dx| {
                        let (qx, qy) = (x + dx, y + dy);
                        (0..n).contains(&qx) && (0..n).contains(&qy) && {
                            let q = frame.depth[(qy * n + qx) as usize];
                            (1.0 - q) > 1.1 * (1.0 - d)
                        }
                    })
                })
        })
        .collect()
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn screen_space_ao_darkens_the_floor_behind_silhouettes() {
    let signed = |method: &[&str]| {
        let frame = ao::gpu(ctx(), &sets(method), SIZE).unwrap();
        let band = behind_silhouettes(&frame);
        let (sum, count) = frame
            .ao
            .iter()
            .zip(reference())
            .zip(&band)
            .filter(|(_, b)| **b)
            .fold((0.0, 0), |(s, n), ((a, r), _)| (s + f64::from(a - r), n + 1));
        (sum / f64::from(count), count)
    };
    let (gtao, count) = signed(&["method=gtao", "slices=8", "steps=16"]);
    let (disc, _) = signed(&["method=disc", "passes=1"]);
    eprintln!("{count} pixels behind silhouettes: mean signed AO error, GTAO 8x16 {gtao:.4}, disc 1 pass {disc:.4}");
    assert!(count > 200, "{count}");
    // GTAO takes the nearer surface for a solid of infinite thickness: the
    // floor behind the torus's rim sees a horizon that the traced rays pass
    // under. The discs know the torus's far side.
    assert!(gtao < -0.02 && gtao < disc - 0.015, "GTAO {gtao}, disc {disc}");
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn the_vertices_ao_interpolated_is_as_good_as_a_gather_per_pixel_until_the_mesh_is_coarse() {
    let pixel = mean_error(&["method=disc", "passes=1"]);
    let vertex = mean_error(&["method=disc", "passes=1", "ao_at=vertex"]);
    let coarse = mean_error(&["method=disc", "passes=1", "ao_at=vertex", "detail=1"]);
    eprintln!("disc 1 pass: per pixel {pixel:.4}, per vertex {vertex:.4}, per vertex at detail 1 {coarse:.4}");
    // At 3.2k elements (floor cells 7.5 cm, against a 0.5 m maximum
    // distance) the AO varies slowly enough across a triangle.
    assert!((vertex - pixel).abs() < 0.003, "pixel {pixel}, vertex {vertex}");
    assert!(coarse > vertex, "coarse {coarse}, vertex {vertex}");
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn two_runs_of_the_timing_agree_within_their_intervals() {
    // The ao sweep's timing, run twice on three of its settings at 128x128:
    // each setting's two intervals must overlap, and the settings that
    // differ by 3x must still separate.
    let all = ao::settings();
    let pick: Vec<(String, Vec<String>)> = ["no AO", "disc 1 pass per vertex", "gtao 8x16"]
        .iter()
        .map(|l| all.iter().find(|(label, _)| label == l).unwrap().clone())
        .collect();
    // The two runs take their rounds in turn (after one round to warm up
    // the pipelines), so a change in the machine's load between them lands
    // on both instead of separating them.
    ao::frame_times(ctx(), &pick, SIZE, 1).unwrap();
    let (mut a, mut b) = (vec![Vec::new(); pick.len()], vec![Vec::new(); pick.len()]);
    for _ in 0..lucent_charts::sweeps::INTERVAL_ROUNDS {
        for run in [&mut a, &mut b] {
            for (samples, t) in run.iter_mut().zip(ao::frame_times(ctx(), &pick, SIZE, 1).unwrap()) {
                samples.push(t.median);
            }
        }
    }
    let intervals = |run: &[Vec<f64>]| -> Vec<lucent_eval::Interval> {
        run.iter().map(|s| lucent_eval::median_interval(s).expect("finite times")).collect()
    };
    let (first, second) = (intervals(&a), intervals(&b));
    for ((label, _), (a, b)) in pick.iter().zip(first.iter().zip(&second)) {
        eprintln!(
            "{label}: {:.2} [{:.2}, {:.2}] then {:.2} [{:.2}, {:.2}] ms",
            a.median, a.lo, a.hi, b.median, b.lo, b.hi
        );
        assert!(!a.separated(b), "{label}: the two runs disagree beyond their intervals");
    }
    assert!(first[0].separated(&first[2]) && second[0].separated(&second[2]), "no AO and GTAO 8x16 tie");
}
