//! The page the app runs in: its address, for the links it shares.

/// The link to share for a scenario fragment: the page's own address on the web; on
/// the desktop, where there is no page, the fragment itself (it opens with "Open link").
pub fn page_url(fragment: &str) -> String {
    #[cfg(target_arch = "wasm32")]
    {
        if let Some(base) = page_address() {
            return format!("{base}{fragment}");
        }
    }
    fragment.to_owned()
}

#[cfg(target_arch = "wasm32")]
/// The page's address without its fragment.
pub fn page_address() -> Option<String> {
    let location = web_sys::window()?.location();
    Some(format!(
        "{}{}",
        location.origin().ok()?,
        location.pathname().ok()?
    ))
}
