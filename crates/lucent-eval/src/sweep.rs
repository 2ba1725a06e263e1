//! Parameter sweeps: a technique run over a grid of knob settings, each
//! recorded with its cost and its error against the ground truth.

use std::fmt::Write;

/// One setting of a sweep and what it measured.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepPoint {
    /// Short label drawn next to the point ("e=64", "512 px").
    pub label: String,
    /// The knob values, as (name, value) text pairs, for the CSV.
    pub setting: Vec<(String, String)>,
    /// Cost: frame or pass time in milliseconds (median).
    pub ms: f64,
    /// The median's confidence interval in milliseconds, where the time was
    /// measured in rounds ([`crate::median_interval`]); settings whose
    /// intervals overlap tie on time.
    pub ms_interval: Option<(f64, f64)>,
    /// Error against the ground truth (the sweep says which metric).
    pub error: f64,
    /// What the setting executes per shaded pixel (or per evaluation), where
    /// the sweep counted it: a cost that does not depend on the machine's
    /// load, so settings a software rasteriser cannot separate in time can
    /// still be ranked as a GPU would run them.
    pub ops: Option<Ops>,
}

/// Operations a setting executes per shaded pixel, counted from its
/// shader's IR as it runs: one model's (lucent-gpu's `model_cost`), or a
/// whole frame's divided by the image's pixels (`GpuContext::count_operations`),
/// which then also gives the shader invocations per pixel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ops {
    /// Arithmetic operations, one per component.
    pub alu: f64,
    /// Texture fetches.
    pub fetches: f64,
    /// Fragment and compute invocations per pixel of the image, where the
    /// count is a whole frame's (every pass, a shadow map's or a cube
    /// face's fragments included); `None` for one model's evaluation.
    pub invocations: Option<f64>,
}

impl Ops {
    /// "2.7k ALU" or "333 ALU + 1 fetch": the chart's note next to a label.
    pub fn note(&self) -> String {
        let alu = if self.alu >= 1e4 {
            format!("{:.0}k", self.alu / 1e3)
        } else if self.alu >= 1e3 {
            format!("{:.1}k", self.alu / 1e3)
        } else {
            format!("{:.0}", self.alu)
        };
        let work = match self.fetches {
            f if f <= 0.0 => format!("{alu} ALU"),
            f if (f - 1.0).abs() < 0.05 => format!("{alu} ALU + 1 fetch"),
            f => format!("{alu} ALU + {f:.1} fetches"),
        };
        match self.invocations {
            Some(n) => format!("{n:.2} inv, {work}"),
            None => work,
        }
    }
}

/// A setting's cost: a median in milliseconds, with its confidence
/// interval when it was measured in rounds (from a
/// [`crate::Interval`]; a bare `f64` has none).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Timed {
    /// The median, milliseconds.
    pub ms: f64,
    /// Its confidence interval, milliseconds.
    pub interval: Option<(f64, f64)>,
}

impl From<f64> for Timed {
    fn from(ms: f64) -> Self {
        Self { ms, interval: None }
    }
}

impl From<crate::Interval> for Timed {
    fn from(i: crate::Interval) -> Self {
        Self { ms: i.median, interval: Some((i.lo, i.hi)) }
    }
}

impl From<&crate::Interval> for Timed {
    fn from(i: &crate::Interval) -> Self {
        (*i).into()
    }
}

/// The cheapest point of a sweep within an error budget ([`Sweep::cheapest`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Cheapest {
    /// The chosen point's index: the front's first within the budget.
    pub within: usize,
    /// The front's point before it, cheaper and over the budget; `None`
    /// when the choice is the front's cheapest.
    pub next_cheaper: Option<usize>,
}

/// A named sweep with its axes' meaning.
#[derive(Clone, Debug, PartialEq)]
pub struct Sweep {
    /// Name, used for files (`target/charts/NAME.svg`).
    pub name: String,
    /// One line on what was swept and against what.
    pub title: String,
    /// What the error axis measures ("max |GPU - f64|", "FLIP mean").
    pub error_label: String,
    /// How the time was measured ("GPU timestamps, lavapipe").
    pub time_label: String,
    /// The measurements, in sweep order.
    pub points: Vec<SweepPoint>,
}

impl Sweep {
    /// An empty sweep.
    pub fn new(name: &str, title: &str, error_label: &str, time_label: &str) -> Self {
        Self {
            name: name.into(),
            title: title.into(),
            error_label: error_label.into(),
            time_label: time_label.into(),
            points: Vec::new(),
        }
    }

    /// Records a measurement.
    pub fn push(&mut self, label: impl Into<String>, setting: &[(&str, String)], time: impl Into<Timed>, error: f64) {
        let time = time.into();
        self.points.push(SweepPoint {
            label: label.into(),
            setting: setting.iter().map(|(k, v)| (k.to_string(), v.clone())).collect(),
            ms: time.ms,
            ms_interval: time.interval,
            error,
            ops: None,
        });
    }

    /// Records what the last pushed setting executes per shaded pixel
    /// ([`SweepPoint::ops`]); nothing when no setting was pushed yet.
    pub fn set_last_ops(&mut self, ops: Ops) {
        if let Some(p) = self.points.last_mut() {
            p.ops = Some(ops);
        }
    }

    /// The time interval of point `i`: its confidence interval, or the
    /// single median.
    fn span(&self, i: usize) -> (f64, f64) {
        let p = &self.points[i];
        p.ms_interval.unwrap_or((p.ms, p.ms))
    }

    /// Whether point `j` beats point `i`: no worse on error, not surely
    /// slower (its interval does not lie wholly above `i`'s), and better on
    /// one of them (less error, or surely faster). Without intervals this
    /// is the usual dominance.
    fn dominates(&self, j: usize, i: usize) -> bool {
        let (pj, pi) = (&self.points[j], &self.points[i]);
        let ((lo_j, hi_j), (lo_i, hi_i)) = (self.span(j), self.span(i));
        let surely_faster = hi_j < lo_i;
        pj.error <= pi.error && lo_j <= hi_i && (pj.error < pi.error || surely_faster)
    }

    /// Indices of the Pareto front, by increasing time: the points no
    /// point of the front beats (`dominates`: with intervals, a
    /// setting is faster than another only when their intervals separate,
    /// so settings that tie on time are ranked by error alone). A point
    /// with NaN in either is never on the front.
    ///
    /// With intervals, "beats" is not transitive: A may tie B on time, B
    /// tie C, and A still be surely faster than C, so C beats B on error,
    /// B beats A, and yet nothing on the front beats A. So the front is
    /// built in order of error (ties by median time, then index), each
    /// point joining unless a point already on it beats it: a point is
    /// knocked off only by one that stays. Without intervals this is the
    /// usual front.
    pub fn pareto_front(&self) -> Vec<usize> {
        let p = &self.points;
        let mut order: Vec<usize> = (0..p.len()).filter(|&i| p[i].ms.is_finite() && p[i].error.is_finite()).collect();
        order.sort_by(|&a, &b| p[a].error.total_cmp(&p[b].error).then(p[a].ms.total_cmp(&p[b].ms)).then(a.cmp(&b)));
        let mut front: Vec<usize> = Vec::new();
        for i in order {
            if !front.iter().any(|&j| self.dominates(j, i)) {
                front.push(i);
            }
        }
        front.sort_by(|&a, &b| p[a].ms.total_cmp(&p[b].ms).then(p[a].error.total_cmp(&p[b].error)));
        // Equal points: keep the first.
        front.dedup_by(|a, b| p[*a].ms == p[*b].ms && p[*a].error == p[*b].error);
        front
    }

    /// The cheapest setting whose error is within `budget`: what lucent
    /// picks when a scene states how much error it can afford.
    pub fn cheapest_within(&self, budget: f64) -> Option<&SweepPoint> {
        self.cheapest(budget).map(|c| &self.points[c.within])
    }

    /// [`Sweep::cheapest_within`] as indices, with the front's point just
    /// cheaper than it: automatic quality's choice, and what it says it
    /// gave up. The choice is always a point of the front the chart
    /// draws: the first, by median time, within the budget. So no setting
    /// within the budget is both surely faster and at least as accurate
    /// (that one would beat it off the front), and settings that tie on
    /// time are ranked by error.
    pub fn cheapest(&self, budget: f64) -> Option<Cheapest> {
        let front = self.pareto_front();
        let k = front.iter().position(|&i| self.points[i].error <= budget)?;
        Some(Cheapest { within: front[k], next_cheaper: k.checked_sub(1).map(|j| front[j]) })
    }

    /// CSV with one row per setting: the knob columns, then ms (with its
    /// interval where measured), the operation counts where counted, error
    /// and whether the point is on the Pareto front.
    pub fn to_csv(&self) -> String {
        let front = self.pareto_front();
        let mut keys: Vec<&str> = Vec::new();
        for p in &self.points {
            for (k, _) in &p.setting {
                if !keys.contains(&k.as_str()) {
                    keys.push(k);
                }
            }
        }
        let mut s = String::new();
        let intervals = self.points.iter().any(|p| p.ms_interval.is_some());
        let time_columns: &[&str] = if intervals { &["ms", "ms_lo", "ms_hi"] } else { &["ms"] };
        let counted = self.points.iter().any(|p| p.ops.is_some());
        let invocations = self.points.iter().any(|p| p.ops.is_some_and(|o| o.invocations.is_some()));
        let ops_columns: &[&str] = match (counted, invocations) {
            (true, true) => &["invocations", "alu_ops", "fetches"],
            (true, false) => &["alu_ops", "fetches"],
            (false, _) => &[],
        };
        let header: Vec<&str> = ["label"]
            .into_iter()
            .chain(keys.iter().copied())
            .chain(time_columns.iter().copied())
            .chain(ops_columns.iter().copied())
            .chain(["error", "pareto"])
            .collect();
        writeln!(s, "{}", header.join(",")).unwrap();
        for (i, p) in self.points.iter().enumerate() {
            let mut row = vec![csv_field(&p.label)];
            for k in &keys {
                row.push(p.setting.iter().find(|(n, _)| n == k).map(|(_, v)| csv_field(v)).unwrap_or_default());
            }
            row.push(format!("{:.6}", p.ms));
            if intervals {
                let (lo, hi) = p
                    .ms_interval
                    .map_or((String::new(), String::new()), |(lo, hi)| (format!("{lo:.6}"), format!("{hi:.6}")));
                row.push(lo);
                row.push(hi);
            }
            if invocations {
                row.push(p.ops.and_then(|o| o.invocations).map(|n| format!("{n:.3}")).unwrap_or_default());
            }
            if counted {
                let (alu, fetches) = p
                    .ops
                    .map_or((String::new(), String::new()), |o| (format!("{:.1}", o.alu), format!("{:.2}", o.fetches)));
                row.push(alu);
                row.push(fetches);
            }
            row.push(format!("{:.6e}", p.error));
            row.push(front.contains(&i).to_string());
            writeln!(s, "{}", row.join(",")).unwrap();
        }
        s
    }
}

/// A CSV field, quoted when it holds a comma, a quote or a newline.
pub(crate) fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) { format!("\"{}\"", s.replace('"', "\"\"")) } else { s.to_string() }
}
