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
        let started = eframe::WebRunner::new()
            .start(
                canvas,
                eframe::WebOptions::default(),
                Box::new(|cc| Ok(Box::new(OmnimodApp::new(cc, None)))),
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
