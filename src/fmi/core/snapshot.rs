//! FMU states (fmi2GetFMUstate / fmi2SetFMUstate) and their serialized form, the same framing for every
//! model over the layer.
//!
//! A state is a copy of the instance's [`Core`], the model's memory and the digest of the resources it
//! was computed with. A model's values are fixed-size arrays (helideck's sized for 8 gears and 8
//! lashings), so every state of a model has the same length; the GUID in the header is the instance's
//! (helideck's follows the aircraft file). Its bytes (fmi2SerializeFMUstate) are a versioned,
//! self-checking little-endian record that a fresh instance of the same FMU restores bit for bit:
//!
//! | offset | size | field |
//! |---|---|---|
//! | 0 | 8 | the model's magic (helideck `HDKSTATE`, shipmotion `SHMSTATE`) |
//! | 8 | 4 | the model's format version (u32) |
//! | 12 | 36 | the FMU's GUID (ASCII) |
//! | 48 | 4 | the face's tag: `FMI2` (fmi2SerializeFMUstate), `FMI3` (fmi3SerializeFMUState) |
//! | 52 | 4 | payload length (u32) |
//! | 56 | n | payload: call state, flags, times, last step, the model's memory (helideck: angle history, limit seed, the dynamic mode's motion), resource digest, value counts, values |
//! | 56 + n | 8 | FNV-1a 64 of every byte before it |
//!
//! Bytes that are truncated, padded, corrupted, of another format version or of another FMU are
//! refused with the reason; values that pass the checksum are still validated like set values, so
//! no byte string can bring a NaN or an out-of-range parameter into an instance. A state serialized
//! through one FMI version's face is refused by another's ([`face_refusal`]): the call states and the
//! standards' rules differ (FMI 3.0's Event Mode has no FMI 2.0 twin), so neither face restores the other's.

use super::instance::{Core, fnv1a};
use super::model::{FmiModel, ValueArrays};
use super::state::{CallState, Words};
use super::variable::VarType;

/// Bytes before the payload: magic, format version, GUID, face tag, payload length.
pub const HEADER: usize = 8 + 4 + 36 + 4 + 4;
/// The layer's part of the payload before the model's memory: call state, dirty flag, start time, time,
/// last step (flag, t, h).
const CORE_BYTES: usize = 1 + 1 + 8 + 8 + (1 + 8 + 8);

/// Payload length of model `M`'s states: the layer's part, the model's memory, the resource digest, the
/// three value counts and the values.
pub const fn payload<M: FmiModel>(counts: [usize; 3]) -> usize {
    CORE_BYTES + M::MEMORY_BYTES + 8 + 3 * 2 + counts[0] * 8 + counts[1] * 4 + counts[2]
}

/// What an `fmi2FMUstate` points to. `repr(C)` with the marker first: checking a foreign pointer reads
/// its first 8 bytes only, whatever the size of the values.
#[repr(C)]
pub struct Snapshot<M: FmiModel> {
    pub magic: u64,
    pub core: Core<M::Values>,
    /// The model's memory (for helideck: angle history, limit seed).
    pub memory: M::Memory,
    pub digest: u64,
    /// The tag of the face that made it ([`Words::state_tag`]; zeros for a state no face made).
    pub tag: [u8; 4],
}

// By hand: a derive would ask the model type itself to be Debug / PartialEq / Clone.
impl<M: FmiModel> std::fmt::Debug for Snapshot<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Snapshot")
            .field("core", &self.core)
            .field("memory", &self.memory)
            .field("digest", &self.digest)
            .field("tag", &self.tag)
            .finish()
    }
}

impl<M: FmiModel> PartialEq for Snapshot<M> {
    fn eq(&self, other: &Snapshot<M>) -> bool {
        self.magic == other.magic
            && self.core == other.core
            && self.memory == other.memory
            && self.digest == other.digest
            && self.tag == other.tag
    }
}

/// The value counts of model `M`'s states (the lengths of its arrays).
fn counts<M: FmiModel>() -> [usize; 3] {
    let v = M::Values::zeroed();
    [v.real().len(), v.integer().len(), v.boolean().len()]
}

/// Length of every serialized state of model `M`.
pub fn serialized_size<M: FmiModel>() -> usize {
    HEADER + payload::<M>(counts::<M>()) + 8
}

impl<M: FmiModel> Snapshot<M> {
    /// A state no face made (tests): its tag is zeros.
    pub fn new(core: Core<M::Values>, memory: M::Memory, digest: u64) -> Snapshot<M> {
        Snapshot { magic: M::SNAPSHOT_MAGIC, core, memory, digest, tag: [0; 4] }
    }

    /// A state made through the face whose words are `words` (tagged with its [`Words::state_tag`]).
    pub fn of_face(core: Core<M::Values>, memory: M::Memory, digest: u64, words: &Words) -> Snapshot<M> {
        Snapshot { tag: words.state_tag, ..Snapshot::new(core, memory, digest) }
    }

    pub fn is_live(&self) -> bool {
        self.magic == M::SNAPSHOT_MAGIC
    }

    /// The bytes of this state of the FMU whose GUID is `guid` (36 ASCII characters).
    pub fn serialize(&self, guid: &str) -> Vec<u8> {
        let size = serialized_size::<M>();
        let mut b = Vec::with_capacity(size);
        b.extend_from_slice(&M::STATE_MAGIC);
        b.extend_from_slice(&M::STATE_VERSION.to_le_bytes());
        let mut g = [b' '; 36];
        for (d, s) in g.iter_mut().zip(guid.bytes()) {
            *d = s;
        }
        b.extend_from_slice(&g);
        b.extend_from_slice(&self.tag);
        b.extend_from_slice(&(payload::<M>(counts::<M>()) as u32).to_le_bytes());
        let c = &self.core;
        b.push(c.state.code());
        b.push(u8::from(c.dirty));
        put_f64(&mut b, c.start_time);
        put_f64(&mut b, c.time);
        let (t, h) = c.last_step.unwrap_or((0.0, 0.0));
        b.push(u8::from(c.last_step.is_some()));
        put_f64(&mut b, t);
        put_f64(&mut b, h);
        let before = b.len();
        M::write_memory(&self.memory, &mut b);
        debug_assert_eq!(b.len() - before, M::MEMORY_BYTES);
        b.extend_from_slice(&self.digest.to_le_bytes());
        let v = &c.values;
        for n in [v.real().len(), v.integer().len(), v.boolean().len()] {
            b.extend_from_slice(&(n as u16).to_le_bytes());
        }
        for x in v.real() {
            put_f64(&mut b, *x);
        }
        for x in v.integer() {
            b.extend_from_slice(&x.to_le_bytes());
        }
        for x in v.boolean() {
            b.push(u8::from(*x));
        }
        let sum = fnv1a(&b);
        b.extend_from_slice(&sum.to_le_bytes());
        debug_assert_eq!(b.len(), size);
        b
    }

    /// Reads serialized bytes for an instance of `model`; the error says what is wrong with them.
    pub fn deserialize(bytes: &[u8], model: &M) -> Result<Snapshot<M>, String> {
        let magic = String::from_utf8_lossy(&M::STATE_MAGIC).into_owned();
        if bytes.len() < HEADER + 8 || bytes[..8] != M::STATE_MAGIC {
            return Err(format!("the {} bytes are not a {} FMU state (no {magic} header)", bytes.len(), M::IDENTIFIER));
        }
        let mut r = Reader { b: bytes, at: 8 };
        let version = r.u32()?;
        if version != M::STATE_VERSION {
            let older = if version < M::STATE_VERSION {
                " (an older format, saved by an earlier version of this FMU)"
            } else {
                ""
            };
            return Err(format!(
                "FMU state format version {version}{older}; this FMU reads version {} only",
                M::STATE_VERSION
            ));
        }
        let guid = r.take(36)?;
        if guid != model.guid().as_bytes() {
            return Err(format!(
                "the state belongs to another FMU (guid {}: other {} or another {} version; this FMU is {})",
                String::from_utf8_lossy(guid),
                M::RESOURCE_WORDS.split(" (").next().unwrap_or(M::RESOURCE_WORDS),
                M::IDENTIFIER,
                model.guid()
            ));
        }
        let tag: [u8; 4] = r.take(4)?.try_into().expect("4 bytes");
        let capacity = counts::<M>();
        let (expected_payload, size) = (payload::<M>(capacity), serialized_size::<M>());
        let payload = r.u32()? as usize;
        if payload != expected_payload || bytes.len() != size {
            return Err(format!(
                "the state is {} bytes with a payload of {payload}; a state of this FMU is {size} bytes with {expected_payload} (truncated or padded)",
                bytes.len()
            ));
        }
        let body = &bytes[..size - 8];
        let stored = u64::from_le_bytes(bytes[size - 8..].try_into().expect("8 bytes"));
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
        let memory = M::read_memory(r.take(M::MEMORY_BYTES)?)?;
        let digest = r.u64()?;
        let counts = [r.u16()? as usize, r.u16()? as usize, r.u16()? as usize];
        if counts != capacity {
            return Err(format!("the state holds {counts:?} Real/Integer/Boolean values; this FMU has {capacity:?}"));
        }
        let mut values = M::Values::zeroed();
        for x in values.real_mut() {
            *x = r.f64()?;
        }
        for x in values.integer_mut() {
            *x = r.u32()? as i32;
        }
        for x in values.boolean_mut() {
            *x = r.flag("Boolean value")?;
        }
        for v in model.variables().iter().filter(|v| v.ty == VarType::Integer) {
            let x = f64::from(values.integer()[v.slot]);
            if v.min.is_some_and(|lo| x < lo) || v.max.is_some_and(|hi| x > hi) {
                return Err(format!("the state holds {} = {x}, outside its declared range", v.name));
            }
        }
        let core = Core { state, values, dirty, start_time, time, last_step: has_step.then_some((t, h)) };
        Ok(Snapshot { tag, ..Snapshot::new(core, memory, digest) })
    }
}

/// Why a face whose words are `words` refuses a state with face tag `tag`, if it does: the state was
/// serialized through another face (named from `faces`, every face of the binary) or none.
pub fn face_refusal(tag: [u8; 4], words: &Words, faces: &[&Words]) -> Option<String> {
    if tag == words.state_tag {
        return None;
    }
    Some(match faces.iter().find(|f| f.state_tag == tag) {
        Some(f) => format!(
            "it was serialized by the {} face ({}); this is {}, whose states are not interchangeable with it",
            f.version, f.serialize_function, words.version
        ),
        None => format!(
            "its face tag {:?} is no FMI face's; this is {} (tag {:?})",
            String::from_utf8_lossy(&tag),
            words.version,
            String::from_utf8_lossy(&words.state_tag)
        ),
    })
}

fn put_f64(b: &mut Vec<u8>, x: f64) {
    b.extend_from_slice(&x.to_bits().to_le_bytes());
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
