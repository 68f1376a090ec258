//! What every face does at the C boundary before a reference is formed from an importer's pointer, the same
//! for FMI 2.0 and 3.0: the liveness marker read through the raw pointer, the importer's arrays as slices
//! (NULL refused for a non-zero count), C strings, and a caught panic's text. A face passes its standard's
//! names for the array arguments ([`ArrayNames`]) so that a refusal names what the importer passed.

use std::ffi::{CStr, c_char, c_void};

/// The names of the value-reference array, its count and the value array in a face's get and set
/// functions: FMI 2.0's `vr`, `nvr`, `value`; FMI 3.0's `valueReferences`, `nValueReferences`, `values`.
#[derive(Debug, Clone, Copy)]
pub struct ArrayNames {
    pub refs: &'static str,
    pub count: &'static str,
    pub values: &'static str,
}

/// The liveness marker a pointer the importer passed points to, read through the raw pointer (no
/// reference is formed until the marker is known to be this model's): the first 8 bytes of a live
/// instance or FMU state.
///
/// # Safety
/// `p` is non-NULL and, by the FMI contract, points to an object this FMU made (which begins with its
/// marker); a foreign pointer is refused, where possible, before anything else of it is read.
pub unsafe fn marker(p: *const c_void) -> u64 {
    // SAFETY: see above; read unaligned, since a foreign pointer need not be aligned.
    unsafe { std::ptr::read_unaligned(p as *const u64) }
}

/// The message of a caught panic.
pub fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// A C string the importer passed (`None` for NULL); invalid UTF-8 replaced.
pub(crate) fn text(p: *const c_char) -> Option<String> {
    // SAFETY: a non-NULL string argument is a NUL-terminated C string (FMI contract).
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

/// The importer's (value references, values) arrays as slices, refusing NULL arrays with a non-zero count
/// and a count no array can have, in the face's words.
///
/// # Safety
/// Non-NULL pointers must point to at least `n` elements (the FMI contract).
pub unsafe fn arrays<'a, A, B>(
    names: ArrayNames,
    vr: *const A,
    n: usize,
    values: *const B,
) -> Result<(&'a [A], &'a [B]), String> {
    if n == 0 {
        return Ok((&[], &[]));
    }
    let ArrayNames { refs, count, values: vals } = names;
    if vr.is_null() {
        return Err(format!("{refs}[] is NULL but {count} = {n}"));
    }
    if values.is_null() {
        return Err(format!("{vals}[] is NULL but {count} = {n}"));
    }
    if n > (isize::MAX as usize) / std::mem::size_of::<B>().max(std::mem::size_of::<A>()).max(1) {
        return Err(format!("{count} = {n} is not a possible array length"));
    }
    // SAFETY: checked non-NULL and length-representable; the importer guarantees n elements.
    Ok(unsafe { (std::slice::from_raw_parts(vr, n), std::slice::from_raw_parts(values, n)) })
}

/// # Safety
/// As [`arrays`], with `values` writable.
pub unsafe fn arrays_mut<'a, A, B>(
    names: ArrayNames,
    vr: *const A,
    n: usize,
    values: *mut B,
) -> Result<(&'a [A], &'a mut [B]), String> {
    // SAFETY: same checks; the importer guarantees n writable elements.
    let (v, _) = unsafe { arrays(names, vr, n, values as *const B)? };
    if n == 0 {
        return Ok((v, &mut []));
    }
    Ok((v, unsafe { std::slice::from_raw_parts_mut(values, n) }))
}
