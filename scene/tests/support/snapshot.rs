//! Reference images: a rendered image is compared pixel by pixel with the PNG in
//! `tests/snapshots/`. A pixel differs when one of its channels is off by more than
//! the threshold; a few differing pixels are allowed for other drivers' rounding.
//! On failure `NAME.new.png` and `NAME.diff.png` are written beside the reference;
//! `UPDATE_SNAPSHOTS=1` rewrites the reference instead.

use std::path::PathBuf;

use image::{Rgba, RgbaImage};

/// How close an image must be to its reference.
#[derive(Clone, Copy, Debug)]
pub struct Tolerance {
    /// The largest difference in any channel (0 to 255) a pixel may have and still match.
    pub threshold: u8,
    /// How many pixels may differ by more than that.
    pub max_failed_pixels: usize,
}

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/snapshots")
}

fn differs(a: &Rgba<u8>, b: &Rgba<u8>, threshold: u8) -> bool {
    (0..4).any(|c| a[c].abs_diff(b[c]) > threshold)
}

/// The reference with the differing pixels in red, the rest faded.
fn diff_image(reference: &RgbaImage, image: &RgbaImage, threshold: u8) -> RgbaImage {
    RgbaImage::from_fn(image.width(), image.height(), |x, y| {
        let p = image.get_pixel(x, y);
        let q = reference.get_pixel(x, y);
        if differs(p, q, threshold) {
            Rgba([255, 0, 0, 255])
        } else {
            let grey = (u16::from(q[0]) + u16::from(q[1]) + u16::from(q[2])) / 3;
            let faded = (grey / 3 + 170) as u8;
            Rgba([faded, faded, faded, 255])
        }
    })
}

/// Passes when `image` matches `tests/snapshots/NAME.png` within `tolerance`.
pub fn assert_snapshot(image: &RgbaImage, name: &str, tolerance: Tolerance) {
    let path = dir().join(format!("{name}.png"));
    let new = dir().join(format!("{name}.new.png"));
    let diff = dir().join(format!("{name}.diff.png"));
    let save = |img: &RgbaImage, to: &PathBuf| {
        if let Err(e) = img.save_with_format(to, image::ImageFormat::Png) {
            panic!("could not write {}: {e}", to.display());
        }
    };
    if std::env::var_os("UPDATE_SNAPSHOTS").is_some_and(|v| v != "0") {
        save(image, &path);
        // Old failure images would only mislead.
        std::fs::remove_file(&new).ok();
        std::fs::remove_file(&diff).ok();
        return;
    }
    let reference = match image::open(&path) {
        Ok(r) => r.to_rgba8(),
        Err(e) => {
            save(image, &new);
            panic!(
                "{}: no reference image ({e}); wrote {}; run with UPDATE_SNAPSHOTS=1 to accept it",
                path.display(),
                new.display()
            );
        }
    };
    if reference.dimensions() != image.dimensions() {
        save(image, &new);
        panic!(
            "{name}: the image is {:?}, its reference {:?}; wrote {}",
            image.dimensions(),
            reference.dimensions(),
            new.display()
        );
    }
    let failed = image
        .pixels()
        .zip(reference.pixels())
        .filter(|(p, q)| differs(p, q, tolerance.threshold))
        .count();
    if failed > tolerance.max_failed_pixels {
        save(image, &new);
        save(&diff_image(&reference, image, tolerance.threshold), &diff);
        panic!(
            "{name}: {failed} pixels differ by more than {} (at most {} may); wrote {} and {}; \
             run with UPDATE_SNAPSHOTS=1 to accept the new image",
            tolerance.threshold,
            tolerance.max_failed_pixels,
            new.display(),
            diff.display()
        );
    }
    std::fs::remove_file(&new).ok();
    std::fs::remove_file(&diff).ok();
}
