//! The dashboard's actions: what a key can ask for outside a dialog, with the name used in
//! keymap files, the command bar's label and the help's description (the help overlay, the
//! command bar and docs/dashboard.md's key table are generated from these).

/// Everything a key can ask the dashboard to do outside a form, a prompt or a dialog.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Action {
    Quit,
    Help,
    Pause,
    Step,
    SpeedDown,
    SpeedUp,
    Reset,
    NewSeed,
    NextNavigator,
    SwitchNavigator,
    Race,
    ToggleMap,
    ToggleAuto,
    FocusNext,
    FocusPrev,
    Zoom,
    ScrollUp,
    ScrollDown,
    PageUp,
    PageDown,
    MessageLog,
    Train,
    CancelTrain,
    Watch,
    SaveModel,
    LoadModel,
    EditPreset,
    OpenPreset,
    SavePreset,
    ExportStats,
    ExportFrame,
    Suspend,
}

impl Action {
    /// Every action, in the order of the help and the key table.
    pub const ALL: [Action; 32] = [
        Action::Quit,
        Action::Help,
        Action::Pause,
        Action::Step,
        Action::SpeedDown,
        Action::SpeedUp,
        Action::Reset,
        Action::NewSeed,
        Action::NextNavigator,
        Action::SwitchNavigator,
        Action::Race,
        Action::ToggleMap,
        Action::ToggleAuto,
        Action::FocusNext,
        Action::FocusPrev,
        Action::Zoom,
        Action::ScrollUp,
        Action::ScrollDown,
        Action::PageUp,
        Action::PageDown,
        Action::MessageLog,
        Action::Train,
        Action::CancelTrain,
        Action::Watch,
        Action::SaveModel,
        Action::LoadModel,
        Action::EditPreset,
        Action::OpenPreset,
        Action::SavePreset,
        Action::ExportStats,
        Action::ExportFrame,
        Action::Suspend,
    ];

    /// The name used in the override file.
    pub fn name(self) -> &'static str {
        match self {
            Action::Quit => "quit",
            Action::Help => "help",
            Action::Pause => "pause",
            Action::Step => "step",
            Action::SpeedDown => "speed_down",
            Action::SpeedUp => "speed_up",
            Action::Reset => "reset",
            Action::NewSeed => "new_seed",
            Action::NextNavigator => "next_navigator",
            Action::SwitchNavigator => "switch_navigator",
            Action::Race => "race",
            Action::ToggleMap => "toggle_map",
            Action::ToggleAuto => "toggle_auto",
            Action::FocusNext => "focus_next",
            Action::FocusPrev => "focus_prev",
            Action::Zoom => "zoom",
            Action::ScrollUp => "scroll_up",
            Action::ScrollDown => "scroll_down",
            Action::PageUp => "page_up",
            Action::PageDown => "page_down",
            Action::MessageLog => "message_log",
            Action::Train => "train",
            Action::CancelTrain => "cancel_train",
            Action::Watch => "watch",
            Action::SaveModel => "save_model",
            Action::LoadModel => "load_model",
            Action::EditPreset => "edit_preset",
            Action::OpenPreset => "open_preset",
            Action::SavePreset => "save_preset",
            Action::ExportStats => "export_stats",
            Action::ExportFrame => "export_frame",
            Action::Suspend => "suspend",
        }
    }

    /// One-word label for the command bar.
    pub fn label(self) -> &'static str {
        match self {
            Action::Quit => "quit",
            Action::Help => "help",
            Action::Pause => "run",
            Action::Step => "step",
            Action::SpeedDown => "slower",
            Action::SpeedUp => "faster",
            Action::Reset => "reset",
            Action::NewSeed => "seed",
            Action::NextNavigator => "nav",
            Action::SwitchNavigator => "nav now",
            Action::Race => "race",
            Action::ToggleMap => "map",
            Action::ToggleAuto => "auto",
            Action::FocusNext => "panel",
            Action::FocusPrev => "panel back",
            Action::Zoom => "zoom",
            Action::ScrollUp => "up",
            Action::ScrollDown => "down",
            Action::PageUp => "page up",
            Action::PageDown => "page down",
            Action::MessageLog => "log",
            Action::Train => "train",
            Action::CancelTrain => "cancel",
            Action::Watch => "watch",
            Action::SaveModel => "save model",
            Action::LoadModel => "load model",
            Action::EditPreset => "preset",
            Action::OpenPreset => "open preset",
            Action::SavePreset => "save preset",
            Action::ExportStats => "export",
            Action::ExportFrame => "frame",
            Action::Suspend => "suspend",
        }
    }

    /// What the action does, for the help overlay and the docs.
    pub fn describe(self) -> &'static str {
        match self {
            Action::Quit => "Quit (q in help, the log or a zoom closes it)",
            Action::Help => "Show or hide this help (up/down scroll it)",
            Action::Pause => "Pause or run the simulation",
            Action::Step => "Advance one control step (pauses)",
            Action::SpeedDown => "Slower: x100 .. x0.25 real time",
            Action::SpeedUp => "Faster: x0.25 .. x100, then as fast as possible",
            Action::Reset => "Restart the episode (same seed, chosen navigator)",
            Action::NewSeed => "Restart the episode with the next seed",
            Action::NextNavigator => "Choose the next navigator (used from the next reset)",
            Action::SwitchNavigator => "Switch to the next navigator now (restarts the episode)",
            Action::Race => "Race up to 3 more navigators or models in this world (prompt)",
            Action::ToggleMap => "Show or hide the Bayesian probability map",
            Action::ToggleAuto => "Start the next episode by itself when one ends",
            Action::FocusNext => "Next panel of the right column (the focused one is shown)",
            Action::FocusPrev => "Previous panel of the right column",
            Action::Zoom => "Zoom the focused panel to the whole screen, or back",
            Action::ScrollUp => "Scroll the statistics up a row (when focused or zoomed)",
            Action::ScrollDown => "Scroll the statistics down a row",
            Action::PageUp => "Scroll the statistics up a page",
            Action::PageDown => "Scroll the statistics down a page",
            Action::MessageLog => "Show or hide the message log (every message, whole)",
            Action::Train => "Set up and start ANFIS training (data, MFs, epochs, steps)",
            Action::CancelTrain => "Cancel the training: discard it or keep the best so far",
            Action::Watch => "Watch a training log (train --log) full screen",
            Action::SaveModel => "Save the current ANFIS model (file prompt, models/)",
            Action::LoadModel => "Load an ANFIS model (file prompt, models/)",
            Action::EditPreset => "Edit every preset field, grouped, and apply them",
            Action::OpenPreset => "Open another preset file (file prompt, presets/)",
            Action::SavePreset => "Save the preset (file prompt, presets/)",
            Action::ExportStats => "Export the episodes behind the statistics as CSV",
            Action::ExportFrame => "Write the view as text and an SVG figure (figures/)",
            Action::Suspend => "Suspend to the shell (fg resumes)",
        }
    }

    /// The actions of the bottom command bar (all are in the help), most needed first: the
    /// bar shows what fits (at 80 columns, up to the message log).
    pub const BAR: [Action; 12] = [
        Action::Quit,
        Action::Help,
        Action::Pause,
        Action::Train,
        Action::EditPreset,
        Action::FocusNext,
        Action::Zoom,
        Action::MessageLog,
        Action::SpeedUp,
        Action::SpeedDown,
        Action::Reset,
        Action::NextNavigator,
    ];

    /// The action named `name` in a keymap file.
    pub fn from_name(name: &str) -> Option<Action> {
        Self::ALL.into_iter().find(|a| a.name() == name)
    }
}
