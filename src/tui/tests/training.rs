//! Training in the dashboard: the set-up dialog, the job's messages (through stand-in jobs, so
//! the seam works without the engine), a real run on a CSV file to done (a grid, and fcm's
//! clusters picked in the dialog), cancelling with and without keeping the best model, and
//! saving a new model under a fresh name.

use crate::anfis::EpochReport;
use crate::experiment::NavigatorKind;
use crate::tui::TuiError;
use crate::tui::app::{Mode, TrainStatus};
use crate::tui::keymap::KeyCode;
use crate::tui::model::{self, Model};
use crate::tui::train::{Job, Progress};
use crate::tui::train_setup::Row;

use super::common::{app, code, drain, press, sinc_csv, six_input_model};

fn epoch(e: usize) -> EpochReport {
    EpochReport {
        epoch: e,
        epochs: 10,
        rmse_train: 1.0 / e as f64,
        rmse_check: Some(1.2 / e as f64),
        step: 0.01,
        seconds: 0.1,
    }
}

#[test]
fn training_messages_fill_the_panel_state() {
    let mut a = app();
    let job = Job::spawn("test-train", |p: &Progress<Model>| {
        p.status("generating: 0/2 moth searches".into());
        p.rows(30, 10);
        for e in 1..=3 {
            p.report(epoch(e), None);
        }
        Err(TuiError::Terminal(std::io::Error::other(
            "stand-in job: no engine",
        )))
    })
    .unwrap();
    a.begin_job(job);
    press(&mut a, 't');
    assert!(a.message().unwrap_or("").contains("already"));
    drain(&mut a);
    let t = a.training().progress().unwrap();
    assert_eq!(t.history.len(), 3);
    assert_eq!(t.rows, Some((30, 10)));
    let (best_epoch, best) = t.best_check().unwrap();
    assert!(
        best_epoch == 3 && (best - 0.4).abs() < 1e-12,
        "{best_epoch} {best}"
    );
    assert!((t.rate().unwrap() - 10.0).abs() < 1e-9, "3 epochs in 0.3 s");
    assert!(matches!(&t.status, TrainStatus::Failed(e) if e.contains("stand-in")));
    assert!(!a.training().running());
}

/// A stand-in job that runs epochs until cancelled, then returns its "best model".
fn endless(a: &mut crate::tui::app::App) {
    let job = Job::spawn("test-train", |p: &Progress<Model>| {
        let mut e = 1;
        while p.report(epoch(e), Some(six_input_model())) {
            e += 1;
            std::thread::sleep(std::time::Duration::from_millis(2));
        }
        Ok(six_input_model())
    })
    .unwrap();
    a.begin_job(job);
}

#[test]
fn cancel_discards_or_keeps_the_best_so_far() {
    let mut a = app();
    endless(&mut a);
    press(&mut a, 'x');
    assert_eq!(a.mode, Mode::CancelTrain);
    code(&mut a, KeyCode::Esc);
    assert!(a.training().running(), "esc goes on training");
    press(&mut a, 'x');
    press(&mut a, 'd');
    drain(&mut a);
    assert!(a.model().get().is_none(), "discarded: no model taken");
    assert_eq!(
        a.training().progress().unwrap().status,
        TrainStatus::Cancelled { kept: None }
    );
    endless(&mut a);
    press(&mut a, 'x');
    press(&mut a, 'k');
    drain(&mut a);
    assert!(a.model().get().is_some(), "kept");
    assert!(matches!(
        a.training().progress().unwrap().status,
        TrainStatus::Cancelled { kept: Some(_) }
    ));
    assert!(
        a.message().unwrap_or("").contains("best model so far"),
        "{:?}",
        a.message()
    );
    // The kept model drives at once.
    assert_eq!(a.episode().nav(), NavigatorKind::Anfis);
}

#[test]
fn a_run_on_a_csv_file_from_the_dialog_to_done_then_saved_under_a_fresh_name() {
    let dir = tempfile::tempdir().unwrap();
    let data = sinc_csv(dir.path());
    let mut a = app();
    press(&mut a, 't');
    let Mode::TrainSetup(s) = &mut a.mode else {
        panic!("t opens the set-up dialog")
    };
    assert!(s.set_choice(Row::Data, "CSV file"));
    s.set_text(Row::CsvFile, &data.display().to_string());
    s.set_text(Row::Mfs, "3");
    s.set_text(Row::Epochs, "20");
    assert!(s.set_choice(Row::MfType, "gbell"));
    code(&mut a, KeyCode::Enter);
    assert_eq!(a.mode, Mode::Normal, "{:?}", a.message());
    drain(&mut a);
    let t = a.training().progress().unwrap();
    assert_eq!(t.status, TrainStatus::Done, "{:?}", a.message());
    assert_eq!(t.history.len(), 20);
    assert_eq!(t.rows, Some((91, 30)), "every 4th row checks");
    let m = a.model().get().unwrap();
    assert_eq!(m.n_rules(), 9, "3 MFs on 2 inputs");
    assert_ne!(
        a.episode().next_nav(),
        NavigatorKind::Anfis,
        "a 2-input model cannot drive"
    );
    assert!(a.messages().any("cannot drive"), "{:?}", a.message());
    let view = model::mf_view(m, None);
    assert_eq!(view.inputs[0].name, "a");
    // The save prompt offers a fresh name, never an existing (or shipped) file.
    a.set_root(dir.path().to_path_buf());
    press(&mut a, 'w');
    let Mode::Prompt(p) = &mut a.mode else {
        panic!("w opens the save prompt")
    };
    let offered = p.text();
    assert!(offered.starts_with("models/trained"), "{offered}");
    assert!(!std::path::Path::new(&offered).exists(), "{offered}");
    let saved = dir.path().join("models").join("m.ron");
    p.set_text(&saved.display().to_string());
    code(&mut a, KeyCode::Enter);
    assert_eq!(a.mode, Mode::Normal, "{:?}", a.message());
    assert!(saved.exists());
    // `t` offers the set-up just used.
    press(&mut a, 't');
    let Mode::TrainSetup(s) = &a.mode else {
        panic!("t opens the dialog")
    };
    assert_eq!(s.text(Row::Epochs), "20");
}

#[test]
fn the_dialog_refuses_what_cannot_start_and_names_it() {
    let mut a = app();
    press(&mut a, 't');
    let Mode::TrainSetup(s) = &mut a.mode else {
        panic!("t opens the set-up dialog")
    };
    s.set_choice(Row::Data, "CSV file");
    s.set_text(Row::CsvFile, "/dev/zero");
    code(&mut a, KeyCode::Enter);
    let Mode::TrainSetup(s) = &mut a.mode else {
        panic!("the dialog stays open")
    };
    assert!(
        s.errors
            .iter()
            .any(|e| e.contains("/dev/zero") && e.contains("not a regular file")),
        "{:?}",
        s.errors
    );
    s.set_text(Row::CsvFile, "no/such/data.csv");
    code(&mut a, KeyCode::Enter);
    let Mode::TrainSetup(s) = &mut a.mode else {
        panic!("the dialog stays open")
    };
    assert!(
        s.errors.iter().any(|e| e.contains("no/such/data.csv")),
        "{:?}",
        s.errors
    );
    s.set_choice(Row::Data, "generate now");
    s.set_text(Row::Searches, "100000");
    code(&mut a, KeyCode::Enter);
    let Mode::TrainSetup(s) = &a.mode else {
        panic!("the dialog stays open")
    };
    assert!(
        s.errors.iter().any(|e| e.starts_with("searches")),
        "{:?}",
        s.errors
    );
    assert!(!a.training().running());
}

#[test]
fn generated_training_data_uses_seeds_no_episode_uses() {
    let mut a = app();
    a.episode_mut().set_seed(5);
    press(&mut a, 't');
    let Mode::TrainSetup(s) = &mut a.mode else {
        panic!("t opens the set-up dialog")
    };
    s.set_text(Row::Searches, "2");
    s.set_text(Row::Epochs, "3");
    code(&mut a, KeyCode::Enter);
    assert!(a.training().running(), "{:?}", a.message());
    let said = a.message().unwrap_or("").to_string();
    let from = model::train_seed(5, 0);
    assert!(said.contains(&format!("seeds from {from}")), "{said}");
    drain(&mut a);
    // Done, or refused because neither search found the source: either is said.
    let t = a.training().progress().unwrap();
    assert!(
        matches!(t.status, TrainStatus::Done | TrainStatus::Failed(_)),
        "{:?}",
        t.status
    );
}

#[test]
fn fcm_with_3_clusters_picked_in_the_dialog_trains_a_3_rule_model() {
    let dir = tempfile::tempdir().unwrap();
    let data = sinc_csv(dir.path());
    let mut a = app();
    press(&mut a, 't');
    let Mode::TrainSetup(s) = &mut a.mode else {
        panic!("t opens the set-up dialog")
    };
    assert!(s.set_choice(Row::Data, "CSV file"));
    s.set_text(Row::CsvFile, &data.display().to_string());
    s.set_text(Row::Epochs, "5");
    // Down to the rule-base row, then right twice: grid -> subclust -> fcm.
    for _ in 0..20 {
        let Mode::TrainSetup(s) = &a.mode else {
            panic!("the dialog stays open")
        };
        if s.current() == Row::Genfis {
            break;
        }
        code(&mut a, KeyCode::Down);
    }
    code(&mut a, KeyCode::Right);
    let Mode::TrainSetup(s) = &a.mode else {
        panic!("the dialog stays open")
    };
    assert_eq!(s.genfis_name(), "subclust");
    assert!(s.rows().contains(&Row::Radius) && !s.rows().contains(&Row::Mfs));
    let lines = s.preview.clone().unwrap().unwrap().lines();
    assert!(
        lines[0].starts_with("rules found by clustering"),
        "{lines:?}"
    );
    code(&mut a, KeyCode::Right);
    let Mode::TrainSetup(s) = &mut a.mode else {
        panic!("the dialog stays open")
    };
    assert_eq!(s.genfis_name(), "fcm");
    assert!(s.rows().contains(&Row::Clusters) && !s.rows().contains(&Row::Radius));
    s.set_text(Row::Clusters, "3");
    a.refresh_train_preview();
    let Mode::TrainSetup(s) = &a.mode else {
        panic!("the dialog stays open")
    };
    // 3 rules of 3 consequents; 3 gaussmf (2 parameters each) on 2 inputs; 121 - 30 rows.
    let lines = s.preview.clone().unwrap().unwrap().lines();
    assert_eq!(
        lines[0], "3 rules (fcm: one per cluster), 9 + 12 parameters, 91 rows",
        "{lines:?}"
    );
    code(&mut a, KeyCode::Enter);
    assert_eq!(a.mode, Mode::Normal, "{:?}", a.message());
    drain(&mut a);
    let t = a.training().progress().unwrap();
    assert_eq!(t.status, TrainStatus::Done, "{:?}", a.message());
    assert_eq!(t.history.len(), 5);
    let m = a.model().get().unwrap();
    assert_eq!(m.n_rules(), 3, "one rule per cluster");
    assert_eq!(m.mf_counts(), [3, 3], "one gaussmf per input and rule");
    assert_ne!(*m.rule_base(), crate::anfis::RuleBase::Grid);
    assert!(t.history[4].rmse_train <= t.history[0].rmse_train);
}
