//! The page as a SCORM 1.2 SCO: finds the LMS's `API` object as the SCORM run-time
//! environment's discovery algorithm does (up the frames to the top, then the opener),
//! and makes the calls. What to say comes from `io::scorm`; this is only the talking.

use std::cell::Cell;
use std::rc::Rc;

use eframe::wasm_bindgen::closure::Closure;
use eframe::wasm_bindgen::{JsCast as _, JsValue};
use js_sys::{Function, Object, Reflect};

use crate::io::scorm::{self, Report};

/// The SCORM 1.2 reference code gives up after 7 frames; an LMS nests a few at most.
const MAX_FRAMES: usize = 10;

/// A session with the LMS: initialised, finished once when the page goes away.
pub struct Lms {
    api: JsValue,
    /// The exercises the session reports on.
    pub set: Vec<String>,
    /// What was last reported, so an unchanged frame calls nothing.
    sent: Option<Report>,
    finished: Rc<Cell<bool>>,
}

impl std::fmt::Debug for Lms {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Lms")
            .field("set", &self.set)
            .finish_non_exhaustive()
    }
}

impl Lms {
    /// The session, if an LMS's API is found and `LMSInitialize("")` succeeds.
    pub fn connect(set: Vec<String>) -> Option<Self> {
        let window = web_sys::window()?;
        let api = find_api(&window).or_else(|| {
            let opener = window.opener().ok().filter(JsValue::is_object)?;
            find_api(opener.unchecked_ref())
        })?;
        if !succeeded(&call(&api, "LMSInitialize", &[""])?) {
            log::warn!(
                "omnimod: the LMS refused LMSInitialize ({})",
                last_error(&api)
            );
            return None;
        }
        log::info!("omnimod: in an LMS session (SCORM 1.2)");
        let lms = Self {
            api,
            set,
            sent: None,
            finished: Rc::new(Cell::new(false)),
        };
        lms.finish_on_unload(&window, js_sys::Date::now());
        Some(lms)
    }

    /// An element of the LMS's data model, if it has one.
    pub fn get(&self, element: &str) -> Option<String> {
        call(&self.api, "LMSGetValue", &[element])?
            .as_string()
            .filter(|v| !v.is_empty())
    }

    /// Reports `report` and commits it, unless it is what was reported last.
    pub fn report(&mut self, report: Report) {
        if self.finished.get() || self.sent.as_ref() == Some(&report) {
            return;
        }
        for (element, value) in report.values() {
            let ok =
                call(&self.api, "LMSSetValue", &[element, &value]).is_some_and(|v| succeeded(&v));
            if !ok {
                log::warn!(
                    "omnimod: the LMS refused {element} ({})",
                    last_error(&self.api)
                );
            }
        }
        if !call(&self.api, "LMSCommit", &[""]).is_some_and(|v| succeeded(&v)) {
            log::warn!(
                "omnimod: the LMS refused LMSCommit ({})",
                last_error(&self.api)
            );
        }
        self.sent = Some(report);
    }

    /// `LMSFinish("")` once, when the page is hidden for good or left.
    fn finish_on_unload(&self, window: &web_sys::Window, started_ms: f64) {
        let api = self.api.clone();
        let finished = Rc::clone(&self.finished);
        let finish = Closure::<dyn Fn()>::new(move || {
            if finished.replace(true) {
                return;
            }
            let seconds = (js_sys::Date::now() - started_ms) / 1000.0;
            call(
                &api,
                "LMSSetValue",
                &["cmi.core.session_time", &scorm::session_time(seconds)],
            );
            call(&api, "LMSFinish", &[""]);
        });
        for event in ["pagehide", "beforeunload"] {
            if window
                .add_event_listener_with_callback(event, finish.as_ref().unchecked_ref())
                .is_err()
            {
                log::warn!("omnimod: cannot listen for {event}; the LMS session may stay open");
            }
        }
        // The listeners live as long as the page.
        finish.forget();
    }
}

/// `window.API`, or its parent's, and so on up to the top.
fn find_api(start: &web_sys::Window) -> Option<JsValue> {
    let mut window = start.clone();
    for _ in 0..MAX_FRAMES {
        // Another origin's frame throws on reading: no API there.
        if let Ok(api) = Reflect::get(&window, &JsValue::from_str("API"))
            && api.is_object()
        {
            return Some(api);
        }
        let parent = window.parent().ok().flatten()?;
        if Object::is(&parent, &window) {
            return None;
        }
        window = parent;
    }
    None
}

/// Calls the API's method `name` with string arguments; `None` if it has none or it threw.
fn call(api: &JsValue, name: &str, args: &[&str]) -> Option<JsValue> {
    let method: Function = Reflect::get(api, &JsValue::from_str(name))
        .ok()?
        .dyn_into()
        .ok()?;
    let args: js_sys::Array = args.iter().map(|a| JsValue::from_str(a)).collect();
    method.apply(api, &args).ok()
}

/// SCORM 1.2 answers "true" or "false" as strings; some APIs give booleans.
fn succeeded(answer: &JsValue) -> bool {
    answer.as_string().as_deref() == Some("true") || answer.as_bool() == Some(true)
}

/// The LMS's last error code and its text, for the log.
fn last_error(api: &JsValue) -> String {
    let code = call(api, "LMSGetLastError", &[])
        .and_then(|v| v.as_string())
        .unwrap_or_default();
    let text = call(api, "LMSGetErrorString", &[&code])
        .and_then(|v| v.as_string())
        .unwrap_or_default();
    format!("error {code}: {text}")
}
