//! What the exercise tests share: the app as a student opens it (from storage, so a
//! restart can be tested), clicks by accessible name, and typing into a named field.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use omnimod::app::OmnimodApp;
use omnimod::io::memory_storage::MemoryStorage;

/// The app in a 1280 x 1000 window, from `storage` (a fresh start without it).
pub fn harness(storage: Option<MemoryStorage>) -> Harness<'static, OmnimodApp> {
    let mut harness = Harness::builder()
        .with_size([1280.0, 1000.0])
        .wgpu()
        .build_eframe(move |_cc| {
            OmnimodApp::from_storage(storage.as_ref().map(|s| s as &dyn eframe::Storage), None)
        });
    harness.run_steps(3);
    harness
}

pub fn click(h: &mut Harness<'static, OmnimodApp>, label: &str) {
    h.get_by_label(label).click_accesskit();
    h.run_steps(2);
}

/// Types `text` into the field named `label`, as a student does: focus, select
/// what is there (so the text replaces it), then keys.
pub fn type_into(h: &mut Harness<'static, OmnimodApp>, label: &str, text: &str) {
    h.get_by_label(label).focus();
    h.run_steps(1);
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.run_steps(1);
    h.get_by_label(label).type_text(text);
    h.run_steps(2);
}

/// The student types their name once: it picks their variant of each exercise.
pub fn type_name(h: &mut Harness<'static, OmnimodApp>, name: &str) {
    type_into(h, "Your name", name);
}

/// Runs frames until the checked attempt has played and its verdict shows.
pub fn wait_for_verdict(h: &mut Harness<'static, OmnimodApp>) {
    for _ in 0..2000 {
        if !h.state().state().exercises().is_checking() {
            break;
        }
        h.run_steps(1);
    }
    h.run_steps(1);
    assert!(
        !h.state().state().exercises().is_checking(),
        "it played to the end"
    );
}
