//! Saves confined to `models/` and `presets/` (`..`, absolute paths and links that leave
//! them need a confirmed second Enter), numbered backups of replaced files, numbered
//! autosaves, and the question on quitting with an unsaved training run.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::tui::app::Mode;
use crate::tui::keymap::{Key, KeyCode};
use crate::tui::prompt::{Ask, Prompt, Purpose, Submit};
use crate::tui::save::{Place, place, reserve_autosave, write_file};

use super::common::{app, code, press, six_input_model};

/// A dashboard folder with `models/` and `presets/`, and a folder beside it.
fn folders() -> (tempfile::TempDir, PathBuf, PathBuf) {
    let top = tempfile::tempdir().unwrap();
    let root = top.path().join("work");
    let other = top.path().join("elsewhere");
    for d in [root.join("models"), root.join("presets"), other.clone()] {
        std::fs::create_dir_all(d).unwrap();
    }
    (top, root, other)
}

fn outside(root: &Path, path: &str) -> PathBuf {
    match place(root, Path::new(path)) {
        Place::Outside { resolved, .. } => resolved,
        Place::Inside => panic!("{path} should be outside"),
    }
}

#[test]
fn paths_inside_models_and_presets_are_inside() {
    let (_t, root, _) = folders();
    for p in [
        "models/m.ron",
        "presets/p.ron",
        "presets/new/sub/p.ron",
        "models/./m.ron",
    ] {
        assert_eq!(place(&root, Path::new(p)), Place::Inside, "{p}");
    }
    let abs = root.join("models/m.ron");
    assert_eq!(place(&root, &abs), Place::Inside, "an absolute path inside");
    // A dashboard folder without models/ yet: saves there create it.
    let bare = tempfile::tempdir().unwrap();
    assert_eq!(place(bare.path(), Path::new("models/m.ron")), Place::Inside);
}

#[test]
fn dot_dot_absolute_paths_and_other_folders_are_outside() {
    let (_t, root, other) = folders();
    let canon = root.canonicalize().unwrap();
    assert_eq!(outside(&root, "models/../m.ron"), canon.join("m.ron"));
    assert_eq!(outside(&root, "m.ron"), canon.join("m.ron"));
    assert_eq!(
        outside(&root, "models"),
        canon.join("models"),
        "the folder itself"
    );
    let up = outside(&root, "../../../../../../../../etc/m.ron");
    assert_eq!(up, Path::new("/etc/m.ron"));
    let abs = other.join("m.ron");
    assert_eq!(
        outside(&root, abs.to_str().unwrap()),
        other.canonicalize().unwrap().join("m.ron")
    );
    // `..` past a folder that does not exist cannot be resolved: outside.
    assert!(matches!(
        place(&root, Path::new("models/none/../../../m.ron")),
        Place::Outside { .. }
    ));
    // The folders it would create are named.
    let Place::Outside { creates, .. } = place(&root, &other.join("a/b/m.ron")) else {
        panic!("outside");
    };
    assert_eq!(creates, Some(other.canonicalize().unwrap().join("a")));
}

#[cfg(unix)]
#[test]
fn links_that_leave_the_folders_are_outside() {
    use std::os::unix::fs::symlink;
    let (_t, root, other) = folders();
    let other_c = other.canonicalize().unwrap();
    symlink(&other, root.join("models/away")).unwrap();
    assert_eq!(outside(&root, "models/away/m.ron"), other_c.join("m.ron"));
    std::fs::write(other.join("target.ron"), "x").unwrap();
    symlink(other.join("target.ron"), root.join("models/link.ron")).unwrap();
    assert_eq!(
        outside(&root, "models/link.ron"),
        other_c.join("target.ron")
    );
    // A link that stays inside is inside; models/ itself a link leads elsewhere: outside.
    symlink(root.join("presets"), root.join("models/p")).unwrap();
    assert_eq!(place(&root, Path::new("models/p/x.ron")), Place::Inside);
    let shared = tempfile::tempdir().unwrap();
    std::fs::create_dir(shared.path().join("work")).unwrap();
    symlink(&other, shared.path().join("work/models")).unwrap();
    assert_eq!(
        outside(&shared.path().join("work"), "models/m.ron"),
        other_c.join("m.ron")
    );
}

#[test]
fn outside_needs_a_second_enter_and_an_edit_asks_again() {
    let (_t, root, other) = folders();
    let target = other.join("new/m.ron");
    let mut p = Prompt::new(Purpose::SaveModel, &target);
    p.root = root.clone();
    assert_eq!(p.submit(), Submit::Confirm);
    assert!(matches!(p.asked, Some(Ask::Outside(Place::Outside { .. }))));
    p.handle(Key::plain(KeyCode::End));
    assert_eq!(p.submit(), Submit::Confirm, "an edit asks again");
    assert_eq!(p.submit(), Submit::Go(target.clone()));
    assert!(!other.join("new").exists(), "asking creates nothing");
    // Outside and existing: two questions, one Enter each.
    std::fs::write(other.join("old.ron"), "x").unwrap();
    let mut p = Prompt::new(Purpose::SavePreset, &other.join("old.ron"));
    p.root = root.clone();
    assert_eq!(p.submit(), Submit::Confirm);
    assert_eq!(p.submit(), Submit::Confirm);
    assert_eq!(p.asked, Some(Ask::Overwrite));
    assert_eq!(p.submit(), Submit::Go(other.join("old.ron")));
    // Reading is never confined.
    let mut p = Prompt::new(Purpose::LoadModel, &other.join("old.ron"));
    p.root = root;
    assert_eq!(p.submit(), Submit::Go(other.join("old.ron")));
}

#[test]
fn the_app_writes_outside_only_once_confirmed() {
    let (_t, root, other) = folders();
    let mut a = app();
    a.set_root(root.clone());
    a.set_model(six_input_model());
    press(&mut a, 'w');
    let Mode::Prompt(p) = &mut a.mode else {
        panic!("w opens the save prompt")
    };
    let escape = "../elsewhere/made/m.ron";
    p.set_text(escape);
    code(&mut a, KeyCode::Enter);
    assert!(matches!(&a.mode, Mode::Prompt(p) if p.asked.is_some()));
    assert!(
        !other.join("made").exists(),
        "no folder made before the confirm"
    );
    code(&mut a, KeyCode::Esc);
    assert!(!other.join("made").exists());
    press(&mut a, 'w');
    let Mode::Prompt(p) = &mut a.mode else {
        panic!("w opens the save prompt")
    };
    p.set_text(escape);
    code(&mut a, KeyCode::Enter);
    code(&mut a, KeyCode::Enter);
    assert_eq!(a.mode, Mode::Normal, "{:?}", a.message());
    crate::anfis::load_model(&other.join("made/m.ron")).expect("written once confirmed");
}

#[test]
fn a_replaced_file_is_kept_as_the_next_numbered_backup() {
    let (_t, root, _) = folders();
    let f = root.join("models/fu-anfis.ron");
    let put = |text: &'static str| {
        write_file(&f, |p| {
            crate::base::write_atomic_bytes(p, text.as_bytes()).map_err(|source| {
                crate::tui::TuiError::File {
                    path: p.to_path_buf(),
                    cause: source,
                }
            })
        })
        .unwrap()
    };
    assert_eq!(put("shipped"), None, "a new file needs no backup");
    assert_eq!(put("second"), Some(root.join("models/fu-anfis.ron.~1~")));
    assert_eq!(put("third"), Some(root.join("models/fu-anfis.ron.~2~")));
    let read = |n: &str| std::fs::read_to_string(root.join("models").join(n)).unwrap();
    assert_eq!(read("fu-anfis.ron.~1~"), "shipped");
    assert_eq!(read("fu-anfis.ron.~2~"), "second");
    assert_eq!(read("fu-anfis.ron"), "third");
    // The number follows the highest one there, never taking an existing name.
    std::fs::write(root.join("models/fu-anfis.ron.~7~"), "old").unwrap();
    assert_eq!(put("fourth"), Some(root.join("models/fu-anfis.ron.~8~")));
    assert_eq!(read("fu-anfis.ron.~7~"), "old");
}

#[test]
fn autosaves_take_the_next_free_number() {
    let (_t, root, _) = folders();
    let dir = root.join("models");
    std::fs::write(dir.join("autosave.ron"), "earlier").unwrap();
    assert_eq!(reserve_autosave(&dir).unwrap(), dir.join("autosave-1.ron"));
    assert_eq!(reserve_autosave(&dir).unwrap(), dir.join("autosave-2.ron"));
    std::fs::write(dir.join("autosave-9.ron"), "kept").unwrap();
    assert_eq!(reserve_autosave(&dir).unwrap(), dir.join("autosave-10.ron"));
    assert_eq!(
        std::fs::read_to_string(dir.join("autosave.ron")).unwrap(),
        "earlier"
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("autosave-9.ron")).unwrap(),
        "kept"
    );
    // The last number taken (an empty stray file): the lowest free number, nothing replaced.
    std::fs::write(dir.join("autosave-4294967295.ron"), "").unwrap();
    assert_eq!(reserve_autosave(&dir).unwrap(), dir.join("autosave-3.ron"));
    assert_eq!(reserve_autosave(&dir).unwrap(), dir.join("autosave-4.ron"));
    assert_eq!(
        std::fs::read_to_string(dir.join("autosave-4294967295.ron")).unwrap(),
        ""
    );
    // A folder that is missing is made (inside models/ of a fresh folder).
    let fresh = tempfile::tempdir().unwrap();
    let made = fresh.path().join("models");
    assert_eq!(
        reserve_autosave(&made).unwrap(),
        made.join("autosave-1.ron")
    );
}

#[test]
fn quitting_with_an_unsaved_run_asks_and_autosave_writes_the_next_file() {
    let (_t, root, _) = folders();
    let mut a = app();
    press(&mut a, 'q');
    assert!(a.quit(), "nothing to save: q quits at once");
    let mut a = app();
    a.set_model(six_input_model());
    a.model_mut().mark_unsaved_run();
    press(&mut a, 'q');
    assert_eq!(a.mode, Mode::QuitSave);
    assert!(!a.quit());
    code(&mut a, KeyCode::Esc);
    assert_eq!(a.mode, Mode::Normal, "esc stays");
    crate::tui::input::handle_key(&mut a, Key::ctrl('c'));
    assert_eq!(a.mode, Mode::QuitSave, "ctrl-c asks too");
    crate::tui::input::handle_key(&mut a, Key::ctrl('c'));
    assert!(
        a.quit() && !a.save_on_quit(),
        "a second quit key quits unsaved"
    );
    let mut a = app();
    a.model_mut()
        .set(Arc::new(six_input_model()), "the model".into(), None);
    a.model_mut().mark_unsaved_run();
    press(&mut a, 'q');
    press(&mut a, 's');
    assert!(a.quit() && a.save_on_quit());
    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap();
    let dir = root.join("models");
    let saved = rt.block_on(crate::tui::run::autosave(&mut a, &dir));
    assert_eq!(saved.map(|r| r.unwrap()), Some(dir.join("autosave-1.ron")));
    crate::anfis::load_model(&dir.join("autosave-1.ron")).expect("the autosave loads");
    assert!(!a.model().unsaved_run());
    assert!(
        rt.block_on(crate::tui::run::autosave(&mut a, &dir))
            .is_none(),
        "saved: nothing more to autosave"
    );
}
