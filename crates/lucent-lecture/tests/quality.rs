//! What automatic quality sweeps for each demo that has it: every
//! candidate a valid setting of the demo's knobs, none twice, and the lists
//! themselves reviewed as snapshots (a change to a sweep shows in review).

use lucent_lecture::{
    Demo, DepthOfFieldDemo, DynamicAo, GlslDispersion, GlslThinFilm, HwShadowMap, HwShadowMapKnobs, KnobChoice, Knobs,
    QualitySpace, Reflection, ShadowMapFilter, ShadowMapView, TextureDemo, knobs_for,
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

/// `msaa` joins every sweep of a demo that multisamples, each of its own
/// settings at 1 and at 4 samples a pixel, so a cheaper setting with
/// anti-aliasing competes with a costlier one without (depth of field
/// too: its blur reads a single-sample depth of its own; dynamic AO too:
/// only its present pass multisamples).
#[test]
fn msaa_joins_the_sweep_of_every_demo_that_multisamples() {
    fn counts<D: Demo>() -> (usize, usize, usize) {
        let space = D::quality_space(&knobs_for::<D>(&[]).unwrap()).unwrap();
        let at = |n: &str| space.candidates.iter().filter(|c| c.last().is_some_and(|s| s == n)).count();
        (space.candidates.len(), at("msaa=1"), at("msaa=4"))
    }
    for (name, (all, one, four)) in [
        ("hwshadowmap", counts::<HwShadowMap>()),
        ("reflection", counts::<Reflection>()),
        ("texture", counts::<TextureDemo>()),
        ("glsldispersion", counts::<GlslDispersion>()),
        ("glslthinfilm", counts::<GlslThinFilm>()),
        ("depthoffield", counts::<DepthOfFieldDemo>()),
        ("dynamicao", counts::<DynamicAo>()),
    ] {
        assert!(all > 0 && one * 2 == all && four * 2 == all, "{name}: {all} candidates, {one} at 1, {four} at 4");
    }
}

#[test]
fn demos_without_automatic_quality_say_so() {
    let knobs = knobs_for::<lucent_lecture::Diffuse>(&[]).unwrap();
    assert!(lucent_lecture::Diffuse::quality_space(&knobs).is_none());
}

/// A choice knob reads as its enum's variant, whose place in the enum is
/// the selection's place in the knob's list.
#[test]
fn a_choice_reads_as_the_variant_at_its_place_in_the_list() {
    let mut knobs = knobs_for::<HwShadowMap>(&[]).unwrap();
    let view = |k: &Knobs| k.typed::<HwShadowMapKnobs>().view;
    assert_eq!((view(&knobs), view(&knobs).name(), view(&knobs).index()), (ShadowMapView::Shadowed, "shadowed", 0));
    knobs.set("view=depth").unwrap();
    assert_eq!((view(&knobs), view(&knobs).name(), view(&knobs).index()), (ShadowMapView::Depth, "depth", 3));
    knobs.set("filter=vsm").unwrap();
    let filter = knobs.typed::<HwShadowMapKnobs>().filter;
    assert_eq!((filter, ShadowMapFilter::NAMES[filter.index()]), (ShadowMapFilter::Vsm, "vsm"));
}

/// A truth writes a knob by its typed id, not by a `name=value` string; the
/// id of a choice knob written with another enum's choices is refused as a
/// bug, not taken as the variant at that place.
#[test]
fn a_choice_is_written_by_its_typed_id() {
    let mut knobs = knobs_for::<HwShadowMap>(&[]).unwrap();
    knobs.put_choice(HwShadowMapKnobs::view, ShadowMapView::Visibility).unwrap();
    assert_eq!(knobs.typed::<HwShadowMapKnobs>().view, ShadowMapView::Visibility);
    assert!(knobs.was_set(HwShadowMapKnobs::view));
    let e = knobs.put_choice(HwShadowMapKnobs::view, ShadowMapFilter::Pcf5).unwrap_err();
    assert!(matches!(e, lucent_lecture::DemoError::Internal(_)), "{e}");
    assert_eq!(knobs.typed::<HwShadowMapKnobs>().view, ShadowMapView::Visibility, "left as it was");
}
