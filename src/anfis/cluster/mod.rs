//! Clustering for initial rule bases, with MATLAB's semantics and option names: fuzzy
//! c-means (`fcm`, genfis3's) and subtractive clustering (`subclust`, genfis2's). Data
//! are row-major (rows x dims), usually the inputs and the output side by side as
//! MATLAB clusters them.

mod fcm;
mod subclust;

pub use fcm::{Fcm, FcmOptions, fcm};
pub use subclust::{Subclust, SubclustOptions, subclust};
