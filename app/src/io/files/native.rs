//! The platform's own dialogs through `rfd`, and whether this desktop has one.

use std::ffi::OsString;
use std::path::Path;

use super::dialog::{Answer, Answers, Ask, AskKind, Dialog};

/// The platform's open and save dialogs.
#[derive(Debug)]
pub struct NativeDialog {
    available: bool,
}

impl Default for NativeDialog {
    fn default() -> Self {
        Self {
            available: dialog_service(|name| std::env::var_os(name), Path::exists),
        }
    }
}

impl Dialog for NativeDialog {
    fn available(&self) -> bool {
        self.available
    }

    fn ask(&mut self, ask: Ask) -> Answer {
        let dialog = rfd_dialog(&ask);
        // rfd's future starts the dialog on its own thread when first polled.
        match ask.kind {
            AskKind::Open => {
                let picked = dialog.pick_file();
                Box::pin(async move { picked.await.map(|f| f.path().to_path_buf()) })
            }
            AskKind::Save => {
                let picked = dialog.set_file_name(ask.file_name).save_file();
                Box::pin(async move { picked.await.map(|f| f.path().to_path_buf()) })
            }
        }
    }

    fn ask_many(&mut self, ask: Ask) -> Answers {
        let picked = rfd_dialog(&ask).pick_files();
        Box::pin(async move {
            picked
                .await
                .unwrap_or_default()
                .iter()
                .map(|f| f.path().to_path_buf())
                .collect()
        })
    }
}

/// rfd's dialog with the ask's title, filter and folder.
fn rfd_dialog(ask: &Ask) -> rfd::AsyncFileDialog {
    let mut dialog = rfd::AsyncFileDialog::new().set_title(&ask.title);
    if !ask.extension.is_empty() {
        let name = format!(".{} files", ask.extension);
        dialog = dialog.add_filter(name, &[ask.extension.as_str()]);
    }
    if let Some(folder) = &ask.folder {
        dialog = dialog.set_directory(folder);
    }
    dialog
}

/// Whether rfd can show a dialog here. Elsewhere than the free unixes it always can.
#[cfg(not(any(
    target_os = "linux",
    target_os = "freebsd",
    target_os = "dragonfly",
    target_os = "netbsd",
    target_os = "openbsd",
)))]
pub fn dialog_service(
    _var: impl Fn(&str) -> Option<OsString>,
    _exists: impl Fn(&Path) -> bool,
) -> bool {
    true
}

/// Whether rfd 0.18 can show a dialog here, from the environment (`var`) and the
/// disk (`exists`). Its default backend asks the XDG desktop portal over the
/// D-Bus session bus and, when that fails, runs `zenity`; with neither it answers
/// "no file" at once, which would look like a cancel. The portal needs a session
/// bus (its address in `DBUS_SESSION_BUS_ADDRESS`, or libdbus' default socket
/// `$XDG_RUNTIME_DIR/bus`) and the portal's service installed for D-Bus to start.
#[cfg(any(
    target_os = "linux",
    target_os = "freebsd",
    target_os = "dragonfly",
    target_os = "netbsd",
    target_os = "openbsd",
))]
pub fn dialog_service(
    var: impl Fn(&str) -> Option<OsString>,
    exists: impl Fn(&Path) -> bool,
) -> bool {
    let set = |name: &str| var(name).filter(|v| !v.is_empty());
    let session_bus = set("DBUS_SESSION_BUS_ADDRESS").is_some()
        || set("XDG_RUNTIME_DIR")
            .is_some_and(|dir| exists(&std::path::PathBuf::from(dir).join("bus")));
    // D-Bus finds services in $XDG_DATA_DIRS/dbus-1/services (the spec's default below).
    let data_dirs = set("XDG_DATA_DIRS").unwrap_or_else(|| "/usr/local/share:/usr/share".into());
    let portal = std::env::split_paths(&data_dirs).any(|dir| {
        exists(
            &dir.join("dbus-1")
                .join("services")
                .join("org.freedesktop.portal.Desktop.service"),
        )
    });
    let zenity = set("PATH")
        .is_some_and(|path| std::env::split_paths(&path).any(|dir| exists(&dir.join("zenity"))));
    (session_bus && portal) || zenity
}

#[cfg(test)]
#[cfg(target_os = "linux")]
mod tests {
    use std::collections::HashSet;
    use std::path::PathBuf;

    use super::*;

    const PORTAL: &str = "/usr/share/dbus-1/services/org.freedesktop.portal.Desktop.service";

    fn service(vars: &[(&str, &str)], files: &[&str]) -> bool {
        let files: HashSet<PathBuf> = files.iter().map(PathBuf::from).collect();
        dialog_service(
            |name| {
                vars.iter()
                    .find(|(k, _)| *k == name)
                    .map(|(_, v)| OsString::from(v))
            },
            |path| files.contains(path),
        )
    }

    #[test]
    fn a_bare_x_server_has_no_dialog() {
        assert!(!service(
            &[("PATH", "/usr/bin:/bin"), ("DISPLAY", ":55")],
            &[PORTAL]
        ));
        // A bus without the portal, or the portal without a bus, is no dialog either.
        assert!(!service(
            &[("DBUS_SESSION_BUS_ADDRESS", "unix:path=/b")],
            &[]
        ));
        assert!(!service(&[("DBUS_SESSION_BUS_ADDRESS", "")], &[PORTAL]));
    }

    #[test]
    fn a_portal_on_the_session_bus_or_zenity_is_a_dialog() {
        assert!(service(
            &[("DBUS_SESSION_BUS_ADDRESS", "unix:path=/b")],
            &[PORTAL]
        ));
        assert!(service(
            &[("XDG_RUNTIME_DIR", "/run/user/1000")],
            &["/run/user/1000/bus", PORTAL]
        ));
        assert!(service(
            &[
                ("DBUS_SESSION_BUS_ADDRESS", "unix:path=/b"),
                ("XDG_DATA_DIRS", "/opt/share")
            ],
            &["/opt/share/dbus-1/services/org.freedesktop.portal.Desktop.service"]
        ));
        assert!(service(
            &[("PATH", "/opt/x:/usr/bin")],
            &["/usr/bin/zenity"]
        ));
    }
}
