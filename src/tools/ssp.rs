//! The system `target/ssp/<stem>-frigate.ssp` (SSP 1.0; docs/INTERFACE.md "Second FMU and the system"):
//! `SystemStructure.ssd` and the two FMUs under `resources/`; `<stem>` is `helideck` for the built-in SH-2F
//! and the aircraft file's stem with `package --aircraft FILE`. Everything in the SSD is derived from the
//! two variable tables (helideck's [`Table`] of that aircraft, shipmotion's generated one) and the two
//! model descriptions' unit definitions; nothing lists a variable by hand:
//!
//! - instances `ship` (resources/shipmotion.fmu) and `helo` (resources/<stem>.fmu), each with a
//!   connector for every input, output and parameter of its FMU (type and unit from the table: the
//!   aircraft's gear and lashing names);
//! - a connection from every `ship` output to the `helo` input of the same name;
//! - the units the connectors use (base units copied from the model descriptions);
//! - a default experiment from 0 s to 1800 s with a fixed step of 0.1 s (libcosim reads the step from
//!   its OSP annotation; fmpy and ecos take it as an argument), and the same step in OMSimulator's own
//!   annotation of the system (`org.openmodelica`: `oms:FixedStepMaster`, the one OMSimulator writes);
//! - a parameter set `seaState5Beam` bound to `ship`: every ship parameter at its start value, which is
//!   sea state 5 in beam seas (sea.state = 5, ship.headingToWaves = pi/2), checked here.
//!
//! The SSD's name is an identifier ([`system_name`]: `helideck_frigate`, `<stem>_frigate`), as OMSimulator
//! requires of a model's name (it refuses `helideck-frigate`); the file keeps its name
//! `<stem>-frigate.ssp`. Neither the name nor the OMSimulator annotation changes what libcosim, ecos or
//! fmpy do (tests/python/test_ssp.py). SSP 1.0 puts a system's `ssd:Annotations` last in `ssd:System`,
//! after `ssd:Connections`.

use helideck::fmi::FmiModel;
use helideck::fmi::core::model::TableVariable;
use helideck::models::helideck::fmu::variables::{Causality, Value, VarType};
use helideck::models::helideck::fmu::{MODEL_DESCRIPTION_XML, Table};
use helideck::models::shipmotion::fmu as shipmotion;

/// Instance names (INTERFACE.md).
pub const SHIP: &str = "ship";
pub const HELO: &str = "helo";
/// Where the FMUs sit inside the archive.
pub const SHIP_SOURCE: &str = "resources/shipmotion.fmu";

/// Where the helicopter's FMU `<stem>.fmu` sits inside the archive (`resources/helideck.fmu` by default).
pub fn helo_source(stem: &str) -> String {
    format!("resources/{stem}.fmu")
}
/// The system's fixed communication step, s, and its default stop time.
pub const STEP_S: f64 = 0.1;
pub const STOP_S: f64 = 1800.0;
/// Name of the parameter set bound to `ship`.
pub const PARAMETER_SET: &str = "seaState5Beam";
/// The system element's name (an identifier).
pub const SYSTEM: &str = "frigate";
/// OMSimulator's annotation namespace, as OMSimulator declares it in the SSDs it writes.
pub const OMS_NAMESPACE: &str = "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd";
/// The tolerances OMSimulator writes beside a fixed-step master by default (a fixed-step master of FMUs
/// that step themselves does not use them).
pub const OMS_TOLERANCE: f64 = 1e-4;

/// The SSD's name for the helicopter FMU `<stem>.fmu`: `<stem>_frigate` as an identifier (ASCII letters,
/// digits and `_`, starting with a letter): every other character of the stem becomes `_`, and a stem
/// that does not start with a letter is prefixed `helo_`.
pub fn system_name(stem: &str) -> String {
    let mut id: String = stem.chars().map(|c| if c.is_ascii_alphanumeric() || c == '_' { c } else { '_' }).collect();
    if !id.starts_with(|c: char| c.is_ascii_alphabetic()) {
        id.insert_str(0, "helo_");
    }
    format!("{id}_{SYSTEM}")
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// The SSP connector kind of an FMU variable, `None` for those that are no connector (locals).
fn kind(v: &TableVariable) -> Option<&'static str> {
    match v.causality {
        Causality::Input => Some("input"),
        Causality::Output => Some("output"),
        Causality::Parameter => Some("parameter"),
        Causality::CalculatedParameter => Some("calculatedParameter"),
        _ => None,
    }
}

fn type_element(v: &TableVariable) -> String {
    match v.ty {
        VarType::Real => match v.unit {
            Some(u) => format!("<ssc:Real unit=\"{}\"/>", xml_escape(u)),
            None => "<ssc:Real/>".into(),
        },
        VarType::Integer => "<ssc:Integer/>".into(),
        VarType::Boolean => "<ssc:Boolean/>".into(),
        VarType::String => "<ssc:String/>".into(),
    }
}

/// `(unit name, BaseUnit attributes as written)` of a model description's UnitDefinitions.
fn base_units(xml: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut rest = xml;
    while let Some(at) = rest.find("<Unit name=\"") {
        rest = &rest[at + 12..];
        let name_end = rest.find('"').unwrap_or(0);
        let name = rest[..name_end].to_string();
        let unit_end = rest.find("</Unit>").unwrap_or(rest.len()).min(rest.find("<Unit name=\"").unwrap_or(rest.len()));
        let body = &rest[..unit_end];
        let attrs = body
            .find("<BaseUnit")
            .and_then(|b| body[b + 9..].find("/>").map(|e| body[b + 9..b + 9 + e].trim().to_string()))
            .unwrap_or_default();
        out.push((name, attrs));
    }
    out
}

fn connectors(vars: &[TableVariable]) -> String {
    let mut s = String::from("        <ssd:Connectors>\n");
    for v in vars {
        if let Some(k) = kind(v) {
            s += &format!(
                "          <ssd:Connector name=\"{}\" kind=\"{k}\">{}</ssd:Connector>\n",
                xml_escape(&v.name),
                type_element(v)
            );
        }
    }
    s + "        </ssd:Connectors>\n"
}

fn parameter_value(v: &TableVariable) -> Option<String> {
    Some(match v.start? {
        Value::Real(x) => match v.unit {
            Some(u) => format!("<ssv:Real value=\"{x}\" unit=\"{}\"/>", xml_escape(u)),
            None => format!("<ssv:Real value=\"{x}\"/>"),
        },
        Value::Integer(i) => format!("<ssv:Integer value=\"{i}\"/>"),
        Value::Boolean(b) => format!("<ssv:Boolean value=\"{b}\"/>"),
        Value::String(t) => format!("<ssv:String value=\"{}\"/>", xml_escape(t)),
    })
}

/// The ship's variables as a table (rows of the generated one, names owned).
pub fn ship_variables() -> Vec<TableVariable> {
    shipmotion::ShipMotion::new().variables().to_vec()
}

/// The text of SystemStructure.ssd for the `helo` table of the FMU `<stem>.fmu` and the ship's.
pub fn system_structure(helo: &Table, stem: &str) -> String {
    let helo_source = helo_source(stem);
    let ship = ship_variables();
    let by_name = |name: &str| ship.iter().find(|v| v.name == name).and_then(|v| v.start);
    debug_assert_eq!(by_name("sea.state"), Some(Value::Integer(5)), "the ship's start values are sea state 5");
    debug_assert_eq!(by_name("ship.headingToWaves"), Some(Value::Real(std::f64::consts::FRAC_PI_2)), "beam seas");
    let mut s = String::new();
    s += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    s += "<ssd:SystemStructureDescription\n";
    s += "  xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\"\n";
    s += "  xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\"\n";
    s += "  xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\"\n";
    s += "  xmlns:osp=\"http://opensimulationplatform.com/SSP/OSPAnnotations\"\n";
    s += &format!("  xmlns:oms=\"{OMS_NAMESPACE}\"\n");
    s += &format!("  version=\"1.0\" name=\"{}\"\n", system_name(stem));
    s += "  generationTool=\"helideck package (src/tools/ssp.rs, from the two FMUs' variable tables)\">\n";
    s += &format!(
        "  <ssd:System name=\"{SYSTEM}\" description=\"A frigate's deck motion (shipmotion.fmu) driving a helicopter on its deck ({}.fmu, {}): every ship output into the helo input of the same name\">\n",
        xml_escape(stem),
        xml_escape(&helo.aircraft_name)
    );
    s += "    <ssd:Elements>\n";
    s += &format!(
        "      <ssd:Component name=\"{SHIP}\" type=\"application/x-fmu-sharedlibrary\" source=\"{SHIP_SOURCE}\">\n"
    );
    s += &connectors(&ship);
    s += "        <ssd:ParameterBindings>\n          <ssd:ParameterBinding>\n            <ssd:ParameterValues>\n";
    s += &format!(
        "              <ssv:ParameterSet version=\"1.0\" name=\"{PARAMETER_SET}\">\n                <ssv:Parameters>\n"
    );
    for v in ship.iter().filter(|v| v.causality == Causality::Parameter) {
        if let Some(value) = parameter_value(v) {
            s +=
                &format!("                  <ssv:Parameter name=\"{}\">{value}</ssv:Parameter>\n", xml_escape(&v.name));
        }
    }
    s += "                </ssv:Parameters>\n              </ssv:ParameterSet>\n";
    s += "            </ssd:ParameterValues>\n          </ssd:ParameterBinding>\n        </ssd:ParameterBindings>\n";
    s += "      </ssd:Component>\n";
    s += &format!(
        "      <ssd:Component name=\"{HELO}\" type=\"application/x-fmu-sharedlibrary\" source=\"{}\">\n",
        xml_escape(&helo_source)
    );
    s += &connectors(&helo.variables);
    s += "      </ssd:Component>\n";
    s += "    </ssd:Elements>\n";
    s += "    <ssd:Connections>\n";
    for out in ship.iter().filter(|v| v.causality == Causality::Output) {
        let input = helo.variables.iter().find(|v| v.name == out.name && v.causality == Causality::Input);
        if input.is_some() {
            s += &format!(
                "      <ssd:Connection startElement=\"{SHIP}\" startConnector=\"{0}\" endElement=\"{HELO}\" endConnector=\"{0}\"/>\n",
                xml_escape(&out.name)
            );
        }
    }
    s += "    </ssd:Connections>\n";
    // OMSimulator's master and step, in the form OMSimulator writes (the step libcosim reads below)
    s += "    <ssd:Annotations>\n      <ssc:Annotation type=\"org.openmodelica\">\n";
    s += "        <oms:Annotations><oms:SimulationInformation>\n";
    s += &format!(
        "          <oms:FixedStepMaster description=\"oms-ma\" stepSize=\"{STEP_S}\" absoluteTolerance=\"{OMS_TOLERANCE}\" relativeTolerance=\"{OMS_TOLERANCE}\"/>\n"
    );
    s += "        </oms:SimulationInformation></oms:Annotations>\n";
    s += "      </ssc:Annotation>\n    </ssd:Annotations>\n";
    s += "  </ssd:System>\n";
    // The units the connectors use, base units as the model descriptions define them.
    let mut used: Vec<&str> =
        ship.iter().chain(helo.variables.iter()).filter(|v| kind(v).is_some()).filter_map(|v| v.unit).collect();
    used.sort_unstable();
    used.dedup();
    let defined: Vec<(String, String)> =
        base_units(MODEL_DESCRIPTION_XML).into_iter().chain(base_units(shipmotion::MODEL_DESCRIPTION_XML)).collect();
    s += "  <ssd:Units>\n";
    for u in used {
        let attrs = defined.iter().find(|(n, _)| n == u).map(|(_, a)| a.as_str()).unwrap_or("");
        s += &format!("    <ssc:Unit name=\"{}\"><ssc:BaseUnit {attrs}/></ssc:Unit>\n", xml_escape(u));
    }
    s += "  </ssd:Units>\n";
    s += &format!("  <ssd:DefaultExperiment startTime=\"0\" stopTime=\"{STOP_S}\">\n");
    s += "    <ssd:Annotations>\n      <ssc:Annotation type=\"com.opensimulationplatform\">\n";
    s += &format!("        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize=\"{STEP_S}\"/></osp:Algorithm>\n");
    s += "      </ssc:Annotation>\n    </ssd:Annotations>\n";
    s += "  </ssd:DefaultExperiment>\n";
    s += "</ssd:SystemStructureDescription>\n";
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn is_identifier(s: &str) -> bool {
        s.starts_with(|c: char| c.is_ascii_alphabetic()) && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
    }

    #[test]
    fn the_ssd_is_named_by_an_identifier_made_from_the_fmus_stem() {
        assert_eq!(system_name("helideck"), "helideck_frigate");
        assert_eq!(system_name("nh90"), "nh90_frigate");
        assert_eq!(system_name("my-heli.v2"), "my_heli_v2_frigate");
        assert_eq!(system_name("2seat"), "helo_2seat_frigate");
        assert_eq!(system_name("hélico"), "h_lico_frigate");
        for stem in ["helideck", "sh60b", "a b", "-x", "_y", "9", ""] {
            assert!(is_identifier(&system_name(stem)), "{stem:?} -> {}", system_name(stem));
        }
        assert!(is_identifier(SYSTEM));
    }
}
