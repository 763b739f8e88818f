//! The training recipe `anfis-osl train` and the dashboard's training dialog share: a data
//! set, where the checking rows come from (every k-th row, a second set, or none), the
//! parameters; [`Recipe::prepare`] splits the data, checks the checking set's columns against
//! the training set's (the model's inputs) and checks the parameters, and
//! [`Prepared::fit`] trains. Where the data set comes from (a file, searches run now) is the
//! caller's: each reads or generates its own [`Dataset`].

use super::dataset::Dataset;
use super::error::{AnfisError, Result};
use super::model::Model;
use super::params::{TrainParams, ValidParams};
use super::report::{Control, EpochReport, TrainOutcome};
use super::train_data::TrainData;

/// Where the checking rows come from.
#[derive(Debug, Clone, PartialEq)]
pub enum Checking {
    /// No checking data.
    None,
    /// Every k-th row of the data set (rows k-1, 2k-1, ...), the rest train
    /// ([`Dataset::split_every`]).
    EveryKth(usize),
    /// A second data set with the same inputs.
    Set {
        /// The set's name in errors (its file).
        name: String,
        /// Its rows.
        data: Dataset,
    },
}

/// What to train on and how.
#[derive(Debug, Clone, PartialEq)]
pub struct Recipe {
    /// The data set (the last column the output).
    pub data: Dataset,
    /// Where the checking rows come from.
    pub checking: Checking,
    /// The engine's parameters.
    pub params: TrainParams,
}

/// A recipe ready to fit: the training and checking rows, the checked parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct Prepared {
    /// The training rows.
    pub train: TrainData,
    /// The checking rows, if any.
    pub check: Option<TrainData>,
    /// The parameters, checked.
    pub params: ValidParams,
}

impl Recipe {
    /// Splits the data as `checking` says, refuses a checking set whose number of columns is
    /// not the training set's ([`AnfisError::ColumnCount`]), then checks the parameters.
    pub fn prepare(self) -> Result<Prepared> {
        let (train, check) = match self.checking {
            Checking::None => (self.data.into_train_data()?, None),
            Checking::EveryKth(k) => {
                let (t, c) = self.data.split_every(k)?;
                (t.into_train_data()?, Some(c.into_train_data()?))
            }
            Checking::Set { name, data } => {
                let train = self.data.into_train_data()?;
                let check = data.into_train_data()?;
                if check.n_inputs() != train.n_inputs() {
                    return Err(AnfisError::ColumnCount {
                        set: name,
                        columns: check.n_inputs() + 1,
                        expected: train.n_inputs() + 1,
                    });
                }
                (train, Some(check))
            }
        };
        Ok(Prepared {
            train,
            check,
            params: self.params.check()?,
        })
    }
}

impl Prepared {
    /// Trains ([`ValidParams::fit`]): `on_epoch` gets every epoch's report and model.
    pub fn fit(
        &self,
        on_epoch: impl FnMut(&EpochReport, &Model) -> Control,
    ) -> Result<TrainOutcome> {
        self.params.fit(&self.train, self.check.as_ref(), on_epoch)
    }

    /// The initial model ([`ValidParams::initial_model`]): a grid, or the clusters' rules.
    pub fn initial_model(&self) -> Result<Model> {
        self.params.initial_model(&self.train)
    }

    /// Trains from `model` ([`ValidParams::fit_from`]), e.g. the one [`Prepared::initial_model`]
    /// made and [`Prepared::check_model_cost`] checked.
    pub fn fit_from(
        &self,
        model: Model,
        on_epoch: impl FnMut(&EpochReport, &Model) -> Control,
    ) -> Result<TrainOutcome> {
        self.params
            .fit_from(model, &self.train, self.check.as_ref(), on_epoch)
    }

    /// Rows of the checking data (0 without).
    pub fn check_rows(&self) -> usize {
        self.check.as_ref().map_or(0, TrainData::rows)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn set(names: &[&str], rows: usize) -> Dataset {
        let cols = names.len();
        let values = (0..rows * cols).map(|k| ((k * 7) % 13) as f64).collect();
        Dataset::new(names.iter().map(|s| s.to_string()).collect(), values).unwrap()
    }

    #[test]
    fn splits_checks_columns_and_parameters() {
        let recipe = |checking| Recipe {
            data: set(&["a", "b", "y"], 8),
            checking,
            params: TrainParams::default(),
        };
        let p = recipe(Checking::EveryKth(4)).prepare().unwrap();
        assert_eq!((p.train.rows(), p.check_rows()), (6, 2));
        let p = recipe(Checking::None).prepare().unwrap();
        assert_eq!((p.train.rows(), p.check_rows()), (8, 0));
        let e = recipe(Checking::Set {
            name: "c.csv".into(),
            data: set(&["a", "y"], 3),
        })
        .prepare()
        .unwrap_err();
        assert_eq!(e.to_string(), "c.csv: 2 columns, the training data has 3");
        let mut bad = recipe(Checking::None);
        bad.params.epochs = 0;
        assert!(matches!(
            bad.prepare(),
            Err(AnfisError::InvalidParam { field, .. }) if field == "epochs"
        ));
    }
}
