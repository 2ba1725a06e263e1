//! The `hwshadowmap` demo's views as golden images, and its knobs refused
//! when out of range. Its accuracy against ray-traced visibility is tested
//! in lucent-charts (`charts/tests/shadow.rs`), beside the sweeps that
//! chart it.

mod common;

use common::golden;
use lucent_demos::{HwShadowMap, knobs_for};

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_hwshadowmap_views() {
    for (name, extra) in [
        ("hwshadowmap", &[][..]),
        ("hwshadowmap-camera", &["view=camera"]),
        ("hwshadowmap-light", &["view=light"]),
        ("hwshadowmap-depth", &["view=depth"]),
        ("hwshadowmap-visibility", &["view=visibility"]),
        ("hwshadowmap-pcss", &["filter=pcss", "bias=adaptive", "light_radius=0.3"]),
        ("hwshadowmap-slide", &["slide=checker", "filter=hardware"]),
        ("hwshadowmap-low-light-no-filter", &["elevation=15", "filter=none", "map_size=256"]),
        // VSM's light bleeding where the box's and the sphere's shadows overlap.
        ("hwshadowmap-vsm-bleeding", &["filter=vsm", "vsm_bleed=0", "elevation=35"]),
    ] {
        golden::<HwShadowMap>(name, extra);
    }
}

#[test]
fn bad_knobs_are_refused_with_the_knob_named() {
    for (set, expect) in [
        ("map_size=0", "map_size"),
        ("map_size=100000", "map_size"),
        ("filter=evsm", "filter"),
        ("bias=polygon", "bias"),
        ("elevation=-5", "elevation"),
        ("fov=180", "fov"),
    ] {
        let err = knobs_for::<HwShadowMap>(&[set.to_string()]).map(|_| ()).unwrap_err().to_string();
        assert!(err.contains(expect), "{set}: {err}");
    }
}
