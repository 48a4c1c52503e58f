//! The browser's side: a hidden `<input type=file>` to open, a download to save.
//!
//! The browser answers an open later, from its own event loop, so the result is
//! parked in shared state and handed out by the next `show` after it lands.

use std::cell::RefCell;
use std::rc::Rc;

use eframe::wasm_bindgen::closure::Closure;
use eframe::wasm_bindgen::{JsCast as _, JsValue};
use omnimod_sim::limits;
use wasm_bindgen_futures::JsFuture;

use super::{FileEvent, MAX_AT_ONCE, OpenedFile};

/// How long the saved file's object URL is kept: the download must have read
/// it, and it holds the whole file in memory until revoked.
const REVOKE_AFTER_MS: i32 = 60_000;

#[derive(Debug, Default)]
struct Shared {
    /// The finished event, waiting for the next frame.
    done: Option<FileEvent>,
    /// For waking the app when a file arrives while nothing else is happening.
    ctx: Option<egui::Context>,
    /// The picker was opened for several files: they come as one event.
    many: bool,
}

impl Shared {
    fn finish(shared: &Rc<RefCell<Self>>, event: FileEvent) {
        let ctx = {
            let mut shared = shared.borrow_mut();
            shared.done = Some(event);
            shared.ctx.clone()
        };
        if let Some(ctx) = ctx {
            ctx.request_repaint();
        }
    }
}

/// One input for the page's lifetime: a fresh one per open would leave one
/// behind every time the user cancels (no event says so everywhere).
struct Picker {
    input: web_sys::HtmlInputElement,
    /// Kept alive while the input may still fire; JS holds only a reference.
    _on_change: Closure<dyn FnMut()>,
}

impl std::fmt::Debug for Picker {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Picker").finish_non_exhaustive()
    }
}

#[derive(Debug, Default)]
pub struct Web {
    shared: Rc<RefCell<Shared>>,
    picker: Option<Picker>,
}

impl Web {
    /// `title` has no place in the browser's own picker.
    pub fn open(&mut self, _title: &str, extension: &str) {
        self.shared.borrow_mut().many = false;
        if let Err(message) = self.pick(extension) {
            Shared::finish(&self.shared, FileEvent::Failed(message));
        }
    }

    /// As `open`, with the picker letting several files be chosen.
    pub fn open_many(&mut self, _title: &str, extension: &str) {
        self.shared.borrow_mut().many = true;
        if let Err(message) = self.pick(extension) {
            Shared::finish(&self.shared, FileEvent::Failed(message));
        }
    }

    #[expect(
        clippy::needless_pass_by_value,
        reason = "the desktop's signature, which keeps the bytes until OK"
    )]
    pub fn save(&mut self, suggested_name: &str, bytes: Vec<u8>, mime: &str) {
        let event = match download(suggested_name, &bytes, mime) {
            Ok(()) => FileEvent::Saved {
                name: suggested_name.to_owned(),
            },
            Err(e) => FileEvent::Failed(format!(
                "the browser refused to save {suggested_name}: {}",
                describe(&e)
            )),
        };
        Shared::finish(&self.shared, event);
    }

    pub fn show(&mut self, ctx: &egui::Context) -> Option<FileEvent> {
        let mut shared = self.shared.borrow_mut();
        if shared.ctx.is_none() {
            shared.ctx = Some(ctx.clone());
        }
        shared.done.take()
    }

    /// The browser's picker is its own window; egui draws nothing meanwhile.
    #[expect(clippy::unused_self, reason = "the desktop's has a dialog to report")]
    pub fn is_open(&self) -> bool {
        false
    }

    fn pick(&mut self, extension: &str) -> Result<(), String> {
        if self.picker.is_none() {
            self.picker = Some(Picker::new(&self.shared).map_err(|e| {
                format!("the browser cannot offer a file to open: {}", describe(&e))
            })?);
        }
        let Some(picker) = &self.picker else {
            return Ok(());
        };
        let extension = extension.trim_start_matches('.');
        let accept = if extension.is_empty() {
            String::new()
        } else {
            format!(".{extension}")
        };
        picker.input.set_accept(&accept);
        picker.input.set_multiple(self.shared.borrow().many);
        // Cleared, so that picking the same file again still fires `change`.
        picker.input.set_value("");
        picker.input.click();
        Ok(())
    }
}

impl Picker {
    fn new(shared: &Rc<RefCell<Shared>>) -> Result<Self, JsValue> {
        let document = web_sys::window()
            .and_then(|w| w.document())
            .ok_or_else(|| JsValue::from_str("no document"))?;
        let input: web_sys::HtmlInputElement = document.create_element("input")?.dyn_into()?;
        input.set_type("file");
        input.set_hidden(true);
        // Some browsers (older Safari) open the picker only for an input in the page.
        if let Some(body) = document.body() {
            body.append_child(&input)?;
        }
        let on_change = {
            let input = input.clone();
            let shared = Rc::clone(shared);
            Closure::<dyn FnMut()>::new(move || {
                let Some(list) = input.files() else {
                    return;
                };
                if shared.borrow().many {
                    let files: Vec<web_sys::File> =
                        (0..list.length()).filter_map(|i| list.get(i)).collect();
                    if !files.is_empty() {
                        wasm_bindgen_futures::spawn_local(read_many(files, Rc::clone(&shared)));
                    }
                } else if let Some(file) = list.get(0) {
                    wasm_bindgen_futures::spawn_local(read(file, Rc::clone(&shared)));
                }
            })
        };
        input.set_onchange(Some(on_change.as_ref().unchecked_ref()));
        Ok(Self {
            input,
            _on_change: on_change,
        })
    }
}

/// Reads the picked file by the desktop's rules: not over `limits::FILE_BYTES`, UTF-8.
async fn read(file: web_sys::File, shared: Rc<RefCell<Shared>>) {
    let name = file.name();
    let event = match read_text(&file).await {
        Ok(text) => FileEvent::Opened { name, text },
        Err(message) => FileEvent::Failed(message),
    };
    Shared::finish(&shared, event);
}

/// Reads each of the picked files by the rules of one, as one event; those past
/// [`MAX_AT_ONCE`] are named, not read.
async fn read_many(files: Vec<web_sys::File>, shared: Rc<RefCell<Shared>>) {
    let mut opened = Vec::with_capacity(files.len());
    for (i, file) in files.iter().enumerate() {
        let name = file.name();
        let text = if i < MAX_AT_ONCE {
            read_text(file).await
        } else {
            Err(format!(
                "{name} was not read: at most {MAX_AT_ONCE} files are opened at once"
            ))
        };
        opened.push(OpenedFile { name, text });
    }
    Shared::finish(&shared, FileEvent::OpenedMany(opened));
}

/// The file's text, or why not (naming it): over `limits::FILE_BYTES`, or not UTF-8.
async fn read_text(file: &web_sys::File) -> Result<String, String> {
    let name = file.name();
    // Checked before anything is read; 1 MiB is exact in an f64.
    let max = limits::FILE_BYTES as f64;
    if file.size() > max {
        return Err(format!(
            "{name} has {} bytes; a file may have at most {} bytes",
            file.size(),
            limits::FILE_BYTES
        ));
    }
    match JsFuture::from(file.array_buffer()).await {
        Ok(buffer) => {
            let bytes = js_sys::Uint8Array::new(&buffer).to_vec();
            String::from_utf8(bytes).map_err(|_| format!("{name} is not a text file (UTF-8)"))
        }
        Err(e) => Err(format!("cannot open {name}: {}", describe(&e))),
    }
}

/// Offers `bytes` as a download named `name`: a Blob behind an object URL,
/// clicked through a temporary `<a download>`.
fn download(name: &str, bytes: &[u8], mime: &str) -> Result<(), JsValue> {
    let window = web_sys::window().ok_or_else(|| JsValue::from_str("no window"))?;
    let document = window
        .document()
        .ok_or_else(|| JsValue::from_str("no document"))?;
    let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob)?;
    let clicked = (|| {
        let anchor: web_sys::HtmlAnchorElement = document.create_element("a")?.dyn_into()?;
        anchor.set_href(&url);
        anchor.set_download(name);
        anchor.set_hidden(true);
        // Firefox once downloaded only from an anchor in the page.
        let body = document.body();
        if let Some(body) = &body {
            body.append_child(&anchor)?;
        }
        anchor.click();
        anchor.remove();
        Ok::<_, JsValue>(())
    })();
    // Revoking at once can cancel the download in some browsers; later is safe.
    let revoke = Closure::once_into_js(move || {
        web_sys::Url::revoke_object_url(&url).ok();
    });
    window.set_timeout_with_callback_and_timeout_and_arguments_0(
        revoke.unchecked_ref(),
        REVOKE_AFTER_MS,
    )?;
    clicked
}

/// A JS error as one line for a message.
fn describe(e: &JsValue) -> String {
    e.as_string()
        .or_else(|| {
            e.dyn_ref::<js_sys::Error>()
                .map(|e| String::from(e.message()))
        })
        .unwrap_or_else(|| format!("{e:?}"))
}
