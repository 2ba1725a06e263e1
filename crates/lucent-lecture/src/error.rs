use lucent_gpu::GpuError;
use lucent_scene::SceneError;
use thiserror::Error;

/// Everything a demo can report to its user.
#[derive(Debug, Error)]
pub enum DemoError {
    /// A malformed command line.
    #[error("{0}")]
    Usage(String),
    /// `--set` named a knob the demo does not have.
    #[error("demo {demo} has no knob {knob:?}; valid knobs: {valid} (see --knobs)")]
    UnknownKnob {
        /// The demo.
        demo: String,
        /// The name given.
        knob: String,
        /// Every valid name.
        valid: String,
    },
    /// `--set` gave a value outside the knob's range.
    #[error("knob {knob} does not take {value:?}; expected {expected}")]
    KnobValue {
        /// The knob.
        knob: String,
        /// The value given.
        value: String,
        /// What it accepts.
        expected: String,
    },
    /// `msaa` above 1 on a demo whose passes read the depth buffer and do
    /// not yet take a multisampled one.
    #[error(
        "demo {demo} draws at one sample a pixel: {reason}; leave msaa at 1 for it (anti-aliasing is for the \
         other demos)"
    )]
    SingleSampled {
        /// The demo.
        demo: &'static str,
        /// Why it does not multisample.
        reason: &'static str,
    },
    /// A WGSL file given or edited (`--shader`, a watched source) does not
    /// validate; nothing was built from it.
    #[error("{0}; nothing was built from it: fix the WGSL there")]
    Shader(#[from] lucent_gpu::live::ShaderError),
    /// The GPU backend failed.
    #[error(transparent)]
    Gpu(#[from] GpuError),
    /// A multipass technique's input or pass failed (its GPU error is
    /// inside it as it is).
    #[error(transparent)]
    Multipass(#[from] lucent_multipass::MultipassError),
    /// A measurement could not be made (a timer that measured nothing).
    #[error(transparent)]
    Eval(#[from] lucent_eval::EvalError),
    /// A frame graph could not be planned or recorded (a pass's GPU error
    /// is its source).
    #[error(transparent)]
    Graph(#[from] lucent_graph::GraphError),
    /// The ground truth could not be traced.
    #[cfg(feature = "truth")]
    #[error(transparent)]
    Reference(#[from] lucent_reference::ReferenceError),
    /// A material or light the knobs describe is not physical.
    #[error(transparent)]
    Light(#[from] lucent_light::LightError),
    /// A texture could not be read or made.
    #[error(transparent)]
    Texture(#[from] lucent_texture::TextureError),
    /// A mesh or scene input was bad.
    #[error(transparent)]
    Scene(#[from] SceneError),
    /// Writing the output image failed.
    #[error("cannot write {path}: {reason}")]
    Output {
        /// The file.
        path: String,
        /// Why.
        reason: String,
    },
    /// lucent broke one of its own rules: a bug, never the user's input
    /// (which is [`DemoError::Usage`] and the knob errors).
    #[error("internal error: {0}; this is a bug in lucent, not in the command line: please report it with the command")]
    Internal(&'static str),
    /// The window could not be opened.
    #[error("cannot open a window: {0}; render headless with --out FILE.png instead")]
    Window(String),
}
