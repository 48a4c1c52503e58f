//! What survives a restart: the robots on the floor, the routine, the drive input,
//! the settings and the designs saved to the palette, in one versioned JSON record under
//! eframe's app key. The desktop also reads the RON record of version 2 that builds
//! before this one wrote (eframe's own format, which the web page no longer carries: its
//! parser was 60 KB of the download); one from before the palette reads as none saved.
//!
//! A record this build cannot use (damaged, out of range, another version) is not
//! half-used: the app starts from the defaults, and the record is kept aside under
//! [`UNREADABLE_KEY`] when the first new one replaces it, so nothing is lost with it.

use omnimod_sim::design::{designs_of, kind_named};
use omnimod_sim::{Design, MAX_MODULES, Pose, Preset, Scenario, Segment, Twist, limits};
use serde::{Deserialize, Serialize};

use crate::state::chain_model::ChainModel;
use crate::state::designing::check_palette;
use crate::state::drive::DriveInput;
use crate::state::settings::Settings;
use crate::state::world::{Body, MAX_ROBOTS, World};
use crate::state::{AppState, Tab};

/// This build writes and reads version 3 (JSON); anything else falls back to the defaults.
pub const VERSION: u32 = 3;

/// The RON record older builds wrote, which the desktop still reads.
#[cfg(not(target_arch = "wasm32"))]
const RON_VERSION: u32 = 2;

/// Where the last record this build could not read is kept (a later build, or a
/// teacher, may still read it). Written only when a new record replaces it.
pub const UNREADABLE_KEY: &str = "omnimod.unreadable";

/// The longest record read (bytes). The largest the app writes, 16 robots of 64
/// modules and 1000 segments of 128 wheel speeds, is under 4 MiB; a longer one is
/// damage, and parsing it could take memory without bound.
pub const MAX_RECORD_BYTES: usize = 8 << 20;

/// What survives a reload: the robots on the floor, the routine, the drive input, the settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Saved {
    pub version: u32,
    /// Each robot's modules front to rear (named: `I`, `II` or a design), and its pose.
    pub robots: Vec<(Vec<String>, Pose)>,
    /// The designs the robots use besides the paper's.
    #[serde(default)]
    pub designs: Vec<Design>,
    /// The designs saved to the palette from the designer (a record from before
    /// the designer has none).
    #[serde(default)]
    pub palette: Vec<Design>,
    pub selected: usize,
    pub routine: Vec<Segment>,
    pub input: DriveInput,
    pub settings: Settings,
    pub tab: Tab,
}

/// The state a fresh start or an unreadable record gives.
#[derive(Debug)]
pub struct Restored {
    pub world: World,
    pub routine: Vec<Segment>,
    pub input: DriveInput,
    pub settings: Settings,
    pub tab: Tab,
    /// The designs saved to the palette.
    pub palette: Vec<Design>,
    /// Why the saved record could not be used, when there was one: the app may say
    /// so (its text is kept under [`UNREADABLE_KEY`] at the next save).
    pub unreadable: Option<String>,
}

impl Default for Restored {
    fn default() -> Self {
        Self {
            world: World::default(),
            routine: Preset::Paper2.routine(omnimod_sim::PAPER_SEGMENT_S),
            input: DriveInput::default(),
            settings: Settings::default(),
            tab: Tab::Drive,
            palette: Vec::new(),
            unreadable: None,
        }
    }
}

impl Restored {
    /// The app's state this record gives (the progress is restored apart).
    pub fn into_state(self) -> AppState {
        let mut state = AppState::new(
            self.world,
            self.routine,
            self.input,
            self.settings,
            self.tab,
        );
        state.set_saved_designs(self.palette);
        state
    }
}

impl Saved {
    pub fn capture(
        world: &World,
        routine: &[Segment],
        input: &DriveInput,
        settings: Settings,
        tab: Tab,
    ) -> Self {
        Self {
            version: VERSION,
            robots: world
                .bodies
                .iter()
                .map(|b| {
                    let names = b.robot.modules().iter().map(|m| m.name().to_owned());
                    (names.collect(), b.track.pose())
                })
                .collect(),
            designs: designs_of(world.bodies.iter().flat_map(|b| b.robot.modules())),
            selected: world.selected,
            routine: routine.to_vec(),
            input: input.clone(),
            settings,
            tab,
            palette: Vec::new(),
        }
    }

    /// The record with the palette's saved designs.
    #[must_use]
    pub fn with_palette(mut self, designs: &[Design]) -> Self {
        self.palette = designs.to_vec();
        self
    }

    /// The state to start with. Anything unreadable, out of range or of another version
    /// falls back to the defaults, whole: half a restored state would confuse more than none.
    pub fn restore(storage: Option<&dyn eframe::Storage>) -> Restored {
        let Some(text) = storage.and_then(|s| s.get_string(eframe::APP_KEY)) else {
            return Restored::default();
        };
        Self::read(&text).unwrap_or_else(|why| {
            log::warn!("ignoring the saved state ({why}); it is kept under {UNREADABLE_KEY}");
            Restored {
                unreadable: Some(why),
                ..Restored::default()
            }
        })
    }

    /// The state a record's text holds, or why this build cannot use it.
    pub fn read(text: &str) -> Result<Restored, String> {
        if text.len() > MAX_RECORD_BYTES {
            return Err(format!(
                "the record has {} bytes, at most {MAX_RECORD_BYTES}",
                text.len()
            ));
        }
        if let Ok(saved) = serde_json::from_str::<Self>(text) {
            return saved.into_restored();
        }
        if let Some(restored) = Self::read_ron(text) {
            return restored;
        }
        // Tell an older or newer build's record from a damaged one, where it says.
        Err(match serde_json::from_str::<VersionOnly>(text) {
            Ok(v) if v.version != VERSION => {
                format!("version {}, this build reads {VERSION}", v.version)
            }
            _ => "the record is damaged or not in this build's format".to_owned(),
        })
    }

    /// A RON record of version 2, as the builds before JSON wrote it.
    #[cfg(not(target_arch = "wasm32"))]
    fn read_ron(text: &str) -> Option<Result<Restored, String>> {
        let mut saved = eframe::get_value::<Self>(&OneRecord(text), eframe::APP_KEY)?;
        if saved.version != RON_VERSION {
            return None;
        }
        saved.version = VERSION;
        Some(saved.into_restored())
    }

    /// The page never read RON records from localStorage well enough to keep the parser:
    /// one is kept aside like any unreadable record.
    #[cfg(target_arch = "wasm32")]
    fn read_ron(_text: &str) -> Option<Result<Restored, String>> {
        None
    }

    fn into_restored(self) -> Result<Restored, String> {
        if self.version != VERSION {
            return Err(format!(
                "version {}, this build reads {VERSION}",
                self.version
            ));
        }
        if self.robots.is_empty() || self.robots.len() > MAX_ROBOTS {
            return Err(format!("{} robots", self.robots.len()));
        }
        check_palette(&self.palette)?;
        let mut bodies = Vec::new();
        let g = omnimod_sim::Geometry::default();
        for (names, pose) in self.robots {
            let modules = names
                .iter()
                .map(|n| kind_named(n, &self.designs, &g).ok_or_else(|| format!("no module {n:?}")))
                .collect::<Result<Vec<_>, _>>()?;
            let robot = ChainModel::new(modules).map_err(|e| e.to_string())?;
            if !pose.is_finite()
                || pose.x.abs() > limits::POSITION
                || pose.y.abs() > limits::POSITION
                || pose.theta.abs() > limits::HEADING
            {
                return Err("a pose is out of range".to_owned());
            }
            bodies.push(Body::new(robot, pose));
        }
        // The routine passes the same checks as a scenario file's.
        let check = Scenario {
            routine: self.routine.clone(),
            ..Scenario::preset(Preset::Paper2, omnimod_sim::PAPER_SEGMENT_S)
        };
        if !self.routine.is_empty() {
            check.validate().map_err(|e| e.to_string())?;
        }
        let mut input = self.input;
        // The app opens at rest: what drove the robot last time waits for the student.
        input.twist = Twist::ZERO;
        // No chain has more wheels; the drive fits the list to the chain anyway.
        input.wheels.truncate(2 * MAX_MODULES);
        input.wheels.iter_mut().for_each(|w| *w = 0.0);
        let selected = self.selected.min(bodies.len() - 1);
        Ok(Restored {
            world: World::from_bodies(bodies, selected),
            routine: self.routine,
            input,
            settings: self.settings,
            tab: self.tab,
            palette: self.palette,
            unreadable: None,
        })
    }

    /// Writes the record, first keeping aside the one it replaces if this build could
    /// not read it. Saves come every 30 s or so: reading the old record costs little.
    pub fn store(&self, storage: &mut dyn eframe::Storage) {
        if let Some(old) = storage.get_string(eframe::APP_KEY)
            && Self::read(&old).is_err()
        {
            storage.set_string(UNREADABLE_KEY, old);
        }
        match serde_json::to_string(self) {
            Ok(text) => storage.set_string(eframe::APP_KEY, text),
            Err(e) => log::warn!("the state was not saved: {e}"),
        }
    }
}

/// Enough of any version's record to say which version it is.
#[derive(Deserialize)]
struct VersionOnly {
    version: u32,
}

/// One record's text as a storage, so eframe's own reader (RON) parses it.
#[cfg(not(target_arch = "wasm32"))]
struct OneRecord<'a>(&'a str);

#[cfg(not(target_arch = "wasm32"))]
impl eframe::Storage for OneRecord<'_> {
    fn get_string(&self, key: &str) -> Option<String> {
        (key == eframe::APP_KEY).then(|| self.0.to_owned())
    }
    fn set_string(&mut self, _key: &str, _value: String) {}
    fn remove_string(&mut self, _key: &str) {}
    fn flush(&mut self) {}
}

#[cfg(test)]
mod tests {
    use eframe::Storage as _;
    use omnimod_sim::{ModuleKind, ModuleType};

    use super::*;

    use crate::io::memory_storage::MemoryStorage;
    use crate::state::drive::{DEFAULT_TWIST, clamp_twist};

    #[test]
    fn a_saved_floor_comes_back() -> Result<(), omnimod_sim::ModelError> {
        let mut storage = MemoryStorage::default();
        let mut world = World::new(
            ChainModel::new(vec![ModuleType::II, ModuleType::I, ModuleType::I])?,
            Pose::new(5.0, 6.0, 0.7),
        );
        assert_eq!(
            world.apply(crate::state::world::WorldEdit::AddRobot(
                ModuleType::I.into()
            )),
            Ok(())
        );
        let mut input = DriveInput::default();
        input.twist = Twist::new(10.0, -20.0, 0.5);
        let routine = Preset::Paper3.routine(2.0);
        Saved::capture(&world, &routine, &input, Settings::default(), Tab::Routine)
            .store(&mut storage);
        let back = Saved::restore(Some(&storage));
        assert_eq!(back.world.bodies.len(), 2);
        assert_eq!(
            back.world.bodies[0].robot.modules(),
            [ModuleType::II, ModuleType::I, ModuleType::I]
        );
        assert_eq!(back.world.bodies[0].track.pose(), Pose::new(5.0, 6.0, 0.7));
        assert_eq!(back.world.selected, 1);
        // The robot opens at rest, whatever drove it when the page closed.
        assert_eq!(back.input.twist, Twist::ZERO);
        assert_eq!(back.routine, routine);
        assert_eq!(back.tab, Tab::Routine);
        Ok(())
    }

    #[test]
    fn unreadable_state_falls_back_to_the_defaults() {
        let mut storage = MemoryStorage::default();
        storage
            .0
            .insert(eframe::APP_KEY.to_owned(), "not json at all".to_owned());
        let back = Saved::restore(Some(&storage));
        assert_eq!(
            back.world.selected().robot.modules(),
            [ModuleType::I, ModuleType::II]
        );
        assert_eq!(back.input.twist, DEFAULT_TWIST);

        let world = World::default();
        let mut bad = Saved::capture(
            &world,
            &[],
            &DriveInput::default(),
            Settings::default(),
            Tab::Drive,
        );
        bad.robots[0].0.clear();
        bad.store(&mut storage);
        assert_eq!(
            Saved::restore(Some(&storage))
                .world
                .selected()
                .robot
                .modules()
                .len(),
            2
        );
        let mut old = Saved::capture(
            &world,
            &[],
            &DriveInput::default(),
            Settings::default(),
            Tab::Drive,
        );
        old.version = 1;
        old.robots[0].0 = vec!["I".to_owned()];
        old.store(&mut storage);
        assert_eq!(
            Saved::restore(Some(&storage))
                .world
                .selected()
                .robot
                .modules()
                .len(),
            2
        );
        assert_eq!(
            Saved::restore(None).world.selected().robot.modules().len(),
            2
        );
    }

    /// The record a restored state saves again.
    fn recaptured(back: &Restored) -> Saved {
        Saved::capture(
            &back.world,
            &back.routine,
            &back.input,
            back.settings,
            back.tab,
        )
    }

    /// The default floor with a lone module II added.
    fn default_and_a_lone_ii() -> World {
        let mut world = World::default();
        assert_eq!(
            world.apply(crate::state::world::WorldEdit::AddRobot(
                ModuleType::II.into()
            )),
            Ok(())
        );
        world
    }

    /// A storage as eframe leaves it: our record beside egui's and the window's.
    fn full_storage() -> MemoryStorage {
        let mut storage = MemoryStorage::default();
        let world = default_and_a_lone_ii();
        let routine = Preset::Paper4.routine(3.0);
        Saved::capture(
            &world,
            &routine,
            &DriveInput::default(),
            Settings::default(),
            Tab::Routine,
        )
        .store(&mut storage);
        storage.set_string("egui", "(memory: \"egui's own\")".to_owned());
        storage.set_string("window", "(inner_position: Some((10.0, 20.0)))".to_owned());
        storage
    }

    /// Ways a record goes bad: cut short (a crash mid-write), a byte changed, another
    /// version, values out of range, nothing, garbage, too long.
    fn damaged(good: &str) -> Vec<String> {
        let mut out = Vec::new();
        for cut in [0, 1, good.len() / 3, good.len() / 2, good.len() - 1] {
            out.push(good[..cut].to_owned());
        }
        for at in [0, good.len() / 4, good.len() / 2, good.len() - 1] {
            let mut bytes = good.as_bytes().to_vec();
            bytes[at] = b'@';
            out.push(String::from_utf8_lossy(&bytes).into_owned());
        }
        let version = format!("\"version\":{VERSION}");
        assert!(good.contains(&version), "{good}");
        for other in ["\"version\":1", "\"version\":4", "\"version\":-1"] {
            out.push(good.replacen(&version, other, 1));
        }
        for (from, to) in [
            ("\"x\":", "\"x\":NaN,\"_x\":"),
            ("\"theta\":", "\"theta\":1e300,\"_t\":"),
            ("\"robots\":[", "\"robots\":[],\"_r\":["),
        ] {
            assert!(good.contains(from), "{from}");
            out.push(good.replacen(from, to, 1));
        }
        out.push(String::new());
        out.push("not json at all".to_owned());
        out.push(" ".repeat(MAX_RECORD_BYTES + 1));
        out
    }

    #[test]
    fn each_damaged_record_falls_back_to_the_defaults_and_is_kept_aside() {
        let good_storage = full_storage();
        let good = good_storage.0[eframe::APP_KEY].clone();
        assert!(Saved::read(&good).is_ok());
        for bad in damaged(&good) {
            let mut storage = good_storage.clone();
            storage.set_string(eframe::APP_KEY, bad.clone());
            let back = Saved::restore(Some(&storage));
            let Some(why) = back.unreadable.as_deref() else {
                panic!("a damaged record was used: {bad:.200}");
            };
            assert!(!why.is_empty() && !why.contains('\n'), "{why}");
            assert_eq!(back.world.bodies.len(), 1, "{why}");
            assert_eq!(back.routine, Restored::default().routine);
            recaptured(&back).store(&mut storage);
            assert_eq!(storage.0.get(UNREADABLE_KEY), Some(&bad), "{why}");
            assert!(Saved::read(&storage.0[eframe::APP_KEY]).is_ok());
            for key in ["egui", "window"] {
                assert_eq!(storage.0[key], good_storage.0[key], "{why}: {key} changed");
            }
            // The next save finds its own record, and leaves the copy alone.
            let kept = storage.0.clone();
            Saved::capture(&back.world, &[], &back.input, back.settings, back.tab)
                .store(&mut storage);
            assert_eq!(storage.0.get(UNREADABLE_KEY), kept.get(UNREADABLE_KEY));
        }
    }

    #[test]
    fn damaged_egui_and_window_records_leave_ours_alone() {
        let mut storage = full_storage();
        storage.set_string("egui", "(memory: \"cut sh".to_owned());
        storage.set_string("window", "\u{0}".to_owned());
        let back = Saved::restore(Some(&storage));
        assert_eq!(back.unreadable, None);
        assert_eq!(back.world.bodies.len(), 2);
        assert_eq!(back.routine, Preset::Paper4.routine(3.0));
        assert_eq!(back.tab, Tab::Routine);
        recaptured(&back).store(&mut storage);
        assert_eq!(storage.0["egui"], "(memory: \"cut sh");
        assert_eq!(storage.0["window"], "\u{0}");
        assert!(!storage.0.contains_key(UNREADABLE_KEY));
    }

    #[test]
    fn another_version_is_named() {
        let good = full_storage().0[eframe::APP_KEY].clone();
        let older = good.replacen(&format!("\"version\":{VERSION}"), "\"version\":1", 1);
        let why = Saved::read(&older).err().unwrap_or_default();
        assert!(why.contains("version 1"), "{why}");
    }

    #[test]
    fn the_desktop_still_reads_the_ron_record_older_builds_wrote() {
        let world = default_and_a_lone_ii();
        let routine = Preset::Paper3.routine(2.0);
        let mut old = Saved::capture(
            &world,
            &routine,
            &DriveInput::default(),
            Settings::default(),
            Tab::Routine,
        );
        old.version = RON_VERSION;
        let mut storage = MemoryStorage::default();
        eframe::set_value(&mut storage, eframe::APP_KEY, &old);
        let text = storage.0[eframe::APP_KEY].clone();
        assert!(text.starts_with('('), "RON: {text:.80}");
        let back = Saved::restore(Some(&storage));
        assert_eq!(back.unreadable, None);
        assert_eq!(back.world.bodies.len(), 2);
        assert_eq!(back.routine, routine);
        // The next save writes this build's JSON, and keeps nothing aside: it was read.
        recaptured(&back).store(&mut storage);
        assert!(storage.0[eframe::APP_KEY].starts_with('{'));
        assert!(!storage.0.contains_key(UNREADABLE_KEY));
        // A RON record of any other version is not guessed at.
        old.version = 1;
        eframe::set_value(&mut storage, eframe::APP_KEY, &old);
        assert!(Saved::restore(Some(&storage)).unreadable.is_some());
    }

    /// Found writing the saved-state fuzz target: any record was parsed whole, however long.
    #[test]
    fn an_oversized_saved_record_is_not_parsed() {
        let good = full_storage().0[eframe::APP_KEY].clone();
        let huge = format!("{good}{}", " ".repeat(MAX_RECORD_BYTES));
        let why = Saved::read(&huge).err().unwrap_or_default();
        assert!(why.contains("bytes"), "{why}");
    }

    /// Found writing the saved-state fuzz target: a heading of 1e300 was restored,
    /// past what a scenario file may hold.
    #[test]
    fn a_saved_heading_out_of_range_falls_back() {
        let world = World::new(ChainModel::paper(), Pose::new(0.0, 0.0, 1e300));
        let text = record_text(&world, &DriveInput::default());
        assert!(Saved::read(&text).is_err());
    }

    /// Found writing the saved-state fuzz target: a wheel list of any length was restored.
    #[test]
    fn a_saved_wheel_list_is_cut_to_the_longest_chain() {
        let mut input = DriveInput::default();
        input.wheels = vec![1.0; 100_000];
        let text = record_text(&World::default(), &input);
        let back = Saved::read(&text).map(|r| r.input.wheels.len());
        assert_eq!(back, Ok(2 * MAX_MODULES));
    }

    fn record_text(world: &World, input: &DriveInput) -> String {
        let mut storage = MemoryStorage::default();
        Saved::capture(world, &[], input, Settings::default(), Tab::Drive).store(&mut storage);
        storage.0.remove(eframe::APP_KEY).unwrap_or_default()
    }

    /// The paper's module I as a design of the student's called `name`.
    fn saved_design(name: &str) -> Design {
        let g = omnimod_sim::Geometry::default();
        let mut d = Design::clone(&ModuleKind::from(ModuleType::I).design(&g));
        d.name = name.to_owned();
        d
    }

    #[test]
    fn the_palettes_saved_designs_come_back_after_a_restart() {
        let mut storage = MemoryStorage::default();
        let tri = saved_design("my tri");
        let mut world = World::default();
        assert_eq!(
            world.apply(crate::state::world::WorldEdit::AddRobot(tri.clone().into())),
            Ok(())
        );
        let palette = [tri.clone(), saved_design("spare")];
        Saved::capture(
            &world,
            &[],
            &DriveInput::default(),
            Settings::default(),
            Tab::Drive,
        )
        .with_palette(&palette)
        .store(&mut storage);
        let back = Saved::restore(Some(&storage));
        assert_eq!(back.unreadable, None);
        assert_eq!(back.palette, palette);
        assert_eq!(
            back.world.bodies[1].robot.chain().designs()[0].as_ref(),
            &tri
        );
        let state = back.into_state();
        assert_eq!(state.saved_designs(), palette);
    }

    #[test]
    fn a_record_from_before_the_palette_is_still_read() {
        // Those were RON, of version 2.
        let Ok(r) = Saved::read(&full_storage().0[eframe::APP_KEY]) else {
            panic!("the full storage's record reads");
        };
        let mut old = Saved::capture(&r.world, &r.routine, &r.input, r.settings, r.tab);
        old.version = RON_VERSION;
        let mut storage = MemoryStorage::default();
        eframe::set_value(&mut storage, eframe::APP_KEY, &old);
        let good = storage.0[eframe::APP_KEY].clone();
        assert!(good.contains("palette:[]"), "{good}");
        let older = good.replacen("palette:[],", "", 1);
        assert!(!older.contains("palette"), "{older}");
        let back = Saved::read(&older).map(|r| r.palette.len());
        assert_eq!(back, Ok(0));
    }

    #[test]
    fn a_palette_with_a_bad_design_falls_back_to_the_defaults() {
        let world = World::default();
        for bad in [
            vec![saved_design("omni")],
            vec![saved_design("a"), saved_design("a")],
            vec![saved_design("")],
        ] {
            let mut storage = MemoryStorage::default();
            Saved::capture(
                &world,
                &[],
                &DriveInput::default(),
                Settings::default(),
                Tab::Drive,
            )
            .with_palette(&bad)
            .store(&mut storage);
            let back = Saved::restore(Some(&storage));
            assert!(back.unreadable.is_some(), "{bad:?}");
            assert!(back.palette.is_empty());
        }
    }

    #[test]
    fn twists_are_clamped_to_the_sliders() {
        let t = clamp_twist(Twist::new(1e6, f64::NAN, -9.0));
        assert_eq!(t, Twist::new(200.0, 0.0, -1.5));
    }
}
