//! Logging to the importer, over the log categories the model declares (its model description's
//! LogCategories). The core decides what is sent; the face's [`Sink`] sends it through its standard's
//! callback (FMI 2.0: the variadic `fmi2CallbackLogger`, every message the argument of a constant `"%s"`
//! format, so a `%` in a variable name or a path can never be read as a conversion).
//!
//! Which messages are sent: those that explain a non-OK status (`logStatusError`, `logStatusWarning`)
//! always, whatever the debug-logging settings; `logEvents` when logging is on (the instantiation's
//! loggingOn, or the set-debug-logging call); `logCalls` (every call, verbose) only when named there.

use std::ffi::CString;

use super::status::Status;

/// The four categories the core logs in: every model declares them (any others it declares are switched
/// with the debug categories and carry nothing from the core).
pub const STATUS_ERROR: &str = "logStatusError";
pub const STATUS_WARNING: &str = "logStatusWarning";
pub const EVENTS: &str = "logEvents";
pub const CALLS: &str = "logCalls";

/// The most log categories a model may declare.
pub const MAX_CATEGORIES: usize = 16;

/// A model's log categories, `(name, description)` in declaration order.
pub type Categories = &'static [(&'static str, &'static str)];

/// Where a face sends a message: its standard's callback, with the instance's name and environment.
pub trait Sink {
    fn send(&self, status: Status, category: &str, message: &str);
}

/// The importer's logger and what it wants to hear.
pub struct Logger {
    sink: Option<Box<dyn Sink>>,
    categories: Categories,
    enabled: [bool; MAX_CATEGORIES],
    error: usize,
    warning: usize,
    events: usize,
    calls: usize,
}

/// Result of a set-debug-logging call: names that are not declared categories.
pub struct UnknownCategories(pub Vec<String>);

/// The position of a category the core needs among a model's: every model declares the four (a unit test
/// of each model checks it); one missing is a fault of the model, not of the importer.
fn position(categories: Categories, name: &str) -> usize {
    categories.iter().position(|(n, _)| *n == name).unwrap_or(MAX_CATEGORIES)
}

impl Logger {
    /// A logger over `categories` (at most [`MAX_CATEGORIES`]); `sink` is `None` when the importer gave
    /// no callback.
    pub fn new(sink: Option<Box<dyn Sink>>, categories: Categories, logging_on: bool) -> Logger {
        assert!(categories.len() <= MAX_CATEGORIES, "a model declares at most {MAX_CATEGORIES} log categories");
        let mut l = Logger {
            sink,
            categories,
            enabled: [false; MAX_CATEGORIES],
            error: position(categories, STATUS_ERROR),
            warning: position(categories, STATUS_WARNING),
            events: position(categories, EVENTS),
            calls: position(categories, CALLS),
        };
        l.reset(logging_on);
        l
    }

    fn is_status(&self, i: usize) -> bool {
        i == self.error || i == self.warning
    }

    /// The categories as the instantiation left them.
    pub fn reset(&mut self, logging_on: bool) {
        for i in 0..self.categories.len() {
            self.enabled[i] = if self.is_status(i) {
                true
            } else if i == self.calls {
                false
            } else {
                logging_on
            };
        }
    }

    /// Set debug logging: with no categories, switch every debug category (all but logCalls, which is
    /// only switched by name); with names, switch those. Status messages cannot be switched off.
    pub fn set(&mut self, on: bool, names: &[&str]) -> Result<(), UnknownCategories> {
        if names.is_empty() {
            for i in 0..self.categories.len() {
                if i != self.calls && !self.is_status(i) {
                    self.enabled[i] = on;
                }
            }
            return Ok(());
        }
        let mut unknown = Vec::new();
        for name in names {
            match self.categories.iter().position(|(n, _)| n == name) {
                Some(i) if self.is_status(i) => {}
                Some(i) => self.enabled[i] = on,
                None => unknown.push(name.to_string()),
            }
        }
        if unknown.is_empty() { Ok(()) } else { Err(UnknownCategories(unknown)) }
    }

    fn on(&self, category: usize) -> bool {
        self.sink.is_some() && self.enabled.get(category).copied().unwrap_or(false)
    }

    /// Sends one message if its category is enabled.
    fn log(&self, status: Status, category: usize, message: &str) {
        if !self.on(category) {
            return;
        }
        if let (Some(sink), Some((name, _))) = (&self.sink, self.categories.get(category)) {
            sink.send(status, name, message);
        }
    }

    pub fn error(&self, message: &str) {
        self.log(Status::Error, self.error, message);
    }

    pub fn warning(&self, message: &str) {
        self.log(Status::Warning, self.warning, message);
    }

    /// Would an event be sent? (Callers skip formatting an event nobody hears.)
    pub fn events_enabled(&self) -> bool {
        self.on(self.events)
    }

    pub fn event(&self, message: &str) {
        self.log(Status::Ok, self.events, message);
    }

    pub fn calls_enabled(&self) -> bool {
        self.on(self.calls)
    }

    pub fn call(&self, message: &str) {
        self.log(Status::Ok, self.calls, message);
    }
}

/// A C string of any text: interior NULs (which C would read as the end) become U+FFFD.
pub fn c_text(s: &str) -> CString {
    CString::new(s).unwrap_or_else(|_| CString::new(s.replace('\0', "\u{fffd}")).expect("no NUL left"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::RefCell;
    use std::rc::Rc;

    struct Record(Rc<RefCell<Vec<(Status, String, String)>>>);
    impl Sink for Record {
        fn send(&self, status: Status, category: &str, message: &str) {
            self.0.borrow_mut().push((status, category.to_string(), message.to_string()));
        }
    }

    const CATEGORIES: Categories =
        &[(EVENTS, ""), (STATUS_WARNING, ""), (STATUS_ERROR, ""), ("logStatusDiscard", ""), (CALLS, "")];

    #[test]
    fn status_messages_always_events_when_on_calls_only_by_name() {
        let seen = Rc::new(RefCell::new(Vec::new()));
        let mut log = Logger::new(Some(Box::new(Record(seen.clone()))), CATEGORIES, false);
        log.event("e0");
        log.call("c0");
        log.error("x");
        log.warning("w");
        assert_eq!(seen.borrow().len(), 2, "errors and warnings only: {:?}", seen.borrow());
        assert_eq!(seen.borrow()[0], (Status::Error, STATUS_ERROR.to_string(), "x".to_string()));
        log.set(true, &[]).ok();
        log.event("e1");
        log.call("c1");
        assert_eq!(seen.borrow().last().unwrap().2, "e1", "all debug categories but logCalls");
        log.set(true, &[CALLS]).ok();
        log.call("c2");
        assert_eq!(seen.borrow().last().unwrap().2, "c2");
        log.set(false, &[STATUS_ERROR]).ok();
        log.error("y");
        assert_eq!(seen.borrow().last().unwrap().2, "y", "status messages cannot be switched off");
        assert!(log.set(true, &["logNothing"]).is_err());
        log.reset(false);
        log.call("c3");
        assert_eq!(seen.borrow().last().unwrap().2, "y");
    }
}
