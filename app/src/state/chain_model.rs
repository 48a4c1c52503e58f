//! The chain being edited and its kinematic model, kept in step.
//!
//! The model (Jacobian, its SVD and null spaces) is rebuilt only when the chain
//! changes; every frame merely evaluates it for the current twist.

use omnimod_sim::{
    Chain, Command, Geometry, Kinematics, MAX_MODULES, Mobility, ModelError, ModuleKind, Motion,
    MotorLimit, Twist, Wheel,
};

/// The prototype's 30 rpm gear motors. Not enforced: the app shows what the
/// kinematics ask of the wheels and flags the wheels that could not deliver it.
pub const LIMIT: MotorLimit = MotorLimit {
    max_rpm: 30.0,
    enforce: false,
};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum End {
    Front,
    Rear,
}

/// One change a user can make to the chain.
#[derive(Clone, Debug, PartialEq)]
pub enum ChainEdit {
    Add(End, ModuleKind),
    Remove(usize),
    Swap(usize),
    /// Move module `k` one place towards the front.
    MoveForward(usize),
}

/// What the wheels do for one commanded twist.
#[derive(Clone, Debug, PartialEq)]
pub struct Drive {
    /// rad/s, in the Jacobian's wheel order.
    pub speeds: Vec<f64>,
    pub over_limit: Vec<bool>,
    /// The twist those wheel speeds really produce (forward kinematics).
    pub achieved: Twist,
}

#[derive(Debug)]
pub struct ChainModel {
    kin: Kinematics,
    mobility: Mobility,
    wheels: Vec<Wheel>,
}

impl ChainModel {
    pub fn new<K: Into<ModuleKind>>(modules: Vec<K>) -> Result<Self, ModelError> {
        Ok(Self::from_chain(Chain::new(modules, Geometry::default())?))
    }

    /// The paper's robot: module I in front, module II behind.
    pub fn paper() -> Self {
        Self::from_chain(Chain::paper(2))
    }

    pub fn from_chain(chain: Chain) -> Self {
        let wheels = chain.wheels();
        let kin = Kinematics::new(chain);
        let mobility = kin.mobility();
        Self {
            kin,
            mobility,
            wheels,
        }
    }

    pub fn modules(&self) -> &[ModuleKind] {
        self.kin.chain().modules()
    }

    pub fn chain(&self) -> &Chain {
        self.kin.chain()
    }

    pub fn kinematics(&self) -> &Kinematics {
        &self.kin
    }

    pub fn mobility(&self) -> &Mobility {
        &self.mobility
    }

    pub fn wheels(&self) -> &[Wheel] {
        &self.wheels
    }

    /// Applies an edit. One the chain cannot take (beyond its length limits)
    /// leaves the robot unchanged and returns `false`.
    pub fn edit(&mut self, edit: ChainEdit) -> bool {
        let what = format!("{edit:?}");
        let Some(modules) = edited(self.modules(), edit) else {
            return false;
        };
        // An edit keeps the chain's geometry (a loaded scenario may have its own r, w, p).
        match Chain::new(modules, self.chain().geometry()) {
            Ok(chain) => {
                *self = Self::from_chain(chain);
                true
            }
            Err(err) => {
                log::warn!("chain edit {what} refused: {err}");
                false
            }
        }
    }

    /// What `command` makes this chain do under `limit`: wheel speeds, the fitted twist, the residual.
    pub fn command(&self, command: &Command, limit: &MotorLimit) -> Result<Motion, ModelError> {
        self.kin.motion(command, limit)
    }

    pub fn drive(&self, twist: Twist) -> Result<Drive, ModelError> {
        let (achieved, command) = self.kin.achieved(twist, &LIMIT)?;
        Ok(Drive {
            speeds: command.wheel_speeds,
            over_limit: command.saturation.over_limit,
            achieved,
        })
    }
}

/// The module list after an edit, or `None` when the edit would leave 1..=64.
pub fn edited(modules: &[ModuleKind], edit: ChainEdit) -> Option<Vec<ModuleKind>> {
    let mut out = modules.to_vec();
    match edit {
        ChainEdit::Add(end, ty) => {
            if out.len() >= MAX_MODULES {
                return None;
            }
            let at = if end == End::Front { 0 } else { out.len() };
            out.insert(at, ty);
        }
        ChainEdit::Remove(k) => {
            if out.len() <= 1 || k >= out.len() {
                return None;
            }
            out.remove(k);
        }
        ChainEdit::Swap(k) => {
            let module = out.get_mut(k)?;
            *module = module.mirrored();
        }
        ChainEdit::MoveForward(k) => {
            if k == 0 || k >= out.len() {
                return None;
            }
            out.swap(k - 1, k);
        }
    }
    Some(out)
}

/// "M1 left" (long) or "M1 L" (short) for a wheel of the paper's layout, whose
/// first wheel is on the left; "M1 w3" for the third wheel of another design.
/// Modules are numbered from 1 at the front.
pub fn wheel_label(wheel: &Wheel, short: bool) -> String {
    let paper_left = wheel.index == 0 && (wheel.beta + std::f64::consts::FRAC_PI_2).abs() < 1e-9;
    let paper_right = wheel.index == 1 && (wheel.beta - std::f64::consts::FRAC_PI_2).abs() < 1e-9;
    let side = match (paper_left, paper_right, short) {
        (true, _, false) => "left".to_owned(),
        (true, _, true) => "L".to_owned(),
        (_, true, false) => "right".to_owned(),
        (_, true, true) => "R".to_owned(),
        _ => format!("w{}", wheel.index + 1),
    };
    format!("M{} {side}", wheel.module + 1)
}

#[cfg(test)]
mod tests {
    use omnimod_sim::ModuleType;

    use super::*;

    fn i() -> ModuleKind {
        ModuleKind::Paper(ModuleType::I)
    }

    fn ii() -> ModuleKind {
        ModuleKind::Paper(ModuleType::II)
    }

    #[test]
    fn edits_change_the_chain_at_the_right_place() {
        let chain = [i(), ii()];
        assert_eq!(
            edited(&chain, ChainEdit::Add(End::Front, ii())),
            Some(vec![ii(), i(), ii()])
        );
        assert_eq!(
            edited(&chain, ChainEdit::Add(End::Rear, i())),
            Some(vec![i(), ii(), i()])
        );
        assert_eq!(edited(&chain, ChainEdit::Remove(0)), Some(vec![ii()]));
        assert_eq!(edited(&chain, ChainEdit::Swap(1)), Some(vec![i(), i()]));
        assert_eq!(
            edited(&chain, ChainEdit::MoveForward(1)),
            Some(vec![ii(), i()])
        );
        assert_eq!(edited(&chain, ChainEdit::MoveForward(0)), None);
    }

    #[test]
    fn edits_stay_within_the_length_limits() {
        assert_eq!(edited(&[i()], ChainEdit::Remove(0)), None);
        assert_eq!(edited(&[i(), ii()], ChainEdit::Remove(2)), None);
        assert_eq!(edited(&[i(), ii()], ChainEdit::Swap(5)), None);
        let full = vec![i(); MAX_MODULES];
        assert_eq!(edited(&full, ChainEdit::Add(End::Rear, ii())), None);
        assert_eq!(edited(&full, ChainEdit::Add(End::Front, ii())), None);
    }

    #[test]
    fn a_lone_module_turns_when_told_to_strafe() -> Result<(), ModelError> {
        let robot = ChainModel::new(vec![i()])?;
        let drive = robot.drive(Twist::new(0.0, 100.0, 0.0))?;
        assert!(drive.achieved.vy.abs() < 1e-9);
        assert!(drive.achieved.omega.abs() > 0.1);
        Ok(())
    }

    #[test]
    fn wheel_labels_number_modules_from_one() {
        let robot = ChainModel::paper();
        let labels: Vec<String> = robot
            .wheels()
            .iter()
            .map(|w| wheel_label(w, false))
            .collect();
        assert_eq!(labels, ["M1 left", "M1 right", "M2 left", "M2 right"]);
    }
}
