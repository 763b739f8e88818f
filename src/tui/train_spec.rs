//! The training set-up checked: [`TrainSetup::spec`] reads every row of the dialog and gives
//! a [`TrainSpec`] (where the rows come from, the checking data, the engine's parameters,
//! checked by the engine's own `TrainParams::check`), or every problem, each naming its row.

use std::path::PathBuf;

use nalgebra::Point2;

use super::train_setup::{Checking, Data, Row, TrainSetup};
use crate::anfis::cluster::{FcmOptions, SubclustOptions};
use crate::anfis::{Genfis, TrainParams};
use crate::base::Validate;
use crate::experiment::{NavigatorKind, Preset};
use crate::sim::geom::parse_point;

/// Most searches one training run may generate (per start).
pub const MAX_SEARCHES: usize = 500;
/// Most epochs of one run.
pub const MAX_EPOCHS: usize = 100_000;

/// Where the rows come from.
#[derive(Debug, Clone, PartialEq)]
pub enum DataSpec {
    /// Searches of `instructor` now, `searches` seeds at each of `starts` (empty: the
    /// preset's start).
    Generate {
        instructor: NavigatorKind,
        searches: usize,
        starts: Vec<Point2<f64>>,
    },
    /// A CSV data set (header row, the last column the output).
    Csv(PathBuf),
}

/// Where the checking rows come from.
#[derive(Debug, Clone, PartialEq)]
pub enum CheckSpec {
    /// Every k-th row of the data.
    Split(usize),
    /// A second CSV file with the same columns.
    File(PathBuf),
    /// No checking data.
    None,
}

/// A checked training set-up.
#[derive(Debug, Clone, PartialEq)]
pub struct TrainSpec {
    pub data: DataSpec,
    pub checking: CheckSpec,
    pub params: TrainParams,
}

impl TrainSetup {
    /// The chosen initial rule base with the radius or clusters its row holds (fcm's seed
    /// is `train --cluster-seed`'s default, 1); an error names the row that does not
    /// parse. The values' ranges are the engine's check (`TrainParams::check`).
    pub fn genfis(&self) -> Result<Genfis, String> {
        match self.genfis_name() {
            "subclust" => {
                let text = self.text(Row::Radius);
                let radii = text
                    .split(',')
                    .map(|t| t.trim().parse::<f64>())
                    .collect::<Result<Vec<f64>, _>>()
                    .map_err(|_| {
                        format!(
                            "{}: `{text}` is not a number or a comma list of numbers",
                            Row::Radius.label()
                        )
                    })?;
                Ok(Genfis::Subclust(SubclustOptions {
                    radii,
                    ..SubclustOptions::default()
                }))
            }
            "fcm" => {
                let text = self.text(Row::Clusters);
                let n = text.trim().parse::<usize>().map_err(|_| {
                    format!("{}: `{text}` is not a whole number", Row::Clusters.label())
                })?;
                Ok(Genfis::Fcm(FcmOptions::new(n)))
            }
            _ => Ok(Genfis::Grid),
        }
    }
    /// The set-up checked: every problem found, each naming its row.
    pub fn spec(&self, preset: &Preset) -> Result<TrainSpec, Vec<String>> {
        let mut errors = Vec::new();
        let mut whole = |r: Row, lo: usize, hi: usize| -> usize {
            match self.text(r).trim().parse::<usize>() {
                Ok(v) if (lo..=hi).contains(&v) => v,
                _ => {
                    errors.push(format!(
                        "{}: `{}` is not a whole number in {lo} ..= {hi}",
                        r.label(),
                        self.text(r)
                    ));
                    lo
                }
            }
        };
        let searches = whole(Row::Searches, 1, MAX_SEARCHES);
        let split = whole(Row::SplitEvery, 2, 100);
        let epochs = whole(Row::Epochs, 1, MAX_EPOCHS);
        let mut num = |r: Row| -> f64 {
            match self.text(r).trim().parse::<f64>() {
                Ok(v) if v.is_finite() => v,
                _ => {
                    errors.push(format!("{}: `{}` is not a number", r.label(), self.text(r)));
                    f64::NAN
                }
            }
        };
        let (step, dec, inc) = (
            num(Row::Step),
            num(Row::StepDecrease),
            num(Row::StepIncrease),
        );
        let genfis = self.genfis().unwrap_or_else(|e| {
            errors.push(e);
            Genfis::Grid
        });
        let grid = self.genfis_name() == "grid";
        let mfs: Vec<usize> = match self
            .text(Row::Mfs)
            .split(',')
            .map(|t| t.trim().parse::<usize>())
            .collect()
        {
            Ok(v) => v,
            // A clustered start has no MF counts (its row is hidden).
            Err(_) if !grid => TrainParams::default().mfs,
            Err(_) => {
                errors.push(format!(
                    "{}: `{}` is not a number or a comma list of numbers",
                    Row::Mfs.label(),
                    self.text(Row::Mfs)
                ));
                vec![2]
            }
        };
        let generate = self.data() == Data::Generate;
        let mut starts = Vec::new();
        if generate {
            for part in self
                .text(Row::Starts)
                .split(';')
                .filter(|s| !s.trim().is_empty())
            {
                match parse_point(part) {
                    Ok(p) if preset.area.contains(&p) => starts.push(p),
                    Ok(p) => errors.push(format!(
                        "{}: ({}, {}) lies outside the area",
                        Row::Starts.label(),
                        p.x,
                        p.y
                    )),
                    Err(e) => errors.push(format!(
                        "{}: `{}` is not x,y: {e}",
                        Row::Starts.label(),
                        part.trim()
                    )),
                }
            }
        }
        let mut path = |r: Row| -> PathBuf {
            let t = self.text(r);
            if t.trim().is_empty() {
                errors.push(format!("{}: type a file name (tab completes)", r.label()));
            }
            PathBuf::from(t.trim())
        };
        let data = if generate {
            DataSpec::Generate {
                instructor: self.instructor(),
                searches,
                starts,
            }
        } else {
            DataSpec::Csv(path(Row::CsvFile))
        };
        let checking = match self.checking() {
            Checking::Split => CheckSpec::Split(split),
            Checking::File => CheckSpec::File(path(Row::CheckFile)),
            Checking::None => CheckSpec::None,
        };
        let params = TrainParams {
            genfis,
            mfs,
            mf_kind: self.mf_kind(),
            output: self.output(),
            epochs,
            error_goal: 0.0,
            initial_step: step,
            step_decrease: dec,
            step_increase: inc,
            method: self.method(),
        };
        // Every parameter out of range, named by its row, unless that row is already
        // refused (a value that did not parse).
        for e in params.errors() {
            let row = param_row(&e.path);
            if !errors.iter().any(|x| x.starts_with(row)) {
                errors.push(format!("{row} ({}): {}", e.path, e.message));
            }
        }
        if errors.is_empty() {
            Ok(TrainSpec {
                data,
                checking,
                params,
            })
        } else {
            Err(errors)
        }
    }
}

/// The dialog row of a `TrainParams` field (the error goal has none: it is 0; nor have
/// subclust's squash, accept and reject ratios, MATLAB's defaults here).
fn param_row(field: &str) -> &'static str {
    match field {
        f if f.starts_with("radius") => Row::Radius.label(),
        "clusters" => Row::Clusters.label(),
        "mf" => Row::MfType.label(),
        "mfs" => Row::Mfs.label(),
        "epochs" => Row::Epochs.label(),
        "initial_step" => Row::Step.label(),
        "step_decrease" => Row::StepDecrease.label(),
        "step_increase" => Row::StepIncrease.label(),
        _ => "error goal",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::anfis::OutputKind;
    use crate::tui::keys::{Key, KeyCode};

    #[test]
    fn choices_show_their_rows_and_the_spec_is_checked() {
        let p = Preset::default();
        let mut s = TrainSetup::default();
        assert!(s.rows().contains(&Row::Searches) && !s.rows().contains(&Row::CsvFile));
        let spec = s.spec(&p).unwrap();
        assert_eq!(spec.params.epochs, 100);
        assert_eq!(spec.checking, CheckSpec::Split(4));
        assert!(matches!(spec.data, DataSpec::Generate { searches: 20, .. }));
        s.handle(Key::plain(KeyCode::Right));
        assert_eq!(s.choice(Row::Data), 1);
        assert!(s.rows().contains(&Row::CsvFile) && !s.rows().contains(&Row::Searches));
        let e = s.spec(&p).unwrap_err();
        assert!(e[0].starts_with("CSV file"), "{e:?}");
        s.set_choice(Row::Data, "generate now");
        s.set_text(Row::Epochs, "0");
        s.set_text(Row::StepDecrease, "1.5");
        s.set_text(Row::Starts, "60,-40; 500,0");
        let e = s.spec(&p).unwrap_err();
        assert!(e.iter().any(|x| x.starts_with("epochs")), "{e:?}");
        assert!(e.iter().any(|x| x.contains("outside the area")), "{e:?}");
        s.set_text(Row::Epochs, "10");
        s.set_text(Row::Starts, "60,-40; 80,30");
        let e = s.spec(&p).unwrap_err();
        assert!(e[0].contains("step_decrease"), "{e:?}");
        // Every parameter out of range is reported, each naming its row.
        s.set_text(Row::StepIncrease, "0.5");
        let e = s.spec(&p).unwrap_err();
        assert_eq!(e.len(), 2, "{e:?}");
        assert!(e[1].starts_with("step increase (step_increase)"), "{e:?}");
    }

    #[test]
    fn the_rule_base_choice_shows_its_own_row() {
        let mut s = TrainSetup::default();
        let has = |s: &TrainSetup, r: Row| s.rows().contains(&r);
        assert_eq!(s.genfis(), Ok(Genfis::Grid));
        assert!(has(&s, Row::Mfs) && !has(&s, Row::Radius) && !has(&s, Row::Clusters));
        s.selected = s.rows().iter().position(|&r| r == Row::Genfis).unwrap();
        assert!(s.handle(Key::plain(KeyCode::Right)));
        assert_eq!(s.genfis_name(), "subclust");
        assert!(has(&s, Row::Radius) && !has(&s, Row::Mfs) && !has(&s, Row::Clusters));
        s.set_text(Row::Radius, "0.4, 0.6");
        let Ok(Genfis::Subclust(o)) = s.genfis() else {
            panic!("{:?}", s.genfis())
        };
        assert_eq!(o.radii, [0.4, 0.6]);
        s.set_text(Row::Radius, "wide");
        assert!(s.genfis().unwrap_err().starts_with("cluster radius"));
        assert!(s.handle(Key::plain(KeyCode::Right)));
        assert_eq!(s.genfis_name(), "fcm");
        assert!(has(&s, Row::Clusters) && !has(&s, Row::Mfs) && !has(&s, Row::Radius));
        s.set_text(Row::Clusters, "3");
        assert_eq!(s.genfis(), Ok(Genfis::Fcm(FcmOptions::new(3))));
        assert!(s.set_choice(Row::Output, "constant"));
        assert_eq!(s.output(), OutputKind::Constant);
    }

    #[test]
    fn clustering_values_are_checked_by_the_engine_naming_their_rows() {
        let p = Preset::default();
        let mut s = TrainSetup::default();
        assert!(s.set_choice(Row::Genfis, "subclust"));
        s.set_text(Row::Mfs, "not read");
        assert!(matches!(
            s.spec(&p).unwrap().params.genfis,
            Genfis::Subclust(_)
        ));
        s.set_text(Row::Radius, "1.5");
        assert!(s.set_choice(Row::MfType, "trimf"));
        let e = s.spec(&p).unwrap_err();
        assert!(
            e.iter()
                .any(|x| x.starts_with("cluster radius (radius[0]): 1.5 is outside"))
        );
        assert!(
            e.iter().any(|x| x.starts_with("MF type (mf): subclust")),
            "{e:?}"
        );
        assert!(s.set_choice(Row::MfType, "gauss"));
        assert!(s.set_choice(Row::Genfis, "fcm"));
        s.set_text(Row::Clusters, "1");
        let e = s.spec(&p).unwrap_err();
        assert_eq!(e, ["clusters (rules) (clusters): need at least 2"]);
        s.set_text(Row::Clusters, "3");
        assert!(s.set_choice(Row::Output, "constant"));
        let spec = s.spec(&p).unwrap();
        assert_eq!(spec.params.genfis, Genfis::Fcm(FcmOptions::new(3)));
        assert_eq!(spec.params.output, OutputKind::Constant);
    }
}
