//! The simulated world (Farrell et al. 2002 filament model): a gridded wind field driven by
//! coloured-noise boundary corners, puffs released at a source and carried, dispersed and grown
//! by it, the concentration they make, and a point robot with its sensors.
//!
//! Nothing here knows about navigators, experiments or the terminal.
//! Frame: x east, y north (m); angles in rad, counter-clockwise from +x. Positions are
//! nalgebra [`Point2`], wind and velocities [`Vector2`] ([`geom`]).

pub mod angle;
mod config;
mod config_check;
pub mod cost;
mod environment;
pub mod geom;
mod kernel;
pub mod movie;
mod noise;
mod normals;
mod picture;
mod plume;
mod puff_index;
mod puff_step;
#[cfg(test)]
mod puff_step_tests;
#[cfg(target_arch = "x86_64")]
mod puff_step_x86;
mod puff_walk;
mod robot;
mod substeps;
mod wind;
mod world;

pub use config::{
    Area, NoiseConfig, PlumeConfig, RobotConfig, SensorConfig, SourceConfig, WindConfig,
    WorldConfig,
};
pub use cost::WorldCost;
pub use environment::Environment;
pub use nalgebra::{Point2, Vector2};
pub use picture::{Picture, PictureGrid, Weighting};
pub use plume::{Plume, PlumeIndex, Puff};
pub use robot::{Readings, Robot};
pub use wind::WindField;
pub use world::World;
