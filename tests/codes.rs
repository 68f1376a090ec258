//! The FMU's coded Integers (`status`, `model.mode`, `rotor.state`, `slide.criterion`) have one source each,
//! the model's enum (src/models/helideck/codes.rs): modelDescription.xml's description and min/max, every
//! aircraft's table, docs/INTERFACE.md's variable tables, the docs' prose and the FMU's event texts follow
//! it. The Python helpers read the codes from modelDescription.xml by the same rule as [`listed_in`]
//! (tests/python/helideck_fmu.py, `codes`).

#[path = "common/mod.rs"]
mod common;

use helideck::fmi::core::model::FmiModel;
use helideck::models::helideck::codes::listed;
use helideck::models::helideck::fmu::variables::by_name;
use helideck::models::helideck::fmu::{Helideck, Table};
use helideck::models::helideck::{Aircraft, Code, ModeKind, RotorState, SHIPPED, SlideCriterion, Status};

/// The `<code> <name>` items of a description: every parenthesised part dropped, the rest split on commas
/// and semicolons, and in each item a number at its start or after a ": ", then the words after it up to a
/// colon ("Rotor state: 1 turning, 2 stopped (blades extended), 3 folded" lists 1 turning, 2 stopped and 3
/// folded).
fn listed_in(text: &str) -> Vec<(i32, String)> {
    let mut plain = String::new();
    let mut depth = 0;
    for c in text.chars() {
        depth += usize::from(c == '(');
        if depth == 0 {
            plain.push(c);
        }
        depth -= usize::from(c == ')' && depth > 0);
    }
    plain
        .split([',', ';'])
        .filter_map(|item| {
            let item = item.trim();
            let starts = std::iter::once(0).chain(item.match_indices(": ").map(|(i, _)| i + 2));
            starts.into_iter().find_map(|k| {
                let (number, rest) = item[k..].split_once(' ')?;
                let code: i32 = number.parse().ok()?;
                let name = rest.split(':').next()?.trim();
                (!name.is_empty()).then(|| (code, name.to_string()))
            })
        })
        .collect()
}

fn owned(list: Vec<(i32, &str)>) -> Vec<(i32, String)> {
    list.into_iter().map(|(c, n)| (c, n.to_string())).collect()
}

/// Each coded variable with its enum's `(code, name)` list.
fn coded() -> [(&'static str, Vec<(i32, String)>); 4] {
    [
        ("status", owned(listed::<Status>())),
        ("model.mode", owned(listed::<ModeKind>())),
        ("rotor.state", owned(listed::<RotorState>())),
        ("slide.criterion", owned(listed::<SlideCriterion>())),
    ]
}

#[test]
fn the_model_description_lists_each_enum_s_codes_and_declares_their_range() {
    for (name, codes) in coded() {
        let v = by_name(name).unwrap_or_else(|| panic!("{name} is no variable"));
        assert_eq!(listed_in(v.description), codes, "{name}: {}", v.description);
        let (lo, hi) = (codes.first().unwrap().0, codes.last().unwrap().0);
        assert_eq!((v.min, v.max), (Some(f64::from(lo)), Some(f64::from(hi))), "{name}: min, max");
    }
    // and so does every shipped aircraft's table (its model description)
    for (file, toml) in SHIPPED {
        let table = Table::new(&Aircraft::from_toml_str(toml).unwrap(), toml.as_bytes());
        for (name, codes) in coded() {
            let v = table.by_name(name).unwrap();
            assert_eq!(listed_in(&v.description), codes, "{file}: {name}");
        }
        assert!(
            table.description.contains("quasi-steady (model.mode = 1")
                && table.description.contains("dynamic (model.mode = 2")
        );
    }
}

#[test]
fn the_interface_docs_list_each_enum_s_codes() {
    let text = std::fs::read_to_string(common::repo_path("docs/INTERFACE.md")).unwrap();
    for (name, codes) in coded() {
        let rows: Vec<&str> = text.lines().filter(|l| l.starts_with(&format!("| {name} |"))).collect();
        assert!(!rows.is_empty(), "docs/INTERFACE.md has no row for {name}");
        for row in rows {
            let meaning = row.trim_end_matches('|').rsplit('|').next().unwrap();
            assert_eq!(listed_in(meaning), codes, "docs/INTERFACE.md, {name}: {meaning}");
        }
    }
    // the prose's "tipped over (4)" forms name a status by its own code
    for doc in ["docs/INTERFACE.md", "docs/MODEL.md", "README.md"] {
        let text = std::fs::read_to_string(common::repo_path(doc)).unwrap();
        for s in Status::ALL {
            for other in Status::ALL.iter().filter(|o| *o != s) {
                let wrong = format!("{} ({})", s.name(), other.code());
                assert!(!text.contains(&wrong), "{doc} says {wrong:?}: {} is {}", s.name(), s.code());
            }
        }
    }
}

/// Every "`<variable> = <n>`" and "`status <n>`" in `text`: the code, and the name right after it when one is
/// given as "` (<name>`" or "` = <name>`".
fn mentions<'a>(text: &'a str, variable: &str) -> Vec<(i32, &'a str)> {
    let mut out = Vec::new();
    for pattern in [format!("{variable} = "), format!("{variable} ")] {
        for (at, _) in text.match_indices(&pattern) {
            let rest = &text[at + pattern.len()..];
            let digits: String = rest.chars().take_while(|c| c.is_ascii_digit()).collect();
            if let Ok(code) = digits.parse::<i32>() {
                let after = &rest[digits.len()..];
                let named = after.strip_prefix(" (").or_else(|| after.strip_prefix(" = ")).unwrap_or("");
                out.push((code, named));
            }
        }
    }
    out
}

#[test]
fn every_code_the_texts_mention_is_the_enum_s_with_its_name() {
    let mut texts: Vec<(String, String)> = ["docs/INTERFACE.md", "docs/MODEL.md", "README.md"]
        .iter()
        .map(|d| (d.to_string(), std::fs::read_to_string(common::repo_path(d)).unwrap()))
        .collect();
    let table = Table::sh2f();
    texts.push(("modelDescription.xml".into(), table.variables.iter().map(|v| v.description.clone()).collect()));
    texts.push(("the model description".into(), table.description.clone()));
    let mut seen = 0;
    for (doc, text) in &texts {
        for (name, codes) in coded() {
            for (code, after) in mentions(text, name) {
                seen += 1;
                let Some((_, own)) = codes.iter().find(|(c, _)| *c == code) else {
                    panic!("{doc}: {name} {code} is no code of {name} ({codes:?})")
                };
                // a name given right after the code is that code's
                if let Some((_, other)) = codes.iter().find(|(c, n)| *c != code && after.starts_with(n.as_str())) {
                    assert!(after.starts_with(own.as_str()), "{doc}: {name} {code} named {other:?}, not {own:?}");
                }
            }
        }
    }
    assert!(seen > 20, "the texts mention the codes {seen} times");
}

#[test]
fn the_fmu_s_events_name_each_status_by_the_enum() {
    for s in Status::ALL {
        let text = Helideck::event_text(1.0, Status::Secure.code(), s.code());
        assert!(text.ends_with(&format!("status secure -> {}", s.name())), "{text}");
    }
    assert!(Helideck::event_text(1.0, 0, 17).ends_with("-> ?"));
}

#[test]
fn the_rule_reads_code_lists_and_nothing_from_other_text() {
    // the rule the Python helpers share: a list is read item by item, a range or a plain text gives nothing
    assert_eq!(listed_in("Rotor state: 1 turning, 2 stopped (blades extended), 3 folded").len(), 3);
    assert!(listed_in("Relative wind speed over the deck. Declared range [0, 200] m/s").is_empty());
}
