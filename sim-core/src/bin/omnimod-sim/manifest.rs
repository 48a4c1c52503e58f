//! The texts a SCORM 1.2 package adds to the web app: `imsmanifest.xml` (IMS content
//! packaging with ADL's SCORM 1.2 extensions) and the launch page the LMS opens.

/// The page the LMS opens; it sends the frame on to the app with the set in the query.
pub const LAUNCH_PAGE: &str = "scorm.html";
/// The manifest's name, fixed by the content packaging specification.
pub const MANIFEST: &str = "imsmanifest.xml";

/// What the package is: its title, the set's ids and every file it holds.
#[derive(Debug)]
pub struct Package<'a> {
    pub title: &'a str,
    pub ids: &'a [String],
    /// Every file of the package but the manifest, '/'-separated and relative to its root.
    pub files: &'a [String],
}

impl Package<'_> {
    /// The app's address with the set: `?exercises=` is the teacher's link the app already
    /// reads, and `scorm=1` tells it to look for the LMS's API.
    pub fn app_query(&self) -> String {
        let ids: Vec<String> = self.ids.iter().map(|id| percent(id)).collect();
        format!("index.html?exercises={}&scorm=1", ids.join(","))
    }

    /// The manifest's identifier: the same set gives the same one, so an LMS that is given
    /// the package again sees the same course.
    pub fn identifier(&self) -> String {
        // FNV-1a over the ids: stable across builds and platforms, unlike std's hasher.
        let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
        for byte in self.ids.join(",").bytes() {
            hash = (hash ^ u64::from(byte)).wrapping_mul(0x0100_0000_01b3);
        }
        format!("omnimod-set-{hash:016x}")
    }

    /// `imsmanifest.xml`: one organization, one item, one SCO resource listing every file.
    pub fn manifest(&self) -> String {
        let title = xml(self.title);
        let files: String = self
            .files
            .iter()
            .map(|f| format!("      <file href=\"{}\"/>\n", xml(f)))
            .collect();
        format!(
            r#"<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="{id}" version="1.0"
  xmlns="http://www.imsproject.org/xsd/imscp_rootv1p1p2"
  xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_rootv1p2"
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  xsi:schemaLocation="http://www.imsproject.org/xsd/imscp_rootv1p1p2 imscp_rootv1p1p2.xsd http://www.imsglobal.org/xsd/imsmd_rootv1p2p1 imsmd_rootv1p2p1.xsd http://www.adlnet.org/xsd/adlcp_rootv1p2 adlcp_rootv1p2.xsd">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>1.2</schemaversion>
  </metadata>
  <organizations default="omnimod-organization">
    <organization identifier="omnimod-organization">
      <title>{title}</title>
      <item identifier="omnimod-item" identifierref="omnimod-sco" isvisible="true">
        <title>{title}</title>
      </item>
    </organization>
  </organizations>
  <resources>
    <resource identifier="omnimod-sco" type="webcontent" adlcp:scormtype="sco" href="{launch}">
{files}    </resource>
  </resources>
</manifest>
"#,
            id = self.identifier(),
            launch = LAUNCH_PAGE,
        )
    }

    /// The launch page: it replaces itself with the app, so the app sits in the LMS's frame
    /// where the launch page was and finds the API as a SCO would. Parameters the LMS (or a
    /// test, `?e2e`) put on the launch page's address pass on to the app.
    pub fn launch_page(&self) -> String {
        let title = xml(self.title);
        // Inside <script> entities are not decoded: the query is plain there (its ids are
        // percent-encoded, so it holds no quote or backslash) and escaped in the link.
        let query = self.app_query();
        let target = xml(&query);
        format!(
            r#"<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{title}</title>
<script>location.replace("{query}" + location.search.replace(/^\?/, "&") + location.hash);</script>
</head>
<body>
<p><a href="{target}">Open {title}</a></p>
</body>
</html>
"#
        )
    }
}

/// Text escaped for XML and HTML, in an element or a quoted attribute.
pub fn xml(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            // Control characters are not allowed in XML 1.0.
            c if c.is_control() && !matches!(c, '\n' | '\t') => out.push(' '),
            c => out.push(c),
        }
    }
    out
}

/// An id as a query value: everything but URL-unreserved characters percent-encoded (the
/// built-ins' ids need none, but the link must not break if one ever does).
fn percent(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for b in text.bytes() {
        if b.is_ascii_alphanumeric() || matches!(b, b'-' | b'_' | b'.' | b'~') {
            out.push(char::from(b));
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}
