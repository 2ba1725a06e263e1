//! Resources, their parts, and how passes use them.

use std::fmt;
use wgpu_types::{BufferUsages, TextureFormat, TextureUsages};

/// What a texture is: size, format, layers and mips. Physical textures are
/// pooled by this descriptor, so two transients with the same one and
/// disjoint lifetimes share memory.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct TextureDesc {
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
    /// Texel format.
    pub format: TextureFormat,
    /// Array layers: 1 for a 2D texture, 6 for a cube.
    pub layers: u32,
    /// Mip levels, >= 1.
    pub mip_levels: u32,
    /// Samples a texel: 1, or 2, 4, 8 or 16 for a multisampled attachment
    /// (one layer, one level), which passes draw into and a resolve reads;
    /// nothing samples it.
    pub samples: u32,
}

impl TextureDesc {
    /// A 2D texture without mips.
    pub const fn d2(width: u32, height: u32, format: TextureFormat) -> Self {
        Self { width, height, format, layers: 1, mip_levels: 1, samples: 1 }
    }

    /// This 2D texture with `samples` samples a texel: a multisampled
    /// colour or depth attachment, resolved into a single-sample texture.
    pub const fn multisampled(self, samples: u32) -> Self {
        Self { samples, ..self }
    }

    /// A cube map: six square faces.
    pub const fn cube(size: u32, format: TextureFormat) -> Self {
        Self { width: size, height: size, format, layers: 6, mip_levels: 1, samples: 1 }
    }

    /// Whether this is a cube map.
    pub fn is_cube(&self) -> bool {
        self.layers == 6 && self.width == self.height
    }
}

/// What a buffer is: its size. Physical buffers are pooled by size, so
/// two transients of one size with disjoint lifetimes share memory.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct BufferDesc {
    /// Size in bytes: at least 4 and a multiple of 4 (what copies and
    /// storage bindings need).
    pub size: u64,
}

impl BufferDesc {
    /// A buffer of `size` bytes.
    pub const fn bytes(size: u64) -> Self {
        Self { size }
    }
}

/// A resource's descriptor: a texture or a buffer.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ResourceDesc {
    /// A texture.
    Texture(TextureDesc),
    /// A buffer.
    Buffer(BufferDesc),
}

impl ResourceDesc {
    /// The texture descriptor, if it is a texture.
    pub fn texture(&self) -> Option<TextureDesc> {
        match *self {
            ResourceDesc::Texture(d) => Some(d),
            ResourceDesc::Buffer(_) => None,
        }
    }

    /// The buffer descriptor, if it is a buffer.
    pub fn buffer(&self) -> Option<BufferDesc> {
        match *self {
            ResourceDesc::Buffer(d) => Some(d),
            ResourceDesc::Texture(_) => None,
        }
    }
}

/// A buffer of one graph. A type of its own, so that a buffer cannot be
/// passed where a texture is meant ([`crate::PassBuilder::read_buffer`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct BufferId(pub(crate) ResourceId);

impl BufferId {
    /// Index in the graph's resource list (textures and buffers share it).
    pub fn index(self) -> usize {
        self.0.index()
    }
}

/// A texture of one graph. A type of its own, as [`BufferId`] is, so that a
/// texture cannot be passed where a buffer is meant, nor the reverse: the
/// mix-up is a compile error, not a [`crate::GraphError`] at `compile`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct TextureId(pub(crate) ResourceId);

impl TextureId {
    /// Index in the graph's resource list (textures and buffers share it).
    pub fn index(self) -> usize {
        self.0.index()
    }

    /// The untyped resource, as a plan's [`Use`]s name it.
    pub fn resource(self) -> ResourceId {
        self.0
    }
}

impl BufferId {
    /// The untyped resource, as a plan's [`Use`]s name it.
    pub fn resource(self) -> ResourceId {
        self.0
    }
}

/// A resource of one graph, texture or buffer: how a plan's [`Use`]s and
/// physical resources name what they hold. Passes are declared with the
/// typed [`TextureId`] and [`BufferId`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ResourceId(pub(crate) u32);

impl ResourceId {
    /// Index in the graph's resource list.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// How long a resource's content lives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Residency {
    /// Produced and consumed within the frame; its memory is pooled.
    Transient,
    /// Kept across frames and redrawn only when `key` (a hash of whatever
    /// its content depends on) differs from the key it was last drawn with.
    Persistent {
        /// The current inputs' key.
        key: u64,
    },
    /// What the frame is for (the screen, an image to save): passes are
    /// kept only if their results reach an output.
    Output,
}

/// A part of a texture.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Sub {
    /// Every layer and level.
    All,
    /// One cube face (layer) at every level.
    Face(u32),
    /// One mip level of every layer.
    Mip(u32),
    /// One face at one level.
    FaceMip(u32, u32),
}

impl Sub {
    fn layers(self) -> Option<u32> {
        match self {
            Sub::Face(f) | Sub::FaceMip(f, _) => Some(f),
            _ => None,
        }
    }

    fn levels(self) -> Option<u32> {
        match self {
            Sub::Mip(m) | Sub::FaceMip(_, m) => Some(m),
            _ => None,
        }
    }

    /// Whether the two parts share a texel.
    pub fn overlaps(self, other: Sub) -> bool {
        let disjoint = |a: Option<u32>, b: Option<u32>| matches!((a, b), (Some(x), Some(y)) if x != y);
        !(disjoint(self.layers(), other.layers()) || disjoint(self.levels(), other.levels()))
    }
}

impl fmt::Display for Sub {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Sub::All => write!(f, "all"),
            Sub::Face(face) => write!(f, "face {face}"),
            Sub::Mip(m) => write!(f, "mip {m}"),
            Sub::FaceMip(face, m) => write!(f, "face {face} mip {m}"),
        }
    }
}

/// How a pass touches a texture.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Access {
    /// A colour attachment.
    Color,
    /// A depth attachment.
    Depth,
    /// Read through a sampler or `textureLoad`.
    Sampled,
    /// A storage texture.
    Storage,
    /// The source of a copy.
    CopySrc,
    /// The destination of a copy.
    CopyDst,
    /// A use of a buffer (declared with the `*_buffer` methods).
    Buffer(BufferAccess),
}

impl Access {
    /// The texture usage this access needs (none for a buffer access).
    pub fn usage(self) -> TextureUsages {
        match self {
            Access::Color | Access::Depth => TextureUsages::RENDER_ATTACHMENT,
            Access::Sampled => TextureUsages::TEXTURE_BINDING,
            Access::Storage => TextureUsages::STORAGE_BINDING,
            Access::CopySrc => TextureUsages::COPY_SRC,
            Access::CopyDst => TextureUsages::COPY_DST,
            Access::Buffer(_) => TextureUsages::empty(),
        }
    }
}

/// How a pass touches a buffer.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BufferAccess {
    /// A storage binding (read, write or both).
    Storage,
    /// A uniform binding.
    Uniform,
    /// Vertex data.
    Vertex,
    /// Index data.
    Index,
    /// Indirect draw or dispatch arguments.
    Indirect,
    /// The source of a copy.
    CopySrc,
    /// The destination of a copy (or of `clear_buffer`).
    CopyDst,
}

impl BufferAccess {
    /// The buffer usage this access needs.
    pub fn usage(self) -> BufferUsages {
        match self {
            BufferAccess::Storage => BufferUsages::STORAGE,
            BufferAccess::Uniform => BufferUsages::UNIFORM,
            BufferAccess::Vertex => BufferUsages::VERTEX,
            BufferAccess::Index => BufferUsages::INDEX,
            BufferAccess::Indirect => BufferUsages::INDIRECT,
            BufferAccess::CopySrc => BufferUsages::COPY_SRC,
            BufferAccess::CopyDst => BufferUsages::COPY_DST,
        }
    }
}

/// One declared read or write.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Use {
    /// Which resource.
    pub resource: ResourceId,
    /// Which part of it.
    pub sub: Sub,
    /// How.
    pub access: Access,
}

/// A declared resource.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct ResourceInfo {
    pub name: String,
    pub desc: ResourceDesc,
    pub residency: Residency,
}
