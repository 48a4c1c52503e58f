//! The module designer's edits and the palette of modules: the paper's I and II,
//! the gallery's designs and the ones saved from the designer.
//!
//! One name, one design: a saved design that takes the name of one the floor uses
//! replaces it on the floor too (an edit Undo takes back, with the palette's copy),
//! and a file or link whose design has a saved design's name but other wheels
//! brings it under a name of its own. So a chain never holds two designs of one
//! name, and a file written from it names each design once.

use std::sync::Arc;

use omnimod_sim::design::{GALLERY, designs_of, gallery, gallery_design};
use omnimod_sim::{Chain, Design, Geometry, ModuleKind, ModuleType, Scenario};

use super::AppState;
use super::designer::{Designer, DesignerEdit};
use super::history::EditKind;
use super::notice::Notice;

/// Most designs the palette keeps besides the gallery's: with the gallery's they
/// fit in one scenario file (`omnimod_sim::scenario::MAX_DESIGNS`).
pub const MAX_SAVED: usize = 24;

/// Whether `name` is one of the built-in designs (the paper's or the gallery's).
pub fn built_in(name: &str) -> bool {
    GALLERY.contains(&name) || ModuleType::parse(name).is_some()
}

/// Why `designs` cannot be the palette's saved designs, if they cannot: each
/// admissible, named apart from the built-ins and from each other, at most [`MAX_SAVED`].
pub fn check_palette(designs: &[Design]) -> Result<(), String> {
    if designs.len() > MAX_SAVED {
        return Err(format!(
            "{} saved designs, at most {MAX_SAVED}",
            designs.len()
        ));
    }
    for (i, d) in designs.iter().enumerate() {
        d.validate()
            .map_err(|e| format!("saved design {}: {e}", i + 1))?;
        if built_in(&d.name) {
            return Err(format!(
                "saved design {}: {:?} is a built-in name",
                i + 1,
                d.name
            ));
        }
        if designs[..i].iter().any(|e| e.name == d.name) {
            return Err(format!("two saved designs are called {:?}", d.name));
        }
    }
    Ok(())
}

/// `base`, or `base 2`, `base 3`, ... : the first that `taken` does not refuse (40 characters at most).
fn unique_name(base: &str, taken: impl Fn(&str) -> bool) -> String {
    let base: String = base.chars().take(36).collect();
    (2..)
        .map(|n| format!("{base} {n}"))
        .find(|n| !taken(n))
        .unwrap_or(base)
}

impl AppState {
    pub fn designer(&self) -> &Designer {
        &self.designer
    }

    /// The designs saved from the designer, in the order they were first saved.
    pub fn saved_designs(&self) -> &[Design] {
        &self.palette
    }

    /// Every module the palette offers: I, II, the gallery's others, then the saved ones.
    pub fn palette_kinds(&self) -> Vec<ModuleKind> {
        let g = Geometry::default();
        let mut kinds = vec![
            ModuleKind::Paper(ModuleType::I),
            ModuleKind::Paper(ModuleType::II),
        ];
        kinds.extend(
            gallery(&g)
                .into_iter()
                .filter(|d| ModuleType::parse(&d.name).is_none())
                .map(ModuleKind::from),
        );
        kinds.extend(self.palette.iter().cloned().map(ModuleKind::from));
        kinds
    }

    /// Applies one of the designer's edits: it changes only the design being edited.
    pub fn designer_edit(&mut self, edit: DesignerEdit) {
        self.designer.apply(edit);
    }

    /// Puts the saved designs back (a restart): those the floor uses take the floor's wheels.
    pub fn set_saved_designs(&mut self, designs: Vec<Design>) {
        self.palette = designs;
        self.palette.truncate(MAX_SAVED);
        self.sync_palette_with_floor();
    }

    /// The designs the floor's robots use besides the paper's, each once.
    fn floor_designs(&self) -> Vec<Design> {
        designs_of(self.world.bodies.iter().flat_map(|b| b.robot.modules()))
    }

    /// A saved design whose name the floor uses with other wheels takes the floor's
    /// (after an undo of a save that changed the floor).
    pub(super) fn sync_palette_with_floor(&mut self) {
        for d in self.floor_designs() {
            if let Some(p) = self.palette.iter_mut().find(|p| p.name == d.name) {
                *p = d;
            }
        }
    }

    /// Whether adding `kind` would give the floor two designs of one name.
    pub(super) fn clashes_on_floor(&self, kind: &ModuleKind) -> Option<String> {
        let ModuleKind::Design(d) = kind else {
            return None;
        };
        self.floor_designs()
            .iter()
            .any(|f| f.name == d.name && f != d.as_ref())
            .then(|| {
                format!(
                    "the floor already has another design called {:?}; save this one under another name",
                    d.name
                )
            })
    }

    /// Saves the design being edited to the palette. A design that is not admissible,
    /// or takes a built-in name, is refused and nothing changes; one that takes a
    /// saved design's name replaces it, on the floor too.
    pub fn save_design(&mut self) {
        let mut design = self.designer.design().clone();
        design.name = design.name.trim().to_owned();
        // Said in the designer's window, where the student looks; the floor is unchanged.
        let refuse = |state: &mut Self, why: String| {
            state
                .designer
                .say(format!("The design was not saved: {why}."), true);
        };
        if let Err(e) = design.validate() {
            return refuse(self, e.to_string());
        }
        let name = design.name.clone();
        if built_in(&name) {
            return refuse(
                self,
                format!("{name:?} is a built-in design; give yours another name"),
            );
        }
        let at = self.palette.iter().position(|d| d.name == name);
        if at.is_none() && self.palette.len() >= MAX_SAVED {
            return refuse(
                self,
                format!(
                    "the palette holds {MAX_SAVED} saved designs; save over one of them by its name"
                ),
            );
        }
        if at.is_some_and(|i| self.palette[i] == design) {
            self.designer
                .say(format!("\"{name}\" is in the palette as it is."), false);
            return;
        }
        let changed = self.replace_on_floor(&design);
        match at {
            Some(i) => self.palette[i] = design,
            None => self.palette.push(design),
        }
        let mut text = format!(
            "Saved \"{name}\" to the palette: drag it onto a connector in the Robot panel."
        );
        if changed > 0 {
            text = format!(
                "Saved \"{name}\" to the palette; the {changed} module{} of it on the floor now use{} it.",
                if changed == 1 { "" } else { "s" },
                if changed == 1 { "s" } else { "" },
            );
        }
        // A change of the floor is also said on the notice line, with Undo.
        if changed > 0 {
            self.notify(Notice::new(text.clone(), false).with_undo());
        }
        self.designer.say(text, false);
    }

    /// Gives every module of `design`'s name on the floor its wheels; how many changed.
    /// The floor before is kept for Undo.
    fn replace_on_floor(&mut self, design: &Design) -> usize {
        let new = ModuleKind::Design(Arc::new(design.clone()));
        let before = self.floorplan();
        let mut plan = before.clone();
        let mut changed = 0;
        for (chain, _) in &mut plan.bodies {
            let uses = |m: &ModuleKind| matches!(m, ModuleKind::Design(d) if d.name == design.name && d.as_ref() != design);
            let n = chain.modules().iter().filter(|m| uses(m)).count();
            if n == 0 {
                continue;
            }
            let modules: Vec<ModuleKind> = chain
                .modules()
                .iter()
                .map(|m| if uses(m) { new.clone() } else { m.clone() })
                .collect();
            match Chain::new(modules, chain.geometry()) {
                Ok(c) => {
                    *chain = c;
                    changed += n;
                }
                Err(e) => log::warn!("design {:?} not put on the floor: {e}", design.name),
            }
        }
        if changed > 0 {
            self.remember(
                EditKind::Robots,
                format!("save the design \"{}\"", design.name),
                before,
            );
            self.restore(plan);
        }
        changed
    }

    /// Adds the designs a scenario brings to the palette, renaming in the scenario
    /// any whose name a different saved or built-in design has.
    pub(super) fn take_designs(&mut self, scenario: &mut Scenario) {
        let g = Geometry::default();
        let mut renamed: Vec<(String, Arc<Design>)> = Vec::new();
        let mut fix = |chain: &mut Chain, palette: &mut Vec<Design>| {
            let mut changed = false;
            let modules: Vec<ModuleKind> = chain
                .modules()
                .iter()
                .map(|m| {
                    let ModuleKind::Design(d) = m else {
                        return m.clone();
                    };
                    if let Some((_, new)) = renamed.iter().find(|(old, _)| *old == d.name) {
                        changed = true;
                        return ModuleKind::Design(Arc::clone(new));
                    }
                    let gallery_copy = gallery_design(&d.name, &g).is_some_and(|e| e == **d);
                    if gallery_copy || palette.iter().any(|p| p == d.as_ref()) {
                        return m.clone();
                    }
                    let taken = |n: &str| built_in(n) || palette.iter().any(|p| p.name == n);
                    if !taken(&d.name) {
                        if palette.len() < MAX_SAVED {
                            palette.push(Design::clone(d));
                        }
                        return m.clone();
                    }
                    let mut own = Design::clone(d);
                    own.name = unique_name(&d.name, taken);
                    if palette.len() < MAX_SAVED {
                        palette.push(own.clone());
                    }
                    let own = Arc::new(own);
                    renamed.push((d.name.clone(), Arc::clone(&own)));
                    changed = true;
                    ModuleKind::Design(own)
                })
                .collect();
            if changed {
                match Chain::new(modules, chain.geometry()) {
                    Ok(c) => *chain = c,
                    Err(e) => log::warn!("a renamed design was refused: {e}"),
                }
            }
        };
        fix(&mut scenario.chain, &mut self.palette);
        for (chain, _) in &mut scenario.floor.robots {
            fix(chain, &mut self.palette);
        }
    }
}

#[allow(clippy::expect_used)]
#[cfg(test)]
mod tests {
    use omnimod_sim::glam::DVec2;

    use super::*;
    use crate::state::chain_model::{ChainEdit, End};
    use crate::state::world::WorldEdit;

    fn design_named(name: &str) -> Design {
        let mut d = gallery_design("omni-3", &Geometry::default()).expect("omni-3");
        d.name = name.to_owned();
        d
    }

    fn saved(state: &mut AppState, design: Design) {
        state.designer_edit(DesignerEdit::Start(design));
        state.save_design();
    }

    #[test]
    fn a_saved_design_joins_the_palette_and_a_chain() {
        let mut s = AppState::default();
        saved(&mut s, design_named("tri"));
        assert_eq!(s.saved_designs().len(), 1);
        let kinds = s.palette_kinds();
        assert_eq!(kinds.len(), 2 + 6 + 1);
        assert_eq!(kinds[0], ModuleType::I);
        assert_eq!(kinds[2].name(), "omni");
        let tri = kinds.last().cloned().expect("tri");
        assert_eq!(tri.name(), "tri");
        let rows = s.robot().kinematics().jacobian().rows().len();
        s.edit(WorldEdit::Chain(ChainEdit::Add(End::Rear, tri)));
        assert_eq!(s.robot().modules().len(), 3);
        assert_eq!(s.robot().kinematics().jacobian().rows().len(), rows + 3);
    }

    #[test]
    fn a_refused_design_changes_nothing_and_says_why() {
        let mut s = AppState::default();
        saved(&mut s, design_named("omni"));
        assert!(s.saved_designs().is_empty());
        let said = |s: &AppState, what: &str| {
            s.designer()
                .message()
                .is_some_and(|m| m.error && m.text.contains(what))
        };
        assert!(said(&s, "built-in"));
        saved(&mut s, design_named(""));
        assert!(s.saved_designs().is_empty());
        assert!(said(&s, "name"));
        // A design cannot be brought to 90 deg rollers through the designer; a file's could.
        let mut bad = design_named("steep");
        if let omnimod_sim::WheelSpec::Swedish { gamma, .. } = &mut bad.wheels[0] {
            *gamma = std::f64::consts::FRAC_PI_2;
        }
        saved(&mut s, bad);
        assert!(s.saved_designs().is_empty());
        assert!(said(&s, "wheels[0].gamma"));
        assert_eq!(s.undo_label(), None, "nothing to undo");
    }

    #[test]
    fn saving_over_a_design_the_floor_uses_changes_the_floor_and_undo_takes_it_back() {
        let mut s = AppState::default();
        saved(&mut s, design_named("tri"));
        let tri = s.palette_kinds().pop().expect("tri");
        s.edit(WorldEdit::AddRobot(tri));
        let robot = s.world().selected;
        let mut moved = design_named("tri");
        moved.wheels[0].set_position(DVec2::new(10.0, 80.0));
        saved(&mut s, moved.clone());
        assert_eq!(s.saved_designs(), [moved.clone()]);
        let on_floor = &s.world().bodies[robot].robot;
        assert_eq!(on_floor.chain().designs()[0].as_ref(), &moved);
        assert!(s.undo_label().is_some_and(|l| l.contains("tri")));
        s.undo();
        let back = &s.world().bodies[robot].robot;
        assert_eq!(back.chain().designs()[0].as_ref(), &design_named("tri"));
        // The palette's copy follows the floor: one name, one design.
        assert_eq!(s.saved_designs(), [design_named("tri")]);
        s.redo();
        assert_eq!(s.saved_designs(), [moved]);
    }

    #[test]
    fn a_scenario_brings_its_designs_into_the_palette() -> Result<(), String> {
        let mut s = AppState::default();
        saved(&mut s, design_named("tri"));
        let tri = s.palette_kinds().pop().ok_or("tri")?;
        s.edit(WorldEdit::Chain(ChainEdit::Add(End::Rear, tri)));
        let text = s.scenario().to_json();
        // A new session, with another design of that name saved.
        let mut other = AppState::default();
        let mut mine = design_named("tri");
        mine.wheels.pop();
        saved(&mut other, mine.clone());
        let scenario = Scenario::from_json(&text).map_err(|e| e.to_string())?;
        other.replace_with(scenario, "a file");
        let modules = other.robot().modules();
        assert_eq!(modules.len(), 3);
        // The file's design came in under a name of its own; the student's stays.
        assert_eq!(modules[2].name(), "tri 2");
        assert_eq!(other.saved_designs()[0], mine);
        assert_eq!(other.saved_designs()[1].name, "tri 2");
        assert_eq!(other.saved_designs()[1].wheels, design_named("tri").wheels);
        // A fresh session takes it under its own name.
        let mut fresh = AppState::default();
        fresh.replace_with(
            Scenario::from_json(&text).map_err(|e| e.to_string())?,
            "a file",
        );
        assert_eq!(fresh.saved_designs(), [design_named("tri")]);
        assert_eq!(fresh.robot().modules()[2].name(), "tri");
        Ok(())
    }

    #[test]
    fn gallery_designs_in_a_scenario_stay_out_of_the_saved_ones() -> Result<(), String> {
        let mut s = AppState::default();
        let omni = s.palette_kinds()[2].clone();
        s.edit(WorldEdit::Chain(ChainEdit::Add(End::Rear, omni)));
        let text = s.scenario().to_json();
        let mut other = AppState::default();
        other.replace_with(
            Scenario::from_json(&text).map_err(|e| e.to_string())?,
            "a file",
        );
        assert!(other.saved_designs().is_empty());
        assert_eq!(other.robot().modules()[2].name(), "omni");
        Ok(())
    }

    #[test]
    fn a_second_design_of_a_floor_name_is_refused() {
        let mut s = AppState::default();
        saved(&mut s, design_named("tri"));
        let tri = s.palette_kinds().pop().expect("tri");
        s.edit(WorldEdit::Chain(ChainEdit::Add(End::Rear, tri)));
        let mut other = design_named("tri");
        other.wheels.pop();
        let before = s.robot().modules().len();
        s.edit(WorldEdit::Chain(ChainEdit::Add(End::Rear, other.into())));
        assert_eq!(s.robot().modules().len(), before);
        assert!(
            s.notice()
                .is_some_and(|n| n.error && n.text.contains("another design"))
        );
    }

    #[test]
    fn the_palette_check_refuses_what_a_record_must_not_hold() {
        assert!(check_palette(&[design_named("a"), design_named("b")]).is_ok());
        assert!(check_palette(&[design_named("a"), design_named("a")]).is_err());
        assert!(check_palette(&[design_named("II")]).is_err());
        assert!(check_palette(&vec![design_named("a"); MAX_SAVED + 1]).is_err());
    }

    #[test]
    fn unique_names_count_up() {
        assert_eq!(unique_name("tri", |n| n == "tri" || n == "tri 2"), "tri 3");
    }
}
