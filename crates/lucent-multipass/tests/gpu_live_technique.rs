//! Live shaders on the techniques' files: lucent-gpu's live-shader context
//! knows a technique crate's WGSL when it is handed the list.

use lucent_gpu::{AdapterRequest, GpuContext};
use lucent_multipass::shadow::MomentBlur;

/// A technique's file, given to a live-shader context by
/// `live_shaders_with(&wgsl_files())`, is checked in the modules that hold
/// it and says it is not a model's, whose technique is then made again.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn a_technique_file_is_checked_where_it_was_compiled() {
    let req = AdapterRequest::from_env().unwrap_or_else(|e| panic!("{e}"));
    let ctx = GpuContext::headless(&req).unwrap_or_else(|e| panic!("needs a GPU adapter: {e}"));
    let ctx = ctx.live_shaders_with(&lucent_multipass::wgsl_files());
    let live = ctx.live().unwrap();
    let _blur = MomentBlur::new(&ctx).unwrap();
    let file = live
        .files_used()
        .into_iter()
        .find(|f| f.path.ends_with("lucent-multipass/src/shadow/shadow.wgsl"))
        .expect("compiled");
    assert!(!file.model);
    let e = live.replace(file.path, &file.text.replace("fn ", "fn fn ")).unwrap_err();
    assert!(e.path.ends_with("shadow.wgsl") && e.line > 0, "{e}");
    let done = live.replace(file.path, &format!("{}\n// an edit that changes nothing\n", file.text)).unwrap();
    assert!(!done.model && !done.modules.is_empty(), "{done:?}");
    let e = live.replace("/nowhere/x.wgsl", "").unwrap_err();
    assert!(e.to_string().contains("not one of lucent's WGSL files"), "{e}");
}
