//! No pipeline and no shader module is made per frame: every demo's frames
//! after the first make none (lucent-gpu counts each creation,
//! `GpuContext::made`). A driver compiles each one it is given; made per
//! pass, reflection spent about 300 ms a cube face with Mesa's shader cache
//! cold. Each demo gets a context of its own, so its counts are its own.

use lucent_demos::*;
use lucent_gpu::{AdapterRequest, GpuContext, MadeCounts};

/// What `D`'s second frame made, and what its frames 3 to 12 made.
fn made<D: Demo>(sets: &[&str]) -> (MadeCounts, MadeCounts) {
    let ctx = GpuContext::headless(&AdapterRequest::from_env().unwrap()).unwrap_or_else(|e| panic!("needs a GPU: {e}"));
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let knobs = knobs_for::<D>(&sets).unwrap();
    let (mut after_first, mut after_second) = (MadeCounts::default(), MadeCounts::default());
    render_frames::<D>(&ctx, &knobs, (64, 64), 12, |i, _| {
        match i {
            0 => after_first = ctx.made(),
            1 => after_second = ctx.made(),
            _ => {}
        }
        Ok(())
    })
    .unwrap();
    let last = ctx.made();
    let minus = |a: MadeCounts, b: MadeCounts| MadeCounts {
        render_pipelines: a.render_pipelines - b.render_pipelines,
        compute_pipelines: a.compute_pipelines - b.compute_pipelines,
        shader_modules: a.shader_modules - b.shader_modules,
    };
    assert!(
        after_first.render_pipelines + after_first.compute_pipelines > 0,
        "{}: the first frame made its pipelines",
        D::NAME
    );
    (minus(after_second, after_first), minus(last, after_second))
}

macro_rules! nothing_made_per_frame {
    ($($test:ident: $demo:ty $(, $set:literal)*;)*) => {$(
        #[test]
        #[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
        fn $test() {
            let (second, rest) = made::<$demo>(&[$($set),*]);
            // The second frame may still settle (a persistent result's first
            // redraw); the ten after it make nothing.
            assert_eq!(rest, MadeCounts::default(), "{} made these over frames 3 to 12 (the second made {second:?})", <$demo>::NAME);
        }
    )*};
}

nothing_made_per_frame! {
    depthoffield: DepthOfFieldDemo;
    depthoffield_original: DepthOfFieldDemo, "method=original";
    depthoffield_accumulation: DepthOfFieldDemo, "method=accumulation";
    diffuse: Diffuse;
    dynamicao: DynamicAo;
    dynamicao_gtao: DynamicAo, "method=gtao";
    envmap: EnvMap;
    fresnel: Fresnel;
    glsldispersion: GlslDispersion;
    glslthinfilm: GlslThinFilm;
    hlslanis: HlslAnis;
    hwshadowmap: HwShadowMap;
    hwshadowmap_pcss: HwShadowMap, "filter=pcss";
    material: MaterialChart;
    normalmap: NormalMap;
    pbuffertotexture: PbufferToTexture;
    projector: ProjectorDemo;
    reflection: Reflection;
    separatespecular: SeparateSpecular;
    shiny: Shiny;
    texture: TextureDemo;
    // Multisampled: the attachments come from the pool, the pipelines are
    // made once for the count.
    diffuse_msaa: Diffuse, "msaa=4";
    reflection_msaa: Reflection, "msaa=4";
    hwshadowmap_msaa: HwShadowMap, "msaa=4";
    pbuffertotexture_msaa: PbufferToTexture, "msaa=4";
    depthoffield_msaa: DepthOfFieldDemo, "msaa=4";
    depthoffield_accumulation_msaa: DepthOfFieldDemo, "method=accumulation", "msaa=4";
}
