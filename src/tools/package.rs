//! `helideck package`: writes the FMU, `target/fmu/helideck.fmu`, a zip archive (FMI 2.0 section 2.4)
//! holding
//!
//! - `modelDescription.xml`: modelDescription/modelDescription.xml, byte for byte (with `--aircraft FILE`:
//!   the one `helideck::models::helideck::fmu::model_description_xml` writes for that file's variable table);
//! - `binaries/linux64/helideck.so`: the cdylib of src/fmus/helideck, which `cargo build --release` writes
//!   next to this program (`libhelideck_fmu.so`; run through `cargo run`, this command builds it first);
//! - `binaries/win64/helideck.dll` with `--win64 FILE`: the same library cross-built for Windows x86_64
//!   (`bash build/win64.sh` builds it and packages both);
//! - `resources/sh2f.toml`: the aircraft data file the FMU loads at instantiation (with `--aircraft FILE`:
//!   that file as `resources/aircraft.toml`);
//! - `documentation/index.html`: what it models, its variables, limits and misuse behaviour.
//!
//! Every archive is made in memory and written through the output layer ([`super::output`]): staged
//! beside its path and renamed into place once all of a run's archives are written, so a failed write
//! (a full disk) leaves no partial FMU and no SSP holding an FMU older than the one beside it.
//!
//! `--aircraft FILE` writes `target/fmu/<file stem>.fmu` by default: the same binaries serve every
//! aircraft (the instance builds the file's variable table at fmi2Instantiate).
//!
//! Without `--out` and `--library` it also writes the system (docs/INTERFACE.md, "Second FMU and the
//! system"): `target/fmu/shipmotion.fmu` (modelDescription/shipmotion.xml, `binaries/linux64/shipmotion.so`,
//! the cdylib of src/fmus/shipmotion beside this program (`libshipmotion_fmu.so`), `binaries/win64/shipmotion.dll`
//! with `--ship-win64 FILE`, and `documentation/index.html`) and `target/ssp/helideck-frigate.ssp`
//! ([`super::ssp`]: SystemStructure.ssd and both FMUs); with `--aircraft FILE`, `target/ssp/<file
//! stem>-frigate.ssp` holding `<file stem>.fmu`, its connectors that aircraft's.
//!
//! Beside every FMI 2.0 FMU it writes its FMI 3.0 twin ([`fmi3_path`]: `<stem>-fmi3.fmu` beside
//! `<stem>.fmu`, so `target/fmu/helideck-fmi3.fmu`, `target/fmu/shipmotion-fmi3.fmu`, with `--aircraft FILE`
//! `target/fmu/<file stem>-fmi3.fmu`, with `--out PATH` `<PATH stem>-fmi3.fmu` in PATH's folder), FMI 3.0
//! section 2.5's layout:
//!
//! - `modelDescription.xml`: the FMI 3.0 model description written from the same table and the FMI 2.0
//!   one's header (`helideck::fmi::fmi3::description`);
//! - `binaries/x86_64-linux/<id>.so` and, with `--win64` / `--ship-win64`, `binaries/x86_64-windows/<id>.dll`:
//!   the same files as the FMI 2.0 FMU's `binaries/linux64` and `binaries/win64` (one binary exports both
//!   faces);
//! - `resources/` as the FMI 2.0 FMU's;
//! - `documentation/index.html`: the FMI 3.0 semantics ([`super::fmi3_docs`]), and `documentation/fmi2.html`,
//!   the FMI 2.0 FMU's index.html unchanged.
//!
//! All archives of a run are written together or none. The SSP holds the FMI 2.0 FMUs only (libcosim, its
//! importer here, has no FMI 3.0).

use std::io::{Cursor, Write};
use std::path::{Path, PathBuf};

use helideck::models::helideck::SH2F_TOML;
use helideck::models::helideck::fmu::{
    AIRCRAFT_RESOURCE, CAPABILITIES_FMI3, DEFAULT_RESOURCE, MODEL_DESCRIPTION_XML, MODEL_IDENTIFIER, Table,
    model_description_fmi3_xml,
};
use helideck::models::shipmotion::fmu as shipmotion;
use zip::write::SimpleFileOptions;

use super::ToolError;
use super::fmi3_docs;
use super::fmu_docs;
use super::output::{self, Format, Target, outln};
use super::ssp;

#[derive(clap::Args, Debug, Default)]
pub struct Args {
    /// Where to write the FMU [target/fmu/helideck.fmu; with --aircraft, target/fmu/<file stem>.fmu]; its FMI 3.0
    /// twin goes beside it as <stem>-fmi3.fmu
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Package the FMU for this aircraft data file (TOML, schema 1 or 2): its variables are named after
    /// the file's gear and lashings, and the file ships as resources/aircraft.toml [default: the built-in SH-2F]
    #[arg(long, value_name = "FILE")]
    pub aircraft: Option<PathBuf>,
    /// The FMU binary to ship [libhelideck_fmu.so beside this program]
    #[arg(long, value_name = "FILE")]
    pub library: Option<PathBuf>,
    /// Also ship this Windows x86_64 DLL as binaries/win64/helideck.dll (`bash build/win64.sh` cross-builds it)
    #[arg(long, value_name = "FILE")]
    pub win64: Option<PathBuf>,
    /// Also ship this Windows x86_64 DLL as the shipmotion FMU's binaries/win64/shipmotion.dll (the system
    /// packaging only: no --aircraft, --out or --library; `bash build/win64.sh` cross-builds it)
    #[arg(long, value_name = "FILE")]
    pub ship_win64: Option<PathBuf>,
}

/// How to add the win64 binary, for the messages of a linux64-only packaging.
pub const WIN64_HINT: &str = "no win64 binary: `bash build/win64.sh` cross-builds binaries/win64/helideck.dll and packages both (docs/GUIDE.md, Platforms)";

/// The cargo target folder this program runs from (`target/`), else `./target`.
pub fn target_dir() -> PathBuf {
    if let Some(dir) = std::env::var_os("CARGO_TARGET_DIR") {
        return PathBuf::from(dir);
    }
    if let Ok(exe) = std::env::current_exe() {
        let mut dir = exe.parent().map(Path::to_path_buf);
        if dir.as_ref().is_some_and(|d| d.ends_with("deps")) {
            dir = dir.and_then(|d| d.parent().map(Path::to_path_buf));
        }
        // target/<profile>/helideck: cargo marks its target folder with CACHEDIR.TAG
        if let Some(target) = dir.as_ref().and_then(|d| d.parent()) {
            if target.join("CACHEDIR.TAG").exists() {
                return target.to_path_buf();
            }
        }
    }
    PathBuf::from("target")
}

/// Where the FMU and the default run's results go: `target/fmu`.
pub fn fmu_dir() -> PathBuf {
    target_dir().join("fmu")
}

/// The helideck FMU binary cargo built beside this program: `target/<profile>/libhelideck_fmu.so`.
pub fn locate_library() -> Result<PathBuf, ToolError> {
    locate_fmu_binary(MODEL_IDENTIFIER)
}

/// The shipmotion FMU binary cargo built beside this program: `target/<profile>/libshipmotion_fmu.so`.
pub fn locate_shipmotion() -> Result<PathBuf, ToolError> {
    locate_fmu_binary(shipmotion::MODEL_IDENTIFIER)
}

/// The workspace member of a model's FMU binary (src/fmus/<identifier>), and its cdylib's file name.
pub fn fmu_member(identifier: &str) -> (String, String) {
    (format!("{identifier}-fmu"), format!("lib{identifier}_fmu.so"))
}

/// The command that builds every FMU binary and this program, in one target folder.
pub const BUILD: &str = "cargo build --release";

/// Brings the FMU binaries beside this program up to date when it runs under cargo (`cargo run --release
/// -- package`: cargo names itself in `CARGO` and the package in `CARGO_MANIFEST_DIR`), so a fresh clone
/// packages with that one command; elsewhere (an installed program) the binaries must be there already.
pub fn build_fmu_binaries() -> Result<(), ToolError> {
    let (Some(cargo), Some(manifest)) = (std::env::var_os("CARGO"), std::env::var_os("CARGO_MANIFEST_DIR")) else {
        return Ok(());
    };
    let exe = std::env::current_exe().map_err(|e| ToolError::new(format!("cannot locate this program: {e}")))?;
    let profile = exe.parent().and_then(Path::file_name).and_then(|p| p.to_str()).unwrap_or("release").to_string();
    let mut cmd = std::process::Command::new(cargo);
    cmd.arg("build").current_dir(manifest);
    cmd.args(super::fmu::profile_args(&profile));
    for id in [MODEL_IDENTIFIER, shipmotion::MODEL_IDENTIFIER] {
        cmd.args(["-p", &fmu_member(id).0]);
    }
    if std::env::var_os("CARGO_TARGET_DIR").is_none() {
        cmd.arg("--target-dir").arg(target_dir());
    }
    let status =
        cmd.status().map_err(|e| ToolError::new(format!("cannot run cargo to build the FMU binaries: {e}")))?;
    if !status.success() {
        return Err(ToolError::new(format!("building the FMU binaries failed ({status}): run `{BUILD}` and see why")));
    }
    Ok(())
}

/// The cdylib of a model's FMU member beside this program (`lib<identifier>_fmu.so`).
pub fn locate_fmu_binary(identifier: &str) -> Result<PathBuf, ToolError> {
    let file = fmu_member(identifier).1;
    let exe = std::env::current_exe().map_err(|e| ToolError::new(format!("cannot locate this program: {e}")))?;
    let dir = exe.parent().map(Path::to_path_buf).unwrap_or_default();
    let mut candidates = vec![dir.join(&file)];
    if dir.ends_with("deps") {
        if let Some(up) = dir.parent() {
            candidates.push(up.join(&file));
        }
    }
    candidates.into_iter().find(|p| p.is_file()).ok_or_else(|| {
        ToolError::new(format!(
            "the FMU binary {file} is not beside {}: run `{BUILD}` (it builds every FMU binary with this program), or pass --library FILE",
            exe.display()
        ))
    })
}

/// What an FMU carries besides its binaries: the model description, the aircraft data file and the
/// variable table the documentation lists.
pub struct Content {
    pub model_description: String,
    /// The FMI 3.0 FMU's model description (from the same table).
    pub model_description_fmi3: String,
    /// File name in `resources/`.
    pub resource: &'static str,
    pub aircraft_file: String,
    pub table: Table,
}

impl Content {
    /// The default FMU: the built-in SH-2F, modelDescription/modelDescription.xml as committed.
    pub fn sh2f() -> Content {
        Content {
            model_description: MODEL_DESCRIPTION_XML.to_string(),
            model_description_fmi3: model_description_fmi3_xml(&Table::sh2f()),
            resource: DEFAULT_RESOURCE,
            aircraft_file: SH2F_TOML.to_string(),
            table: Table::sh2f(),
        }
    }

    /// The FMU for an aircraft data file; a file that cannot be read or does not load is refused (exit 2)
    /// naming the file and the field.
    pub fn for_file(path: &Path) -> Result<Content, ToolError> {
        let name = path.display();
        let text = std::fs::read_to_string(path).map_err(|e| ToolError::input(format!("--aircraft {name}: {e}")))?;
        let ac = helideck::models::helideck::Aircraft::from_toml_str(&text)
            .map_err(|e| ToolError::input(format!("--aircraft {name}: {e}")))?;
        let table = Table::new(&ac, text.as_bytes());
        Ok(Content {
            model_description: helideck::models::helideck::fmu::model_description_xml(&table),
            model_description_fmi3: model_description_fmi3_xml(&table),
            resource: AIRCRAFT_RESOURCE,
            aircraft_file: text,
            table,
        })
    }
}

pub fn run(args: &Args) -> Result<(), ToolError> {
    // The aircraft file first: a file that does not load is refused before anything is written.
    let content = match &args.aircraft {
        Some(p) => Content::for_file(p)?,
        None => Content::sh2f(),
    };
    let system = args.out.is_none() && args.library.is_none();
    if args.ship_win64.is_some() && !system {
        return Err(ToolError::input(
            "--ship-win64: the shipmotion FMU is packaged with the system only (no --out or --library)",
        ));
    }
    if args.library.is_none() || system {
        build_fmu_binaries()?;
    }
    let library = match &args.library {
        Some(p) => p.clone(),
        None => locate_library()?,
    };
    let stem = match &args.aircraft {
        Some(p) => p.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "aircraft".into()),
        None => MODEL_IDENTIFIER.to_string(),
    };
    // Every input first (the ship's binary too): nothing is written when one is missing or wrong.
    let out = match &args.out {
        Some(p) => p.clone(),
        None => default_path(fmu_dir().join(format!("{stem}.fmu")))?,
    };
    let helo = fmu_archive(&library, args.win64.as_deref(), &content)?;
    let helo3 = fmu3_archive(&library, args.win64.as_deref(), &content)?;
    let option = if args.out.is_some() { "--out" } else { "package" };
    let out3 = fmi3_path(&out);
    let mut binaries = vec![library.clone()];
    let mut system_archives = Vec::new();
    if system {
        let ship_library = locate_shipmotion()?;
        let ship = shipmotion_archive(&ship_library, args.ship_win64.as_deref())?;
        let ship3 = shipmotion3_archive(&ship_library, args.ship_win64.as_deref())?;
        let ssp = ssp_archive(&helo, &ship, &content.table, &stem)?;
        let ship_out = fmu_dir().join(format!("{}.fmu", shipmotion::MODEL_IDENTIFIER));
        system_archives.push(("package", fmi3_path(&ship_out), ship3));
        system_archives.insert(0, ("package", ship_out, ship));
        system_archives.push((
            "package",
            default_path(target_dir().join("ssp").join(format!("{stem}-frigate.ssp")))?,
            ssp,
        ));
        binaries.push(ship_library);
    }
    let mut archives = vec![(option, out, helo), (option, out3, helo3)];
    archives.extend(system_archives);
    write_all(&archives)?;
    for (_, path, _) in &archives {
        outln!("wrote {}", path.display())?;
    }
    for lib in &binaries {
        if !exports_fmi3(lib) {
            outln!(
                "note: {} exports no fmi3InstantiateCoSimulation: its -fmi3.fmu is written but no FMI 3.0 importer can instantiate it (build the FMI 3.0 face)",
                lib.display()
            )?;
        }
    }
    if args.win64.is_none() {
        outln!("{WIN64_HINT}")?;
    }
    Ok(())
}

/// The FMI 3.0 twin of the FMI 2.0 FMU at `fmu2`: `<stem>-fmi3.<extension>` in the same folder (`.fmu`
/// when `fmu2` has no extension): `target/fmu/helideck.fmu` -> `target/fmu/helideck-fmi3.fmu`.
pub fn fmi3_path(fmu2: &Path) -> PathBuf {
    let stem = fmu2.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| MODEL_IDENTIFIER.into());
    let ext = fmu2.extension().map(|e| e.to_string_lossy().into_owned()).unwrap_or_else(|| "fmu".into());
    fmu2.with_file_name(format!("{stem}-fmi3.{ext}"))
}

/// Whether a binary names `fmi3InstantiateCoSimulation` (its dynamic symbol table does when it exports the
/// FMI 3.0 face).
fn exports_fmi3(library: &Path) -> bool {
    const NAME: &[u8] = b"fmi3InstantiateCoSimulation";
    std::fs::read(library).is_ok_and(|b| b.windows(NAME.len()).any(|w| w == NAME))
}

/// `path`, a default output path under target/, with its folder made (a folder given with `--out` must
/// exist, as for every command's outputs).
fn default_path(path: PathBuf) -> Result<PathBuf, ToolError> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| ToolError::new(format!("{}: {e}", dir.display())))?;
    }
    Ok(path)
}

/// Writes every `(option, path, bytes)` archive of a run through the output layer: all of them or none.
fn write_all(archives: &[(&str, PathBuf, Vec<u8>)]) -> Result<(), ToolError> {
    let mut targets = Vec::with_capacity(archives.len());
    for (option, path, _) in archives {
        targets.push(Target::new(option, path, Format::Text)?);
    }
    for (target, (_, _, bytes)) in targets.iter_mut().zip(archives) {
        target.write_all(bytes)?;
    }
    output::commit(targets)
}

/// A zip archive of `(name, bytes, executable)` entries (text files 0644, binaries 0755), in memory.
fn zip_archive(entries: &[(String, &[u8], bool)]) -> Result<Vec<u8>, ToolError> {
    let mut zip = zip::ZipWriter::new(Cursor::new(Vec::new()));
    let text =
        SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated).unix_permissions(0o644);
    let fail = |e: &dyn std::fmt::Display| ToolError::new(format!("zip archive: {e}"));
    for (name, bytes, executable) in entries {
        let options = if *executable { text.unix_permissions(0o755) } else { text };
        zip.start_file(name.as_str(), options).map_err(|e| fail(&e))?;
        zip.write_all(bytes).map_err(|e| fail(&e))?;
    }
    Ok(zip.finish().map_err(|e| fail(&e))?.into_inner())
}

/// The bytes of an ELF shared library (the linux64 binary), or the reason it is refused (exit 2).
fn read_elf(library: &Path) -> Result<Vec<u8>, ToolError> {
    let binary = std::fs::read(library).map_err(|e| ToolError::input(format!("{}: {e}", library.display())))?;
    if binary.get(..4) != Some(b"\x7fELF") {
        return Err(ToolError::input(format!("{}: not an ELF shared library", library.display())));
    }
    Ok(binary)
}

/// The bytes of a Windows x86_64 DLL given to `option`, or the reason it is refused (exit 2).
fn read_dll(option: &str, path: &Path) -> Result<Vec<u8>, ToolError> {
    let dll = std::fs::read(path).map_err(|e| ToolError::input(format!("{option} {}: {e}", path.display())))?;
    check_win64_dll(&dll).map_err(|e| ToolError::input(format!("{option} {}: {e}", path.display())))?;
    Ok(dll)
}

/// The shipmotion FMU: modelDescription/shipmotion.xml as committed, the linux64 binary, the win64 one
/// when given, and its documentation.
pub fn shipmotion_archive(library: &Path, win64: Option<&Path>) -> Result<Vec<u8>, ToolError> {
    let doc = fmu_docs::shipmotion_index_html;
    let win64 = win64.map(|p| ("--ship-win64", p));
    let doc = |glibc: Option<&str>, win64: bool| vec![("index.html".to_string(), doc(glibc, win64))];
    fmu_zip(Fmi::V2, shipmotion::MODEL_IDENTIFIER, shipmotion::MODEL_DESCRIPTION_XML, library, win64, None, doc)
}

/// The shipmotion FMU's FMI 3.0 twin: its FMI 3.0 model description, the same binaries, the FMI 3.0
/// documentation and the FMI 2.0 one beside it.
pub fn shipmotion3_archive(library: &Path, win64: Option<&Path>) -> Result<Vec<u8>, ToolError> {
    let id = shipmotion::MODEL_IDENTIFIER;
    let doc = |glibc: Option<&str>, win64: bool| {
        let caps = shipmotion::CAPABILITIES_FMI3;
        let name = shipmotion::MODEL_IDENTIFIER; // its modelName too
        vec![
            (
                "index.html".to_string(),
                fmi3_docs::index_html(fmi3_docs::Model::Shipmotion, id, name, shipmotion::GUID, caps, glibc, win64),
            ),
            (fmi3_docs::FMI2_PAGE.to_string(), fmu_docs::shipmotion_index_html(glibc, win64)),
        ]
    };
    let win64 = win64.map(|p| ("--ship-win64", p));
    fmu_zip(Fmi::V3, id, &shipmotion::model_description_fmi3_xml(), library, win64, None, doc)
}

/// The SSP archive: SystemStructure.ssd for `helo_table` and the two FMUs under resources/, the helicopter's
/// as `<stem>.fmu`.
pub fn ssp_archive(helo_fmu: &[u8], ship_fmu: &[u8], helo_table: &Table, stem: &str) -> Result<Vec<u8>, ToolError> {
    let ssd = ssp::system_structure(helo_table, stem);
    zip_archive(&[
        ("SystemStructure.ssd".into(), ssd.as_bytes(), false),
        (ssp::SHIP_SOURCE.into(), ship_fmu, false),
        (ssp::helo_source(stem), helo_fmu, false),
    ])
}

/// Writes the default FMU archive (the built-in SH-2F) with the linux64 binary only.
pub fn package(library: &Path, out: &Path) -> Result<(), ToolError> {
    let archive = fmu_archive(library, None, &Content::sh2f())?;
    write_all(&[("package", default_path(out.to_path_buf())?, archive)])
}

/// The helideck FMU archive of `content`: the linux64 binary `library`, and the win64 one when given.
pub fn fmu_archive(library: &Path, win64: Option<&Path>, content: &Content) -> Result<Vec<u8>, ToolError> {
    let resource = (format!("resources/{}", content.resource), content.aircraft_file.as_bytes());
    let doc = |glibc: Option<&str>, win64: bool| {
        vec![("index.html".to_string(), fmu_docs::index_html_for(&content.table, content.resource, glibc, win64))]
    };
    let win64 = win64.map(|p| ("--win64", p));
    fmu_zip(Fmi::V2, MODEL_IDENTIFIER, &content.model_description, library, win64, Some(resource), doc)
}

/// The FMI 3.0 twin of the helideck FMU archive of `content`: its FMI 3.0 model description, the same
/// binaries and resource file, the FMI 3.0 documentation and the FMI 2.0 one beside it.
pub fn fmu3_archive(library: &Path, win64: Option<&Path>, content: &Content) -> Result<Vec<u8>, ToolError> {
    let resource = (format!("resources/{}", content.resource), content.aircraft_file.as_bytes());
    let doc = |glibc: Option<&str>, win64: bool| {
        let t = &content.table;
        let model = fmi3_docs::Model::Helideck;
        vec![
            (
                "index.html".to_string(),
                fmi3_docs::index_html(model, MODEL_IDENTIFIER, &t.model_name, &t.guid, CAPABILITIES_FMI3, glibc, win64),
            ),
            (fmi3_docs::FMI2_PAGE.to_string(), fmu_docs::index_html_for(t, content.resource, glibc, win64)),
        ]
    };
    let win64 = win64.map(|p| ("--win64", p));
    fmu_zip(Fmi::V3, MODEL_IDENTIFIER, &content.model_description_fmi3, library, win64, Some(resource), doc)
}

/// The FMI version of an archive, for its binaries' folders.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fmi {
    V2,
    V3,
}

impl Fmi {
    /// The folders under `binaries/` of Linux and Windows x86_64: FMI 2.0's `linux64` and `win64` (section
    /// 2.4), FMI 3.0's platform tuples `x86_64-linux` and `x86_64-windows` (section 2.5.1.1).
    pub fn platforms(self) -> (&'static str, &'static str) {
        match self {
            Fmi::V2 => ("linux64", "win64"),
            Fmi::V3 => ("x86_64-linux", "x86_64-windows"),
        }
    }
}

/// An FMU archive (FMI 2.0 section 2.4, FMI 3.0 section 2.5) of model `id`: `model_description`, the
/// Linux binary `library` and the Windows DLL (given with its option) as binaries/<platform>/<id> in
/// `fmi`'s folders, the resource file, and the documentation/ pages (index.html first), which `doc`
/// writes from the binary's glibc requirement and whether the DLL ships.
fn fmu_zip(
    fmi: Fmi,
    id: &str,
    model_description: &str,
    library: &Path,
    win64: Option<(&str, &Path)>,
    resource: Option<(String, &[u8])>,
    doc: impl FnOnce(Option<&str>, bool) -> Vec<(String, String)>,
) -> Result<Vec<u8>, ToolError> {
    let (linux, windows) = fmi.platforms();
    let binary = read_elf(library)?;
    let dll = win64.map(|(option, p)| read_dll(option, p)).transpose()?;
    let pages = doc(glibc_requirement(&binary).as_deref(), dll.is_some());
    let mut entries = vec![
        ("modelDescription.xml".to_string(), model_description.as_bytes(), false),
        (format!("binaries/{linux}/{id}.so"), &binary[..], true),
    ];
    if let Some(dll) = &dll {
        entries.push((format!("binaries/{windows}/{id}.dll"), dll, true));
    }
    if let Some((name, bytes)) = resource {
        entries.push((name, bytes, false));
    }
    for (name, html) in &pages {
        entries.push((format!("documentation/{name}"), html.as_bytes(), false));
    }
    zip_archive(&entries)
}

/// A Windows x86_64 DLL (PE/COFF: `MZ`, the `PE` signature at the offset in 0x3c, machine 0x8664
/// AMD64, the DLL characteristic bit), or why not.
pub fn check_win64_dll(b: &[u8]) -> Result<(), String> {
    if b.get(..2) != Some(b"MZ") {
        return Err("not a Windows PE file (no MZ header)".into());
    }
    let at = b.get(0x3c..0x40).map(|x| u32::from_le_bytes([x[0], x[1], x[2], x[3]]) as usize).unwrap_or(usize::MAX);
    let pe = at.checked_add(24).and_then(|end| b.get(at..end)).ok_or("truncated PE header")?;
    if &pe[..4] != b"PE\0\0" {
        return Err("not a Windows PE file (no PE signature)".into());
    }
    let machine = u16::from_le_bytes([pe[4], pe[5]]);
    if machine != 0x8664 {
        return Err(format!("PE machine 0x{machine:04x}, not x86_64 (0x8664)"));
    }
    let characteristics = u16::from_le_bytes([pe[22], pe[23]]);
    if characteristics & 0x2000 == 0 {
        return Err("a Windows x86_64 program, not a DLL".into());
    }
    Ok(())
}

/// The newest glibc symbol version the binary asks for (for example `GLIBC_2.34`): the oldest Linux it loads on.
pub fn glibc_requirement(binary: &[u8]) -> Option<String> {
    const TAG: &[u8] = b"GLIBC_2.";
    let mut best: Option<(u32, u32)> = None;
    let mut i = 0;
    while let Some(at) = binary[i..].windows(TAG.len()).position(|w| w == TAG) {
        let start = i + at + TAG.len();
        let digits = |from: usize| binary[from..].iter().take_while(|b| b.is_ascii_digit()).count();
        let n = digits(start);
        if n > 0 {
            let minor: u32 = std::str::from_utf8(&binary[start..start + n]).ok()?.parse().ok()?;
            let patch = if binary.get(start + n) == Some(&b'.') {
                let m = digits(start + n + 1);
                std::str::from_utf8(&binary[start + n + 1..start + n + 1 + m])
                    .ok()
                    .and_then(|t| t.parse().ok())
                    .unwrap_or(0)
            } else {
                0
            };
            best = best.max(Some((minor, patch)));
        }
        i = start;
    }
    best.map(|(minor, patch)| if patch > 0 { format!("2.{minor}.{patch}") } else { format!("2.{minor}") })
}

/// Unzips an FMU into `dir` (emptied first), as an importer does before loading it.
pub fn extract(fmu: &Path, dir: &Path) -> Result<(), ToolError> {
    if dir.exists() {
        std::fs::remove_dir_all(dir).map_err(|e| ToolError::new(format!("{}: {e}", dir.display())))?;
    }
    let file = std::fs::File::open(fmu).map_err(|e| ToolError::new(format!("{}: {e}", fmu.display())))?;
    let mut archive = zip::ZipArchive::new(file).map_err(|e| ToolError::new(format!("{}: {e}", fmu.display())))?;
    archive.extract(dir).map_err(|e| ToolError::new(format!("{}: {e}", fmu.display())))?;
    Ok(())
}
