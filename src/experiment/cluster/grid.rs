//! Parameter sweeps: a grid over any preset fields (`--set wind.u0.0=0.5,1.0,1.5 --set
//! noise.zeta=1,3,5`, or a sweep file in RON) over base presets. Every combination becomes a
//! preset named by its base and its values (`paper-test2 wind.u0.0=0.5 noise.zeta=1`) that runs
//! through eval, shards and merge like any preset; the summary groups by the swept values.
//!
//! A field is a dotted path into the preset as its file writes it (`noise.zeta`,
//! `source.release_rate`, `robot.max_turn_rate`); a number after a tuple picks one of its
//! components (`wind.u0.0` is U0's x component). Values are RON (`0.5`, `(1.0, 0.0)`,
//! `Some(2.0)`, `None`); a bare value for an optional field is taken as `Some`. Values are named
//! in one canonical form, whatever spacing they were written with.

use ron::Value;

use crate::base::text::excerpt;
use crate::base::{Checked, Validate};
use crate::experiment::core::field_path::{set_field, value_text};
use crate::experiment::core::preset::Preset;
use crate::experiment::core::shape::checked_product;
use crate::experiment::error::ExperimentError;

/// The most presets a grid may expand into (each is held in memory, about 2 KB).
pub const MAX_GRID_PRESETS: usize = 100_000;

/// One swept field and the values it takes.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// Dotted path of the field (`noise.zeta`, `wind.u0.0`).
    pub field: String,
    /// The values, each with its canonical text.
    pub values: Vec<(String, Value)>,
    /// Where it was given, when in a sweep file (`sweep.ron:4`): errors about it name it.
    pub origin: Option<String>,
}

impl Axis {
    /// The axis of `field` over `values`; refused when a value repeats or none is given.
    pub fn new(field: &str, values: Vec<Value>) -> Result<Self, ExperimentError> {
        let field = field.trim();
        let bad = |what: String| ExperimentError::BadSweep {
            what: format!("`{}`: {what}", excerpt(field)),
        };
        if field.is_empty() || field.split('.').any(str::is_empty) {
            return Err(bad("expected a dotted field name like noise.zeta".into()));
        }
        if values.is_empty() {
            return Err(bad("no values".into()));
        }
        // A set of the texts seen: an axis of 100,001 values is checked in linear time.
        let mut seen = std::collections::HashSet::with_capacity(values.len());
        let mut named: Vec<(String, Value)> = Vec::with_capacity(values.len());
        for v in values {
            let text = value_text(&v);
            if !seen.insert(text.clone()) {
                return Err(bad(format!("value {} given twice", excerpt(&text))));
            }
            named.push((text, v));
        }
        Ok(Self {
            field: field.to_string(),
            values: named,
            origin: None,
        })
    }

    /// Parses `field=v1,v2,...` (commas inside brackets or quotes belong to a value).
    pub fn parse(arg: &str) -> Result<Self, ExperimentError> {
        let bad = |what: &str| ExperimentError::BadSweep {
            what: format!("`{}`: {what}", excerpt(arg)),
        };
        let (field, list) = arg
            .split_once('=')
            .ok_or_else(|| bad("expected FIELD=V1,V2,..., like noise.zeta=1,3,5"))?;
        let values = split_top_level(list)
            .into_iter()
            .map(|text| {
                ron::from_str::<Value>(text.trim()).map_err(|e| ExperimentError::BadSweep {
                    what: format!(
                        "`{}`: `{}` is not a RON value: {}",
                        excerpt(arg),
                        excerpt(text.trim()),
                        excerpt(&e.code.to_string())
                    ),
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        Self::new(field, values)
    }
}

/// The product of its axes, the first axis slowest.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Grid {
    /// The swept fields in order.
    pub axes: Vec<Axis>,
}

/// A preset of a sweep with the names reports give it.
#[derive(Debug, Clone)]
pub struct SweptPreset {
    /// Its name in reports: the base's, then `field=value` for each swept field.
    pub name: String,
    /// The base preset's name.
    pub base: String,
    /// The canonical text of each swept field's value, in the grid's field order.
    pub values: Vec<String>,
    /// The preset.
    pub preset: Checked<Preset>,
}

impl Grid {
    /// Adds an axis; a field swept twice is refused.
    pub fn push(&mut self, axis: Axis) -> Result<(), ExperimentError> {
        if self.axes.iter().any(|a| a.field == axis.field) {
            return Err(ExperimentError::BadSweep {
                what: format!("{}`{}` is swept twice", at(&axis), excerpt(&axis.field)),
            });
        }
        self.axes.push(axis);
        Ok(())
    }

    /// The swept fields.
    pub fn fields(&self) -> Vec<String> {
        self.axes.iter().map(|a| a.field.clone()).collect()
    }

    /// Every base with every combination of values, base-major; the count is checked before
    /// any preset is made (at most [`MAX_GRID_PRESETS`]).
    pub fn expand(
        &self,
        bases: &[(String, Checked<Preset>)],
    ) -> Result<Vec<SweptPreset>, ExperimentError> {
        let mut factors = vec![(bases.len(), "base presets".to_string())];
        for a in &self.axes {
            factors.push((a.values.len(), format!("values of {}", a.field)));
        }
        let named: Vec<(usize, &str)> = factors.iter().map(|(n, w)| (*n, w.as_str())).collect();
        let total = checked_product(&named, MAX_GRID_PRESETS)?;
        let mut out = Vec::with_capacity(total);
        for (base, preset) in bases {
            if self.axes.is_empty() {
                out.push(SweptPreset {
                    name: base.clone(),
                    base: base.clone(),
                    values: Vec::new(),
                    preset: preset.clone(),
                });
                continue;
            }
            let root = to_value(preset, base)?;
            let combos: usize = self.axes.iter().map(|a| a.values.len()).product();
            for c in 0..combos {
                let (mut rest, mut value) = (c, root.clone());
                let mut picks = vec![0; self.axes.len()];
                for (i, a) in self.axes.iter().enumerate().rev() {
                    picks[i] = rest % a.values.len();
                    rest /= a.values.len();
                }
                let mut name = base.clone();
                let mut values = Vec::with_capacity(picks.len());
                for (a, &k) in self.axes.iter().zip(&picks) {
                    let (text, v) = &a.values[k];
                    name.push_str(&format!(" {}={text}", a.field));
                    set_field(&mut value, &a.field, v).map_err(|what| {
                        ExperimentError::BadSweep {
                            what: format!(
                                "{}{base}: `{}={}`: {what}",
                                at(a),
                                excerpt(&a.field),
                                excerpt(text)
                            ),
                        }
                    })?;
                    values.push(text.clone());
                }
                let preset = from_value(value, &name)?;
                out.push(SweptPreset {
                    name,
                    base: base.clone(),
                    values,
                    preset,
                });
            }
        }
        Ok(out)
    }
}

/// `FILE:LINE: ` of an axis given in a sweep file, or nothing.
fn at(axis: &Axis) -> String {
    axis.origin
        .as_ref()
        .map_or(String::new(), |o| format!("{o}: "))
}

/// Splits at commas outside brackets and quotes.
fn split_top_level(s: &str) -> Vec<&str> {
    let (mut parts, mut depth, mut quoted, mut from) = (Vec::new(), 0i32, false, 0);
    let mut prev = '\0';
    for (i, c) in s.char_indices() {
        match c {
            '"' if prev != '\\' => quoted = !quoted,
            '(' | '[' | '{' if !quoted => depth += 1,
            ')' | ']' | '}' if !quoted => depth -= 1,
            ',' if !quoted && depth == 0 => {
                parts.push(&s[from..i]);
                from = i + 1;
            }
            _ => {}
        }
        prev = c;
    }
    parts.push(&s[from..]);
    parts
}

fn to_value(preset: &Preset, name: &str) -> Result<Value, ExperimentError> {
    let bad = |what: String| ExperimentError::BadSweep {
        what: format!("{name}: {what}"),
    };
    let text = ron::to_string(preset).map_err(|e| bad(e.to_string()))?;
    ron::from_str(&text).map_err(|e| bad(e.to_string()))
}

fn from_value(value: Value, name: &str) -> Result<Checked<Preset>, ExperimentError> {
    let preset: Preset = value.into_rust().map_err(|e| ExperimentError::BadSweep {
        what: format!("{name}: {e}"),
    })?;
    preset
        .check()
        .map_err(|errors| ExperimentError::invalid(name, errors))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    fn base() -> Vec<(String, Checked<Preset>)> {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/presets/paper-test2.ron");
        vec![(
            "paper-test2".to_string(),
            Preset::load(Path::new(path)).unwrap(),
        )]
    }

    #[test]
    fn a_grid_names_its_presets_by_their_values() {
        let mut g = Grid::default();
        g.push(Axis::parse("wind.u0.0=0.5, 1.0,1.5").unwrap())
            .unwrap();
        g.push(Axis::parse("noise.zeta=1,3.0").unwrap()).unwrap();
        g.push(Axis::parse("robot.max_turn_rate=0.5,None").unwrap())
            .unwrap();
        let out = g.expand(&base()).unwrap();
        assert_eq!(out.len(), 3 * 2 * 2);
        assert_eq!(
            out[0].name,
            "paper-test2 wind.u0.0=0.5 noise.zeta=1 robot.max_turn_rate=0.5"
        );
        assert_eq!(out[11].values, ["1.5", "3", "None"]);
        assert_eq!(out[11].preset.wind.u0.x, 1.5);
        assert_eq!(out[11].preset.wind.u0.y, 0.0);
        assert_eq!(out[11].preset.noise.zeta, 3.0);
        assert_eq!(out[0].preset.robot.max_turn_rate, Some(0.5));
        assert_eq!(out[11].preset.robot.max_turn_rate, None);
        // Everything not swept is the base's.
        let mut same = (*out[5].preset).clone();
        let b = &base()[0].1;
        same.wind.u0 = b.wind.u0;
        same.noise.zeta = b.noise.zeta;
        same.robot.max_turn_rate = b.robot.max_turn_rate;
        assert_eq!(same, **b);
        // Without axes a base is itself, bit for bit.
        let plain = Grid::default().expand(&base()).unwrap();
        assert_eq!(*plain[0].preset, **b);
    }

    #[test]
    fn tuples_and_lists_of_values() {
        let a = Axis::parse("wind.u0=(0.5, 0), (1.0,0.0)").unwrap();
        assert_eq!(
            a.values.iter().map(|(t, _)| t.as_str()).collect::<Vec<_>>(),
            ["(0.5,0)", "(1,0)"]
        );
        let mut g = Grid::default();
        g.push(a).unwrap();
        assert_eq!(g.expand(&base()).unwrap()[1].preset.wind.u0.x, 1.0);
    }

    #[test]
    fn bad_sweeps_are_named() {
        let err = |arg: &str| {
            let mut g = Grid::default();
            let r = Axis::parse(arg)
                .and_then(|a| g.push(a))
                .and_then(|()| g.expand(&base()));
            r.map(|_| ()).unwrap_err().to_string()
        };
        assert!(err("noise.zeta").contains("expected FIELD=V1,V2"));
        assert!(err("noise.zeta=1,1").contains("given twice"));
        assert!(err("noise.zeta=").contains("not a RON value"));
        let e = err("wind.speed=1");
        assert!(e.contains("no field `speed`") && e.contains("k_x"), "{e}");
        let e = err("wind.u0=0.5,1.0");
        assert!(e.contains("tuple") && e.contains("wind.u0.0"), "{e}");
        assert!(err("wind.u0.2=1").contains("component 0 to 1"));
        let e = err("noise.zeta=-1");
        assert!(
            e.contains("noise.zeta=-1") && e.contains("`noise.zeta`"),
            "{e}"
        );
        assert!(err("noise.zeta=\"x\"").contains("paper-test2 noise.zeta=\"x\""));
        let mut g = Grid::default();
        g.push(Axis::parse("noise.zeta=1").unwrap()).unwrap();
        assert!(
            g.push(Axis::parse("noise.zeta=2").unwrap())
                .unwrap_err()
                .to_string()
                .contains("twice")
        );
        // Too many presets is refused before any is made.
        let mut g = Grid::default();
        for f in ["noise.zeta", "noise.gain", "wind.k_x"] {
            let list: Vec<String> = (1..=50).map(|v| v.to_string()).collect();
            g.push(Axis::parse(&format!("{f}={}", list.join(","))).unwrap())
                .unwrap();
        }
        let e = g.expand(&base()).map(|_| ()).unwrap_err().to_string();
        assert!(
            e.contains("50 values of noise.zeta") && e.contains("125000"),
            "{e}"
        );
    }
}
