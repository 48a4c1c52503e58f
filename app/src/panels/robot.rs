//! The "Robot" section: the robots on the floor, the selected one's chain front
//! to rear, a palette of modules to drag onto its connectors (the paper's I and II,
//! the gallery's designs and those saved from the module designer), and docking.

use egui::{Button, Frame, RichText, Stroke, Ui};
use omnimod_sim::{MAX_MODULES, ModuleKind, ModuleType};

use super::view::View;
use crate::command::Command;
use crate::state::AppState;
use crate::state::chain_model::{ChainEdit, End};
use crate::state::designer::{DesignerEdit, copy_of};
use crate::state::settings::Theme;
use crate::state::world::{MAX_ROBOTS, World, WorldEdit};
use crate::widgets::palette;

/// The floor's robots, the palette and the selected robot's chain.
#[derive(Debug, Default)]
pub struct RobotPanel {
    /// The selected robot's module the per-module buttons act on.
    module: usize,
}

impl View for RobotPanel {
    fn ui(&mut self, ui: &mut Ui, state: &AppState, commands: &mut Vec<Command>) {
        let world = state.world();
        let mut edit = None;
        robots(ui, world, &mut edit);
        ui.add_space(4.0);
        palette_row(ui, world, &mut edit);
        more_modules(ui, state, &mut edit, commands);
        ui.add_space(4.0);
        chain(ui, world, &mut self.module, &mut edit, commands);
        docking(ui, world, self.module, &mut edit);
        if let Some(edit) = edit {
            // A module added in front moves the selected one back a place.
            if let WorldEdit::Chain(ChainEdit::Add(End::Front, _)) = edit {
                self.module += 1;
            }
            commands.push(Command::Edit(edit));
        }
    }
}

fn chip(ty: &ModuleKind, theme: Theme) -> Button<'static> {
    let (fill, ink) = palette::module_chip(ty, theme);
    Button::new(RichText::new(format!("Module {ty}")).strong().color(ink))
        .fill(fill)
        .min_size(egui::vec2(76.0, 28.0))
}

fn robots(ui: &mut Ui, world: &World, edit: &mut Option<WorldEdit>) {
    if world.bodies.len() > 1 {
        ui.label("Robots on the floor (click one to drive it):");
        ui.horizontal_wrapped(|ui| {
            for (i, body) in world.bodies.iter().enumerate() {
                let names: Vec<&str> = body.robot.modules().iter().map(ModuleKind::name).collect();
                let text = format!("{}: {}", i + 1, names.join(" "));
                if ui.selectable_label(world.selected == i, text).clicked() {
                    *edit = Some(WorldEdit::Select(i));
                }
            }
        });
        if ui.button("Take the selected robot off the floor").clicked() {
            *edit = Some(WorldEdit::RemoveRobot(world.selected));
        }
    }
}

fn palette_row(ui: &mut Ui, world: &World, edit: &mut Option<WorldEdit>) {
    ui.label("Palette: drag a module onto a connector of the chain below.");
    ui.horizontal(|ui| {
        for ty in [ModuleType::I, ModuleType::II].map(ModuleKind::Paper) {
            let id = egui::Id::unique(("palette", ty.name()));
            let theme = palette::theme(ui.ctx());
            ui.dnd_drag_source(id, ty.clone(), |ui| ui.add(chip(&ty, theme)));
        }
    });
    let room = world.bodies.len() < MAX_ROBOTS;
    ui.horizontal_wrapped(|ui| {
        ui.label("Or put one on the floor alone:");
        for ty in [ModuleType::I, ModuleType::II].map(ModuleKind::Paper) {
            let add = ui
                .add_enabled(room, Button::new(format!("Lone {ty}")))
                .on_disabled_hover_text(format!("The floor holds at most {MAX_ROBOTS} robots"));
            if add.clicked() {
                *edit = Some(WorldEdit::AddRobot(ty));
            }
        }
    });
}

/// The gallery's designs and the saved ones: each to drag, add at either end, or
/// put on the floor alone; and the way to the designer.
fn more_modules(
    ui: &mut Ui,
    state: &AppState,
    edit: &mut Option<WorldEdit>,
    commands: &mut Vec<Command>,
) {
    let world = state.world();
    let room = world.selected().robot.modules().len() < MAX_MODULES;
    let floor_room = world.bodies.len() < MAX_ROBOTS;
    if ui
        .button("Module designer…")
        .on_hover_text("Place wheels of any kind and angle on a module of your own, and see its J")
        .clicked()
    {
        commands.push(Command::ShowDesigner);
    }
    egui::CollapsingHeader::new("More modules: the gallery and your designs")
        .id_salt("more_modules")
        .show(ui, |ui| {
            let theme = palette::theme(ui.ctx());
            let kinds = state.palette_kinds();
            for ty in kinds.iter().filter(|k| k.paper().is_none()) {
                ui.horizontal_wrapped(|ui| {
                    let id = egui::Id::unique(("palette", ty.name()));
                    ui.dnd_drag_source(id, ty.clone(), |ui| ui.add(chip(ty, theme)));
                    for end in [End::Front, End::Rear] {
                        let at = if end == End::Front { "front" } else { "rear" };
                        let add = ui
                            .add_enabled(room, Button::new(format!("Add {ty} at {at}")))
                            .on_disabled_hover_text(format!(
                                "A chain has at most {MAX_MODULES} modules"
                            ));
                        if add.clicked() {
                            *edit = Some(WorldEdit::Chain(ChainEdit::Add(end, ty.clone())));
                        }
                    }
                    let lone = ui
                        .add_enabled(floor_room, Button::new(format!("Lone {ty}")))
                        .on_disabled_hover_text(format!(
                            "The floor holds at most {MAX_ROBOTS} robots"
                        ));
                    if lone.clicked() {
                        *edit = Some(WorldEdit::AddRobot(ty.clone()));
                    }
                });
            }
            if state.saved_designs().is_empty() {
                ui.weak("Designs you save from the module designer come here.");
            }
        });
}

fn chain(
    ui: &mut Ui,
    world: &World,
    module: &mut usize,
    edit: &mut Option<WorldEdit>,
    commands: &mut Vec<Command>,
) {
    let robot = &world.selected().robot;
    let modules = robot.modules();
    let n = modules.len();
    *module = (*module).min(n.saturating_sub(1));
    let wheels = robot.wheels().len();
    let mecanum = modules.iter().all(|m| m.paper().is_some());
    ui.label(format!(
        "Robot {}: {n} module{} and {wheels} {}wheel{}, front (M1) to rear:",
        world.selected + 1,
        if n == 1 { "" } else { "s" },
        if mecanum { "Mecanum " } else { "driven " },
        if wheels == 1 { "" } else { "s" },
    ));
    let room = n < MAX_MODULES;
    ui.horizontal_wrapped(|ui| {
        drop_zone(ui, "drop at front", room, End::Front, edit);
        for (k, ty) in modules.iter().enumerate() {
            // The type's colour fills the button (as in the scene); the selection is the outline.
            let outline = if *module == k {
                Stroke::new(2.5, ui.visuals().strong_text_color())
            } else {
                Stroke::NONE
            };
            let (fill, ink) = palette::module_chip(ty, palette::theme(ui.ctx()));
            let text = RichText::new(ty.name()).strong().color(ink);
            let button = ui
                .add(
                    Button::new(text)
                        .fill(fill)
                        .stroke(outline)
                        .min_size(egui::vec2(32.0, 28.0)),
                )
                .on_hover_text(format!("M{}: module {ty}", k + 1));
            if button.clicked() {
                *module = k;
            }
        }
        drop_zone(ui, "drop at rear", room, End::Rear, edit);
    });

    let ty = modules
        .get(*module)
        .cloned()
        .unwrap_or(ModuleKind::Paper(ModuleType::I));
    ui.horizontal_wrapped(|ui| {
        ui.label(format!("M{} (type {ty}):", *module + 1));
        if ty.paper().is_some()
            && ui
                .button(format!("Make it {}", ty.mirrored()))
                .on_hover_text("Mirror its rollers: I <-> II")
                .clicked()
        {
            *edit = Some(WorldEdit::Chain(ChainEdit::Swap(*module)));
        }
        if ui
            .button("Open in the designer")
            .on_hover_text(
                "Edit this module's wheels in the module designer (a built-in one as a copy of your own)",
            )
            .clicked()
        {
            // The chain holds each module's design already resolved at its geometry.
            if let Some(design) = robot.chain().designs().get(*module) {
                commands.push(Command::Designer(DesignerEdit::Start(copy_of(design))));
            }
            commands.push(Command::ShowDesigner);
        }
        if ui
            .add_enabled(*module > 0, Button::new("Move forward"))
            .clicked()
        {
            *edit = Some(WorldEdit::Chain(ChainEdit::MoveForward(*module)));
            *module -= 1;
        }
        if ui
            .add_enabled(*module + 1 < n, Button::new("Move back"))
            .clicked()
        {
            *edit = Some(WorldEdit::Chain(ChainEdit::MoveForward(*module + 1)));
            *module += 1;
        }
        let remove = ui
            .add_enabled(n > 1, Button::new("Remove"))
            .on_disabled_hover_text("A chain keeps at least one module");
        if remove.clicked() {
            *edit = Some(WorldEdit::Chain(ChainEdit::Remove(*module)));
        }
    });
    egui::Grid::new("chain_add").num_columns(2).show(ui, |ui| {
        for end in [End::Front, End::Rear] {
            for ty in [ModuleType::I, ModuleType::II].map(ModuleKind::Paper) {
                let at = if end == End::Front { "front" } else { "rear" };
                let add = ui
                    .add_enabled(room, Button::new(format!("Add {ty} at {at}")))
                    .on_disabled_hover_text(format!("A chain has at most {MAX_MODULES} modules"));
                if add.clicked() {
                    *edit = Some(WorldEdit::Chain(ChainEdit::Add(end, ty)));
                }
            }
            ui.end_row();
        }
    });
}

/// A connector a palette module can be dropped on.
fn drop_zone(ui: &mut Ui, label: &str, room: bool, end: End, edit: &mut Option<WorldEdit>) {
    let frame = Frame::default()
        .inner_margin(6.0)
        .stroke(Stroke::new(1.0, ui.visuals().weak_text_color()))
        .corner_radius(4.0);
    let (_, dropped) = ui.dnd_drop_zone::<ModuleKind, ()>(frame, |ui| {
        ui.weak(label);
    });
    if let Some(ty) = dropped
        && room
    {
        *edit = Some(WorldEdit::Chain(ChainEdit::Add(
            end,
            ModuleKind::clone(&ty),
        )));
    }
}

fn docking(ui: &mut Ui, world: &World, module: usize, edit: &mut Option<WorldEdit>) {
    let me = world.selected;
    if module > 0 {
        let undock = ui
            .button(format!(
                "Undock: split between M{module} and M{}",
                module + 1
            ))
            .on_hover_text("The latch arms turn back: casters down, the rear part backs away");
        if undock.clicked() {
            *edit = Some(WorldEdit::Undock {
                robot: me,
                at: module,
            });
        }
    }
    if world.bodies.len() < 2 {
        return;
    }
    let d = world.params().docking;
    ui.label(format!(
        "Docking: the rear module must come from behind, in capture (heading within {}°, \
         sideways within {} mm, connectors within {} mm, closing under {} mm/s). \
         Auto-dock drives it there.",
        d.heading, d.lateral, d.gap, d.approach_speed
    ));
    if let Some(phase) = world.auto_dock_phase(me) {
        ui.weak(format!("Auto-dock: {phase:?}"));
    }
    for (i, _) in world.bodies.iter().enumerate().filter(|(i, _)| *i != me) {
        ui.horizontal_wrapped(|ui| {
            if ui.button(format!("behind robot {}", i + 1)).clicked() {
                *edit = Some(WorldEdit::Dock { front: i, rear: me });
            }
            if ui.button(format!("in front of robot {}", i + 1)).clicked() {
                *edit = Some(WorldEdit::Dock { front: me, rear: i });
            }
            if ui
                .button(format!("Auto-dock behind robot {}", i + 1))
                .on_hover_text("Drive this robot into the rear connector of that one, then dock")
                .clicked()
            {
                *edit = Some(WorldEdit::AutoDock { front: i, rear: me });
            }
        });
    }
}
