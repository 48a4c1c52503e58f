//! The few things that differ between the desktop and the browser.

/// The link to share for a scenario fragment: the page's own address on the web; on
/// the desktop, where there is no page, the fragment itself (it opens with "Open link").
pub fn page_url(fragment: &str) -> String {
    #[cfg(target_arch = "wasm32")]
    {
        if let Some(base) = crate::web::page_address() {
            return format!("{base}{fragment}");
        }
    }
    fragment.to_owned()
}
