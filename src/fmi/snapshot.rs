//! FMU states (fmi2GetFMUstate / fmi2SetFMUstate) and their serialized form.
//!
//! A state is a copy of the instance's [`Core`] plus the digest of the aircraft file it was computed
//! with. Every aircraft's values fit the same arrays (sized for 8 gears and 8 lashings), so every state
//! has the same length; the GUID in the header is the instance's, which follows the aircraft file. Its bytes (fmi2SerializeFMUstate) are a versioned, self-checking little-endian record that a
//! fresh instance of the same FMU restores bit for bit:
//!
//! | offset | size | field |
//! |---|---|---|
//! | 0 | 8 | magic `HDKSTATE` |
//! | 8 | 4 | format version (u32, [`FORMAT_VERSION`]) |
//! | 12 | 36 | the FMU's GUID (ASCII; per aircraft file) |
//! | 48 | 4 | payload length (u32) |
//! | 52 | n | payload: call state, flags, times, angle history, limit seed, aircraft digest, value counts, values |
//! | 52 + n | 8 | FNV-1a 64 of every byte before it |
//!
//! Format version 3 adds the dynamic mode's state (MODEL.md section 9: position, velocity, attitude,
//! angular velocity, tyre patches, contact, slip and break flags, energy bookkeeping, last forces) after the
//! limit seed; version 2 (per-aircraft tables: value arrays of [`REAL_CAPACITY`], [`INTEGER_CAPACITY`] and
//! [`BOOLEAN_CAPACITY`]) had none, version 1 held the default table's counts only. Older versions are
//! refused with their number.
//!
//! Bytes that are truncated, padded, corrupted, of another format version or of another FMU are
//! refused with the reason; values that pass the checksum are still validated like set values, so
//! no byte string can bring a NaN or an out-of-range parameter into an instance.

use crate::model::{AngleHistory, DynamicState, LimitSeed, MAX_GEAR, MAX_LASHING, StepMemory};
use nalgebra::{Quaternion, UnitQuaternion, Vector2, Vector3};

use super::calls::CallState;
use super::instance::{Core, fnv1a};
use super::table::Table;
use super::variables::{BOOLEAN_CAPACITY, INTEGER_CAPACITY, REAL_CAPACITY, Values, VarType};

pub const MAGIC: [u8; 8] = *b"HDKSTATE";
pub const FORMAT_VERSION: u32 = 3;
/// Bytes of a serialized [`DynamicState`].
const DYNAMIC: usize = 2
    + 8
    + 3 * 8
    + 3 * 8
    + 4 * 8
    + 3 * 8
    + MAX_GEAR * 2 * 8
    + 3 * 2
    + 2
    + 2 * 8
    + 3 * 8
    + MAX_GEAR * 3 * 8
    + MAX_LASHING * 8
    + 8;
const HEADER: usize = 8 + 4 + 36 + 4;
const PAYLOAD: usize = 1
    + 1
    + 8
    + 8
    + (1 + 8 + 8)
    + (4 + 5 * 8)
    + 4 * (1 + 4)
    + DYNAMIC
    + 8
    + 3 * 2
    + REAL_CAPACITY * 8
    + INTEGER_CAPACITY * 4
    + BOOLEAN_CAPACITY;
/// Length of every serialized state of this FMU version.
pub const SERIALIZED_SIZE: usize = HEADER + PAYLOAD + 8;

/// Marks a live snapshot allocated by this FMU.
pub const SNAPSHOT_MAGIC: u64 = 0x6864_6b5f_7374_6174;

/// What an `fmi2FMUstate` points to. `repr(C)` with the marker first: checking a foreign pointer reads
/// its first 8 bytes only, whatever the size of the values (sized for 8 gears and 8 lashings).
#[derive(Debug, Clone, PartialEq)]
#[repr(C)]
pub struct Snapshot {
    pub magic: u64,
    pub core: Core,
    /// The stepping core's memory (angle history, limit seed).
    pub memory: StepMemory,
    pub aircraft_digest: u64,
}

impl Snapshot {
    pub fn new(core: Core, memory: StepMemory, aircraft_digest: u64) -> Snapshot {
        Snapshot { magic: SNAPSHOT_MAGIC, core, memory, aircraft_digest }
    }

    pub fn is_live(&self) -> bool {
        self.magic == SNAPSHOT_MAGIC
    }

    /// The bytes of this state of the FMU whose GUID is `guid` (36 ASCII characters).
    pub fn serialize(&self, guid: &str) -> Vec<u8> {
        let mut b = Vec::with_capacity(SERIALIZED_SIZE);
        b.extend_from_slice(&MAGIC);
        b.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        let mut g = [b' '; 36];
        for (d, s) in g.iter_mut().zip(guid.bytes()) {
            *d = s;
        }
        b.extend_from_slice(&g);
        b.extend_from_slice(&(PAYLOAD as u32).to_le_bytes());
        let c = &self.core;
        b.push(c.state.code());
        b.push(u8::from(c.dirty));
        put_f64(&mut b, c.start_time);
        put_f64(&mut b, c.time);
        let (t, h) = c.last_step.unwrap_or((0.0, 0.0));
        b.push(u8::from(c.last_step.is_some()));
        put_f64(&mut b, t);
        put_f64(&mut b, h);
        let hist = &self.memory.history;
        b.extend_from_slice(&hist.steps.to_le_bytes());
        for x in [hist.roll_rad, hist.pitch_rad, hist.roll_rate_radps, hist.pitch_rate_radps, hist.h_prev_s] {
            put_f64(&mut b, x);
        }
        let seed = &self.memory.seed;
        for cell in seed.slide.iter().chain(seed.liftoff.iter()) {
            b.push(u8::from(cell.is_some()));
            b.extend_from_slice(&cell.unwrap_or(0).to_le_bytes());
        }
        put_dynamic(&mut b, &self.memory.dynamic);
        b.extend_from_slice(&self.aircraft_digest.to_le_bytes());
        for n in [REAL_CAPACITY, INTEGER_CAPACITY, BOOLEAN_CAPACITY] {
            b.extend_from_slice(&(n as u16).to_le_bytes());
        }
        for x in c.values.real {
            put_f64(&mut b, x);
        }
        for x in c.values.integer {
            b.extend_from_slice(&x.to_le_bytes());
        }
        for x in c.values.boolean {
            b.push(u8::from(x));
        }
        let sum = fnv1a(&b);
        b.extend_from_slice(&sum.to_le_bytes());
        debug_assert_eq!(b.len(), SERIALIZED_SIZE);
        b
    }

    /// Reads serialized bytes for the instance whose variables are `table`; the error says what is wrong
    /// with them.
    pub fn deserialize(bytes: &[u8], table: &Table) -> Result<Snapshot, String> {
        if bytes.len() < HEADER + 8 || bytes[..8] != MAGIC {
            return Err(format!("the {} bytes are not a helideck FMU state (no HDKSTATE header)", bytes.len()));
        }
        let mut r = Reader { b: bytes, at: 8 };
        let version = r.u32()?;
        if version != FORMAT_VERSION {
            let why =
                if version < FORMAT_VERSION { " (saved before the dynamic mode's state was part of it)" } else { "" };
            return Err(format!(
                "FMU state format version {version}{why}; this FMU reads version {FORMAT_VERSION} only"
            ));
        }
        let guid = r.take(36)?;
        if guid != table.guid.as_bytes() {
            return Err(format!(
                "the state belongs to another FMU (guid {}: other aircraft data or another helideck version; this FMU is {})",
                String::from_utf8_lossy(guid),
                table.guid
            ));
        }
        let payload = r.u32()? as usize;
        if payload != PAYLOAD || bytes.len() != SERIALIZED_SIZE {
            return Err(format!(
                "the state is {} bytes with a payload of {payload}; a state of this FMU is {SERIALIZED_SIZE} bytes with {PAYLOAD} (truncated or padded)",
                bytes.len()
            ));
        }
        let body = &bytes[..SERIALIZED_SIZE - 8];
        let stored = u64::from_le_bytes(bytes[SERIALIZED_SIZE - 8..].try_into().expect("8 bytes"));
        if fnv1a(body) != stored {
            return Err("the state's checksum does not match its bytes (corrupted)".into());
        }
        let state_code = r.u8()?;
        let state =
            CallState::from_code(state_code).ok_or_else(|| format!("call state code {state_code} is unknown"))?;
        let dirty = r.flag("dirty")?;
        let start_time = r.f64()?;
        let time = r.f64()?;
        let has_step = r.flag("last step")?;
        let (t, h) = (r.f64()?, r.f64()?);
        let history = AngleHistory {
            steps: r.u32()?,
            roll_rad: r.f64()?,
            pitch_rad: r.f64()?,
            roll_rate_radps: r.f64()?,
            pitch_rate_radps: r.f64()?,
            h_prev_s: r.f64()?,
        };
        let mut cells = [None; 4];
        for cell in &mut cells {
            let some = r.flag("seed")?;
            let k = r.u32()?;
            *cell = some.then_some(k);
        }
        let seed = LimitSeed { slide: [cells[0], cells[1]], liftoff: [cells[2], cells[3]] };
        let dynamic = read_dynamic(&mut r)?;
        let aircraft_digest = r.u64()?;
        let counts = [r.u16()? as usize, r.u16()? as usize, r.u16()? as usize];
        let capacity = [REAL_CAPACITY, INTEGER_CAPACITY, BOOLEAN_CAPACITY];
        if counts != capacity {
            return Err(format!("the state holds {counts:?} Real/Integer/Boolean values; this FMU has {capacity:?}"));
        }
        let mut values = Values::start();
        for x in &mut values.real {
            *x = r.f64()?;
        }
        for x in &mut values.integer {
            *x = r.u32()? as i32;
        }
        for x in &mut values.boolean {
            *x = r.flag("Boolean value")?;
        }
        for v in table.variables.iter().filter(|v| v.ty == VarType::Integer) {
            let x = f64::from(values.integer[v.slot]);
            if v.min.is_some_and(|lo| x < lo) || v.max.is_some_and(|hi| x > hi) {
                return Err(format!("the state holds {} = {x}, outside its declared range", v.name));
            }
        }
        let core = Core { state, values, dirty, start_time, time, last_step: has_step.then_some((t, h)) };
        Ok(Snapshot::new(core, StepMemory { history, seed, dynamic }, aircraft_digest))
    }
}

fn put_f64(b: &mut Vec<u8>, x: f64) {
    b.extend_from_slice(&x.to_bits().to_le_bytes());
}

/// The dynamic mode's state, [`DYNAMIC`] bytes.
fn put_dynamic(b: &mut Vec<u8>, d: &DynamicState) {
    let start = b.len();
    b.push(u8::from(d.started));
    b.push(u8::from(d.tipped));
    put_f64(b, d.elapsed_s);
    let q = d.attitude.into_inner();
    let vectors = [d.displacement_m, d.velocity_mps];
    for x in vectors.iter().flat_map(|v| v.iter()).chain([q.w, q.i, q.j, q.k].iter()).chain(d.omega_b_radps.iter()) {
        put_f64(b, *x);
    }
    for a in &d.anchor_m {
        put_f64(b, a.x);
        put_f64(b, a.y);
    }
    for m in [d.contact, d.slipping, d.broken] {
        b.extend_from_slice(&m.to_le_bytes());
    }
    b.push(u8::from(d.first_lifted.is_some()));
    b.push(d.first_lifted.unwrap_or(0));
    for x in [d.start_xy_m.x, d.start_xy_m.y, d.broken_peak_ratio, d.damper_work_j, d.tyre_work_j] {
        put_f64(b, x);
    }
    for f in &d.gear_force_n {
        for x in f.iter() {
            put_f64(b, *x);
        }
    }
    for t in &d.tension_n {
        put_f64(b, *t);
    }
    put_f64(b, d.friction_use);
    debug_assert_eq!(b.len() - start, DYNAMIC);
}

/// Reads [`put_dynamic`]'s bytes; refuses a state that is not finite, not a unit attitude, or names a gear
/// past the capacity.
fn read_dynamic(r: &mut Reader<'_>) -> Result<DynamicState, String> {
    let started = r.flag("dynamic started")?;
    let tipped = r.flag("dynamic tipped")?;
    let elapsed_s = r.f64()?;
    let mut v3 = || -> Result<Vector3<f64>, String> { Ok(Vector3::new(r.f64()?, r.f64()?, r.f64()?)) };
    let displacement_m = v3()?;
    let velocity_mps = v3()?;
    let (w, i, j, k) = (r.f64()?, r.f64()?, r.f64()?, r.f64()?);
    let omega_b_radps = Vector3::new(r.f64()?, r.f64()?, r.f64()?);
    let mut anchor_m = [Vector2::zeros(); MAX_GEAR];
    for a in &mut anchor_m {
        *a = Vector2::new(r.f64()?, r.f64()?);
    }
    let (contact, slipping, broken) = (r.u16()?, r.u16()?, r.u16()?);
    let has_lifted = r.flag("dynamic lifted wheel")?;
    let lifted = r.u8()?;
    if usize::from(lifted) >= MAX_GEAR {
        return Err(format!("the state's dynamic mode names gear {lifted}, past the capacity of {MAX_GEAR}"));
    }
    let start_xy_m = Vector2::new(r.f64()?, r.f64()?);
    let (broken_peak_ratio, damper_work_j, tyre_work_j) = (r.f64()?, r.f64()?, r.f64()?);
    let mut gear_force_n = [Vector3::zeros(); MAX_GEAR];
    for f in &mut gear_force_n {
        *f = Vector3::new(r.f64()?, r.f64()?, r.f64()?);
    }
    let mut tension_n = [0.0; MAX_LASHING];
    for t in &mut tension_n {
        *t = r.f64()?;
    }
    let friction_use = r.f64()?;
    let q = Quaternion::new(w, i, j, k);
    let d = DynamicState {
        started,
        tipped,
        elapsed_s,
        displacement_m,
        velocity_mps,
        attitude: UnitQuaternion::new_unchecked(q),
        omega_b_radps,
        anchor_m,
        contact,
        slipping,
        broken,
        first_lifted: has_lifted.then_some(lifted),
        start_xy_m,
        broken_peak_ratio,
        damper_work_j,
        tyre_work_j,
        gear_force_n,
        tension_n,
        friction_use,
    };
    if started && !d.is_finite() {
        return Err("the state's dynamic-mode motion is not finite or its attitude not a unit quaternion".into());
    }
    Ok(d)
}

struct Reader<'a> {
    b: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    fn take(&mut self, n: usize) -> Result<&[u8], String> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.b.len()).ok_or("the state ends early (truncated)")?;
        let s = &self.b[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    fn flag(&mut self, what: &str) -> Result<bool, String> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            x => Err(format!("{what} flag byte {x} is neither 0 nor 1")),
        }
    }
    fn u16(&mut self) -> Result<u16, String> {
        Ok(u16::from_le_bytes(self.take(2)?.try_into().expect("2 bytes")))
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().expect("4 bytes")))
    }
    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().expect("8 bytes")))
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_bits(self.u64()?))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Snapshot {
        let mut core = Core::start(Values::start());
        core.values.real[0] = 0.1234567890123;
        core.time = 12.5;
        core.last_step = Some((12.0, 0.5));
        let mut memory = StepMemory::default();
        memory.seed.slide = [Some(1929), None];
        memory.history.steps = 3;
        memory.dynamic.started = true;
        memory.dynamic.displacement_m = Vector3::new(0.01, -0.2, 0.003);
        memory.dynamic.attitude = UnitQuaternion::from_scaled_axis(Vector3::new(0.05, -0.01, 0.002));
        memory.dynamic.anchor_m[2] = Vector2::new(-4.07, 0.001);
        memory.dynamic.first_lifted = Some(1);
        memory.dynamic.gear_force_n[0].z = 12345.678;
        Snapshot::new(core, memory, 0xdead_beef)
    }

    #[test]
    fn serialized_state_round_trips_bit_for_bit() {
        let s = sample();
        let t = Table::sh2f();
        let bytes = s.serialize(&t.guid);
        assert_eq!(bytes.len(), SERIALIZED_SIZE);
        assert_eq!(Snapshot::deserialize(&bytes, &t).unwrap(), s);
    }

    #[test]
    fn truncated_padded_corrupted_and_foreign_bytes_are_refused() {
        let t = Table::sh2f();
        let bytes = sample().serialize(&t.guid);
        assert!(Snapshot::deserialize(&bytes[..bytes.len() - 1], &t).unwrap_err().contains("truncated"));
        let mut padded = bytes.clone();
        padded.push(0);
        assert!(Snapshot::deserialize(&padded, &t).is_err());
        let mut flipped = bytes.clone();
        flipped[60] ^= 0x10;
        assert!(Snapshot::deserialize(&flipped, &t).unwrap_err().contains("checksum"));
        let mut version = bytes.clone();
        version[8] = 4;
        assert!(Snapshot::deserialize(&version, &t).unwrap_err().contains("version"));
        let mut guid = bytes.clone();
        guid[12] = if guid[12] == b'0' { b'1' } else { b'0' };
        assert!(Snapshot::deserialize(&guid, &t).unwrap_err().contains("another FMU"));
        assert!(Snapshot::deserialize(b"not a state", &t).is_err());
        assert!(Snapshot::deserialize(&[], &t).is_err());
    }
}
