//! `--bare` in a build without the `measure` feature (the headless build
//! `cargo xtask demo` makes): counting a frame's work is lucent-gpu's
//! measurement, which this build does not compile, so the option says
//! which build has it instead of doing nothing.

use crate::{Demo, DemoError, Knobs, Options};
use lucent_gpu::GpuContext;

/// No bare twin can be made in this build: a type with no values.
pub(crate) enum BareTwin {}

impl BareTwin {
    pub(crate) fn new<D: Demo>(_: &Options, _: &GpuContext, _: &Knobs) -> Result<Self, DemoError> {
        Err(DemoError::Usage(format!(
            "--bare counts what each pass of {} executes, which this build of the demos leaves out; \
             use `cargo xtask bench --demos {}` (which builds it in), or build lucent-demos with --features measure",
            D::NAME,
            D::NAME
        )))
    }

    pub(crate) fn run(&mut self, _: &GpuContext) -> Result<(), DemoError> {
        match *self {}
    }

    pub(crate) fn report(&self, _: u64) -> String {
        match *self {}
    }
}
