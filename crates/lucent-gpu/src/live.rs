//! Live shaders: WGSL files edited while a program runs, checked before
//! they reach a pipeline.
//!
//! Every shader lucent builds is text assembled from whole WGSL files (a
//! lighting model's parts, a technique's entry points). A context made
//! with [`crate::GpuContext::live_shaders`] remembers, for each module it
//! compiles, the text it was given and which of lucent's files it holds.
//! [`LiveShaders::replace`] then takes new text for one file: every module
//! that holds it is assembled again with the new text and validated by
//! naga; only if all of them validate does the new text take the old one's
//! place in every module compiled from then on. A broken edit changes
//! nothing and comes back as a [`ShaderError`] with the file, line and
//! column, so a window keeps drawing with its last good pipelines.
//!
//! The forward renderer rebuilds the pipelines whose model files changed
//! ([`LiveShaders::changed_since`]); pipelines a technique builds once are
//! rebuilt by making the technique again.

use std::collections::HashMap;
use std::sync::Mutex;

/// One of lucent's WGSL files: where it was compiled from, and its text.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct WgslFile {
    /// Its path at build time.
    pub path: &'static str,
    /// The text the program was built with.
    pub text: &'static str,
    /// Whether it is one of lucent-light's lighting-model files, whose
    /// pipelines the forward renderer rebuilds by itself.
    pub model: bool,
}

/// Every WGSL file lucent's pipelines are assembled from.
pub fn wgsl_files() -> Vec<WgslFile> {
    let gpu = |path: &'static str, text: &'static str| WgslFile { path, text, model: false };
    let mut files: Vec<WgslFile> = lucent_light::wgsl::Part::ALL
        .iter()
        .map(|p| WgslFile { path: p.path(), text: p.source(), model: true })
        .collect();
    macro_rules! own {
        ($($file:literal => $text:expr),* $(,)?) => {
            [$(gpu(concat!(env!("CARGO_MANIFEST_DIR"), "/src/", $file), $text)),*]
        };
    }
    files.extend(own![
        "forward.wgsl" => crate::shader::FORWARD,
        "depth_readback.wgsl" => crate::DEPTH_READBACK_WGSL,
    ]);
    #[cfg(feature = "measure")]
    files.extend(own![
        "measure/probe.wgsl" => crate::measure::PROBE,
        "measure/bare.wgsl" => crate::BARE_WGSL,
    ]);
    files
}

/// Why new text for a WGSL file was not taken.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{path}:{line}:{column}: {message}")]
pub struct ShaderError {
    /// The file the error is in: the edited one where the error lies in
    /// its text, else the module the edit broke.
    pub path: String,
    /// Line, from 1 (0 where naga gives no place).
    pub line: u32,
    /// Column, from 1.
    pub column: u32,
    /// naga's message, with the module it was checked in.
    pub message: String,
}

/// A module compiled on a live context: what it is, the text it was given
/// (before any live replacement) and the files it holds.
#[derive(Clone, Debug)]
struct Module {
    what: String,
    source: String,
    files: Vec<&'static str>,
}

#[derive(Default)]
struct State {
    /// The new text of each replaced file.
    replaced: HashMap<&'static str, String>,
    /// Bumped by each replacement.
    generation: u64,
    /// The generation at which each file was last replaced.
    changed_at: HashMap<&'static str, u64>,
    /// The modules compiled, one per `what` (the newest).
    modules: Vec<Module>,
}

/// The live-shader record of a context (see the module's documentation).
pub struct LiveShaders {
    files: Vec<WgslFile>,
    state: Mutex<State>,
}

impl Default for LiveShaders {
    fn default() -> Self {
        Self::with_files(&[])
    }
}

impl LiveShaders {
    /// lucent-gpu's files ([`wgsl_files`]) and `more` (`(path, text)`: the
    /// files of a crate built on lucent-gpu, such as lucent-multipass).
    pub fn with_files(more: &[(&'static str, &'static str)]) -> Self {
        let mut files = wgsl_files();
        files.extend(more.iter().map(|&(path, text)| WgslFile { path, text, model: false }));
        Self { files, state: Mutex::default() }
    }
}

/// What [`LiveShaders::replace`] changed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Replaced {
    /// The file.
    pub path: &'static str,
    /// The modules (by what they are) that will be built from the new text.
    pub modules: Vec<String>,
    /// Whether the file is a lighting model's (its pipelines rebuild by
    /// themselves) rather than a technique's (the technique is made again).
    pub model: bool,
}

impl LiveShaders {
    fn state(&self) -> std::sync::MutexGuard<'_, State> {
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The files `source` holds whole.
    fn files_in(&self, source: &str) -> Vec<&'static str> {
        self.files.iter().filter(|f| source.contains(f.text)).map(|f| f.path).collect()
    }

    /// `source` with every replaced file's new text in place of its old.
    fn apply(&self, state: &State, source: &str) -> String {
        let mut out = source.to_string();
        for f in &self.files {
            if let Some(new) = state.replaced.get(f.path) {
                out = out.replace(f.text, new);
            }
        }
        out
    }

    /// The text to compile for module `what` assembled as `source`: the
    /// replaced files' new text in place of their old. The module is
    /// remembered for later replacements.
    pub fn compose(&self, what: &str, source: &str) -> String {
        let mut state = self.state();
        let files = self.files_in(source);
        let module = Module { what: what.to_string(), source: source.to_string(), files };
        match state.modules.iter_mut().find(|m| m.what == what) {
            Some(m) => *m = module,
            None => state.modules.push(module),
        }
        self.apply(&state, source)
    }

    /// The files the modules compiled so far hold, each once, in the order
    /// of [`wgsl_files`]: what a window watches.
    pub fn files_used(&self) -> Vec<WgslFile> {
        let state = self.state();
        self.files.iter().filter(|f| state.modules.iter().any(|m| m.files.contains(&f.path))).copied().collect()
    }

    /// The text `path` holds now: its replacement, else what the program was built with.
    pub fn text(&self, path: &str) -> Option<String> {
        let file = self.files.iter().find(|f| f.path == path)?;
        Some(self.state().replaced.get(file.path).cloned().unwrap_or_else(|| file.text.to_string()))
    }

    /// Takes `text` as file `path`'s new content if every module holding
    /// the file validates with it; else nothing changes.
    pub fn replace(&self, path: &str, text: &str) -> Result<Replaced, ShaderError> {
        let file = *self.files.iter().find(|f| f.path == path).ok_or_else(|| ShaderError {
            path: path.to_string(),
            line: 0,
            column: 0,
            message: "not one of lucent's WGSL files".into(),
        })?;
        let mut state = self.state();
        let mut users: Vec<Module> = state.modules.iter().filter(|m| m.files.contains(&file.path)).cloned().collect();
        // A lighting model's file is checked in every forward pipeline that
        // holds it, built yet or not.
        if file.model {
            for model in lucent_light::Model::ALL {
                let what = format!("the forward pipeline for the {model:?} model");
                let source = crate::shader::compose(model, crate::shader::FORWARD);
                if source.contains(file.text) && !users.iter().any(|m| m.what == what) {
                    users.push(Module { what, source, files: vec![file.path] });
                }
            }
        }
        let mut trial = State { replaced: state.replaced.clone(), ..State::default() };
        trial.replaced.insert(file.path, text.to_string());
        for m in &users {
            let source = self.apply(&trial, &m.source);
            validate(&source).map_err(|(message, offset)| place(&m.what, &source, file.path, text, offset, message))?;
        }
        state.replaced.insert(file.path, text.to_string());
        state.generation += 1;
        let generation = state.generation;
        state.changed_at.insert(file.path, generation);
        Ok(Replaced { path: file.path, modules: users.into_iter().map(|m| m.what).collect(), model: file.model })
    }

    /// Puts file `path` back to the text the program was built with (after
    /// a replacement naga took but a pipeline did not).
    pub fn restore(&self, path: &str) {
        let mut state = self.state();
        if let Some(file) = self.files.iter().find(|f| f.path == path)
            && state.replaced.remove(file.path).is_some()
        {
            state.generation += 1;
            let generation = state.generation;
            state.changed_at.insert(file.path, generation);
        }
    }

    /// Bumped by every replacement and restore.
    pub fn generation(&self) -> u64 {
        self.state().generation
    }

    /// Whether any file that module `what` holds changed after generation
    /// `since` (a pipeline built then is to be built again).
    pub fn changed_since(&self, what: &str, since: u64) -> bool {
        let state = self.state();
        let Some(module) = state.modules.iter().find(|m| m.what == what) else { return false };
        module.files.iter().any(|f| state.changed_at.get(f).is_some_and(|g| *g > since))
    }
}

/// naga's parse and validation of `source`: the message and the byte
/// offset of the first error, if any.
fn validate(source: &str) -> Result<(), (String, Option<usize>)> {
    let module = naga::front::wgsl::parse_str(source)
        .map_err(|e| (e.message().to_string(), e.location(source).map(|l| l.offset as usize)))?;
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::all())
        .validate(&module)
        .map_err(|e| {
            // The outer error names the function; its sources say what is wrong.
            let mut message = e.as_inner().to_string();
            let mut cause = std::error::Error::source(e.as_inner());
            while let Some(c) = cause {
                message += &format!(": {c}");
                cause = c.source();
            }
            (message, e.location(source).map(|l| l.offset as usize))
        })?;
    Ok(())
}

/// Where an error at byte `offset` of module `what`'s `source` lies: in
/// the edited file's `text` (line and column in it) where it falls there,
/// else in the module.
fn place(what: &str, source: &str, path: &str, text: &str, offset: Option<usize>, message: String) -> ShaderError {
    let line = |s: &str, at: usize| -> (u32, u32) {
        let before = &s[..at.min(s.len())];
        let line = before.matches('\n').count() as u32 + 1;
        let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) as u32 + 1;
        (line, column)
    };
    let start = source.find(text);
    match (offset, start) {
        (Some(at), Some(start)) if at >= start && at <= start + text.len() => {
            let (l, c) = line(text, at - start);
            ShaderError { path: path.to_string(), line: l, column: c, message: format!("{message} (in {what})") }
        }
        (Some(at), _) => {
            let (l, c) = line(source, at);
            ShaderError { path: format!("{what} (assembled)"), line: l, column: c, message }
        }
        (None, _) => {
            ShaderError { path: path.to_string(), line: 0, column: 0, message: format!("{message} (in {what})") }
        }
    }
}

/// The top-level functions of WGSL `text`, each by name with the byte range
/// of its text from `fn` to its closing brace (comments skipped).
pub fn functions(text: &str) -> Vec<(String, std::ops::Range<usize>)> {
    let bytes = text.as_bytes();
    let (mut i, mut depth, mut found) = (0, 0usize, Vec::new());
    let mut open: Option<(String, usize)> = None;
    let word = |at: usize| at == 0 || !(bytes[at - 1].is_ascii_alphanumeric() || bytes[at - 1] == b'_');
    while i < bytes.len() {
        match bytes[i] {
            b'/' if bytes.get(i + 1) == Some(&b'/') => {
                i = text[i..].find('\n').map_or(bytes.len(), |n| i + n);
                continue;
            }
            b'/' if bytes.get(i + 1) == Some(&b'*') => {
                i = text[i + 2..].find("*/").map_or(bytes.len(), |n| i + 2 + n + 2);
                continue;
            }
            b'{' => depth += 1,
            b'}' => {
                depth = depth.saturating_sub(1);
                if depth == 0
                    && let Some((name, start)) = open.take()
                {
                    found.push((name, start..i + 1));
                }
            }
            b'f' if depth == 0 && open.is_none() && text[i..].starts_with("fn ") && word(i) => {
                let rest = &text[i + 3..];
                let name: String = rest.trim_start().chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
                if !name.is_empty() {
                    open = Some((name, i));
                }
            }
            _ => {}
        }
        i += 1;
    }
    found
}

/// A user's functions put into one of lucent's files.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Spliced {
    /// The file's text with the functions in.
    pub text: String,
    /// The names of the file's functions the user's took the place of.
    pub replaced: Vec<String>,
    /// Where each of the user's functions went: its range in `text` and in
    /// the user's file, to put an error back where the user wrote it.
    pub moved: Vec<(std::ops::Range<usize>, std::ops::Range<usize>)>,
}

/// `text` with each function `functions_text` defines in place of its
/// function of the same name, and (with `add_others`) the rest added at its
/// end; `None` when it defines none of `text`'s.
pub fn with_functions(text: &str, functions_text: &str, add_others: bool) -> Option<Spliced> {
    let ours = functions(text);
    let theirs = functions(functions_text);
    let replaced: Vec<String> =
        theirs.iter().filter(|(n, _)| ours.iter().any(|(o, _)| o == n)).map(|(n, _)| n.clone()).collect();
    if replaced.is_empty() {
        return None;
    }
    // Rebuilt from the front: our text between our functions, theirs in place.
    let (mut out, mut moved, mut at) = (String::new(), Vec::new(), 0);
    for (name, range) in &ours {
        if let Some((_, r)) = theirs.iter().find(|(n, _)| n == name) {
            out += &text[at..range.start];
            moved.push((out.len()..out.len() + r.len(), r.clone()));
            out += &functions_text[r.clone()];
            at = range.end;
        }
    }
    out += &text[at..];
    if add_others {
        for (name, r) in &theirs {
            if !replaced.contains(name) {
                out.push('\n');
                moved.push((out.len()..out.len() + r.len(), r.clone()));
                out += &functions_text[r.clone()];
                out.push('\n');
            }
        }
    }
    Some(Spliced { text: out, replaced, moved })
}

impl LiveShaders {
    /// A user's WGSL functions (`--shader FILE`) in place of lucent-light's
    /// model functions of the same names, in every model file that defines
    /// one; functions of other names are added to the first such file.
    /// Each file is checked as [`Self::replace`] checks it; if one fails,
    /// none changes, and the error is placed in `user_path` where it lies
    /// in the user's text.
    pub fn replace_functions(&self, user_path: &str, user_text: &str) -> Result<Vec<Replaced>, ShaderError> {
        let models: Vec<WgslFile> = self.files.iter().filter(|f| f.model).copied().collect();
        let mut done: Vec<(&'static str, Replaced)> = Vec::new();
        for file in &models {
            let Some(spliced) = with_functions(file.text, user_text, done.is_empty()) else { continue };
            match self.replace(file.path, &spliced.text) {
                Ok(r) => done.push((file.path, r)),
                Err(e) => {
                    for (path, _) in &done {
                        self.restore(path);
                    }
                    return Err(in_user_text(e, &spliced, user_path, user_text));
                }
            }
        }
        if done.is_empty() {
            let names: Vec<String> = functions(user_text).into_iter().map(|(n, _)| n).collect();
            return Err(ShaderError {
                path: user_path.to_string(),
                line: 0,
                column: 0,
                message: format!(
                    "none of its functions ({}) is a lighting model's: copy the function you change, with its \
                     signature, from the model's file in crates/lucent-light/src (such as `shadowed` in shadow.wgsl)",
                    if names.is_empty() { "it has none".to_string() } else { names.join(", ") }
                ),
            });
        }
        Ok(done.into_iter().map(|(_, r)| r).collect())
    }
}

/// `e`, found in the file the user's functions were spliced into, placed in
/// the user's own text where it falls in one of their functions.
fn in_user_text(e: ShaderError, spliced: &Spliced, user_path: &str, user_text: &str) -> ShaderError {
    if e.line == 0 {
        return e;
    }
    // The error's byte offset in the spliced text.
    let line_start: usize = spliced.text.split_inclusive('\n').take(e.line as usize - 1).map(str::len).sum();
    let offset =
        line_start + spliced.text[line_start..].chars().take(e.column as usize - 1).map(char::len_utf8).sum::<usize>();
    let Some((to, from)) = spliced.moved.iter().find(|(to, _)| to.contains(&offset)) else { return e };
    let at = from.start + (offset - to.start);
    let before = &user_text[..at];
    let line = before.matches('\n').count() as u32 + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) as u32 + 1;
    ShaderError { path: user_path.to_string(), line, column, message: e.message }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn functions_are_found_past_comments_and_nested_braces() {
        let text = "// fn not_this() {}\nfn a(x: f32) -> f32 { if x > 0.0 { return x; } return 0.0; }\n\
                    /* fn nor_this() { } */ struct S { v: f32 }\nfn b_2() {}\nconst fnx = 1;";
        let found: Vec<(String, String)> = functions(text).into_iter().map(|(n, r)| (n, text[r].to_string())).collect();
        assert_eq!(
            found,
            [
                ("a".to_string(), "fn a(x: f32) -> f32 { if x > 0.0 { return x; } return 0.0; }".to_string()),
                ("b_2".to_string(), "fn b_2() {}".to_string())
            ]
        );
    }

    #[test]
    fn a_users_function_takes_the_place_of_ours_and_helpers_are_added() {
        let ours = "fn helper() -> f32 { return 1.0; }\nfn shade(v: f32) -> f32 { return v * helper(); }\n";
        let theirs = "// mine\nfn shade(v: f32) -> f32 { return half(v); }\nfn half(v: f32) -> f32 { return v * 0.5; }";
        let s = with_functions(ours, theirs, true).unwrap();
        let out = &s.text;
        assert_eq!(s.replaced, ["shade"]);
        assert!(out.contains("return half(v);") && !out.contains("v * helper()"), "{out}");
        assert!(out.contains("fn half(v: f32)") && out.contains("fn helper()"), "{out}");
        for (to, from) in &s.moved {
            assert_eq!(out[to.clone()], theirs[from.clone()], "each moved range holds the user's text");
        }
        assert!(!with_functions(ours, theirs, false).unwrap().text.contains("fn half"), "others left out");
        assert!(with_functions(ours, "fn other() {}", true).is_none(), "no function of ours: nothing to replace");
    }
}
