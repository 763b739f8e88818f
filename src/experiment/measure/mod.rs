//! Measurements of the simulated world: plume transects, wind statistics, simulator speed,
//! and recording it as a plume movie.

pub mod record;
pub mod speed;
pub mod transect;
pub mod wind_stats;
