//! Logging through the importer's `fmi2CallbackLogger`, with the model description's log categories.
//!
//! The logger is a variadic C function: every message is passed as the argument of a constant `"%s"`
//! format, so a `%` in a variable name or a path can never be read as a conversion.
//!
//! Which messages are sent: those that explain a non-OK status (`logStatusError`,
//! `logStatusWarning`) always, whatever the debug-logging settings; `logEvents` when logging is on
//! (fmi2Instantiate's loggingOn, or fmi2SetDebugLogging); `logCalls` (every call, verbose) only
//! when named in fmi2SetDebugLogging.

use std::ffi::{CString, c_char};

use crate::fmi::fmi2::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Error, fmi2Status, fmi2Warning};
use crate::models::helideck::fmu::variables::{LOG_CATEGORIES, category};

/// The importer's logger and what it wants to hear.
pub struct Logger {
    callback: Option<fmi2CallbackLogger>,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    enabled: [bool; LOG_CATEGORIES.len()],
}

/// Result of fmi2SetDebugLogging: names that are not declared categories.
pub struct UnknownCategories(pub Vec<String>);

impl Logger {
    pub fn new(
        callback: Option<fmi2CallbackLogger>,
        environment: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Logger {
        let mut l = Logger {
            callback,
            environment,
            instance_name: c_text(instance_name),
            enabled: [false; LOG_CATEGORIES.len()],
        };
        l.reset(logging_on);
        l
    }

    /// The categories as fmi2Instantiate left them.
    pub fn reset(&mut self, logging_on: bool) {
        for (i, e) in self.enabled.iter_mut().enumerate() {
            *e = match i {
                category::LOG_STATUS_ERROR | category::LOG_STATUS_WARNING => true,
                category::LOG_CALLS => false,
                _ => logging_on,
            };
        }
    }

    /// fmi2SetDebugLogging: with no categories, switch every debug category (all but logCalls, which
    /// is only switched by name); with names, switch those. Status messages cannot be switched off.
    pub fn set(&mut self, on: bool, names: &[&str]) -> Result<(), UnknownCategories> {
        let is_status = |i: usize| i == category::LOG_STATUS_ERROR || i == category::LOG_STATUS_WARNING;
        if names.is_empty() {
            for (i, e) in self.enabled.iter_mut().enumerate() {
                if i != category::LOG_CALLS && !is_status(i) {
                    *e = on;
                }
            }
            return Ok(());
        }
        let mut unknown = Vec::new();
        for name in names {
            match LOG_CATEGORIES.iter().position(|(n, _)| n == name) {
                Some(i) if is_status(i) => {}
                Some(i) => self.enabled[i] = on,
                None => unknown.push(name.to_string()),
            }
        }
        if unknown.is_empty() { Ok(()) } else { Err(UnknownCategories(unknown)) }
    }

    pub fn enabled(&self, category: usize) -> bool {
        self.callback.is_some() && self.enabled.get(category).copied().unwrap_or(false)
    }

    /// Sends one message if its category is enabled.
    pub fn log(&self, status: fmi2Status, category: usize, message: &str) {
        if !self.enabled(category) {
            return;
        }
        let Some(callback) = self.callback else { return };
        let name = LOG_CATEGORIES[category].0;
        let category = c_text(name);
        let message = c_text(message);
        // SAFETY: the importer gave this function for exactly this use; every pointer is a valid
        // NUL-terminated string that lives across the call, and "%s" consumes exactly one of them.
        unsafe {
            callback(
                self.environment,
                self.instance_name.as_ptr(),
                status,
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }

    pub fn error(&self, message: &str) {
        self.log(fmi2Error, category::LOG_STATUS_ERROR, message);
    }

    pub fn warning(&self, message: &str) {
        self.log(fmi2Warning, category::LOG_STATUS_WARNING, message);
    }

    pub fn event(&self, message: &str) {
        self.log(crate::fmi::fmi2::types::fmi2OK, category::LOG_EVENTS, message);
    }

    pub fn calls_enabled(&self) -> bool {
        self.enabled(category::LOG_CALLS)
    }

    pub fn call(&self, message: &str) {
        self.log(crate::fmi::fmi2::types::fmi2OK, category::LOG_CALLS, message);
    }
}

/// A C string of any text: interior NULs (which C would read as the end) become U+FFFD.
pub fn c_text(s: &str) -> CString {
    CString::new(s).unwrap_or_else(|_| CString::new(s.replace('\0', "\u{fffd}")).expect("no NUL left"))
}

/// Sends a message through a logger that belongs to no instance yet (fmi2Instantiate refusing).
pub(crate) fn log_without_instance(
    callback: Option<fmi2CallbackLogger>,
    environment: fmi2ComponentEnvironment,
    instance_name: *const c_char,
    message: &str,
) {
    let Some(callback) = callback else { return };
    let category = c_text(LOG_CATEGORIES[category::LOG_STATUS_ERROR].0);
    let message = c_text(message);
    let fallback = c"";
    let name = if instance_name.is_null() { fallback.as_ptr() } else { instance_name };
    // SAFETY: as in Logger::log; `instance_name` is the importer's own string or a static empty one.
    unsafe { callback(environment, name, fmi2Error, category.as_ptr(), c"%s".as_ptr(), message.as_ptr()) }
}
