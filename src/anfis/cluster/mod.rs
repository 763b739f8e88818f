//! Clustering for initial rule bases, with MATLAB's semantics and option names: fuzzy
//! c-means (`fcm`, genfis3's) and subtractive clustering (`subclust`, genfis2's). Data
//! are row-major (rows x dims), usually the inputs and the output side by side as
//! MATLAB clusters them.

mod fcm;
mod subclust;

pub use fcm::{Fcm, FcmOptions, fcm};
pub use subclust::{Subclust, SubclustOptions, subclust};

use super::error::{AnfisError, Result};

/// The rows of `data` (rows x `dims`, row-major): an error when the values do not make whole
/// rows (or none) or one is not finite (its row and column named).
fn rows_of(data: &[f64], dims: usize) -> Result<usize> {
    if dims == 0 || !data.len().is_multiple_of(dims) || data.is_empty() {
        return Err(AnfisError::InvalidData(format!(
            "{} values do not make rows of {dims} columns",
            data.len()
        )));
    }
    if let Some(k) = data.iter().position(|v| !v.is_finite()) {
        return Err(AnfisError::InvalidData(format!(
            "row {}, column {}: not finite",
            k / dims + 1,
            k % dims + 1
        )));
    }
    Ok(data.len() / dims)
}
