//! Scenario presets (`presets/*.ron`): the world, the navigators' parameters and the episode
//! settings in one file, every field optional with a documented default. Loading reports
//! malformed or out-of-range values as `file:line:col: field: what is wrong`.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::locate::locate;
use crate::nav::{BayesParams, MothParams, ZigzagParams};
use crate::sim::{
    Area, FieldError, NoiseConfig, PlumeConfig, RobotConfig, SensorConfig, SourceConfig,
    WindConfig, WorldConfig,
};

/// Episode settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EpisodeConfig {
    /// Control step (s).
    pub dt: f64,
    /// The search fails when the source is not reached by then (s).
    pub time_limit_s: f64,
    /// The search succeeds when the robot comes this close to the source (m).
    pub success_radius_m: f64,
    /// Wind and plume run this long before the robot starts, so it meets a developed plume (s).
    pub warmup_s: f64,
    /// Seed of the wind and plume noise when none is given on the command line.
    pub seed: u64,
}

impl Default for EpisodeConfig {
    fn default() -> Self {
        Self {
            dt: 0.1,
            time_limit_s: 300.0,
            success_radius_m: 2.0,
            warmup_s: 60.0,
            seed: 1,
        }
    }
}

/// A scenario preset.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Preset {
    /// Free text shown in listings.
    pub description: String,
    pub area: Area,
    pub source: SourceConfig,
    pub wind: WindConfig,
    pub noise: NoiseConfig,
    pub plume: PlumeConfig,
    pub robot: RobotConfig,
    pub sensor: SensorConfig,
    pub episode: EpisodeConfig,
    pub zigzag: ZigzagParams,
    pub moth: MothParams,
    pub bayes: BayesParams,
}

/// Why a preset could not be used.
#[derive(Debug, thiserror::Error)]
pub enum PresetError {
    #[error("{file}: cannot read the preset: {error}")]
    Io { file: String, error: std::io::Error },
    #[error("{file}:{line}:{col}: {what}")]
    Parse {
        file: String,
        line: usize,
        col: usize,
        what: String,
    },
    #[error("{}", .0.join("\n"))]
    Invalid(Vec<String>),
}

impl Preset {
    /// Reads and checks a preset file.
    pub fn load(path: &Path) -> Result<Self, PresetError> {
        let file = path.display().to_string();
        let src = std::fs::read_to_string(path).map_err(|error| PresetError::Io {
            file: file.clone(),
            error,
        })?;
        Self::parse(&src, &file)
    }

    /// Parses and checks preset text; `file` names it in errors.
    pub fn parse(src: &str, file: &str) -> Result<Self, PresetError> {
        let preset = parse_ron(src, file)?;
        let errors = preset.validate();
        if errors.is_empty() {
            return Ok(preset);
        }
        let lines = errors
            .into_iter()
            .map(|e| match locate(src, &e.path) {
                Some((l, c)) => format!("{file}:{l}:{c}: field `{}`: {}", e.path, e.message),
                None => format!("{file}: field `{}` (default value): {}", e.path, e.message),
            })
            .collect();
        Err(PresetError::Invalid(lines))
    }

    /// Every range error, each naming its dotted field.
    pub fn validate(&self) -> Vec<FieldError> {
        let mut e: Vec<FieldError> = self
            .world_config()
            .validate()
            .into_iter()
            .map(|f| {
                if f.path == "dt" {
                    FieldError::new("episode.dt", f.message)
                } else {
                    f
                }
            })
            .collect();
        let ep = &self.episode;
        if !(ep.time_limit_s.is_finite() && ep.time_limit_s > 0.0) {
            e.push(FieldError::new(
                "episode.time_limit_s",
                format!("must be > 0 s, got {}", ep.time_limit_s),
            ));
        }
        if !(ep.success_radius_m.is_finite() && ep.success_radius_m > 0.0) {
            e.push(FieldError::new(
                "episode.success_radius_m",
                format!("must be > 0 m, got {}", ep.success_radius_m),
            ));
        }
        if !(ep.warmup_s.is_finite() && ep.warmup_s >= 0.0) {
            e.push(FieldError::new(
                "episode.warmup_s",
                format!("must be >= 0 s, got {}", ep.warmup_s),
            ));
        }
        for (field, msg) in self.zigzag.validate() {
            e.push(FieldError::new(format!("zigzag.{field}"), msg));
        }
        for (field, msg) in self.moth.validate() {
            e.push(FieldError::new(format!("moth.{field}"), msg));
        }
        for (field, msg) in self.bayes.validate() {
            e.push(FieldError::new(format!("bayes.{field}"), msg));
        }
        e
    }

    /// The simulator's part of the preset.
    pub fn world_config(&self) -> WorldConfig {
        WorldConfig {
            area: self.area.clone(),
            source: self.source.clone(),
            wind: self.wind.clone(),
            noise: self.noise.clone(),
            plume: self.plume.clone(),
            robot: self.robot.clone(),
            sensor: self.sensor.clone(),
            dt: self.episode.dt,
        }
    }

    /// The preset as RON text (every field written out).
    pub fn to_ron(&self) -> String {
        let cfg = ron::ser::PrettyConfig::new()
            .depth_limit(2)
            .struct_names(false);
        ron::ser::to_string_pretty(self, cfg).unwrap_or_default()
    }
}

fn parse_ron(src: &str, file: &str) -> Result<Preset, PresetError> {
    let mut de = ron::Deserializer::from_str(src).map_err(|e| spanned(file, e, ""))?;
    let mut track = serde_path_to_error::Track::new();
    let value = Preset::deserialize(serde_path_to_error::Deserializer::new(&mut de, &mut track));
    // Segments serde could not name (a syntax error between fields) show as `?`: drop them.
    let path = track.path().to_string();
    let path: Vec<&str> = path
        .split('.')
        .filter(|s| !s.is_empty() && *s != "?")
        .collect();
    let field = if path.is_empty() {
        String::new()
    } else {
        format!("in `{}`: ", path.join("."))
    };
    let value = value.map_err(|e| spanned(file, de.span_error(e), &field))?;
    de.end()
        .map_err(|e| spanned(file, de.span_error(e), "after the preset: "))?;
    Ok(value)
}

fn spanned(file: &str, e: ron::error::SpannedError, prefix: &str) -> PresetError {
    PresetError::Parse {
        file: file.to_string(),
        line: e.span.start.line,
        col: e.span.start.col,
        what: format!("{prefix}{}", e.code),
    }
}
