//! Schema-1 files give today's answers bit for bit (issue 10): the built-in SH-2F's quasi-steady answer
//! at 600 pseudo-random conditions, hashed per condition, equals the digests recorded in
//! tests/data/sh2f_bits.txt before the gear list and lashings were generalised. Two digests per condition:
//! the assessment (every reported force, rotation, displacement, margin, flag, status, the lift-off onset)
//! and the two limit angles, so that a change of the limit search (which may move an angle within its
//! stated accuracy) is told apart from a change of the equilibrium. Any change to the arithmetic of the
//! three-wheel path shows here as a changed digest.
//!
//! Regenerate (only when a change of answers is intended and recorded): `HELIDECK_WRITE_BITS=1 cargo test
//! --release --test sh2f_bits`.

mod common;

use common::Lcg;
use helideck::models::helideck::{Aircraft, Config, DeckState, RotorState, assess, limit_angles};
use nalgebra::Vector3;

struct Fnv(u64);
impl Fnv {
    fn add(&mut self, x: f64) {
        for b in x.to_bits().to_le_bytes() {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x100000001b3);
        }
    }
}

fn digests() -> Vec<String> {
    let ac = Aircraft::sh2f();
    let mut rng = Lcg(20261215);
    let mut out = Vec::new();
    for i in 0..600 {
        let windy = i % 3 != 0;
        let cfg = Config {
            friction: rng.range(0.1, 0.9),
            rotor: [RotorState::Turning, RotorState::Stopped, RotorState::Folded][i % 3],
            heading_rad: if i % 4 == 0 { rng.range(-3.0, 3.0) } else { 0.0 },
            blade_azimuth_rad: rng.range(0.0, 6.0),
            tail_wheel_locked: i % 5 != 0,
            spot_m: Vector3::new(rng.range(-20.0, 5.0), rng.range(-3.0, 3.0), rng.range(0.0, 8.0)),
            ..Config::reference(ac.friction_efficiency)
        };
        let deck = DeckState {
            roll_rad: rng.range(-0.7, 0.7),
            pitch_rad: rng.range(-0.15, 0.15),
            roll_rate_radps: rng.range(-0.2, 0.2),
            pitch_rate_radps: rng.range(-0.1, 0.1),
            roll_accel_radps2: rng.range(-0.3, 0.3),
            pitch_accel_radps2: rng.range(-0.2, 0.2),
            accel_deck_mps2: Vector3::new(rng.range(-1.0, 1.0), rng.range(-2.0, 2.0), rng.range(-3.0, 3.0)),
            wind_speed_mps: if windy { rng.range(0.0, 25.0) } else { 0.0 },
            wind_direction_rad: rng.range(-3.2, 3.2),
            rotor_thrust_n: if i % 7 == 0 { rng.range(0.0, 20000.0) } else { 0.0 },
        };
        let a = assess(&ac, &cfg, &deck);
        let l = limit_angles(&ac, &cfg, &deck, None);
        let mut h = Fnv(0xcbf29ce484222325);
        for f in a.gear_force_n.iter().take(3) {
            for c in f.iter() {
                h.add(*c);
            }
        }
        for c in a.rotation_rad.iter().chain(a.displacement_m.iter()) {
            h.add(*c);
        }
        h.add(a.margins.slide);
        h.add(a.margins.liftoff);
        h.add(f64::from(u8::from(a.slide_active)));
        h.add(f64::from(u8::from(a.liftoff_active)));
        h.add(f64::from(a.liftoff_wheel.map_or(0, |w| w as i32 + 1)));
        h.add(a.status as i32 as f64);
        h.add(a.onset_roll_rad.unwrap_or(-99.0));
        let mut hl = Fnv(0xcbf29ce484222325);
        hl.add(l.slide_roll_rad);
        hl.add(l.liftoff_roll_rad);
        out.push(format!("{i} {:016x} {:016x}", h.0, hl.0));
    }
    out
}

#[test]
fn the_built_in_sh2f_answers_bit_for_bit_as_recorded() {
    let path = common::data_path("sh2f_bits.txt");
    let now = digests();
    if std::env::var_os("HELIDECK_WRITE_BITS").is_some() {
        let mut text = String::from("# condition digest: FNV-1a over every answer's f64 bits (tests/sh2f_bits.rs)\n");
        for l in &now {
            text.push_str(l);
            text.push('\n');
        }
        std::fs::write(&path, text).unwrap();
        return;
    }
    let text = std::fs::read_to_string(&path).unwrap();
    let recorded: Vec<&str> = text.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(recorded.len(), now.len(), "condition count");
    let part = |l: &str, k: usize| l.split(' ').nth(k).unwrap_or_default().to_string();
    let assess: Vec<_> = recorded.iter().zip(&now).filter(|(r, n)| part(r, 1) != part(n, 1)).map(|(r, _)| *r).collect();
    assert!(
        assess.is_empty(),
        "{} of {} assessments changed their bits, first: {:?}",
        assess.len(),
        now.len(),
        &assess[..assess.len().min(5)]
    );
    let differ: Vec<_> = recorded.iter().zip(&now).filter(|(r, n)| part(r, 2) != part(n, 2)).map(|(r, _)| *r).collect();
    assert!(
        differ.is_empty(),
        "{} of {} limit-angle pairs changed their bits, first: {:?}",
        differ.len(),
        now.len(),
        &differ[..differ.len().min(5)]
    );
}
