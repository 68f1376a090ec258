//! What a dynamic-mode run shows an analyst (MODEL.md section 9): gross-slide events with the path the
//! c.g. travelled over the deck, partial slip per tyre, wheel-off events, tip-over, a wheel off the deck's
//! edge, the largest wheel load;
//! the quasi-steady "sliding" instants of the same record beside them; and the first second of a touchdown
//! at a fine communication step. Computed from the reported values only (the FMU's outputs), so that a
//! reader of the CSV gets the same numbers.

use super::simulate::{Record, Sample, SampleError, step_size};
use crate::models::helideck::{Aircraft, Mode, Status, StepSettings, Stepper};

/// The time a record stands for: its communication step (up to the next record; the last one as long as
/// the one before it), s.
fn durations(outputs: &[Record]) -> Vec<f64> {
    let n = outputs.len();
    (0..n)
        .map(|k| match (outputs.get(k), outputs.get(k + 1)) {
            (Some(a), Some(b)) => b.time_s - a.time_s,
            _ if k >= 1 => outputs[k].time_s - outputs[k - 1].time_s,
            _ => 0.0,
        })
        .collect()
}

/// One gross slide: consecutive records with `slide.active`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlideEvent {
    /// Time of its first and last record, s.
    pub start_s: f64,
    pub end_s: f64,
    /// Path length of the c.g. over the deck (`helo.x`, `helo.y`) while sliding: the sum of the horizontal
    /// moves from each record to the next sliding one, m.
    pub distance_m: f64,
    /// Largest horizontal c.g. speed over the deck (`helo.vx`, `helo.vy`) in the event, m/s.
    pub max_speed_mps: f64,
}

/// One wheel-off event: consecutive records with `liftoff.active`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelOffEvent {
    pub start_s: f64,
    /// The wheel (file order) that lifted first, as `liftoff.wheel` reports it at the start.
    pub wheel: Option<usize>,
    /// Sum of the communication steps of its records, s.
    pub duration_s: f64,
}

/// The summary of a dynamic-mode run.
#[derive(Debug, Clone, PartialEq)]
pub struct DynamicSummary {
    pub samples: usize,
    pub duration_s: f64,
    pub slide_events: Vec<SlideEvent>,
    /// Sum and largest of the events' path lengths, m.
    pub total_slide_m: f64,
    pub largest_slide_m: f64,
    /// Largest horizontal c.g. speed while sliding, m/s (0 without a slide).
    pub max_slide_speed_mps: f64,
    /// `slide.distance` of the last record (straight-line distance from the start), m.
    pub final_slide_distance_m: f64,
    /// Per gear (file order): time its tyre slips while the others hold (partial slip, `gear.*.slipping`
    /// without `slide.active`), s.
    pub partial_slip_s: Vec<f64>,
    pub wheel_off: Vec<WheelOffEvent>,
    /// Time of the first record with status 4 (tipped over, latched).
    pub tipped_over_s: Option<f64>,
    /// Time of the first record with status 5 (a wheel past a deck edge, latched).
    pub off_deck_s: Option<f64>,
    /// Least `deck.edgeMargin` over the records, m.
    pub min_edge_margin_m: f64,
    /// Largest reported normal load of any gear over the records, N, which gear and when.
    pub max_wheel_load_n: f64,
    pub max_wheel_load_gear: usize,
    pub max_wheel_load_time_s: f64,
}

/// Summarizes a dynamic-mode run (`outputs` from [`super::simulate::run`] with `Mode::Dynamic`; a
/// quasi-steady run has no motion and reads as no slide).
pub fn summarize_dynamic(outputs: &[Record], gear_count: usize) -> DynamicSummary {
    let n = outputs.len();
    let h = durations(outputs);
    let mut s = DynamicSummary {
        samples: n,
        duration_s: if n > 1 { outputs[n - 1].time_s - outputs[0].time_s } else { 0.0 },
        slide_events: Vec::new(),
        total_slide_m: 0.0,
        largest_slide_m: 0.0,
        max_slide_speed_mps: 0.0,
        final_slide_distance_m: outputs.last().and_then(|o| o.result.dynamic).map_or(0.0, |d| d.slide_distance_m),
        partial_slip_s: vec![0.0; gear_count],
        wheel_off: Vec::new(),
        tipped_over_s: None,
        off_deck_s: None,
        min_edge_margin_m: f64::INFINITY,
        max_wheel_load_n: 0.0,
        max_wheel_load_gear: 0,
        max_wheel_load_time_s: outputs.first().map_or(0.0, |o| o.time_s),
    };
    let (mut sliding, mut lifted) = (false, false);
    for (k, o) in outputs.iter().enumerate() {
        let r = o.reported();
        for (i, f) in o.gear_forces().iter().enumerate() {
            if f.z > s.max_wheel_load_n {
                (s.max_wheel_load_n, s.max_wheel_load_gear, s.max_wheel_load_time_s) = (f.z, i, o.time_s);
            }
        }
        if r.status == Status::TippedOver && s.tipped_over_s.is_none() {
            s.tipped_over_s = Some(o.time_s);
        }
        if r.status == Status::OffDeck && s.off_deck_s.is_none() {
            s.off_deck_s = Some(o.time_s);
        }
        s.min_edge_margin_m = s.min_edge_margin_m.min(r.edge_margin_m);
        let Some(d) = &o.result.dynamic else { continue };
        if d.slide_active {
            if !sliding {
                s.slide_events.push(SlideEvent {
                    start_s: o.time_s,
                    end_s: o.time_s,
                    distance_m: 0.0,
                    max_speed_mps: 0.0,
                });
            }
            let e = s.slide_events.last_mut().expect("an open event");
            e.end_s = o.time_s;
            if let Some(prev) = k.checked_sub(1).and_then(|j| outputs[j].result.dynamic) {
                e.distance_m += (d.displacement_m.xy() - prev.displacement_m.xy()).norm();
            }
            e.max_speed_mps = e.max_speed_mps.max(d.velocity_mps.xy().norm());
        } else {
            for (i, t) in s.partial_slip_s.iter_mut().enumerate() {
                if d.slipping & (1 << i) != 0 {
                    *t += h[k];
                }
            }
        }
        if d.liftoff_active {
            if !lifted {
                s.wheel_off.push(WheelOffEvent { start_s: o.time_s, wheel: d.liftoff_wheel, duration_s: 0.0 });
            }
            s.wheel_off.last_mut().expect("an open event").duration_s += h[k];
        }
        (sliding, lifted) = (d.slide_active, d.liftoff_active);
    }
    for e in &s.slide_events {
        s.total_slide_m += e.distance_m;
        s.largest_slide_m = s.largest_slide_m.max(e.distance_m);
        s.max_slide_speed_mps = s.max_slide_speed_mps.max(e.max_speed_mps);
    }
    s
}

/// The quasi-steady verdict and the dynamic motion of one record side by side.
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    /// Quasi-steady run: entries into `slide.active`, time with it (sum of the records' communication
    /// steps), s; the same for `liftoff.active`.
    pub qs_slide_events: usize,
    pub qs_slide_time_s: f64,
    pub qs_liftoff_events: usize,
    pub qs_liftoff_time_s: f64,
    /// The dynamic run's summary.
    pub dynamic: DynamicSummary,
    /// Dynamic time with gross sliding, s.
    pub dyn_slide_time_s: f64,
    /// Quasi-steady slide events during which the dynamic mode slid (gross) at all, and the dynamic slide
    /// events that overlap no quasi-steady one.
    pub qs_events_with_dynamic_slide: usize,
    pub dynamic_events_without_qs: usize,
}

/// Compares a quasi-steady run and a dynamic run of the same samples (same length and times).
pub fn compare(qs: &[Record], dynamic: &[Record], gear_count: usize) -> Comparison {
    let h = durations(qs);
    let summary = summarize_dynamic(dynamic, gear_count);
    let qs_slide = super::simulate::intervals(qs, |o| o.reported().slide_active);
    let qs_lift = super::simulate::intervals(qs, |o| o.reported().liftoff_active);
    let time = |flag: &dyn Fn(&Record) -> bool, rs: &[Record]| -> f64 {
        rs.iter().zip(&h).filter(|(o, _)| flag(o)).fold(0.0, |t, (_, h)| t + h)
    };
    let overlaps = |a: &(f64, f64), b: &(f64, f64)| a.0 <= b.1 && b.0 <= a.1;
    let dyn_iv: Vec<(f64, f64)> = summary.slide_events.iter().map(|e| (e.start_s, e.end_s)).collect();
    Comparison {
        qs_slide_events: qs_slide.len(),
        qs_slide_time_s: time(&|o| o.reported().slide_active, qs),
        qs_liftoff_events: qs_lift.len(),
        qs_liftoff_time_s: time(&|o| o.reported().liftoff_active, qs),
        dyn_slide_time_s: time(&|o| o.reported().slide_active, dynamic),
        qs_events_with_dynamic_slide: qs_slide.iter().filter(|q| dyn_iv.iter().any(|d| overlaps(q, d))).count(),
        dynamic_events_without_qs: dyn_iv.iter().filter(|d| !qs_slide.iter().any(|q| overlaps(q, d))).count(),
        dynamic: summary,
    }
}

/// Communication step of [`touchdown_trace`], s: 500 points through the first second, far finer than the
/// gear's fastest period (the SH-2F's stiffest mode, about 35 rad/s, has a period near 0.18 s).
pub const TRACE_STEP_S: f64 = 0.002;

/// The first `span_s` of a dynamic run at communication steps of [`TRACE_STEP_S`] (a record samples the
/// motion at its own rate, 1/3 s for `helideck motion`, too coarse for the peak of a touchdown): the inputs
/// of the record held as the FMU holds them (sample k's over `[t_k, t_{k+1})`), with the rates and
/// accelerations the coarse run used (`coarse`, so that `ship.differentiateAngles` means the same). The
/// first point is the start state (the FMU's Initialization Mode outputs); each later one is stamped with
/// the end of its step. Limit angles are not computed.
pub fn touchdown_trace(
    ac: &Aircraft,
    settings: &StepSettings,
    coarse: &[Record],
    samples: &[Sample],
    span_s: f64,
) -> Result<Vec<Record>, SampleError> {
    let settings = StepSettings { differentiate_angles: false, limits: false, ..*settings };
    debug_assert!(matches!(settings.mode, Mode::Dynamic(_)));
    let mut stepper = Stepper::new(ac.clone());
    let Some(first) = coarse.first() else { return Ok(Vec::new()) };
    let t0 = first.time_s;
    let start = stepper.evaluate(&settings, &first.result.deck).map_err(|error| SampleError { index: 0, error })?;
    let mut out = vec![Record { time_s: t0, result: start }];
    let steps = (span_s / TRACE_STEP_S).round() as usize;
    let mut k = 0;
    for j in 0..steps {
        let t = t0 + j as f64 * TRACE_STEP_S;
        while k + 1 < coarse.len() && t >= coarse[k].time_s + step_size(samples, k) - 1e-12 {
            k += 1;
        }
        let result = stepper
            .step(&settings, &coarse[k].result.deck, TRACE_STEP_S)
            .map_err(|error| SampleError { index: k, error })?;
        out.push(Record { time_s: t + TRACE_STEP_S, result });
    }
    Ok(out)
}
