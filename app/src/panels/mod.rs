//! The panels around the 3D scene. Each is a struct holding only its own UI state;
//! its `ui` reads the app's state and pushes commands, never changing the state itself.

mod comparison;
pub mod designer;
mod drive;
mod exercises;
mod export_exercise;
mod grading;
mod guide;
mod jacobian;
mod menu;
mod open_link;
mod physics;
mod robot;
pub mod routine;
mod run_status;
mod scene;
pub mod scene_view;
mod timeline;
mod view;

pub use self::comparison::ComparisonPanel;
pub use self::designer::DesignerPanel;
pub use self::drive::DrivePanel;
pub use self::exercises::ExercisesPanel;
pub use self::export_exercise::ExportExercisePanel;
pub use self::grading::GradingPanel;
pub use self::guide::GuidePanel;
pub use self::jacobian::JacobianPanel;
pub use self::menu::MenuPanel;
pub use self::open_link::OpenLinkPanel;
pub use self::physics::{PhysicsPanel, PhysicsPreset};
pub use self::robot::RobotPanel;
pub use self::routine::RoutinePanel;
pub use self::scene::ScenePanel;
pub use self::timeline::TimelinePanel;
pub use self::view::View;

/// Every panel of the app, each with its own UI state.
#[derive(Debug, Default)]
pub struct Panels {
    pub menu: MenuPanel,
    pub robot: RobotPanel,
    pub physics: PhysicsPanel,
    pub drive: DrivePanel,
    pub routine: RoutinePanel,
    pub exercises: ExercisesPanel,
    pub jacobian: JacobianPanel,
    pub timeline: TimelinePanel,
    pub scene: ScenePanel,
    pub comparison: ComparisonPanel,
    pub open_link: OpenLinkPanel,
    pub export_exercise: ExportExercisePanel,
    pub grading: GradingPanel,
    pub guide: GuidePanel,
    pub designer: DesignerPanel,
}
