//! What a shader does per invocation, counted from its IR as it runs: the
//! cost axis that does not depend on the machine's load.
//!
//! A software rasteriser on a shared 2-core machine cannot separate
//! settings that differ by a few arithmetic operations, and a real GPU ranks
//! them by what they execute. So every chart can also give the operations a
//! setting executes per shaded pixel: [`instrument_wgsl`] rewrites a shader
//! so that each block of every function (the entry points excepted) adds
//! its own count to two private counters as it runs, and
//! [`model_cost`] runs a lighting model so rewritten on the GPU over a set
//! of inputs and reads the counters back. Counting at run time follows the
//! branches and loops each input takes (a spectral loop of N wavelengths
//! counts N bodies; an unused method's branch counts nothing), which a
//! static count of the source cannot.
//!
//! What counts, per expression evaluated:
//! - an arithmetic operation per component of the result (`Binary`,
//!   `Unary`, `Select`, `Relational`, `As`, `Math`, derivatives): a `vec3`
//!   multiply is 3, as on the scalar lanes of today's GPUs; `dot`,
//!   `length`, `distance` and `normalize` count the components of their
//!   argument; a matrix product counts one per matrix element; a `pow`,
//!   `exp` or `sqrt` counts 1 like an add (a GPU's special-function unit
//!   issues it as one instruction, at a lower rate);
//! - a texture fetch per `textureSample*`, `textureLoad` or `textureGather`
//!   (whatever the filter reads: that is the sampler's, not the shader's);
//! - nothing for loads, stores, swizzles, constructors and indexing.

use crate::texture::MaterialTextures;
use crate::{GpuContext, GpuError, ModelSample, TextureSlot, WgslProbe};
use lucent_light::Model;
use naga::{Block, Expression, Handle, Span, Statement, TypeInner};

/// The private counter of arithmetic operations an instrumented shader declares.
pub const ALU_COUNTER: &str = "lucent_alu_ops";
/// The private counter of texture fetches an instrumented shader declares.
pub const FETCH_COUNTER: &str = "lucent_fetches";

/// What one invocation executed.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct OpCount {
    /// Arithmetic operations, one per component (see the module documentation).
    pub alu: f64,
    /// Texture fetches.
    pub fetches: f64,
}

impl OpCount {
    /// The mean over `counts`; zero for none.
    pub fn mean(counts: &[OpCount]) -> OpCount {
        let n = counts.len().max(1) as f64;
        let (alu, fetches) = counts.iter().fold((0.0, 0.0), |(a, f), c| (a + c.alu, f + c.fetches));
        OpCount { alu: alu / n, fetches: fetches / n }
    }
}

pub(crate) fn invalid(what: &str, e: impl std::fmt::Display) -> GpuError {
    GpuError::Validation { what: what.to_string(), message: e.to_string() }
}

/// Components of a value of type `inner` (1 for scalars and everything else).
fn components(inner: &TypeInner) -> u64 {
    match *inner {
        TypeInner::Vector { size, .. } => size as u64,
        TypeInner::Matrix { columns, rows, .. } => columns as u64 * rows as u64,
        _ => 1,
    }
}

/// (arithmetic operations, texture fetches) of evaluating `expr` once.
fn expression_cost(
    function: &naga::Function,
    info: &naga::valid::FunctionInfo,
    types: &naga::UniqueArena<naga::Type>,
    expr: Handle<Expression>,
) -> (u64, u64) {
    let width = |h: Handle<Expression>| components(info[h].ty.inner_with(types));
    match function.expressions[expr] {
        Expression::ImageSample { .. } | Expression::ImageLoad { .. } => (0, 1),
        Expression::Binary { left, right, .. } => {
            let matrix = |h: Handle<Expression>| matches!(info[h].ty.inner_with(types), TypeInner::Matrix { .. });
            if matrix(left) || matrix(right) { (width(left).max(width(right)), 0) } else { (width(expr), 0) }
        }
        Expression::Math { fun, arg, .. } => {
            use naga::MathFunction as M;
            match fun {
                M::Dot | M::Length | M::Distance => (width(arg), 0),
                M::Normalize => (2 * width(arg), 0),
                M::Cross => (6, 0),
                _ => (width(expr), 0),
            }
        }
        Expression::Unary { .. }
        | Expression::Select { .. }
        | Expression::Relational { .. }
        | Expression::As { .. }
        | Expression::Derivative { .. } => (width(expr), 0),
        _ => (0, 0),
    }
}

/// The counters' expressions in one function, appended to its arena.
struct Counters {
    alu: Handle<Expression>,
    fetches: Handle<Expression>,
}

/// Prepends to `block` (and to every block nested in it) the statements
/// that add the block's own cost (the expressions its `Emit` statements
/// evaluate) to the counters.
fn instrument_block(
    block: &mut Block,
    function_exprs: &mut naga::Arena<Expression>,
    cost: &dyn Fn(Handle<Expression>) -> (u64, u64),
    counters: &Counters,
) {
    let (mut alu, mut fetches) = (0u64, 0u64);
    for statement in block.iter_mut() {
        match statement {
            Statement::Emit(range) => {
                for h in range.clone() {
                    let (a, f) = cost(h);
                    alu += a;
                    fetches += f;
                }
            }
            Statement::Block(b) => instrument_block(b, function_exprs, cost, counters),
            Statement::If { accept, reject, .. } => {
                instrument_block(accept, function_exprs, cost, counters);
                instrument_block(reject, function_exprs, cost, counters);
            }
            Statement::Switch { cases, .. } => {
                for case in cases.iter_mut() {
                    instrument_block(&mut case.body, function_exprs, cost, counters);
                }
            }
            Statement::Loop { body, continuing, .. } => {
                instrument_block(body, function_exprs, cost, counters);
                instrument_block(continuing, function_exprs, cost, counters);
            }
            _ => {}
        }
    }
    let mut prologue = Block::new();
    for (counter, amount) in [(counters.alu, alu), (counters.fetches, fetches)] {
        if amount == 0 {
            continue;
        }
        let literal = function_exprs.append(Expression::Literal(naga::Literal::U32(amount as u32)), Span::UNDEFINED);
        let load = function_exprs.append(Expression::Load { pointer: counter }, Span::UNDEFINED);
        let sum = function_exprs
            .append(Expression::Binary { op: naga::BinaryOperator::Add, left: load, right: literal }, Span::UNDEFINED);
        prologue.push(Statement::Emit(naga::Range::new_from_bounds(load, sum)), Span::UNDEFINED);
        prologue.push(Statement::Store { pointer: counter, value: sum }, Span::UNDEFINED);
    }
    if !prologue.is_empty() {
        let rest = std::mem::take(block);
        prologue.extend_block(rest);
        *block = prologue;
    }
}

pub(crate) fn parse_and_validate(
    source: &str,
    what: &str,
) -> Result<(naga::Module, naga::valid::ModuleInfo), GpuError> {
    let module = naga::front::wgsl::parse_str(source).map_err(|e| invalid(what, e.emit_to_string(source)))?;
    let info = naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::all())
        .validate(&module)
        .map_err(|e| invalid(what, format!("{e:?}")))?;
    Ok((module, info))
}

/// `source` with every function but the entry points counting what it
/// executes into the private `u32` globals [`ALU_COUNTER`] and
/// [`FETCH_COUNTER`], which `source` must declare (and its entry point
/// read, to write them out). The result is WGSL again (naga's writer), so
/// it builds into a pipeline like any shader.
pub fn instrument_wgsl(source: &str) -> Result<String, GpuError> {
    let what = "the shader to instrument";
    let (mut module, info) = parse_and_validate(source, what)?;
    let global = |name: &str| {
        module
            .global_variables
            .iter()
            .find(|(_, g)| g.name.as_deref() == Some(name) && g.space == naga::AddressSpace::Private)
            .map(|(h, _)| h)
            .ok_or_else(|| {
                invalid(
                    what,
                    format!("declares no `var<private> {name}: u32;`; add it, and write it out in the entry point"),
                )
            })
    };
    let (alu_var, fetch_var) = (global(ALU_COUNTER)?, global(FETCH_COUNTER)?);
    let handles: Vec<Handle<naga::Function>> = module.functions.iter().map(|(h, _)| h).collect();
    for handle in handles {
        instrument_function(&mut module.functions[handle], &info[handle], &module.types, alu_var, fetch_var);
    }
    write_validated(&module)
}

/// Makes `function` (whose analysis is `fi`) count what it executes into
/// the private globals `alu_var` and `fetch_var`.
pub(crate) fn instrument_function(
    function: &mut naga::Function,
    fi: &naga::valid::FunctionInfo,
    types: &naga::UniqueArena<naga::Type>,
    alu_var: Handle<naga::GlobalVariable>,
    fetch_var: Handle<naga::GlobalVariable>,
) {
    let costs: Vec<(u64, u64)> =
        function.expressions.iter().map(|(h, _)| expression_cost(function, fi, types, h)).collect();
    let cost = |h: Handle<Expression>| costs.get(h.index()).copied().unwrap_or((0, 0));
    let counters = Counters {
        alu: function.expressions.append(Expression::GlobalVariable(alu_var), Span::UNDEFINED),
        fetches: function.expressions.append(Expression::GlobalVariable(fetch_var), Span::UNDEFINED),
    };
    let mut body = std::mem::take(&mut function.body);
    instrument_block(&mut body, &mut function.expressions, &cost, &counters);
    function.body = body;
}

/// `module` validated again and written back as WGSL.
pub(crate) fn write_validated(module: &naga::Module) -> Result<String, GpuError> {
    let info = naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::all())
        .validate(module)
        .map_err(|e| invalid("the instrumented shader", format!("{e:?}")))?;
    naga::back::wgsl::write_string(module, &info, naga::back::wgsl::WriterFlags::empty())
        .map_err(|e| invalid("the instrumented shader", e))
}

/// The line of the accuracy probe (`probe.wgsl`) that writes the colour.
const PROBE_RESULT: &str = "results[i] = vec4<f32>(shade(samples[i].surface, samples[i].material), 1.0);";

/// The probe of [`model_cost`]: the accuracy probe with the two counters
/// declared and its result line writing them, `(alu, fetches, 0, 1)`,
/// instead of the colour (the colour still decides the last component, so
/// the call is not removed as unused). `None` if the accuracy probe no
/// longer has the line this replaces (a test guards it).
fn cost_probe() -> Option<String> {
    crate::shader::PROBE.contains(PROBE_RESULT).then(|| {
        let counting = "let color = shade(samples[i].surface, samples[i].material);
    results[i] = vec4<f32>(f32(lucent_alu_ops), f32(lucent_fetches), 0.0, select(0.0, 1.0, all(color == color)));";
        format!(
            "var<private> {ALU_COUNTER}: u32;\nvar<private> {FETCH_COUNTER}: u32;\n{}",
            crate::shader::PROBE.replace(PROBE_RESULT, counting)
        )
    })
}

/// What `model` executes to shade each of `samples` on the GPU, counted as
/// it runs ([`instrument_wgsl`]; the probe's own reading of its inputs is
/// not counted, `shade` and everything it calls is). Textures as in
/// [`crate::evaluate_model`].
pub fn model_cost(
    ctx: &GpuContext,
    model: Model,
    samples: &[ModelSample],
    textures: &[(TextureSlot, &crate::GpuTexture)],
) -> Result<Vec<OpCount>, GpuError> {
    if samples.is_empty() {
        return Ok(Vec::new());
    }
    let mut bound = MaterialTextures::defaults(ctx);
    for (slot, texture) in textures {
        bound.set(*slot, texture);
    }
    let probe = cost_probe().ok_or_else(|| {
        invalid("the cost probe", "probe.wgsl no longer writes its result as cost.rs expects; update PROBE_RESULT")
    })?;
    let source = instrument_wgsl(&crate::shader::compose(model, &probe))?;
    let what = format!("the cost probe for the {model:?} model");
    let probe =
        WgslProbe::with_bindings(ctx, &what, &source, samples, &MaterialTextures::BINDING_TYPES, &bound.resources())?;
    Ok(probe.run(ctx, None)?.into_iter().map(|v| OpCount { alu: f64::from(v[0]), fetches: f64::from(v[1]) }).collect())
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_cost_probe_is_the_accuracy_probe_counting() {
        let probe = super::cost_probe().expect("probe.wgsl writes its result as cost.rs expects");
        assert!(probe.contains("f32(lucent_alu_ops)") && !probe.contains(super::PROBE_RESULT));
    }
}
