//! The one output layer every command writes through (INTERFACE.md, command line: failures).
//!
//! - Standard output: [`print`] (and the [`outln!`] macro) write and flush, and turn a failed write into a
//!   [`ToolError`]: a closed pipe ends the command quietly (no message, exit 1), a full disk with one
//!   sentence (exit 1); never a panic.
//! - Files: a [`Target`] is made from an output option *before any work*: its format is checked (a PNG
//!   output must be named `.png`), it must not be a folder, and a temporary file is created beside it (so a
//!   missing or read-only folder is refused at once, exit 2, naming the option and the path). The run
//!   writes into the temporary file; [`commit`] renames every target of the run into place only when all
//!   of them were written, and removes them all otherwise. A failed or interrupted run leaves no partial
//!   file and no half of a pair of outputs. An existing path that is not a regular file (`/dev/full`,
//!   `/dev/stdout`, a named pipe) is written in place: it cannot be replaced by a rename.

use std::ffi::OsString;
use std::io::Write;
use std::os::unix::fs::PermissionsExt;
use std::path::{Path, PathBuf};

use super::ToolError;

/// Prints `text` on standard output and flushes it.
pub fn print(text: &str) -> Result<(), ToolError> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes()).and_then(|_| out.flush()).map_err(stdout_error)
}

/// A warning on standard error (`helideck: warning: ...`); a closed standard error is ignored.
pub fn warn(text: &str) {
    let _ = writeln!(std::io::stderr(), "helideck: warning: {text}");
}

/// `println!` through [`print`]: `outln!("{x}")?;`.
macro_rules! outln {
    ($($arg:tt)*) => {
        $crate::tools::output::print(&format!("{}\n", format_args!($($arg)*)))
    };
}
pub(crate) use outln;

/// A failed write on standard output: quiet for a closed pipe (the reader has all it wanted).
pub fn stdout_error(e: std::io::Error) -> ToolError {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        ToolError::quiet()
    } else {
        ToolError::new(format!("standard output: {e}"))
    }
}

/// What a file output holds; decides the names it may have.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// A PNG picture: the path must end in `.png` (helideck writes no other picture format).
    Png,
    /// Text (CSV, Markdown, TOML): any name.
    Text,
}

/// One output file of a run, staged beside its final path.
#[derive(Debug)]
pub struct Target {
    option: String,
    path: PathBuf,
    staged: Staged,
    written: bool,
}

#[derive(Debug)]
enum Staged {
    /// A temporary file in the target's folder, renamed into place by [`commit`].
    Temp(tempfile::NamedTempFile),
    /// A device or pipe, written in place.
    InPlace,
}

impl Target {
    /// Checks `path` for the output option `option` (e.g. `--plot`) and stages it. Exit 2 when the path
    /// cannot be used: wrong format, a folder, a folder that does not exist or cannot be written.
    pub fn new(option: &str, path: &Path, format: Format) -> Result<Target, ToolError> {
        let refuse = |why: String| ToolError::input(format!("{option} {}: {why}", path.display()));
        if path.as_os_str().is_empty() {
            return Err(refuse("empty path".into()));
        }
        if format == Format::Png {
            let ext = path.extension().map(|e| e.to_string_lossy().to_ascii_lowercase());
            if ext.as_deref() != Some("png") {
                return Err(refuse(match ext {
                    Some(e) => format!("helideck writes PNG only, not .{e}: name the file .png"),
                    None => "helideck writes PNG: name the file .png".into(),
                }));
            }
        }
        let meta = std::fs::metadata(path).ok();
        if meta.as_ref().is_some_and(|m| m.is_dir()) {
            return Err(refuse("is a folder, not a file".into()));
        }
        if meta.as_ref().is_some_and(|m| !m.is_file()) {
            // A device or pipe: check that it opens for writing now, write it in place later.
            std::fs::OpenOptions::new().write(true).open(path).map_err(|e| refuse(e.to_string()))?;
            return Ok(Target { option: option.into(), path: path.into(), staged: Staged::InPlace, written: false });
        }
        let dir = match path.parent() {
            Some(d) if !d.as_os_str().is_empty() => d,
            _ => Path::new("."),
        };
        if !dir.is_dir() {
            return Err(refuse(format!("folder {} does not exist", dir.display())));
        }
        let mut prefix = OsString::from(".");
        prefix.push(path.file_name().unwrap_or_default());
        prefix.push(".");
        let tmp = tempfile::Builder::new()
            .prefix(&prefix)
            .suffix(".part")
            .permissions(std::fs::Permissions::from_mode(0o666))
            .tempfile_in(dir)
            .map_err(|e| refuse(format!("cannot write in folder {}: {e}", dir.display())))?;
        Ok(Target { option: option.into(), path: path.into(), staged: Staged::Temp(tmp), written: false })
    }

    /// The path the user gave (for messages).
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Writes the whole content of the output (once).
    pub fn write_all(&mut self, bytes: &[u8]) -> Result<(), ToolError> {
        let fail = |e: std::io::Error| ToolError::new(format!("{} {}: {e}", self.option, self.path.display()));
        match &mut self.staged {
            Staged::Temp(tmp) => {
                let f = tmp.as_file_mut();
                f.write_all(bytes).and_then(|_| f.flush()).and_then(|_| f.sync_data()).map_err(fail)?;
            }
            Staged::InPlace => {
                let mut f = std::fs::OpenOptions::new().write(true).truncate(true).open(&self.path).map_err(fail)?;
                f.write_all(bytes).and_then(|_| f.flush()).map_err(fail)?;
            }
        }
        self.written = true;
        Ok(())
    }

    /// Writes the content `write` produces (formatted in memory, then written at once).
    pub fn write_with(&mut self, write: impl FnOnce(&mut Vec<u8>) -> std::io::Result<()>) -> Result<(), ToolError> {
        let mut buf = Vec::new();
        write(&mut buf).map_err(|e| ToolError::new(format!("{} {}: {e}", self.option, self.path.display())))?;
        self.write_all(&buf)
    }
}

/// Renames every staged target into place, once all were written; a target left unwritten is an error of
/// the program and nothing is renamed. When a rename fails, the targets already renamed are removed again
/// (an output that existed before the run is then gone rather than half-updated). Targets dropped without
/// a commit delete their temporary files.
pub fn commit(targets: Vec<Target>) -> Result<(), ToolError> {
    if let Some(t) = targets.iter().find(|t| !t.written) {
        return Err(ToolError::new(format!("{} {}: nothing was written", t.option, t.path.display())));
    }
    let mut done: Vec<PathBuf> = Vec::new();
    for t in targets {
        if let Staged::Temp(tmp) = t.staged {
            if let Err(e) = tmp.persist(&t.path) {
                for p in &done {
                    let _ = std::fs::remove_file(p);
                }
                return Err(ToolError::new(format!("{} {}: {}", t.option, t.path.display(), e.error)));
            }
            done.push(t.path);
        }
    }
    Ok(())
}
