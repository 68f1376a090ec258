//! Time-history runs: a ship-motion record stepped through the model's stepping core exactly as the FMU
//! steps it (one quasi-steady assessment per sample, the limit search seeded by the previous step), and the summary
//! an analyst reads (first slide, first lift-off, time at risk, minimum margins, events per hour).

use crate::models::helideck::{Aircraft, DeckState, Status, StepError, StepOutputs, StepResult, StepSettings, Stepper};

/// One input sample: time and the FMU inputs held from it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    pub time_s: f64,
    pub deck: DeckState,
}

/// One step of a run: the sample's time and the stepping core's answer (the deck state it used, rates
/// derived where asked, the assessment and the limit angles), exactly what the FMU reports.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Record {
    pub time_s: f64,
    pub result: StepResult,
}

impl Record {
    /// The input `ship.roll` of this step.
    pub fn ship_roll_rad(&self) -> f64 {
        self.result.deck.roll_rad
    }

    /// What the FMU reports for this step: the dynamic mode's motion where it ran, else the quasi-steady
    /// verdict (the model's one view of a step's outputs).
    pub fn reported(&self) -> StepOutputs<'_> {
        self.result.outputs()
    }

    /// The reported contact forces (deck on helicopter, H axes), file order.
    pub fn gear_forces(&self) -> &[nalgebra::Vector3<f64>] {
        self.result.outputs().gear_force_n
    }
}

/// A sample the model refuses: its index in the record and the reason.
#[derive(Debug, Clone, PartialEq)]
pub struct SampleError {
    pub index: usize,
    pub error: StepError,
}

/// The communication step that starts at sample `k`: up to the next sample, the last one as long as the
/// one before it (1/3 s, the reference use, for a record of one sample).
pub fn step_size(samples: &[Sample], k: usize) -> f64 {
    match (samples.get(k), samples.get(k + 1)) {
        (Some(a), Some(b)) => b.time_s - a.time_s,
        _ if k >= 1 && k < samples.len() => samples[k].time_s - samples[k - 1].time_s,
        _ => 1.0 / 3.0,
    }
}

/// Steps `samples` through the stepping core as the FMU steps them: `fmi2DoStep(t_k, t_{k+1} - t_k)`
/// with sample k's inputs held, the angle history of `settings.differentiate_angles` and the limit seed
/// carried from step to step. `progress` is called with the number of samples done, every 512 samples
/// and at the end.
pub fn run(
    ac: &Aircraft,
    settings: &StepSettings,
    samples: &[Sample],
    progress: impl FnMut(usize),
) -> Result<Vec<Record>, SampleError> {
    run_from(ac, settings, samples, 0, samples.len(), progress)
}

/// Samples `[begin, end)` of `samples`, as they come out of a run over the whole record: the angle history
/// is primed with the two samples before `begin` (it depends on nothing earlier), and the limit search's
/// seed changes the cost only (MODEL.md section 5).
fn run_from(
    ac: &Aircraft,
    settings: &StepSettings,
    samples: &[Sample],
    begin: usize,
    end: usize,
    mut progress: impl FnMut(usize),
) -> Result<Vec<Record>, SampleError> {
    let mut stepper = Stepper::new(ac.clone());
    let mut memory = stepper.memory();
    for k in begin.saturating_sub(2)..begin {
        let d = &samples[k].deck;
        memory.history = memory.history.step(d.roll_rad, d.pitch_rad, step_size(samples, k)).1;
    }
    stepper.set_memory(memory);
    let mut out = Vec::with_capacity(end - begin);
    for (index, s) in samples.iter().enumerate().take(end).skip(begin) {
        let result =
            stepper.step(settings, &s.deck, step_size(samples, index)).map_err(|error| SampleError { index, error })?;
        out.push(Record { time_s: s.time_s, result });
        if (index + 1 - begin) % 512 == 0 {
            progress(index + 1 - begin);
        }
    }
    progress(end - begin);
    Ok(out)
}

/// Samples per chunk of [`run_parallel`]: each chunk starts its limit search unseeded, which costs about one
/// extra search per chunk.
pub const CHUNK_SAMPLES: usize = 512;

/// [`run`] over chunks of `chunk_samples` (e.g. [`CHUNK_SAMPLES`]) on the rayon thread pool. The records are
/// those of [`run`] bit for bit: each chunk primes its angle history from the two samples before it, and the
/// model's answer does not depend on the limit seed (MODEL.md section 5), only its cost does. `progress` is
/// called with the samples done by each finished chunk; an error names the earliest refused sample.
#[cfg(feature = "parallel")]
pub fn run_parallel(
    ac: &Aircraft,
    settings: &StepSettings,
    samples: &[Sample],
    chunk_samples: usize,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Vec<Record>, SampleError> {
    use rayon::prelude::*;
    if matches!(settings.mode, crate::models::helideck::Mode::Dynamic(_)) {
        // the motion carries from step to step: one chunk
        return run(ac, settings, samples, progress);
    }
    let chunk_samples = chunk_samples.max(1);
    let starts: Vec<usize> = (0..samples.len()).step_by(chunk_samples).collect();
    let chunks: Vec<Result<Vec<Record>, SampleError>> = starts
        .par_iter()
        .map(|&begin| {
            let end = (begin + chunk_samples).min(samples.len());
            let r = run_from(ac, settings, samples, begin, end, |_| {});
            progress(end - begin);
            r
        })
        .collect();
    let mut out = Vec::with_capacity(samples.len());
    for c in chunks {
        out.extend(c?);
    }
    Ok(out)
}

/// What a run shows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Summary {
    /// Last sample time minus first, s.
    pub duration_s: f64,
    pub samples: usize,
    /// Time of the first sample with `slide.active`.
    pub first_slide_s: Option<f64>,
    /// Time of the first sample with `liftoff.active`.
    pub first_liftoff_s: Option<f64>,
    /// Time with status not secure (sliding, tipping or airborne), each sample standing for half the
    /// interval to either neighbour, s.
    pub time_at_risk_s: f64,
    /// `time_at_risk_s / duration_s` (0 for a single sample).
    pub risk_fraction: f64,
    /// Smallest slide margin and when.
    pub min_slide_margin: f64,
    pub min_slide_margin_time_s: f64,
    /// Smallest lift-off margin and when.
    pub min_liftoff_margin: f64,
    pub min_liftoff_margin_time_s: f64,
    /// Number of entries into sliding / lift-off (a record that starts active counts one).
    pub slide_events: usize,
    pub liftoff_events: usize,
    /// Events per hour of record (0 when the record has no duration).
    pub slide_events_per_hour: f64,
    pub liftoff_events_per_hour: f64,
    /// Largest ship roll magnitude in the record, rad.
    pub max_abs_roll_rad: f64,
}

/// The summary of a run (`outputs` in time order; an empty run has zero duration and margins 1).
pub fn summarize(outputs: &[Record]) -> Summary {
    let n = outputs.len();
    let duration_s = if n > 1 { outputs[n - 1].time_s - outputs[0].time_s } else { 0.0 };
    let mut s = Summary {
        duration_s,
        samples: n,
        first_slide_s: None,
        first_liftoff_s: None,
        time_at_risk_s: 0.0,
        risk_fraction: 0.0,
        min_slide_margin: 1.0,
        min_slide_margin_time_s: outputs.first().map_or(0.0, |o| o.time_s),
        min_liftoff_margin: 1.0,
        min_liftoff_margin_time_s: outputs.first().map_or(0.0, |o| o.time_s),
        slide_events: 0,
        liftoff_events: 0,
        slide_events_per_hour: 0.0,
        liftoff_events_per_hour: 0.0,
        max_abs_roll_rad: 0.0,
    };
    let (mut was_sliding, mut was_lifted) = (false, false);
    for (i, o) in outputs.iter().enumerate() {
        let r = o.reported();
        let a = &r;
        if a.slide_active && s.first_slide_s.is_none() {
            s.first_slide_s = Some(o.time_s);
        }
        if a.liftoff_active && s.first_liftoff_s.is_none() {
            s.first_liftoff_s = Some(o.time_s);
        }
        if a.slide_active && !was_sliding {
            s.slide_events += 1;
        }
        if a.liftoff_active && !was_lifted {
            s.liftoff_events += 1;
        }
        (was_sliding, was_lifted) = (a.slide_active, a.liftoff_active);
        if a.status != Status::Secure {
            let before = if i > 0 { o.time_s - outputs[i - 1].time_s } else { 0.0 };
            let after = if i + 1 < n { outputs[i + 1].time_s - o.time_s } else { 0.0 };
            s.time_at_risk_s += 0.5 * (before + after);
        }
        if a.slide_margin < s.min_slide_margin {
            (s.min_slide_margin, s.min_slide_margin_time_s) = (a.slide_margin, o.time_s);
        }
        if a.liftoff_margin < s.min_liftoff_margin {
            (s.min_liftoff_margin, s.min_liftoff_margin_time_s) = (a.liftoff_margin, o.time_s);
        }
        s.max_abs_roll_rad = s.max_abs_roll_rad.max(o.ship_roll_rad().abs());
    }
    if duration_s > 0.0 {
        s.risk_fraction = s.time_at_risk_s / duration_s;
        s.slide_events_per_hour = s.slide_events as f64 * 3600.0 / duration_s;
        s.liftoff_events_per_hour = s.liftoff_events as f64 * 3600.0 / duration_s;
    }
    s
}

/// Intervals `[start, end]` (sample times) over which `flag` holds, for plots and reports.
pub fn intervals(outputs: &[Record], flag: impl Fn(&Record) -> bool) -> Vec<(f64, f64)> {
    let mut v: Vec<(f64, f64)> = Vec::new();
    let mut open: Option<f64> = None;
    let mut last = 0.0;
    for o in outputs {
        match (flag(o), open) {
            (true, None) => open = Some(o.time_s),
            (false, Some(t0)) => {
                v.push((t0, last));
                open = None;
            }
            _ => {}
        }
        last = o.time_s;
    }
    if let Some(t0) = open {
        v.push((t0, last));
    }
    v
}
