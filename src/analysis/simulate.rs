//! Time-history runs: a ship-motion record stepped through the model as the FMU steps it (one
//! quasi-steady assessment per sample, the limit search seeded by the previous step), and the summary
//! an analyst reads (first slide, first lift-off, time at risk, minimum margins, events per hour).

use nalgebra::Vector3;

use crate::model::{Aircraft, Assessment, Config, DeckState, InputError, LimitSeed, Status, assess, limit_angles};

/// The FMU's outputs in INTERFACE.md order: the column names of a run's CSV (tests/fmu_docs.rs checks them
/// against modelDescription.xml).
pub const OUTPUT_NAMES: [&str; 24] = [
    "gear.right.normalForce",
    "gear.left.normalForce",
    "gear.tail.normalForce",
    "gear.right.sideForce",
    "gear.left.sideForce",
    "gear.tail.sideForce",
    "gear.right.dragForce",
    "gear.left.dragForce",
    "gear.tail.dragForce",
    "helo.roll",
    "helo.pitch",
    "helo.yaw",
    "helo.x",
    "helo.y",
    "helo.z",
    "slide.active",
    "slide.margin",
    "liftoff.active",
    "liftoff.wheel",
    "liftoff.margin",
    "limit.slideRoll",
    "limit.liftoffRoll",
    "limit.valid",
    "status",
];

/// One input sample: time and the FMU inputs held from it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    pub time_s: f64,
    pub deck: DeckState,
}

/// What the FMU reports after one step (INTERFACE.md outputs), SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepOutput {
    pub time_s: f64,
    /// Deck on helicopter, H axes (x drag, y side, z normal), right, left, tail.
    pub gear_force_n: [Vector3<f64>; 3],
    pub rotation_rad: Vector3<f64>,
    pub displacement_m: Vector3<f64>,
    pub slide_active: bool,
    pub slide_margin: f64,
    pub liftoff_active: bool,
    /// 0 none, 1 right, 2 left, 3 tail.
    pub liftoff_wheel: i32,
    pub liftoff_margin: f64,
    /// `limit.*`: 0 when not computed (`limit_valid` false).
    pub limit_slide_roll_rad: f64,
    pub limit_liftoff_roll_rad: f64,
    pub limit_valid: bool,
    pub status: Status,
    /// The input `ship.roll` of this step, echoed for plots and summaries.
    pub ship_roll_rad: f64,
}

impl StepOutput {
    fn new(sample: &Sample, a: &Assessment, limits: Option<(f64, f64)>) -> StepOutput {
        let (slide_roll, liftoff_roll) = limits.unwrap_or((0.0, 0.0));
        StepOutput {
            time_s: sample.time_s,
            gear_force_n: a.gear_force_n,
            rotation_rad: a.rotation_rad,
            displacement_m: a.displacement_m,
            slide_active: a.slide_active,
            slide_margin: a.margins.slide,
            liftoff_active: a.liftoff_active,
            liftoff_wheel: a.liftoff_wheel.map_or(0, |w| w.code()),
            liftoff_margin: a.margins.liftoff,
            limit_slide_roll_rad: slide_roll,
            limit_liftoff_roll_rad: liftoff_roll,
            limit_valid: limits.is_some(),
            status: a.status,
            ship_roll_rad: sample.deck.roll_rad,
        }
    }

    /// The values in [`OUTPUT_NAMES`] order (booleans 0/1, integers as reals).
    pub fn values(&self) -> [f64; OUTPUT_NAMES.len()] {
        let f = &self.gear_force_n;
        let b = |x: bool| if x { 1.0 } else { 0.0 };
        [
            f[0].z,
            f[1].z,
            f[2].z,
            f[0].y,
            f[1].y,
            f[2].y,
            f[0].x,
            f[1].x,
            f[2].x,
            self.rotation_rad.x,
            self.rotation_rad.y,
            self.rotation_rad.z,
            self.displacement_m.x,
            self.displacement_m.y,
            self.displacement_m.z,
            b(self.slide_active),
            self.slide_margin,
            b(self.liftoff_active),
            self.liftoff_wheel as f64,
            self.liftoff_margin,
            self.limit_slide_roll_rad,
            self.limit_liftoff_roll_rad,
            b(self.limit_valid),
            self.status as i32 as f64,
        ]
    }
}

/// A sample the model refuses: its index in the record and the reason.
#[derive(Debug, Clone, PartialEq)]
pub struct SampleError {
    pub index: usize,
    pub error: InputError,
}

/// Steps `samples` through the model: `assess` at each, and with `with_limits` the limit angles seeded
/// by the previous step (the seed only speeds the search; MODEL.md section 5). `progress` is called with
/// the number of samples done, every 512 samples and at the end.
pub fn run(
    ac: &Aircraft,
    cfg: &Config,
    samples: &[Sample],
    with_limits: bool,
    mut progress: impl FnMut(usize),
) -> Result<Vec<StepOutput>, SampleError> {
    let mut out = Vec::with_capacity(samples.len());
    let mut seed: Option<LimitSeed> = None;
    for (index, s) in samples.iter().enumerate() {
        s.deck.validate().map_err(|error| SampleError { index, error })?;
        let a = assess(ac, cfg, &s.deck);
        let limits = if with_limits {
            let l = limit_angles(ac, cfg, &s.deck, seed.as_ref());
            seed = Some(l.seed);
            Some((l.slide_roll_rad, l.liftoff_roll_rad))
        } else {
            None
        };
        out.push(StepOutput::new(s, &a, limits));
        if (index + 1) % 512 == 0 {
            progress(index + 1);
        }
    }
    progress(samples.len());
    Ok(out)
}

/// Samples per chunk of [`run_parallel`]: each chunk starts its limit search unseeded, which costs about one
/// extra search per chunk.
pub const CHUNK_SAMPLES: usize = 512;

/// [`run`] over chunks of `chunk_samples` (e.g. [`CHUNK_SAMPLES`]) on the rayon thread pool. The outputs are those of [`run`] bit
/// for bit: the model's answer does not depend on the seed (MODEL.md section 5), only its cost does.
/// `progress` is called with the samples done by each finished chunk; an error names the earliest
/// refused sample.
#[cfg(feature = "parallel")]
pub fn run_parallel(
    ac: &Aircraft,
    cfg: &Config,
    samples: &[Sample],
    with_limits: bool,
    chunk_samples: usize,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Vec<StepOutput>, SampleError> {
    use rayon::prelude::*;
    let chunk_samples = chunk_samples.max(1);
    let chunks: Vec<Result<Vec<StepOutput>, SampleError>> = samples
        .par_chunks(chunk_samples)
        .enumerate()
        .map(|(i, chunk)| {
            let r = run(ac, cfg, chunk, with_limits, |_| {})
                .map_err(|e| SampleError { index: e.index + i * chunk_samples, error: e.error });
            progress(chunk.len());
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
pub fn summarize(outputs: &[StepOutput]) -> Summary {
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
        if o.slide_active && s.first_slide_s.is_none() {
            s.first_slide_s = Some(o.time_s);
        }
        if o.liftoff_active && s.first_liftoff_s.is_none() {
            s.first_liftoff_s = Some(o.time_s);
        }
        if o.slide_active && !was_sliding {
            s.slide_events += 1;
        }
        if o.liftoff_active && !was_lifted {
            s.liftoff_events += 1;
        }
        (was_sliding, was_lifted) = (o.slide_active, o.liftoff_active);
        if o.status != Status::Secure {
            let before = if i > 0 { o.time_s - outputs[i - 1].time_s } else { 0.0 };
            let after = if i + 1 < n { outputs[i + 1].time_s - o.time_s } else { 0.0 };
            s.time_at_risk_s += 0.5 * (before + after);
        }
        if o.slide_margin < s.min_slide_margin {
            (s.min_slide_margin, s.min_slide_margin_time_s) = (o.slide_margin, o.time_s);
        }
        if o.liftoff_margin < s.min_liftoff_margin {
            (s.min_liftoff_margin, s.min_liftoff_margin_time_s) = (o.liftoff_margin, o.time_s);
        }
        s.max_abs_roll_rad = s.max_abs_roll_rad.max(o.ship_roll_rad.abs());
    }
    if duration_s > 0.0 {
        s.risk_fraction = s.time_at_risk_s / duration_s;
        s.slide_events_per_hour = s.slide_events as f64 * 3600.0 / duration_s;
        s.liftoff_events_per_hour = s.liftoff_events as f64 * 3600.0 / duration_s;
    }
    s
}

/// Intervals `[start, end]` (sample times) over which `flag` holds, for plots and reports.
pub fn intervals(outputs: &[StepOutput], flag: impl Fn(&StepOutput) -> bool) -> Vec<(f64, f64)> {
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
