//! The shipmotion FMU binary: the 34 FMI 2.0 Co-Simulation functions of the shipmotion model
//! (`helideck::fmi::shipmotion`, the generic layer of `helideck::fmi`), and nothing else.
//!
//! Built with `cargo build --release -p shipmotion --target-dir target/shipmotion`
//! (target/shipmotion/release/libshipmotion.so: its own target folder, since the build also writes a
//! `libhelideck.so` without helideck's exports); `helideck package` puts it in target/fmu/shipmotion.fmu as
//! binaries/linux64/shipmotion.so.

helideck::export_fmi2!(helideck::fmi::shipmotion::ShipMotion);
