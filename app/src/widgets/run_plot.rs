//! A plot of a recorded run against time that keeps its data in view: a colour key
//! above the data (it wraps, so a long chain's key grows upwards, never over the
//! lines), labelled ticks with units on both axes, and a read-out line of every
//! series' value, with units, where the pointer is.

use egui::{Color32, Ui};
use egui_plot::{GridInput, GridMark, HoverPosition, Line, Plot, PlotPoints, VLine};

use super::format;
use super::palette::Palette;
use crate::state::player::{Recording, RunSample};

/// Tick labels closer than this (points) would fade out or be dropped by `egui_plot`.
const Y_TICK_SPACING: f32 = 30.0;
const X_TICK_SPACING: f32 = 80.0;
/// The closest `egui_plot` still shows a y label (points; it fades them out at 20; an x
/// label, wider, it hides below 60, so x keeps its spacing).
const Y_TICK_SPACING_MIN: f32 = 22.0;
/// A plot gets at least this many labelled ticks where the closest spacing allows it.
const MIN_TICKS: usize = 3;
/// `egui_plot`'s default smallest grid spacing (points), which `GridInput::base_step_size` is in.
const BASE_SPACING: f64 = 8.0;

/// Reads a series' value from a sample.
pub type Reader<'a> = Box<dyn Fn(&RunSample) -> Option<f64> + 'a>;
/// Writes a plotted value with its unit ("3.2 rad/s").
pub type Unit = fn(f64) -> String;

/// One line: its name in the key, how to read it from a sample, and how a plotted
/// value reads with its unit ("3.2 rad/s").
pub struct Series<'a> {
    pub name: String,
    pub value: Reader<'a>,
    pub text: Unit,
}

impl std::fmt::Debug for Series<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Series")
            .field("name", &self.name)
            .finish_non_exhaustive()
    }
}

/// What a plot shows besides its lines.
#[derive(Debug)]
pub struct Spec<'a> {
    pub id: &'a str,
    /// The accessible name ("Wheel speed plot").
    pub name: &'a str,
    pub y_label: &'a str,
    /// The y axis spans at least ±this, so a run at rest still has ticks.
    pub y_floor: f64,
    pub height: f32,
}

/// Shows `series` of `recording` with a line at `cursor` (s).
pub fn show(
    ui: &mut Ui,
    recording: &Recording,
    cursor: f64,
    spec: &Spec<'_>,
    series: &[Series<'_>],
) {
    let palette = Palette::current(ui.ctx());
    key(ui, palette, series);
    let records = recording.records();
    let names: Vec<(String, Unit)> = series.iter().map(|s| (s.name.clone(), s.text)).collect();
    let response = with_ticks(Plot::new(spec.id))
        .height(spec.height)
        .x_axis_label("t (s)")
        .y_axis_label(spec.y_label)
        .include_y(-spec.y_floor)
        .include_y(spec.y_floor)
        .allow_scroll(false)
        .label_formatter(move |pos| hover_label(pos, &names))
        .show(ui, |plot| {
            for (k, s) in series.iter().enumerate() {
                let points = PlotPoints::from_iter(
                    records
                        .iter()
                        .filter_map(|r| (s.value)(r).map(|v| [r.t, v])),
                );
                plot.line(Line::new(s.name.clone(), points).color(palette.series(k)));
            }
            plot.vline(VLine::new("now", cursor).color(palette.weak));
        });
    let hovered = response
        .response
        .hover_pos()
        .map(|pos| response.transform.value_from_position(pos).x);
    response.response.widget_info(|| named(spec.name));
    readout(ui, recording, hovered, series);
}

/// What a screen reader (and a test) calls a plot.
pub fn named(name: &str) -> egui::WidgetInfo {
    egui::WidgetInfo::labeled(egui::accesskit::Role::Figure, true, name)
}

/// Round, labelled ticks on both axes of `plot`, never "-0" (see [`marks`]).
pub fn with_ticks(plot: Plot<'_>) -> Plot<'_> {
    plot.x_axis_formatter(|mark, _| tick(mark))
        .y_axis_formatter(|mark, _| tick(mark))
        .x_grid_spacer(|input| marks(&input, X_TICK_SPACING, X_TICK_SPACING))
        .y_grid_spacer(|input| marks(&input, Y_TICK_SPACING, Y_TICK_SPACING_MIN))
}

fn key(ui: &mut Ui, palette: &Palette, series: &[Series<'_>]) {
    let entries: Vec<(&str, Color32)> = series
        .iter()
        .enumerate()
        .map(|(k, s)| (s.name.as_str(), palette.series(k)))
        .collect();
    key_row(ui, &entries);
}

/// A colour key above a plot, off its data: a swatch and a name per line, wrapping
/// onto more rows as a long chain needs.
pub fn key_row(ui: &mut Ui, entries: &[(&str, Color32)]) {
    ui.horizontal_wrapped(|ui| {
        let text = ui.visuals().text_color();
        let font = egui::TextStyle::Body.resolve(ui.style());
        let row = ui.text_style_height(&egui::TextStyle::Body);
        for (name, colour) in entries {
            // A swatch and its name are one widget of a known size, so the row wraps
            // before an entry instead of running past the plot (a nested layout's size
            // is known only after it is laid out, too late to wrap).
            let galley = ui
                .painter()
                .layout_no_wrap((*name).to_owned(), font.clone(), text);
            let size = egui::vec2(SWATCH + 4.0 + galley.size().x, row);
            let (rect, response) = ui.allocate_exact_size(size, egui::Sense::hover());
            let swatch = egui::Rect::from_center_size(
                egui::pos2(rect.left() + SWATCH / 2.0, rect.center().y),
                egui::vec2(SWATCH, 3.0),
            );
            ui.painter().rect_filled(swatch, 1.0, *colour);
            let at = egui::pos2(
                rect.left() + SWATCH + 4.0,
                rect.center().y - galley.size().y / 2.0,
            );
            ui.painter().galley(at, galley, text);
            response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Label, true, *name));
        }
    });
}

/// A key entry's colour swatch (points wide).
const SWATCH: f32 = 14.0;

/// "t = 1.25 s, M1 L = 3.2 rad/s, M1 R = …" at the hovered time, or a hint. Always
/// one line at least, so hovering does not shift what lies below.
fn readout(ui: &mut Ui, recording: &Recording, t: Option<f64>, series: &[Series<'_>]) {
    let sample = t.and_then(|t| recording.at(t).map(|r| (t, r)));
    let Some((t, sample)) = sample else {
        ui.weak("Point at the plot to read its values.");
        return;
    };
    let values: Vec<String> = series
        .iter()
        .filter_map(|s| (s.value)(sample).map(|v| format!("{} = {}", s.name, (s.text)(v))))
        .collect();
    ui.label(format!(
        "t = {} s, {}",
        format::num(t.max(0.0), 2),
        values.join(", ")
    ));
}

fn hover_label(pos: &HoverPosition<'_>, names: &[(String, Unit)]) -> Option<String> {
    match pos {
        HoverPosition::NearDataPoint {
            plot_name,
            position,
            ..
        } => {
            let (_, text) = names.iter().find(|(n, _)| n == plot_name)?;
            Some(format!(
                "t = {} s, {plot_name} = {}",
                format::num(position.x, 2),
                text(position.y)
            ))
        }
        HoverPosition::Elsewhere { position } => {
            Some(format!("t = {} s", format::num(position.x, 2)))
        }
    }
}

/// Grid marks a round step apart (1, 2 or 5 × 10ⁿ), the smallest step whose labels
/// stand `spacing` points apart: `egui_plot`'s own steps go up tenfold, which on a short
/// plot of ±3 rad/s left only "0" labelled.
fn marks(input: &GridInput, spacing: f32, closest: f32) -> Vec<GridMark> {
    let (min, max) = input.bounds;
    let per_point = input.base_step_size / BASE_SPACING;
    if !(per_point.is_finite() && per_point > 0.0 && max > min) {
        return Vec::new();
    }
    let step = round_step(per_point * f64::from(spacing));
    let wide = marks_of(min, max, step);
    // A short plot (a squeezed panel): closer labels, as long as egui_plot still shows
    // them, rather than "0" alone.
    if wide.len() < MIN_TICKS && spacing > closest {
        let close = marks_of(min, max, round_step(per_point * f64::from(closest)));
        if close.len() > wide.len() {
            return close;
        }
    }
    wide
}

fn marks_of(min: f64, max: f64, step: f64) -> Vec<GridMark> {
    let (first, last) = ((min / step).ceil(), (max / step).floor());
    // A bound of egui's own making never asks for this many; a bad one gets none.
    if (last - first).is_nan() || last - first > 1000.0 {
        return Vec::new();
    }
    let (first, last) = (first as i64, last as i64);
    (first..=last)
        .map(|i| GridMark {
            value: i as f64 * step,
            step_size: step,
        })
        .collect()
}

/// The smallest of 1, 2, 5 × 10ⁿ at least `at_least`.
fn round_step(at_least: f64) -> f64 {
    let decade = 10f64.powf(at_least.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * decade)
        .find(|s| *s >= at_least * (1.0 - 1e-9))
        .unwrap_or(10.0 * decade)
}

/// A tick's number with as many decimals as its step needs, never "-0".
fn tick(mark: GridMark) -> String {
    let decimals = (-mark.step_size.log10().floor()).clamp(0.0, 6.0) as usize;
    format::num(mark.value, decimals)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_are_round_and_big_enough() {
        for (at_least, step) in [
            (1.9, 2.0),
            (2.0, 2.0),
            (0.031, 0.05),
            (6.0, 10.0),
            (450.0, 500.0),
        ] {
            let got = round_step(at_least);
            assert!((got - step).abs() < 1e-12, "{at_least}: {got}");
        }
    }

    #[test]
    fn a_short_wheel_plot_gets_three_labelled_ticks() {
        // ±3.3 rad/s over 110 points: egui_plot's own steps labelled only 0.
        let per_point = 6.6 / 110.0;
        let marks = marks(
            &GridInput {
                bounds: (-3.3, 3.3),
                base_step_size: per_point * BASE_SPACING,
            },
            Y_TICK_SPACING,
            Y_TICK_SPACING_MIN,
        );
        let labels: Vec<String> = marks.iter().map(|m| tick(*m)).collect();
        assert_eq!(labels, ["-2", "0", "2"]);
    }

    #[test]
    fn a_squeezed_wheel_plot_showed_only_zero() {
        // ±4.6 rad/s over 130 points (the walk-through's page at 1280 x 800): a 30-point
        // spacing needs a step of 5, which labels 0 alone.
        let per_point = 9.2 / 130.0;
        let marks = marks(
            &GridInput {
                bounds: (-4.6, 4.6),
                base_step_size: per_point * BASE_SPACING,
            },
            Y_TICK_SPACING,
            Y_TICK_SPACING_MIN,
        );
        let labels: Vec<String> = marks.iter().map(|m| tick(*m)).collect();
        assert_eq!(labels, ["-4", "-2", "0", "2", "4"]);
        assert!(
            2.0 / per_point >= f64::from(Y_TICK_SPACING_MIN),
            "still shown"
        );
    }

    #[test]
    fn a_short_run_lost_its_time_labels() {
        // 3.3 s over 200 points: two labels 120 points apart, not seven egui_plot hides.
        let per_point = 3.3 / 200.0;
        let input = GridInput {
            bounds: (0.0, 3.3),
            base_step_size: per_point * BASE_SPACING,
        };
        let marks = marks(&input, X_TICK_SPACING, X_TICK_SPACING);
        let labels: Vec<String> = marks.iter().map(|m| tick(*m)).collect();
        assert_eq!(labels, ["0", "2"]);
    }

    #[test]
    fn the_pointers_label_names_the_line_with_units() {
        let names: Vec<(String, Unit)> = vec![("M1 L".to_owned(), |v| {
            format!("{} rad/s", format::num(v, 2))
        })];
        let near = HoverPosition::NearDataPoint {
            plot_name: "M1 L",
            position: egui_plot::PlotPoint::new(1.25, 3.2),
            index: 0,
        };
        assert_eq!(
            hover_label(&near, &names).as_deref(),
            Some("t = 1.25 s, M1 L = 3.20 rad/s")
        );
        let elsewhere = HoverPosition::Elsewhere {
            position: egui_plot::PlotPoint::new(-0.001, 0.0),
        };
        assert_eq!(
            hover_label(&elsewhere, &names).as_deref(),
            Some("t = 0.00 s")
        );
    }

    #[test]
    fn bad_bounds_give_no_marks() {
        for (bounds, base) in [
            ((0.0, 1.0), 0.0),
            ((1.0, 0.0), 0.1),
            ((0.0, f64::NAN), 0.1),
            ((-1e300, 1e300), 1e-300),
        ] {
            assert!(
                marks(
                    &GridInput {
                        bounds,
                        base_step_size: base
                    },
                    30.0,
                    22.0
                )
                .is_empty()
            );
        }
    }
}
