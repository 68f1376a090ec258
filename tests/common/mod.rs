//! The one helper module of the integration tests and the FMU bench (`mod common;`): the repository's own
//! reference data (tests/data/) and documentation (docs/), the `helideck` binary and scratch paths, and the
//! FMU binary cargo built, loaded with dlopen through the project's own importer (src/tools/fmu.rs). Nothing
//! here reads outside the repository.
#![allow(dead_code)]

#[path = "../../src/tools/fmu.rs"]
pub mod fmu;
pub mod fmu3;
pub mod layouts;

use fmu::{Instance, Library, file_uri};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;

// ---------------------------------------------------------------------------------------------------------
// The repository's data and documentation

/// A path inside this repository.
pub fn repo_path(relative: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(relative)
}

/// `tests/data/<name>`: the reference tables and the golden conditions (docs/MODEL.md sections 6 and 7).
pub fn data_path(name: &str) -> PathBuf {
    repo_path("tests/data").join(name)
}

/// A CSV of tests/data: header and numeric rows; `#` lines are comments. Non-numeric cells read as NaN.
pub fn data_csv(name: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let path = data_path(name);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines().filter(|l| !l.trim_start().starts_with('#') && !l.trim().is_empty());
    let header: Vec<String> = lines.next().expect("header").split(',').map(|s| s.trim().to_string()).collect();
    let rows = lines.map(|l| l.split(',').map(|c| c.trim().parse().unwrap_or(f64::NAN)).collect()).collect();
    (header, rows)
}

/// docs/INTERFACE.md's FMU variable names in one table (`"Inputs ("`, `"Outputs ("`): the first column, split
/// at commas.
pub fn interface_names(table_heading: &str) -> Vec<String> {
    let path = repo_path("docs/INTERFACE.md");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut names = Vec::new();
    let mut inside = false;
    for line in text.lines() {
        if line.starts_with(table_heading) {
            inside = true;
            continue;
        }
        if inside {
            if line.starts_with('|') {
                let cell = line.split('|').nth(1).unwrap().trim();
                if cell != "name" && !cell.starts_with("---") {
                    names.extend(cell.split(',').map(|n| n.trim().to_string()));
                }
            } else if !names.is_empty() {
                break;
            }
        }
    }
    assert!(!names.is_empty(), "{}: no table under a line starting {table_heading:?}", path.display());
    names
}

/// A numeric CSV written by the tools: header and rows.
pub fn read_numeric_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let header = lines.next().expect("header").split(',').map(String::from).collect();
    let rows = lines.map(|l| l.split(',').map(|c| c.parse::<f64>().unwrap()).collect()).collect();
    (header, rows)
}

// ---------------------------------------------------------------------------------------------------------
// The command line

/// Runs this build's `helideck` binary.
pub fn helideck(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_helideck")).args(args).output().expect("run helideck")
}

/// The standard output of a run that must have succeeded (else the test fails with its standard error).
pub fn ok(o: &Output) -> String {
    assert!(o.status.success(), "helideck failed: {}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// The JSON summary a successful run printed (`--json`).
pub fn json(o: &Output) -> serde_json::Value {
    serde_json::from_str(&ok(o)).expect("JSON summary")
}

/// A path as the command line takes it.
pub fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// A fresh, empty scratch folder `helideck-tests-<group>-<pid>/<name>` in the system's temporary folder.
pub fn scratch_dir(group: &str, name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("helideck-tests-{group}-{}", std::process::id())).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap_or_else(|e| panic!("{}: {e}", d.display()));
    d
}

/// A scratch file path `helideck-tests-<group>-<pid>/<name>` (its folder exists; the file does not).
pub fn scratch_file(group: &str, name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("helideck-tests-{group}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap_or_else(|e| panic!("{}: {e}", d.display()));
    let f = d.join(name);
    let _ = std::fs::remove_file(&f);
    f
}

// ---------------------------------------------------------------------------------------------------------
// The FMU binary (ABI tests, FMI fuzz test, FMU bench)

/// The FMU binary of a model, `target/<profile>/lib<identifier>_fmu.so` (the workspace member
/// src/fmus/<identifier>), brought up to date once per test process and model with `cargo build -p
/// <identifier>-fmu` in this build's profile and target folder: `cargo test` builds the library's test
/// targets, not the members' cdylibs.
pub fn fmu_binary(identifier: &str) -> PathBuf {
    let exe = std::env::current_exe().expect("test executable path");
    let deps = exe.parent().expect("executable folder");
    let profile_dir = if deps.ends_with("deps") { deps.parent().expect("profile folder") } else { deps };
    let profile = profile_dir.file_name().and_then(|p| p.to_str()).expect("profile name").to_string();
    let target = profile_dir.parent().expect("target folder");
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(cargo);
    cmd.args(["build", "-p", &format!("{identifier}-fmu"), "--target-dir"]).arg(target);
    cmd.args(fmu::profile_args(&profile));
    let out = cmd.current_dir(env!("CARGO_MANIFEST_DIR")).output().expect("run cargo build");
    assert!(out.status.success(), "cargo build -p {identifier}-fmu: {}", String::from_utf8_lossy(&out.stderr));
    profile_dir.join(format!("lib{identifier}_fmu.so"))
}

/// The helideck FMU binary of this build ([`fmu_binary`]).
pub fn library_path() -> PathBuf {
    static PATH: OnceLock<PathBuf> = OnceLock::new();
    PATH.get_or_init(|| fmu_binary("helideck")).clone()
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
        let file = dir.join(helideck::models::helideck::RESOURCE_FILE_NAME);
        if std::fs::read_to_string(&file).ok().as_deref() != Some(helideck::models::helideck::SH2F_TOML) {
            std::fs::write(&file, helideck::models::helideck::SH2F_TOML).expect("write sh2f.toml");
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
    Instance::new(library(), name, helideck::models::helideck::fmu::GUID, &resources_uri(), true)
        .unwrap_or_else(|e| panic!("fmi2Instantiate: {e}"))
}

// ---------------------------------------------------------------------------------------------------------
// Deterministic random conditions

/// A 64-bit linear congruential generator (Knuth's MMIX constants): the same draws on every run and machine.
pub struct Lcg(pub u64);

impl Lcg {
    /// Uniform in [0, 1), from the top 53 bits.
    pub fn unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
}

// ---------------------------------------------------------------------------------------------------------
// The second FMU binary (shipmotion, a workspace member: src/fmus/shipmotion)

/// The shipmotion FMU binary of this build ([`fmu_binary`]).
pub fn shipmotion_library_path() -> PathBuf {
    static PATH: OnceLock<PathBuf> = OnceLock::new();
    PATH.get_or_init(|| fmu_binary("shipmotion")).clone()
}

/// The shipmotion library, loaded once per test process.
pub fn shipmotion_library() -> &'static Library {
    static LIB: OnceLock<Library> = OnceLock::new();
    LIB.get_or_init(|| Library::load(&shipmotion_library_path()).unwrap_or_else(|e| panic!("{e}")))
}

/// A shipmotion instance with logging on, in Instantiated state (it needs no resources; the URI given is
/// helideck's resources folder, as an importer always passes one).
pub fn ship_instance(name: &str) -> Instance<'static> {
    Instance::new(shipmotion_library(), name, helideck::models::shipmotion::fmu::GUID, &resources_uri(), true)
        .unwrap_or_else(|e| panic!("fmi2Instantiate (shipmotion): {e}"))
}

// ---------------------------------------------------------------------------------------------------------
// Deck-motion records for the dynamic mode

/// The helideck FMU's nine deck-motion inputs, in the order of [`deck_values`].
pub const DECK_INPUTS: [u32; 9] = [
    helideck::models::helideck::fmu::variables::vr::SHIP_ROLL,
    helideck::models::helideck::fmu::variables::vr::SHIP_PITCH,
    helideck::models::helideck::fmu::variables::vr::SHIP_ROLL_RATE,
    helideck::models::helideck::fmu::variables::vr::SHIP_PITCH_RATE,
    helideck::models::helideck::fmu::variables::vr::SHIP_ROLL_ACCEL,
    helideck::models::helideck::fmu::variables::vr::SHIP_PITCH_ACCEL,
    helideck::models::helideck::fmu::variables::vr::SHIP_ACCEL_X,
    helideck::models::helideck::fmu::variables::vr::SHIP_ACCEL_Y,
    helideck::models::helideck::fmu::variables::vr::SHIP_ACCEL_Z,
];

/// A deck state's values for [`DECK_INPUTS`].
pub fn deck_values(d: &helideck::models::helideck::DeckState) -> [f64; 9] {
    [
        d.roll_rad,
        d.pitch_rad,
        d.roll_rate_radps,
        d.pitch_rate_radps,
        d.roll_accel_radps2,
        d.pitch_accel_radps2,
        d.accel_deck_mps2.x,
        d.accel_deck_mps2.y,
        d.accel_deck_mps2.z,
    ]
}

/// `seconds` of a sea state in beam seas (frigate, 256 components, seed 3) sampled every `dt_s`.
pub fn beam_sea_record(sea_state: u32, seconds: f64, dt_s: f64) -> Vec<helideck::models::helideck::DeckState> {
    use helideck::models::shipmotion::{MotionGenerator, Seaway, ShipModel, Synthesis};
    let sea = Seaway::sea_state(sea_state, 90f64.to_radians()).expect("a tabulated sea state");
    let g = MotionGenerator::new(&ShipModel::frigate(), &sea, &Synthesis { components: 256, seed: 3 }).expect("motion");
    g.series(seconds, dt_s).iter().map(|m| m.deck_state()).collect()
}

// ---------------------------------------------------------------------------------------------------------
// Slow deck ramps through the dynamic mode (the dynamic half of the slide-onset harness)

/// Which deck angle a [`Ramp`] turns.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RampAxis {
    /// `ship.roll`, starboard side down for a positive rate.
    Roll,
    /// `ship.pitch`, bow down for a positive rate.
    Pitch,
}

/// A deck turned from level at a steady rate (the rate given as the input it is), every other input the
/// configuration's and calm; the heading is the configuration's `heading_rad`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ramp {
    pub axis: RampAxis,
    pub rate_radps: f64,
}

impl Ramp {
    /// The deck at `angle_rad` on this ramp.
    pub fn deck(&self, angle_rad: f64) -> helideck::models::helideck::DeckState {
        let mut d = helideck::models::helideck::DeckState::default();
        match self.axis {
            RampAxis::Roll => (d.roll_rad, d.roll_rate_radps) = (angle_rad, self.rate_radps),
            RampAxis::Pitch => (d.pitch_rad, d.pitch_rate_radps) = (angle_rad, self.rate_radps),
        }
        d
    }
}

/// The communication step of [`dynamic_first_gross_slide`], s (inputs held over it, as an FMU's).
pub const RAMP_STEP_S: f64 = 0.05;

/// The deck angle (rad, signed as the ramp's) at the first communication step whose end reports a gross
/// slide (`slide.active`) in the dynamic mode, from rest on the level deck, at the aircraft's default
/// internal step; `None` when the helicopter tips over, goes off the deck or reaches 60 deg first.
pub fn dynamic_first_gross_slide(
    ac: &helideck::models::helideck::Aircraft,
    cfg: &helideck::models::helideck::Config,
    ramp: Ramp,
) -> Option<f64> {
    use helideck::models::helideck::{DynamicParams, Plant};
    let params = DynamicParams { step_s: helideck::models::helideck::default_step_s(ac), sink_rate_mps: 0.0 };
    let start = ramp.deck(0.0);
    let mut state = Plant::new(ac, cfg, &start).start(ac, cfg, &start, &params);
    let mut t = 0.0;
    loop {
        let angle = ramp.rate_radps * (t + RAMP_STEP_S);
        let deck = ramp.deck(angle);
        let plant = Plant::new(ac, cfg, &deck);
        plant.advance(&mut state, RAMP_STEP_S, params.step_s).expect("a stable step");
        t += RAMP_STEP_S;
        let r = plant.report(ac, &state);
        if r.slide_active {
            return Some(angle);
        }
        if r.tipped || r.off_deck || angle.abs() > 60f64.to_radians() {
            return None;
        }
    }
}
