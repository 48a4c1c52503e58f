//! The browser entry point: the same app, on the page's `omnimod_canvas`.

use eframe::wasm_bindgen::JsCast as _;

use crate::app::OmnimodApp;
use crate::io::scorm;
use crate::platform::lms::Lms;
use crate::platform::widget_map::WidgetMap;

const CANVAS_ID: &str = "omnimod_canvas";

pub fn start() {
    // Without a logger the error below (a page without the canvas) would vanish.
    // An error here only means a logger is already installed.
    eframe::WebLogger::init(log::LevelFilter::Info).ok();
    wasm_bindgen_futures::spawn_local(async {
        let Some(canvas) = find_canvas() else {
            log::error!("omnimod: this page has no <canvas id=\"{CANVAS_ID}\">");
            return;
        };
        // A shared link carries its scenario or exercise in the fragment; read it once, as data.
        let link = web_sys::window().and_then(|w| w.location().hash().ok());
        // A teacher's link names built-in exercises in the query: `?exercises=id,id`.
        let query = web_sys::window().and_then(|w| w.location().search().ok());
        // The browser test's measurement of the contact model in wasm (BENCHMARKS.md).
        let bench = (link.as_deref() == Some("#bench-contact")).then(|| {
            let now = || js_sys::Date::now() / 1000.0;
            crate::platform::bench::SIZES
                .iter()
                .filter_map(|&n| crate::platform::bench::contact_speed(n, 0.5, now))
                .collect::<Vec<_>>()
        });
        let started = eframe::WebRunner::new()
            .start(
                canvas,
                eframe::WebOptions::default(),
                Box::new(move |cc| {
                    // The browser test asks for the map of the controls with `?e2e`.
                    let widgets = query.as_deref().is_some_and(wants_widget_map).then(|| {
                        let map = WidgetMap::default();
                        map.install(&cc.egui_ctx);
                        map
                    });
                    let mut app = OmnimodApp::new(cc, None, link.as_deref());
                    app.use_clock(crate::platform::clock::now);
                    if let Some(query) = &query {
                        app.open_exercises_query(query);
                    }
                    app.contact_bench = bench;
                    // The package's launch page asks for an LMS; without one found the
                    // page is as it always is.
                    let lms = query
                        .as_deref()
                        .filter(|q| scorm::wanted(q))
                        .and_then(|q| Lms::connect(app.lms_set(q)));
                    if let Some(lms) = &lms {
                        let name = lms.get("cmi.core.student_name");
                        let suspend = lms.get("cmi.suspend_data");
                        app.lms_start(name.as_deref(), suspend.as_deref());
                    }
                    Ok(Box::new(Published { app, widgets, lms }))
                }),
            )
            .await;
        if let Err(err) = started {
            log::error!("omnimod: the app failed to start: {err:?}");
        }
    });
}

fn find_canvas() -> Option<web_sys::HtmlCanvasElement> {
    let document = web_sys::window()?.document()?;
    document.get_element_by_id(CANVAS_ID)?.dyn_into().ok()
}

fn wants_widget_map(query: &str) -> bool {
    query
        .trim_start_matches('?')
        .split('&')
        .any(|pair| pair == "e2e" || pair.starts_with("e2e="))
}

/// The app, writing its summary (and, for the browser test, its controls' map) into the
/// page after every frame, and reporting to the LMS that launched it.
struct Published {
    app: OmnimodApp,
    widgets: Option<WidgetMap>,
    lms: Option<Lms>,
}

impl eframe::App for Published {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        self.app.ui(ui, frame);
        if let Some(lms) = &mut self.lms {
            // Progress changes only when a check is counted (or an answer shown): the
            // report then differs from the last and goes to the LMS, with a commit.
            lms.report(self.app.lms_report(&lms.set));
        }
        publish("data-state", &self.app.summary());
        if let Some(map) = &self.widgets {
            // The previous frame's: this frame's map is made after the frame ends.
            publish("data-widgets", &map.latest());
        }
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        self.app.save(storage);
    }
}

/// Writes a read-only attribute of the canvas for the browser test. Nothing reads it
/// back into the app.
fn publish(attribute: &str, value: &str) {
    if let Some(canvas) = find_canvas() {
        // A page that removed the canvas simply has no summary.
        canvas.set_attribute(attribute, value).ok();
    }
}
