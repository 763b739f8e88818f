//! [`RowBuilder`], the small stateful builder that turns each control step's readings into a
//! model's input row, with the memory ([`Memory`]) the remembering inputs need. One builder
//! serves one search: the ANFIS navigator owns one, and the training-data generator replays a
//! search's trace through one, so a model is trained on exactly the rows it is later given.

use super::NavError;
use super::inputs::InputRow;
pub use super::memory::{HIT_RATE_S, Memory, RHO_MEMORY_S, T_LAST_CAP_S};
use crate::anfis::Model;
use crate::sim::Readings;

/// Builds a model's input row step by step: the inputs and the memory they need.
///
/// ```
/// use anfis_osl::nav::{InputRow, RowBuilder};
/// use anfis_osl::sim::Readings;
///
/// let inputs = InputRow::from_names(&["rho", "t_last", "last_along"])?;
/// let mut b = RowBuilder::new(inputs);
/// // A detection at (50, 0) at t = 1 s in a wind toward +x...
/// let mut r = Readings::at(1.0, 50.0, 0.0, 0.0, 1.0, 0.0);
/// r.detected = true;
/// r.rho = 2.0;
/// assert_eq!(b.observe(&r), &[2.0, 0.0, 0.0]);
/// // ...then nothing at (53, 0), 3 m downwind of it, at t = 4 s.
/// let r = Readings::at(4.0, 53.0, 0.0, 0.0, 1.0, 0.0);
/// assert_eq!(b.observe(&r), &[0.0, 3.0, 3.0]);
/// # Ok::<(), anfis_osl::nav::NavError>(())
/// ```
#[derive(Debug, Clone)]
pub struct RowBuilder {
    inputs: InputRow,
    memory: Memory,
    row: Vec<f64>,
}

impl RowBuilder {
    /// A builder for a search that has not started.
    pub fn new(inputs: InputRow) -> Self {
        Self {
            row: vec![0.0; inputs.len()],
            inputs,
            memory: Memory::default(),
        }
    }

    /// A builder of the row `model` takes (its inputs by name: [`InputRow::for_model`]).
    pub fn for_model(model: &Model) -> Result<Self, NavError> {
        Ok(Self::new(InputRow::for_model(model)?))
    }

    /// The inputs built.
    pub fn inputs(&self) -> InputRow {
        self.inputs
    }

    /// The memory so far.
    pub fn memory(&self) -> &Memory {
        &self.memory
    }

    /// Takes one control step's readings (every step of the search, in order) and returns
    /// the row for them.
    pub fn observe(&mut self, r: &Readings) -> &[f64] {
        self.memory.update(r);
        self.inputs.fill_with(r, &self.memory, &mut self.row);
        &self.row
    }

    /// The row of the latest readings observed.
    pub fn row(&self) -> &[f64] {
        &self.row
    }
}
