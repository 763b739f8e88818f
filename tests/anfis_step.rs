//! MATLAB's step-size rules on scripted error sequences.

use anfis_osl::anfis::{StepChange, StepSize};

fn run(errors: &[f64]) -> (Vec<StepChange>, f64) {
    let mut s = StepSize::new(1.0, 0.9, 1.1);
    let changes = (1..=errors.len()).map(|i| s.update(&errors[..i])).collect();
    (changes, s.k)
}

use StepChange::{Decreased as D, Increased as I, Unchanged as U};

#[test]
fn four_falls_increase() {
    let (c, k) = run(&[5.0, 4.0, 3.0, 2.0, 1.0]);
    assert_eq!(c, [U, U, U, U, I]);
    approx::assert_relative_eq!(k, 1.1);
}

#[test]
fn increase_waits_four_epochs_after_the_last_one() {
    let e: Vec<f64> = (0..13).map(|i| 100.0 - i as f64).collect();
    let (c, k) = run(&e);
    // Epoch indices 4, 8 and 12 increase; in between the rule is locked.
    assert_eq!(c, [U, U, U, U, I, U, U, U, I, U, U, U, I]);
    approx::assert_relative_eq!(k, 1.1f64.powi(3));
}

#[test]
fn oscillation_decreases_and_is_checked_first() {
    // E[4] < E[3] > E[2] < E[1] > E[0]: read back from the newest, down, up, down, up.
    let (c, k) = run(&[1.0, 3.0, 2.0, 4.0, 3.0]);
    assert_eq!(c, [U, U, U, U, D]);
    approx::assert_relative_eq!(k, 0.9);
    // Keep oscillating: locked until 4 epochs after the last decrease.
    let (c, _) = run(&[3.0, 1.0, 2.0, 1.0, 2.0, 1.0, 2.0, 1.0, 2.0, 1.0]);
    assert_eq!(c, [U, U, U, U, U, D, U, U, U, D]);
}

#[test]
fn the_two_rules_keep_separate_clocks() {
    // A decrease at index 4, then four falls ending at index 7: the increase rule only
    // counts epochs since the last increase, so it fires 3 epochs after the decrease.
    let (c, _) = run(&[1.0, 3.0, 2.0, 4.0, 3.0, 2.9, 2.8, 2.7, 2.6]);
    assert_eq!(c, [U, U, U, U, D, U, U, I, U]);
}

#[test]
fn flat_or_rising_errors_change_nothing() {
    let (c, k) = run(&[1.0; 8]);
    assert!(c.iter().all(|c| *c == U));
    assert_eq!(k, 1.0);
    let (c, _) = run(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
    assert!(c.iter().all(|c| *c == U));
}
