//! The shipmotion FMU binary: the 34 FMI 2.0 Co-Simulation functions of the shipmotion model
//! (`helideck::models::shipmotion::fmu::ShipMotion`, through the FMI 2.0 face of `helideck::fmi`), and
//! nothing else. `cargo build --release` writes target/release/libshipmotion_fmu.so; `helideck package`
//! ships it as binaries/linux64/shipmotion.so.

helideck::export_fmi2!(helideck::models::shipmotion::fmu::ShipMotion);
