//! What a panel can ask for. Panels read the state and push commands; the app shell
//! applies all of a frame's commands in one place (`app/handle.rs`), then steps the
//! simulation, so data flows one way: UI -> Command -> state -> sim-core -> snapshot.

use omnimod_sim::{Exercise, FloorParams, Model, Preset, Scenario, Segment};

use crate::state::designer::DesignerEdit;
use crate::state::drive::{DriveInput, KeysHeld};
use crate::state::exercises::events::EventRow;
use crate::state::exercises::{Level, Pick};
use crate::state::settings::Settings;
use crate::state::world::WorldEdit;
use crate::state::{ExerciseStep, Playback, Tab};

/// One request from the UI, applied after the frame's layout.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    // The floor and its robots.
    /// Replace the floor with a scenario's robots, ready to play its routine.
    LoadScenario(Box<Scenario>),
    /// Change a chain, add or take off a robot, select one, dock or undock.
    Edit(WorldEdit),
    /// Put the selected robot back at the origin.
    ResetPose,
    /// The model switch and the parameters (boxed: they are large, the other commands small).
    SetPhysics(Box<(Model, FloorParams)>),

    // The module designer.
    /// Open the module designer's window.
    ShowDesigner,
    /// Change the design being edited (it is not on the floor until saved and added).
    Designer(DesignerEdit),
    /// Save the design being edited to the palette.
    SaveDesign,

    // Driving.
    SetTab(Tab),
    SetDrive(DriveInput),
    /// The drive keys held this frame (read only while the Drive tab is open).
    Keys(KeysHeld),

    // The routine.
    SetRoutine(Vec<Segment>),
    Playback(Playback),
    SetPlaybackSpeed(f64),
    LoadPreset(Preset),
    /// Show the recording at this time (`None`: back to now).
    Scrub(Option<f64>),
    /// Open the comparison of the routine: the kinematic model against the contact one
    /// (the multibody one when the floor runs it).
    Compare,
    /// Compare this model (contact or multibody) with the kinematic one instead.
    CompareModel(Model),
    /// Compare again with every segment lasting this long (s, as typed; checked by the state).
    CompareSegments(String),
    CloseComparison,

    // Exercises.
    /// Add exercises to the teacher's set and open it.
    OpenTeacherSet(Vec<Exercise>),
    SetLevel(Level),
    SelectExercise(Pick),
    SetAnswer(String),
    /// The student's name, which picks their variant of each exercise.
    SetStudentName(String),
    SetEvents(Vec<EventRow>),
    RevealHint,
    Exercise(ExerciseStep),
    /// Save the student's hand-in: the last attempt checked of each exercise.
    HandIn,
    /// Open the "Grade hand-ins" window.
    ShowGrading,
    /// Open the teacher's guide.
    ShowGuide,
    /// Pick hand-in files (several at once) to grade.
    OpenHandIns,
    /// Forget the hand-ins graded.
    ClearHandIns,
    /// Save the grades as CSV.
    ExportGradesCsv,
    /// Replay a graded attempt in the scene: the hand-in's place in the grading, the exercise's id.
    ReplayHandIn {
        sheet: usize,
        id: String,
    },

    // Files, links and exports: the shell does the input and output.
    OpenScenarioFile,
    SaveScenarioFile,
    OpenExerciseFile,
    ExportCsv,
    ExportPng,
    CopyLink,
    /// Open the "Open link" window.
    ShowOpenLink,
    OpenLink(String),
    /// Open the "Export as exercise" window.
    ShowExportExercise,
    SaveExercise {
        title: String,
    },
    CopyExerciseLink {
        title: String,
    },

    // The view.
    SetSettings(Settings),
    DismissNotice,

    // The history of edits.
    Undo,
    Redo,
}

impl Command {
    /// Whether the student did something: a message about an earlier action then goes.
    /// Typing, scrubbing, the held keys (read every frame) and the view are not actions.
    pub fn is_action(&self) -> bool {
        if let Self::OpenTeacherSet(set) = self {
            // The app's start opens the (often empty) set a command line named.
            return !set.is_empty();
        }
        !matches!(
            self,
            Self::Keys(_)
                | Self::Scrub(_)
                | Self::SetAnswer(_)
                | Self::SetStudentName(_)
                | Self::SetEvents(_)
                | Self::Designer(_)
                | Self::ShowDesigner
                | Self::SetSettings(_)
                | Self::DismissNotice
                | Self::ShowOpenLink
                | Self::ShowExportExercise
                | Self::ShowGrading
                | Self::ShowGuide
                | Self::SetPlaybackSpeed(_)
        )
    }
}
