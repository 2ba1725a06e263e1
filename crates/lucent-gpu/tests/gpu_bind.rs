//! `lucent_gpu::bind` numbers a list from its first binding: a group made
//! from binding 3 fits a layout made from binding 3, and one made from 0
//! does not (wgpu's validation is the judge).

mod common;

use common::ctx;
use lucent_gpu::{bind, wgpu};

fn buffer(label: &str, usage: wgpu::BufferUsages) -> wgpu::Buffer {
    ctx().device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size: 16,
        usage,
        mapped_at_creation: false,
    })
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_groups_and_layouts_number_their_lists_from_the_first_binding() {
    let ctx = ctx();
    let stages = wgpu::ShaderStages::COMPUTE;
    let types = [bind::storage(false), bind::UNIFORM];
    let (data, params) =
        (buffer("bind data", wgpu::BufferUsages::STORAGE), buffer("bind params", wgpu::BufferUsages::UNIFORM));
    let resources = [data.as_entire_binding(), params.as_entire_binding()];

    let layout = ctx.checked("a layout from 0", |device| bind::layout(device, "from 0", stages, &types));
    let layout = layout.unwrap_or_else(|e| panic!("{e}"));
    ctx.checked("a group from 0", |device| bind::group(device, "from 0", &layout, &resources))
        .unwrap_or_else(|e| panic!("{e}"));

    let layout = ctx.checked("a layout from 3", |device| bind::layout_from(device, "from 3", stages, 3, &types));
    let layout = layout.unwrap_or_else(|e| panic!("{e}"));
    ctx.checked("a group from 3", |device| bind::group_from(device, "from 3", &layout, 3, &resources))
        .unwrap_or_else(|e| panic!("{e}"));
    let wrong = ctx.checked("a group from 0 for a layout from 3", |device| {
        bind::group(device, "from 0", &layout, &resources);
    });
    assert!(wrong.is_err(), "bindings 0 and 1 were accepted where the layout has 3 and 4");
}
