//! Scenario presets (`presets/*.ron`): the world, the navigators' parameters and the episode
//! settings in one file, every field optional with a documented default (those of
//! `presets/default.ron`). Loading reports malformed or out-of-range values as
//! `file:line:col: field: what is wrong`, and gives a [`Checked`] preset.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::field_path::{PresetField, fields_in, locate};
use super::layout::LayoutConfig;
use crate::base::{Checked, FieldError, Validate};
use crate::nav::{BayesParams, InfotaxisParams, MothParams, NavContext, ZigzagParams};
use crate::sim::movie::MovieConfig;
use crate::sim::{
    Area, NoiseConfig, PlumeConfig, RobotConfig, SensorConfig, SourceConfig, WindConfig,
    WorldConfig,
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
            warmup_s: 150.0,
            seed: 1,
        }
    }
}

/// A scenario preset. The default is `presets/default.ron` (the paper's Fig. 8 setting).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Preset {
    /// Free text shown in listings.
    pub description: String,
    /// The search area.
    pub area: Area,
    /// The odor source.
    pub source: SourceConfig,
    /// The wind field.
    pub wind: WindConfig,
    /// The boundary noise.
    pub noise: NoiseConfig,
    /// The puffs.
    pub plume: PlumeConfig,
    /// The robot.
    pub robot: RobotConfig,
    /// The chemical sensor.
    pub sensor: SensorConfig,
    /// Time step, limit, success radius, warm-up and seed.
    pub episode: EpisodeConfig,
    /// The zigzag plume finder (also the instructors' and the ANFIS navigator's first phase).
    pub zigzag: ZigzagParams,
    /// The moth-inspired instructor.
    pub moth: MothParams,
    /// The Bayesian instructor.
    pub bayes: BayesParams,
    /// The infotaxis navigator.
    pub infotaxis: InfotaxisParams,
    /// Random layouts: when present, each episode seed draws the source, the start (and
    /// optionally the mean wind) from this region (`experiment::core::layout`).
    pub layout: Option<LayoutConfig>,
    /// A recorded plume the chemical sensor reads instead of the filament plume
    /// (docs/recorded-plumes.md); `None`: the simulator's puffs (and not written out, so a
    /// preset without a movie reads and lists as before).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub plume_movie: Option<MovieConfig>,
}

impl Default for Preset {
    fn default() -> Self {
        Self {
            description: "Fig. 8 setting: U0 = (0.4, 0) m/s, zeta = 5".to_string(),
            area: Area::default(),
            source: SourceConfig::default(),
            wind: WindConfig::default(),
            noise: NoiseConfig::default(),
            plume: PlumeConfig::default(),
            robot: RobotConfig::default(),
            sensor: SensorConfig::default(),
            episode: EpisodeConfig::default(),
            zigzag: ZigzagParams::default(),
            moth: MothParams::default(),
            bayes: BayesParams::default(),
            infotaxis: InfotaxisParams::default(),
            layout: None,
            plume_movie: None,
        }
    }
}

/// A field error and where it stands in the preset's text (1-based line and column), if it
/// is written there (a default value is not).
#[derive(Debug, Clone, PartialEq)]
pub struct LocatedError {
    /// The field and what is wrong.
    pub error: FieldError,
    /// (line, column) of the field in the file.
    pub at: Option<(usize, usize)>,
}

/// Why a preset could not be used.
#[derive(Debug, thiserror::Error)]
pub enum PresetError {
    /// The file could not be read.
    #[error("{file}: cannot read the preset: {error}")]
    Io {
        /// The file.
        file: String,
        /// Why.
        error: std::io::Error,
    },
    /// The text is not a preset (RON syntax, unknown field, wrong type).
    #[error("{file}:{line}:{col}: {what}")]
    Parse {
        /// The file.
        file: String,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        col: usize,
        /// What is wrong.
        what: String,
    },
    /// Values out of range, each located in the file where it is written.
    #[error("{}", located_lines(.file, .errors))]
    Invalid {
        /// The file.
        file: String,
        /// Every range error.
        errors: Vec<LocatedError>,
    },
}

fn located_lines(file: &str, errors: &[LocatedError]) -> String {
    errors
        .iter()
        .map(|e| match e.at {
            Some((l, c)) => format!("{file}:{l}:{c}: field {}", e.error),
            None => format!(
                "{file}: field `{}` (default value): {}",
                e.error.path, e.error.message
            ),
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The most cells the Bayesian map or the infotaxis belief may have (two arrays of f64 per
/// cell: 64 MB).
pub const MAX_MAP_CELLS: f64 = 4e6;

/// The most belief-cell visits an infotaxis search may take (a few minutes of work).
pub const MAX_BELIEF_WORK: f64 = 2e10;

impl Preset {
    /// Reads and checks a preset file.
    pub fn load(path: &Path) -> Result<Checked<Preset>, PresetError> {
        let file = crate::base::text::path(path);
        let src =
            crate::base::read_text(path, crate::base::read::MAX_SMALL_FILE).map_err(|error| {
                PresetError::Io {
                    file: file.clone(),
                    error,
                }
            })?;
        Self::parse(&src, &file)
    }

    /// Parses and checks preset text; `file` names it in errors.
    ///
    /// ```
    /// use anfis_osl::experiment::Preset;
    ///
    /// // Name only what differs from presets/default.ron:
    /// let p = Preset::parse("(wind: (u0: (1.0, 0.0)), noise: (zeta: 3.0))", "t.ron")?;
    /// assert_eq!(p.wind.u0.x, 1.0);
    /// assert_eq!(p.robot.start.x, 60.0, "the default start");
    /// // An out-of-range value is named with its line and column.
    /// let e = Preset::parse("(\n  wind: (k_x: -1.0),\n)", "bad.ron").unwrap_err();
    /// assert!(e.to_string().starts_with("bad.ron:2:10: field `wind.k_x`"), "{e}");
    /// # Ok::<(), anfis_osl::experiment::PresetError>(())
    /// ```
    pub fn parse(src: &str, file: &str) -> Result<Checked<Preset>, PresetError> {
        parse_ron(src, file)?
            .check()
            .map_err(|errors| PresetError::Invalid {
                file: file.to_string(),
                errors: errors
                    .into_iter()
                    .map(|error| LocatedError {
                        at: locate(src, &error.path),
                        error,
                    })
                    .collect(),
            })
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
            movie: self.plume_movie.clone(),
        }
    }

    /// Every field (leaf) of the preset with its RON text, in the file's order, each named by
    /// its dotted path ([`PresetField::path`]).
    pub fn fields(&self) -> Vec<PresetField> {
        fields_in(&ron::to_string(self).unwrap_or_default())
    }

    /// The preset as RON text (every field written out).
    pub fn to_ron(&self) -> String {
        let cfg = ron::ser::PrettyConfig::new()
            .depth_limit(2)
            .struct_names(false);
        ron::ser::to_string_pretty(self, cfg).unwrap_or_default()
    }
}

impl Checked<Preset> {
    /// The simulator's part, checked with the whole.
    pub fn world(&self) -> Checked<WorldConfig> {
        Checked::assume_valid(self.world_config())
    }

    /// What every navigator knows before it starts: the area and the control step.
    pub fn nav_context(&self) -> NavContext {
        NavContext {
            area: self.area.clone(),
            dt: self.episode.dt,
        }
    }

    /// The zigzag parameters, checked with the whole.
    pub fn zigzag_params(&self) -> Checked<ZigzagParams> {
        self.part(|p| &p.zigzag)
    }

    /// The moth parameters, checked with the whole.
    pub fn moth_params(&self) -> Checked<MothParams> {
        self.part(|p| &p.moth)
    }

    /// The Bayesian parameters, checked with the whole.
    pub fn bayes_params(&self) -> Checked<BayesParams> {
        self.part(|p| &p.bayes)
    }

    /// The infotaxis parameters, checked with the whole.
    pub fn infotaxis_params(&self) -> Checked<InfotaxisParams> {
        self.part(|p| &p.infotaxis)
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
        what: format!(
            "{prefix}{}",
            crate::base::text::message(&e.code.to_string())
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::core::field_path::set_field;
    use ron::Value;

    #[test]
    fn every_listed_field_is_located_and_set_by_its_path() {
        let p = Preset::default();
        let text = p.to_ron();
        let mut value: Value = ron::from_str(&text).unwrap();
        for f in p.fields() {
            assert!(
                locate(&text, &f.path()).is_some(),
                "{} in\n{text}",
                f.path()
            );
            let same: Value = ron::from_str(&f.text).unwrap();
            set_field(&mut value, &f.path(), &same).unwrap_or_else(|e| panic!("{e}"));
        }
        let back: Preset = value.into_rust().unwrap();
        assert_eq!(back, p);
    }

    #[test]
    fn the_default_is_presets_default_ron() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/presets/default.ron");
        let file = Preset::load(Path::new(path)).expect("presets/default.ron loads");
        assert_eq!(*file, Preset::default());
        assert!(Preset::default().check().is_ok());
    }
}
