//! The window's overlay: every knob as a widget made from the demo's knob
//! table, the frame and pass times with their intervals, and what became of
//! each pass this frame.
//!
//! It is plain egui over a [`Knobs`] and a few read-only facts, with no
//! window in it, so the same panel is drawn in the window and, for its
//! snapshot test, into an offscreen target ([`crate::gui::Painter`]).

use crate::{KnobKind, KnobValue, Knobs, PassStatus, PlannedPass};
use egui::{Color32, RichText};
use lucent_eval::{Interval, RecentFrames};

/// What the overlay shows besides the knobs.
pub struct OverlayView<'a> {
    /// The demo's name.
    pub demo: &'static str,
    /// The adapter, as `GpuContext::describe` gives it.
    pub adapter: &'a str,
    /// The last frames' wall and pass times.
    pub recent: &'a RecentFrames,
    /// Each pass of the last frame and what became of it.
    pub passes: &'a [PlannedPass],
    /// Automatic quality: `None` where the demo has none, else whether it is on.
    pub auto: Option<bool>,
    /// Lines to show under the panel's title (errors and their fixes).
    pub messages: &'a [String],
    /// What the window watches of the demo's WGSL, one line.
    pub shaders: &'a str,
    /// The live error: `None` where the demo has no ground truth to offer.
    pub truth: Option<TruthView<'a>>,
}

/// What the overlay shows of the live error.
pub struct TruthView<'a> {
    /// Whether it is on.
    pub on: bool,
    /// Which ground truth (shown when it is on).
    pub name: &'a str,
    /// The knobs the GPU's image of the comparison was drawn with
    /// (`view=visibility`), where it is not the frame on screen.
    pub gpu_view: &'a str,
    /// "pass 3 of 16, 4.2 s", or why it stopped.
    pub progress: &'a str,
    /// FLIP of the GPU's image against it so far.
    pub stats: Option<lucent_eval::FlipStats>,
    /// The GPU's image, the truth so far and FLIP's error map, as egui textures.
    pub images: Option<[egui::TextureId; 3]>,
    /// The images' size in pixels.
    pub size: [f32; 2],
}

/// What the user asked for through the overlay this frame.
#[derive(Clone, Debug, PartialEq)]
pub enum Action {
    /// One or more knobs changed (already written to the knobs).
    KnobsChanged,
    /// Every knob back to its default.
    Reset,
    /// Automatic quality on or off (the A key's button).
    ToggleAuto,
    /// Write a screenshot (the F12 key's button).
    Screenshot,
    /// The live error on or off (the G key's check box).
    ToggleTruth,
    /// Load `path` into file knob `index` (the field's Load button or Enter).
    LoadFile {
        /// The knob.
        index: usize,
        /// What was typed.
        path: String,
    },
}

/// The overlay's own state between frames: whether it is shown and what is
/// typed in the file fields.
pub struct Overlay {
    /// F1 hides and shows it.
    pub visible: bool,
    /// The text of each knob's file field (empty for other knobs).
    file_fields: Vec<String>,
    /// Where the panel was drawn by the last [`Self::show`], in points.
    pub panel: Option<egui::Rect>,
    /// How the live error is shown: the three images side by side, or the
    /// GPU's and the truth's split at `split` of the width.
    pub side_by_side: bool,
    /// Where the split view cuts, 0 to 1.
    pub split: f32,
    /// Where each knob's widget was drawn by the last [`Self::show`], in
    /// points, by knob name (and each open drop-down's items as
    /// `knob=choice`, the buttons by their labels): what the window's tests
    /// click on (`LUCENT_OVERLAY_LAYOUT`).
    pub layout: Vec<(String, egui::Rect)>,
}

/// The overlay's look: compact, and an opaque panel with square corners
/// and no shadow, so that the window can lay its cached image over a frame
/// as a plain copy of one rectangle (see `window::layer`).
pub fn style(ctx: &egui::Context) {
    ctx.all_styles_mut(|s| {
        s.spacing.item_spacing = egui::vec2(6.0, 3.0);
        s.spacing.interact_size.y = 16.0;
        s.visuals.window_fill = Color32::from_gray(24);
        s.visuals.window_corner_radius = egui::CornerRadius::ZERO;
        s.visuals.window_shadow = egui::Shadow::NONE;
        s.visuals.popup_shadow = egui::Shadow::NONE;
    });
}

/// Frames the timing figures are taken over.
pub const RECENT_FRAMES: usize = 32;

impl Overlay {
    /// An overlay for `knobs`, shown or hidden, each file field holding its
    /// knob's path.
    pub fn new(knobs: &Knobs, visible: bool) -> Self {
        let mut o =
            Self { visible, file_fields: Vec::new(), panel: None, layout: Vec::new(), side_by_side: true, split: 0.5 };
        o.sync_files(knobs);
        o
    }

    /// Puts each file knob's path into its field (after a reset or a load
    /// from elsewhere, such as a dropped file).
    pub fn sync_files(&mut self, knobs: &Knobs) {
        self.file_fields = (0..knobs.specs().len()).map(|i| knobs.path_at(i).unwrap_or_default().to_string()).collect();
    }

    /// Draws the panel and applies widget edits to `knobs`; returns what
    /// else was asked for. [`Self::panel`] then holds where the panel is.
    pub fn show(&mut self, ctx: &egui::Context, view: &OverlayView<'_>, knobs: &mut Knobs) -> Vec<Action> {
        let mut actions = Vec::new();
        self.panel = None;
        self.layout.clear();
        if !self.visible {
            return actions;
        }
        let height = ctx.content_rect().height() - 24.0;
        let shown = egui::Window::new(format!("lucent · {}", view.demo))
            .default_pos([8.0, 8.0])
            // One width, whatever the figures say: a panel that widened as
            // a time grew a digit would re-wrap its lines and move every
            // widget under the pointer (egui windows only ever grow).
            .min_width(PANEL_WIDTH)
            .max_width(PANEL_WIDTH)
            .default_height(height.max(120.0))
            .max_height(height.max(120.0))
            .resizable(true)
            .collapsible(true)
            .vscroll(true)
            .show(ctx, |ui| {
                for m in view.messages {
                    ui.label(RichText::new(m).color(Color32::from_rgb(255, 140, 120)));
                }
                // One line, whatever the adapter's name: the full name on hover.
                ui.add(egui::Label::new(RichText::new(view.adapter).small()).truncate());
                ui.horizontal(|ui| {
                    let reset = ui.button("Reset knobs").on_hover_text("R: every knob back to its default");
                    self.layout.push(("Reset knobs".into(), reset.rect));
                    if reset.clicked() {
                        actions.push(Action::Reset);
                    }
                    if let Some(on) = view.auto {
                        let label = if on { "Auto quality: on" } else { "Auto quality" };
                        let help = "A: the cheapest setting within --set quality=auto:ERR's budget, or back";
                        let auto = ui.selectable_label(on, label).on_hover_text(help);
                        self.layout.push(("Auto quality".into(), auto.rect));
                        if auto.clicked() {
                            actions.push(Action::ToggleAuto);
                        }
                    }
                    let shot = ui.button("Screenshot").on_hover_text("F12: a PNG that --replay renders again");
                    self.layout.push(("Screenshot".into(), shot.rect));
                    if shot.clicked() {
                        actions.push(Action::Screenshot);
                    }
                });
                if let Some(t) = &view.truth {
                    let mut on = t.on;
                    let check = ui.checkbox(&mut on, "Compare with the ground truth (G)");
                    self.layout.push(("ground truth".into(), check.rect));
                    if check.changed() {
                        actions.push(Action::ToggleTruth);
                    }
                }
                egui::CollapsingHeader::new("Knobs").default_open(true).show(ui, |ui| {
                    self.knob_grid(ui, knobs, &mut actions);
                });
                egui::CollapsingHeader::new("Frame").default_open(true).show(ui, |ui| {
                    timing(ui, view);
                });
                ui.small("F1 hides this panel; drag outside it to orbit, wheel to zoom");
            });
        self.panel = shown.map(|r| r.response.rect);
        if let Some(t) = view.truth.as_ref().filter(|t| t.on) {
            self.truth_window(ctx, t);
        }
        actions
    }

    /// The live error's window: which truth, how far it has come, FLIP,
    /// and the GPU's image, the truth and the difference.
    fn truth_window(&mut self, ctx: &egui::Context, t: &TruthView<'_>) {
        let screen = ctx.content_rect();
        // Beside the panel, not under it.
        // (The rect egui reports is inside the panel's frame and stroke.)
        let left = self.panel.map_or(screen.width() * 0.5, |p| p.right() + 20.0);
        egui::Window::new("Ground truth")
            .default_pos([left, 8.0])
            .default_width((screen.width() - left - 8.0).max(160.0))
            .resizable(true)
            .show(ctx, |ui| {
                ui.label(RichText::new(t.name).small());
                if !t.gpu_view.is_empty() {
                    ui.small(format!("against the GPU's {}", t.gpu_view));
                }
                ui.label(t.progress);
                if let Some(s) = t.stats {
                    ui.strong(format!("FLIP mean {:.4}, 99th percentile {:.4}", s.mean, s.p99));
                }
                ui.horizontal(|ui| {
                    ui.radio_value(&mut self.side_by_side, true, "GPU | truth | difference");
                    ui.radio_value(&mut self.side_by_side, false, "split");
                });
                let Some([gpu, truth, difference]) = t.images else { return };
                let width = ui.available_width();
                if self.side_by_side {
                    let each = ((width - 12.0) / 3.0).max(16.0);
                    let size = egui::vec2(each, each * t.size[1] / t.size[0].max(1.0));
                    ui.horizontal(|ui| {
                        for id in [gpu, truth, difference] {
                            ui.add(egui::Image::new((id, size)));
                        }
                    });
                    ui.small("left to right: the GPU, the ground truth, FLIP's error (black: none)");
                } else {
                    ui.add(egui::Slider::new(&mut self.split, 0.0..=1.0).text("GPU | truth"));
                    let size = egui::vec2(width, width * t.size[1] / t.size[0].max(1.0));
                    let (rect, _) = ui.allocate_exact_size(size, egui::Sense::hover());
                    let cut = rect.left() + rect.width() * self.split;
                    let (left, right) = (rect.with_max_x(cut), rect.with_min_x(cut));
                    let uv = |a: f32, b: f32| egui::Rect::from_min_max(egui::pos2(a, 0.0), egui::pos2(b, 1.0));
                    ui.painter().image(gpu, left, uv(0.0, self.split), Color32::WHITE);
                    ui.painter().image(truth, right, uv(self.split, 1.0), Color32::WHITE);
                    ui.painter().vline(cut, rect.y_range(), egui::Stroke::new(1.0, Color32::WHITE));
                }
            });
    }

    fn knob_grid(&mut self, ui: &mut egui::Ui, knobs: &mut Knobs, actions: &mut Vec<Action>) {
        let specs = knobs.specs().to_vec();
        let mut layout = Vec::new();
        egui::Grid::new("knobs").num_columns(2).striped(true).show(ui, |ui| {
            for (i, spec) in specs.iter().enumerate() {
                ui.label(spec.name).on_hover_text(spec.help);
                let Some(value) = knobs.value_at(i) else { continue };
                let cell = ui.scope(|ui| match spec.kind {
                    KnobKind::File => {
                        self.file_field(ui, i, actions);
                        None
                    }
                    _ => widget(ui, spec, value, &mut layout),
                });
                layout.push((spec.name.to_string(), cell.response.rect));
                // The widgets keep within the knob's range, so `put` only
                // refuses what a widget cannot produce.
                if let Some(v) = cell.inner
                    && knobs.put(i, v).is_ok()
                {
                    actions.push(Action::KnobsChanged);
                }
                ui.end_row();
            }
        });
        self.layout.extend(layout);
    }

    fn file_field(&mut self, ui: &mut egui::Ui, index: usize, actions: &mut Vec<Action>) {
        let Some(text) = self.file_fields.get_mut(index) else { return };
        ui.horizontal(|ui| {
            let field = ui.add(egui::TextEdit::singleline(text).hint_text("a file, or drop one").desired_width(150.0));
            let entered = field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
            if ui.button("Load").clicked() || entered {
                actions.push(Action::LoadFile { index, path: text.trim().to_string() });
            }
        });
    }
}

/// The widget of a knob that is not a file, and the value it was moved to.
/// A choice's drop-down items are added to `layout` as `name=choice`.
fn widget(
    ui: &mut egui::Ui,
    spec: &crate::KnobSpec,
    value: KnobValue,
    layout: &mut Vec<(String, egui::Rect)>,
) -> Option<KnobValue> {
    match (&spec.kind, value) {
        (KnobKind::Float { min, max, .. }, KnobValue::Float(old)) => {
            let (wide, mut x) = (*min > 0.0 && max / min > 1000.0, old);
            // No egui `step_by`: it rounds a value that is off its grid (a
            // default of 35 on steps of 15 from -180) and calls that a
            // change. The knob's own grid is applied to what the user moved.
            let changed = ui.add(egui::Slider::new(&mut x, *min..=*max).logarithmic(wide)).changed();
            let x = if wide { x } else { spec.on_grid(x) };
            (changed && x != old).then_some(KnobValue::Float(x))
        }
        (KnobKind::Int { min, max }, KnobValue::Int(mut x)) => {
            let wide = (max - min) > 10_000;
            ui.add(egui::Slider::new(&mut x, *min..=*max).logarithmic(wide)).changed().then_some(KnobValue::Int(x))
        }
        (KnobKind::Bool, KnobValue::Bool(mut b)) => ui.checkbox(&mut b, "").changed().then_some(KnobValue::Bool(b)),
        (KnobKind::Choice(names), KnobValue::Choice(mut c)) => {
            let before = c;
            egui::ComboBox::from_id_salt(spec.name).selected_text(names.get(c).copied().unwrap_or("?")).show_ui(
                ui,
                |ui| {
                    for (j, name) in names.iter().enumerate() {
                        let item = ui.selectable_value(&mut c, j, *name);
                        layout.push((format!("{}={name}", spec.name), item.rect));
                    }
                },
            );
            (c != before).then_some(KnobValue::Choice(c))
        }
        (KnobKind::Color { max }, KnobValue::Color(rgb)) => color(ui, rgb, *max),
        _ => None,
    }
}

/// A colour knob: egui's picker (linear RGB) where channels stop at 1, three
/// numbers beside a swatch where they go further (a light's intensity, an
/// index ratio).
fn color(ui: &mut egui::Ui, rgb: [f64; 3], max: f64) -> Option<KnobValue> {
    if max == 1.0 {
        let mut c = rgb.map(|x| x as f32);
        return ui.color_edit_button_rgb(&mut c).changed().then(|| KnobValue::Color(c.map(f64::from)));
    }
    let mut c = rgb;
    let mut changed = false;
    ui.horizontal(|ui| {
        let swatch = egui::Rgba::from_rgb(c[0].min(1.0) as f32, c[1].min(1.0) as f32, c[2].min(1.0) as f32);
        let (rect, _) = ui.allocate_exact_size(egui::vec2(16.0, 16.0), egui::Sense::hover());
        ui.painter().rect_filled(rect, 2.0, Color32::from(swatch));
        for x in &mut c {
            changed |= ui.add(egui::DragValue::new(x).range(0.0..=max).speed(0.01).max_decimals(3)).changed();
        }
    });
    changed.then_some(KnobValue::Color(c))
}

/// The panel's width in points: the knob grid's labels and widgets fit.
const PANEL_WIDTH: f32 = 356.0;

/// "4.21 ms [4.02, 4.63]": a median and its 95% interval.
fn ms(i: &Interval) -> String {
    format!("{:.2} ms [{:.2}, {:.2}]", i.median, i.lo, i.hi)
}

fn timing(ui: &mut egui::Ui, view: &OverlayView<'_>) {
    if !view.shaders.is_empty() {
        ui.small(view.shaders);
    }
    let frames = view.recent.len();
    match view.recent.frame() {
        Some(f) => ui.label(format!("frame {} over {frames} frames (submit to idle)", ms(&f))),
        None => ui.label("no frame yet"),
    };
    // Scrolled sideways rather than widening the panel.
    egui::ScrollArea::horizontal().id_salt("passes").show(ui, |ui| passes(ui, view));
    if !view.recent.cpu_names().is_empty() {
        egui::ScrollArea::horizontal().id_salt("cpu").show(ui, |ui| cpu_work(ui, view));
    }
}

/// The demo's CPU work per frame: its whole recording, then the parts it
/// times apart (a tree built, a shadow fit), each over the frames that did
/// it: what a frame costs before the GPU sees it.
fn cpu_work(ui: &mut egui::Ui, view: &OverlayView<'_>) {
    let names = view.recent.cpu_names();
    egui::Grid::new("cpu").num_columns(2).striped(true).show(ui, |ui| {
        ui.strong("CPU work");
        ui.strong("time, median [95%]");
        ui.end_row();
        for name in names {
            ui.label(name);
            match view.recent.cpu(name) {
                Some(i) => ui.label(format!("{} ({} runs)", ms(&i), view.recent.cpu_runs(name))),
                None => ui.label("not timed"),
            };
            ui.end_row();
        }
    });
}

fn passes(ui: &mut egui::Ui, view: &OverlayView<'_>) {
    egui::Grid::new("passes").num_columns(3).striped(true).show(ui, |ui| {
        ui.strong("pass");
        ui.strong("this frame");
        ui.strong("GPU time, median [95%]");
        ui.end_row();
        for PlannedPass { name, status } in view.passes {
            ui.label(name);
            let (text, colour) = match status {
                PassStatus::Run => ("ran", Color32::from_rgb(140, 220, 140)),
                PassStatus::Culled => ("culled", Color32::from_rgb(170, 170, 170)),
                PassStatus::UpToDate => ("kept", Color32::from_rgb(140, 190, 255)),
            };
            ui.label(RichText::new(text).color(colour));
            match view.recent.pass(name) {
                Some(i) => ui.label(format!("{} ({} runs)", ms(&i), view.recent.pass_runs(name))),
                // The cached panel copied onto the surface: a copy, no pass to time.
                None if name == "overlay" => ui.label("copied, not a pass"),
                // A pass the frame does on the CPU (the disc tree's build).
                None if name.ends_with("(CPU)") => ui.label("CPU work, below"),
                None => ui.label("not timed"),
            };
            ui.end_row();
        }
    });
}
