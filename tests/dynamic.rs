//! The dynamic mode's checks (docs/MODEL.md section 9), through the model room: static equivalence with the
//! quasi-steady solution, a frictionless deck, slide onset and lift-off on slow roll ramps against the
//! quasi-steady limits (every Table 1-2 slide condition, recorded in tests/records/DYNAMIC.md), no creep, the
//! touchdown energy balance, energy conservation without friction and damping, step-halving convergence over
//! a sea-state-6 record, a touchdown against a one-degree-of-freedom estimate, and a state restored mid-slide.
//!
//! `HELIDECK_WRITE_RECORDS=1 cargo test --release --test dynamic` rewrites tests/records/DYNAMIC.md; without
//! it the test checks that the committed record still describes the model (to 0.01 deg).

mod common;

use helideck::analysis::calibration::{REFERENCE_TABLES_CSV, parse_reference};
use helideck::models::helideck::dynamic::Plant;
use helideck::models::helideck::{
    Aircraft, Config, Criterion, DeckState, DynamicParams, DynamicReport, DynamicState, GearLayout, Mode,
    STANDARD_GRAVITY, Status, StepSettings, Stepper, assess, limit_angles,
};
use nalgebra::Vector3;

const G: f64 = STANDARD_GRAVITY;

fn params(step_s: f64) -> DynamicParams {
    DynamicParams { step_s, sink_rate_mps: 0.0 }
}

/// A run through the model with a time-varying input: `deck(t)` held over each communication step of `h`.
struct Run<'a> {
    ac: &'a Aircraft,
    cfg: Config,
    params: DynamicParams,
    state: DynamicState,
    t: f64,
    /// The deck's edges (a frigate's unless a test widens them).
    edges: helideck::models::helideck::DeckEdges,
}

impl<'a> Run<'a> {
    fn new(ac: &'a Aircraft, cfg: Config, deck: &DeckState, params: DynamicParams) -> Run<'a> {
        let state = Plant::new(ac, &cfg, deck).start(ac, &cfg, deck, &params);
        Run { ac, cfg, params, state, t: 0.0, edges: helideck::models::helideck::DeckEdges::FRIGATE }
    }

    fn step(&mut self, deck: &DeckState, h: f64) -> DynamicReport {
        let plant = Plant::new(self.ac, &self.cfg, deck).with_edges(self.edges);
        plant.advance(&mut self.state, h, self.params.step_s).expect("a stable step");
        self.t += h;
        plant.report(self.ac, &self.state)
    }

    fn energy(&self, deck: &DeckState) -> helideck::models::helideck::Energy {
        Plant::new(self.ac, &self.cfg, deck).energy(&self.state)
    }
}

fn reference_cfg(ac: &Aircraft, friction: f64) -> Config {
    Config { friction, ..Config::reference(ac.friction_efficiency) }
}

fn kt(v: f64) -> f64 {
    v * 1852.0 / 3600.0
}

/// What a slow roll ramp shows: first partial slip, gross-slide onset, first lift-off, tip-over (ship roll, deg).
#[derive(Debug, Default, Clone, Copy)]
struct Ramp {
    partial_deg: Option<f64>,
    onset_deg: Option<f64>,
    liftoff_deg: Option<f64>,
    tipped_deg: Option<f64>,
}

/// Rolls the deck starboard down at `rate` deg/s from level (inputs held over 0.05-s steps, the roll rate
/// given) until sliding 0.5 m, a tip-over, or 65 deg.
fn ramp(ac: &Aircraft, cfg: Config, base: &DeckState, rate_deg_s: f64) -> Ramp {
    let h = 0.05;
    let rate = rate_deg_s.to_radians();
    let mut run = Run::new(ac, cfg, base, params(0.002));
    let mut out = Ramp::default();
    loop {
        let roll = rate * (run.t + h);
        let deck = DeckState { roll_rad: roll, roll_rate_radps: rate, ..*base };
        let r = run.step(&deck, h);
        let deg = roll.to_degrees();
        if r.slipping != 0 && out.partial_deg.is_none() {
            out.partial_deg = Some(deg);
        }
        if r.slide_active && out.onset_deg.is_none() {
            out.onset_deg = Some(deg);
        }
        if r.liftoff_active && out.liftoff_deg.is_none() {
            out.liftoff_deg = Some(deg);
        }
        if r.tipped {
            out.tipped_deg = Some(deg);
            return out;
        }
        if r.slide_distance_m > 0.5 || deg > 65.0 {
            return out;
        }
    }
}

#[test]
fn static_equivalence_the_motion_settles_to_the_quasi_steady_equilibrium() {
    // Held inputs below both limits (wind, pitch, lateral acceleration included), for three aircraft, free and
    // lashed: from the level static state the deck steps to the condition; after 20 s the wheel loads are
    // those of MODEL.md section 4 within 0.5 % of W and the helicopter is at rest.
    let conditions = [
        DeckState { roll_rad: 6f64.to_radians(), ..Default::default() },
        DeckState {
            roll_rad: 5f64.to_radians(),
            pitch_rad: 1.5f64.to_radians(),
            wind_speed_mps: kt(25.0),
            wind_direction_rad: 60f64.to_radians(),
            ..Default::default()
        },
        DeckState {
            roll_rad: -4f64.to_radians(),
            accel_deck_mps2: Vector3::new(0.3, 0.4, -0.5),
            wind_speed_mps: kt(15.0),
            wind_direction_rad: -100f64.to_radians(),
            ..Default::default()
        },
    ];
    let mut worst: f64 = 0.0;
    for (name, ac) in [
        ("sh2f", Aircraft::sh2f()),
        ("sh60b", Aircraft::from_toml_str(helideck::models::helideck::SH60B_TOML).unwrap()),
        ("nh90", Aircraft::from_toml_str(helideck::models::helideck::NH90_TOML).unwrap()),
    ] {
        for lashed in [false, true] {
            for deck in &conditions {
                let cfg = Config { lashed, ..reference_cfg(&ac, 0.5) };
                let qs = assess(&ac, &cfg, deck);
                assert_eq!(qs.status, Status::Secure, "{name} {deck:?}: a condition below both limits");
                let mut run = Run::new(&ac, cfg, &DeckState::default(), params(0.002));
                let mut r = run.step(deck, 0.1);
                for _ in 0..200 {
                    r = run.step(deck, 0.1);
                }
                assert!(r.velocity_mps.norm() < 1e-4, "{name} lashed {lashed}: still moving {:?}", r.velocity_mps);
                for (i, (d, q)) in r.gear_force_n.iter().zip(qs.gear_forces()).enumerate() {
                    let e = (d.z - q.z).abs() / ac.weight_n;
                    worst = worst.max(e);
                    assert!(e < 0.005, "{name} lashed {lashed} {deck:?} gear {i}: {} vs {} N ({e:.4} W)", d.z, q.z);
                }
                for (j, (d, q)) in r.tension_n.iter().zip(qs.lashing_tensions()).enumerate() {
                    let e = (d - q).abs() / ac.weight_n;
                    assert!(e < 0.005, "{name} {deck:?} lashing {j}: {d} vs {q} N");
                }
            }
        }
    }
    eprintln!("static equivalence: largest wheel-load difference {:.4} % of W", 100.0 * worst);
}

#[test]
fn frictionless_deck_the_cg_slides_down_at_g_sin_roll() {
    let ac = Aircraft::sh2f();
    for roll_deg in [3.0, 10.0, 25.0] {
        let phi = f64::to_radians(roll_deg);
        let deck = DeckState { roll_rad: phi, ..Default::default() };
        let mut run = Run::new(&ac, reference_cfg(&ac, 0.0), &deck, params(0.002));
        // 8 m in 2 s at 25 deg: past a frigate's edges (status 5), so a deck as wide as the model allows
        run.edges =
            helideck::models::helideck::DeckEdges { forward_m: 500.0, aft_m: 500.0, port_m: 500.0, starboard_m: 500.0 };
        let y0 = run.state.displacement_m.y;
        let mut r = run.step(&deck, 0.0);
        for _ in 0..40 {
            r = run.step(&deck, 0.05);
        }
        let t = run.t;
        let want = -G * phi.sin() * t * t / 2.0;
        let got = r.displacement_m.y - y0;
        assert!((got - want).abs() < 0.01 * want.abs(), "roll {roll_deg}: y {got} m after {t} s, expected {want}");
        assert!(r.slide_active && r.status == Status::Sliding, "every tyre slips on a frictionless deck");
    }
}

fn slide_conditions() -> Vec<(String, Config, DeckState)> {
    let ac = Aircraft::sh2f();
    let mut out = Vec::new();
    for cell in parse_reference(REFERENCE_TABLES_CSV).expect("the built-in tables") {
        if cell.event == Criterion::Slide {
            let (cfg, deck) = cell.condition(&ac);
            out.push((format!("Table {} {}", cell.table, cell.case), cfg, deck));
        }
    }
    out
}

#[test]
fn slide_onset_on_a_slow_ramp_matches_the_quasi_steady_limit_for_every_table_condition() {
    let ac = Aircraft::sh2f();
    let mut rows = Vec::new();
    for (name, cfg, deck) in slide_conditions() {
        let qs = limit_angles(&ac, &cfg, &deck, None).slide_roll_rad.to_degrees();
        let r = ramp(&ac, cfg, &deck, 0.1);
        let onset = r.onset_deg.unwrap_or_else(|| panic!("{name}: no gross slide by 65 deg ({r:?})"));
        let partial = r.partial_deg.expect("partial slip first");
        assert!(onset >= qs - 1.0 && onset <= qs + 0.5, "{name}: onset {onset:.3} deg, quasi-steady {qs:.3}");
        assert!(partial < onset, "{name}: the uphill tyre slips ({partial:.2} deg) before gross sliding ({onset:.2})");
        rows.push((name, cfg.friction, deck.wind_speed_mps, qs, partial, onset));
    }
    let mut md = String::from(
        "# Dynamic mode against the quasi-steady limits (tests/dynamic.rs)\n\n\
         SH-2F, every slide condition of Tables 1-2 (tests/data/reference_tables_1_2.csv). The deck rolls\n\
         starboard down at 0.1 deg/s from level (inputs held over 0.05-s communication steps, internal step\n\
         0.002 s). Partial slip: the first tyre slipping (the lightly loaded uphill main); gross slide: every\n\
         holding tyre slipping (slide.active). Regenerate: `HELIDECK_WRITE_RECORDS=1 cargo test --release --test dynamic`.\n\n\
         | condition | friction | wind (kt) | quasi-steady slide roll (deg) | first partial slip (deg) | gross slide onset (deg) | onset - quasi-steady (deg) |\n\
         |---|---|---|---|---|---|---|\n",
    );
    for (name, mu, wind, qs, partial, onset) in &rows {
        md.push_str(&format!(
            "| {name} | {mu} | {:.0} | {qs:.3} | {partial:.2} | {onset:.3} | {:+.3} |\n",
            wind * 3600.0 / 1852.0,
            onset - qs
        ));
    }
    let lift = liftoff_rows();
    md.push_str(
        "\nLift-off on the same ramp with a high-friction deck (friction 2, the declared maximum): the first wheel \
         off the deck and the tip-over (status 4) against the quasi-steady lift-off roll.\n\n\
         | condition | quasi-steady lift-off roll (deg) | first wheel off (deg) | tipped over (deg) | lift-off - quasi-steady (deg) |\n\
         |---|---|---|---|---|\n",
    );
    for (name, qs, off, tip) in &lift {
        md.push_str(&format!("| {name} | {qs:.3} | {off:.3} | {tip:.3} | {:+.3} |\n", off - qs));
    }
    let path = common::repo_path("tests/records/DYNAMIC.md");
    if std::env::var_os("HELIDECK_WRITE_RECORDS").is_some() {
        std::fs::write(&path, &md).expect("write the record");
    }
    let committed =
        std::fs::read_to_string(&path).expect("tests/records/DYNAMIC.md (HELIDECK_WRITE_RECORDS=1 writes it)");
    let numbers = |s: &str| -> Vec<f64> {
        s.lines()
            .filter(|l| l.starts_with("| Table") || l.starts_with("| calm") || l.starts_with("| wind"))
            .flat_map(|l| l.split('|').skip(2).filter_map(|c| c.trim().parse::<f64>().ok()).collect::<Vec<_>>())
            .collect()
    };
    let (want, got) = (numbers(&committed), numbers(&md));
    assert_eq!(want.len(), got.len(), "the record's rows");
    for (w, g) in want.iter().zip(&got) {
        assert!((w - g).abs() <= 0.011, "tests/records/DYNAMIC.md says {w}, the model now {g}");
    }
}

/// (condition, quasi-steady lift-off roll, first wheel off, tipped over), deg, on a 0.1 deg/s ramp at friction 2.
fn liftoff_rows() -> Vec<(String, f64, f64, f64)> {
    let ac = Aircraft::sh2f();
    let mut out = Vec::new();
    for (name, wind_kt) in [("calm", 0.0), ("wind 30 kt from port", 30.0), ("wind 45 kt from port", 45.0)] {
        let cfg = reference_cfg(&ac, 2.0);
        let deck =
            DeckState { wind_speed_mps: kt(wind_kt), wind_direction_rad: 90f64.to_radians(), ..Default::default() };
        let qs = limit_angles(&ac, &cfg, &deck, None).liftoff_roll_rad.to_degrees();
        let r = ramp(&ac, cfg, &deck, 0.1);
        let off = r.liftoff_deg.unwrap_or_else(|| panic!("{name}: no lift-off ({r:?})"));
        let tip = r.tipped_deg.unwrap_or_else(|| panic!("{name}: no tip-over ({r:?})"));
        out.push((name.to_string(), qs, off, tip));
    }
    out
}

#[test]
fn first_liftoff_on_a_slow_ramp_matches_the_quasi_steady_roll_and_tip_over_follows() {
    for (name, qs, off, tip) in liftoff_rows() {
        assert!(off >= qs - 1.0 && off <= qs + 0.5, "{name}: first wheel off at {off:.3} deg, quasi-steady {qs:.3}");
        assert!(tip >= off && tip <= off + 0.5, "{name}: tipped over at {tip:.3} deg, {off:.3} deg at lift-off");
    }
}

#[test]
fn no_creep_below_the_slide_limit_once_a_partial_slip_has_settled() {
    // 15 deg at friction 0.5 calm: past the uphill tyre's partial slip (about 11 deg), below gross sliding
    // (19.3 deg). The deck rolls there at 1 deg/s, then holds.
    let ac = Aircraft::sh2f();
    let cfg = reference_cfg(&ac, 0.5);
    let mut run = Run::new(&ac, cfg, &DeckState::default(), params(0.002));
    let patches = run.state.anchor_m;
    let target = 15f64.to_radians();
    let rate = 1f64.to_radians();
    let mut slipped = false;
    while run.t < 15.0 {
        let roll = (rate * (run.t + 0.05)).min(target);
        let r = run.step(&DeckState { roll_rad: roll, roll_rate_radps: rate, ..Default::default() }, 0.05);
        slipped |= r.slipping != 0;
    }
    assert!(slipped, "the uphill tyre slipped on the way");
    let hold = DeckState { roll_rad: target, ..Default::default() };
    for _ in 0..100 {
        run.step(&hold, 0.1);
    }
    // what slipped while the load redistributed: the tyre patches' travel over the deck
    let slip = (0..3).map(|i| (run.state.anchor_m[i] - patches[i]).norm()).fold(0.0, f64::max);
    assert!(slip > 0.0 && slip < 0.02, "the uphill patch slipped {slip} m while settling");
    let settled = run.state.displacement_m.xy();
    for _ in 0..600 {
        let r = run.step(&hold, 0.1);
        assert!(!r.slide_active);
    }
    let drift = (run.state.displacement_m.xy() - settled).norm();
    assert!(drift < 1e-3, "drift {drift} m in 60 s below the slide limit");
}

#[test]
fn touchdown_energy_balance() {
    // 2 m/s onto a level, still deck in calm air: damper and tyre work plus the springs' energy once at rest
    // equal the initial kinetic energy plus the work of gravity, within 2 %.
    let ac = Aircraft::sh2f();
    let cfg = reference_cfg(&ac, 0.5);
    let deck = DeckState::default();
    for sink in [1.0, 2.0, 3.0] {
        let p = DynamicParams { step_s: 0.002, sink_rate_mps: sink };
        let mut run = Run::new(&ac, cfg, &deck, p);
        let e0 = run.energy(&deck);
        let mut peak: f64 = 0.0;
        for _ in 0..400 {
            let r = run.step(&deck, 0.025);
            peak = peak.max(r.gear_force_n.iter().map(|f| f.z).sum());
        }
        let e1 = run.energy(&deck);
        assert!(e1.kinetic_j < 1e-6 * e0.kinetic_j, "at rest after 10 s: {}", e1.kinetic_j);
        let absorbed = e1.damper_work_j + e1.tyre_work_j + e1.spring_j;
        let supplied = e0.kinetic_j + (e0.gravity_j - e1.gravity_j);
        let err = (absorbed - supplied).abs() / supplied;
        eprintln!(
            "touchdown {sink} m/s: supplied {supplied:.1} J, absorbed {absorbed:.1} J ({:.3} %), peak {peak:.0} N",
            100.0 * err
        );
        assert!(err < 0.02, "touchdown at {sink} m/s: absorbed {absorbed} J, supplied {supplied} J");
        assert!(peak > ac.weight_n, "a touchdown loads the gear past the weight");
    }
}

/// The SH-2F with every damper removed.
fn undamped() -> Aircraft {
    let mut ac = Aircraft::sh2f();
    if let GearLayout::ThreeWheel(tw) = &mut ac.layout {
        tw.main_damping_nspm = Some(Vector3::zeros());
        tw.tail_damping_nspm = Some(Vector3::zeros());
    }
    ac
}

#[test]
fn energy_is_conserved_without_friction_and_damping() {
    // Level, still, calm deck; frictionless tyres and no dampers; the helicopter set rocking, heaving,
    // drifting and yawing on its springs. Velocity Verlet conserves energy to second order in the step:
    // the largest change over 10 s, relative to the energy of the motion, is below 1e-6 at 0.1 ms and
    // falls with the square of the step.
    let ac = undamped();
    let cfg = reference_cfg(&ac, 0.0);
    let deck = DeckState::default();
    let mut errors = Vec::new();
    for step in [4e-4, 2e-4, 1e-4] {
        let mut run = Run::new(&ac, cfg, &deck, params(step));
        run.state.velocity_mps = Vector3::new(0.05, 0.02, -0.15);
        run.state.omega_b_radps = Vector3::new(0.04, 0.02, 0.03);
        let e0 = run.energy(&deck);
        let motion = e0.kinetic_j;
        let mut worst: f64 = 0.0;
        for _ in 0..100 {
            run.step(&deck, 0.1);
            worst = worst.max((run.energy(&deck).mechanical_j() - e0.mechanical_j()).abs() / motion);
        }
        assert_eq!(run.state.contact, 0b111, "the wheels stay on the deck");
        errors.push(worst);
    }
    eprintln!("energy error over 10 s relative to the motion's energy at 0.4, 0.2, 0.1 ms: {errors:?}");
    assert!(errors[2] < 1e-6, "0.1 ms: {}", errors[2]);
    assert!(errors[0] / errors[2] > 8.0, "second order: {errors:?}");
}

/// Sea state 6 in beam seas at 10 Hz (on a wet deck, friction 0.3, it slides).
fn sea_state_6(seconds: f64) -> Vec<DeckState> {
    common::beam_sea_record(6, seconds, 0.1)
}

fn slide_distance_over(record: &[DeckState], step_s: f64, friction: f64) -> (f64, f64) {
    let ac = Aircraft::sh2f();
    let cfg = reference_cfg(&ac, friction);
    let mut run = Run::new(&ac, cfg, &record[0], params(step_s));
    let mut path = 0.0;
    let mut last = run.state.displacement_m.xy();
    for d in record {
        let r = run.step(d, 0.1);
        path += (r.displacement_m.xy() - last).norm();
        last = r.displacement_m.xy();
    }
    (path, run.state.slide_m.norm())
}

#[test]
fn halving_the_step_changes_the_slide_distance_of_a_sea_state_6_record_by_less_than_1_percent() {
    let record = sea_state_6(60.0);
    let (coarse, coarse_net) = slide_distance_over(&record, 0.002, 0.3);
    let (fine, fine_net) = slide_distance_over(&record, 0.001, 0.3);
    eprintln!("sea state 6, 60 s, friction 0.3: path {coarse:.4} / {fine:.4} m, net {coarse_net:.4} / {fine_net:.4} m");
    assert!(fine > 0.05, "the record slides the helicopter ({fine} m)");
    assert!((coarse - fine).abs() < 0.01 * fine, "path {coarse} vs {fine} m");
}

#[test]
fn a_state_saved_mid_slide_restores_bit_for_bit() {
    let ac = Aircraft::sh2f();
    let settings = StepSettings {
        config: reference_cfg(&ac, 0.3),
        differentiate_angles: true,
        limits: false,
        mode: Mode::Dynamic(params(0.002)),
        edges: helideck::models::helideck::DeckEdges::FRIGATE,
    };
    let record = sea_state_6(40.0);
    let mut a = Stepper::new(ac.clone());
    let mut saved = None;
    let mut tail_a = Vec::new();
    for (k, d) in record.iter().enumerate() {
        let r = a.step(&settings, d, 0.1).expect("step");
        let dynr = r.dynamic.expect("dynamic");
        if saved.is_none() && dynr.slide_active {
            saved = Some((k, a.memory()));
        }
        if saved.is_some() {
            tail_a.push(r);
        }
    }
    let (k, memory) = saved.expect("the record slides the helicopter");
    let mut b = Stepper::new(ac);
    b.set_memory(memory);
    for (i, d) in record.iter().enumerate().skip(k + 1) {
        let r = b.step(&settings, d, 0.1).expect("step");
        assert_eq!(r, tail_a[i - k], "step {i} after restoring the state saved at step {k}");
    }
}

#[test]
fn touchdown_peak_load_against_a_one_degree_of_freedom_estimate() {
    // 2 m/s onto a level deck. The estimate: the whole mass on the sum of the gear springs and dampers,
    // m x'' = m g - K x - C x', x(0) = 0, x'(0) = 2 m/s; its peak force K x + C x'.
    let ac = Aircraft::sh2f();
    let cfg = reference_cfg(&ac, 0.5);
    let deck = DeckState::default();
    let p = DynamicParams { step_s: 0.001, sink_rate_mps: 2.0 };
    let plant = Plant::new(&ac, &cfg, &deck);
    let mut st = plant.start(&ac, &cfg, &deck, &p);
    let mut peak: f64 = 0.0;
    for _ in 0..1000 {
        plant.advance(&mut st, 0.001, p.step_s).unwrap();
        peak = peak.max(plant.report(&ac, &st).gear_force_n.iter().map(|f| f.z).sum());
    }
    let gears = ac.gears(true);
    let k: f64 = gears.as_slice().iter().map(|g| g.stiffness_npm.z).sum();
    let c: f64 = (0..3).map(|i| ac.gear_damping_nspm(i).z).sum();
    let m = ac.mass_kg();
    let (mut x, mut v, mut one_dof): (f64, f64, f64) = (0.0, 2.0, 0.0);
    let dt = 1e-5;
    for _ in 0..100_000 {
        let f = (k * x + c * v).max(0.0);
        one_dof = one_dof.max(f);
        v += dt * (G - f / m);
        x += dt * v;
    }
    let ratio = peak / one_dof;
    eprintln!(
        "touchdown 2 m/s: peak total gear load {peak:.0} N, one-degree-of-freedom estimate {one_dof:.0} N, ratio {ratio:.3}"
    );
    // The wheels do not touch at once (the tail gear's static compression differs from the mains'), so the
    // helicopter pitches as it lands: the peak is close to, not equal to, the lumped estimate.
    assert!((0.85..1.1).contains(&ratio), "ratio {ratio}");
}

#[test]
fn a_gear_too_stiff_for_the_step_is_refused_never_integrated() {
    // Oleos a hundred thousand times stiffer: the stiffest mode needs steps far below the default.
    let mut ac = Aircraft::sh2f();
    if let GearLayout::ThreeWheel(tw) = &mut ac.layout {
        tw.main_stiffness_npm.z *= 1e5;
        tw.tail_stiffness_npm.z *= 1e5;
    }
    let cfg = reference_cfg(&ac, 0.5);
    let deck = DeckState::default();
    let plant = Plant::new(&ac, &cfg, &deck);
    let limit = plant.step_limit_s();
    assert!(limit < 0.002 && limit > 1e-6, "limit {limit} s");
    let settings = StepSettings {
        config: cfg,
        differentiate_angles: false,
        limits: false,
        mode: Mode::Dynamic(params(0.002)),
        edges: helideck::models::helideck::DeckEdges::FRIGATE,
    };
    let mut s = Stepper::new(ac.clone());
    let e = s.step(&settings, &deck, 0.1).unwrap_err();
    assert!(
        matches!(
            e,
            helideck::models::helideck::StepError::Dynamic(helideck::models::helideck::DynamicError::Unstable { .. })
        ),
        "{e}"
    );
    assert!(e.to_string().contains("too long for this gear"), "{e}");
    // at the limit it runs, and stays finite
    let ok = StepSettings { mode: Mode::Dynamic(params(limit)), ..settings };
    let r = s.step(&ok, &deck, 0.1).expect("a stable step").dynamic.expect("dynamic");
    assert!(r.gear_force_n.iter().all(|f| f.iter().all(|x| x.is_finite())));
    assert!((r.gear_force_n.iter().map(|f| f.z).sum::<f64>() - ac.weight_n).abs() < 1e-3 * ac.weight_n);
}

// ---------------------------------------------------------------------------------------------------------
// Gross sliding in every direction (MODEL.md section 9)

/// The deck angle on `ramp` at which the quasi-steady solution's in-plane load on the tyres reaches what the
/// braked tyres alone can hold, `|sum F_xy| = eta mu sum_braked N_i`: the slide onset of a load the locked
/// tyres cannot take (fore-aft), by bisection to 1e-6 rad.
fn braked_share_onset(ac: &Aircraft, cfg: &Config, ramp: common::Ramp) -> f64 {
    let braked: Vec<usize> =
        (0..ac.gear_names().len()).filter(|&i| ac.gear_tyre(i) == helideck::models::helideck::Tyre::Braked).collect();
    let excess = |a: f64| {
        let s = assess(ac, cfg, &ramp.deck(a));
        let f = s.gear_forces();
        let load: Vector3<f64> = f.iter().sum();
        load.xy().norm() - cfg.friction_efficiency * cfg.friction * braked.iter().map(|&i| f[i].z).sum::<f64>()
    };
    let (mut lo, mut hi) = (0.0, 60f64.to_radians().copysign(ramp.rate_radps));
    for _ in 0..60 {
        let m = 0.5 * (lo + hi);
        if excess(m) < 0.0 { lo = m } else { hi = m }
    }
    lo
}

/// The deck angle on `ramp` at which the quasi-steady `slide.margin` crosses zero (the lumped criterion).
fn qs_margin_zero(ac: &Aircraft, cfg: &Config, ramp: common::Ramp) -> f64 {
    let (mut lo, mut hi) = (0.0, 60f64.to_radians().copysign(ramp.rate_radps));
    for _ in 0..60 {
        let m = 0.5 * (lo + hi);
        if assess(ac, cfg, &ramp.deck(m)).margins.slide > 0.0 { lo = m } else { hi = m }
    }
    lo
}

#[test]
fn a_bow_down_pitch_ramp_flags_its_fore_aft_slide_where_the_mains_alone_reach_their_friction() {
    // SH-2F, friction 0.5, 0.2 deg/s bow down. The locked tail wheel rolls fore-aft and holds nothing in
    // that direction: only the braked mains can hold the fore-aft load, so the slide starts where the load
    // reaches eta mu times the mains' normal loads (less than the lumped eta mu N: the tail carries its
    // share of N). From that step on slide.active and status 1, while it accelerates forward.
    let ac = Aircraft::sh2f();
    let cfg = reference_cfg(&ac, 0.5);
    let ramp = common::Ramp { axis: common::RampAxis::Pitch, rate_radps: 0.2f64.to_radians() };
    let onset = common::dynamic_first_gross_slide(&ac, &cfg, ramp).expect("a gross slide");
    let mains = braked_share_onset(&ac, &cfg, ramp);
    let lumped = qs_margin_zero(&ac, &cfg, ramp);
    eprintln!(
        "pitch ramp: first gross slide {:.3} deg; mains' friction reached {:.3} deg; lumped slide.margin 0 at {:.3} deg (atan(eta mu) {:.3})",
        onset.to_degrees(),
        mains.to_degrees(),
        lumped.to_degrees(),
        (cfg.friction_efficiency * cfg.friction).atan().to_degrees()
    );
    assert!((onset - mains).abs() < 0.5f64.to_radians(), "onset {} vs {} deg", onset.to_degrees(), mains.to_degrees());
    assert!(((cfg.friction_efficiency * cfg.friction).atan() - lumped).abs() < 1e-4, "lumped: tan(theta) = eta mu");
    // from the onset on: sliding, status 1, moving forward ever faster
    let params = params(0.002);
    let start = ramp.deck(0.0);
    let mut st = Plant::new(&ac, &cfg, &start).start(&ac, &cfg, &start, &params);
    let (h, mut t, mut seen, mut speed) = (common::RAMP_STEP_S, 0.0, false, 0.0);
    while t < (onset + 2f64.to_radians()) / ramp.rate_radps {
        let deck = ramp.deck(ramp.rate_radps * (t + h));
        let plant = Plant::new(&ac, &cfg, &deck);
        plant.advance(&mut st, h, params.step_s).unwrap();
        t += h;
        let r = plant.report(&ac, &st);
        if ramp.rate_radps * t >= onset - 1e-9 {
            seen = true;
            assert!(
                r.slide_active && r.status == Status::Sliding,
                "{:.3} deg: {r:?}",
                (ramp.rate_radps * t).to_degrees()
            );
            assert!(r.velocity_mps.x > speed, "accelerating forward");
            speed = r.velocity_mps.x;
            assert!(r.slipping & 0b011 == 0b011, "both mains slip");
        }
    }
    assert!(seen && speed > 0.1 && st.slide_m.norm() > 0.05, "it slid forward: {speed} m/s");
}

#[test]
fn a_frictionless_level_deck_in_a_head_wind_flags_sliding() {
    // mu = 0: no tyre holds anything; the 20 m/s head wind's drag pushes the helicopter aft over the deck.
    let ac = Aircraft::sh2f();
    let cfg = reference_cfg(&ac, 0.0);
    let deck = DeckState { wind_speed_mps: 20.0, wind_direction_rad: 0.0, ..Default::default() };
    let mut run = Run::new(&ac, cfg, &deck, params(0.002));
    let mut r = run.step(&deck, 0.5);
    for _ in 0..3 {
        r = run.step(&deck, 0.5);
        assert!(r.slide_active && r.status == Status::Sliding, "{r:?}");
    }
    assert!(r.velocity_mps.x < -0.1, "moving aft: {} m/s", r.velocity_mps.x);
    assert!(r.slide_distance_m > 0.1, "slide.distance counts it: {} m", r.slide_distance_m);
}

#[test]
fn a_roll_ramp_at_heading_90_flags_the_fore_aft_slide_of_the_mains() {
    // Heading 90 deg: the deck's roll is a fore-aft load on the helicopter. The dynamic mode flags its gross
    // slide where the mains alone reach their friction (issue 19 measured the first gross motion at 14.26 deg
    // against limit.slideRoll 19.29 deg).
    let ac = Aircraft::sh2f();
    let cfg = Config { heading_rad: 90f64.to_radians(), ..reference_cfg(&ac, 0.5) };
    let ramp = common::Ramp { axis: common::RampAxis::Roll, rate_radps: 0.2f64.to_radians() };
    let onset = common::dynamic_first_gross_slide(&ac, &cfg, ramp).expect("a gross slide");
    let mains = braked_share_onset(&ac, &cfg, ramp);
    eprintln!(
        "heading 90 roll ramp: first gross slide {:.3} deg, mains' friction reached {:.3} deg",
        onset.to_degrees(),
        mains.to_degrees()
    );
    assert!((onset - mains).abs() < 0.5f64.to_radians(), "onset {} vs {} deg", onset.to_degrees(), mains.to_degrees());
    // heading 0: the side load every tyre holds; the lumped criterion's roll
    let cfg0 = reference_cfg(&ac, 0.5);
    let side = common::dynamic_first_gross_slide(&ac, &cfg0, ramp).expect("a gross slide");
    assert!(
        (side - qs_margin_zero(&ac, &cfg0, ramp)).abs() < 0.5f64.to_radians(),
        "heading 0: {} deg",
        side.to_degrees()
    );
}

#[test]
fn slide_distance_grows_only_in_steps_in_which_a_tyre_slips() {
    // Two minutes of sea state 6 on a wet deck (friction 0.3) at 10 Hz through the stepping core: every
    // step in which slide.distance grows reports some gear.*.slipping (the SH-2F always has braked mains on
    // the deck here, so no rolling-only drift counts), and the run slides.
    let ac = Aircraft::sh2f();
    let settings = StepSettings {
        config: reference_cfg(&ac, 0.3),
        differentiate_angles: false,
        limits: false,
        mode: Mode::Dynamic(params(0.002)),
        edges: helideck::models::helideck::DeckEdges::FRIGATE,
    };
    let record = common::beam_sea_record(6, 120.0, 0.1);
    let mut s = Stepper::new(ac.clone());
    let mut last = s.evaluate(&settings, &record[0]).unwrap().dynamic.unwrap().slide_distance_m;
    let (mut grew, mut slipped_steps) = (0, 0);
    for d in &record {
        let r = s.step(&settings, d, 0.1).unwrap().dynamic.unwrap();
        if r.slipping != 0 {
            slipped_steps += 1;
        }
        if r.slide_distance_m != last {
            grew += 1;
            assert!(r.slipping != 0, "slide.distance {last} -> {} m with no tyre slipping", r.slide_distance_m);
        }
        last = r.slide_distance_m;
    }
    eprintln!(
        "sea state 6: slide.distance changed in {grew} of {} steps, tyres slipped in {slipped_steps}; final {last:.4} m",
        record.len()
    );
    assert!(grew > 10 && last > 0.01, "the record slides the helicopter");
}
