//! The one place where measurement reaches the passes: every pipeline site
//! builds its shader module, its layouts and its extra group through these
//! functions, and binds the extra group through them when it records.
//!
//! With the `measure` feature, a context made with
//! `GpuContext::count_operations` counts what every pass executes (see
//! [`crate::measure`]), and these functions build the counted module and
//! bind its totals. Without it the counter's type has no values, so every
//! function here is the plain thing (the module as written, the layouts
//! given, no extra group) and the counting code is not compiled at all.

use crate::{GpuContext, GpuError};
use std::sync::Arc;

#[cfg(feature = "measure")]
pub(crate) use crate::measure::{FrameCounter, Slots};

/// Without the `measure` feature there is no counter: a type with no
/// values, so `GpuContext::counter` is always `None` and the branches that
/// would use one are dead code the compiler removes.
#[cfg(not(feature = "measure"))]
pub(crate) enum FrameCounter {}

/// Without the `measure` feature, no pass's work is attributed anywhere.
#[cfg(not(feature = "measure"))]
pub(crate) enum Slots {}

#[cfg(not(feature = "measure"))]
impl FrameCounter {
    pub(crate) fn slots(&self) -> Arc<Slots> {
        match *self {}
    }
    fn layout(&self) -> &wgpu::BindGroupLayout {
        match *self {}
    }
    fn group(&self) -> &wgpu::BindGroup {
        match *self {}
    }
    fn buffer(&self) -> &wgpu::Buffer {
        match *self {}
    }
    fn offset(&self) -> u32 {
        match *self {}
    }
    fn count(&self, _: &GpuContext, _: &str, _: u32) -> Result<String, GpuError> {
        match *self {}
    }
}

#[cfg(not(feature = "measure"))]
impl Slots {
    pub(crate) fn enter(&self, _: &'static str) {
        match *self {}
    }
    fn offset(&self) -> u32 {
        match *self {}
    }
}

/// The totals' bind group as a pass's owner keeps it, binding the slot of
/// the pass being recorded. Only a counting context makes one.
pub struct CounterGroup {
    group: wgpu::BindGroup,
    slots: Arc<Slots>,
}

impl CounterGroup {
    /// Binds the totals at `index` of a render pass, at the current pass's slot.
    pub fn bind(&self, pass: &mut wgpu::RenderPass<'_>, index: u32) {
        pass.set_bind_group(index, &self.group, &[self.slots.offset()]);
    }
}

/// A shader module of `source` for a pipeline whose layout has `groups`
/// bind groups: counted (its totals at group `groups`) on a counting
/// context, as it is on any other. Errors name `what`.
pub fn module(ctx: &GpuContext, what: &str, source: &str, groups: u32) -> Result<wgpu::ShaderModule, GpuError> {
    match ctx.counter() {
        Some(counter) => {
            let live = ctx.live().map(|l| l.compose(what, source));
            crate::fullscreen::raw_module(ctx, what, &counter.count(ctx, live.as_deref().unwrap_or(source), groups)?)
        }
        None => crate::fullscreen::module(ctx, what, source),
    }
}

/// `layouts` and, on a counting context, the totals' layout after them.
pub fn counted_layouts<'a>(
    ctx: &'a GpuContext,
    layouts: &[Option<&'a wgpu::BindGroupLayout>],
) -> Vec<Option<&'a wgpu::BindGroupLayout>> {
    let mut all = layouts.to_vec();
    if let Some(counter) = ctx.counter() {
        all.push(Some(counter.layout()));
    }
    all
}

/// The totals' bind group on a counting context, for a pass whose
/// pipeline [`module`] built to set after its own groups; `None` on any
/// other. Kept by the pass's owner, so encoding needs no context.
pub fn group(ctx: &GpuContext) -> Option<CounterGroup> {
    ctx.counter().map(|c| CounterGroup { group: c.group().clone(), slots: c.slots() })
}

/// [`group`] for a pipeline with an implied layout, whose layout at the
/// totals' index is `layout` (`pipeline.get_bind_group_layout(index)`).
pub(crate) fn implied_group(
    ctx: &GpuContext,
    layout: impl FnOnce() -> wgpu::BindGroupLayout,
) -> Option<wgpu::BindGroup> {
    ctx.counter().map(|counter| {
        crate::bind::group(
            &ctx.device,
            "lucent frame operation totals",
            &layout(),
            &[counter.buffer().as_entire_binding()],
        )
    })
}

/// Binds the totals at `group` of a pass whose pipeline has an implied
/// layout (`layout: None`), on a counting context: the group is made for
/// the layout the pipeline implied.
pub fn bind_render_implied(
    ctx: &GpuContext,
    pass: &mut wgpu::RenderPass<'_>,
    pipeline: &wgpu::RenderPipeline,
    group: u32,
) {
    if let Some(bound) = implied_group(ctx, || pipeline.get_bind_group_layout(group)) {
        pass.set_bind_group(group, &bound, &[]);
    }
}

/// [`bind_render_implied`] for a compute pass.
pub fn bind_compute_implied(
    ctx: &GpuContext,
    pass: &mut wgpu::ComputePass<'_>,
    pipeline: &wgpu::ComputePipeline,
    group: u32,
) {
    if let Some(bound) = implied_group(ctx, || pipeline.get_bind_group_layout(group)) {
        pass.set_bind_group(group, &bound, &[]);
    }
}

/// Binds the totals at `group` of a pass whose pipeline layout
/// [`counted_layouts`] made, on a counting context.
pub fn bind_render(ctx: &GpuContext, pass: &mut wgpu::RenderPass<'_>, group: u32) {
    if let Some(counter) = ctx.counter() {
        pass.set_bind_group(group, counter.group(), &[counter.offset()]);
    }
}

/// [`bind_render`] for a compute pass.
pub fn bind_compute(ctx: &GpuContext, pass: &mut wgpu::ComputePass<'_>, group: u32) {
    if let Some(counter) = ctx.counter() {
        pass.set_bind_group(group, counter.group(), &[counter.offset()]);
    }
}
