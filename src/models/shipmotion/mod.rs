//! Synthetic ship motion at the landing spot (MOTION.md): a sea spectrum, linear ship responses and a
//! seeded random-phase superposition, giving the FMU's `ship.*` inputs as time histories.
//!
//! # Sea
//! Bretschneider (ITTC two-parameter) spectrum of wave elevation, `w` the wave frequency (rad/s):
//! `S(w) = (5/16) Hs^2 wp^4 w^-5 exp(-(5/4) (wp/w)^4)`, `wp = 2 pi / Tp`, so `m0 = Hs^2 / 16` and the
//! cumulative energy is `m0 exp(-(5/4) (wp/w)^4)`. Sea states give `(Hs, Tp)` from [`SEA_STATE_TABLE`].
//! Long-crested by default; optionally `cos^2` spreading about the mean heading,
//! `D(d) = (2/pi) cos^2 d` for `|d| <= pi/2`.
//!
//! # Waves in ship axes (MODEL.md section 2: x forward, y to port, z up)
//! `beta` is the wave heading relative to the bow: 180 deg head seas, 90 deg beam seas from port
//! (waves travelling toward starboard), 0 following seas. A component of amplitude `a`, frequency `w`,
//! wave number `k = w^2 / g` (deep water) and phase `e`, seen from the ship moving at speed `U`:
//! `eta(x, y, t) = a cos(we t - k x cos(beta) + k y sin(beta) + e)`, encounter frequency
//! `we = w - k U cos(beta) = w - w^2 U cos(beta) / g`.
//!
//! # Ship responses (complex amplitudes per unit wave amplitude, relative to `exp(i we t)`)
//! With `u_L = k L cos(beta) / 2`, `u_B = k B sin(beta) / 2`, the waterplane averages of a rectangular
//! `L x B` waterplane: elevation `sinc(u) = sin(u) / u`, slope (first moment) `F(u) = 3 (sin u - u cos u) / u^3`
//! (both 1 for long waves, falling for waves shorter than the ship), and the second-order response
//! `H(we) = wn^2 / (wn^2 - we^2 + 2 i zeta wn we)`:
//! - roll  `phi   = H_roll(we)  kappa i k sin(beta) F(u_B) sinc(u_L)`: the deck follows the effective
//!   wave slope `d eta / dy` (port side up = + roll, starboard down), `kappa` the effective-slope factor;
//! - pitch `theta = H_pitch(we) i k cos(beta) F(u_L) sinc(u_B)`: the slope `-d eta / dx` (bow down = +);
//! - heave `z     = H_heave(we) sinc(u_L) sinc(u_B)`: the mean elevation over the waterplane (+ up).
//!
//! A negative `we` (following seas) is the same motion at `|we|` with the conjugate amplitude.
//! Sway, surge and yaw are not modelled (MOTION.md names roll, pitch and heave); leaving out sway
//! overstates the lateral deck load in long beam waves, the conservative side.
//!
//! # Time series and deck point
//! `x(t) = sum_j Re{C_j exp(i W_j t)}` over at least 200 components with frequencies jittered inside
//! equal bins (seeded), random phases, amplitude `a_j = sqrt(2 S(w_j) dw)`; with spreading each
//! component carries one direction (single-summation method) drawn at low-discrepancy quantiles of
//! `D`. Rates and accelerations are the analytic derivatives `Re{i W C e^{iWt}}`, `Re{-W^2 C e^{iWt}}`.
//! The landing spot at `r` (deck axes) from the motion centre accelerates, gravity excluded, as
//! `a = Rx(phi)^T Ry(theta)^T (0, 0, z'') + alpha x r + omega x (omega x r)`, `omega = (p, q, 0)`,
//! `alpha = (p', q', 0)` (Euler rates as small-angle body rates, as MODEL.md section 3 does): the FMU's
//! `ship.accelX/Y/Z` with the spot as the measurement point (its `spot.*` stay 0).

/// Its FMU: this generator over the version-neutral FMI core.
pub mod fmu;

use nalgebra::{Complex, Vector3};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::fmt;

use crate::models::helideck::frames::DeckFrame;
use crate::models::helideck::{DeckState, STANDARD_GRAVITY};

const G: f64 = STANDARD_GRAVITY;

/// Most probable `(sea state, Hs m, Tp s)` for the open-ocean North Atlantic: Bales, S. L. (1983),
/// "Designing ships to the natural environment", Naval Engineers Journal 95(2), 31-40 (the NATO
/// sea-state table, also in Bales, Lee and Voelker (1981), "Standardized wave and wind environments for
/// NATO operational areas", DTNSRDC/SPD-0919-01; reproduced in Journee and Massie (2001), Offshore
/// Hydromechanics, TU Delft, table "Open ocean annual sea state occurrences from Bales (1983)").
/// `Hs` is the mean of the sea state's height band, `Tp` the most probable modal period.
pub const SEA_STATE_TABLE: [(u32, f64, f64); 7] =
    [(2, 0.3, 7.5), (3, 0.88, 7.5), (4, 1.88, 8.8), (5, 3.25, 9.7), (6, 5.0, 12.4), (7, 7.5, 15.0), (8, 11.5, 16.4)];

/// `(Hs m, Tp s)` of a sea state of [`SEA_STATE_TABLE`], `None` outside 2..=8.
pub fn sea_state(number: u32) -> Option<(f64, f64)> {
    SEA_STATE_TABLE.iter().find(|r| r.0 == number).map(|r| (r.1, r.2))
}

/// Bretschneider spectral density of wave elevation, m^2 s/rad, at wave frequency `w` rad/s.
pub fn bretschneider(hs_m: f64, tp_s: f64, w: f64) -> f64 {
    if w <= 0.0 {
        return 0.0;
    }
    let wp = 2.0 * PI / tp_s;
    let r = wp / w;
    let r4 = r * r * r * r;
    5.0 / 16.0 * hs_m * hs_m * r4 / w * (-1.25 * r4).exp()
}

// ------------------------------------------------------------------------------------------------
// Ship data

/// One number of the ship file, with its unit and origin (same form as the aircraft file).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Quantity {
    pub value: f64,
    pub unit: String,
    pub origin: String,
}

/// The built-in ship file: frigate class, every value with unit and origin.
pub const FRIGATE_TOML: &str = include_str!("data/frigate.toml");

/// Hull and speed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Hull {
    /// Waterline length `L`, m.
    pub length: Quantity,
    /// Waterline beam `B`, m.
    pub beam: Quantity,
    /// Ship speed `U` through the water, m/s.
    pub speed: Quantity,
}

/// Roll: a linear 1-DOF oscillator driven by the effective wave slope.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RollData {
    pub natural_period: Quantity,
    pub damping_ratio: Quantity,
    /// `kappa`: fraction of the wave slope that acts on the hull.
    pub slope_factor: Quantity,
}

/// A second-order response (heave, pitch).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModeData {
    pub natural_period: Quantity,
    pub damping_ratio: Quantity,
}

/// Landing spot relative to the ship's motion centre, deck axes (x forward, y port, z up), m.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpotData {
    pub x: Quantity,
    pub y: Quantity,
    pub z: Quantity,
}

/// Every parameter of the ship-motion model, with its origin. Serialises to and from the TOML a user
/// edits to describe another ship ([`FRIGATE_TOML`] is the default; `helideck motion --print-ship`
/// writes it).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShipModel {
    pub name: String,
    pub schema: u32,
    pub hull: Hull,
    pub roll: RollData,
    pub heave: ModeData,
    pub pitch: ModeData,
    pub spot: SpotData,
}

impl Default for ShipModel {
    fn default() -> ShipModel {
        ShipModel::frigate()
    }
}

impl ShipModel {
    /// Frigate-class default (MOTION.md): [`FRIGATE_TOML`], the FFG-7 class that operated the SH-2F,
    /// with response parameters estimated for its size.
    pub fn frigate() -> ShipModel {
        ShipModel::from_toml_str(FRIGATE_TOML).expect("the built-in ship file is valid")
    }

    /// Reads a ship file (TOML of this struct) and checks every value and unit.
    pub fn from_toml_str(text: &str) -> Result<ShipModel, ShipDataError> {
        let ship: ShipModel =
            toml::from_str(text).map_err(|e| ShipDataError { field: "file".into(), message: e.to_string() })?;
        ship.validate()?;
        Ok(ship)
    }

    /// The TOML text of this ship (every value with unit and origin).
    pub fn to_toml_string(&self) -> String {
        let body = toml::to_string(self).expect("ship data serialise");
        format!(
            "# Ship-motion model for helideck (src/models/shipmotion/mod.rs): SI units, every number with its origin.\n\
             # Frames: x forward, y to port, z up; spot = landing spot from the ship's motion centre.\n{body}"
        )
    }

    /// Refuses non-physical values and wrong units, naming the field.
    pub fn validate(&self) -> Result<(), ShipDataError> {
        // (field, quantity, unit, accepted value, what is expected)
        type Check<'a> = (&'a str, &'a Quantity, &'a str, fn(f64) -> bool, &'a str);
        let checks: [Check; 13] = [
            ("hull.length", &self.hull.length, "m", |v| v > 0.0, "> 0"),
            ("hull.beam", &self.hull.beam, "m", |v| v > 0.0, "> 0"),
            ("hull.speed", &self.hull.speed, "m/s", |v| v >= 0.0, ">= 0"),
            ("roll.natural_period", &self.roll.natural_period, "s", |v| v > 0.0, "> 0"),
            ("roll.damping_ratio", &self.roll.damping_ratio, "1", |v| v > 0.0, "> 0"),
            ("roll.slope_factor", &self.roll.slope_factor, "1", |v| v >= 0.0, ">= 0"),
            ("heave.natural_period", &self.heave.natural_period, "s", |v| v > 0.0, "> 0"),
            ("heave.damping_ratio", &self.heave.damping_ratio, "1", |v| v > 0.0, "> 0"),
            ("pitch.natural_period", &self.pitch.natural_period, "s", |v| v > 0.0, "> 0"),
            ("pitch.damping_ratio", &self.pitch.damping_ratio, "1", |v| v > 0.0, "> 0"),
            ("spot.x", &self.spot.x, "m", |_| true, "finite"),
            ("spot.y", &self.spot.y, "m", |_| true, "finite"),
            ("spot.z", &self.spot.z, "m", |_| true, "finite"),
        ];
        for (field, quantity, unit, ok, expected) in checks {
            if quantity.unit != unit {
                return Err(ShipDataError {
                    field: field.into(),
                    message: format!("unit \"{}\" where \"{unit}\" is expected", quantity.unit),
                });
            }
            if !(quantity.value.is_finite() && ok(quantity.value)) {
                return Err(ShipDataError {
                    field: field.into(),
                    message: format!("value {} must be {expected}", quantity.value),
                });
            }
        }
        Ok(())
    }

    /// Landing spot from the motion centre, deck axes, m.
    pub fn spot_m(&self) -> Vector3<f64> {
        Vector3::new(self.spot.x.value, self.spot.y.value, self.spot.z.value)
    }

    /// Complex response amplitudes `(we, roll rad, pitch rad, heave m)` to a wave of unit amplitude,
    /// frequency `w` and heading `beta`, relative to `exp(i we t)` (module doc; `we` may be negative).
    pub fn response(&self, w: f64, beta_rad: f64) -> (f64, Complex<f64>, Complex<f64>, Complex<f64>) {
        let k = w * w / G;
        let (sb, cb) = beta_rad.sin_cos();
        let we = w - k * self.hull.speed.value * cb;
        let u_l = 0.5 * k * self.hull.length.value * cb;
        let u_b = 0.5 * k * self.hull.beam.value * sb;
        let omega = we.abs();
        let roll_exc = Complex::new(0.0, self.roll.slope_factor.value * k * sb * slope_average(u_b) * sinc(u_l));
        let pitch_exc = Complex::new(0.0, k * cb * slope_average(u_l) * sinc(u_b));
        let heave_exc = Complex::new(sinc(u_l) * sinc(u_b), 0.0);
        let roll = oscillator(omega, self.roll.natural_period.value, self.roll.damping_ratio.value) * roll_exc;
        let pitch = oscillator(omega, self.pitch.natural_period.value, self.pitch.damping_ratio.value) * pitch_exc;
        let heave = oscillator(omega, self.heave.natural_period.value, self.heave.damping_ratio.value) * heave_exc;
        (we, roll, pitch, heave)
    }
}

/// A ship file value or unit that cannot be used.
#[derive(Debug, Clone, PartialEq)]
pub struct ShipDataError {
    pub field: String,
    pub message: String,
}

impl fmt::Display for ShipDataError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field, self.message)
    }
}

impl std::error::Error for ShipDataError {}

/// `sin(u) / u`: mean of `cos` over a waterplane of half-length `u / k`.
fn sinc(u: f64) -> f64 {
    if u.abs() < 1e-4 { 1.0 - u * u / 6.0 } else { u.sin() / u }
}

/// `3 (sin u - u cos u) / u^3`: the first-moment (slope) average over a waterplane of half-length `u / k`.
fn slope_average(u: f64) -> f64 {
    if u.abs() < 1e-3 {
        let u2 = u * u;
        1.0 - u2 / 10.0 + u2 * u2 / 280.0
    } else {
        3.0 * (u.sin() - u * u.cos()) / (u * u * u)
    }
}

/// `H(W) = wn^2 / (wn^2 - W^2 + 2 i zeta wn W)`, `wn = 2 pi / T`.
fn oscillator(omega: f64, period_s: f64, zeta: f64) -> Complex<f64> {
    let wn = 2.0 * PI / period_s;
    Complex::new(wn * wn, 0.0) / Complex::new(wn * wn - omega * omega, 2.0 * zeta * wn * omega)
}

// ------------------------------------------------------------------------------------------------
// Sea and synthesis settings

/// Directional spreading of the waves about their mean heading.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Spreading {
    /// All waves from one heading.
    LongCrested,
    /// `D(d) = (2/pi) cos^2 d`, `|d| <= 90 deg` about the mean heading.
    Cos2,
}

/// The seaway: spectrum parameters, mean heading relative to the bow and spreading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Seaway {
    pub hs_m: f64,
    pub tp_s: f64,
    /// `beta`: 180 deg head seas, 90 deg beam seas from port, 0 following seas.
    pub heading_rad: f64,
    pub spreading: Spreading,
}

impl Seaway {
    /// A seaway of [`SEA_STATE_TABLE`] from `heading_rad`, long-crested.
    pub fn sea_state(number: u32, heading_rad: f64) -> Option<Seaway> {
        sea_state(number).map(|(hs_m, tp_s)| Seaway { hs_m, tp_s, heading_rad, spreading: Spreading::LongCrested })
    }

    fn peak_frequency(&self) -> f64 {
        2.0 * PI / self.tp_s
    }

    /// Refuses a non-physical seaway, naming the quantity.
    pub fn validate(&self) -> Result<(), MotionError> {
        if !(self.hs_m.is_finite() && self.hs_m >= 0.0) {
            return Err(MotionError::new("hs", self.hs_m, "finite and >= 0"));
        }
        if !(self.tp_s.is_finite() && self.tp_s > 0.0) {
            return Err(MotionError::new("tp", self.tp_s, "finite and > 0"));
        }
        if !self.heading_rad.is_finite() {
            return Err(MotionError::new("heading", self.heading_rad, "finite"));
        }
        Ok(())
    }
}

/// The wave frequencies synthesised span `[0.5 wp, 5 wp]`: below `0.5 wp` the Bretschneider spectrum holds
/// `exp(-20)` of its energy, above `5 wp` 0.2 % (estimate of what the roll, pitch and heave
/// responses need; [`predict`] integrates a wider band and shows the loss).
pub const SYNTHESIS_BAND: (f64, f64) = (0.5, 5.0);

/// Number of components and seed of the random-phase superposition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Synthesis {
    /// At least 200 (MOTION.md).
    pub components: usize,
    pub seed: u64,
}

impl Default for Synthesis {
    fn default() -> Synthesis {
        Synthesis { components: 256, seed: 1 }
    }
}

/// The fewest components [`MotionGenerator::new`] accepts (MOTION.md).
pub const MIN_COMPONENTS: usize = 200;

/// A refused generator input: which quantity and why.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionError {
    pub quantity: String,
    pub message: String,
}

impl MotionError {
    fn new(quantity: &str, value: f64, expected: &str) -> MotionError {
        MotionError { quantity: quantity.into(), message: format!("= {value} is refused: expected {expected}") }
    }
}

impl fmt::Display for MotionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} {}", self.quantity, self.message)
    }
}

impl std::error::Error for MotionError {}

// ------------------------------------------------------------------------------------------------
// Random numbers

/// SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number generators", OOPSLA 2014;
/// constants as in Vigna's reference `splitmix64.c`): integer-only, so a seed gives the same sequence on
/// every platform.
#[derive(Debug, Clone)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    pub fn new(seed: u64) -> SplitMix64 {
        SplitMix64 { state: seed }
    }

    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1), 53 random bits.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

/// Inverse of the `cos^2` spreading distribution: the angle `d` in [-pi/2, pi/2] with
/// `P(D <= d) = 1/2 + (2 d + sin 2d) / (2 pi) = p` (bisection; set-up only).
fn cos2_quantile(p: f64) -> f64 {
    let (mut lo, mut hi) = (-0.5 * PI, 0.5 * PI);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        let cdf = 0.5 + (2.0 * mid + (2.0 * mid).sin()) / (2.0 * PI);
        if cdf < p { lo = mid } else { hi = mid }
    }
    0.5 * (lo + hi)
}

// ------------------------------------------------------------------------------------------------
// Generator

/// One component: encounter frequency `W >= 0` and complex amplitudes with the random phase applied.
#[derive(Debug, Clone, Copy)]
struct Component {
    omega: f64,
    roll: Complex<f64>,
    pitch: Complex<f64>,
    heave: Complex<f64>,
}

/// Ship motion at an instant: angles, rates and accelerations of the ship (the FMU's `ship.*` angular
/// inputs), heave of the motion centre, and the landing spot's linear acceleration.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DeckMotion {
    pub time_s: f64,
    /// `phi`, + starboard side down.
    pub roll_rad: f64,
    pub roll_rate_radps: f64,
    pub roll_accel_radps2: f64,
    /// `theta`, + bow down.
    pub pitch_rad: f64,
    pub pitch_rate_radps: f64,
    pub pitch_accel_radps2: f64,
    /// Heave of the motion centre, earth vertical, + up.
    pub heave_m: f64,
    pub heave_rate_mps: f64,
    pub heave_accel_mps2: f64,
    /// Linear acceleration of the landing spot, deck axes, gravity excluded (`ship.accelX/Y/Z`).
    pub accel_spot_mps2: Vector3<f64>,
}

impl DeckMotion {
    /// The FMU inputs at this instant with the spot as the measurement point (calm air, no thrust).
    pub fn deck_state(&self) -> DeckState {
        DeckState {
            roll_rad: self.roll_rad,
            pitch_rad: self.pitch_rad,
            roll_rate_radps: self.roll_rate_radps,
            pitch_rate_radps: self.pitch_rate_radps,
            roll_accel_radps2: self.roll_accel_radps2,
            pitch_accel_radps2: self.pitch_accel_radps2,
            accel_deck_mps2: self.accel_spot_mps2,
            ..Default::default()
        }
    }
}

/// Seeded random-phase ship-motion generator: every per-component constant computed once.
#[derive(Debug, Clone)]
pub struct MotionGenerator {
    components: Vec<Component>,
    spot_m: Vector3<f64>,
}

impl MotionGenerator {
    /// Draws the components for `ship` in `sea` (MOTION.md, module doc). The same inputs and seed give
    /// the same generator on every platform up to the last bit of the platform's `sin`/`cos`.
    pub fn new(ship: &ShipModel, sea: &Seaway, synthesis: &Synthesis) -> Result<MotionGenerator, MotionError> {
        ship.validate().map_err(|e| MotionError {
            quantity: format!("ship data {}", e.field),
            message: format!(": {}", e.message),
        })?;
        sea.validate()?;
        if synthesis.components < MIN_COMPONENTS {
            return Err(MotionError::new("components", synthesis.components as f64, ">= 200"));
        }
        let n = synthesis.components;
        let wp = sea.peak_frequency();
        let (lo, hi) = (SYNTHESIS_BAND.0 * wp, SYNTHESIS_BAND.1 * wp);
        let dw = (hi - lo) / n as f64;
        let mut rng = SplitMix64::new(synthesis.seed);
        // Golden-ratio sequence of direction quantiles: neighbouring frequencies get well-spread directions.
        let golden = 0.5 * (5f64.sqrt() - 1.0);
        let offset = rng.next_f64();
        let components = (0..n)
            .map(|j| {
                let w = lo + (j as f64 + rng.next_f64()) * dw;
                let phase = 2.0 * PI * rng.next_f64();
                let beta = match sea.spreading {
                    Spreading::LongCrested => sea.heading_rad,
                    Spreading::Cos2 => sea.heading_rad + cos2_quantile((offset + j as f64 * golden).fract()),
                };
                let amplitude = (2.0 * bretschneider(sea.hs_m, sea.tp_s, w) * dw).sqrt();
                let (we, roll, pitch, heave) = ship.response(w, beta);
                let a = Complex::from_polar(amplitude, phase);
                let (omega, roll, pitch, heave) = if we >= 0.0 {
                    (we, roll * a, pitch * a, heave * a)
                } else {
                    (-we, (roll * a).conj(), (pitch * a).conj(), (heave * a).conj())
                };
                Component { omega, roll, pitch, heave }
            })
            .collect();
        Ok(MotionGenerator { components, spot_m: ship.spot_m() })
    }

    /// Number of components.
    pub fn len(&self) -> usize {
        self.components.len()
    }

    pub fn is_empty(&self) -> bool {
        self.components.is_empty()
    }

    /// Sum of `|C|^2 / 2` over the components: the variance of (roll, pitch, heave) of an infinitely
    /// long record of this generator.
    pub fn discrete_variance(&self) -> (f64, f64, f64) {
        self.components.iter().fold((0.0, 0.0, 0.0), |s, c| {
            (s.0 + 0.5 * c.roll.norm_sqr(), s.1 + 0.5 * c.pitch.norm_sqr(), s.2 + 0.5 * c.heave.norm_sqr())
        })
    }

    /// The motion at time `t_s`, each component evaluated exactly.
    pub fn sample(&self, t_s: f64) -> DeckMotion {
        let mut acc = Sums::default();
        for c in &self.components {
            let (s, co) = (c.omega * t_s).sin_cos();
            acc.add(c, co, s);
        }
        acc.motion(t_s, &self.spot_m)
    }

    /// Samples at `t = i dt` for `i = 0 ..= floor(duration / dt)`; a longer record starts with the shorter
    /// one (the components do not depend on the duration). Each sample is [`MotionGenerator::sample`] at
    /// its time, evaluated exactly, so a record equals, bit for bit at the same times, what the shipmotion
    /// FMU (src/models/shipmotion/fmu.rs) outputs whatever its step size (an earlier phase-rotation recurrence
    /// was 4 times faster but agreed only to 1e-12).
    pub fn series(&self, duration_s: f64, dt_s: f64) -> Vec<DeckMotion> {
        let steps = if duration_s > 0.0 && dt_s > 0.0 { (duration_s / dt_s + 1e-9).floor() as usize } else { 0 };
        (0..=steps).map(|i| self.sample(i as f64 * dt_s)).collect()
    }
}

/// Running sums of value, rate and acceleration of roll, pitch and heave.
#[derive(Default)]
struct Sums {
    x: [f64; 3],
    dx: [f64; 3],
    ddx: [f64; 3],
}

impl Sums {
    /// Adds `Re{C e^{iWt}}`, `Re{iW C e^{iWt}}`, `Re{-W^2 C e^{iWt}}` given `cos Wt`, `sin Wt`.
    #[inline(always)]
    fn add(&mut self, c: &Component, cos: f64, sin: f64) {
        let w = c.omega;
        for (k, a) in [c.roll, c.pitch, c.heave].iter().enumerate() {
            let re = a.re * cos - a.im * sin;
            let im = a.re * sin + a.im * cos;
            self.x[k] += re;
            self.dx[k] -= w * im;
            self.ddx[k] -= w * w * re;
        }
    }

    fn motion(&self, t_s: f64, spot: &Vector3<f64>) -> DeckMotion {
        let [roll, pitch, heave] = self.x;
        let [p, q, zd] = self.dx;
        let [pd, qd, zdd] = self.ddx;
        DeckMotion {
            time_s: t_s,
            roll_rad: roll,
            roll_rate_radps: p,
            roll_accel_radps2: pd,
            pitch_rad: pitch,
            pitch_rate_radps: q,
            pitch_accel_radps2: qd,
            heave_m: heave,
            heave_rate_mps: zd,
            heave_accel_mps2: zdd,
            accel_spot_mps2: spot_acceleration(roll, pitch, [p, q], [pd, qd], zdd, spot),
        }
    }
}

/// `a = Rx(phi)^T Ry(theta)^T (0, 0, z'') + alpha x r + omega x (omega x r)` in deck axes, gravity
/// excluded (module doc).
pub fn spot_acceleration(
    roll_rad: f64,
    pitch_rad: f64,
    rate: [f64; 2],
    accel: [f64; 2],
    heave_accel_mps2: f64,
    r: &Vector3<f64>,
) -> Vector3<f64> {
    let e_to_d = DeckFrame::new(roll_rad, pitch_rad, 0.0).e_to_h;
    let omega = Vector3::new(rate[0], rate[1], 0.0);
    let alpha = Vector3::new(accel[0], accel[1], 0.0);
    e_to_d * Vector3::new(0.0, 0.0, heave_accel_mps2) + alpha.cross(r) + omega.cross(&omega.cross(r))
}

/// The relative wind over the deck `(speed m/s, direction rad)` of a true wind of `true_speed_mps` coming
/// from `true_direction_rad` (from the bow, + toward port) over a ship making `ship_speed_mps` ahead: the
/// air's velocity relative to the ship is the true wind's less the ship's, so the vector the wind comes
/// from is `V (cos d, sin d) + (U, 0)`. The direction is in (-pi, pi], 0 in still air at rest.
pub fn relative_wind(true_speed_mps: f64, true_direction_rad: f64, ship_speed_mps: f64) -> (f64, f64) {
    let (s, c) = true_direction_rad.sin_cos();
    let (x, y) = (true_speed_mps * c + ship_speed_mps, true_speed_mps * s);
    let speed = x.hypot(y);
    (speed, if speed > 0.0 { y.atan2(x) } else { 0.0 })
}

// ------------------------------------------------------------------------------------------------
// Spectral prediction

/// Significant amplitudes `2 sqrt(m0)` of the response spectra (the MOTION.md check).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Prediction {
    pub roll_rad: f64,
    pub pitch_rad: f64,
    pub heave_m: f64,
}

/// `2 sqrt(m0)`, `m0 = int int |RAO(w, beta)|^2 S(w) D(beta) dw dbeta`, integrated (Simpson) over
/// `[0.3 wp, 10 wp]` in 6000 steps (and 180 steps of direction with spreading), independently of the
/// synthesis band and its discretisation.
pub fn predict(ship: &ShipModel, sea: &Seaway) -> Prediction {
    let wp = sea.peak_frequency();
    let (lo, hi, n) = (0.3 * wp, 10.0 * wp, 6000usize);
    let h = (hi - lo) / n as f64;
    let directions: Vec<(f64, f64)> = match sea.spreading {
        Spreading::LongCrested => vec![(sea.heading_rad, 1.0)],
        Spreading::Cos2 => {
            let m = 180usize;
            let hd = PI / m as f64;
            (0..=m)
                .map(|i| {
                    let d = -0.5 * PI + i as f64 * hd;
                    let simpson = if i == 0 || i == m {
                        1.0
                    } else if i % 2 == 1 {
                        4.0
                    } else {
                        2.0
                    };
                    (sea.heading_rad + d, simpson * hd / 3.0 * 2.0 / PI * d.cos().powi(2))
                })
                .collect()
        }
    };
    let mut m0 = [0.0; 3];
    for i in 0..=n {
        let w = lo + i as f64 * h;
        let simpson = if i == 0 || i == n {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        let s = bretschneider(sea.hs_m, sea.tp_s, w) * simpson * h / 3.0;
        for &(beta, weight) in &directions {
            let (_, roll, pitch, heave) = ship.response(w, beta);
            m0[0] += roll.norm_sqr() * s * weight;
            m0[1] += pitch.norm_sqr() * s * weight;
            m0[2] += heave.norm_sqr() * s * weight;
        }
    }
    Prediction { roll_rad: 2.0 * m0[0].sqrt(), pitch_rad: 2.0 * m0[1].sqrt(), heave_m: 2.0 * m0[2].sqrt() }
}

/// Significant amplitude `2 x standard deviation` of a record (about its mean).
pub fn significant_amplitude(values: impl IntoIterator<Item = f64>) -> f64 {
    let (mut n, mut sum, mut sum2) = (0usize, 0.0, 0.0);
    for v in values {
        n += 1;
        sum += v;
        sum2 += v * v;
    }
    if n == 0 {
        return 0.0;
    }
    let mean = sum / n as f64;
    2.0 * (sum2 / n as f64 - mean * mean).max(0.0).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spectrum_integrates_to_hs_squared_over_16() {
        let (hs, tp) = (3.25, 9.7);
        let n = 200_000;
        let (lo, hi) = (0.01, 40.0);
        let h = (hi - lo) / n as f64;
        let m0: f64 = (0..n).map(|i| bretschneider(hs, tp, lo + (i as f64 + 0.5) * h) * h).sum();
        assert!((m0 - hs * hs / 16.0).abs() < 1e-3 * hs * hs / 16.0, "m0 {m0}");
    }

    #[test]
    fn cos2_quantile_inverts_its_distribution() {
        assert!(cos2_quantile(0.5).abs() < 1e-12);
        for p in [0.01, 0.2, 0.7, 0.99] {
            let d = cos2_quantile(p);
            let cdf = 0.5 + (2.0 * d + (2.0 * d).sin()) / (2.0 * PI);
            assert!((cdf - p).abs() < 1e-12);
        }
    }

    #[test]
    fn splitmix64_matches_the_reference_sequence() {
        // Published test vector (Rosetta Code, "Pseudo-random numbers/Splitmix64"): seed 1234567.
        let mut r = SplitMix64::new(1234567);
        assert_eq!(r.next_u64(), 6457827717110365317);
        assert_eq!(r.next_u64(), 3203168211198807973);
    }

    #[test]
    fn long_waves_are_followed_by_the_deck() {
        // A very long, slow wave: roll follows kappa x slope, pitch the slope, heave the elevation.
        let ship = ShipModel::frigate();
        let w = 0.01;
        let (_, roll, _, heave) = ship.response(w, 0.5 * PI);
        assert!((roll.im - 0.7 * w * w / G).abs() < 1e-3 * 0.7 * w * w / G);
        assert!((heave.re - 1.0).abs() < 1e-3);
        let (_, _, pitch, _) = ship.response(w, PI);
        assert!((pitch.im + w * w / G).abs() < 1e-3 * w * w / G);
    }
}
