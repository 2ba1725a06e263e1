//! Named, typed, range-checked demo parameters: the untyped store.
//!
//! Every demo declares its knobs once, as a struct
//! ([`knob_table!`](crate::knob_table), [`crate::knob_set`]); that
//! declaration's table is what this store parses `--set name=value` with,
//! prints as `--knobs`, and lets the window's keys and widgets edit, so the
//! three can never disagree. The store works over any table, by name where
//! the user names a knob and by position otherwise; a demo never asks it
//! for a value by name, but reads its struct from it ([`Knobs::typed`]).

use crate::{DemoError, KnobId, KnobSet};
use std::fmt;

/// What values a knob takes.
#[derive(Clone, Debug, PartialEq)]
pub enum KnobKind {
    /// A real number in `min..=max`; `step` is one key press.
    Float {
        /// Smallest value.
        min: f64,
        /// Largest value.
        max: f64,
        /// Change per key press.
        step: f64,
    },
    /// An integer in `min..=max`.
    Int {
        /// Smallest value.
        min: i64,
        /// Largest value.
        max: i64,
    },
    /// On or off.
    Bool,
    /// One of a fixed list of names.
    Choice(&'static [&'static str]),
    /// An RGB colour, each channel in `0..=max`.
    Color {
        /// Largest channel value (1 for reflectances, more for lights).
        max: f64,
    },
    /// A file to read (an image, a model); empty for none. The demo opens
    /// it and reports a bad file as an error naming it.
    File,
}

/// A knob's current value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum KnobValue {
    /// For [`KnobKind::Float`].
    Float(f64),
    /// For [`KnobKind::Int`].
    Int(i64),
    /// For [`KnobKind::Bool`].
    Bool(bool),
    /// Index into the [`KnobKind::Choice`] list.
    Choice(usize),
    /// For [`KnobKind::Color`].
    Color([f64; 3]),
    /// For [`KnobKind::File`]: index into the knobs' path table (0: none).
    File(usize),
}

/// The declaration of one knob.
#[derive(Clone, Debug, PartialEq)]
pub struct KnobSpec {
    /// Name used with `--set`.
    pub name: &'static str,
    /// One line on what it changes.
    pub help: &'static str,
    /// Accepted values.
    pub kind: KnobKind,
    /// Value when not set.
    pub default: KnobValue,
}

impl KnobSpec {
    /// A float knob.
    pub const fn float(name: &'static str, help: &'static str, min: f64, max: f64, step: f64, default: f64) -> Self {
        Self { name, help, kind: KnobKind::Float { min, max, step }, default: KnobValue::Float(default) }
    }
    /// An integer knob.
    pub const fn int(name: &'static str, help: &'static str, min: i64, max: i64, default: i64) -> Self {
        Self { name, help, kind: KnobKind::Int { min, max }, default: KnobValue::Int(default) }
    }
    /// A boolean knob.
    pub const fn boolean(name: &'static str, help: &'static str, default: bool) -> Self {
        Self { name, help, kind: KnobKind::Bool, default: KnobValue::Bool(default) }
    }
    /// A choice knob; `default` indexes `choices`.
    pub const fn choice(
        name: &'static str,
        help: &'static str,
        choices: &'static [&'static str],
        default: usize,
    ) -> Self {
        Self { name, help, kind: KnobKind::Choice(choices), default: KnobValue::Choice(default) }
    }
    /// A file knob, empty by default.
    pub const fn file(name: &'static str, help: &'static str) -> Self {
        Self { name, help, kind: KnobKind::File, default: KnobValue::File(0) }
    }
    /// A colour knob.
    pub const fn color(name: &'static str, help: &'static str, max: f64, default: [f64; 3]) -> Self {
        Self { name, help, kind: KnobKind::Color { max }, default: KnobValue::Color(default) }
    }

    /// `x` on a float knob's grid of steps from its minimum, within its
    /// range (what a key press or a slider's drag should store; `x` itself
    /// for other kinds).
    pub fn on_grid(&self, x: f64) -> f64 {
        match self.kind {
            KnobKind::Float { min, max, step } => snap(x, min, max, step),
            _ => x,
        }
    }

    /// "0..=512 (step 8)", "point | directional", ...
    pub fn range(&self) -> String {
        match &self.kind {
            KnobKind::Float { min, max, step } => format!("{min}..={max} (step {step})"),
            KnobKind::Int { min, max } => format!("{min}..={max}"),
            KnobKind::Bool => "true | false".into(),
            KnobKind::Choice(c) => c.join(" | "),
            KnobKind::Color { max } => format!("r,g,b each 0..={max}"),
            KnobKind::File => "a file path (empty: none)".into(),
        }
    }

    fn format(&self, v: &KnobValue) -> String {
        match (v, &self.kind) {
            (KnobValue::Float(x), _) => format!("{x}"),
            (KnobValue::Int(x), _) => format!("{x}"),
            (KnobValue::Bool(b), _) => format!("{b}"),
            (KnobValue::Choice(i), KnobKind::Choice(c)) => {
                c.get(*i).map_or_else(|| format!("choice #{i}"), |c| c.to_string())
            }
            (KnobValue::Color([r, g, b]), _) => format!("{r},{g},{b}"),
            (KnobValue::Choice(i), _) => format!("{i}"),
            (KnobValue::File(0), _) => "none".into(),
            (KnobValue::File(i), _) => format!("file #{i}"),
        }
    }

    fn parse(&self, text: &str) -> Result<KnobValue, DemoError> {
        let bad =
            || DemoError::KnobValue { knob: self.name.to_string(), value: text.to_string(), expected: self.range() };
        let t = text.trim();
        match &self.kind {
            KnobKind::Float { min, max, .. } => {
                let x: f64 = t.parse().map_err(|_| bad())?;
                if !(x.is_finite() && (*min..=*max).contains(&x)) {
                    return Err(bad());
                }
                Ok(KnobValue::Float(x))
            }
            KnobKind::Int { min, max } => {
                let x: i64 = t.parse().map_err(|_| bad())?;
                if !(*min..=*max).contains(&x) {
                    return Err(bad());
                }
                Ok(KnobValue::Int(x))
            }
            KnobKind::Bool => match t.to_ascii_lowercase().as_str() {
                "true" | "on" | "yes" | "1" => Ok(KnobValue::Bool(true)),
                "false" | "off" | "no" | "0" => Ok(KnobValue::Bool(false)),
                _ => Err(bad()),
            },
            KnobKind::Choice(choices) => {
                choices.iter().position(|c| c.eq_ignore_ascii_case(t)).map(KnobValue::Choice).ok_or_else(bad)
            }
            KnobKind::Color { max } => {
                let parts: Vec<f64> =
                    t.split(',').map(|p| p.trim().parse::<f64>()).collect::<Result<_, _>>().map_err(|_| bad())?;
                let rgb: [f64; 3] = match parts.as_slice() {
                    [g] => [*g; 3],
                    [r, g, b] => [*r, *g, *b],
                    _ => return Err(bad()),
                };
                if rgb.iter().any(|c| !(c.is_finite() && (0.0..=*max).contains(c))) {
                    return Err(bad());
                }
                Ok(KnobValue::Color(rgb))
            }
            // The path itself is kept by `Knobs::set`.
            KnobKind::File => Ok(KnobValue::File(0)),
        }
    }
}

/// The knobs of one demo with their current values.
#[derive(Clone, Debug, PartialEq)]
pub struct Knobs {
    demo: &'static str,
    specs: Vec<KnobSpec>,
    values: Vec<KnobValue>,
    /// Which knobs the user set (by `--set` or a key), as opposed to defaults.
    touched: Vec<bool>,
    /// The paths of file knobs; `KnobValue::File(i)` is `paths[i]`, and
    /// `paths[0]` is the empty "none".
    paths: Vec<String>,
    /// How many of the knobs are the demo's own (its struct's); the
    /// framework's shared knobs ([`SHARED_KNOBS`]) follow them.
    own: usize,
}

/// The samples a pixel `msaa` may be set to; the adapter decides which of
/// them it can draw (`GpuContext::sample_counts`), and a count it cannot
/// is refused before a frame is drawn, naming the counts it can.
pub const MSAA_COUNTS: [&str; 5] = ["1", "2", "4", "8", "16"];

/// The knobs every demo has, after its own, which the framework reads
/// (a demo's struct never holds them): `msaa`, the samples a pixel of
/// every pass that draws geometry.
pub const SHARED_KNOBS: [KnobSpec; 1] = [KnobSpec::choice(
    "msaa",
    "samples a pixel of every pass that draws geometry, resolved into the image (1: no anti-aliasing)",
    &MSAA_COUNTS,
    0,
)];

impl Knobs {
    /// Every knob at its default.
    pub fn new(demo: &'static str, specs: Vec<KnobSpec>) -> Self {
        let values = specs.iter().map(|s| s.default).collect();
        let touched = vec![false; specs.len()];
        let own = specs.len();
        Self { demo, specs, values, touched, paths: vec![String::new()], own }
    }

    /// A demo's knobs `specs` followed by the framework's [`SHARED_KNOBS`],
    /// every one at its default: what [`crate::knobs_for`] makes.
    pub fn with_shared(demo: &'static str, mut specs: Vec<KnobSpec>) -> Self {
        let own = specs.len();
        specs.extend(SHARED_KNOBS);
        Self { own, ..Self::new(demo, specs) }
    }

    /// How many knobs are the demo's own (its struct reads these).
    pub fn own_len(&self) -> usize {
        self.own
    }

    /// The `msaa` knob's samples a pixel (1 where the store has no shared
    /// knobs).
    pub fn msaa(&self) -> u32 {
        let at = self.specs[self.own..].iter().position(|s| s.name == SHARED_KNOBS[0].name).map(|i| i + self.own);
        match at.and_then(|i| self.values.get(i)) {
            Some(KnobValue::Choice(i)) => MSAA_COUNTS.get(*i).and_then(|n| n.parse().ok()).unwrap_or(1),
            _ => 1,
        }
    }

    /// The declarations.
    pub fn specs(&self) -> &[KnobSpec] {
        &self.specs
    }

    /// The demo the knobs are of.
    pub fn demo(&self) -> &'static str {
        self.demo
    }

    /// The knobs as the demo's typed struct, read once by position (the
    /// store must be made from `K`'s table, as [`crate::knobs_for`] makes it).
    pub fn typed<K: KnobSet>(&self) -> K {
        K::read(self)
    }

    /// Knob `index`'s declaration, value, and the path a file knob names.
    pub(crate) fn slot(&self, index: usize) -> (Option<&KnobSpec>, Option<&KnobValue>, Option<&str>) {
        let value = self.values.get(index);
        let path = match value {
            Some(KnobValue::File(i)) if *i > 0 => self.paths.get(*i).map(String::as_str),
            _ => None,
        };
        (self.specs.get(index), value, path)
    }

    /// The position of `knob` in the table, checked against its name: a
    /// knob of another struct's table is a bug that debug builds stop at,
    /// and no knob otherwise.
    fn at(&self, knob: KnobId) -> Option<usize> {
        let ok = self.specs.get(knob.index()).is_some_and(|s| s.name == knob.name());
        debug_assert!(ok, "demo {} has no knob {} at #{}", self.demo, knob.name(), knob.index());
        ok.then_some(knob.index())
    }

    fn index(&self, name: &str) -> Result<usize, DemoError> {
        self.specs.iter().position(|s| s.name == name).ok_or_else(|| DemoError::UnknownKnob {
            demo: self.demo.to_string(),
            knob: name.to_string(),
            valid: self.specs.iter().map(|s| s.name).collect::<Vec<_>>().join(", "),
        })
    }

    /// Applies one `name=value` assignment.
    pub fn set(&mut self, assignment: &str) -> Result<(), DemoError> {
        let (name, value) = assignment.split_once('=').ok_or_else(|| {
            DemoError::Usage(format!("--set expects name=value, got {assignment:?}; list the knobs with --knobs"))
        })?;
        let i = self.index(name.trim())?;
        self.values[i] = match self.specs[i].kind {
            KnobKind::File if value.trim().is_empty() => KnobValue::File(0),
            KnobKind::File => {
                self.paths.push(value.trim().to_string());
                KnobValue::File(self.paths.len() - 1)
            }
            _ => self.specs[i].parse(value)?,
        };
        self.touched[i] = true;
        Ok(())
    }

    /// Moves knob `index` one step up (`+1`) or down (`-1`), as a key press:
    /// numbers step within their range, booleans toggle, choices cycle, and
    /// colours scale their brightness.
    pub fn nudge(&mut self, index: usize, direction: i32) {
        let Some(spec) = self.specs.get(index) else { return };
        self.touched[index] = true;
        let d = f64::from(direction.signum());
        self.values[index] = match (&spec.kind, self.values[index]) {
            (KnobKind::Float { min, max, step }, KnobValue::Float(x)) => {
                KnobValue::Float(snap(x + d * step, *min, *max, *step))
            }
            (KnobKind::Int { min, max }, KnobValue::Int(x)) => KnobValue::Int((x + d as i64).clamp(*min, *max)),
            (KnobKind::Bool, KnobValue::Bool(b)) => KnobValue::Bool(!b),
            (KnobKind::Choice(c), KnobValue::Choice(i)) => {
                KnobValue::Choice((i as i64 + d as i64).rem_euclid(c.len() as i64) as usize)
            }
            (KnobKind::Color { max }, KnobValue::Color(rgb)) => {
                let scale = if d > 0.0 { 1.25 } else { 0.8 };
                KnobValue::Color(rgb.map(|c| (c * scale).clamp(0.0, *max)))
            }
            (_, v) => v,
        };
    }

    /// Sets float knob `knob`, clamped to its range, as the user had not
    /// (for demos that write back what a knob shows, such as the values of
    /// a newly selected object).
    pub fn put_float(&mut self, knob: KnobId, value: f64) {
        if let Some(i) = self.at(knob)
            && let KnobKind::Float { min, max, .. } = self.specs[i].kind
            && value.is_finite()
        {
            self.values[i] = KnobValue::Float(value.clamp(min, max));
        }
    }

    /// Sets choice knob `knob` to `value`, as the user had: what a truth
    /// or a test writes instead of a `name=value` string, so a misspelt
    /// knob is a compile error. A knob of another table, or of another
    /// choice type (its names are not `C`'s), is a bug and an error.
    pub fn put_choice<C: crate::KnobChoice>(&mut self, knob: KnobId, value: C) -> Result<(), DemoError> {
        let i = self.at(knob).ok_or(DemoError::Internal("a knob was written by the id of another demo's table"))?;
        match &self.specs[i].kind {
            KnobKind::Choice(names) if *names == C::NAMES => self.put(i, KnobValue::Choice(value.index())),
            _ => Err(DemoError::Internal("a choice knob was written with another type's choices")),
        }
    }

    /// Whether the user set `knob` rather than leaving its default.
    pub fn was_set(&self, knob: KnobId) -> bool {
        self.at(knob).is_some_and(|i| self.touched[i])
    }

    /// The position of knob `name` in [`Self::specs`], if the demo has it.
    pub fn position(&self, name: &str) -> Option<usize> {
        self.specs.iter().position(|s| s.name == name)
    }

    /// Knob `index`'s value (`None` past the last knob).
    pub fn value_at(&self, index: usize) -> Option<KnobValue> {
        self.values.get(index).copied()
    }

    /// The path of file knob `index`, `None` when it names no file.
    pub fn path_at(&self, index: usize) -> Option<&str> {
        self.slot(index).2
    }

    /// Sets knob `index` to `value`, checked against its declaration as
    /// `--set` checks text: a number outside its range, a choice past its
    /// list or a value of another kind is refused, naming the knob. What a
    /// widget of the window's overlay writes.
    pub fn put(&mut self, index: usize, value: KnobValue) -> Result<(), DemoError> {
        let spec =
            self.specs.get(index).ok_or(DemoError::Internal("a knob was written by an index past the demo's table"))?;
        let bad =
            || DemoError::KnobValue { knob: spec.name.to_string(), value: spec.format(&value), expected: spec.range() };
        let ok = match (&spec.kind, value) {
            (KnobKind::Float { min, max, .. }, KnobValue::Float(x)) => x.is_finite() && (*min..=*max).contains(&x),
            (KnobKind::Int { min, max }, KnobValue::Int(x)) => (*min..=*max).contains(&x),
            (KnobKind::Bool, KnobValue::Bool(_)) => true,
            (KnobKind::Choice(c), KnobValue::Choice(i)) => i < c.len(),
            (KnobKind::Color { max }, KnobValue::Color(rgb)) => {
                rgb.iter().all(|c| c.is_finite() && (0.0..=*max).contains(c))
            }
            // A file knob takes a path, through `set`.
            _ => false,
        };
        if !ok {
            return Err(bad());
        }
        self.values[index] = value;
        self.touched[index] = true;
        Ok(())
    }

    /// Knob `index` as `name=value`, in the form [`Self::set`] reads back
    /// (floats print as the shortest text that parses to the same `f64`).
    pub fn assignment(&self, index: usize) -> Option<String> {
        let (spec, value, path) = self.slot(index);
        let value = match (value?, path) {
            (KnobValue::File(_), path) => path.unwrap_or_default().to_string(),
            (v, _) => spec?.format(v),
        };
        Some(format!("{}={value}", spec?.name))
    }

    /// The knobs the user set, as `name=value` assignments that
    /// [`Self::set`] applied in order gives these knobs back (a screenshot
    /// stores them to replay the image).
    pub fn assignments(&self) -> Vec<String> {
        (0..self.specs.len()).filter(|&i| self.touched[i]).filter_map(|i| self.assignment(i)).collect()
    }

    /// Puts every knob back to its default.
    pub fn reset(&mut self) {
        self.values = self.specs.iter().map(|s| s.default).collect();
        self.touched.fill(false);
    }

    /// "name = value" of knob `index`.
    pub fn describe(&self, index: usize) -> String {
        match self.slot(index) {
            (Some(s), _, Some(path)) => format!("{} = {path}", s.name),
            (Some(s), Some(v), None) => format!("{} = {}", s.name, s.format(v)),
            _ => String::new(),
        }
    }
}

impl fmt::Display for Knobs {
    /// The `--knobs` table.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "knobs of {} (set with --set name=value):", self.demo)?;
        for s in &self.specs {
            writeln!(f, "  {:<16} {:<30} default {:<16} {}", s.name, s.range(), s.format(&s.default), s.help)?;
        }
        Ok(())
    }
}

/// `x` on the knob's grid `min + k step`, within the range, and rounded to
/// nine decimals: repeated steps of 0.05 would otherwise drift
/// (0.35000000000000003, then 6.9e-17 instead of 0).
fn snap(x: f64, min: f64, max: f64, step: f64) -> f64 {
    let on_grid = if step > 0.0 { min + ((x - min) / step).round() * step } else { x };
    ((on_grid * 1e9).round() / 1e9).clamp(min, max)
}

/// The budget of `--set quality=auto:ERR` (automatic quality, which builds
/// with the `truth` feature, chooses the knobs within it).
pub fn parse_quality(value: &str) -> Result<f64, DemoError> {
    let bad = || {
        DemoError::Usage(format!(
            "--set quality={value}: expected auto:ERR with ERR the error budget, a number above 0 (such as auto:0.005)"
        ))
    };
    let budget: f64 = value.strip_prefix("auto:").ok_or_else(bad)?.trim().parse().map_err(|_| bad())?;
    if budget.is_finite() && budget > 0.0 { Ok(budget) } else { Err(bad()) }
}
