//! MATLAB's step-size rules for the normalised gradient step (method.md §5 step 6), a
//! documented concept of its own: [`StepSize`] holds k and the rules' bookkeeping.

/// Step size k and the bookkeeping of its rules.
#[derive(Debug, Clone, PartialEq)]
pub struct StepSize {
    /// Current step size (length of the parameter step, parameter units).
    pub k: f64,
    /// Factor of the decrease rule, in (0, 1) (MATLAB's default 0.9).
    pub decrease: f64,
    /// Factor of the increase rule, > 1 (MATLAB's default 1.1).
    pub increase: f64,
    /// 0-based epoch index of the last decrease (0 before any).
    pub last_decrease: usize,
    /// 0-based epoch index of the last increase (0 before any).
    pub last_increase: usize,
}

/// What `StepSize::update` did.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepChange {
    /// k was multiplied by the decrease factor (the error oscillated).
    Decreased,
    /// k was multiplied by the increase factor (the error fell four times in a row).
    Increased,
    /// Neither rule applied.
    Unchanged,
}

impl StepSize {
    /// Step size `k` with the rules' factors, before any epoch.
    pub fn new(k: f64, decrease: f64, increase: f64) -> StepSize {
        StepSize {
            k,
            decrease,
            increase,
            last_decrease: 0,
            last_increase: 0,
        }
    }

    /// Apply the rules after epoch `i = errors.len() - 1`, `errors` (E) being the training
    /// RMSE of every epoch so far. Decrease first: at least 4 epochs since the last
    /// decrease and `E[i] < E[i-1] > E[i-2] < E[i-3] > E[i-4]` -> `k *= decrease`; else at
    /// least 4 epochs since the last increase and `E[i] < E[i-1] < ... < E[i-4]` ->
    /// `k *= increase`. Fewer than five errors change nothing.
    pub fn update(&mut self, errors: &[f64]) -> StepChange {
        if errors.len() < 5 {
            return StepChange::Unchanged;
        }
        let i = errors.len() - 1;
        let e = |b: usize| errors[i - b];
        // Checked: the bookkeeping fields are public and may be ahead of `errors`.
        let since = |last: usize| i.checked_sub(last).is_some_and(|d| d >= 4);
        if since(self.last_decrease) && e(0) < e(1) && e(1) > e(2) && e(2) < e(3) && e(3) > e(4) {
            self.k *= self.decrease;
            self.last_decrease = i;
            return StepChange::Decreased;
        }
        if since(self.last_increase) && e(0) < e(1) && e(1) < e(2) && e(2) < e(3) && e(3) < e(4) {
            self.k *= self.increase;
            self.last_increase = i;
            return StepChange::Increased;
        }
        StepChange::Unchanged
    }
}
