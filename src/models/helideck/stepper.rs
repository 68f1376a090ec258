//! The stepping core: one communication step of the model, as the FMU and `helideck simulate` both take
//! it. A [`Stepper`] owns everything a step needs beyond the inputs: the aircraft at the mass override,
//! the angle history of `ship.differentiateAngles` and the limit search's seed ([`StepMemory`], a plain
//! copyable value that an FMU state holds). Later modes add their state to the memory.
//!
//! Semantics (INTERFACE.md "Semantics"): inputs hold over the step; the outputs after `step(deck, h)` are
//! the quasi-steady equilibrium for them (MODEL.md sections 4-5), and in the dynamic mode also the
//! helicopter's motion over the step (MODEL.md section 9, [`super::dynamic`]), which starts at the first
//! step from its inputs. A step that is refused changes nothing.

use nalgebra::Vector3;

use super::aircraft::{Aircraft, DataError};
use super::codes::Code;
use super::conditions::{Config, DeckState, Field, InputError, in_bounds};
use super::criteria::{Assessment, Status};
use super::dynamic::{DeckEdges, DynamicError, DynamicParams, DynamicReport, DynamicState, Ended, Observer, Plant};
use super::equilibrium::{Instant, Support};
use super::gear::Mask;
use super::limits::{LimitAngles, LimitSeed};

/// The inputs `ship.differentiateAngles` derives from the angles (and checks at each step).
const DERIVED: [Field; 4] = [Field::ShipRollRate, Field::ShipPitchRate, Field::ShipRollAccel, Field::ShipPitchAccel];

/// Backward differences of ship roll and pitch for `ship.differentiateAngles` (INTERFACE.md): at step k,
/// rate = (angle_k - angle_{k-1}) / h_{k-1} and accel = (rate_k - rate_{k-1}) / h_{k-1}; rates 0 on the
/// first step, accelerations 0 on the first two.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AngleHistory {
    /// Steps taken so far (saturates; only 0, 1 and 2+ matter).
    pub steps: u32,
    pub roll_rad: f64,
    pub pitch_rad: f64,
    pub roll_rate_radps: f64,
    pub pitch_rate_radps: f64,
    /// Size of the last step, s.
    pub h_prev_s: f64,
}

/// Derived (roll rate, pitch rate, roll accel, pitch accel).
pub type Derived = [f64; 4];

impl AngleHistory {
    /// The derivatives at a step with these angles, and the history after the step of size `h`.
    pub fn step(&self, roll: f64, pitch: f64, h: f64) -> (Derived, AngleHistory) {
        let (roll_rate, pitch_rate) = if self.steps >= 1 {
            ((roll - self.roll_rad) / self.h_prev_s, (pitch - self.pitch_rad) / self.h_prev_s)
        } else {
            (0.0, 0.0)
        };
        let (roll_accel, pitch_accel) = if self.steps >= 2 {
            ((roll_rate - self.roll_rate_radps) / self.h_prev_s, (pitch_rate - self.pitch_rate_radps) / self.h_prev_s)
        } else {
            (0.0, 0.0)
        };
        let next = AngleHistory {
            steps: self.steps.saturating_add(1),
            roll_rad: roll,
            pitch_rad: pitch,
            roll_rate_radps: roll_rate,
            pitch_rate_radps: pitch_rate,
            h_prev_s: h,
        };
        ([roll_rate, pitch_rate, roll_accel, pitch_accel], next)
    }

    /// Every number finite (a restored history must be).
    pub fn is_finite(&self) -> bool {
        [self.roll_rad, self.pitch_rad, self.roll_rate_radps, self.pitch_rate_radps, self.h_prev_s]
            .iter()
            .all(|x| x.is_finite())
    }
}

/// What a run remembers between steps: the whole of it is part of an FMU state.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepMemory {
    pub history: AngleHistory,
    /// The limit search's cells from the last step (changes the work, never the answer).
    pub seed: LimitSeed,
    /// The dynamic mode's motion (not started in the quasi-steady mode).
    pub dynamic: DynamicState,
}

/// Which model a step runs (the FMU's `model.mode`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Mode {
    /// 1: the equilibrium for the inputs of each step (MODEL.md sections 4-5).
    QuasiSteady,
    /// 2: the motion through time (MODEL.md section 9).
    Dynamic(DynamicParams),
}

impl Mode {
    /// The mode of the FMU's `model.mode` code with the dynamic parameters (`None` for another code).
    pub fn from_code(code: i32, params: DynamicParams) -> Option<Mode> {
        ModeKind::from_code(code).map(|k| k.with(params))
    }

    pub fn kind(&self) -> ModeKind {
        match self {
            Mode::QuasiSteady => ModeKind::QuasiSteady,
            Mode::Dynamic(_) => ModeKind::Dynamic,
        }
    }

    pub fn code(&self) -> i32 {
        self.kind().code()
    }
}

/// The FMU's `model.mode` codes: a [`Mode`] without the dynamic mode's parameters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModeKind {
    QuasiSteady = 1,
    Dynamic = 2,
}

impl ModeKind {
    pub fn name(self) -> &'static str {
        match self {
            ModeKind::QuasiSteady => "quasi-steady",
            ModeKind::Dynamic => "dynamic",
        }
    }

    /// The mode of this kind with the dynamic mode's parameters (unused in the quasi-steady mode).
    pub fn with(self, params: DynamicParams) -> Mode {
        match self {
            ModeKind::QuasiSteady => Mode::QuasiSteady,
            ModeKind::Dynamic => Mode::Dynamic(params),
        }
    }
}

/// The settings a step reads besides the inputs (the FMU's parameters).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepSettings {
    pub config: Config,
    /// Derive rates and accelerations from the angles (the inputs' rates and accelerations are ignored).
    pub differentiate_angles: bool,
    /// Compute the limit angles.
    pub limits: bool,
    pub mode: Mode,
    /// The landing spot's distances to the deck's edges (`deck.edgeMargin`; status 5 in the dynamic mode).
    pub edges: DeckEdges,
}

impl StepSettings {
    /// The settings with every value checked against its declared range (the configuration, the deck edges
    /// and, in the dynamic mode, its parameters), for steps that check none of them again.
    pub fn checked(self) -> Result<CheckedSettings, InputError> {
        self.config.validate()?;
        self.edges.validate()?;
        if let Mode::Dynamic(params) = &self.mode {
            params.validate()?;
        }
        Ok(CheckedSettings(self))
    }
}

/// [`StepSettings`] whose every value lies in its declared range: made only by [`StepSettings::checked`], so
/// [`Stepper::step_checked`] takes them as they are. The FMU keeps one, rebuilt when a parameter is set.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CheckedSettings(StepSettings);

impl CheckedSettings {
    pub fn settings(&self) -> &StepSettings {
        &self.0
    }
}

/// What a step checks before it computes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Checks {
    /// Every setting and input ([`Stepper::step`], [`Stepper::evaluate`]).
    All,
    /// Only what the step derives itself (rates and accelerations from the angles): settings checked when
    /// they were made, inputs each checked where they were set ([`Stepper::step_checked`]).
    Derived,
}

/// One step's answer: the deck state the model used (rates derived where asked), the assessment, and the
/// limit angles when asked for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepResult {
    pub deck: DeckState,
    /// The quasi-steady verdict of the inputs (in the dynamic mode too).
    pub assessment: Assessment,
    pub limits: Option<LimitAngles>,
    /// The dynamic mode's motion after the step (its outputs replace the quasi-steady ones).
    pub dynamic: Option<DynamicReport>,
    /// The helicopter tipped over during this step (dynamic mode; reported once).
    pub tipped_now: bool,
    /// A wheel went past a deck edge during this step (dynamic mode; reported once).
    pub off_deck_now: bool,
    /// The quasi-steady solution's least distance of a wheel's contact point to a deck edge, m (the static
    /// contact points moved by the solved displacement and rotation).
    pub edge_margin_m: f64,
}

/// What one step reports, whichever the mode: the dynamic mode's motion where it ran, else the
/// quasi-steady verdict (INTERFACE.md "Outputs" and "Dynamic mode"). The FMU writes it into its output
/// slots; `helideck simulate` summarises it: both read this one view.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepOutputs<'a> {
    /// Contact forces, deck on helicopter, H axes, file order.
    pub gear_force_n: &'a [Vector3<f64>],
    /// Lashing tensions, file order (zero when slack or not lashed).
    pub tension_n: &'a [f64],
    pub securing_margin: f64,
    /// Helicopter attitude (roll, pitch, yaw) and c.g. displacement and velocity relative to the deck.
    pub attitude_rad: Vector3<f64>,
    pub displacement_m: Vector3<f64>,
    pub velocity_mps: Vector3<f64>,
    /// How far the tyre patches have slid (dynamic mode; 0 quasi-steady).
    pub slide_distance_m: f64,
    /// Least distance of a wheel's contact point to a deck edge, m (negative past one).
    pub edge_margin_m: f64,
    pub slide_margin: f64,
    pub liftoff_margin: f64,
    pub slide_active: bool,
    pub liftoff_active: bool,
    /// Tyres slipping, bit i for contact point i (quasi-steady: every tyre exactly when the lumped slide
    /// criterion is met).
    pub slipping: Mask,
    pub liftoff_wheel: Option<usize>,
    pub status: Status,
}

impl StepResult {
    /// The step's outputs, whichever mode computed them.
    pub fn outputs(&self) -> StepOutputs<'_> {
        match &self.dynamic {
            None => {
                let a = &self.assessment;
                StepOutputs {
                    gear_force_n: a.gear_forces(),
                    tension_n: a.lashing_tensions(),
                    securing_margin: a.securing_margin,
                    attitude_rad: a.rotation_rad,
                    displacement_m: a.displacement_m,
                    velocity_mps: Vector3::zeros(),
                    slide_distance_m: 0.0,
                    edge_margin_m: self.edge_margin_m,
                    slide_margin: a.margins.slide,
                    liftoff_margin: a.margins.liftoff,
                    slide_active: a.slide_active,
                    liftoff_active: a.liftoff_active,
                    slipping: if a.slide_active { Mask::MAX } else { 0 },
                    liftoff_wheel: a.liftoff_wheel,
                    status: a.status,
                }
            }
            Some(d) => StepOutputs {
                gear_force_n: &d.gear_force_n[..d.gear_count],
                tension_n: &d.tension_n[..d.lashing_count],
                securing_margin: d.securing_margin,
                attitude_rad: d.attitude_rpy_rad,
                displacement_m: d.displacement_m,
                velocity_mps: d.velocity_mps,
                slide_distance_m: d.slide_distance_m,
                edge_margin_m: d.edge_margin_m,
                slide_margin: d.slide_margin,
                liftoff_margin: d.liftoff_margin,
                slide_active: d.slide_active,
                liftoff_active: d.liftoff_active,
                slipping: d.slipping,
                liftoff_wheel: d.liftoff_wheel,
                status: d.status,
            },
        }
    }
}

/// Why a step is refused.
#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    /// An input or parameter out of range.
    Input(InputError),
    /// A rate or acceleration derived from the angles is out of range: the previous step of `h_prev_s`
    /// is too short for the angle change.
    Derived { error: InputError, h_prev_s: f64 },
    /// The dynamic mode cannot take the step (an internal step too long for the gear, a diverged motion).
    Dynamic(DynamicError),
}

impl From<DynamicError> for StepError {
    fn from(e: DynamicError) -> StepError {
        StepError::Dynamic(e)
    }
}

impl From<InputError> for StepError {
    fn from(e: InputError) -> StepError {
        StepError::Input(e)
    }
}

impl StepError {
    /// The quantity refused (`None` for a dynamic-mode refusal that names no single input).
    pub fn input(&self) -> Option<&InputError> {
        match self {
            StepError::Input(e) | StepError::Derived { error: e, .. } => Some(e),
            StepError::Dynamic(_) => None,
        }
    }
}

impl std::fmt::Display for StepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StepError::Input(e) => e.fmt(f),
            StepError::Derived { error, h_prev_s } => {
                write!(f, "the derived {error} (previous step h = {h_prev_s} s is too short for these angle changes)")
            }
            StepError::Dynamic(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for StepError {}

/// A watched step's start time, observer and where it records how it ended.
struct Watch<'a> {
    t: f64,
    obs: &'a mut dyn Observer,
    ended: &'a mut Ended,
}

/// The stepping core.
#[derive(Debug, Clone)]
pub struct Stepper {
    /// The aircraft as loaded, and at the mass in force.
    base: Aircraft,
    aircraft: Aircraft,
    memory: StepMemory,
    /// The gear of the last configuration stepped, with its [`Support::key`] (a cache: the same answers
    /// bit for bit, without building the gear stiffness every step); dropped with a mass change.
    support: Option<((bool, bool, u64), Support)>,
}

impl Stepper {
    /// At the data file's mass, with an empty memory.
    pub fn new(base: Aircraft) -> Stepper {
        Stepper { aircraft: base.clone(), base, memory: StepMemory::default(), support: None }
    }

    pub fn aircraft(&self) -> &Aircraft {
        &self.aircraft
    }

    /// The aircraft as loaded (before any mass override).
    pub fn base(&self) -> &Aircraft {
        &self.base
    }

    /// Mass override, kg (the data file's weight otherwise): refused unless finite, > 0 and below the gear's
    /// static stability limit ([`Aircraft::with_mass_kg`]); the aircraft is unchanged on a refusal.
    pub fn set_mass_kg(&mut self, mass_kg: f64) -> Result<(), DataError> {
        if mass_kg.to_bits() == self.aircraft.mass_kg().to_bits() {
            return Ok(());
        }
        self.aircraft = self.base.with_mass_kg(mass_kg)?;
        self.support = None;
        Ok(())
    }

    pub fn memory(&self) -> StepMemory {
        self.memory
    }

    /// The lashings broken in the dynamic mode's motion (latched; none in the quasi-steady mode).
    pub fn broken(&self) -> Mask {
        self.memory.dynamic.broken
    }

    /// Replaces the memory (an FMU state restored).
    pub fn set_memory(&mut self, memory: StepMemory) {
        self.memory = memory;
    }

    /// Forgets every step taken (a fresh run).
    pub fn reset(&mut self) {
        self.memory = StepMemory::default();
    }

    /// The outputs for the inputs as they stand before the first step (Initialization Mode): derived rates
    /// and accelerations are 0 there; the dynamic mode reports the state it would start from. Only the limit
    /// seed is remembered. Every setting and input is checked against its declared range.
    pub fn evaluate(&mut self, settings: &StepSettings, deck: &DeckState) -> Result<StepResult, StepError> {
        self.evaluate_with(settings, deck, Checks::All)
    }

    /// [`Stepper::evaluate`] with checked settings and a deck whose every value the caller has checked.
    pub fn evaluate_checked(&mut self, settings: &CheckedSettings, deck: &DeckState) -> Result<StepResult, StepError> {
        self.evaluate_with(&settings.0, deck, Checks::Derived)
    }

    fn evaluate_with(
        &mut self,
        settings: &StepSettings,
        deck: &DeckState,
        checks: Checks,
    ) -> Result<StepResult, StepError> {
        self.keep_support(&settings.config);
        let mut memory = self.memory;
        let result = self.compute(settings, deck, None, &mut memory, checks, None);
        if result.is_ok() {
            self.memory.seed = memory.seed;
        }
        result
    }

    /// One communication step of size `h` (s) with `deck` held over it. Every setting and input is checked
    /// against its declared range.
    pub fn step(&mut self, settings: &StepSettings, deck: &DeckState, h: f64) -> Result<StepResult, StepError> {
        self.step_with(settings, deck, h, Checks::All)
    }

    /// [`Stepper::step`] with checked settings and a deck whose every value the caller has checked (the FMU
    /// checks each input at its fmi2Set*): nothing is checked again, except the rates and accelerations the
    /// step derives from the angles. A deck out of range gives answers that mean nothing.
    pub fn step_checked(
        &mut self,
        settings: &CheckedSettings,
        deck: &DeckState,
        h: f64,
    ) -> Result<StepResult, StepError> {
        self.step_with(&settings.0, deck, h, Checks::Derived)
    }

    /// [`Stepper::step_checked`] from time `t`, ended early at the first event of the dynamic mode (when
    /// `obs` locates events) or where `obs` asks ([`crate::models::helideck::dynamic::events`]); how it
    /// ended in the second value. The quasi-steady mode, and the dynamic mode with
    /// `ship.differentiateAngles` (its rates are differences over the whole step), run the whole step.
    pub fn step_watched(
        &mut self,
        settings: &CheckedSettings,
        deck: &DeckState,
        t: f64,
        h: f64,
        obs: &mut dyn Observer,
    ) -> Result<(StepResult, Ended), StepError> {
        self.keep_support(&settings.0.config);
        let mut memory = self.memory;
        let mut ended = Ended { tau_s: h, at_event: false };
        let watch = (!settings.0.differentiate_angles).then_some(Watch { t, obs, ended: &mut ended });
        let result = self.compute(&settings.0, deck, Some(h), &mut memory, Checks::Derived, watch);
        if result.is_ok() {
            self.memory = memory;
        }
        result.map(|r| (r, ended))
    }

    fn step_with(
        &mut self,
        settings: &StepSettings,
        deck: &DeckState,
        h: f64,
        checks: Checks,
    ) -> Result<StepResult, StepError> {
        self.keep_support(&settings.config);
        let mut memory = self.memory;
        let result = self.compute(settings, deck, Some(h), &mut memory, checks, None);
        if result.is_ok() {
            self.memory = memory;
        }
        result
    }

    /// Builds the gear of this configuration unless the cache holds it (any configuration: the support is
    /// arithmetic on the aircraft's data and never fails; it is used only after the configuration is validated).
    fn keep_support(&mut self, cfg: &Config) {
        let key = Support::key(cfg);
        if self.support.as_ref().is_none_or(|(k, _)| *k != key) {
            self.support = Some((key, Support::new(&self.aircraft, cfg)));
        }
    }

    /// The answer, and in `memory` (the present memory on entry) the memory after it; commits nothing.
    /// (The answer is returned alone and the memory written in place: a step result is about 1.4 kB, and
    /// every move of it is a copy.)
    fn compute(
        &self,
        settings: &StepSettings,
        deck: &DeckState,
        step: Option<f64>,
        memory: &mut StepMemory,
        checks: Checks,
        watch: Option<Watch<'_>>,
    ) -> Result<StepResult, StepError> {
        if checks == Checks::All {
            settings.config.validate()?;
            settings.edges.validate()?;
        }
        let mut deck = *deck;
        if settings.differentiate_angles {
            let derived = match step {
                Some(h) => {
                    let (d, next) = self.memory.history.step(deck.roll_rad, deck.pitch_rad, h);
                    memory.history = next;
                    d
                }
                None => [0.0; 4],
            };
            deck.roll_rate_radps = derived[0];
            deck.pitch_rate_radps = derived[1];
            deck.roll_accel_radps2 = derived[2];
            deck.pitch_accel_radps2 = derived[3];
            let checked = match checks {
                Checks::All => deck.validate(),
                Checks::Derived => DERIVED.iter().try_for_each(|f| in_bounds(*f, deck.get(*f).unwrap_or(f64::NAN))),
            };
            if let Err(error) = checked {
                if DERIVED.contains(&error.field) {
                    return Err(StepError::Derived { error, h_prev_s: self.memory.history.h_prev_s });
                }
                return Err(StepError::Input(error));
            }
        }
        if checks == Checks::All {
            deck.validate()?;
        }
        let cfg = &settings.config;
        let key = Support::key(cfg);
        let fresh;
        let support = match &self.support {
            Some((k, s)) if *k == key => s,
            _ => {
                fresh = Support::new(&self.aircraft, cfg);
                &fresh
            }
        };
        let at = Instant::on(support, &self.aircraft, cfg, &deck);
        let assessment = at.assess();
        let mut dynamic = None;
        let mut tipped_now = false;
        let mut off_deck_now = false;
        let (u, r) = (assessment.displacement_m, assessment.rotation_rad);
        let edge_margin_m = settings.edges.least_margin(
            cfg.heading_rad,
            support.gears.as_slice().iter().map(|g| (g.point_m + u + r.cross(&g.point_m)).xy()),
        );
        if let Mode::Dynamic(params) = &settings.mode {
            if checks == Checks::All {
                params.validate()?;
            }
            let plant = Plant::at(&at).with_edges(settings.edges);
            plant.check_step(params.step_s)?;
            let mut state =
                if memory.dynamic.started { memory.dynamic } else { plant.start(&self.aircraft, cfg, &deck, params) };
            if let Some(h) = step {
                let before = (state.tipped, state.off_deck);
                match watch {
                    None => plant.advance(&mut state, h, params.step_s)?,
                    Some(w) => {
                        let t = w.t;
                        *w.ended = plant.advance_until(&mut state, h, params.step_s, |tau| (t + tau) - t, w.obs)?;
                    }
                }
                tipped_now = state.tipped && !before.0;
                off_deck_now = state.off_deck && !before.1;
                memory.dynamic = state;
            }
            dynamic = Some(plant.report(&self.aircraft, &state));
        }
        let limits = settings.limits.then(|| at.limits(Some(&self.memory.seed)));
        if let Some(l) = &limits {
            memory.seed = l.seed;
        }
        Ok(StepResult { deck, assessment, limits, dynamic, tipped_now, off_deck_now, edge_margin_m })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn differentiated_rates_start_at_zero_and_follow_backward_differences() {
        let h0 = AngleHistory::default();
        let (d1, h1) = h0.step(0.10, 0.0, 0.5);
        assert_eq!(d1, [0.0; 4]);
        let (d2, h2) = h1.step(0.20, -0.05, 0.25);
        assert!((d2[0] - 0.2).abs() < 1e-15 && (d2[1] + 0.1).abs() < 1e-15, "rates over h_prev = 0.5: {d2:?}");
        assert_eq!([d2[2], d2[3]], [0.0, 0.0], "accelerations 0 on the second step");
        let (d3, _) = h2.step(0.25, -0.05, 0.25);
        assert!((d3[0] - 0.2).abs() < 1e-15, "rate over h_prev = 0.25: {d3:?}");
        assert!(
            (d3[2] - 0.0).abs() < 1e-12 && (d3[3] - 0.4).abs() < 1e-12,
            "accel = (rate - previous rate) / h_prev: {d3:?}"
        );
    }

    fn settings(differentiate_angles: bool) -> StepSettings {
        let ac = Aircraft::sh2f();
        StepSettings {
            config: Config::reference(ac.friction_efficiency),
            differentiate_angles,
            limits: true,
            mode: Mode::QuasiSteady,
            edges: DeckEdges::FRIGATE,
        }
    }

    #[test]
    fn a_refused_step_changes_nothing() {
        let mut s = Stepper::new(Aircraft::sh2f());
        let set = settings(true);
        let deck = DeckState { roll_rad: 0.1, ..Default::default() };
        s.step(&set, &deck, 1.0 / 3.0).unwrap();
        let before = s.memory();
        let bad = DeckState { wind_speed_mps: -1.0, ..deck };
        assert!(matches!(s.step(&set, &bad, 1.0 / 3.0), Err(StepError::Input(e)) if e.field == Field::WindSpeed));
        assert_eq!(s.memory(), before);
    }

    #[test]
    fn a_checked_step_answers_as_a_checking_one_and_still_refuses_derived_rates() {
        // The FMU's path (settings checked once, inputs at their sets) against the checking one, bit for bit,
        // through a roll ramp that ends in angle changes too fast for the previous step.
        let (mut checking, mut checked) = (Stepper::new(Aircraft::sh2f()), Stepper::new(Aircraft::sh2f()));
        let set = StepSettings { mode: Mode::Dynamic(DynamicParams::default()), ..settings(true) };
        let kept = set.checked().unwrap();
        let deck = |roll: f64| DeckState { roll_rad: roll, wind_speed_mps: 10.0, ..Default::default() };
        assert_eq!(checking.evaluate(&set, &deck(0.0)), checked.evaluate_checked(&kept, &deck(0.0)));
        let mut last = None;
        for (k, roll) in [0.0, 0.02, 0.05, 0.09, 0.14, 1.5].into_iter().enumerate() {
            let (a, b) = (checking.step(&set, &deck(roll), 0.1), checked.step_checked(&kept, &deck(roll), 0.1));
            assert_eq!(a, b, "step {k}");
            assert_eq!(checking.memory(), checked.memory(), "step {k}");
            last = Some(b);
        }
        // 0.14 to 1.5 rad in 0.1 s: a derived roll rate of 13.6 rad/s, refused by both
        assert!(matches!(last, Some(Err(StepError::Derived { error, .. })) if error.field == Field::ShipRollRate));
        let bad = StepSettings { config: Config { friction: -1.0, ..set.config }, ..set };
        assert_eq!(bad.checked().unwrap_err().field, Field::Friction);
    }

    #[test]
    fn differentiated_rates_move_the_loads_as_given_rates_do() {
        // A roll of 0.1 rad taken over 0.5 s is a rate of 0.2 rad/s: the same loads as that rate given.
        let mut s = Stepper::new(Aircraft::sh2f());
        let set = settings(true);
        s.step(&set, &DeckState::default(), 0.5).unwrap();
        let derived = s.step(&set, &DeckState { roll_rad: 0.1, ..Default::default() }, 0.5).unwrap();
        let given = Stepper::new(Aircraft::sh2f())
            .step(&settings(false), &DeckState { roll_rad: 0.1, roll_rate_radps: 0.1 / 0.5, ..Default::default() }, 0.5)
            .unwrap();
        assert_eq!(derived.deck.roll_rate_radps, 0.2);
        for w in 0..3 {
            assert_eq!(derived.assessment.gear_force_n[w], given.assessment.gear_force_n[w]);
        }
    }

    #[test]
    fn the_kept_gear_answers_as_a_fresh_solve_through_configuration_and_mass_changes() {
        // The stepper keeps the gear of the configuration it last stepped (a cache keyed on the tail-wheel lock,
        // the lashing and the heading, dropped with a mass change): every step must equal a fresh `assess` and
        // `limit_angles` of its configuration, bit for bit, whatever configuration came before.
        for (name, toml) in crate::models::helideck::SHIPPED {
            let ac = Aircraft::from_toml_str(toml).unwrap();
            let mut s = Stepper::new(ac.clone());
            let base = Config::reference(ac.friction_efficiency);
            let deck =
                DeckState { roll_rad: 0.08, wind_speed_mps: 12.0, wind_direction_rad: 1.2, ..Default::default() };
            let heavier = 1.05 * ac.mass_kg();
            let configs = [
                (base, None),
                (Config { tail_wheel_locked: false, ..base }, None),
                (Config { lashed: true, ..base }, None),
                (Config { lashed: true, heading_rad: 0.3, ..base }, None),
                (Config { lashed: true, heading_rad: 0.3, ..base }, Some(heavier)),
                (base, Some(heavier)),
                (Config { lashed: true, ..base }, Some(ac.mass_kg())),
                (base, None),
            ];
            for (k, (config, mass)) in configs.into_iter().enumerate() {
                if let Some(m) = mass {
                    s.set_mass_kg(m).unwrap();
                }
                let set = StepSettings {
                    config,
                    differentiate_angles: false,
                    limits: true,
                    mode: Mode::QuasiSteady,
                    edges: DeckEdges::FRIGATE,
                };
                let seed = s.memory().seed;
                let got = s.step(&set, &deck, 0.5).unwrap();
                let at_mass = s.aircraft().clone();
                assert_eq!(
                    got.assessment,
                    crate::models::helideck::assess(&at_mass, &config, &deck),
                    "{name}, step {k}: assessment"
                );
                let limits = crate::models::helideck::limit_angles(&at_mass, &config, &deck, Some(&seed));
                assert_eq!(got.limits, Some(limits), "{name}, step {k}: limit angles");
            }
        }
    }
}
