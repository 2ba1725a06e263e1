//! Depth of field at a depth edge: the red sphere in focus in front of a
//! blurred floor and sky. How far from the sphere's silhouette the demo's
//! image differs visibly from lucent-reference's traced thin lens is the
//! halo; the gather keeps it within three pixels (2.2 measured), the
//! original's blurred copy smears the sphere's red 19 pixels over the
//! background.

use lucent_charts::sweeps::dof::{SIZE, reference};
use lucent_gpu::{AdapterRequest, GpuContext};
use lucent_lecture::{Demo, DepthOfFieldDemo, knobs_for, render_float, render_image};
use std::sync::OnceLock;

fn ctx() -> &'static GpuContext {
    static CTX: OnceLock<GpuContext> = OnceLock::new();
    CTX.get_or_init(|| {
        GpuContext::headless(&AdapterRequest::from_env().unwrap())
            .unwrap_or_else(|e| panic!("needs a GPU adapter: {e}"))
    })
}

fn sets(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| s.to_string()).collect()
}

/// The widest halo: the largest distance, in pixels, from a pixel of the
/// sharp red sphere to a background pixel redder than the reference's by
/// more than 12 steps (red minus the mean of green and blue), within 20
/// pixels of the sphere.
fn halo(method: &str, reference: &image::RgbaImage, sphere: &[(i32, i32)], background: &[bool]) -> f32 {
    let s = sets(&["focus_distance=0.75", "f_stop=2", &format!("method={method}"), "samples=64"]);
    let knobs = knobs_for::<DepthOfFieldDemo>(&s).unwrap();
    let gpu = render_image::<DepthOfFieldDemo>(ctx(), &knobs, (SIZE, SIZE), 1).unwrap().0;
    let mut widest = 0.0f32;
    for y in 0..SIZE as i32 {
        for x in 0..SIZE as i32 {
            if !background[(y * SIZE as i32 + x) as usize] {
                continue;
            }
            let (a, b) = (gpu.get_pixel(x as u32, y as u32), reference.get_pixel(x as u32, y as u32));
            // The sphere is red: a halo is red light where the traced lens
            // has none (other objects' edges differ too, but not in red).
            let red = |p: &image::Rgba<u8>| f32::from(p[0]) - 0.5 * (f32::from(p[1]) + f32::from(p[2]));
            if red(a) - red(b) <= 12.0 {
                continue;
            }
            let d = sphere
                .iter()
                .map(|&(sx, sy)| (((sx - x).pow(2) + (sy - y).pow(2)) as f32).sqrt())
                .fold(f32::MAX, f32::min);
            if d <= 20.0 {
                widest = widest.max(d);
            }
        }
    }
    widest
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn a_sharp_foreground_keeps_its_edge_over_a_blurred_background() {
    let base = sets(&["focus_distance=0.75", "f_stop=2"]);
    let reference = reference(&base, 256).unwrap();
    // Which pixels are the sphere (at its depth, in focus) and which are
    // the background behind it (much farther), by the demo's distance view.
    let mut view = base.clone();
    view.push("view=distance".into());
    let knobs = knobs_for::<DepthOfFieldDemo>(&view).unwrap();
    let distance = render_float::<DepthOfFieldDemo>(ctx(), &knobs, (SIZE, SIZE)).unwrap();
    let camera = DepthOfFieldDemo::initial_view().camera(1.0);
    let (near, far) = (camera.lens.near, camera.lens.far);
    let depth = |i: usize| near + distance[i * 4] * (far - near);
    let (mut sphere, mut background) = (Vec::new(), vec![false; (SIZE * SIZE) as usize]);
    for (i, behind) in background.iter_mut().enumerate() {
        let z = depth(i);
        let (x, y) = ((i as u32 % SIZE) as i32, (i as u32 / SIZE) as i32);
        if (0.6..0.9).contains(&z) && x < SIZE as i32 / 2 {
            sphere.push((x, y));
        }
        *behind = z > 1.6;
    }
    assert!(sphere.len() > 1000, "only {} sphere pixels", sphere.len());
    let gather = halo("gather", &reference, &sphere, &background);
    let original = halo("original", &reference, &sphere, &background);
    eprintln!("halo at the sphere's edge: gather {gather:.1} px, original {original:.1} px");
    // 2.2 measured: the traced edge is antialiased, the GPU's is not.
    assert!(gather <= 3.0, "the gather's halo reaches {gather} px from the sharp sphere");
    assert!(original > 4.0, "the original's halo reaches only {original} px: the measure sees no halo");
}
