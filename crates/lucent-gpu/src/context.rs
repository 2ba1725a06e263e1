//! The wgpu instance, adapter, device and queue.

use crate::GpuError;
use std::fmt::Write;
use std::sync::{Arc, Mutex};

/// Which adapter to open: a set of backends and an optional name filter.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AdapterRequest {
    /// Backends to search.
    pub backends: wgpu::Backends,
    /// Case-insensitive substring of the adapter name, as `WGPU_ADAPTER_NAME`.
    pub adapter_name: Option<String>,
}

impl Default for AdapterRequest {
    fn default() -> Self {
        Self { backends: wgpu::Backends::PRIMARY | wgpu::Backends::GL, adapter_name: None }
    }
}

impl AdapterRequest {
    /// `WGPU_BACKEND` and `WGPU_ADAPTER_NAME`, unlike wgpu's own parser,
    /// reject an unknown backend name instead of silently searching nothing.
    pub fn from_env() -> Result<Self, GpuError> {
        Self::from_option_or_env(None)
    }

    /// A program's `--backend` option over the environment: when the option
    /// is given, `WGPU_BACKEND` is not read at all (a bad value there must
    /// not beat the option that overrides it).
    pub fn from_option_or_env(option: Option<&str>) -> Result<Self, GpuError> {
        let mut req = Self::default();
        match option {
            Some(list) => req.backends = parse(list, "--backend")?,
            None => {
                if let Ok(list) = std::env::var("WGPU_BACKEND") {
                    req.backends = parse(&list, "WGPU_BACKEND")?;
                }
            }
        }
        req.adapter_name = std::env::var("WGPU_ADAPTER_NAME").ok().filter(|s| !s.is_empty());
        Ok(req)
    }

    /// Overrides the backends with a comma-separated list ("vulkan", "gl").
    pub fn with_backend(mut self, list: &str) -> Result<Self, GpuError> {
        self.backends = parse_backends(list)?;
        Ok(self)
    }
}

/// What to install, or which other backend to try, after none of
/// `searched` gave an adapter.
fn install_hint(searched: wgpu::Backends) -> String {
    let vulkan = "install Mesa's software Vulkan driver (`apt-get install mesa-vulkan-drivers`, giving lavapipe)";
    let gl =
        "install Mesa's OpenGL through EGL (`apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri`, giving llvmpipe)";
    match (searched.contains(wgpu::Backends::VULKAN), searched.contains(wgpu::Backends::GL)) {
        (true, true) => format!("{vulkan}, or {gl}"),
        (true, false) => format!("{vulkan}, or try OpenGL with `--backend gl` (WGPU_BACKEND=gl) after you {gl}"),
        (false, true) => format!("{gl}, or try Vulkan with `--backend vulkan` after you {vulkan}"),
        (false, false) => format!("ask for vulkan or gl (`--backend vulkan`); {vulkan}"),
    }
}

/// Parses "vulkan", "gl", "vulkan,gl" and wgpu's aliases.
pub fn parse_backends(list: &str) -> Result<wgpu::Backends, GpuError> {
    parse(list, "the backend list")
}

fn parse(list: &str, from: &'static str) -> Result<wgpu::Backends, GpuError> {
    let mut backends = wgpu::Backends::empty();
    for name in list.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        backends |= match name.to_ascii_lowercase().as_str() {
            "vulkan" | "vk" => wgpu::Backends::VULKAN,
            "gl" | "gles" | "opengl" => wgpu::Backends::GL,
            "metal" | "mtl" => wgpu::Backends::METAL,
            "dx12" | "d3d12" => wgpu::Backends::DX12,
            _ => return Err(GpuError::UnknownBackend { name: name.to_string(), from }),
        };
    }
    if backends.is_empty() {
        return Err(GpuError::UnknownBackend { name: list.to_string(), from });
    }
    Ok(backends)
}

/// An open device with the instance and adapter it came from.
pub struct GpuContext {
    /// The wgpu instance (needed to create window surfaces).
    pub instance: wgpu::Instance,
    /// The chosen adapter.
    pub adapter: wgpu::Adapter,
    /// The device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
    /// What went wrong outside an error scope, kept for [`Self::wait_idle`].
    faults: Arc<Faults>,
    /// Pipelines and shader modules made, by [`Made`].
    made: [std::sync::atomic::AtomicU64; 3],
    /// Held by whoever draws on a GL context ([`Self::one_at_a_time`]).
    gl_turn: Mutex<()>,
    /// The operation totals every counted shader adds to, on a context
    /// made by [`Self::count_operations`].
    /// The operation counter, on a context made with `count_operations`
    /// (the `measure` feature; always `None` without it).
    pub(crate) counter: Option<crate::hook::FrameCounter>,
    /// What WGSL files were edited while it runs, on a context made with
    /// [`Self::live_shaders`].
    live: Option<crate::live::LiveShaders>,
}

/// A lost device and the errors no scope caught. wgpu's default is to
/// panic on an uncaptured error and to say nothing of a lost device; lucent
/// records both here and [`GpuContext::wait_idle`] returns them, so a GPU
/// fault ends a program with a message instead of a panic or a hang.
#[derive(Default)]
struct Faults {
    lost: Mutex<Option<String>>,
    uncaptured: Mutex<Vec<String>>,
}

impl Faults {
    fn watch(device: &wgpu::Device) -> Arc<Self> {
        let faults = Arc::new(Self::default());
        let on_lost = Arc::clone(&faults);
        device.set_device_lost_callback(move |reason, message| {
            if let Ok(mut lost) = on_lost.lost.lock() {
                *lost = Some(format!("{reason:?}: {message}"));
            }
        });
        let on_error = Arc::clone(&faults);
        device.on_uncaptured_error(Arc::new(move |e: wgpu::Error| {
            if let Ok(mut errors) = on_error.uncaptured.lock() {
                errors.push(e.to_string());
            }
        }));
        faults
    }
}

impl GpuContext {
    /// A device for offscreen rendering.
    pub fn headless(req: &AdapterRequest) -> Result<Self, GpuError> {
        let instance = wgpu::Instance::new(instance_descriptor(req.backends, None));
        let adapter = choose_adapter(&instance, req, None)?;
        Self::open(instance, adapter)
    }

    /// A device that can present to `surface_target`, plus the surface.
    ///
    /// `display` is the windowing system connection (winit's
    /// `OwnedDisplayHandle`); the GL backend needs it to present.
    pub fn windowed(
        req: &AdapterRequest,
        display: Box<dyn wgpu::wgt::WgpuHasDisplayHandle>,
        surface_target: impl Into<wgpu::SurfaceTarget<'static>>,
    ) -> Result<(Self, wgpu::Surface<'static>), GpuError> {
        let instance = wgpu::Instance::new(instance_descriptor(req.backends, Some(display)));
        let surface = instance.create_surface(surface_target).map_err(|e| GpuError::Surface(e.to_string()))?;
        let adapter = choose_adapter(&instance, req, Some(&surface))?;
        Ok((Self::open(instance, adapter)?, surface))
    }

    fn open(instance: wgpu::Instance, adapter: wgpu::Adapter) -> Result<Self, GpuError> {
        // Ask only for what lucent uses: downlevel limits run on GL ES 3.1
        // class hardware, raised to the adapter's texture sizes. Timestamp
        // queries are taken when offered, for per-pass timing, and forced
        // early depth tests, for counting only the fragments a GPU shades
        // (`count_operations`).
        let mut limits = wgpu::Limits::downlevel_defaults().using_resolution(adapter.limits());
        // Counting (`count_operations`) binds one more storage buffer per
        // pipeline than the pipeline's own, which downlevel limits leave
        // no room for in the AO passes.
        let stage = adapter.limits().max_storage_buffers_per_shader_stage;
        limits.max_storage_buffers_per_shader_stage = limits.max_storage_buffers_per_shader_stage.max(stage.min(8));
        // The adapter's own format features are taken too, so that its
        // multisample counts beyond WebGPU's guaranteed 1 and 4 (2 and 8 on
        // most hardware) can be asked for (`sample_counts`).
        let features = adapter.features()
            & (wgpu::Features::TIMESTAMP_QUERY
                | wgpu::Features::SHADER_EARLY_DEPTH_TEST
                | wgpu::Features::TEXTURE_ADAPTER_SPECIFIC_FORMAT_FEATURES);
        let desc = wgpu::DeviceDescriptor {
            label: Some("lucent"),
            required_features: features,
            required_limits: limits,
            ..Default::default()
        };
        let (device, queue) = pollster::block_on(adapter.request_device(&desc)).map_err(|source| {
            match source.to_string().to_ascii_lowercase().contains("memory") {
                // A process at its memory limit cannot even open a device.
                true => {
                    GpuError::OutOfMemory { what: format!("opening {}", describe(&adapter.get_info())), bytes: None }
                }
                false => GpuError::Device { adapter: describe(&adapter.get_info()), source },
            }
        })?;
        let faults = Faults::watch(&device);
        crate::gl_seamless::enable(&device);
        Ok(Self {
            instance,
            adapter,
            device,
            queue,
            faults,
            made: Default::default(),
            gl_turn: Mutex::new(()),
            counter: None,
            live: None,
        })
    }

    /// This context, from now on remembering which of lucent's WGSL files
    /// each module it compiles holds, so that a file edited while the
    /// program runs can be checked and taken ([`crate::live`]): what a demo
    /// window makes.
    pub fn live_shaders(self) -> Self {
        self.live_shaders_with(&[])
    }

    /// [`Self::live_shaders`], also knowing the WGSL files of crates built
    /// on this one (`(path, text)`, as `lucent_multipass::wgsl_files()`), so
    /// that their edits are taken too.
    pub fn live_shaders_with(mut self, more: &[(&'static str, &'static str)]) -> Self {
        self.live = Some(crate::live::LiveShaders::with_files(more));
        self
    }

    /// The live-shader record, on a context made with [`Self::live_shaders`].
    pub fn live(&self) -> Option<&crate::live::LiveShaders> {
        self.live.as_ref()
    }

    pub(crate) fn counter(&self) -> Option<&crate::hook::FrameCounter> {
        self.counter.as_ref()
    }

    /// The samples per pixel this device can draw into a colour target of
    /// `format` with a [`crate::DEPTH_FORMAT`] depth buffer and resolve,
    /// ascending (1 always). Asked of the device, not assumed: without the
    /// adapter-specific format features only WebGPU's guaranteed counts are.
    pub fn sample_counts(&self, format: wgpu::TextureFormat) -> Vec<u32> {
        let features = |f: wgpu::TextureFormat| {
            if self.device.features().contains(wgpu::Features::TEXTURE_ADAPTER_SPECIFIC_FORMAT_FEATURES) {
                self.adapter.get_texture_format_features(f)
            } else {
                f.guaranteed_format_features(self.device.features())
            }
        };
        let (color, depth) = (features(format), features(crate::DEPTH_FORMAT));
        let resolvable = color.flags.contains(wgpu::TextureFormatFeatureFlags::MULTISAMPLE_RESOLVE);
        color
            .flags
            .supported_sample_counts()
            .into_iter()
            .filter(|&n| n == 1 || (resolvable && depth.flags.sample_count_supported(n)))
            .collect()
    }

    /// `samples` if this device can draw `format` with that many samples a
    /// pixel ([`Self::sample_counts`]), else an error naming the counts it can.
    pub fn check_samples(&self, format: wgpu::TextureFormat, samples: u32) -> Result<u32, GpuError> {
        let supported = self.sample_counts(format);
        if supported.contains(&samples) {
            Ok(samples)
        } else {
            Err(GpuError::SampleCount { samples, format, adapter: self.describe(), supported })
        }
    }

    /// "Vulkan: llvmpipe (LLVM 15.0.6, 256 bits) \[Cpu\]".
    pub fn describe(&self) -> String {
        describe(&self.adapter.get_info())
    }

    /// The backend in use.
    pub fn backend(&self) -> wgpu::Backend {
        self.adapter.get_info().backend
    }

    /// Blocks until the GPU has finished all submitted work, then reports a
    /// lost device ([`GpuError::DeviceLost`]) or the first error no scope
    /// caught since the last call ([`GpuError::Validation`]).
    ///
    /// On GL it holds wgpu-hal's one context lock for the whole wait, which
    /// other threads' calls give up on after 6 s: threads sharing a GL
    /// context take turns ([`Self::one_at_a_time`]).
    pub fn wait_idle(&self) -> Result<(), GpuError> {
        let polled = self.device.poll(wgpu::PollType::wait_indefinitely());
        self.fault()?;
        polled.map(|_| ()).map_err(|e| GpuError::Readback(e.to_string()))
    }

    /// A buffer holding `contents` (padded to 4 bytes), for `usage` (plus
    /// `COPY_DST`). Written through the queue rather than mapped at
    /// creation as `wgpu::util::DeviceExt::create_buffer_init` does, which
    /// panics on a lost device; here a lost device shows at the next
    /// [`Self::wait_idle`] instead.
    pub fn buffer_with(&self, label: &str, contents: &[u8], usage: wgpu::BufferUsages) -> wgpu::Buffer {
        let size =
            (contents.len() as u64).next_multiple_of(wgpu::COPY_BUFFER_ALIGNMENT).max(wgpu::COPY_BUFFER_ALIGNMENT);
        let buffer = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size,
            usage: usage | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        if !contents.is_empty() {
            let mut padded = contents.to_vec();
            padded.resize(size as usize, 0);
            self.queue.write_buffer(&buffer, 0, &padded);
        }
        buffer
    }

    /// A lost device, or the first error no scope caught (which it clears).
    pub fn fault(&self) -> Result<(), GpuError> {
        if let Some(reason) = self.faults.lost.lock().ok().and_then(|l| l.clone()) {
            return Err(GpuError::DeviceLost { reason });
        }
        let first = self.faults.uncaptured.lock().ok().and_then(|mut e| (!e.is_empty()).then(|| e.remove(0)));
        match first {
            Some(message) => Err(classify("a GPU command outside any error scope", message)),
            None => Ok(()),
        }
    }

    /// Whether the device was lost, after a poll that lets wgpu report it.
    fn is_lost(&self) -> bool {
        let _ = self.device.poll(wgpu::PollType::Poll);
        self.faults.lost.lock().ok().is_some_and(|l| l.is_some())
    }

    /// On GL, this context's turn: held for a whole piece of GPU work (a
    /// headless frame, from making its resources to reading it back), so
    /// that threads sharing the context take turns. wgpu-hal keeps the one
    /// GL context behind a lock that a call gives up on, with a panic, after
    /// 6 s, and one long submission (dynamicao's extremes on a loaded
    /// machine) holds it that long; a thread waiting for its turn here
    /// waits without a limit. `None` on other backends, whose devices are
    /// used from many threads at once. Not re-entrant: take it once, at the
    /// top (lucent-lecture's `render_frames_from` does).
    pub fn one_at_a_time(&self) -> Option<std::sync::MutexGuard<'_, ()>> {
        (self.backend() == wgpu::Backend::Gl).then(|| self.gl_turn.lock().unwrap_or_else(|e| e.into_inner()))
    }

    /// Counts a pipeline or shader module about to be made with `device`
    /// (this context's) and hands `device` back: every creation in
    /// lucent-gpu goes through here, so a test can assert that frames
    /// after the first make none ([`Self::made`]).
    pub fn tally<'a>(&self, what: Made, device: &'a wgpu::Device) -> &'a wgpu::Device {
        let i = what as usize;
        self.made[i].fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        device
    }

    /// How many render pipelines, compute pipelines and shader modules this
    /// context has made so far. Drawing a frame again with nothing changed
    /// must make none: a driver compiles each one (lavapipe, per pass).
    pub fn made(&self) -> MadeCounts {
        let read = |m: Made| self.made[m as usize].load(std::sync::atomic::Ordering::Relaxed);
        MadeCounts {
            render_pipelines: read(Made::RenderPipeline),
            compute_pipelines: read(Made::ComputePipeline),
            shader_modules: read(Made::ShaderModule),
        }
    }

    /// Runs `f` inside a validation error scope, turning wgpu's validation
    /// errors (which would otherwise panic) into [`GpuError::Validation`].
    pub fn checked<T>(&self, what: &str, f: impl FnOnce(&wgpu::Device) -> T) -> Result<T, GpuError> {
        // Internal errors too: a backend that cannot translate a shader (GLSL
        // lacks some WGSL) reports it as one, and it must be an error, not a panic.
        let internal = self.device.push_error_scope(wgpu::ErrorFilter::Internal);
        let validation = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let value = f(&self.device);
        let first = pollster::block_on(validation.pop());
        let second = pollster::block_on(internal.pop());
        match first.or(second) {
            None => Ok(value),
            // On a lost device every object is invalid: say what happened
            // rather than what it broke (a poll runs the lost callback).
            Some(_) if self.is_lost() => {
                let reason = self.faults.lost.lock().ok().and_then(|l| l.clone()).unwrap_or_default();
                Err(GpuError::DeviceLost { reason })
            }
            Some(e) => Err(classify(what, e.to_string())),
        }
    }
}

/// wgpu's error as lucent's: running out of memory is said as that (wgpu
/// reports a texture or buffer the driver could not allocate as a
/// validation error whose message says "Out of Memory").
fn classify(what: &str, message: String) -> GpuError {
    if message.to_ascii_lowercase().contains("out of memory") {
        GpuError::OutOfMemory { what: what.to_string(), bytes: None }
    } else {
        GpuError::Validation { what: what.to_string(), message }
    }
}

/// Every adapter wgpu finds on `backends`, described, in wgpu's order.
pub fn available_adapters(backends: wgpu::Backends) -> Vec<String> {
    let instance = wgpu::Instance::new(instance_descriptor(backends, None));
    pollster::block_on(instance.enumerate_adapters(backends)).iter().map(|a| describe(&a.get_info())).collect()
}

fn instance_descriptor(
    backends: wgpu::Backends,
    display: Option<Box<dyn wgpu::wgt::WgpuHasDisplayHandle>>,
) -> wgpu::InstanceDescriptor {
    let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
    desc.backends = backends;
    desc.flags = wgpu::InstanceFlags::from_build_config().with_env();
    desc.display = display;
    desc
}

fn describe(info: &wgpu::AdapterInfo) -> String {
    let mut s = format!("{:?}: {}", info.backend, info.name);
    if !info.driver_info.is_empty() {
        let _ = write!(s, " ({})", info.driver_info);
    }
    let _ = write!(s, " [{:?}]", info.device_type);
    s
}

/// Picks deterministically: a name match if one was asked for, then real
/// GPUs before software ones, then Vulkan before GL.
fn choose_adapter(
    instance: &wgpu::Instance,
    req: &AdapterRequest,
    surface: Option<&wgpu::Surface<'_>>,
) -> Result<wgpu::Adapter, GpuError> {
    let adapters = pollster::block_on(instance.enumerate_adapters(req.backends));
    let wanted = req.adapter_name.as_deref().map(str::to_lowercase);
    let rank = |a: &wgpu::Adapter| {
        let info = a.get_info();
        let device = match info.device_type {
            wgpu::DeviceType::DiscreteGpu => 0,
            wgpu::DeviceType::IntegratedGpu => 1,
            wgpu::DeviceType::VirtualGpu => 2,
            wgpu::DeviceType::Cpu => 3,
            wgpu::DeviceType::Other => 4,
        };
        let backend = match info.backend {
            wgpu::Backend::Vulkan | wgpu::Backend::Metal | wgpu::Backend::Dx12 => 0,
            _ => 1,
        };
        (device, backend)
    };
    let chosen = adapters
        .iter()
        .filter(|a| wanted.as_ref().is_none_or(|w| a.get_info().name.to_lowercase().contains(w)))
        .filter(|a| surface.is_none_or(|s| a.is_surface_supported(s)))
        .min_by_key(|a| rank(a))
        .cloned();
    chosen.ok_or_else(|| {
        // A fresh instance over every backend, so the message also lists
        // adapters that the request's backends excluded.
        let all = available_adapters(wgpu::Backends::all());
        let available = if all.is_empty() { "none".to_string() } else { all.join("; ") };
        GpuError::NoAdapter {
            backends: format!("{:?}", req.backends),
            name_note: req
                .adapter_name
                .as_ref()
                .map(|n| format!(" matching WGPU_ADAPTER_NAME={n:?}"))
                .unwrap_or_default(),
            available,
            hint: install_hint(req.backends),
        }
    })
}

/// What [`GpuContext::tally`] counts.
#[derive(Clone, Copy, Debug)]
pub enum Made {
    /// A render pipeline.
    RenderPipeline = 0,
    /// A compute pipeline.
    ComputePipeline = 1,
    /// A shader module.
    ShaderModule = 2,
}

/// Pipelines and shader modules a context has made ([`GpuContext::made`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct MadeCounts {
    /// Render pipelines.
    pub render_pipelines: u64,
    /// Compute pipelines.
    pub compute_pipelines: u64,
    /// Shader modules.
    pub shader_modules: u64,
}
