//! The model against `tests/data/golden_quasi_steady.csv`: the documented model's converged answers
//! at 40 conditions (docs/MODEL.md section 6). A faithful implementation agrees to about 0.1 N and 1e-6 rad.

use helideck::models::helideck::{Aircraft, Config, DeckState, assess};
use nalgebra::Vector3;

mod common;

#[test]
fn golden_quasi_steady_conditions_match_to_a_tenth_of_a_newton() {
    let (header, rows) = common::data_csv("golden_quasi_steady.csv");
    let col = |name: &str| header.iter().position(|h| h == name).unwrap_or_else(|| panic!("column {name}"));
    let ac = Aircraft::sh2f();
    let mut worst_force: f64 = 0.0;
    let mut worst_angle: f64 = 0.0;
    let mut worst_len: f64 = 0.0;
    for (line, row) in rows.iter().enumerate() {
        let v = |name: &str| row[col(name)];
        let cfg = Config { heading_rad: v("aircraft.heading"), ..Config::reference(ac.friction_efficiency) };
        let deck = DeckState {
            roll_rad: v("ship.roll"),
            pitch_rad: v("ship.pitch"),
            accel_deck_mps2: Vector3::new(v("ship.accelX"), v("ship.accelY"), v("ship.accelZ")),
            wind_speed_mps: v("wind.speed"),
            wind_direction_rad: v("wind.direction"),
            ..Default::default()
        };
        let out = assess(&ac, &cfg, &deck);
        assert!(out.equilibrium.converged, "row {line}: no equilibrium");
        for (w, wheel) in ["right", "left", "tail"].iter().enumerate() {
            let f = out.equilibrium.gear_force_n[w];
            for (c, comp) in [(2, "normalForce"), (1, "sideForce"), (0, "dragForce")] {
                let want = v(&format!("gear.{wheel}.{comp}"));
                let d = (f[c] - want).abs();
                worst_force = worst_force.max(d);
                assert!(d < 0.1, "row {line}: gear.{wheel}.{comp} = {} N, golden {want} N", f[c]);
            }
        }
        for (i, n) in ["helo.roll", "helo.pitch", "helo.yaw"].iter().enumerate() {
            let d = (out.equilibrium.rotation_rad[i] - v(n)).abs();
            worst_angle = worst_angle.max(d);
            assert!(d < 1e-6, "row {line}: {n} = {}, golden {}", out.equilibrium.rotation_rad[i], v(n));
        }
        for (i, n) in ["helo.x", "helo.y", "helo.z"].iter().enumerate() {
            let d = (out.equilibrium.displacement_m[i] - v(n)).abs();
            worst_len = worst_len.max(d);
            assert!(d < 1e-6, "row {line}: {n} = {}, golden {}", out.equilibrium.displacement_m[i], v(n));
        }
        let d = (out.margins.slide - v("slide.margin")).abs();
        assert!(d < 1e-6, "row {line}: slide.margin = {}, golden {}", out.margins.slide, v("slide.margin"));
    }
    println!(
        "{} rows; worst force {worst_force:.2e} N, angle {worst_angle:.2e} rad, length {worst_len:.2e} m",
        rows.len()
    );
}
