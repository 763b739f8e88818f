//! Measurements of the simulated world: plume transects, wind statistics and simulator speed.

pub mod speed;
pub mod transect;
pub mod wind_stats;
