//! The FMI 3.0 model descriptions are the FMI 2.0 ones in FMI 3.0's words: for the built-in SH-2F, the
//! SH-60B and NH90 data files and the shipmotion FMU, both texts are parsed (quick-xml) and every FMI 2.0
//! variable has an FMI 3.0 twin with the same name, value reference, causality, variability, initial,
//! start, min, max, unit, displayUnit and description (FMI 2.0's function and status names in FMI 3.0's),
//! the type element named as FMI 3.0 names it; FMI 3.0 has nothing else but `time`; the units, log
//! categories and default experiment are the same elements; the ModelStructure lists the same outputs and
//! initial unknowns, by value reference, in the same order; the capability flags are each model's. And
//! `helideck package --aircraft FILE --out PATH` writes `<PATH stem>-fmi3.fmu` beside PATH, the FMI 3.0
//! layout around the same binary, resources and FMI 2.0 documentation.

mod common;

use helideck::fmi::fmi3::description::{Capabilities3, TIME_VALUE_REFERENCE};
use helideck::models::helideck::fmu::{Table, model_description_fmi3_xml, model_description_xml};
use helideck::models::helideck::{self as model, Aircraft};
use helideck::models::shipmotion::fmu as shipmotion;
use quick_xml::XmlVersion;
use quick_xml::events::{BytesStart, Event};

/// An XML element: name, attributes in document order, child elements.
#[derive(Debug, Clone, PartialEq)]
struct Node {
    name: String,
    attrs: Vec<(String, String)>,
    children: Vec<Node>,
}

impl Node {
    fn attr(&self, name: &str) -> Option<&str> {
        self.attrs.iter().find(|(k, _)| k == name).map(|(_, v)| v.as_str())
    }

    fn child(&self, name: &str) -> Option<&Node> {
        self.children.iter().find(|c| c.name == name)
    }

    fn keys(&self) -> Vec<&str> {
        let mut k: Vec<&str> = self.attrs.iter().map(|(k, _)| k.as_str()).collect();
        k.sort_unstable();
        k
    }
}

fn node(e: &BytesStart<'_>) -> Node {
    let attrs = e
        .attributes()
        .map(|a| {
            let a = a.expect("an attribute");
            (a.key.0.to_string(), a.normalized_value(XmlVersion::Implicit1_0).expect("a value").into_owned())
        })
        .collect();
    Node { name: e.name().0.to_string(), attrs, children: Vec::new() }
}

/// The root element of `xml`.
fn parse(xml: &str) -> Node {
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut stack: Vec<Node> = Vec::new();
    loop {
        match reader.read_event().unwrap_or_else(|e| panic!("XML error at byte {}: {e}", reader.error_position())) {
            Event::Start(e) => stack.push(node(&e)),
            Event::Empty(e) => {
                let n = node(&e);
                stack.last_mut().expect("a root").children.push(n);
            }
            Event::End(_) => {
                let n = stack.pop().expect("an open element");
                match stack.last_mut() {
                    Some(parent) => parent.children.push(n),
                    None => return n,
                }
            }
            Event::Eof => panic!("no closed root element"),
            _ => {}
        }
    }
}

/// FMI 2.0's type element names and FMI 3.0's for them.
const TYPES: [(&str, &str); 3] = [("Real", "Float64"), ("Integer", "Int32"), ("Boolean", "Boolean")];

/// The value of a start, min or max attribute: the same text, or the same double.
fn same_value(a: &str, b: &str) -> bool {
    a == b || matches!((a.parse::<f64>(), b.parse::<f64>()), (Ok(x), Ok(y)) if x.to_bits() == y.to_bits())
}

/// Checks one model's FMI 3.0 description against its FMI 2.0 one.
fn check(what: &str, fmi2_xml: &str, fmi3_xml: &str, caps: Capabilities3) {
    let (md2, md3) = (parse(fmi2_xml), parse(fmi3_xml));
    assert_eq!(md3.name, "fmiModelDescription", "{what}");
    assert_eq!(md3.attr("fmiVersion"), Some("3.0"), "{what}");
    assert!(!fmi3_xml.contains("fmi2"), "{what}: the FMI 3.0 description names an FMI 2.0 function or status");

    // the root's children in the order of the FMI 3.0 schema's xs:sequence
    let order: Vec<&str> = md3.children.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(
        order,
        [
            "CoSimulation",
            "UnitDefinitions",
            "TypeDefinitions",
            "LogCategories",
            "DefaultExperiment",
            "ModelVariables",
            "ModelStructure"
        ],
        "{what}"
    );

    // header
    for key in ["modelName", "description", "version", "variableNamingConvention"] {
        assert_eq!(md3.attr(key), md2.attr(key), "{what}: {key}");
    }
    assert_eq!(md3.attr("instantiationToken"), md2.attr("guid"), "{what}: the instantiationToken is the GUID");
    let (cs2, cs3) =
        (md2.child("CoSimulation").expect("FMI 2.0 CoSimulation"), md3.child("CoSimulation").expect("FMI 3.0"));
    for (k2, k3) in [
        ("modelIdentifier", "modelIdentifier"),
        ("canHandleVariableCommunicationStepSize", "canHandleVariableCommunicationStepSize"),
        ("canGetAndSetFMUstate", "canGetAndSetFMUState"),
        ("canSerializeFMUstate", "canSerializeFMUState"),
    ] {
        assert_eq!(cs3.attr(k3), cs2.attr(k2), "{what}: CoSimulation {k3}");
    }
    for (key, value) in [
        ("canHandleVariableCommunicationStepSize", true),
        ("canGetAndSetFMUState", true),
        ("canSerializeFMUState", true),
        ("hasEventMode", caps.has_event_mode),
        ("mightReturnEarlyFromDoStep", caps.might_return_early_from_do_step),
        ("canReturnEarlyAfterIntermediateUpdate", caps.can_return_early_after_intermediate_update),
        ("providesIntermediateUpdate", caps.provides_intermediate_update),
        ("providesEvaluateDiscreteStates", false),
    ] {
        assert_eq!(cs3.attr(key), Some(if value { "true" } else { "false" }), "{what}: CoSimulation {key}");
    }
    for element in ["UnitDefinitions", "LogCategories", "DefaultExperiment"] {
        assert_eq!(md3.child(element), md2.child(element), "{what}: {element}");
    }
    let units = md2.child("UnitDefinitions").expect("units");
    assert!(
        ["deg", "kn", "gn"]
            .iter()
            .all(|d| units.children.iter().any(|u| u.children.iter().any(|c| c.attr("name") == Some(d)))),
        "{what}: the display units"
    );
    assert!(
        units.children.iter().all(|u| u.name == "Unit" && u.child("BaseUnit").is_some() || u.attr("name") == Some("1")),
        "{what}: base units"
    );

    // variables
    let vars2 = &md2.child("ModelVariables").expect("FMI 2.0 variables").children;
    let vars3 = &md3.child("ModelVariables").expect("FMI 3.0 variables").children;
    assert!(vars2.iter().all(|v| v.name == "ScalarVariable"), "{what}");
    for v2 in vars2 {
        let name = v2.attr("name").expect("a name");
        let ty2 = v2.children.first().expect("a type element");
        let v3 = vars3
            .iter()
            .find(|v| v.attr("name") == Some(name))
            .unwrap_or_else(|| panic!("{what}: {name} has no FMI 3.0 twin"));
        let &(_, ty3) =
            TYPES.iter().find(|(t2, _)| *t2 == ty2.name).unwrap_or_else(|| panic!("{what}: {name}: type {}", ty2.name));
        assert_eq!(v3.name, ty3, "{what}: {name}: FMI 2.0 {} is FMI 3.0 {ty3}", ty2.name);
        assert!(v3.children.is_empty(), "{what}: {name}: an FMI 3.0 scalar has no child element");
        // the same attributes, FMI 2.0's split over ScalarVariable and its type element
        // (the unit and display unit through FMI 3.0's declaredType)
        let mut keys2: Vec<&str> =
            v2.keys().into_iter().chain(ty2.keys()).filter(|k| !matches!(*k, "unit" | "displayUnit")).collect();
        if ty2.attr("unit").is_some() {
            keys2.push("declaredType");
        }
        keys2.sort_unstable();
        assert_eq!(v3.keys(), keys2, "{what}: {name}: attributes");
        for key in ["valueReference", "causality", "variability", "initial"] {
            assert_eq!(v3.attr(key), v2.attr(key), "{what}: {name}: {key}");
        }
        let declared = v3.attr("declaredType").map(|t| {
            md3.child("TypeDefinitions")
                .and_then(|d| d.children.iter().find(|c| c.name == "Float64Type" && c.attr("name") == Some(t)))
                .unwrap_or_else(|| panic!("{what}: {name}: declaredType {t} is not defined"))
        });
        for key in ["unit", "displayUnit"] {
            assert_eq!(declared.and_then(|d| d.attr(key)), ty2.attr(key), "{what}: {name}: {key}");
        }
        for key in ["start", "min", "max"] {
            match (v3.attr(key), ty2.attr(key)) {
                (Some(a), Some(b)) => assert!(same_value(a, b), "{what}: {name}: {key} {a} against FMI 2.0's {b}"),
                (a, b) => assert_eq!(a, b, "{what}: {name}: {key}"),
            }
        }
        let (d2, d3) = (v2.attr("description").expect("described"), v3.attr("description").expect("described"));
        assert!(!d2.contains("fmi3"), "{what}: {name}");
        assert_eq!(d3.replace("fmi3", "fmi2"), d2, "{what}: {name}: the description differs in more than FMI's names");
    }
    let extra: Vec<&Node> =
        vars3.iter().filter(|v| !vars2.iter().any(|v2| v2.attr("name") == v.attr("name"))).collect();
    assert_eq!(extra.len(), 1, "{what}: FMI 3.0 has one variable more than FMI 2.0, time: {extra:?}");
    let time = extra[0];
    assert_eq!(time.name, "Float64", "{what}");
    assert_eq!(time.attr("name"), Some("time"), "{what}");
    assert_eq!(time.attr("causality"), Some("independent"), "{what}");
    assert_eq!(time.attr("variability"), Some("continuous"), "{what}");
    assert_eq!(time.attr("start"), None, "{what}: the independent variable has no start");
    assert_eq!(time.attr("initial"), None, "{what}: the independent variable has no initial");
    let time_vr = TIME_VALUE_REFERENCE.to_string();
    assert_eq!(time.attr("valueReference"), Some(time_vr.as_str()), "{what}");
    assert!(vars2.iter().all(|v| v.attr("valueReference") != Some(&time_vr)), "{what}: time's value reference is free");
    let mut vrs: Vec<&str> = vars3.iter().map(|v| v.attr("valueReference").expect("vr")).collect();
    vrs.sort_unstable();
    vrs.dedup();
    assert_eq!(vrs.len(), vars3.len(), "{what}: value references unique");

    // ModelStructure: FMI 2.0's 1-based indices and FMI 3.0's value references name the same variables
    let ms2 = md2.child("ModelStructure").expect("FMI 2.0 ModelStructure");
    let ms3 = md3.child("ModelStructure").expect("FMI 3.0 ModelStructure");
    for (list2, element3) in [("Outputs", "Output"), ("InitialUnknowns", "InitialUnknown")] {
        let from2: Vec<&str> = ms2
            .child(list2)
            .map(|l| l.children.as_slice())
            .unwrap_or_default()
            .iter()
            .map(|u| {
                assert_eq!(u.keys(), ["index"], "{what}: FMI 2.0 lists no dependencies");
                let i: usize = u.attr("index").expect("an index").parse().expect("a number");
                vars2[i - 1].attr("valueReference").expect("vr")
            })
            .collect();
        let from3: Vec<&str> = ms3
            .children
            .iter()
            .filter(|u| u.name == element3)
            .map(|u| {
                assert_eq!(u.keys(), ["valueReference"], "{what}: FMI 3.0 lists no dependencies either");
                u.attr("valueReference").expect("vr")
            })
            .collect();
        assert!(!from2.is_empty(), "{what}: {list2}");
        assert_eq!(from3, from2, "{what}: ModelStructure {element3}");
    }
    assert!(ms3.children.iter().all(|u| u.name == "Output" || u.name == "InitialUnknown"), "{what}");
}

fn helideck_table(file: &str) -> Table {
    let path = format!("{}/src/models/helideck/data/{file}.toml", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let ac = Aircraft::from_toml_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"));
    Table::new(&ac, text.as_bytes())
}

fn check_helideck(what: &str, table: &Table) {
    let fmi3 = model_description_fmi3_xml(table);
    let out = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("{what}-fmi3.xml"));
    std::fs::write(&out, &fmi3).expect("written");
    check(what, &model_description_xml(table), &fmi3, model::fmu::CAPABILITIES_FMI3);
}

#[test]
fn the_sh2f_fmi3_description_is_the_fmi2_one_in_fmi3_words() {
    check_helideck("sh2f", &Table::sh2f());
}

#[test]
fn the_sh60b_fmi3_description_is_the_fmi2_one_in_fmi3_words() {
    check_helideck("sh60b", &helideck_table("sh60b"));
}

#[test]
fn the_nh90_fmi3_description_is_the_fmi2_one_in_fmi3_words() {
    let table = helideck_table("nh90");
    assert!(!table.lashing_names.is_empty() || table.gear_names.len() > 3, "nh90 has a table of its own");
    check_helideck("nh90", &table);
}

#[test]
fn the_shipmotion_fmi3_description_is_the_fmi2_one_in_fmi3_words() {
    check(
        "shipmotion",
        shipmotion::MODEL_DESCRIPTION_XML,
        &shipmotion::model_description_fmi3_xml(),
        shipmotion::CAPABILITIES_FMI3,
    );
}

#[test]
fn the_capabilities_are_each_models() {
    let all = Capabilities3 {
        has_event_mode: true,
        might_return_early_from_do_step: true,
        can_return_early_after_intermediate_update: true,
        provides_intermediate_update: true,
    };
    assert_eq!(model::fmu::CAPABILITIES_FMI3, all, "helideck locates events, returns early, updates intermediately");
    assert_eq!(
        shipmotion::CAPABILITIES_FMI3,
        Capabilities3 {
            might_return_early_from_do_step: false,
            can_return_early_after_intermediate_update: false,
            provides_intermediate_update: false,
            ..all
        },
        "shipmotion has no events; it accepts Event Mode"
    );
}

#[test]
fn a_table_that_takes_times_value_reference_is_refused() {
    let mut rows = shipmotion::VARIABLES.to_vec();
    rows[0].vr = TIME_VALUE_REFERENCE;
    let e = helideck::fmi::fmi3::description::model_description_xml(
        shipmotion::MODEL_DESCRIPTION_XML,
        &rows,
        shipmotion::CAPABILITIES_FMI3,
    )
    .expect_err("refused");
    assert!(e.contains("independent variable"), "{e}");
}

fn zip_entry(fmu: &std::path::Path, name: &str) -> Option<Vec<u8>> {
    use std::io::Read;
    let mut archive = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let mut entry = archive.by_name(name).ok()?;
    let mut bytes = Vec::new();
    entry.read_to_end(&mut bytes).unwrap();
    Some(bytes)
}

#[test]
fn package_writes_the_fmi3_twin_beside_the_out_path() {
    let file = format!("{}/src/models/helideck/data/nh90.toml", env!("CARGO_MANIFEST_DIR"));
    let dir = common::scratch_dir("fmi3_description", "package");
    let (fmu2, fmu3) = (dir.join("my nh90.fmu"), dir.join("my nh90-fmi3.fmu"));
    let o = common::helideck(&["package", "--aircraft", &file, "--out", fmu2.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.contains(&format!("wrote {}", fmu3.display())), "{stdout}");
    let entry = |fmu: &std::path::Path, name: &str| {
        zip_entry(fmu, name).unwrap_or_else(|| panic!("{} has no {name}", fmu.display()))
    };
    let table = helideck_table("nh90");
    assert_eq!(String::from_utf8(entry(&fmu3, "modelDescription.xml")).unwrap(), model_description_fmi3_xml(&table));
    assert_eq!(entry(&fmu3, "binaries/x86_64-linux/helideck.so"), entry(&fmu2, "binaries/linux64/helideck.so"));
    assert_eq!(entry(&fmu3, "resources/aircraft.toml"), entry(&fmu2, "resources/aircraft.toml"));
    assert_eq!(entry(&fmu3, "documentation/fmi2.html"), entry(&fmu2, "documentation/index.html"));
    let html = String::from_utf8(entry(&fmu3, "documentation/index.html")).unwrap();
    for words in
        ["FMI 3.0", "earlyReturn", "lastSuccessfulTime", "eventHandlingNeeded", "1e-6 s", "fmi2.html", &table.guid]
    {
        assert!(html.contains(words), "the FMI 3.0 page says {words}");
    }
    assert!(zip_entry(&fmu3, "binaries/linux64/helideck.so").is_none(), "no FMI 2.0 folder in the FMI 3.0 FMU");
}
