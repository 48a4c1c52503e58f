//! Files a student takes away: the recorded run as CSV, the view as PNG; and the
//! teacher's grades of hand-ins as CSV.

use omnimod_sim::Wheel;

use crate::state::chain_model::wheel_label;
use crate::state::exercises::Grading;
use crate::state::exercises::grading::CSV_HEADER;
use crate::state::player::Recording;

/// The grades, a row per student and exercise (a broken file gets one, its error as
/// the reason), written by the `csv` crate as the run's CSV is.
pub fn grades_csv(grading: &Grading) -> Result<Vec<u8>, String> {
    let failed = |e: csv::Error| format!("the grades could not be written as CSV: {e}");
    let mut out = csv::Writer::from_writer(Vec::new());
    out.write_record(CSV_HEADER).map_err(failed)?;
    for row in grading.csv_rows() {
        out.write_record(&row).map_err(failed)?;
    }
    out.into_inner()
        .map_err(|e| format!("the grades could not be written as CSV: {}", e.error()))
}

/// The run, a row per recorded sample: time, pose, body twist, wheel speeds and the
/// battery energy used since the run began (`energy_j`, empty in the kinematic model,
/// which has no motors); with a header, written by the `csv` crate (RFC 4180: fields
/// quoted where they need it).
pub fn csv(recording: &Recording, wheels: &[Wheel]) -> Result<Vec<u8>, String> {
    let failed = |e: csv::Error| format!("the run could not be written as CSV: {e}");
    let mut out = csv::Writer::from_writer(Vec::new());
    let mut header: Vec<String> = [
        "t_s",
        "x_mm",
        "y_mm",
        "theta_rad",
        "vx_mm_s",
        "vy_mm_s",
        "omega_rad_s",
    ]
    .map(str::to_owned)
    .to_vec();
    header.extend(
        wheels
            .iter()
            .map(|w| format!("{}_rad_s", wheel_label(w, true).replace(' ', "_"))),
    );
    header.push("energy_j".to_owned());
    out.write_record(&header).map_err(failed)?;
    for r in recording.records() {
        let mut row: Vec<String> = [
            r.t,
            r.pose.x,
            r.pose.y,
            r.pose.theta,
            r.twist.vx,
            r.twist.vy,
            r.twist.omega,
        ]
        .map(|v| v.to_string())
        .to_vec();
        // A sample from before a module was added has no speed for its wheels: empty.
        row.extend((0..wheels.len()).map(|k| {
            r.wheel_speeds
                .get(k)
                .map(f64::to_string)
                .unwrap_or_default()
        }));
        row.push(r.energy.map(|e| e.to_string()).unwrap_or_default());
        out.write_record(&row).map_err(failed)?;
    }
    out.into_inner()
        .map_err(|e| format!("the run could not be written as CSV: {}", e.error()))
}

/// The part of a window screenshot inside `rect` (points), as PNG bytes.
pub fn png(
    image: &egui::ColorImage,
    rect: egui::Rect,
    pixels_per_point: f32,
) -> Result<Vec<u8>, String> {
    let [w, h] = image.size;
    let px = |v: f32, max: usize| ((v * pixels_per_point).round().max(0.0) as usize).min(max);
    let (x0, y0) = (px(rect.min.x, w), px(rect.min.y, h));
    let (x1, y1) = (px(rect.max.x, w), px(rect.max.y, h));
    if x1 <= x0 || y1 <= y0 {
        return Err("the view has no size to export".to_owned());
    }
    let mut bytes = Vec::with_capacity((x1 - x0) * (y1 - y0) * 4);
    for y in y0..y1 {
        for p in &image.pixels[y * w + x0..y * w + x1] {
            bytes.extend_from_slice(&p.to_array());
        }
    }
    let (cw, ch) = (
        u32::try_from(x1 - x0).unwrap_or(0),
        u32::try_from(y1 - y0).unwrap_or(0),
    );
    let Some(cropped) = image::RgbaImage::from_raw(cw, ch, bytes) else {
        return Err("the view could not be copied".to_owned());
    };
    let mut out = std::io::Cursor::new(Vec::new());
    cropped
        .write_to(&mut out, image::ImageFormat::Png)
        .map_err(|e| format!("the PNG could not be written: {e}"))?;
    Ok(out.into_inner())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::player::RunSample;
    use omnimod_sim::{Chain, Pose, Twist};

    #[test]
    fn the_csv_has_a_header_and_a_row_per_sample() -> Result<(), String> {
        let wheels = Chain::paper(2).wheels();
        let mut rec = Recording::default();
        for i in 0..3 {
            rec.push(RunSample {
                t: f64::from(i),
                pose: Pose::new(1.0, 2.0, 0.5),
                twist: Twist::new(3.0, 4.0, 0.1),
                // The first sample is from before the second module: two speeds short.
                wheel_speeds: vec![1.5; if i == 0 { 2 } else { 4 }],
                // The first two in the kinematic model (no motors), then the contact model.
                energy: (i == 2).then_some(0.25),
            });
        }
        let bytes = csv(&rec, &wheels)?;
        let text = String::from_utf8(bytes.clone()).map_err(|e| e.to_string())?;
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 4);
        assert_eq!(
            lines[0],
            "t_s,x_mm,y_mm,theta_rad,vx_mm_s,vy_mm_s,omega_rad_s,\
             M1_L_rad_s,M1_R_rad_s,M2_L_rad_s,M2_R_rad_s,energy_j"
        );
        assert_eq!(lines[1], "0,1,2,0.5,3,4,0.1,1.5,1.5,,,");
        assert_eq!(lines[2], "1,1,2,0.5,3,4,0.1,1.5,1.5,1.5,1.5,");
        assert_eq!(lines[3], "2,1,2,0.5,3,4,0.1,1.5,1.5,1.5,1.5,0.25");

        // A reader sees a header and rows of the same width.
        let mut reader = ::csv::Reader::from_reader(bytes.as_slice());
        let header = reader.headers().map_err(|e| e.to_string())?.clone();
        assert_eq!(header.len(), 12);
        let rows: Vec<::csv::StringRecord> = reader
            .records()
            .collect::<Result<_, _>>()
            .map_err(|e| e.to_string())?;
        assert_eq!(rows.len(), 3);
        assert!(rows.iter().all(|r| r.len() == header.len()));
        Ok(())
    }

    #[test]
    fn an_empty_run_is_the_header_alone() -> Result<(), String> {
        let bytes = csv(&Recording::default(), &Chain::paper(1).wheels())?;
        assert_eq!(
            String::from_utf8(bytes).map_err(|e| e.to_string())?,
            "t_s,x_mm,y_mm,theta_rad,vx_mm_s,vy_mm_s,omega_rad_s,M1_L_rad_s,M1_R_rad_s,energy_j\n"
        );
        Ok(())
    }

    #[test]
    fn the_grades_csv_quotes_what_needs_it() -> Result<(), String> {
        let mut g = Grading::default();
        g.add("a, b.json", Err("cannot open \"a, b.json\""), |_| None);
        let text = String::from_utf8(grades_csv(&g)?).map_err(|e| e.to_string())?;
        let mut reader = ::csv::Reader::from_reader(text.as_bytes());
        let header = reader.headers().map_err(|e| e.to_string())?.clone();
        assert_eq!(header.iter().collect::<Vec<_>>(), CSV_HEADER);
        let rows: Vec<::csv::StringRecord> = reader
            .records()
            .collect::<Result<_, _>>()
            .map_err(|e| e.to_string())?;
        assert_eq!(rows.len(), 1);
        assert_eq!(&rows[0][1], "a, b.json");
        assert!(rows[0][8].contains("cannot open \"a, b.json\""), "{text}");
        Ok(())
    }

    #[test]
    fn the_png_is_the_cropped_view() -> Result<(), String> {
        let image = egui::ColorImage::new([40, 30], vec![egui::Color32::RED; 1200]);
        let rect = egui::Rect::from_min_max(egui::pos2(5.0, 5.0), egui::pos2(15.0, 10.0));
        let bytes = png(&image, rect, 2.0)?;
        let back = image::load_from_memory(&bytes).map_err(|e| e.to_string())?;
        assert_eq!((back.width(), back.height()), (20, 10));
        let empty = egui::Rect::from_min_max(egui::pos2(50.0, 50.0), egui::pos2(60.0, 60.0));
        assert!(png(&image, empty, 1.0).is_err());
        Ok(())
    }
}
