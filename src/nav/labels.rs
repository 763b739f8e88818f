//! The paper's fuzzy-set names (Table I) for a model of its six inputs: a model of u_x, u_y,
//! rho, x, y, psi with 2 MFs each whose labels are MATLAB's defaults (`in1mf1`, ...) gets
//! Slow/Fast, Low/High, Small/Large and Little/Big, as the paper's figures name them. What
//! `anfis-osl export` and the Python package's `Model.to_fis` write.

use super::inputs::InputRow;
use crate::anfis::Model;

/// The paper's Table I labels for the six inputs, in `InputRow::PAPER`'s order.
const PAPER_LABELS: [[&str; 2]; 6] = [
    ["Slow", "Fast"],
    ["Slow", "Fast"],
    ["Low", "High"],
    ["Small", "Large"],
    ["Small", "Large"],
    ["Little", "Big"],
];

/// Whether `model` is one of the paper's six inputs with 2 MFs each.
pub fn has_paper_inputs(model: &Model) -> bool {
    model.inputs.len() == PAPER_LABELS.len()
        && model
            .inputs
            .iter()
            .zip(InputRow::PAPER.names())
            .all(|(v, n)| v.name == n && v.mfs.len() == 2)
}

/// Gives a model of the paper's inputs the paper's labels where its labels are MATLAB's
/// defaults; any other model, and labels a user chose, stay as they are.
pub fn name_paper_sets(model: &mut Model) {
    if !has_paper_inputs(model) {
        return;
    }
    for (i, (v, labels)) in model.inputs.iter_mut().zip(PAPER_LABELS).enumerate() {
        if v.labels == [format!("in{}mf1", i + 1), format!("in{}mf2", i + 1)] {
            v.labels = labels.iter().map(|s| s.to_string()).collect();
        }
    }
}
