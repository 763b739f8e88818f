//! Initial models from clusters, MATLAB genfis's `SubtractiveClustering` (formerly genfis2)
//! and `FCMClustering` (formerly genfis3): the inputs and the output are clustered
//! together, each cluster becomes one rule, and each input gets one gaussmf per cluster
//! centred on the cluster's centre (so input i's MF j belongs to rule j alone).
//!
//! Widths: subclust's sigma per input, r_a (max - min) / sqrt(8) (MATLAB's); FCM's, the
//! mean over the rows with a membership strictly between 0 and 1 of |x - c| / sqrt(-2 ln u),
//! the Gaussian inverted at each row's membership (our reading of genfis3's
//! `computemfparams`; no MATLAB was run to compare). Consequents start at 0, as the grid's:
//! the first hybrid epoch solves them.

use super::cluster::{FcmOptions, SubclustOptions, fcm, subclust};
use super::error::{AnfisError, Result};
use super::mf::{MIN_WIDTH, Mf, MfKind};
use super::model::{InputVar, Model};
use super::rule_base::RuleBase;
use super::train_data::TrainData;

/// How the initial rule base is made (MATLAB genfis's option sets).
#[derive(Debug, Clone, PartialEq, Default)]
pub enum Genfis {
    /// Grid partition: every combination of the inputs' MFs (`TrainParams::mfs`).
    #[default]
    Grid,
    /// Subtractive clustering of [inputs, output] (genfis2): as many rules as clusters.
    Subclust(SubclustOptions),
    /// Fuzzy c-means of [inputs, output] (genfis3): `clusters` rules.
    Fcm(FcmOptions),
}

impl Genfis {
    /// The name the command line and the dashboard use: `grid`, `subclust` or `fcm`.
    pub fn name(&self) -> &'static str {
        match self {
            Genfis::Grid => "grid",
            Genfis::Subclust(_) => "subclust",
            Genfis::Fcm(_) => "fcm",
        }
    }
}

/// Most rows clustered: subtractive clustering costs rows^2 distances, so larger data sets
/// are clustered on this many rows spread evenly over them (every k-th row); the model is
/// still trained on every row. 20,000 rows of 13 columns cluster in about 10 s here.
pub const MAX_CLUSTER_ROWS: usize = 20_000;

/// [inputs, output] side by side, row-major, on at most `max_rows` evenly spaced rows (every
/// k-th, the first kept).
fn joint_rows(train: &TrainData, max_rows: usize) -> (Vec<f64>, usize) {
    let n = train.n_inputs();
    let rows = train.rows();
    let step = rows.div_ceil(max_rows.max(1)).max(1);
    let mut data = Vec::with_capacity((rows / step + 1) * (n + 1));
    for k in (0..rows).step_by(step) {
        data.extend_from_slice(&train.x[k * n..(k + 1) * n]);
        data.push(train.y[k]);
    }
    (data, n + 1)
}

impl Model {
    /// The initial model of subtractive clustering on `train` (genfis2): one rule per
    /// cluster, gaussmf inputs of width r_a (max - min) / sqrt(8).
    pub fn from_subclust(train: &TrainData, opt: &SubclustOptions) -> Result<Model> {
        let (data, dims) = joint_rows(train, MAX_CLUSTER_ROWS);
        let found = subclust(&data, dims, opt)?;
        let n = train.n_inputs();
        let clusters = found.centres.len() / dims;
        let centre = |j: usize, i: usize| found.centres[j * dims + i];
        let sigma = |_: usize, i: usize| found.sigmas[i].max(MIN_WIDTH);
        cluster_model(train, clusters, n, centre, sigma)
    }

    /// The initial model of fuzzy c-means on `train` (genfis3): `opt.clusters` rules,
    /// gaussmf inputs at the centres with widths from the memberships (module docs).
    pub fn from_fcm(train: &TrainData, opt: &FcmOptions) -> Result<Model> {
        let (data, dims) = joint_rows(train, MAX_CLUSTER_ROWS);
        let found = fcm(&data, dims, opt)?;
        let n = train.n_inputs();
        let rows = data.len() / dims;
        let c = opt.clusters;
        let ranges = train.input_ranges();
        let mut sigmas = vec![0.0; c * n];
        for j in 0..c {
            for i in 0..n {
                let cji = found.centres[j * dims + i];
                let (mut sum, mut count) = (0.0, 0usize);
                for k in 0..rows {
                    let u = found.memberships[j * rows + k];
                    if u > 0.0 && u < 1.0 {
                        sum += (data[k * dims + i] - cji).abs() / (-2.0 * u.ln()).sqrt();
                        count += 1;
                    }
                }
                let width = ranges[i][1] - ranges[i][0];
                // No row to invert from (every membership 0 or 1): subclust's width at
                // MATLAB's default radius 0.5.
                let s = if count > 0 && sum > 0.0 {
                    sum / count as f64
                } else {
                    0.5 * width / 8f64.sqrt()
                };
                sigmas[j * n + i] = s.max(MIN_WIDTH);
            }
        }
        let centre = |j: usize, i: usize| found.centres[j * dims + i];
        let sigma = |j: usize, i: usize| sigmas[j * n + i];
        cluster_model(train, c, n, centre, sigma)
    }
}

/// The model of `clusters` rules on `n` inputs, rule j using MF j of every input,
/// gaussmf [sigma(j, i), centre(j, i)].
fn cluster_model(
    train: &TrainData,
    clusters: usize,
    n: usize,
    centre: impl Fn(usize, usize) -> f64,
    sigma: impl Fn(usize, usize) -> f64,
) -> Result<Model> {
    if clusters == 0 {
        return Err(AnfisError::InvalidData(
            "clustering found no cluster: no rule to start from".into(),
        ));
    }
    let mut inputs = Vec::with_capacity(n);
    for (i, range) in train.input_ranges().into_iter().enumerate().take(n) {
        let mut mfs = Vec::with_capacity(clusters);
        for j in 0..clusters {
            let mf =
                Mf::from_params(MfKind::Gauss, &[sigma(j, i), centre(j, i)]).ok_or_else(|| {
                    AnfisError::Numerical(format!("cluster {}: no gaussmf of its width", j + 1))
                })?;
            mfs.push(mf);
        }
        inputs.push(InputVar {
            name: train.input_names[i].clone(),
            range,
            labels: (1..=clusters)
                .map(|a| format!("in{}cluster{a}", i + 1))
                .collect(),
            mfs,
        });
    }
    let rules: Vec<Vec<usize>> = (0..clusters).map(|j| vec![j; n]).collect();
    let model = Model {
        name: "anfis".to_string(),
        inputs,
        output_name: train.output_name.clone(),
        output_range: train.output_range(),
        output: Default::default(),
        rules: RuleBase::Grid,
        consequents: Vec::new(),
        training: None,
        navigator: None,
    };
    let model = model.with_rules(&rules)?;
    model.validate()?;
    Ok(model)
}
