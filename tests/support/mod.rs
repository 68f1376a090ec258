//! Shared by the ABI tests, the FMI fuzz test and the FMU bench: the cdylib cargo built, loaded with
//! dlopen through the project's own importer (src/tools/fmu.rs), and a resources folder for it.
#![allow(dead_code)]

#[path = "../../src/tools/fmu.rs"]
pub mod fmu;

use fmu::{Instance, Library, file_uri};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// The FMU binary of this build. `cargo test` / `cargo bench` compile the library with its cdylib
/// crate type into `target/<profile>/deps/libhelideck.so`, beside the test executable; `cargo build`
/// copies it up to `target/<profile>/`. The newer of the two is the current one.
pub fn library_path() -> PathBuf {
    let exe = std::env::current_exe().expect("test executable path");
    let dir = exe.parent().expect("executable folder").to_path_buf();
    let mut candidates = vec![dir.join("libhelideck.so")];
    if let Some(up) = dir.parent() {
        candidates.push(up.join("libhelideck.so"));
    }
    let newest = candidates
        .iter()
        .filter_map(|p| std::fs::metadata(p).and_then(|m| m.modified()).ok().map(|t| (t, p.clone())))
        .max_by_key(|(t, _)| *t);
    match newest {
        Some((_, p)) => p,
        None => panic!(
            "libhelideck.so not found beside the test executable (looked for {:?}); cargo builds it with the library's cdylib crate type",
            candidates
        ),
    }
}

/// The library, loaded once per test process (an importer loads an FMU binary once, too).
pub fn library() -> &'static Library {
    static LIB: OnceLock<Library> = OnceLock::new();
    LIB.get_or_init(|| Library::load(&library_path()).unwrap_or_else(|e| panic!("{e}")))
}

/// A folder holding this build's aircraft data file as `sh2f.toml`, like an unzipped FMU's resources.
pub fn resources_dir() -> PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("fmu resources");
        std::fs::create_dir_all(&dir).expect("create resources folder");
        let file = dir.join(helideck::model::RESOURCE_FILE_NAME);
        if std::fs::read_to_string(&file).ok().as_deref() != Some(helideck::model::SH2F_TOML) {
            std::fs::write(&file, helideck::model::SH2F_TOML).expect("write sh2f.toml");
        }
        dir
    })
    .clone()
}

pub fn resources_uri() -> String {
    file_uri(&resources_dir())
}

/// A Co-Simulation instance with logging on, in Instantiated state.
pub fn instance(name: &str) -> Instance<'static> {
    Instance::new(library(), name, helideck::fmi::GUID, &resources_uri(), true)
        .unwrap_or_else(|e| panic!("fmi2Instantiate: {e}"))
}
