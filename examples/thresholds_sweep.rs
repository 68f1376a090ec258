//! Slide and lift-off ship roll versus deck friction and port-beam wind speed, from the library API.
//!
//! `cargo run --release --example thresholds_sweep`
//!
//! For each friction coefficient (rows) and wind speed over the deck from the port beam (columns), prints
//! the starboard-down ship roll at which the SH-2F starts to slide and at which a wheel lifts, with the
//! rotor turning, heading 0, level pitch and no deck accelerations: what `helideck thresholds` gives cell by
//! cell. The model works in SI (rad, m/s, N); degrees and knots exist only here, at the edge.

use helideck::analysis::thresholds::thresholds;
use helideck::models::helideck::{Aircraft, Config, DeckState, Side};

/// m/s per kt.
use helideck::units::MPS_PER_KT;

fn main() {
    let ac = Aircraft::sh2f();
    let frictions = [0.15, 0.3, 0.5, 0.7];
    let winds_kt = [0.0, 15.0, 30.0, 45.0, 60.0];

    println!("{}: ship roll (deg, starboard down) at which it slides / a wheel lifts off", ac.name);
    println!(
        "wind from the port beam (90 deg), rotor turning, heading 0, friction-utilisation factor {:.3}\n",
        ac.friction_efficiency
    );
    print!("{:>9} |", "friction");
    for w in winds_kt {
        print!(" {:>14} ", format!("{w:.0} kt"));
    }
    println!();
    println!("{:->10}+{:->w$}", "", "", w = 16 * winds_kt.len());
    for mu in frictions {
        let cfg = Config { friction: mu, ..Config::reference(ac.friction_efficiency) };
        print!("{mu:>9.2} |");
        for w in winds_kt {
            let deck = DeckState {
                wind_speed_mps: w * MPS_PER_KT,
                wind_direction_rad: 90f64.to_radians(),
                ..Default::default()
            };
            let t = thresholds(&ac, &cfg, &deck, Side::Starboard);
            let deg = |p: Option<helideck::analysis::thresholds::ThresholdPoint>| {
                p.map_or("  -  ".to_string(), |p| format!("{:5.1}", p.ship_roll_rad.to_degrees()))
            };
            let mark = if t.slide.is_some_and(|s| s.beyond_liftoff) { "*" } else { " " };
            print!("  {} / {}{mark}", deg(t.slide), deg(t.liftoff));
        }
        println!();
    }
    println!(
        "\nslide / lift-off; * = the slide roll lies beyond lift-off (a wheel lifts first); - = not within 60 deg"
    );
}
