//! The model's coded enums: each value an FMU Integer carries as a code (`status`, `model.mode`,
//! `rotor.state`, `slide.criterion`), with its name. The enum is the one source: the FMU's refusals and
//! event texts, the declaration's ranges ([`super::conditions`]) and the command line read it here, and
//! tests/codes.rs holds modelDescription.xml's descriptions and min/max, docs/INTERFACE.md's variable
//! table and the Python helpers (which read the XML) to it.
//!
//! The words of a code list are `<code> <name>`: "0 secure, 1 sliding, ...". A refusal states the codes
//! accepted as `1 (turning), 2 (stopped) or 3 (folded)`.

use super::aero::RotorState;
use super::criteria::Status;
use super::slide::SlideCriterion;
use super::stepper::ModeKind;

/// An enum whose values are an FMU Integer's codes.
pub trait Code: Copy + PartialEq + 'static {
    /// Every value, in code order.
    const ALL: &'static [Self];
    fn code(self) -> i32;
    /// The name in the FMU's descriptions, messages and the command line's values ("tipped over").
    fn name(self) -> &'static str;

    /// The value of a code (`None` for a code of no value).
    fn from_code(code: i32) -> Option<Self> {
        Self::ALL.iter().copied().find(|c| c.code() == code)
    }

    /// The value of a name.
    fn from_name(name: &str) -> Option<Self> {
        Self::ALL.iter().copied().find(|c| c.name() == name)
    }
}

/// `(code, name)` of every value, in code order.
pub fn listed<C: Code>() -> Vec<(i32, &'static str)> {
    C::ALL.iter().map(|c| (c.code(), c.name())).collect()
}

/// The codes accepted, in a refusal's words: `1 (turning), 2 (stopped) or 3 (folded)`.
pub fn expected<C: Code>() -> String {
    let words: Vec<String> = C::ALL.iter().map(|c| format!("{} ({})", c.code(), c.name())).collect();
    match words.split_last() {
        Some((last, [])) => last.clone(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
        None => String::new(),
    }
}

/// A code enum as a value of the field declaration ([`super::conditions::Kind::Code`]): what it accepts
/// and how a refusal words it, without naming the type.
#[derive(Debug, Clone, Copy)]
pub struct Codes {
    /// `(code, name)` of every value ([`listed`]).
    pub list: fn() -> Vec<(i32, &'static str)>,
    /// The refusal's words ([`expected`]).
    pub expected: fn() -> String,
    admits: fn(i32) -> bool,
}

impl Codes {
    pub const fn of<C: Code>() -> Codes {
        Codes { list: listed::<C>, expected: expected::<C>, admits: admits::<C> }
    }

    /// `code` is one of the enum's.
    pub fn admits(&self, code: i32) -> bool {
        (self.admits)(code)
    }

    /// The least and greatest code (modelDescription.xml's min and max).
    pub fn range(&self) -> (i32, i32) {
        let codes: Vec<i32> = (self.list)().iter().map(|(c, _)| *c).collect();
        (codes.iter().copied().min().unwrap_or(0), codes.iter().copied().max().unwrap_or(0))
    }
}

fn admits<C: Code>(code: i32) -> bool {
    C::from_code(code).is_some()
}

/// `impl Code` for a fieldless enum whose discriminants are its codes and whose inherent `name` names them;
/// the variant list is matched exhaustively, so a variant added to the enum and not here fails to compile.
macro_rules! coded_enum {
    ($ty:ident: $($variant:ident),+ $(,)?) => {
        impl Code for $ty {
            const ALL: &'static [$ty] = &[$($ty::$variant),+];
            fn code(self) -> i32 {
                match self {
                    $($ty::$variant => $ty::$variant as i32),+
                }
            }
            fn name(self) -> &'static str {
                $ty::name(self)
            }
        }
    };
}

coded_enum!(Status: Secure, Sliding, Tipping, Airborne, TippedOver, OffDeck);
coded_enum!(RotorState: Turning, Stopped, Folded);
coded_enum!(SlideCriterion: Lumped, Tyres);
coded_enum!(ModeKind: QuasiSteady, Dynamic);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_round_trip_and_refusals_list_them() {
        for s in Status::ALL {
            assert_eq!(Status::from_code(s.code()), Some(*s));
            assert_eq!(Status::from_name(s.name()), Some(*s));
        }
        assert_eq!(Status::from_code(6), None);
        assert_eq!(expected::<RotorState>(), "1 (turning), 2 (stopped) or 3 (folded)");
        assert_eq!(expected::<SlideCriterion>(), "1 (lumped) or 2 (tyres)");
        assert_eq!(expected::<ModeKind>(), "1 (quasi-steady) or 2 (dynamic)");
        assert_eq!(Codes::of::<Status>().range(), (0, 5));
        assert!(Codes::of::<RotorState>().admits(3) && !Codes::of::<RotorState>().admits(0));
    }
}
