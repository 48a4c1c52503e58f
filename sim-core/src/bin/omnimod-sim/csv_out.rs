//! `run --csv`: every step as CSV rows, through the `csv` crate (quoting, headers).
//!
//! A plain kinematic run of the main chain writes one row per step:
//! `t,x,y,theta,vx,vy,omega,energy_j,wheel_1..wheel_2n`. A floor run (other robots,
//! docking events, the contact or multibody model) writes one row per step and robot:
//! `t,robot,modules,x,y,theta,vx,vy,omega,energy_j,wheel_1..wheel_N`, where `robot` is its
//! front module's name (M1 is module 0), `modules` its modules front to rear
//! ("M1 M2"), and N the driven wheels of all the modules on the floor (twice the
//! modules for the paper's), the most one robot can have; a robot with fewer wheels
//! leaves the rest empty. `energy_j` is the battery energy the robot's motors have
//! drawn since the start (J), empty in the kinematic model, which has no motors.

use std::fs::File;
use std::path::{Path, PathBuf};

use omnimod_sim::{Floor, Model, Pose, Sample, Twist};

use crate::args::shown;

/// Streams rows to a CSV file; the first write error is kept and reported at the end.
pub struct CsvOut {
    path: PathBuf,
    out: csv::Writer<File>,
    wheels: usize,
    /// Whether the model draws energy (the kinematic one has no motors).
    energy: bool,
    error: Option<csv::Error>,
}

/// A module's name as the app shows it: M1 is module 0.
fn module_name(m: usize) -> String {
    format!("M{}", m + 1)
}

impl CsvOut {
    fn create(path: &Path, header: &[String], wheels: usize, model: Model) -> Result<Self, String> {
        let file = File::create(path).map_err(|e| format!("--csv {}: {e}", shown(path)))?;
        let mut w = Self {
            path: path.to_owned(),
            out: csv::Writer::from_writer(file),
            wheels,
            energy: model != Model::Kinematic,
            error: None,
        };
        w.write(header);
        Ok(w)
    }

    /// The main chain's run, with `wheels` wheels.
    pub fn plain(path: &Path, wheels: usize) -> Result<Self, String> {
        let mut header: Vec<String> = ["t", "x", "y", "theta", "vx", "vy", "omega", "energy_j"]
            .map(str::to_owned)
            .to_vec();
        header.extend((1..=wheels).map(|i| format!("wheel_{i}")));
        Self::create(path, &header, wheels, Model::Kinematic)
    }

    /// A floor run in `model` with `wheels` driven wheels on the floor, the most one
    /// robot can have.
    pub fn floor(path: &Path, wheels: usize, model: Model) -> Result<Self, String> {
        let mut header: Vec<String> = [
            "t", "robot", "modules", "x", "y", "theta", "vx", "vy", "omega", "energy_j",
        ]
        .map(str::to_owned)
        .to_vec();
        header.extend((1..=wheels).map(|i| format!("wheel_{i}")));
        Self::create(path, &header, wheels, model)
    }

    /// One row of the main chain's kinematic run: no energy.
    pub fn sample(&mut self, s: &Sample) {
        let mut row = motion(s.t, s.pose, s.twist);
        row.push(String::new());
        row.extend(s.wheel_speeds.iter().map(f64::to_string));
        self.write(&row);
    }

    /// One row per robot on the floor, as it stands now.
    pub fn robots(&mut self, floor: &Floor) {
        for robot in floor.robots() {
            let Some((pose, twist)) = floor.robot_state(robot.head()) else {
                continue;
            };
            let names: Vec<String> = robot.modules().iter().map(|&m| module_name(m)).collect();
            let mut row = vec![
                floor.time().to_string(),
                module_name(robot.head()),
                names.join(" "),
            ];
            row.extend(motion(floor.time(), pose, twist).into_iter().skip(1));
            row.push(if self.energy {
                let modules = floor.modules();
                let used: f64 = robot
                    .modules()
                    .iter()
                    .filter_map(|&m| modules.get(m))
                    .map(|m| m.energy)
                    .sum();
                used.to_string()
            } else {
                String::new()
            });
            let speeds = robot.wheel_speeds();
            row.extend(
                (0..self.wheels).map(|j| speeds.get(j).map_or_else(String::new, f64::to_string)),
            );
            self.write(&row);
        }
    }

    fn write(&mut self, row: &[String]) {
        if self.error.is_none()
            && let Err(e) = self.out.write_record(row)
        {
            self.error = Some(e);
        }
    }

    /// Flushes the file; the first error of the whole run, if any, naming the file.
    pub fn finish(mut self) -> Result<(), String> {
        if self.error.is_none()
            && let Err(e) = self.out.flush()
        {
            self.error = Some(e.into());
        }
        match self.error {
            Some(e) => Err(format!("--csv {}: {e}", shown(&self.path))),
            None => Ok(()),
        }
    }
}

/// `t, x, y, theta, vx, vy, omega` as the CSV writes them.
fn motion(t: f64, pose: Pose, twist: Twist) -> Vec<String> {
    [
        t,
        pose.x,
        pose.y,
        pose.theta,
        twist.vx,
        twist.vy,
        twist.omega,
    ]
    .iter()
    .map(f64::to_string)
    .collect()
}
