//! The simulated world (Farrell et al. 2002 filament model): a gridded wind field driven by
//! coloured-noise boundary corners, puffs released at a source and carried, dispersed and grown
//! by it, the concentration they make, and a point robot with its sensors.
//!
//! Nothing here knows about navigators, experiments or the terminal.
//! Frame: x east, y north (m); angles in rad, counter-clockwise from +x.

pub mod angle;
pub mod config;
pub mod noise;
pub mod picture;
pub mod plume;
pub mod robot;
pub mod wind;
pub mod world;

pub use config::{
    Area, FieldError, NoiseConfig, PlumeConfig, RobotConfig, SensorConfig, SourceConfig,
    WindConfig, WorldConfig,
};
pub use picture::{Picture, PictureGrid, Weighting};
pub use robot::{Readings, Robot};
pub use world::World;
