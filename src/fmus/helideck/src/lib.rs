//! The helideck FMU binary: the 34 FMI 2.0 Co-Simulation functions of the helideck model
//! (`helideck::models::helideck::fmu::Helideck`, through the FMI 2.0 face of `helideck::fmi`), and
//! nothing else. `cargo build --release` writes target/release/libhelideck_fmu.so; `helideck package`
//! ships it as binaries/linux64/helideck.so.

helideck::export_fmi2!(helideck::models::helideck::fmu::Helideck);
