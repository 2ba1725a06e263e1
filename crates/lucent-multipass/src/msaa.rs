//! Multisampled geometry passes in a frame graph: a pass that draws
//! geometry at `samples` samples a pixel draws into a multisampled colour
//! and depth attachment, transients from the graph's pool, and a resolve
//! pass of its own averages the colour into the single-sample texture the
//! rest of the frame reads. Culling sees the resolve as any other pass: the
//! attachments are made only when what the resolve writes reaches an output.
//!
//! Multisampling tests coverage and depth at each sample but runs the
//! fragment shader once a pixel, so it smooths the stair steps of
//! silhouettes and leaves the shading inside them as it was. The depth
//! buffer is not resolved (its samples are discarded with the pass): a pass
//! that reads depth reads a single-sample depth of its own.

use lucent_gpu::{DEPTH_FORMAT, PassTimer, resolve_pass, wgpu};
use lucent_graph::{Access, FrameGraph, Sub, TextureDesc, TextureId};
use std::cell::RefCell;

/// The multisampled attachments of one geometry pass.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Multisampled {
    /// The colour attachment, resolved by [`Self::resolve`].
    pub color: TextureId,
    /// The depth attachment, discarded after the pass.
    pub depth: TextureId,
}

impl Multisampled {
    /// Transient attachments named after `name` of `size` in `format` at
    /// `samples` samples a pixel; `None` at one sample, where the pass draws
    /// straight into its target.
    pub fn declare(
        g: &mut FrameGraph<'_>,
        name: &str,
        size: (u32, u32),
        format: wgpu::TextureFormat,
        samples: u32,
    ) -> Option<Self> {
        (samples > 1).then(|| Self {
            color: g.transient(
                &format!("{name} msaa colour"),
                TextureDesc::d2(size.0, size.1, format).multisampled(samples),
            ),
            depth: g.transient(
                &format!("{name} msaa depth"),
                TextureDesc::d2(size.0, size.1, DEPTH_FORMAT).multisampled(samples),
            ),
        })
    }

    /// Declares the pass `pass` (timed under that name) that resolves the
    /// colour into `sub` of `into`; declare it after the pass that draws.
    pub fn resolve<'a>(
        &self,
        g: &mut FrameGraph<'a>,
        pass: &'static str,
        into: TextureId,
        sub: Sub,
        timer: &'a RefCell<&mut PassTimer>,
    ) {
        self.resolve_as(g, (pass, pass, true), into, sub, timer);
    }

    /// [`Self::resolve`] declared as the pass `name` and timed as `timed_as`
    /// when `timed`, otherwise only counted to it: for a frame that
    /// resolves several times into one timer's pass (an accumulation's
    /// pinhole frames).
    pub fn resolve_as<'a>(
        &self,
        g: &mut FrameGraph<'a>,
        (name, timed_as, timed): (&str, &'static str, bool),
        into: TextureId,
        sub: Sub,
        timer: &'a RefCell<&mut PassTimer>,
    ) {
        let color = self.color;
        g.pass(name).read(color, Sub::All, Access::Color).write(into, sub, Access::Color).record(move |pc| {
            let (from, to) = (pc.view(color, Sub::All)?.clone(), pc.view(into, sub)?.clone());
            let mut timer = timer.borrow_mut();
            let writes = if timed {
                timer.pass(timed_as)
            } else {
                timer.attribute(timed_as);
                None
            };
            resolve_pass(pc.encoder, &from, &to, writes);
            Ok(())
        });
    }
}

impl Multisampled {
    /// [`Self::resolve`] into layer `layer` of the cube `cube` of faces of
    /// `size` and `format`: resolved into a single-sample 2D transient
    /// (pass `pass`), which a copy pass (`copy`) then puts in the layer.
    /// Lavapipe's Vulkan leaves a cube layer that is itself the resolve
    /// target black, where a copy into it works on every backend.
    #[allow(clippy::too_many_arguments)]
    pub fn resolve_into_layer<'a>(
        &self,
        g: &mut FrameGraph<'a>,
        (pass, copy): (&'static str, &'static str),
        cube: TextureId,
        layer: u32,
        (size, format): (u32, wgpu::TextureFormat),
        timer: &'a RefCell<&mut PassTimer>,
    ) {
        let resolved = g.transient(&format!("{pass} image"), TextureDesc::d2(size, size, format));
        self.resolve(g, pass, resolved, Sub::All, timer);
        g.pass(copy).read(resolved, Sub::All, Access::CopySrc).write(cube, Sub::Face(layer), Access::CopyDst).record(
            move |pc| {
                let (from, to) = (pc.texture(resolved)?.clone(), pc.texture(cube)?.clone());
                pc.encoder.copy_texture_to_texture(
                    from.as_image_copy(),
                    wgpu::TexelCopyTextureInfo {
                        texture: &to,
                        mip_level: 0,
                        origin: wgpu::Origin3d { x: 0, y: 0, z: layer },
                        aspect: wgpu::TextureAspect::All,
                    },
                    wgpu::Extent3d { width: size, height: size, depth_or_array_layers: 1 },
                );
                Ok(())
            },
        );
    }
}

/// The timer's name of a frame's resolve of its screen.
pub const RESOLVE_PASS: &str = "resolve";
