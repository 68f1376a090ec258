//! The command line's options that set one of the model's declared fields
//! ([`helideck::models::helideck::Field`]), each with its unit: the one place the tools name a field's
//! option. The range an option accepts, its help text and its refusal (exit 2) are made from the field's
//! declaration (src/models/helideck/conditions.rs), so an option accepts exactly what the FMU's variable
//! does. This file depends on the library only: tests/fields.rs includes it to check every option against
//! the declaration and the binary.

use helideck::models::helideck::fmu::binding::variable;
use helideck::models::helideck::{Field, Range, STANDARD_GRAVITY};
use helideck::units::{KN_PER_MPS, LBF_PER_N};

/// An option that sets a field, in the option's unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FieldOption {
    /// `--heading-deg`.
    pub name: &'static str,
    pub field: Field,
    /// The option's unit as printed ("" for none).
    pub unit: &'static str,
    /// SI per unit of the option: the field's value is the option's times this.
    pub si_per_unit: f64,
}

const DEG: f64 = 1f64.to_radians();
const KT: f64 = 1.0 / KN_PER_MPS;

const fn option(name: &'static str, field: Field, unit: &'static str, si_per_unit: f64) -> FieldOption {
    FieldOption { name, field, unit, si_per_unit }
}

/// Every option that sets a field. `--max-speed-kt` (envelope, compare) is the highest wind speed of a sweep;
/// `--deck-edges` takes the four deck-edge distances, in this order.
pub const OPTIONS: [FieldOption; 16] = [
    option("--friction", Field::Friction, "", 1.0),
    option("--friction-efficiency", Field::FrictionEfficiency, "", 1.0),
    option("--heading-deg", Field::Heading, "deg", DEG),
    option("--blade-azimuth-deg", Field::BladeAzimuth, "deg", DEG),
    option("--lat-accel-g", Field::ShipAccelY, "g", STANDARD_GRAVITY),
    option("--vert-accel-g", Field::ShipAccelZ, "g", STANDARD_GRAVITY),
    // lbf of weight per kg of mass: 1 / (LBF_PER_N g)
    option("--weight-lbf", Field::Mass, "lbf", 1.0 / (LBF_PER_N * STANDARD_GRAVITY)),
    option("--wind-speed-kt", Field::WindSpeed, "kt", KT),
    option("--wind-dir-deg", Field::WindDirection, "deg", DEG),
    option("--max-speed-kt", Field::WindSpeed, "kt", KT),
    option("--step-size", Field::DynamicStepSize, "s", 1.0),
    option("--sink-rate", Field::SinkRate, "m/s", 1.0),
    option("--deck-edges", Field::DeckEdgeForward, "m", 1.0),
    option("--deck-edges", Field::DeckEdgeAft, "m", 1.0),
    option("--deck-edges", Field::DeckEdgePort, "m", 1.0),
    option("--deck-edges", Field::DeckEdgeStarboard, "m", 1.0),
];

/// The option of this name (the first, for `--deck-edges`).
pub fn named(name: &str) -> &'static FieldOption {
    OPTIONS.iter().find(|o| o.name == name).unwrap_or_else(|| panic!("{name} is no field option"))
}

/// The first option that sets `field`.
pub fn of_field(field: Field) -> Option<&'static FieldOption> {
    OPTIONS.iter().find(|o| o.field == field)
}

/// A number as typed: plain, or with an exponent when very large or small (1e300, not 300 digits).
pub fn show_value(v: f64) -> String {
    if v != 0.0 && v.is_finite() && !(1e-4..1e9).contains(&v.abs()) { format!("{v:e}") } else { format!("{v}") }
}

impl FieldOption {
    fn range(&self) -> &'static Range {
        self.field.spec().range().unwrap_or_else(|| panic!("{}: {:?} is no Real field", self.name, self.field))
    }

    /// An SI value in the option's unit, to 6 decimals (small ones as they are, with an exponent).
    pub fn show(&self, si: f64) -> String {
        let x = si / self.si_per_unit;
        show_value(if x.abs() >= 1e-4 { (x * 1e6).round() / 1e6 } else { x })
    }

    /// The range in the option's unit: `in [-720, 720] deg`, `in (0, 1]`, `> 0 lbf`.
    pub fn range_text(&self) -> String {
        let r = self.range();
        let unit = if self.unit.is_empty() { String::new() } else { format!(" {}", self.unit) };
        let open = if r.min_open { "(" } else { "[" };
        if r.max.is_finite() {
            format!("in {open}{}, {}]{unit}", self.show(r.min), self.show(r.max))
        } else {
            format!("{} {}{unit}", if r.min_open { ">" } else { ">=" }, self.show(r.min))
        }
    }

    /// `value` (in the option's unit) if the field takes it, else the refusal: `--heading-deg 1e5: must be in
    /// [-720, 720] deg (the FMU's aircraft.heading range: within +-4 pi rad (720 deg))`; `given` is the
    /// option's text as the message names it (`--deck-edges 10,0,7,7: aft ...`).
    pub fn check_as(&self, given: &str, value: f64) -> Result<(), String> {
        let r = self.range();
        if value.is_finite() && r.admits(value * self.si_per_unit) {
            return Ok(());
        }
        Err(format!(
            "{given}: must be {} (the FMU's {} range: {})",
            self.range_text(),
            variable(self.field).name,
            r.expected
        ))
    }

    /// [`FieldOption::check_as`] of the option's own value.
    pub fn check(&self, value: f64) -> Result<(), String> {
        self.check_as(&format!("{} {}", self.name, show_value(value)), value)
    }

    /// Help text: `text`, the range in the option's unit, and the FMU variable with `note` (a default).
    pub fn help(&self, text: &str, note: &str) -> String {
        let note = if note.is_empty() { String::new() } else { format!("; {note}") };
        format!("{text}, {} [FMU: {}{note}]", self.range_text(), variable(self.field).name)
    }
}

/// The help text of option `name` ([`FieldOption::help`]).
pub fn help(name: &str, text: &str, note: &str) -> String {
    named(name).help(text, note)
}
