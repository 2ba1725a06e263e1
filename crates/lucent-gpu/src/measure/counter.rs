//! What a whole frame executes, counted on the GPU as it runs: the cost
//! axis of the charts whose settings change passes, targets and sample
//! counts rather than one lighting model.
//!
//! [`crate::model_cost`] counts one model over chosen inputs; a frame of
//! shadow mapping, depth of field or AO is several passes, each shading a
//! number of fragments (or running a number of compute invocations) that
//! the settings decide. A context opened with
//! [`GpuContext::count_operations`] builds every fragment and compute
//! shader of lucent-gpu's pipelines counted ([`counted_wgsl`]): each
//! invocation counts its arithmetic and fetches as [`crate::instrument_wgsl`]
//! does, entry point included, and adds them, and itself, to a 64-bit
//! total in a storage buffer before it returns. [`GpuContext::take_frame_ops`]
//! reads the totals and starts again from zero. A depth-only pass gets an
//! empty fragment shader in this mode, so that what it rasterises counts
//! as invocations. Vertex shaders are not counted (WebGPU gives them no
//! writable storage); their work scales with triangles, not with the
//! settings these charts sweep.
//!
//! Counting changes what runs (atomics on one address), so a counting
//! context is for counting only: time frames on another.

use super::cost::{instrument_function, invalid, parse_and_validate, write_validated};
use crate::{GpuContext, GpuError};
use naga::{Block, Handle, ShaderStage, Span, Statement};
use std::sync::atomic::{AtomicU32, Ordering};
use std::sync::{Arc, Mutex};

/// The storage array of a counted shader: (invocations, arithmetic
/// operations, texture fetches), each a 64-bit total as two `u32` (low,
/// then carries).
const TOTALS: &str = "lucent_frame_totals";
const FLUSH: &str = "lucent_flush_counts";
const ADD: &str = "lucent_add_count";

/// The declarations a counted shader starts with, its storage array bound
/// at `group`.
fn prelude(group: u32) -> String {
    format!(
        "var<private> {alu}: u32;
var<private> {fetches}: u32;
@group({group}) @binding(0) var<storage, read_write> {TOTALS}: array<atomic<u32>, 6>;
fn {ADD}(i: u32, amount: u32) {{
    let before = atomicAdd(&{TOTALS}[i], amount);
    if before + amount < before {{
        atomicAdd(&{TOTALS}[i + 1u], 1u);
    }}
}}
fn {FLUSH}() {{
    {ADD}(0u, 1u);
    {ADD}(2u, {alu});
    {ADD}(4u, {fetches});
}}
",
        alu = crate::ALU_COUNTER,
        fetches = crate::FETCH_COUNTER,
    )
}

/// Everything one frame (or whatever ran since the last
/// [`GpuContext::take_frame_ops`]) executed in counted shaders.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FrameOps {
    /// Fragment and compute invocations.
    pub invocations: u64,
    /// Arithmetic operations, one per component ([`crate::instrument_wgsl`]).
    pub alu: u64,
    /// Texture fetches.
    pub fetches: u64,
}

impl FrameOps {
    /// `(invocations, alu, fetches)` each divided by `pixels`: the frame's
    /// work per pixel of its image, comparable across settings that move
    /// work between passes.
    pub fn per_pixel(&self, pixels: u64) -> (f64, f64, f64) {
        let n = pixels.max(1) as f64;
        (self.invocations as f64 / n, self.alu as f64 / n, self.fetches as f64 / n)
    }
}

/// `source`, a module whose fragment and compute entry points are to be
/// counted, with its storage array bound at `@group(group) @binding(0)`
/// (the group after the ones the pipeline's layout already has; see
/// `counted_layouts`). Vertex entry points are left as they are. A
/// fragment entry point that neither discards nor writes depth gets
/// `@early_depth_test(force)`, which needs the device feature
/// `SHADER_EARLY_DEPTH_TEST`.
pub fn counted_wgsl(source: &str, group: u32) -> Result<String, GpuError> {
    counted(source, group, true)
}

/// What counting makes of `source` (its totals at `group`), for a
/// shader's reflection snapshot: the fragment and compute entry points,
/// each marked "(early depth)" where its depth test is forced early. The
/// counted text is validated with only what a device offers (the default
/// capabilities and `SHADER_EARLY_DEPTH_TEST`, which a counting context
/// takes where offered), and its totals must sit at `group`, binding 0.
pub fn counted_entry_points(source: &str, group: u32) -> Result<Vec<String>, GpuError> {
    let what = "the counted shader";
    let counted = counted_wgsl(source, group)?;
    let module = naga::front::wgsl::parse_str(&counted).map_err(|e| invalid(what, e.emit_to_string(&counted)))?;
    let capabilities = naga::valid::Capabilities::default() | naga::valid::Capabilities::EARLY_DEPTH_TEST;
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), capabilities)
        .validate(&module)
        .map_err(|e| invalid(what, e.emit_to_string(&counted)))?;
    let totals =
        module.global_variables.iter().find(|(_, g)| g.name.as_deref() == Some(TOTALS)).and_then(|(_, g)| g.binding);
    if totals != Some(naga::ResourceBinding { group, binding: 0 }) {
        return Err(invalid(what, format!("its totals are at {totals:?}, not at group {group}, binding 0")));
    }
    Ok(module
        .entry_points
        .iter()
        .filter(|e| matches!(e.stage, ShaderStage::Fragment | ShaderStage::Compute))
        .map(|e| format!("{}{}", e.name, if e.early_depth_test.is_some() { " (early depth)" } else { "" }))
        .collect())
}

/// [`counted_wgsl`], forcing early depth tests only when `early_depth` (the
/// device has `SHADER_EARLY_DEPTH_TEST`).
fn counted(source: &str, group: u32, early_depth: bool) -> Result<String, GpuError> {
    let what = "the shader to count";
    let text = format!("{}\n{source}", prelude(group));
    let (mut module, info) = parse_and_validate(&text, what)?;
    let global =
        |name: &str| {
            module.global_variables.iter().find(|(_, g)| g.name.as_deref() == Some(name)).map(|(h, _)| h).ok_or_else(
                || invalid(what, format!("lost its counter {name} (does it declare its own of that name?)")),
            )
        };
    let (alu, fetches) = (global(crate::ALU_COUNTER)?, global(crate::FETCH_COUNTER)?);
    let function = |name: &str| module.functions.iter().find(|(_, f)| f.name.as_deref() == Some(name)).map(|(h, _)| h);
    let flush = function(FLUSH).ok_or_else(|| invalid(what, "lost its flush function"))?;
    let own = [Some(flush), function(ADD)];
    let handles: Vec<Handle<naga::Function>> =
        module.functions.iter().map(|(h, _)| h).filter(|h| !own.contains(&Some(*h))).collect();
    for handle in handles {
        instrument_function(&mut module.functions[handle], &info[handle], &module.types, alu, fetches);
    }
    let mut early = Vec::new();
    for (i, entry) in module.entry_points.iter_mut().enumerate() {
        if !matches!(entry.stage, ShaderStage::Fragment | ShaderStage::Compute) {
            continue;
        }
        instrument_function(&mut entry.function, info.get_entry_point(i), &module.types, alu, fetches);
        let mut body = std::mem::take(&mut entry.function.body);
        let discards = flush_before_leaving(&mut body, flush);
        if !matches!(body.last(), Some(Statement::Return { .. } | Statement::Kill)) {
            body.push(flush_call(flush), Span::UNDEFINED);
        }
        entry.function.body = body;
        if early_depth && entry.stage == ShaderStage::Fragment && !discards && !source.contains("frag_depth") {
            early.push(entry.name.clone());
        }
    }
    let mut written = write_validated(&module)?;
    // A fragment shader that writes storage runs before the depth test
    // unless told otherwise, so an occluded fragment would be counted as
    // shaded, which no GPU with early depth testing does. Forcing the test
    // early changes nothing else where the shader neither discards nor
    // writes depth. naga reads the attribute but does not write it back.
    for name in early {
        let plain = format!("@fragment \nfn {name}(");
        if !written.contains(&plain) {
            return Err(invalid(what, format!("naga wrote fragment entry point {name} in an unexpected form")));
        }
        written = written.replace(&plain, &format!("@early_depth_test(force) @fragment \nfn {name}("));
    }
    Ok(written)
}

fn flush_call(flush: Handle<naga::Function>) -> Statement {
    Statement::Call { function: flush, arguments: Vec::new(), result: None }
}

/// Puts a call of `flush` before every `return` and `discard` in `block`,
/// nested blocks included; true if there was a `discard`.
fn flush_before_leaving(block: &mut Block, flush: Handle<naga::Function>) -> bool {
    let mut out = Block::with_capacity(block.len());
    let mut discards = false;
    for (mut statement, span) in std::mem::take(block).span_into_iter() {
        match &mut statement {
            Statement::Return { .. } => out.push(flush_call(flush), span),
            Statement::Kill => {
                out.push(flush_call(flush), span);
                discards = true;
            }
            Statement::Block(b) => discards |= flush_before_leaving(b, flush),
            Statement::If { accept, reject, .. } => {
                discards |= flush_before_leaving(accept, flush);
                discards |= flush_before_leaving(reject, flush);
            }
            Statement::Switch { cases, .. } => {
                for c in cases.iter_mut() {
                    discards |= flush_before_leaving(&mut c.body, flush);
                }
            }
            Statement::Loop { body, continuing, .. } => {
                discards |= flush_before_leaving(body, flush);
                discards |= flush_before_leaving(continuing, flush);
            }
            _ => {}
        }
        out.push(statement, span);
    }
    *block = out;
    discards
}

/// Bytes between two passes' totals in the counter's buffer: WebGPU's
/// largest `min_storage_buffer_offset_alignment`, so a dynamic offset of
/// any slot is valid on every device.
const SLOT_STRIDE: u64 = 256;
/// Passes a frame's totals are kept apart for; later passes share the last.
const SLOTS: u32 = 64;
/// Bytes of one pass's totals (six `u32`).
const TOTALS_SIZE: u64 = 24;
/// The slot of work recorded before any named pass.
const UNNAMED: &str = "(before any timed pass)";

/// Which pass the work being recorded belongs to: `PassTimer` enters a
/// pass's name as it hands out the pass's timestamps, and every counted
/// pipeline bound after that adds to that pass's totals.
pub(crate) struct Slots {
    current: AtomicU32,
    names: Mutex<Vec<&'static str>>,
}

impl Slots {
    /// From now on, counted work goes to pass `name`.
    pub(crate) fn enter(&self, name: &'static str) {
        let Ok(mut names) = self.names.lock() else { return };
        let slot = match names.iter().position(|n| *n == name) {
            Some(i) => i,
            None if (names.len() as u32) < SLOTS => {
                names.push(name);
                names.len() - 1
            }
            None => names.len() - 1,
        };
        self.current.store(slot as u32, Ordering::Relaxed);
    }

    pub(crate) fn offset(&self) -> u32 {
        (u64::from(self.current.load(Ordering::Relaxed)) * SLOT_STRIDE) as u32
    }
}

/// The counter a counting context binds into every counted pipeline: one
/// slot of totals per pass, chosen by a dynamic offset when bound.
pub(crate) struct FrameCounter {
    buffer: wgpu::Buffer,
    layout: wgpu::BindGroupLayout,
    group: wgpu::BindGroup,
    slots: Arc<Slots>,
}

fn totals_binding(buffer: &wgpu::Buffer, offset: u64) -> wgpu::BindingResource<'_> {
    wgpu::BindingResource::Buffer(wgpu::BufferBinding { buffer, offset, size: wgpu::BufferSize::new(TOTALS_SIZE) })
}

impl FrameCounter {
    pub(crate) fn new(device: &wgpu::Device) -> Self {
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("lucent frame operation totals"),
            size: u64::from(SLOTS) * SLOT_STRIDE,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let label = "lucent frame operation totals";
        let totals = wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Storage { read_only: false },
            has_dynamic_offset: true,
            min_binding_size: wgpu::BufferSize::new(TOTALS_SIZE),
        };
        let layout =
            crate::bind::layout(device, label, wgpu::ShaderStages::FRAGMENT | wgpu::ShaderStages::COMPUTE, &[totals]);
        let group = crate::bind::group(device, label, &layout, &[totals_binding(&buffer, 0)]);
        let slots = Arc::new(Slots { current: AtomicU32::new(0), names: Mutex::new(vec![UNNAMED]) });
        Self { buffer, layout, group, slots }
    }

    pub(crate) fn slots(&self) -> Arc<Slots> {
        Arc::clone(&self.slots)
    }

    /// The totals' layout, bound after a pipeline's own groups.
    pub(crate) fn layout(&self) -> &wgpu::BindGroupLayout {
        &self.layout
    }

    /// The totals' group at the current pass's slot (a dynamic offset).
    pub(crate) fn group(&self) -> &wgpu::BindGroup {
        &self.group
    }

    /// The totals' buffer, for a pipeline with an implied layout.
    pub(crate) fn buffer(&self) -> &wgpu::Buffer {
        &self.buffer
    }

    /// The dynamic offset of the pass being recorded.
    pub(crate) fn offset(&self) -> u32 {
        self.slots.offset()
    }

    /// `source` counted with its totals at `group` ([`counted_wgsl`]),
    /// forcing early depth tests only where the device can.
    pub(crate) fn count(&self, ctx: &GpuContext, source: &str, group: u32) -> Result<String, GpuError> {
        counted(source, group, ctx.device.features().contains(wgpu::Features::SHADER_EARLY_DEPTH_TEST))
    }

    /// Each pass's totals since the last call, in the order the passes were
    /// first entered (the unnamed slot first, where it has any), and a
    /// fresh start from zero.
    pub(crate) fn take(&self, ctx: &GpuContext) -> Result<Vec<(&'static str, FrameOps)>, GpuError> {
        let bytes = crate::read_buffer(ctx, &self.buffer)?;
        ctx.queue.write_buffer(&self.buffer, 0, &vec![0u8; bytes.len()]);
        self.slots.current.store(0, Ordering::Relaxed);
        let word = |i: usize| {
            u64::from(u32::from_le_bytes([bytes[4 * i], bytes[4 * i + 1], bytes[4 * i + 2], bytes[4 * i + 3]]))
        };
        let names = self.slots.names.lock().map(|n| n.clone()).unwrap_or_default();
        Ok(names
            .iter()
            .enumerate()
            .map(|(slot, name)| {
                let base = slot * SLOT_STRIDE as usize / 4;
                let total = |i: usize| word(base + i) | word(base + i + 1) << 32;
                (*name, FrameOps { invocations: total(0), alu: total(2), fetches: total(4) })
            })
            .filter(|(name, ops)| *name != UNNAMED || *ops != FrameOps::default())
            .collect())
    }
}

impl GpuContext {
    /// This context, from now on building every fragment and compute
    /// shader of lucent-gpu's pipelines counted (see
    /// [`counted_wgsl`]): pipelines made after this call count what
    /// they execute, and [`Self::take_frame_ops`] reads the totals. For
    /// the charts' load-independent cost; do not time frames on it. A
    /// fragment behind one drawn before it is not counted where the
    /// device can force early depth tests (Vulkan, GL 4.2 or GLES 3.1 and
    /// up); elsewhere it is. The totals are the context's, shared by
    /// everything drawn on it: count one frame at a time.
    pub fn count_operations(mut self) -> Self {
        self.counter = Some(FrameCounter::new(&self.device));
        self
    }

    /// What the counted shaders executed since the last call (or since
    /// [`Self::count_operations`]), after the GPU finished; the totals
    /// start again from zero.
    pub fn take_frame_ops(&self) -> Result<FrameOps, GpuError> {
        let passes = self.take_pass_ops()?;
        Ok(passes.iter().fold(FrameOps::default(), |sum, (_, o)| FrameOps {
            invocations: sum.invocations + o.invocations,
            alu: sum.alu + o.alu,
            fetches: sum.fetches + o.fetches,
        }))
    }

    /// [`Self::take_frame_ops`] pass by pass: each named pass's totals
    /// (work is counted to the pass `PassTimer` last handed timestamps to,
    /// or last `attribute`d), in the order the passes first ran, with the
    /// work before any named pass first where there was some.
    pub fn take_pass_ops(&self) -> Result<Vec<(&'static str, FrameOps)>, GpuError> {
        let counter = self.counter.as_ref().ok_or_else(|| GpuError::Validation {
            what: "take_frame_ops".into(),
            message: "this context counts nothing; make it with GpuContext::count_operations first".into(),
        })?;
        counter.take(self)
    }
}

#[cfg(test)]
mod tests {
    use super::counted_wgsl;

    const SHADER: &str = "
@vertex fn vs(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> { return vec4<f32>(f32(i)); }
fn shade(x: f32) -> f32 { return x * 2.0 + 1.0; }
@fragment fn fs(@builtin(position) p: vec4<f32>) -> @location(0) vec4<f32> {
    if p.x < 1.0 { discard; }
    if p.y < 2.0 { return vec4<f32>(0.0); }
    return vec4<f32>(shade(p.x));
}
@compute @workgroup_size(1) fn cs() { let a = shade(1.0); }
";

    #[test]
    fn every_way_out_of_a_counted_entry_point_flushes_and_vertex_shaders_are_left_alone() {
        let counted = counted_wgsl(SHADER, 2).unwrap_or_else(|e| panic!("{e}"));
        assert!(counted.contains("@group(2) @binding(0)"), "{counted}");
        // Fragment: before the discard and before both returns; compute: at the end.
        assert_eq!(counted.matches("lucent_flush_counts();").count(), 4, "{counted}");
        // It discards, so its depth test is not forced early.
        assert!(!counted.contains("early_depth_test"), "{counted}");
        let vs = &counted[counted.find("fn vs(").unwrap()..];
        let vs = &vs[..vs.find('}').unwrap()];
        assert!(!vs.contains("lucent_"), "the vertex shader was changed:\n{vs}");
        // The helper counts its multiply and add when called.
        let shade = &counted[counted.find("fn shade(").unwrap()..];
        assert!(shade[..shade.find('}').unwrap()].contains("lucent_alu_ops"), "{counted}");
    }

    #[test]
    fn a_fragment_shader_that_neither_discards_nor_writes_depth_is_depth_tested_before_it_counts() {
        let source = SHADER.replace("if p.x < 1.0 { discard; }", "");
        let counted = counted_wgsl(&source, 0).unwrap_or_else(|e| panic!("{e}"));
        let module = naga::front::wgsl::parse_str(&counted).unwrap_or_else(|e| panic!("{e}\n{counted}"));
        let fs = module.entry_points.iter().find(|e| e.name == "fs").expect("fs");
        assert_eq!(fs.early_depth_test, Some(naga::EarlyDepthTest::Force), "{counted}");
        let cs = module.entry_points.iter().find(|e| e.name == "cs").expect("cs");
        assert_eq!(cs.early_depth_test, None);
    }

    #[test]
    fn a_shader_that_will_not_parse_is_an_error_naming_it() {
        let e = counted_wgsl("fn broken( {", 0).unwrap_err().to_string();
        assert!(e.contains("the shader to count"), "{e}");
    }
}
