//! A frame graph for lucent's multipass techniques.
//!
//! A frame is a list of passes in submission order. Each pass declares what
//! it reads and writes (a texture, a cube face, a mip level) and how
//! (attachment, sampled, storage, copy). Compiling the list gives a
//! [`Plan`]: passes whose results never reach an output are culled,
//! persistent results whose inputs did not change are not redrawn, every
//! transient texture gets a lifetime span and shares a pooled physical
//! texture with others whose spans do not overlap, and each physical
//! texture's usages are derived from the accesses. Planning needs no
//! device, so a plan can be printed and snapshot-tested; execution records
//! the surviving passes on wgpu (feature `execute`, off by default so that
//! planning pulls no GPU stack).
//!
//! ```
//! use lucent_graph::{Access, FrameGraph, History, Sub, TextureDesc};
//! use wgpu_types::TextureFormat::Rgba8Unorm;
//! let mut g = FrameGraph::new();
//! let scene = g.transient("scene", TextureDesc::d2(256, 256, Rgba8Unorm));
//! let screen = g.output("screen", TextureDesc::d2(256, 256, Rgba8Unorm));
//! g.pass("draw scene").write(scene, Sub::All, Access::Color);
//! g.pass("blit").read(scene, Sub::All, Access::Sampled).write(screen, Sub::All, Access::Color);
//! let plan = g.compile(&History::default())?;
//! assert_eq!(plan.executed().count(), 2);
//! # Ok::<(), lucent_graph::GraphError>(())
//! ```

// Every `pub` item is reachable from outside the crate, so that `pub`
// says what the crate exports and nothing else (`pub(crate)` otherwise).
#![warn(unreachable_pub)]

mod error;
#[cfg(feature = "execute")]
mod execute;
mod graph;
mod plan;
mod resource;

pub use error::{GraphError, RecordError};
#[cfg(feature = "execute")]
pub use execute::{Executor, POOL_IDLE_RUNS, PassContext};
pub use graph::{FrameGraph, PassBuilder};
pub use plan::{History, PassStatus, PhysicalBuffer, PhysicalTexture, Plan, PlannedPass, PlannedResource};
pub use resource::{
    Access, BufferAccess, BufferDesc, BufferId, Residency, ResourceDesc, ResourceId, Sub, TextureDesc, TextureId, Use,
};

pub use wgpu_types;
