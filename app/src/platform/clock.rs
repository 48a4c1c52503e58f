//! The wall clock the app paces its simulation by (`AppState::frame_paced`), in
//! seconds from an arbitrary start: the browser's `performance.now()` on the web (a
//! wasm32 build has no `Instant`), a monotonic `Instant` on the desktop. Tests and
//! `omnimod screenshot` use none, so their frames are whole and reproducible.

/// Seconds since an arbitrary moment, monotonic.
#[cfg(not(target_arch = "wasm32"))]
pub fn now() -> f64 {
    static START: std::sync::OnceLock<std::time::Instant> = std::sync::OnceLock::new();
    START
        .get_or_init(std::time::Instant::now)
        .elapsed()
        .as_secs_f64()
}

/// Seconds since the page opened (`performance.now()`); `Date.now()` where a page has
/// no `performance`.
#[cfg(target_arch = "wasm32")]
pub fn now() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map_or_else(js_sys::Date::now, |p| p.now())
        / 1000.0
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    #[test]
    fn the_clock_runs_forward() {
        let a = now();
        std::thread::sleep(std::time::Duration::from_millis(5));
        let b = now();
        assert!(b - a >= 0.005, "{a} {b}");
    }
}
