//! The CPU side of a technique's frame, timed apart through its
//! `PassTimer` (`lucent_multipass::cpu`): the disc tree's build only in
//! the frames that build it, each part inside the frame's whole recording.
//! A test binary of its own: its frames hold the GL context's turn for
//! seconds, which the short tests of `gpu_ao` beside it would wait on.

mod common;

use common::ctx;
use lucent_ao::DiscParams;
use lucent_scene::glam::{Mat4, Vec3};
use lucent_scene::{Camera, Mesh, Object, Scene};

/// A torus over a floor: the torus is what moves.
fn scene() -> Scene {
    let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 1.2, 1.5), Vec3::ZERO, 1.0));
    let floor = scene.add_mesh(Mesh::plane(1.5, 1.5, 4));
    let torus = scene.add_mesh(Mesh::torus(0.3, 0.1, 12, 6));
    scene.objects.push(Object::new(floor));
    scene.objects.push(Object { transform: Mat4::from_translation(Vec3::Y * 0.15), ..Object::new(torus) });
    scene
}

/// Two disc passes, the last per pixel, in a short reach; the AO alone
/// when `ao_only`.
fn disc_settings(ao_only: bool) -> lucent_multipass::ao::AoSettings {
    use lucent_multipass::ao::{AoMethod, AoSettings};
    AoSettings {
        method: AoMethod::Disc { passes: 2, per_vertex: false },
        params: DiscParams { opening: 1.0, max_distance: 0.6 },
        ao_only,
        background: [0.0; 3],
        detail: lucent_multipass::ao::AoDetail { drawn_px: 0.5, elements_px: 2.0 },
    }
}

/// The disc tree's CPU work is timed apart, in the frames that build it:
/// the first, and one whose torus moved; a frame whose geometry stood
/// still keeps the tree and times no build, only its preparation and the
/// graph's run (which plans the skip), each inside the whole recording.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn the_disc_tree_build_is_timed_on_the_cpu_only_in_frames_that_build_it() {
    use lucent_gpu::{PassTimer, RECORDING, RenderTarget};
    use lucent_multipass::ao::{AoFrameRecorder, TREE_BUILD};
    use lucent_multipass::cpu::{GRAPH, PREPARE};
    let c = ctx();
    let _turn = c.one_at_a_time();
    let target = RenderTarget::new(c, 64, 64).unwrap();
    let mut recorder = AoFrameRecorder::new(c, target.format()).unwrap();
    let settings = disc_settings(false);
    let mut scene = scene();
    let mut timer = PassTimer::new(c, 16);
    let mut built = Vec::new();
    for frame in 0..4 {
        if frame == 3 {
            scene.objects[1].transform *= Mat4::from_translation(Vec3::new(0.05, 0.0, 0.0));
        }
        let timed = timer
            .time_frame(c, |encoder, timer| recorder.encode(c, &scene, &settings, &target.frame(1), encoder, timer))
            .unwrap();
        let ms = |name: &str| timed.cpu.iter().find(|(n, _)| *n == name).map(|(_, ms)| *ms);
        assert_eq!(timed.cpu[0].0, RECORDING, "frame {frame}: {:?}", timed.cpu);
        let (whole, prepare, graph) = (ms(RECORDING).unwrap(), ms(PREPARE).unwrap(), ms(GRAPH).unwrap());
        let tree = ms(TREE_BUILD);
        let parts = prepare + graph + tree.unwrap_or(0.0);
        assert!(parts <= whole && parts > 0.0, "frame {frame}: parts {parts} ms of {whole} ms: {:?}", timed.cpu);
        assert_eq!(tree.is_some(), recorder.rebuilt_last, "frame {frame}: {:?}", timed.cpu);
        built.push(tree.is_some());
    }
    assert_eq!(built, [true, false, false, true]);
}

/// A frame in which only the torus moved writes only the torus's part of
/// the tree (and the node above both objects) into the buffers the frames
/// before filled, and draws what a recorder that uploads the whole tree
/// at once draws: the ranges land where the walk reads them.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn a_frame_that_writes_only_what_moved_draws_what_a_whole_upload_draws() {
    use lucent_gpu::{PassTimer, RenderTarget};
    use lucent_multipass::ao::AoFrameRecorder;
    let c = ctx();
    let _turn = c.one_at_a_time();
    let target = RenderTarget::new(c, 48, 48).unwrap();
    let settings = disc_settings(true);
    let mut timer = PassTimer::new(c, 16);
    let mut frame = |recorder: &mut AoFrameRecorder, scene: &Scene| {
        let mut encoder = c.device.create_command_encoder(&Default::default());
        recorder.encode(c, scene, &settings, &target.frame(1), &mut encoder, &mut timer).unwrap();
        c.queue.submit([encoder.finish()]);
        recorder.read_ao(c, &settings.method).unwrap()
    };
    // A floor finer than the torus, so that the torus is the lesser part.
    let mut scene = scene();
    scene.objects[0].mesh = scene.add_mesh(Mesh::plane(1.5, 1.5, 16));
    let mut moving = AoFrameRecorder::new(c, target.format()).unwrap();
    let first = frame(&mut moving, &scene);
    let whole = moving.tree_bytes_last;
    for step in 1..4 {
        scene.objects[1].transform = Mat4::from_translation(Vec3::new(0.03 * step as f32, 0.15, 0.0));
        let moved = frame(&mut moving, &scene);
        assert_eq!((moving.tree_builds, moving.placed_last), (2, 1), "step {step}: the torus placed, nothing built");
        assert!(moving.tree_bytes_last * 2 < whole, "step {step}: {} of {whole} bytes written", moving.tree_bytes_last);
        let fresh = frame(&mut AoFrameRecorder::new(c, target.format()).unwrap(), &scene);
        assert_eq!(moved, fresh, "step {step}: the patched tree draws otherwise than the whole one");
        assert_ne!(moved, first, "step {step}: the torus's move shows");
    }
}

/// What the element passes leave for later passes is kept while nothing
/// it depends on changes: a still frame skips them and draws what the
/// frame that ran them drew, bit for bit; a new opening, a new pass count,
/// the other final step or a moved torus runs them again, and each of
/// those frames draws what a new recorder draws from nothing.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn the_element_passes_are_kept_while_the_geometry_and_their_settings_stand_still() {
    use lucent_gpu::{PassTimer, RenderTarget};
    use lucent_graph::PassStatus;
    use lucent_multipass::ao::{AoFrameRecorder, AoMethod, AoSettings};
    let c = ctx();
    let _turn = c.one_at_a_time();
    let target = RenderTarget::new(c, 48, 48).unwrap();
    let mut timer = PassTimer::new(c, 16);
    let mut frame = |recorder: &mut AoFrameRecorder, scene: &Scene, settings: &AoSettings| {
        let mut encoder = c.device.create_command_encoder(&Default::default());
        recorder.encode(c, scene, settings, &target.frame(1), &mut encoder, &mut timer).unwrap();
        c.queue.submit([encoder.finish()]);
        let states = recorder.pass_states(&settings.method);
        let elements = states.iter().find(|p| p.name == "elements").map(|p| p.status);
        (recorder.read_ao(c, &settings.method).unwrap(), elements)
    };
    let per_pixel = disc_settings(true);
    let opened = AoSettings { params: DiscParams { opening: 0.0, ..per_pixel.params }, ..per_pixel };
    let three = AoSettings { method: AoMethod::Disc { passes: 3, per_vertex: false }, ..per_pixel };
    let per_vertex = AoSettings { method: AoMethod::Disc { passes: 2, per_vertex: true }, ..per_pixel };
    let mut scene = scene();
    let mut recorder = AoFrameRecorder::new(c, target.format()).unwrap();
    let mut last = None;
    let (run, kept) = (Some(PassStatus::Run), Some(PassStatus::UpToDate));
    for (step, settings, moved, status) in [
        ("first", per_pixel, false, run),
        ("still", per_pixel, false, kept),
        ("still again", per_pixel, false, kept),
        ("opening 0", opened, false, run),
        ("opening 0, still", opened, false, kept),
        ("three passes", three, false, run),
        ("back to two", per_pixel, false, run),
        ("per vertex", per_vertex, false, run),
        ("per vertex, still", per_vertex, false, kept),
        ("the torus moved", per_vertex, true, run),
        ("per pixel after the move", per_pixel, false, run),
        ("per pixel, still", per_pixel, false, kept),
    ] {
        if moved {
            scene.objects[1].transform *= Mat4::from_translation(Vec3::new(0.05, 0.0, 0.0));
        }
        let (ao, elements) = frame(&mut recorder, &scene, &settings);
        assert_eq!(elements, status, "{step}: the elements pass");
        if status == kept {
            assert_eq!(Some(&ao), last.as_ref(), "{step}: a kept frame draws what the frame before drew");
        } else {
            let fresh = frame(&mut AoFrameRecorder::new(c, target.format()).unwrap(), &scene, &settings).0;
            assert_eq!(ao, fresh, "{step}: a frame that ran the element passes again draws what a new recorder draws");
        }
        last = Some(ao);
    }
}
