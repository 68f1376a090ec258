//! Build script: reads each model's description under `modelDescription/` (the one source of truth for
//! that FMU's variables: `modelDescription.xml` for helideck, `shipmotion.xml` for the ship-motion FMU),
//! checks it against the FMI 2.0 rules that importers enforce (docs/FMI-NOTES.md) and generates
//! `$OUT_DIR/<model>_model_description.rs` (helideck's: `fmi_model_description.rs`, included by
//! `src/models/helideck/fmu/variables.rs`; shipmotion's by `src/models/shipmotion/fmu.rs`): the GUID, the model identifier, the
//! log categories and the value-reference table (value reference, name, type, causality, variability,
//! initial, start, unit) with one named constant per variable.
//!
//! A rule broken in the XML stops the build with every broken rule listed, naming the variable.

use serde::Deserialize;
use std::collections::{BTreeSet, HashMap, HashSet};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// (model description, the modelIdentifier it must declare (the binary's name), generated file).
const MODELS: [(&str, &str, &str); 2] = [
    ("modelDescription/modelDescription.xml", "helideck", "fmi_model_description.rs"),
    ("modelDescription/shipmotion.xml", "shipmotion", "shipmotion_model_description.rs"),
];

// ---------------------------------------------------------------------------------------------
// The XML as written (serde, quick-xml): attributes are `@name`, child elements by tag.

#[derive(Debug, Deserialize)]
struct ModelDescription {
    #[serde(rename = "@fmiVersion")]
    fmi_version: String,
    #[serde(rename = "@modelName")]
    model_name: String,
    #[serde(rename = "@guid")]
    guid: String,
    #[serde(rename = "@version")]
    version: Option<String>,
    #[serde(rename = "@description")]
    description: Option<String>,
    #[serde(rename = "@variableNamingConvention")]
    naming: Option<String>,
    #[serde(rename = "CoSimulation")]
    co_simulation: Option<CoSimulation>,
    #[serde(rename = "ModelExchange")]
    model_exchange: Option<serde::de::IgnoredAny>,
    #[serde(rename = "UnitDefinitions", default)]
    units: UnitDefinitions,
    #[serde(rename = "LogCategories", default)]
    log_categories: LogCategories,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: Option<DefaultExperiment>,
    #[serde(rename = "ModelVariables")]
    variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    structure: ModelStructure,
}

#[derive(Debug, Deserialize)]
struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: String,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    variable_step: Option<String>,
    #[serde(rename = "@canGetAndSetFMUstate")]
    get_set_state: Option<String>,
    #[serde(rename = "@canSerializeFMUstate")]
    serialize_state: Option<String>,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    no_memory_management: Option<String>,
    #[serde(rename = "@canInterpolateInputs")]
    interpolate_inputs: Option<String>,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: Option<String>,
    #[serde(rename = "@canRunAsynchronuously")]
    asynchronous: Option<String>,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: Option<String>,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    once_per_process: Option<String>,
    #[serde(rename = "@providesDirectionalDerivative")]
    directional_derivative: Option<String>,
}

#[derive(Debug, Default, Deserialize)]
struct UnitDefinitions {
    #[serde(rename = "Unit", default)]
    units: Vec<Unit>,
}

#[derive(Debug, Deserialize)]
struct Unit {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "DisplayUnit", default)]
    display_units: Vec<DisplayUnit>,
}

#[derive(Debug, Deserialize)]
struct DisplayUnit {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@factor")]
    factor: Option<String>,
    #[serde(rename = "@offset")]
    offset: Option<String>,
}

#[derive(Debug, Default, Deserialize)]
struct LogCategories {
    #[serde(rename = "Category", default)]
    categories: Vec<Category>,
}

#[derive(Debug, Deserialize)]
struct Category {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@description")]
    description: Option<String>,
}

#[derive(Debug, Deserialize)]
struct DefaultExperiment {
    #[serde(rename = "@stepSize")]
    step_size: Option<String>,
}

#[derive(Debug, Deserialize)]
struct ModelVariables {
    #[serde(rename = "ScalarVariable", default)]
    variables: Vec<ScalarVariable>,
}

#[derive(Debug, Deserialize)]
struct ScalarVariable {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: String,
    #[serde(rename = "@description")]
    description: Option<String>,
    #[serde(rename = "@causality")]
    causality: Option<String>,
    #[serde(rename = "@variability")]
    variability: Option<String>,
    #[serde(rename = "@initial")]
    initial: Option<String>,
    #[serde(rename = "Real")]
    real: Option<TypeAttributes>,
    #[serde(rename = "Integer")]
    integer: Option<TypeAttributes>,
    #[serde(rename = "Boolean")]
    boolean: Option<TypeAttributes>,
    #[serde(rename = "String")]
    string: Option<TypeAttributes>,
    #[serde(rename = "Enumeration")]
    enumeration: Option<serde::de::IgnoredAny>,
}

#[derive(Debug, Deserialize)]
struct TypeAttributes {
    #[serde(rename = "@start")]
    start: Option<String>,
    #[serde(rename = "@unit")]
    unit: Option<String>,
    #[serde(rename = "@displayUnit")]
    display_unit: Option<String>,
    #[serde(rename = "@min")]
    min: Option<String>,
    #[serde(rename = "@max")]
    max: Option<String>,
    #[serde(rename = "@declaredType")]
    declared_type: Option<String>,
}

#[derive(Debug, Deserialize)]
struct ModelStructure {
    #[serde(rename = "Outputs", default)]
    outputs: Unknowns,
    #[serde(rename = "Derivatives")]
    derivatives: Option<serde::de::IgnoredAny>,
    #[serde(rename = "InitialUnknowns", default)]
    initial_unknowns: Unknowns,
}

#[derive(Debug, Default, Deserialize)]
struct Unknowns {
    #[serde(rename = "Unknown", default)]
    unknowns: Vec<Unknown>,
}

#[derive(Debug, Deserialize)]
struct Unknown {
    #[serde(rename = "@index")]
    index: String,
}

// ---------------------------------------------------------------------------------------------
// The checked variable, ready to be written as Rust.

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
enum BaseType {
    Real,
    Integer,
    Boolean,
    String,
}

#[derive(Debug, Clone)]
enum StartValue {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

#[derive(Debug, Clone)]
struct Var {
    name: String,
    vr: u32,
    ty: BaseType,
    causality: &'static str,
    variability: &'static str,
    initial: &'static str,
    start: Option<StartValue>,
    unit: Option<String>,
    display_unit: Option<String>,
    min: Option<f64>,
    max: Option<f64>,
    description: String,
    slot: usize,
}

/// Every broken rule, reported together at the end.
#[derive(Default)]
struct Problems(Vec<String>);

impl Problems {
    fn add(&mut self, message: impl Into<String>) {
        self.0.push(message.into());
    }
}

fn main() {
    println!("cargo:rerun-if-changed=build/main.rs");
    for (xml_path, identifier, generated) in MODELS {
        build_one(xml_path, identifier, generated);
    }
}

fn build_one(xml_path: &str, identifier: &str, generated: &str) {
    println!("cargo:rerun-if-changed={xml_path}");
    let manifest = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"));
    let path = manifest.join(xml_path);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| fail(&path, &[format!("cannot read it: {e}")]));

    let mut problems = Problems::default();
    check_element_order(&text, &mut problems);
    let md: ModelDescription = match quick_xml::de::from_str(&text) {
        Ok(md) => md,
        Err(e) => fail(&path, &[format!("not a readable FMI 2.0 model description: {e}")]),
    };
    let vars = check(&md, identifier, &mut problems);
    if !problems.0.is_empty() {
        fail(&path, &problems.0);
    }
    let code = generate(&md, &vars, xml_path);
    let out_dir = PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    let out = out_dir.join(generated);
    std::fs::write(&out, code).unwrap_or_else(|e| panic!("cannot write {}: {e}", out.display()));
    // The unit room's factors (src/units.rs): helideck's UnitDefinitions, the edges' conversions.
    if identifier == "helideck" {
        let factors =
            format!("// @generated by build/main.rs from {xml_path}'s UnitDefinitions.\n{}", unit_factors(&md, ""));
        let out = out_dir.join("unit_factors.rs");
        std::fs::write(&out, factors).unwrap_or_else(|e| panic!("cannot write {}: {e}", out.display()));
    }
}

fn fail(path: &Path, problems: &[String]) -> ! {
    eprintln!("error: {} breaks {} FMI 2.0 rule(s):", path.display(), problems.len());
    for p in problems {
        eprintln!("  - {p}");
    }
    std::process::exit(1);
}

/// FMI 2.0 fixes the order of fmiModelDescription's children (the schema is an xs:sequence).
fn check_element_order(text: &str, problems: &mut Problems) {
    use quick_xml::events::Event;
    const ORDER: [&str; 9] = [
        "ModelExchange",
        "CoSimulation",
        "UnitDefinitions",
        "TypeDefinitions",
        "LogCategories",
        "DefaultExperiment",
        "VendorAnnotations",
        "ModelVariables",
        "ModelStructure",
    ];
    let mut reader = quick_xml::Reader::from_str(text);
    let mut depth = 0usize;
    let mut last: Option<usize> = None;
    loop {
        let (name, opens) = match reader.read_event() {
            Ok(Event::Start(e)) => (e.name().0.to_string(), true),
            Ok(Event::Empty(e)) => (e.name().0.to_string(), false),
            Ok(Event::End(_)) => {
                depth = depth.saturating_sub(1);
                continue;
            }
            Ok(Event::Eof) => break,
            Ok(_) => continue,
            Err(e) => {
                problems.add(format!("XML syntax error at byte {}: {e}", reader.error_position()));
                return;
            }
        };
        if depth == 0 && name != "fmiModelDescription" {
            problems.add(format!("root element is <{name}>, expected <fmiModelDescription>"));
        }
        if depth == 1 {
            match ORDER.iter().position(|n| *n == name) {
                None => problems.add(format!("<{name}> is not an FMI 2.0 element of fmiModelDescription")),
                Some(i) => {
                    if let Some(prev) = last {
                        if i <= prev {
                            problems.add(format!(
                                "element order: <{name}> after <{}> (the order is {})",
                                ORDER[prev],
                                ORDER.join(", ")
                            ));
                        }
                    }
                    last = Some(i);
                }
            }
        }
        if opens {
            depth += 1;
        }
    }
}

fn check_bool_flag(owner: &str, attr: &str, value: &Option<String>, want: Option<bool>, problems: &mut Problems) {
    match value.as_deref() {
        None => {
            if want.is_some() {
                problems.add(format!("{owner}: {attr} must be given (helideck declares it)"));
            }
        }
        Some(v @ ("true" | "false")) => {
            if let Some(w) = want {
                if (v == "true") != w {
                    problems.add(format!("{owner}: {attr}=\"{v}\" but the binary implements {w}"));
                }
            }
        }
        Some(v) => problems.add(format!("{owner}: {attr}=\"{v}\" is not a lowercase xs:boolean (true/false)")),
    }
}

fn parse_f64(what: &str, s: &str, problems: &mut Problems) -> Option<f64> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Some(v),
        _ => {
            problems.add(format!("{what} = \"{s}\" is not a finite real number"));
            None
        }
    }
}

fn is_uuid(s: &str) -> bool {
    let groups: Vec<&str> = s.split('-').collect();
    groups.len() == 5
        && groups.iter().zip([8, 4, 4, 4, 12]).all(|(g, n)| g.len() == n && g.chars().all(|c| c.is_ascii_hexdigit()))
}

fn is_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// `variableNamingConvention="structured"` without arrays: dot-separated identifiers.
fn is_structured_name(s: &str) -> bool {
    !s.is_empty() && s.split('.').all(is_identifier)
}

fn check(md: &ModelDescription, identifier: &str, problems: &mut Problems) -> Vec<Var> {
    if md.fmi_version != "2.0" {
        problems.add(format!("fmiVersion=\"{}\" must be exactly \"2.0\"", md.fmi_version));
    }
    if !is_uuid(&md.guid) {
        problems.add(format!(
            "guid=\"{}\" must be a plain UUID (8-4-4-4-12 hex digits, no braces): libcosim uses it as a folder name",
            md.guid
        ));
    }
    let crate_version = std::env::var("CARGO_PKG_VERSION").unwrap_or_default();
    if md.version.as_deref() != Some(crate_version.as_str()) {
        problems.add(format!(
            "version=\"{}\" must equal the crate version {crate_version}",
            md.version.as_deref().unwrap_or("")
        ));
    }
    if md.model_name.trim().is_empty() || md.description.as_deref().unwrap_or("").trim().is_empty() {
        problems.add("modelName and description must be non-empty");
    }
    if md.naming.as_deref() != Some("structured") {
        problems.add("variableNamingConvention must be \"structured\" (names like gear.right.normalForce)");
    }
    if md.model_exchange.is_some() {
        problems.add("<ModelExchange> is declared but the binary exports only the Co-Simulation interface");
    }
    match &md.co_simulation {
        None => problems.add("<CoSimulation> is missing"),
        Some(cs) => {
            if cs.model_identifier != identifier || !is_identifier(&cs.model_identifier) {
                problems.add(format!(
                    "CoSimulation modelIdentifier=\"{}\" must be the library name \"{identifier}\" (the binary is binaries/linux64/<modelIdentifier>.so)",
                    cs.model_identifier
                ));
            }
            let owner = "CoSimulation";
            check_bool_flag(owner, "canHandleVariableCommunicationStepSize", &cs.variable_step, Some(true), problems);
            check_bool_flag(owner, "canGetAndSetFMUstate", &cs.get_set_state, Some(true), problems);
            check_bool_flag(owner, "canSerializeFMUstate", &cs.serialize_state, Some(true), problems);
            check_bool_flag(
                owner,
                "canNotUseMemoryManagementFunctions",
                &cs.no_memory_management,
                Some(true),
                problems,
            );
            check_bool_flag(owner, "canInterpolateInputs", &cs.interpolate_inputs, Some(false), problems);
            check_bool_flag(owner, "canRunAsynchronuously", &cs.asynchronous, Some(false), problems);
            check_bool_flag(owner, "needsExecutionTool", &cs.needs_execution_tool, Some(false), problems);
            check_bool_flag(owner, "canBeInstantiatedOnlyOncePerProcess", &cs.once_per_process, Some(false), problems);
            check_bool_flag(owner, "providesDirectionalDerivative", &cs.directional_derivative, Some(false), problems);
            if cs.max_output_derivative_order.as_deref().is_some_and(|v| v != "0") {
                problems
                    .add("CoSimulation maxOutputDerivativeOrder must be 0: the binary provides no output derivatives");
            }
        }
    }

    // units and display units
    let mut units: HashMap<&str, HashSet<&str>> = HashMap::new();
    for u in &md.units.units {
        if u.name.is_empty() || units.contains_key(u.name.as_str()) {
            problems.add(format!("unit \"{}\" is empty or declared twice", u.name));
        }
        let mut displays = HashSet::new();
        for d in &u.display_units {
            if !displays.insert(d.name.as_str()) {
                problems.add(format!("display unit \"{}\" declared twice under unit \"{}\"", d.name, u.name));
            }
            let what = format!("unit \"{}\" display unit \"{}\" factor", u.name, d.name);
            if let Some(f) = parse_f64(&what, d.factor.as_deref().unwrap_or("1"), problems) {
                if f == 0.0 {
                    problems.add(format!("{what} must not be 0"));
                }
            }
            if let Some(o) = &d.offset {
                parse_f64(&format!("unit \"{}\" display unit \"{}\" offset", u.name, d.name), o, problems);
            }
        }
        units.insert(u.name.as_str(), displays);
    }

    // log categories
    let mut cats = HashSet::new();
    for c in &md.log_categories.categories {
        if !is_identifier(&c.name) || !cats.insert(c.name.as_str()) {
            problems.add(format!("log category \"{}\" is not an identifier or is declared twice", c.name));
        }
        if c.description.as_deref().unwrap_or("").is_empty() {
            problems.add(format!("log category \"{}\" needs a description", c.name));
        }
    }
    for required in ["logStatusError", "logStatusWarning", "logEvents", "logCalls"] {
        if !cats.contains(required) {
            problems.add(format!("log category \"{required}\" must be declared (the FMI layer logs under it)"));
        }
    }

    match md.default_experiment.as_ref().and_then(|d| d.step_size.as_deref()) {
        None => problems.add("DefaultExperiment stepSize must be given"),
        Some(s) => {
            if let Some(h) = parse_f64("DefaultExperiment stepSize", s, problems) {
                if h <= 0.0 {
                    problems.add(format!("DefaultExperiment stepSize = {h} must be > 0"));
                }
            }
        }
    }

    // variables
    let mut vars = Vec::new();
    let mut names = HashSet::new();
    let mut vrs = HashSet::new();
    let mut slots: HashMap<BaseType, usize> = HashMap::new();
    for (i, sv) in md.variables.variables.iter().enumerate() {
        let at = format!("variable \"{}\" (index {})", sv.name, i + 1);
        if !is_structured_name(&sv.name) {
            problems.add(format!("{at}: name must be dot-separated identifiers (structured naming, no spaces)"));
        }
        if !names.insert(sv.name.as_str()) {
            problems.add(format!("{at}: name declared twice"));
        }
        let vr: u32 = match sv.value_reference.trim().parse() {
            Ok(v) => v,
            Err(_) => {
                problems
                    .add(format!("{at}: valueReference=\"{}\" is not an unsigned 32-bit integer", sv.value_reference));
                0
            }
        };
        if !vrs.insert(vr) {
            problems.add(format!("{at}: valueReference {vr} is used twice (helideck keeps them unique across types)"));
        }
        if vr > 4096 {
            problems.add(format!(
                "{at}: valueReference {vr} > 4096: keep them dense (the FMI layer indexes a table by them)"
            ));
        }
        let description = sv.description.clone().unwrap_or_default();
        if description.trim().is_empty() {
            problems.add(format!("{at}: needs a description stating its meaning and sign convention"));
        }
        if sv.enumeration.is_some() {
            problems
                .add(format!("{at}: Enumeration is not used (libcosim ignores Enumeration variables): use Integer"));
        }
        let typed: Vec<(BaseType, &TypeAttributes)> = [
            (BaseType::Real, &sv.real),
            (BaseType::Integer, &sv.integer),
            (BaseType::Boolean, &sv.boolean),
            (BaseType::String, &sv.string),
        ]
        .into_iter()
        .filter_map(|(t, a)| a.as_ref().map(|a| (t, a)))
        .collect();
        let Some(&(ty, attrs)) = typed.first() else {
            problems.add(format!("{at}: needs exactly one of <Real>, <Integer>, <Boolean>, <String>"));
            continue;
        };
        if typed.len() > 1 {
            problems.add(format!("{at}: has more than one type element"));
        }
        if attrs.declared_type.is_some() {
            problems.add(format!("{at}: declaredType is not used here: give unit and displayUnit on the variable"));
        }

        let causality: &'static str = match sv.causality.as_deref().unwrap_or("local") {
            "parameter" => "parameter",
            "calculatedParameter" => "calculatedParameter",
            "input" => "input",
            "output" => "output",
            "local" => "local",
            "independent" => "independent",
            other => {
                problems.add(format!("{at}: causality=\"{other}\" is not an FMI 2.0 causality"));
                "local"
            }
        };
        let variability: &'static str = match sv.variability.as_deref() {
            None => {
                problems.add(format!(
                    "{at}: state variability explicitly (FMI 2.0's default is continuous, which fmpy rejects for parameters and Boolean/Integer)"
                ));
                "continuous"
            }
            Some("constant") => "constant",
            Some("fixed") => "fixed",
            Some("tunable") => "tunable",
            Some("discrete") => "discrete",
            Some("continuous") => "continuous",
            Some(other) => {
                problems.add(format!("{at}: variability=\"{other}\" is not an FMI 2.0 variability"));
                "continuous"
            }
        };
        let initial_given = sv.initial.as_deref();
        let initial: &'static str = match initial_given {
            None => match causality {
                "parameter" => "exact",
                "output" | "local" | "calculatedParameter" => "calculated",
                _ => "",
            },
            Some("exact") => "exact",
            Some("approx") => "approx",
            Some("calculated") => "calculated",
            Some(other) => {
                problems.add(format!("{at}: initial=\"{other}\" is not an FMI 2.0 initial"));
                ""
            }
        };

        if ty != BaseType::Real && variability == "continuous" {
            problems.add(format!("{at}: a {ty:?} variable cannot be continuous (use discrete, fixed or tunable)"));
        }
        match causality {
            "input" => {
                if initial_given.is_some() {
                    problems.add(format!("{at}: inputs carry no initial attribute (libcosim logs an error)"));
                }
                if attrs.start.is_none() {
                    problems.add(format!("{at}: inputs need a start value"));
                }
            }
            "parameter" => {
                if !matches!(variability, "fixed" | "tunable") {
                    problems.add(format!("{at}: a parameter is fixed or tunable, not {variability}"));
                }
                if initial != "exact" {
                    problems.add(format!("{at}: a parameter has initial=\"exact\""));
                }
            }
            "output" if !matches!(initial, "calculated" | "approx" | "exact") => {
                problems.add(format!("{at}: an output has initial calculated, approx or exact"));
            }
            "independent" => {
                problems.add(format!("{at}: no independent variable (time) is declared: it keeps libcosim's log clean"))
            }
            _ => {}
        }
        if initial == "calculated" && attrs.start.is_some() {
            problems.add(format!("{at}: initial=\"calculated\" variables have no start value"));
        }
        if matches!(initial, "exact" | "approx") && attrs.start.is_none() {
            problems.add(format!("{at}: initial=\"{initial}\" needs a start value"));
        }

        if let Some(u) = &attrs.unit {
            if ty != BaseType::Real {
                problems.add(format!("{at}: only Real variables have units"));
            }
            match units.get(u.as_str()) {
                None => problems.add(format!("{at}: unit \"{u}\" is not declared in UnitDefinitions")),
                Some(displays) => {
                    if let Some(d) = &attrs.display_unit {
                        if !displays.contains(d.as_str()) {
                            problems.add(format!("{at}: displayUnit \"{d}\" is not declared under unit \"{u}\""));
                        }
                    }
                }
            }
        } else if attrs.display_unit.is_some() {
            problems.add(format!("{at}: displayUnit without unit"));
        } else if ty == BaseType::Real {
            problems.add(format!("{at}: a Real variable needs a unit (\"1\" when dimensionless)"));
        }

        let min = attrs.min.as_deref().and_then(|s| parse_f64(&format!("{at}: min"), s, problems));
        let max = attrs.max.as_deref().and_then(|s| parse_f64(&format!("{at}: max"), s, problems));
        if let (Some(lo), Some(hi)) = (min, max) {
            if lo > hi {
                problems.add(format!("{at}: min {lo} > max {hi}"));
            }
        }
        let start = attrs.start.as_deref().and_then(|s| match ty {
            BaseType::Real => parse_f64(&format!("{at}: start"), s, problems).map(StartValue::Real),
            BaseType::Integer => match s.trim().parse::<i32>() {
                Ok(v) => Some(StartValue::Integer(v)),
                Err(_) => {
                    problems.add(format!("{at}: start=\"{s}\" is not a 32-bit integer"));
                    None
                }
            },
            BaseType::Boolean => match s.trim() {
                "true" => Some(StartValue::Boolean(true)),
                "false" => Some(StartValue::Boolean(false)),
                _ => {
                    problems.add(format!("{at}: start=\"{s}\" is not a lowercase boolean (true/false)"));
                    None
                }
            },
            BaseType::String => Some(StartValue::String(s.to_string())),
        });
        let numeric_start = match &start {
            Some(StartValue::Real(v)) => Some(*v),
            Some(StartValue::Integer(v)) => Some(*v as f64),
            _ => None,
        };
        if let Some(v) = numeric_start {
            if min.is_some_and(|lo| v < lo) || max.is_some_and(|hi| v > hi) {
                problems.add(format!("{at}: start {v} lies outside [min, max]"));
            }
        }

        let slot = slots.entry(ty).or_insert(0);
        vars.push(Var {
            name: sv.name.clone(),
            vr,
            ty,
            causality,
            variability,
            initial,
            start,
            unit: attrs.unit.clone(),
            display_unit: attrs.display_unit.clone(),
            min,
            max,
            description,
            slot: *slot,
        });
        *slot += 1;
    }

    // generated constant names must not collide either
    let mut consts = HashSet::new();
    for v in &vars {
        if !consts.insert(const_name(&v.name)) {
            problems.add(format!(
                "variable \"{}\": its constant name {} collides with another's",
                v.name,
                const_name(&v.name)
            ));
        }
    }

    // ModelStructure: by 1-based position in ModelVariables, in order
    let indices = |u: &Unknowns, what: &str, problems: &mut Problems| -> Vec<usize> {
        u.unknowns
            .iter()
            .filter_map(|k| match k.index.trim().parse::<usize>() {
                Ok(i) if i >= 1 && i <= vars.len() => Some(i),
                _ => {
                    problems.add(format!(
                        "ModelStructure/{what}: index=\"{}\" is not a 1-based ModelVariables position",
                        k.index
                    ));
                    None
                }
            })
            .collect()
    };
    let outputs_listed = indices(&md.structure.outputs, "Outputs", problems);
    let initial_listed = indices(&md.structure.initial_unknowns, "InitialUnknowns", problems);
    let outputs_expected: Vec<usize> =
        vars.iter().enumerate().filter(|(_, v)| v.causality == "output").map(|(i, _)| i + 1).collect();
    let initial_expected: Vec<usize> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            (v.causality == "output" && matches!(v.initial, "approx" | "calculated"))
                || v.causality == "calculatedParameter"
        })
        .map(|(i, _)| i + 1)
        .collect();
    if outputs_listed != outputs_expected {
        problems.add(format!(
            "ModelStructure/Outputs lists {outputs_listed:?}; it must list every output by 1-based ModelVariables position, in order: {outputs_expected:?}"
        ));
    }
    if initial_listed != initial_expected {
        problems.add(format!(
            "ModelStructure/InitialUnknowns lists {initial_listed:?}; it must list exactly the outputs with initial approx/calculated and the calculated parameters, in order: {initial_expected:?}"
        ));
    }
    if md.structure.derivatives.is_some() {
        problems.add("ModelStructure/Derivatives: the model has no continuous states");
    }
    let sorted: BTreeSet<usize> = outputs_listed.iter().copied().collect();
    if sorted.len() != outputs_listed.len() {
        problems.add("ModelStructure/Outputs lists an index twice");
    }
    vars
}

/// `gear.right.normalForce` -> `GEAR_RIGHT_NORMAL_FORCE`.
/// Each declared display unit's factor as `pub const <UNIT>_TO_<DISPLAY>: f64 = ...;` lines.
fn unit_factors(md: &ModelDescription, indent: &str) -> String {
    let unit_const = |n: &str| n.replace('/', "_per_").replace(['.', ' '], "_").to_ascii_uppercase();
    let mut w = String::new();
    for u in &md.units.units {
        for d in &u.display_units {
            let f = d.factor.as_deref().unwrap_or("1").trim().parse::<f64>().unwrap_or(1.0);
            w.push_str(&format!(
                "{indent}pub const {}_TO_{}: f64 = {};\n",
                unit_const(&u.name),
                unit_const(&d.name),
                rust_f64(f)
            ));
        }
    }
    w
}

fn const_name(name: &str) -> String {
    let mut out = String::new();
    for (i, part) in name.split('.').enumerate() {
        if i > 0 {
            out.push('_');
        }
        let mut prev_lower = false;
        for c in part.chars() {
            if c.is_ascii_uppercase() && prev_lower {
                out.push('_');
            }
            prev_lower = c.is_ascii_lowercase() || c.is_ascii_digit();
            out.push(c.to_ascii_uppercase());
        }
    }
    out
}

fn rust_str(s: &str) -> String {
    format!("{s:?}")
}

fn rust_f64(v: f64) -> String {
    // `{:?}` round-trips exactly and always has a decimal point or exponent
    format!("{v:?}")
}

fn opt_str(s: &Option<String>) -> String {
    match s {
        Some(s) => format!("Some({})", rust_str(s)),
        None => "None".into(),
    }
}

fn opt_f64(v: Option<f64>) -> String {
    match v {
        Some(v) => format!("Some({})", rust_f64(v)),
        None => "None".into(),
    }
}

fn camel(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_ascii_uppercase().to_string() + c.as_str(),
        None => String::new(),
    }
}

fn generate(md: &ModelDescription, vars: &[Var], xml_path: &str) -> String {
    let cs = md.co_simulation.as_ref().expect("checked above");
    let count = |t: BaseType| vars.iter().filter(|v| v.ty == t).count();
    let step = md
        .default_experiment
        .as_ref()
        .and_then(|d| d.step_size.as_deref())
        .unwrap_or("1")
        .trim()
        .parse::<f64>()
        .unwrap_or(1.0);
    let max_vr = vars.iter().map(|v| v.vr).max().unwrap_or(0) as usize;
    let mut s = String::new();
    let w = &mut s;
    writeln!(w, "// @generated by build/main.rs from {xml_path}. Do not edit: edit the XML.").unwrap();
    writeln!(w).unwrap();
    writeln!(w, "/// The GUID of this FMU's model description; fmi2Instantiate refuses any other.").unwrap();
    writeln!(w, "pub const GUID: &str = {};", rust_str(&md.guid)).unwrap();
    writeln!(w, "/// CoSimulation modelIdentifier: the binary is binaries/linux64/<this>.so.").unwrap();
    writeln!(w, "pub const MODEL_IDENTIFIER: &str = {};", rust_str(&cs.model_identifier)).unwrap();
    writeln!(w, "pub const MODEL_NAME: &str = {};", rust_str(&md.model_name)).unwrap();
    writeln!(w, "pub const MODEL_DESCRIPTION_TEXT: &str = {};", rust_str(md.description.as_deref().unwrap_or("")))
        .unwrap();
    writeln!(w, "/// DefaultExperiment stepSize, s.").unwrap();
    writeln!(w, "pub const DEFAULT_STEP_SIZE: f64 = {};", rust_f64(step)).unwrap();
    let cats = &md.log_categories.categories;
    writeln!(w, "/// LogCategories, in declaration order: (name, description).").unwrap();
    writeln!(w, "pub const LOG_CATEGORIES: [(&str, &str); {}] = [", cats.len()).unwrap();
    for c in cats {
        writeln!(w, "    ({}, {}),", rust_str(&c.name), rust_str(c.description.as_deref().unwrap_or(""))).unwrap();
    }
    writeln!(w, "];").unwrap();
    writeln!(w, "/// Indices into LOG_CATEGORIES.").unwrap();
    writeln!(w, "pub mod category {{").unwrap();
    for (i, c) in cats.iter().enumerate() {
        writeln!(w, "    pub const {}: usize = {i};", const_name(&c.name)).unwrap();
    }
    writeln!(w, "}}").unwrap();
    writeln!(
        w,
        "/// UnitDefinitions: (unit, [(display unit, factor, offset)]); display value = factor * SI value + offset."
    )
    .unwrap();
    writeln!(w, "pub const UNITS: &[(&str, DisplayUnits)] = &[").unwrap();
    for u in &md.units.units {
        let d: Vec<String> = u
            .display_units
            .iter()
            .map(|d| {
                let f = d.factor.as_deref().unwrap_or("1").trim().parse::<f64>().unwrap_or(1.0);
                let o = d.offset.as_deref().unwrap_or("0").trim().parse::<f64>().unwrap_or(0.0);
                format!("({}, {}, {})", rust_str(&d.name), rust_f64(f), rust_f64(o))
            })
            .collect();
        writeln!(w, "    ({}, &[{}]),", rust_str(&u.name), d.join(", ")).unwrap();
    }
    writeln!(w, "];").unwrap();
    writeln!(w).unwrap();
    writeln!(
        w,
        "/// Each declared display unit's factor as a constant `<UNIT>_TO_<DISPLAY>` (display = factor * SI + offset;"
    )
    .unwrap();
    writeln!(w, "/// '/' spelled PER): the one source of the tools' unit conversions.").unwrap();
    writeln!(w, "pub mod factor {{").unwrap();
    w.push_str(&unit_factors(md, "    "));
    writeln!(w, "}}").unwrap();
    writeln!(w).unwrap();
    writeln!(w, "pub const N_REAL: usize = {};", count(BaseType::Real)).unwrap();
    writeln!(w, "pub const N_INTEGER: usize = {};", count(BaseType::Integer)).unwrap();
    writeln!(w, "pub const N_BOOLEAN: usize = {};", count(BaseType::Boolean)).unwrap();
    writeln!(w, "pub const N_STRING: usize = {};", count(BaseType::String)).unwrap();
    writeln!(w, "pub const N_VARIABLES: usize = {};", vars.len()).unwrap();
    writeln!(w).unwrap();
    writeln!(w, "/// Every variable, in ModelVariables order (position i is the XML's 1-based index i + 1).").unwrap();
    writeln!(w, "pub const VARIABLES: [Variable; {}] = [", vars.len()).unwrap();
    for v in vars {
        let start = match &v.start {
            None => "None".to_string(),
            Some(StartValue::Real(x)) => format!("Some(Value::Real({}))", rust_f64(*x)),
            Some(StartValue::Integer(x)) => format!("Some(Value::Integer({x}))"),
            Some(StartValue::Boolean(x)) => format!("Some(Value::Boolean({x}))"),
            Some(StartValue::String(x)) => format!("Some(Value::String({}))", rust_str(x)),
        };
        let initial =
            if v.initial.is_empty() { "Initial::None".to_string() } else { format!("Initial::{}", camel(v.initial)) };
        writeln!(
            w,
            "    Variable {{ vr: {}, name: {}, ty: VarType::{:?}, causality: Causality::{}, variability: Variability::{}, initial: {initial}, start: {start}, slot: {}, unit: {}, display_unit: {}, min: {}, max: {}, description: {} }},",
            v.vr,
            rust_str(&v.name),
            v.ty,
            camel(v.causality),
            camel(v.variability),
            v.slot,
            opt_str(&v.unit),
            opt_str(&v.display_unit),
            opt_f64(v.min),
            opt_f64(v.max),
            rust_str(&v.description),
        )
        .unwrap();
    }
    writeln!(w, "];").unwrap();
    writeln!(w).unwrap();
    writeln!(w, "/// Position in VARIABLES of each value reference (u16::MAX: no such reference).").unwrap();
    let mut table = vec![u16::MAX; max_vr + 1];
    for (i, v) in vars.iter().enumerate() {
        table[v.vr as usize] = i as u16;
    }
    let cells: Vec<String> = table.iter().map(|i| i.to_string()).collect();
    writeln!(w, "pub const VR_INDEX: [u16; {}] = [{}];", table.len(), cells.join(", ")).unwrap();
    writeln!(w).unwrap();
    for (t, n) in [(BaseType::Real, "f64"), (BaseType::Integer, "i32"), (BaseType::Boolean, "bool")] {
        let starts: Vec<String> = vars
            .iter()
            .filter(|v| v.ty == t)
            .map(|v| match (&v.start, t) {
                (Some(StartValue::Real(x)), _) => rust_f64(*x),
                (Some(StartValue::Integer(x)), _) => x.to_string(),
                (Some(StartValue::Boolean(x)), _) => x.to_string(),
                (_, BaseType::Real) => "0.0".into(),
                (_, BaseType::Integer) => "0".into(),
                _ => "false".into(),
            })
            .collect();
        let upper = format!("{t:?}").to_ascii_uppercase();
        writeln!(w, "/// Start values by {t:?} slot (outputs, which have none, start at zero).").unwrap();
        writeln!(w, "pub const {upper}_START: [{n}; N_{upper}] = [{}];", starts.join(", ")).unwrap();
    }
    writeln!(w).unwrap();
    writeln!(w, "/// Value reference of each variable, by name.").unwrap();
    writeln!(w, "pub mod vr {{").unwrap();
    for v in vars {
        writeln!(w, "    /// `{}`", v.name).unwrap();
        writeln!(w, "    pub const {}: u32 = {};", const_name(&v.name), v.vr).unwrap();
    }
    writeln!(w, "}}").unwrap();
    writeln!(w, "/// Slot of each variable in the instance's array of its type, by name.").unwrap();
    writeln!(w, "pub mod slot {{").unwrap();
    for v in vars {
        writeln!(w, "    /// `{}` ({:?})", v.name, v.ty).unwrap();
        writeln!(w, "    pub const {}: usize = {};", const_name(&v.name), v.slot).unwrap();
    }
    writeln!(w, "}}").unwrap();
    s
}
