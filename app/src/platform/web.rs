//! The browser entry point: the same app, on the page's `omnimod_canvas`.

use eframe::wasm_bindgen::JsCast as _;

use crate::app::OmnimodApp;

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
                    let mut app = OmnimodApp::new(cc, None, link.as_deref());
                    if let Some(query) = &query {
                        app.open_exercises_query(query);
                    }
                    app.contact_bench = bench;
                    Ok(Box::new(Published(app)))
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

/// The app, writing its summary into the page after every frame.
struct Published(OmnimodApp);

impl eframe::App for Published {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        self.0.ui(ui, frame);
        publish(&self.0.summary());
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        self.0.save(storage);
    }
}

/// Writes the app's read-only summary into the canvas's `data-state` attribute, for the
/// browser test. Nothing reads it back into the app.
fn publish(summary: &str) {
    if let Some(canvas) = find_canvas() {
        // A page that removed the attribute's element simply has no summary.
        canvas.set_attribute("data-state", summary).ok();
    }
}
