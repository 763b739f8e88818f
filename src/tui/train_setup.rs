//! The training set-up dialog (`t`): where the data come from (generated now by an
//! instructor: which, how many searches, from which starts; or a CSV file), the checking data
//! (a split, a second file, or none), the initial rules (a grid of MFs per input, or one rule
//! per cluster of subtractive clustering at a radius or of fuzzy c-means with a number of
//! clusters), MF type, the rule outputs, epochs, the initial step and the step rules, the
//! method. Plain state: choices cycle with left/right, text fields edit with
//! [`LineEdit`]; `train_spec.rs` checks it into a `TrainSpec`.

use super::complete::complete;
use super::keys::{Key, KeyCode};
use super::lineedit::LineEdit;
use super::train_cost::Preview;
use crate::anfis::{Method, MfKind, OutputKind};
use crate::experiment::NavigatorKind;
use crate::experiment::core::generate::GenerateSpec;

/// The rows of the dialog.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Row {
    Data,
    Instructor,
    Searches,
    Starts,
    CsvFile,
    Checking,
    SplitEvery,
    CheckFile,
    Genfis,
    Radius,
    Clusters,
    Mfs,
    MfType,
    Output,
    Epochs,
    Step,
    StepDecrease,
    StepIncrease,
    Method,
}

const ROWS: [Row; 19] = [
    Row::Data,
    Row::Instructor,
    Row::Searches,
    Row::Starts,
    Row::CsvFile,
    Row::Checking,
    Row::SplitEvery,
    Row::CheckFile,
    Row::Genfis,
    Row::Radius,
    Row::Clusters,
    Row::Mfs,
    Row::MfType,
    Row::Output,
    Row::Epochs,
    Row::Step,
    Row::StepDecrease,
    Row::StepIncrease,
    Row::Method,
];

/// Where the rows come from: [`Data::Generate`] or [`Data::Csv`], by index.
const DATA: [&str; 2] = ["generate now", "CSV file"];
/// Where the checking rows come from, by index: a split, a file, none.
const CHECKING: [&str; 3] = ["split", "CSV file", "none"];

/// The initial rule bases, by index, as `train --genfis` names them.
const GENFIS: [&str; 3] = ["grid", "subclust", "fcm"];

/// Where the dialog's rows come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Data {
    /// Generated now by an instructor.
    Generate,
    /// Read from a CSV file.
    Csv,
}

/// Where the dialog's checking rows come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Checking {
    /// Every k-th row of the data.
    Split,
    /// A second CSV file.
    File,
    /// No checking data.
    None,
}

impl Row {
    /// The row's group (what pgup/pgdn jump between): the data, the checking data, the
    /// rules and MFs, the learning.
    pub fn group(self) -> usize {
        match self {
            Row::Data | Row::Instructor | Row::Searches | Row::Starts | Row::CsvFile => 0,
            Row::Checking | Row::SplitEvery | Row::CheckFile => 1,
            Row::Genfis | Row::Radius | Row::Clusters | Row::Mfs | Row::MfType | Row::Output => 2,
            _ => 3,
        }
    }
    /// The row's label.
    pub fn label(self) -> &'static str {
        match self {
            Row::Data => "data",
            Row::Instructor => "instructor",
            Row::Searches => "searches per start",
            Row::Starts => "starts (x,y; ..) m",
            Row::CsvFile => "CSV file",
            Row::Checking => "checking data",
            Row::SplitEvery => "every k-th row, k",
            Row::CheckFile => "checking CSV file",
            Row::Genfis => "initial rules",
            Row::Radius => "cluster radius",
            Row::Clusters => "clusters (rules)",
            Row::Mfs => "MFs per input",
            Row::MfType => "MF type",
            Row::Output => "rule outputs",
            Row::Epochs => "epochs",
            Row::Step => "initial step",
            Row::StepDecrease => "step decrease",
            Row::StepIncrease => "step increase",
            Row::Method => "method",
        }
    }
    /// The choices of a choice row: the instructors, rule bases, MF families, outputs and
    /// methods from their enums, in their order.
    pub fn choices(self) -> Vec<&'static str> {
        match self {
            Row::Data => DATA.to_vec(),
            Row::Instructor => GenerateSpec::INSTRUCTORS.map(NavigatorKind::name).to_vec(),
            Row::Checking => CHECKING.to_vec(),
            Row::Genfis => GENFIS.to_vec(),
            Row::MfType => MfKind::ALL.map(MfKind::name).to_vec(),
            Row::Output => OutputKind::ALL.map(OutputKind::name).to_vec(),
            Row::Method => Method::ALL.map(Method::name).to_vec(),
            _ => Vec::new(),
        }
    }
    fn is_path(self) -> bool {
        matches!(self, Row::CsvFile | Row::CheckFile)
    }
}

/// The dialog's state.
#[derive(Debug, Clone, PartialEq)]
pub struct TrainSetup {
    /// One editor per text row and one index per choice row, in [`ROWS`] order.
    pub texts: Vec<LineEdit>,
    pub choices: Vec<usize>,
    /// Index into [`TrainSetup::rows`] (the visible rows).
    pub selected: usize,
    pub errors: Vec<String>,
    /// Names matching the last tab in a file row.
    pub candidates: Vec<String>,
    /// What the set-up will cost (`train_cost.rs`), or why the engine would refuse its
    /// grid; `None` while a row it needs does not parse.
    pub preview: Option<Result<Preview, String>>,
    /// Enter was pressed once on a set-up above `train_cost::CONFIRM_S`: the next starts it.
    pub confirm: bool,
}

impl Default for TrainSetup {
    fn default() -> Self {
        let text = |r: Row| match r {
            Row::Searches => "20",
            Row::SplitEvery => "4",
            Row::Radius => "0.5",
            Row::Clusters => "4",
            Row::Mfs => "2",
            Row::Epochs => "100",
            Row::Step => "0.01",
            Row::StepDecrease => "0.9",
            Row::StepIncrease => "1.1",
            _ => "",
        };
        Self {
            texts: ROWS.iter().map(|&r| LineEdit::new(text(r))).collect(),
            choices: vec![0; ROWS.len()],
            selected: 0,
            errors: Vec::new(),
            candidates: Vec::new(),
            preview: None,
            confirm: false,
        }
    }
}

fn at(r: Row) -> usize {
    ROWS.iter().position(|&x| x == r).unwrap_or(0)
}

impl TrainSetup {
    /// The rows shown with the current choices, in order.
    pub fn rows(&self) -> Vec<Row> {
        let generate = self.data() == Data::Generate;
        let checking = self.checking();
        let genfis = self.genfis_name();
        ROWS.into_iter()
            .filter(|r| match r {
                Row::Instructor | Row::Searches | Row::Starts => generate,
                Row::CsvFile => !generate,
                Row::SplitEvery => checking == Checking::Split,
                Row::CheckFile => checking == Checking::File,
                Row::Mfs => genfis == "grid",
                Row::Radius => genfis == "subclust",
                Row::Clusters => genfis == "fcm",
                _ => true,
            })
            .collect()
    }
    /// The chosen index of a choice row.
    pub fn choice(&self, r: Row) -> usize {
        self.choices[at(r)]
    }
    /// Where the rows come from.
    pub fn data(&self) -> Data {
        [Data::Generate, Data::Csv][self.choice(Row::Data) % DATA.len()]
    }
    /// Where the checking rows come from.
    pub fn checking(&self) -> Checking {
        [Checking::Split, Checking::File, Checking::None]
            [self.choice(Row::Checking) % CHECKING.len()]
    }
    /// The chosen instructor.
    pub fn instructor(&self) -> NavigatorKind {
        let all = GenerateSpec::INSTRUCTORS;
        all[self.choice(Row::Instructor) % all.len()]
    }
    /// The chosen MF family.
    pub fn mf_kind(&self) -> MfKind {
        MfKind::ALL[self.choice(Row::MfType) % MfKind::ALL.len()]
    }
    /// The chosen initial rule base's name: `grid`, `subclust` or `fcm`.
    pub fn genfis_name(&self) -> &'static str {
        GENFIS[self.choice(Row::Genfis) % GENFIS.len()]
    }
    /// The chosen rule outputs.
    pub fn output(&self) -> OutputKind {
        OutputKind::ALL[self.choice(Row::Output) % OutputKind::ALL.len()]
    }
    /// The chosen learning method.
    pub fn method(&self) -> Method {
        Method::ALL[self.choice(Row::Method) % Method::ALL.len()]
    }
    /// The text of a text row.
    pub fn text(&self, r: Row) -> String {
        self.texts[at(r)].text()
    }
    /// The editor of a text row.
    pub fn edit(&self, r: Row) -> &LineEdit {
        &self.texts[at(r)]
    }
    /// Sets a text row (tests).
    #[cfg(test)]
    pub fn set_text(&mut self, r: Row, text: &str) {
        self.texts[at(r)].set(text);
    }
    /// Sets a choice row by its label; false if it has no such choice (tests).
    #[cfg(test)]
    pub fn set_choice(&mut self, r: Row, label: &str) -> bool {
        match r.choices().iter().position(|c| *c == label) {
            Some(k) => {
                self.choices[at(r)] = k;
                true
            }
            None => false,
        }
    }
    /// The selected row.
    pub fn current(&self) -> Row {
        let rows = self.rows();
        rows[self.selected.min(rows.len() - 1)]
    }

    /// Moves to the first row of the next group (`down`), or of this group, or of the one
    /// before when already there.
    pub fn jump_group(&mut self, down: bool) {
        let rows = self.rows();
        let at = self.selected.min(rows.len() - 1);
        let g = rows[at].group();
        let first = |g: usize| rows.iter().position(|r| r.group() == g);
        self.selected = if down {
            rows.iter()
                .position(|r| r.group() > g)
                .unwrap_or(rows.len() - 1)
        } else {
            match first(g) {
                Some(f) if f < at => f,
                _ => (0..g).rev().find_map(first).unwrap_or(0),
            }
        };
    }

    /// Handles a key other than enter and esc; false when it is not the dialog's.
    pub fn handle(&mut self, key: Key) -> bool {
        let n = self.rows().len();
        let row = self.current();
        let choices = row.choices().len();
        match key.code {
            KeyCode::Tab if row.is_path() => {
                let c = complete(&self.text(row));
                self.texts[at(row)].set(&c.text);
                self.candidates = c.candidates;
                return true;
            }
            // Up and down stop at the ends (no wrap from the last row to the first).
            KeyCode::Down | KeyCode::Tab => self.selected = (self.selected + 1).min(n - 1),
            KeyCode::Up | KeyCode::BackTab => self.selected = self.selected.saturating_sub(1),
            KeyCode::PageDown | KeyCode::PageUp => self.jump_group(key.code == KeyCode::PageDown),
            KeyCode::Left | KeyCode::Right | KeyCode::Char(' ') if choices > 0 => {
                let c = &mut self.choices[at(row)];
                *c = if key.code == KeyCode::Left {
                    (*c + choices - 1) % choices
                } else {
                    (*c + 1) % choices
                };
                self.selected = self.selected.min(self.rows().len() - 1);
            }
            _ if choices == 0 => {
                if !self.texts[at(row)].handle(key) {
                    return false;
                }
            }
            _ => return false,
        }
        self.candidates.clear();
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_dialog_offers_every_instructor_mf_family_and_method() {
        assert_eq!(Row::Instructor.choices(), ["moth", "bayes", "infotaxis"]);
        assert_eq!(Row::Genfis.choices(), ["grid", "subclust", "fcm"]);
        assert_eq!(Row::Output.choices(), ["linear", "constant"]);
        assert_eq!(
            Row::MfType.choices(),
            [
                "gauss", "gbell", "trimf", "trapmf", "gauss2mf", "pimf", "dsigmf", "psigmf",
                "sigmf", "smf", "zmf"
            ]
        );
        assert_eq!(Row::Method.choices(), ["hybrid", "backprop"]);
        let mut s = TrainSetup::default();
        assert_eq!(s.instructor(), NavigatorKind::Moth);
        for (label, kind) in [
            ("bayes", NavigatorKind::Bayes),
            ("infotaxis", NavigatorKind::Infotaxis),
        ] {
            assert!(s.set_choice(Row::Instructor, label));
            assert_eq!(s.instructor(), kind);
        }
        // Right arrow on the instructor row cycles moth -> bayes -> infotaxis -> moth.
        s.set_choice(Row::Instructor, "moth");
        s.selected = s.rows().iter().position(|&r| r == Row::Instructor).unwrap();
        let mut seen = Vec::new();
        for _ in 0..3 {
            seen.push(s.instructor());
            assert!(s.handle(Key::plain(KeyCode::Right)));
        }
        assert_eq!(seen, GenerateSpec::INSTRUCTORS);
        assert_eq!(s.instructor(), NavigatorKind::Moth);
        assert!(s.set_choice(Row::MfType, "gbell"));
        assert_eq!((s.mf_kind(), s.method()), (MfKind::GBell, Method::Hybrid));
        assert!(s.set_choice(Row::MfType, "trimf"));
        assert_eq!(s.mf_kind(), MfKind::Tri);
    }
}
