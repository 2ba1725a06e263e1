//! Building a frame: resources, then passes in submission order.

use crate::resource::ResourceInfo;
use crate::{
    Access, BufferAccess, BufferDesc, BufferId, GraphError, History, Plan, Residency, ResourceDesc, ResourceId, Sub,
    TextureDesc, TextureId, Use,
};

/// What a pass records when it runs (execution only).
#[cfg(feature = "execute")]
pub(crate) type RecordFn<'a> = Box<dyn FnOnce(&mut crate::PassContext<'_>) -> Result<(), crate::RecordError> + 'a>;

/// A declared pass.
pub(crate) struct PassDecl<'a> {
    pub name: String,
    pub reads: Vec<Use>,
    pub writes: Vec<Use>,
    /// Kept even if nothing reads its results (a readback, a timer).
    pub side_effect: bool,
    #[cfg(feature = "execute")]
    pub record: Option<RecordFn<'a>>,
    #[cfg(not(feature = "execute"))]
    pub _record: std::marker::PhantomData<&'a ()>,
}

/// The passes and resources of one frame.
#[derive(Default)]
pub struct FrameGraph<'a> {
    pub(crate) resources: Vec<ResourceInfo>,
    pub(crate) passes: Vec<PassDecl<'a>>,
    /// Outputs that live outside the graph (a window's swap-chain image).
    #[cfg(feature = "execute")]
    pub(crate) externals: Vec<(ResourceId, wgpu::TextureView)>,
}

impl<'a> FrameGraph<'a> {
    /// An empty frame.
    pub fn new() -> Self {
        Self::default()
    }

    fn resource(&mut self, name: &str, desc: ResourceDesc, residency: Residency) -> ResourceId {
        self.resources.push(ResourceInfo { name: name.to_string(), desc, residency });
        ResourceId(self.resources.len() as u32 - 1)
    }

    /// A texture produced and consumed within the frame.
    pub fn transient(&mut self, name: &str, desc: TextureDesc) -> TextureId {
        TextureId(self.resource(name, ResourceDesc::Texture(desc), Residency::Transient))
    }

    /// A texture kept across frames, redrawn only when `key` changes.
    /// `name` identifies it from frame to frame.
    pub fn persistent(&mut self, name: &str, desc: TextureDesc, key: u64) -> TextureId {
        TextureId(self.resource(name, ResourceDesc::Texture(desc), Residency::Persistent { key }))
    }

    /// A texture the frame exists to produce.
    pub fn output(&mut self, name: &str, desc: TextureDesc) -> TextureId {
        TextureId(self.resource(name, ResourceDesc::Texture(desc), Residency::Output))
    }

    /// A buffer produced and consumed within the frame (the elements of an
    /// AO pass, a gather's tile list); pooled like transient textures.
    pub fn transient_buffer(&mut self, name: &str, desc: BufferDesc) -> BufferId {
        BufferId(self.resource(name, ResourceDesc::Buffer(desc), Residency::Transient))
    }

    /// A buffer kept across frames, refilled only when `key` changes.
    pub fn persistent_buffer(&mut self, name: &str, desc: BufferDesc, key: u64) -> BufferId {
        BufferId(self.resource(name, ResourceDesc::Buffer(desc), Residency::Persistent { key }))
    }

    /// A buffer the frame exists to produce (results to read back).
    pub fn output_buffer(&mut self, name: &str, desc: BufferDesc) -> BufferId {
        BufferId(self.resource(name, ResourceDesc::Buffer(desc), Residency::Output))
    }

    /// An output drawn into a view the caller owns, such as the window's
    /// current swap-chain image: the executor creates no texture for it.
    #[cfg(feature = "execute")]
    pub fn external(&mut self, name: &str, desc: TextureDesc, view: wgpu::TextureView) -> TextureId {
        let id = self.output(name, desc);
        self.externals.push((id.0, view));
        id
    }

    /// Adds a pass after every pass added so far.
    pub fn pass(&mut self, name: &str) -> PassBuilder<'_, 'a> {
        self.passes.push(PassDecl {
            name: name.to_string(),
            reads: Vec::new(),
            writes: Vec::new(),
            side_effect: false,
            #[cfg(feature = "execute")]
            record: None,
            #[cfg(not(feature = "execute"))]
            _record: std::marker::PhantomData,
        });
        let index = self.passes.len() - 1;
        PassBuilder { graph: self, index }
    }

    /// Number of passes declared.
    pub fn pass_count(&self) -> usize {
        self.passes.len()
    }

    /// Plans the frame against what persistent resources already hold.
    pub fn compile(&self, history: &History) -> Result<Plan, GraphError> {
        crate::plan::compile(self, history)
    }
}

/// Declares one pass's accesses.
pub struct PassBuilder<'g, 'a> {
    graph: &'g mut FrameGraph<'a>,
    index: usize,
}

impl<'a> PassBuilder<'_, 'a> {
    /// The pass reads `sub` of `texture` as `access`.
    pub fn read(self, texture: TextureId, sub: Sub, access: Access) -> Self {
        self.graph.passes[self.index].reads.push(Use { resource: texture.0, sub, access });
        self
    }

    /// The pass writes `sub` of `texture` as `access`.
    pub fn write(self, texture: TextureId, sub: Sub, access: Access) -> Self {
        self.graph.passes[self.index].writes.push(Use { resource: texture.0, sub, access });
        self
    }

    /// The pass reads `buffer` as `access`.
    pub fn read_buffer(self, buffer: BufferId, access: BufferAccess) -> Self {
        self.graph.passes[self.index].reads.push(Use {
            resource: buffer.0,
            sub: Sub::All,
            access: Access::Buffer(access),
        });
        self
    }

    /// The pass writes `buffer` as `access`.
    pub fn write_buffer(self, buffer: BufferId, access: BufferAccess) -> Self {
        self.graph.passes[self.index].writes.push(Use {
            resource: buffer.0,
            sub: Sub::All,
            access: Access::Buffer(access),
        });
        self
    }

    /// Keeps the pass even when no output depends on it.
    pub fn side_effect(self) -> Self {
        self.graph.passes[self.index].side_effect = true;
        self
    }

    /// What the pass records when it runs. Its error (any error: `?` on a
    /// GPU call works) comes back from the executor as [`GraphError::Pass`]
    /// naming this pass.
    #[cfg(feature = "execute")]
    pub fn record(self, f: impl FnOnce(&mut crate::PassContext<'_>) -> Result<(), crate::RecordError> + 'a) -> Self {
        self.graph.passes[self.index].record = Some(Box::new(f));
        self
    }
}
