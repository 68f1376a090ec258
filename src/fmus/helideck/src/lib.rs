//! The helideck FMU binary: the helideck model (`helideck::models::helideck::fmu::Helideck`) through both
//! faces of `helideck::fmi`, from the same binary: the 34 FMI 2.0 Co-Simulation functions and the 75
//! functions of the FMI 3.0 C API (Co-Simulation; the rest refused with the reason), and nothing else.
//! `cargo build --release` writes target/release/libhelideck_fmu.so; `helideck package` ships it as
//! binaries/linux64/helideck.so (FMI 2.0) and binaries/x86_64-linux/helideck.so (FMI 3.0).

helideck::export_fmi2!(helideck::models::helideck::fmu::Helideck);
helideck::export_fmi3!(helideck::models::helideck::fmu::Helideck);
