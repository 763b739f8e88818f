//! The shipped models load, take the six OSL inputs and are what reproduce.md says.

use std::path::Path;

use anfis_osl::anfis::load_model;
use anfis_osl::nav::anfis::check_model;

#[test]
fn shipped_models_are_64_rule_osl_models_trained_500_epochs() {
    for name in ["mo-anfis", "ba-anfis", "fu-anfis"] {
        let path = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("models")
            .join(format!("{name}.ron"));
        let m = load_model(&path).unwrap_or_else(|e| panic!("{e}"));
        check_model(&m).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(m.n_rules(), 64, "{name}");
        assert_eq!(m.mf_counts(), vec![2; 6], "{name}");
        let t = m.training.as_ref().expect("training metadata");
        assert_eq!(t.epochs_run, 500, "{name}");
        assert_eq!(t.rmse_train.len(), 500, "{name}");
        let y = m
            .eval(&[1.0, 0.0, 1.0, 40.0, -5.0, 3.0])
            .expect("evaluates");
        assert!(y.is_finite());
    }
}
