//! The interactive window: orbit camera, knob keys, redraw on change.

use crate::{Demo, DemoError, Frame, FrameTarget, FrameTimes, Knobs, Options, Orbit, adapter_request};
use lucent_gpu::{GpuContext, PassTimer, wgpu};
use std::sync::Arc;
use std::time::Instant;
use winit::application::ApplicationHandler;
use winit::event::{ElementState, MouseButton, MouseScrollDelta, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::keyboard::{Key, NamedKey};
use winit::window::{Window, WindowId};

const KEYS: &str = "keys: drag = orbit, wheel = zoom, Tab / Shift+Tab = select knob, \
Up / Down (or + / -) = change it, R = reset knobs, A = automatic quality on / off \
(with --set quality=auto:ERR), Esc = quit";

struct Running<D: Demo> {
    window: Arc<Window>,
    ctx: GpuContext,
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
    depth: wgpu::TextureView,
    demo: D,
    timer: PassTimer,
}

struct App<D: Demo> {
    opts: Options,
    knobs: Knobs,
    orbit: Orbit,
    selected: usize,
    shift: bool,
    dragging: bool,
    cursor: Option<(f64, f64)>,
    running: Option<Running<D>>,
    error: Option<DemoError>,
    times: FrameTimes,
    frames_drawn: u32,
    /// The knobs as they were before automatic quality was switched on
    /// (the A key), to go back to when it is switched off.
    manual: Option<Knobs>,
}

fn depth_view(ctx: &GpuContext, w: u32, h: u32) -> wgpu::TextureView {
    lucent_gpu::depth_texture(ctx, w, h).create_view(&Default::default())
}

impl<D: Demo> App<D> {
    fn open(&mut self, event_loop: &ActiveEventLoop) -> Result<Running<D>, DemoError> {
        let (w, h) = self.opts.size;
        let attrs = Window::default_attributes()
            .with_title(format!("lucent: {}", D::NAME))
            .with_inner_size(winit::dpi::PhysicalSize::new(w, h));
        let window = Arc::new(event_loop.create_window(attrs).map_err(|e| DemoError::Window(e.to_string()))?);
        let display = Box::new(event_loop.owned_display_handle());
        let (ctx, surface) = GpuContext::windowed(&adapter_request(&self.opts)?, display, window.clone())?;
        let size = window.inner_size();
        let mut config = surface
            .get_default_config(&ctx.adapter, size.width.max(1), size.height.max(1))
            .ok_or_else(|| DemoError::Window(format!("{} cannot present to this window", ctx.describe())))?;
        // Shading is linear; an sRGB surface encodes it, as the offscreen
        // targets do, so the window and the PNG look the same.
        let caps = surface.get_capabilities(&ctx.adapter);
        if let Some(srgb) = caps.formats.iter().copied().find(wgpu::TextureFormat::is_srgb) {
            config.format = srgb;
        } else {
            eprintln!("{}: no sRGB surface format; colours will look darker than in --out images", D::NAME);
        }
        surface.configure(&ctx.device, &config);
        let depth = depth_view(&ctx, config.width, config.height);
        let demo = D::new(&ctx, config.format, &self.knobs)?;
        println!("{}: {} on {}", D::NAME, KEYS, ctx.describe());
        let extra = D::extra_keys();
        if !extra.is_empty() {
            println!("{}: {extra}", D::NAME);
        }
        println!("{}: selected {}", D::NAME, self.knobs.describe(self.selected));
        let timer = PassTimer::new(&ctx, 32);
        Ok(Running { window, ctx, surface, config, depth, demo, timer })
    }

    fn redraw(&mut self) -> Result<(), DemoError> {
        let Some(r) = self.running.as_mut() else { return Ok(()) };
        let frame = match r.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(t) | wgpu::CurrentSurfaceTexture::Suboptimal(t) => t,
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                r.surface.configure(&r.ctx.device, &r.config);
                r.window.request_redraw();
                return Ok(());
            }
            _ => return Ok(()),
        };
        let view = frame.texture.create_view(&Default::default());
        let target = FrameTarget {
            color: &view,
            format: r.config.format,
            depth: &r.depth,
            size: (r.config.width, r.config.height),
        };
        let camera = self.orbit.camera(target.aspect());
        let start = Instant::now();
        r.timer.begin_frame();
        let mut encoder = r.ctx.device.create_command_encoder(&Default::default());
        r.demo.render(&camera, Frame { ctx: &r.ctx, target: &target, encoder: &mut encoder, timer: &mut r.timer })?;
        r.timer.resolve(&mut encoder);
        r.ctx.queue.submit([encoder.finish()]);
        r.demo.submitted();
        r.ctx.wait_idle()?;
        let wall = start.elapsed();
        self.times.push(wall, &r.timer.read(&r.ctx)?);
        r.ctx.queue.present(frame);
        self.frames_drawn += 1;
        Ok(())
    }

    fn key(&mut self, key: &Key, event_loop: &ActiveEventLoop) -> Result<(), DemoError> {
        let count = self.knobs.specs().len();
        let before = self.knobs.clone();
        match key {
            Key::Named(NamedKey::Escape) => event_loop.exit(),
            Key::Named(NamedKey::Tab) if count > 0 => {
                self.selected =
                    if self.shift { (self.selected + count - 1) % count } else { (self.selected + 1) % count };
                println!("{}: selected {}", D::NAME, self.knobs.describe(self.selected));
            }
            Key::Named(NamedKey::ArrowUp) => self.knobs.nudge(self.selected, 1),
            Key::Named(NamedKey::ArrowDown) => self.knobs.nudge(self.selected, -1),
            Key::Character(c) => match c.as_str() {
                "+" | "=" => self.knobs.nudge(self.selected, 1),
                "-" | "_" => self.knobs.nudge(self.selected, -1),
                "r" | "R" => self.knobs.reset(),
                "a" | "A" => self.toggle_auto()?,
                _ => {}
            },
            _ => {}
        }
        if self.knobs != before {
            println!("{}: {}", D::NAME, self.knobs.describe(self.selected));
            if let Some(r) = self.running.as_mut() {
                r.demo.knobs_changed(&mut self.knobs)?;
                r.window.request_redraw();
            }
        }
        Ok(())
    }

    fn start_auto(&mut self) -> Result<(), DemoError> {
        self.toggle_auto()?;
        if let Some(r) = self.running.as_mut() {
            r.demo.knobs_changed(&mut self.knobs)?;
        }
        Ok(())
    }

    /// The A key: the cheapest setting within the budget for the scene as
    /// the knobs now describe it, or back to the knobs from before.
    fn toggle_auto(&mut self) -> Result<(), DemoError> {
        if let Some(manual) = self.manual.take() {
            self.knobs = manual;
            println!("{}: automatic quality off", D::NAME);
            return Ok(());
        }
        let (Some(budget), Some(space)) = (self.opts.quality, D::quality_space(&self.knobs)) else {
            let why = if D::quality_space(&self.knobs).is_some() {
                "start it with --set quality=auto:ERR to give the error budget"
            } else {
                "this demo has no quality knobs to choose"
            };
            println!("{}: automatic quality: {why}", D::NAME);
            return Ok(());
        };
        let Some(r) = self.running.as_ref() else { return Ok(()) };
        println!("{}: measuring the quality sweep on this scene (cached for next time)...", D::NAME);
        let choice = crate::choose::<D>(&r.ctx, &self.knobs, budget, (r.config.width, r.config.height))?;
        print!("{}", choice.describe(D::NAME, budget, space.error));
        self.manual = Some(self.knobs.clone());
        for s in &choice.chosen.sets {
            self.knobs.set(s)?;
        }
        Ok(())
    }

    fn handle(&mut self, event_loop: &ActiveEventLoop, event: WindowEvent) -> Result<(), DemoError> {
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::Resized(size) => {
                if let Some(r) = self.running.as_mut() {
                    if size.width > 0 && size.height > 0 {
                        r.config.width = size.width;
                        r.config.height = size.height;
                        r.surface.configure(&r.ctx.device, &r.config);
                        r.depth = depth_view(&r.ctx, size.width, size.height);
                        r.window.request_redraw();
                    }
                }
            }
            WindowEvent::RedrawRequested => {
                self.redraw()?;
                // With --frames N the window draws N frames back to back and
                // exits; otherwise it redraws only when something changed.
                if self.opts.frames > 1 {
                    if self.frames_drawn >= self.opts.frames {
                        event_loop.exit();
                    } else if let Some(r) = &self.running {
                        r.window.request_redraw();
                    }
                } else if let Some(r) = self.running.as_ref().filter(|r| r.demo.animating()) {
                    r.window.request_redraw();
                }
            }
            WindowEvent::ModifiersChanged(m) => self.shift = m.state().shift_key(),
            WindowEvent::KeyboardInput { event, .. } if event.state == ElementState::Pressed => {
                self.key(&event.logical_key, event_loop)?
            }
            WindowEvent::MouseInput { state, button: MouseButton::Left, .. } => {
                self.dragging = state == ElementState::Pressed
            }
            WindowEvent::CursorMoved { position, .. } => {
                if let (true, Some((x, y))) = (self.dragging, self.cursor) {
                    self.orbit.drag((position.x - x) as f32, (position.y - y) as f32);
                    if let Some(r) = &self.running {
                        r.window.request_redraw();
                    }
                }
                self.cursor = Some((position.x, position.y));
            }
            WindowEvent::MouseWheel { delta, .. } => {
                let lines = match delta {
                    MouseScrollDelta::LineDelta(_, y) => y,
                    MouseScrollDelta::PixelDelta(p) => (p.y / 40.0) as f32,
                };
                self.orbit.zoom(lines);
                if let Some(r) = &self.running {
                    r.window.request_redraw();
                }
            }
            _ => {}
        }
        Ok(())
    }
}

impl<D: Demo> ApplicationHandler for App<D> {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.running.is_some() {
            return;
        }
        match self.open(event_loop) {
            Ok(r) => {
                r.window.request_redraw();
                self.running = Some(r);
                // --set quality=auto:ERR starts with automatic quality on.
                if self.opts.quality.is_some() {
                    if let Err(e) = self.start_auto() {
                        self.error = Some(e);
                        event_loop.exit();
                    }
                }
            }
            Err(e) => {
                self.error = Some(e);
                event_loop.exit();
            }
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        if let Err(e) = self.handle(event_loop, event) {
            self.error = Some(e);
            event_loop.exit();
        }
    }
}

/// `--window`: runs `D` interactively until the window closes.
pub fn run_window<D: Demo>(opts: &Options, knobs: Knobs) -> Result<(), DemoError> {
    let event_loop = EventLoop::new().map_err(|e| DemoError::Window(e.to_string()))?;
    event_loop.set_control_flow(ControlFlow::Wait);
    let mut app = App::<D> {
        opts: opts.clone(),
        knobs,
        orbit: D::initial_view(),
        selected: 0,
        shift: false,
        dragging: false,
        cursor: None,
        running: None,
        error: None,
        times: FrameTimes::default(),
        frames_drawn: 0,
        manual: None,
    };
    event_loop.run_app(&mut app).map_err(|e| DemoError::Window(e.to_string()))?;
    if let Some(e) = app.error {
        return Err(e);
    }
    if opts.frames > 1 {
        if let Some(r) = &app.running {
            app.times.set_note(r.demo.report());
            print!("{}", app.times.report(&r.demo.passes(), &r.ctx.describe()));
        }
    }
    Ok(())
}
