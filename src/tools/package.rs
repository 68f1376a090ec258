//! `helideck package`: writes the FMU, `target/fmu/helideck.fmu`, a zip archive (FMI 2.0 section 2.4)
//! holding
//!
//! - `modelDescription.xml`: modelDescription/modelDescription.xml, byte for byte (with `--aircraft FILE`:
//!   the one `helideck::fmi::model_description_xml` writes for that file's variable table);
//! - `binaries/linux64/helideck.so`: the cdylib cargo builds next to this binary (`libhelideck.so`);
//! - `binaries/win64/helideck.dll` with `--win64 FILE`: the same library cross-built for Windows x86_64
//!   (`bash build/win64.sh` builds it and packages both);
//! - `resources/sh2f.toml`: the aircraft data file the FMU loads at instantiation (with `--aircraft FILE`:
//!   that file as `resources/aircraft.toml`);
//! - `documentation/index.html`: what it models, its variables, limits and misuse behaviour.
//!
//! `--aircraft FILE` writes `target/fmu/<file stem>.fmu` by default: the same binaries serve every
//! aircraft (the instance builds the file's variable table at fmi2Instantiate).
//!
//! Without `--aircraft`, `--out` and `--library` it also writes the system (docs/INTERFACE.md, "Second
//! FMU and the system"): `target/fmu/shipmotion.fmu` (modelDescription/shipmotion.xml and
//! `binaries/linux64/shipmotion.so`, the cdylib [`SHIPMOTION_BUILD`] builds in
//! `target/shipmotion/release`) and `target/ssp/helideck-frigate.ssp` ([`super::ssp`]: SystemStructure.ssd and both FMUs).

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};

use helideck::fmi::shipmotion;
use helideck::fmi::{AIRCRAFT_RESOURCE, DEFAULT_RESOURCE, MODEL_DESCRIPTION_XML, MODEL_IDENTIFIER, Table};
use helideck::model::SH2F_TOML;
use zip::write::SimpleFileOptions;

use super::ToolError;
use super::fmu_docs;
use super::ssp;

#[derive(clap::Args, Debug, Default)]
pub struct Args {
    /// Where to write the FMU [target/fmu/helideck.fmu; with --aircraft, target/fmu/<file stem>.fmu]
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Package the FMU for this aircraft data file (TOML, schema 1 or 2): its variables are named after
    /// the file's gear and lashings, and the file ships as resources/aircraft.toml [default: the built-in SH-2F]
    #[arg(long, value_name = "FILE")]
    pub aircraft: Option<PathBuf>,
    /// The FMU binary to ship [libhelideck.so beside this program]
    #[arg(long, value_name = "FILE")]
    pub library: Option<PathBuf>,
    /// Also ship this Windows x86_64 DLL as binaries/win64/helideck.dll (`bash build/win64.sh` cross-builds it)
    #[arg(long, value_name = "FILE")]
    pub win64: Option<PathBuf>,
}

/// How to add the win64 binary, for the messages of a linux64-only packaging.
pub const WIN64_HINT: &str = "no win64 binary: `bash build/win64.sh` cross-builds binaries/win64/helideck.dll and packages both (README, Platforms)";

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

/// The cdylib cargo built beside this program: `target/<profile>/libhelideck.so`.
pub fn locate_library() -> Result<PathBuf, ToolError> {
    locate_named_library(MODEL_IDENTIFIER, "cargo build --release")
}

/// How the shipmotion binary is built: in its own target folder, since building it also writes a
/// `libhelideck.so` without helideck's exports (it links this crate without its `exports` feature).
pub const SHIPMOTION_BUILD: &str = "cargo build --release -p shipmotion --target-dir target/shipmotion";

/// `target/shipmotion/release/libshipmotion.so` (or one beside this program).
pub fn locate_shipmotion() -> Result<PathBuf, ToolError> {
    let file = format!("lib{}.so", shipmotion::MODEL_IDENTIFIER);
    let own = target_dir().join("shipmotion").join("release").join(&file);
    if own.is_file() {
        return Ok(own);
    }
    locate_named_library(shipmotion::MODEL_IDENTIFIER, SHIPMOTION_BUILD)
}

/// The cdylib `lib<identifier>.so` cargo built beside this program; `build` says how to build it.
pub fn locate_named_library(identifier: &str, build: &str) -> Result<PathBuf, ToolError> {
    let file = format!("lib{identifier}.so");
    let exe = std::env::current_exe().map_err(|e| ToolError::new(format!("cannot locate this program: {e}")))?;
    let dir = exe.parent().map(Path::to_path_buf).unwrap_or_default();
    let mut candidates = vec![dir.join(&file)];
    if dir.ends_with("deps") {
        if let Some(up) = dir.parent() {
            candidates.push(up.join(&file));
        }
    } else {
        candidates.push(dir.join("deps").join(&file));
    }
    candidates.into_iter().find(|p| p.is_file()).ok_or_else(|| {
        ToolError::new(format!(
            "the FMU binary {file} is not beside {} (cargo builds it with the library: run `{build}`, or pass --library FILE)",
            exe.display()
        ))
    })
}

/// What an FMU carries besides its binaries: the model description, the aircraft data file and the
/// variable table the documentation lists.
pub struct Content {
    pub model_description: String,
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
        let ac = helideck::model::Aircraft::from_toml_str(&text)
            .map_err(|e| ToolError::input(format!("--aircraft {name}: {e}")))?;
        let table = Table::new(&ac, text.as_bytes());
        Ok(Content {
            model_description: helideck::fmi::model_description_xml(&table),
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
    let library = match &args.library {
        Some(p) => p.clone(),
        None => locate_library()?,
    };
    let stem = match &args.aircraft {
        Some(p) => p.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "aircraft".into()),
        None => MODEL_IDENTIFIER.to_string(),
    };
    let system = args.aircraft.is_none() && args.out.is_none() && args.library.is_none();
    // The ship's binary first: nothing is written when it is missing.
    let ship_library = if system { Some(locate_shipmotion()?) } else { None };
    let out = args.out.clone().unwrap_or_else(|| fmu_dir().join(format!("{stem}.fmu")));
    package_content(&library, args.win64.as_deref(), &out, &content)?;
    println!("wrote {}", out.display());
    if let Some(ship_library) = ship_library {
        let ship_fmu = fmu_dir().join(format!("{}.fmu", shipmotion::MODEL_IDENTIFIER));
        package_shipmotion(&ship_library, &ship_fmu)?;
        println!("wrote {}", ship_fmu.display());
        let ssp = target_dir().join("ssp").join("helideck-frigate.ssp");
        package_ssp(&out, &ship_fmu, &content.table, &ssp)?;
        println!("wrote {}", ssp.display());
    }
    if args.win64.is_none() {
        println!("{WIN64_HINT}");
    }
    Ok(())
}

/// Writes a zip archive of `(name, bytes)` entries (text files 0644, binaries 0755).
fn write_zip(out: &Path, entries: &[(String, &[u8], bool)]) -> Result<(), ToolError> {
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).map_err(|e| ToolError::new(format!("{}: {e}", dir.display())))?;
    }
    let file = File::create(out).map_err(|e| ToolError::new(format!("{}: {e}", out.display())))?;
    let mut zip = zip::ZipWriter::new(file);
    let text =
        SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated).unix_permissions(0o644);
    let fail = |e: &dyn std::fmt::Display| ToolError::new(format!("{}: {e}", out.display()));
    for (name, bytes, executable) in entries {
        let options = if *executable { text.unix_permissions(0o755) } else { text };
        zip.start_file(name.as_str(), options).map_err(|e| fail(&e))?;
        zip.write_all(bytes).map_err(|e| fail(&e))?;
    }
    zip.finish().map_err(|e| fail(&e))?;
    Ok(())
}

/// Writes `shipmotion.fmu`: modelDescription/shipmotion.xml as committed and the linux64 binary.
pub fn package_shipmotion(library: &Path, out: &Path) -> Result<(), ToolError> {
    let binary = std::fs::read(library).map_err(|e| ToolError::input(format!("{}: {e}", library.display())))?;
    if binary.get(..4) != Some(b"\x7fELF") {
        return Err(ToolError::input(format!("{}: not an ELF shared library", library.display())));
    }
    write_zip(
        out,
        &[
            ("modelDescription.xml".into(), shipmotion::MODEL_DESCRIPTION_XML.as_bytes(), false),
            (format!("binaries/linux64/{}.so", shipmotion::MODEL_IDENTIFIER), &binary, true),
        ],
    )
}

/// Writes the SSP archive: SystemStructure.ssd for `helo_table` and the two FMUs under resources/.
pub fn package_ssp(helo_fmu: &Path, ship_fmu: &Path, helo_table: &Table, out: &Path) -> Result<(), ToolError> {
    let read = |p: &Path| std::fs::read(p).map_err(|e| ToolError::new(format!("{}: {e}", p.display())));
    let (helo, ship) = (read(helo_fmu)?, read(ship_fmu)?);
    let ssd = ssp::system_structure(helo_table);
    write_zip(
        out,
        &[
            ("SystemStructure.ssd".into(), ssd.as_bytes(), false),
            (ssp::SHIP_SOURCE.into(), &ship, false),
            (ssp::HELO_SOURCE.into(), &helo, false),
        ],
    )
}

/// Writes the FMU archive with the linux64 binary only.
pub fn package(library: &Path, out: &Path) -> Result<(), ToolError> {
    package_with(library, None, out)
}

/// Writes the default FMU archive: the linux64 binary `library`, and the win64 one when given.
pub fn package_with(library: &Path, win64: Option<&Path>, out: &Path) -> Result<(), ToolError> {
    package_content(library, win64, out, &Content::sh2f())
}

/// Writes the FMU archive of `content`: the linux64 binary `library`, and the win64 one when given.
pub fn package_content(library: &Path, win64: Option<&Path>, out: &Path, content: &Content) -> Result<(), ToolError> {
    let binary = std::fs::read(library).map_err(|e| ToolError::input(format!("{}: {e}", library.display())))?;
    if binary.get(..4) != Some(b"\x7fELF") {
        return Err(ToolError::input(format!("{}: not an ELF shared library", library.display())));
    }
    let dll = match win64 {
        Some(p) => {
            let dll = std::fs::read(p).map_err(|e| ToolError::input(format!("--win64 {}: {e}", p.display())))?;
            check_win64_dll(&dll).map_err(|e| ToolError::input(format!("--win64 {}: {e}", p.display())))?;
            Some(dll)
        }
        None => None,
    };
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).map_err(|e| ToolError::new(format!("{}: {e}", dir.display())))?;
    }
    let file = File::create(out).map_err(|e| ToolError::new(format!("{}: {e}", out.display())))?;
    let mut zip = zip::ZipWriter::new(file);
    let text =
        SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated).unix_permissions(0o644);
    let exe = text.unix_permissions(0o755);
    let html = fmu_docs::index_html_for(
        &content.table,
        content.resource,
        glibc_requirement(&binary).as_deref(),
        dll.is_some(),
    );
    let mut entries: Vec<(String, &[u8], SimpleFileOptions)> = vec![
        ("modelDescription.xml".into(), content.model_description.as_bytes(), text),
        (format!("binaries/linux64/{MODEL_IDENTIFIER}.so"), &binary, exe),
    ];
    if let Some(dll) = &dll {
        entries.push((format!("binaries/win64/{MODEL_IDENTIFIER}.dll"), dll, exe));
    }
    entries.push((format!("resources/{}", content.resource), content.aircraft_file.as_bytes(), text));
    entries.push(("documentation/index.html".into(), html.as_bytes(), text));
    let fail = |e: &dyn std::fmt::Display| ToolError::new(format!("{}: {e}", out.display()));
    for (name, bytes, options) in entries {
        zip.start_file(name.as_str(), options).map_err(|e| fail(&e))?;
        zip.write_all(bytes).map_err(|e| fail(&e))?;
    }
    zip.finish().map_err(|e| fail(&e))?;
    Ok(())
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
    let file = File::open(fmu).map_err(|e| ToolError::new(format!("{}: {e}", fmu.display())))?;
    let mut archive = zip::ZipArchive::new(file).map_err(|e| ToolError::new(format!("{}: {e}", fmu.display())))?;
    archive.extract(dir).map_err(|e| ToolError::new(format!("{}: {e}", fmu.display())))?;
    Ok(())
}
