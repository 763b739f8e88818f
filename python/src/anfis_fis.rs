//! The .fis text `anfis-osl export --model FILE` writes: the system named after the model
//! file's stem, and a model of the paper's six inputs given the paper's fuzzy-set names
//! ([`anfis_osl::nav::name_paper_sets`], the command's own rule).

use anfis_osl::anfis::{Model, to_fis};

/// The model's .fis text, its system named `name` when given.
pub fn export_text(model: &Model, name: Option<&str>) -> String {
    let osl = anfis_osl::nav::has_paper_inputs(model);
    if name.is_none_or(|n| n == model.name) && !osl {
        return to_fis(model);
    }
    let mut m = model.clone();
    if let Some(n) = name {
        m.name = n.to_string();
    }
    anfis_osl::nav::name_paper_sets(&mut m);
    to_fis(&m)
}
