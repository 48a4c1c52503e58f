//! Every shader parses, validates, and translates to GLSL ES 3.0 for WebGL2,
//! without a GPU: a broken shader fails here, not in a student's browser.

use naga::back::glsl;
use naga::valid::{Capabilities, ValidationFlags, Validator};

fn module(name: &str, source: &str) -> (naga::Module, naga::valid::ModuleInfo) {
    let module = match naga::front::wgsl::parse_str(source) {
        Ok(m) => m,
        Err(e) => panic!("{name}: {}", e.emit_to_string(source)),
    };
    // No optional capabilities: what every WebGPU and WebGL2 device has.
    let mut validator = Validator::new(ValidationFlags::all(), Capabilities::empty());
    match validator.validate(&module) {
        Ok(info) => (module, info),
        Err(e) => panic!("{name}: {}", e.emit_to_string(source)),
    }
}

#[test]
fn every_shader_parses_and_validates() {
    for (name, source) in omnimod_shaders::ALL {
        let (module, _) = module(name, source);
        let stages: Vec<naga::ShaderStage> = module.entry_points.iter().map(|e| e.stage).collect();
        assert!(
            stages.contains(&naga::ShaderStage::Vertex)
                && stages.contains(&naga::ShaderStage::Fragment),
            "{name} needs a vertex and a fragment entry point, has {stages:?}"
        );
    }
}

#[test]
fn every_entry_point_translates_to_webgl2_glsl() {
    let options = glsl::Options {
        version: glsl::Version::Embedded {
            version: 300,
            is_webgl: true,
        },
        ..glsl::Options::default()
    };
    for (name, source) in omnimod_shaders::ALL {
        let (module, info) = module(name, source);
        for entry in &module.entry_points {
            let pipeline = glsl::PipelineOptions {
                shader_stage: entry.stage,
                entry_point: entry.name.clone(),
                multiview: None,
            };
            let mut out = String::new();
            let written = glsl::Writer::new(
                &mut out,
                &module,
                &info,
                &options,
                &pipeline,
                naga::proc::BoundsCheckPolicies::default(),
            )
            .and_then(|mut w| w.write());
            if let Err(e) = written {
                panic!("{name}::{}: {e}", entry.name);
            }
            assert!(out.starts_with("#version 300 es"), "{name}::{}", entry.name);
        }
    }
}

#[test]
fn both_shaders_declare_the_same_frame_uniform() {
    let frame = |source: &str| {
        let start = source.find("struct Frame").unwrap_or(0);
        let end = source[start..].find("};").map_or(start, |e| start + e);
        source[start..end]
            .lines()
            .map(str::trim)
            .filter(|l| !l.starts_with("//") && !l.is_empty())
            .collect::<Vec<_>>()
            .join("\n")
    };
    assert_eq!(frame(omnimod_shaders::MESH), frame(omnimod_shaders::GROUND));
    assert!(frame(omnimod_shaders::MESH).contains("view_proj"));
}

#[test]
fn every_wgsl_file_is_validated() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files: Vec<String> = std::fs::read_dir(&dir)
        .map(|entries| {
            entries
                .filter_map(Result::ok)
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .filter(|n| n.ends_with(".wgsl"))
                .collect()
        })
        .unwrap_or_default();
    files.sort();
    let mut listed: Vec<&str> = omnimod_shaders::ALL.iter().map(|(n, _)| *n).collect();
    listed.sort_unstable();
    assert_eq!(
        files, listed,
        "a shader file is missing from omnimod_shaders::ALL"
    );
}
