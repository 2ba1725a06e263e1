//! What automatic quality sweeps for each demo that has it: every
//! candidate a valid setting of the demo's knobs, none twice, and the lists
//! themselves reviewed as snapshots (a change to a sweep shows in review).

use lucent_lecture::{
    Demo, DepthOfFieldDemo, DynamicAo, GlslDispersion, GlslThinFilm, HwShadowMap, Knobs, QualitySpace, Reflection,
    TextureDemo, knobs_for,
};
use std::fmt::Write;

fn listing<D: Demo>(sets: &[&str]) -> String {
    let base = knobs_for::<D>(&sets.iter().map(|s| s.to_string()).collect::<Vec<_>>()).unwrap();
    let space: QualitySpace = D::quality_space(&base).expect("the demo has automatic quality");
    let mut seen = std::collections::HashSet::new();
    let mut out = format!("{} ({}): {}\n", D::NAME, sets.join(" "), space.error);
    for c in &space.candidates {
        assert!(seen.insert(c.clone()), "{}: {c:?} twice", D::NAME);
        let mut k: Knobs = base.clone();
        for s in c {
            k.set(s).unwrap_or_else(|e| panic!("{}: {s}: {e}", D::NAME));
        }
        writeln!(out, "  {}", c.join(" ")).unwrap();
    }
    out
}

#[test]
fn every_quality_sweep_is_a_list_of_valid_distinct_settings() {
    let all = [
        listing::<HwShadowMap>(&[]),
        listing::<Reflection>(&["animate=true"]),
        listing::<Reflection>(&["animate=false"]),
        listing::<DynamicAo>(&[]),
        listing::<DepthOfFieldDemo>(&[]),
        listing::<TextureDemo>(&[]),
        listing::<GlslDispersion>(&[]),
        listing::<GlslThinFilm>(&[]),
    ];
    insta::assert_snapshot!(all.join("\n"));
}

#[test]
fn demos_without_automatic_quality_say_so() {
    let knobs = knobs_for::<lucent_lecture::Diffuse>(&[]).unwrap();
    assert!(lucent_lecture::Diffuse::quality_space(&knobs).is_none());
}

#[test]
fn a_choice_index_is_the_selection_position_in_its_list() {
    let mut knobs = knobs_for::<HwShadowMap>(&[]).unwrap();
    assert_eq!((knobs.choice("view"), knobs.choice_index("view")), ("shadowed", 0));
    knobs.set("view=depth").unwrap();
    assert_eq!((knobs.choice("view"), knobs.choice_index("view")), ("depth", 3));
    knobs.set("filter=vsm").unwrap();
    assert_eq!(
        <lucent_lecture::ShadowMapFilter as lucent_lecture::KnobChoice>::NAMES[knobs.choice_index("filter")],
        "vsm"
    );
}
