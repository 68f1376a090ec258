//! The library's unit conversions ([`helideck::units`], generated from modelDescription.xml's
//! UnitDefinitions), for the tools.
pub use helideck::units::*;
