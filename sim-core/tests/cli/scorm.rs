//! `exercise scorm`: the SCORM 1.2 package an LMS imports, read back as the LMS reads it.

use std::io::Read;
use std::path::{Path, PathBuf};

use quick_xml::Reader;
use quick_xml::events::Event;

use super::{cli, fails, ok};

/// An element of the manifest: its name, attributes and children, and its text.
#[derive(Debug, Default)]
struct Node {
    name: String,
    attrs: Vec<(String, String)>,
    children: Vec<Node>,
    text: String,
}

impl Node {
    fn attr(&self, key: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    fn all<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a Self> + 'a {
        self.children.iter().filter(move |c| c.name == name)
    }

    /// The one child called `name`.
    fn one<'a>(&'a self, name: &'a str) -> &'a Self {
        let found: Vec<&Self> = self.all(name).collect();
        assert_eq!(found.len(), 1, "one <{name}> in <{}>", self.name);
        found[0]
    }
}

/// Parses XML into a tree; fails the test on XML that is not well formed.
fn parse(text: &str) -> Node {
    let mut reader = Reader::from_str(text);
    let mut stack = vec![Node::default()];
    loop {
        let event = reader.read_event().unwrap();
        let element = |e: &quick_xml::events::BytesStart<'_>| Node {
            name: String::from_utf8(e.name().as_ref().to_vec()).unwrap(),
            attrs: e
                .attributes()
                .map(|a| {
                    let a = a.unwrap();
                    let key = String::from_utf8(a.key.as_ref().to_vec()).unwrap();
                    (
                        key,
                        a.normalized_value(quick_xml::XmlVersion::Explicit1_0)
                            .unwrap()
                            .into_owned(),
                    )
                })
                .collect(),
            ..Node::default()
        };
        match event {
            Event::Start(e) => stack.push(element(&e)),
            Event::Empty(e) => stack.last_mut().unwrap().children.push(element(&e)),
            Event::End(_) => {
                let done = stack.pop().unwrap();
                stack.last_mut().unwrap().children.push(done);
            }
            Event::Text(t) => stack.last_mut().unwrap().text += &t.decode().unwrap(),
            Event::GeneralRef(r) => {
                let name = r.decode().unwrap();
                let c = match name.as_ref() {
                    "amp" => '&',
                    "lt" => '<',
                    "gt" => '>',
                    "quot" => '"',
                    "apos" => '\'',
                    _ => r.resolve_char_ref().unwrap().unwrap(),
                };
                stack.last_mut().unwrap().text.push(c);
            }
            Event::Eof => break,
            _ => {}
        }
    }
    assert_eq!(stack.len(), 1, "every element closed");
    let mut root = stack.pop().unwrap();
    assert_eq!(root.children.len(), 1, "one root element");
    root.children.pop().unwrap()
}

/// A folder shaped like the web build's `dist/`.
fn built_app(dir: &Path) -> PathBuf {
    let app = dir.join("dist");
    std::fs::create_dir_all(app.join("pkg")).unwrap();
    std::fs::create_dir_all(app.join("web")).unwrap();
    std::fs::write(app.join("index.html"), "<!doctype html><title>app</title>").unwrap();
    std::fs::write(app.join("sw.js"), "const VERSION = 'x';").unwrap();
    std::fs::write(app.join("pkg/omnimod.js"), "export default 1;").unwrap();
    std::fs::write(app.join("pkg/omnimod_bg.wasm"), b"\0asm\x01\0\0\0").unwrap();
    std::fs::write(app.join("web/loader.js"), "// loads").unwrap();
    app
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("omnimod-scorm-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The package's files by name, with their bytes, in the zip's order.
fn unzip(path: &Path) -> Vec<(String, Vec<u8>)> {
    let mut archive = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    (0..archive.len())
        .map(|i| {
            let mut file = archive.by_index(i).unwrap();
            let mut bytes = Vec::new();
            file.read_to_end(&mut bytes).unwrap();
            (file.name().unwrap().into_owned(), bytes)
        })
        .collect()
}

#[test]
fn the_package_holds_the_manifest_the_launch_page_and_the_app() {
    let dir = scratch("ok");
    let app = built_app(&dir);
    let out = dir.join("set.zip");
    let v = ok(&[
        "exercise",
        "scorm",
        "--set",
        "lone-rank, lone-drive,lone-rank",
        "--app",
        app.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--title",
        "Week 3 & <rank>",
    ]);
    assert_eq!(
        v["exercises"],
        serde_json::json!(["lone-rank", "lone-drive"])
    );
    let files = unzip(&out);
    let names: Vec<&str> = files.iter().map(|(n, _)| n.as_str()).collect();
    for name in [
        "imsmanifest.xml",
        "scorm.html",
        "index.html",
        "sw.js",
        "pkg/omnimod.js",
        "pkg/omnimod_bg.wasm",
        "web/loader.js",
    ] {
        assert!(names.contains(&name), "{name} in {names:?}");
    }
    assert_eq!(names.len(), 7, "{names:?}");
    assert_eq!(v["files"], 7);
    let wasm = files
        .iter()
        .find(|(n, _)| n == "pkg/omnimod_bg.wasm")
        .unwrap();
    assert_eq!(wasm.1, b"\0asm\x01\0\0\0", "the app's bytes, unchanged");

    let launch = String::from_utf8(files[1].1.clone()).unwrap();
    assert_eq!(files[1].0, "scorm.html");
    assert!(
        launch.contains("location.replace(\"index.html?exercises=lone-rank,lone-drive&scorm=1\""),
        "{launch}"
    );
    assert!(launch.contains("Week 3 &amp; &lt;rank&gt;"), "{launch}");

    let manifest = parse(std::str::from_utf8(&files[0].1).unwrap());
    assert_eq!(files[0].0, "imsmanifest.xml", "the manifest comes first");
    assert_eq!(manifest.name, "manifest");
    assert!(manifest.attr("identifier").is_some_and(|i| !i.is_empty()));
    assert_eq!(
        manifest.attr("xmlns:adlcp"),
        Some("http://www.adlnet.org/xsd/adlcp_rootv1p2")
    );
    let metadata = manifest.one("metadata");
    assert_eq!(metadata.one("schema").text, "ADL SCORM");
    assert_eq!(metadata.one("schemaversion").text, "1.2");

    let organizations = manifest.one("organizations");
    let organization = organizations.one("organization");
    assert_eq!(
        organizations.attr("default"),
        organization.attr("identifier")
    );
    assert_eq!(organization.one("title").text, "Week 3 & <rank>");
    let item = organization.one("item");
    let resources = manifest.one("resources");
    let resource = resources.one("resource");
    assert_eq!(item.attr("identifierref"), resource.attr("identifier"));
    assert_eq!(resource.attr("adlcp:scormtype"), Some("sco"));
    assert_eq!(resource.attr("type"), Some("webcontent"));
    assert_eq!(resource.attr("href"), Some("scorm.html"));
    let mut listed: Vec<&str> = resource
        .all("file")
        .filter_map(|f| f.attr("href"))
        .collect();
    listed.sort_unstable();
    let mut packaged: Vec<&str> = names
        .iter()
        .copied()
        .filter(|n| *n != "imsmanifest.xml")
        .collect();
    packaged.sort_unstable();
    assert_eq!(listed, packaged, "every file of the package is listed");
}

#[test]
fn the_same_set_gives_the_same_package() {
    let dir = scratch("same");
    let app = built_app(&dir);
    let run = |out: &str| {
        let out = dir.join(out);
        let args = [
            "exercise",
            "scorm",
            "--set",
            "order-matters",
            "--app",
            app.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ];
        let v = ok(&args);
        (v, std::fs::read(&out).unwrap())
    };
    let (a, bytes_a) = run("a.zip");
    let (b, bytes_b) = run("b.zip");
    assert_eq!(a["identifier"], b["identifier"]);
    assert_eq!(bytes_a, bytes_b);
    assert!(a["title"].as_str().unwrap().starts_with("Omnimod: "), "{a}");
    assert!(!dir.join("a.zip.part").exists());
    // Written into the app's own folder, twice: the old package is not packed into the new.
    let inside = app.join("set.zip");
    for _ in 0..2 {
        let args = [
            "exercise",
            "scorm",
            "--set",
            "order-matters",
            "--app",
            app.to_str().unwrap(),
            "--out",
            inside.to_str().unwrap(),
        ];
        ok(&args);
    }
    let names: Vec<String> = unzip(&inside).into_iter().map(|(n, _)| n).collect();
    assert!(!names.iter().any(|n| n.ends_with(".zip")), "{names:?}");
}

#[test]
fn a_bad_set_or_app_folder_is_refused_with_exit_2() {
    let dir = scratch("bad");
    let app = built_app(&dir);
    let out = dir.join("set.zip");
    let (app_s, out_s) = (app.to_str().unwrap(), out.to_str().unwrap());
    let scorm = |set: &str, app: &str| {
        fails(&[
            "exercise", "scorm", "--set", set, "--app", app, "--out", out_s,
        ])
    };
    let err = scorm("lone-rank,no-such,also-not", app_s);
    assert!(
        err.contains("'no-such'") && err.contains("'also-not'") && !err.contains("'lone-rank'"),
        "{err}"
    );
    assert!(scorm(" , ", app_s).contains("at least one"));

    let missing = dir.join("nowhere");
    let err = scorm("lone-rank", missing.to_str().unwrap());
    assert!(
        err.contains("no such folder") && err.contains("web-build.sh"),
        "{err}"
    );
    std::fs::remove_file(app.join("pkg/omnimod_bg.wasm")).unwrap();
    assert!(scorm("lone-rank", app_s).contains("no .wasm"));
    std::fs::remove_file(app.join("index.html")).unwrap();
    assert!(scorm("lone-rank", app_s).contains("no index.html"));
    assert!(!out.exists(), "no package after a refusal");

    let out = cli(&["exercise", "scorm", "--set", "lone-rank", "--app", app_s]);
    assert_eq!(out.status.code(), Some(2), "--out is required");
}
