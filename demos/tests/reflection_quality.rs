//! The reflection's update rate as a quality knob: in a moving room a cube
//! map redrawn every Nth frame is judged frame by frame against the room
//! traced at each, and in a still room it never goes stale.

use lucent_demos::{Demo, REFLECTION_FRAMES, Reflection, knobs_for, reflection_frame_errors, traced_reflection_at};

mod common;

const SIZE: u32 = 128;

fn errors(sets: &[&str], traced: &[(image::RgbaImage, Vec<bool>)]) -> Vec<f64> {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let knobs = knobs_for::<Reflection>(&sets).unwrap_or_else(|e| panic!("{e}"));
    reflection_frame_errors(common::ctx(), &knobs, traced).unwrap_or_else(|e| panic!("{e}"))
}

fn traced(animate: &str) -> Vec<(image::RgbaImage, Vec<bool>)> {
    let knobs = knobs_for::<Reflection>(&[animate.to_string()]).unwrap();
    (0..u64::from(REFLECTION_FRAMES)).map(|k| traced_reflection_at(&knobs, SIZE, k).unwrap()).collect()
}

/// Updating every 4th frame, frames 0 and 4 draw a fresh cube and match
/// the every-frame update exactly against the traced room; frames 1 to 3
/// see frame 0's cube while the room has moved, and differ. In a still
/// room every update rate shows the same.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_cube_goes_stale_between_updates_only_where_the_room_moves() {
    let moving = traced("animate=true");
    let face = ["face_size=128", "parallax=box", "animate=true"];
    let fresh = errors(&[&face[..], &["update=every-frame"]].concat(), &moving);
    let nth = errors(&[&face[..], &["update=every-n", "update_every=4"]].concat(), &moving);
    eprintln!("moving room, 128 box, per frame: every frame {fresh:.4?}, every 4th {nth:.4?}");
    assert_eq!((fresh[0], fresh[4]), (nth[0], nth[4]), "a fresh cube is the same cube");
    for k in [1, 2, 3, 5, 6, 7] {
        assert!((fresh[k] - nth[k]).abs() > 1e-3, "frame {k}: a stale cube shows what a fresh one shows");
    }
    let still = traced("animate=false");
    let [a, b] = ["update=every-frame", "update=every-n"]
        .map(|u| errors(&["face_size=128", "parallax=box", "animate=false", u, "update_every=8"], &still));
    assert_eq!(a, b, "a still room's cube is never stale");
}

/// A moving room sweeps the update rate; a still one does not.
#[test]
fn the_update_rate_is_swept_only_in_a_moving_room() {
    let space =
        |animate: &str| Reflection::quality_space(&knobs_for::<Reflection>(&[animate.into()]).unwrap()).unwrap();
    let (moving, still) = (space("animate=true"), space("animate=false"));
    let with_rate = |s: &lucent_demos::QualitySpace| {
        s.candidates.iter().filter(|c| c.iter().any(|k| k.starts_with("update"))).count()
    };
    assert_eq!((moving.candidates.len(), with_rate(&moving)), (64, 64));
    assert_eq!((still.candidates.len(), with_rate(&still)), (24, 0));
    assert!(moving.candidates.iter().any(|c| c.contains(&"update_every=8".to_string())));
}
