//! Presets by keyboard: the form (every field, validated as a file is, the turbulence rule),
//! another preset file opened while running (cost-checked), and saving the preset.

use crate::tui::app::Mode;
use crate::tui::input::handle_key;
use crate::tui::keymap::{Key, KeyCode};
use crate::tui::prompt::Ask;

use super::common::{app, code, preset, press};

#[test]
fn the_form_applies_a_valid_preset_and_rejects_a_bad_one() {
    let mut a = app();
    a.advance(10);
    press(&mut a, 'e');
    let Mode::Form(f) = &mut a.mode else {
        panic!("e opens the form")
    };
    assert!(f.select_path("wind.u0"));
    // Edit with the keys: clear the line, type a new U0.
    handle_key(&mut a, Key::ctrl('u'));
    for c in "1.5, 0".chars() {
        press(&mut a, c);
    }
    code(&mut a, KeyCode::Enter);
    assert_eq!(a.mode, Mode::Normal, "{:?}", a.message());
    assert_eq!(a.preset().get().wind.u0.x, 1.5);
    assert_eq!(
        a.preset().get().noise.gain,
        0.9,
        "the turbulence rule: 0.6 |U0|"
    );
    assert_eq!(a.episode().get().world().time_s(), 0.0, "applying resets");
    assert!(a.preset().name().ends_with("*1"), "{}", a.preset().name());

    press(&mut a, 'e');
    let Mode::Form(f) = &mut a.mode else {
        panic!("e opens the form")
    };
    assert!(f.select_path("noise.zeta"));
    f.set_selected_text("-1");
    code(&mut a, KeyCode::Enter);
    match &a.mode {
        Mode::Form(f) => assert!(
            f.errors.iter().any(|e| e.contains("noise.zeta")),
            "{:?}",
            f.errors
        ),
        m => panic!("form should stay open, got {m:?}"),
    }
    code(&mut a, KeyCode::Esc);
    assert_eq!(a.mode, Mode::Normal);
    assert_eq!(a.preset().get().noise.zeta, preset().noise.zeta);
}

#[test]
fn another_preset_file_opens_while_running() {
    let mut a = app();
    a.advance(10);
    press(&mut a, 'o');
    let Mode::Prompt(p) = &mut a.mode else {
        panic!("o opens the preset prompt")
    };
    p.set_text("presets/paper-test2.ron");
    code(&mut a, KeyCode::Enter);
    assert_eq!(a.mode, Mode::Normal, "{:?}", a.message());
    assert_eq!(a.preset().get().wind.u0.x, 1.0);
    assert_eq!(a.preset().name(), "paper-test2.ron");
    assert_eq!(a.episode().get().world().time_s(), 0.0);
    // A preset that parses but costs too much is refused in the prompt.
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("fast.ron");
    // (Every field in range, but a million live puffs make each control step too slow.)
    std::fs::write(
        &bad,
        "(source: (release_rate: 1000.0), plume: (max_puffs: 1000000), episode: (time_limit_s: 1000.0))",
    )
    .unwrap();
    press(&mut a, 'o');
    let Mode::Prompt(p) = &mut a.mode else {
        panic!("o opens the preset prompt")
    };
    p.set_text(&bad.display().to_string());
    code(&mut a, KeyCode::Enter);
    match &a.mode {
        Mode::Prompt(p) => {
            let e = p.error.as_deref().unwrap_or("");
            assert!(
                e.contains("too costly") && e.contains("plume.max_puffs"),
                "{e}"
            );
        }
        m => panic!("the prompt stays with the reason, got {m:?}"),
    }
    assert_eq!(a.preset().get().wind.u0.x, 1.0, "the preset is kept");
}

#[test]
fn o_and_l_open_the_built_in_copies_by_their_builtin_names() {
    let mut a = app();
    let open = |a: &mut crate::tui::app::App, key: char, text: &str| {
        press(a, key);
        let Mode::Prompt(p) = &mut a.mode else {
            panic!("{key} opens a prompt")
        };
        p.set_text(text);
        code(a, KeyCode::Enter);
    };
    open(&mut a, 'o', "builtin:paper-test3.ron");
    assert_eq!(a.mode, Mode::Normal, "{:?}", a.message());
    assert_eq!(a.preset().name(), "builtin:paper-test3.ron");
    let shipped = crate::experiment::builtin::preset("paper-test3").unwrap();
    assert_eq!(a.preset().get().wind.u0, shipped.wind.u0);
    // Without `.ron` too; an unknown name stays in the prompt listing the built-in ones.
    open(&mut a, 'o', "builtin:default");
    assert_eq!(a.preset().name(), "builtin:default.ron");
    open(&mut a, 'o', "builtin:nope.ron");
    match &a.mode {
        Mode::Prompt(p) => {
            let e = p.error.as_deref().unwrap_or("");
            assert!(e.contains("paper-test2") && e.contains("built in"), "{e}");
        }
        m => panic!("the prompt stays with the reason, got {m:?}"),
    }
    code(&mut a, KeyCode::Esc);
    open(&mut a, 'l', "builtin:mo-anfis.ron");
    assert_eq!(a.mode, Mode::Normal, "{:?}", a.message());
    let said = a.message().unwrap_or_default();
    assert!(
        said.contains("builtin:mo-anfis.ron: model loaded"),
        "{said}"
    );
}

#[test]
fn saving_the_preset_asks_before_overwriting_and_defaults_to_a_fresh_name() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("presets").join("sub").join("p.ron");
    let mut a = app();
    a.set_root(dir.path().to_path_buf());
    press(&mut a, 'W');
    let Mode::Prompt(p) = &mut a.mode else {
        panic!("prompt expected")
    };
    assert!(!std::path::Path::new(&p.text()).exists(), "{}", p.text());
    p.set_text(&file.display().to_string());
    code(&mut a, KeyCode::Enter);
    assert_eq!(a.mode, Mode::Normal);
    let saved = crate::experiment::Preset::load(&file).expect("saved preset loads");
    assert_eq!(&saved, a.preset().get());

    press(&mut a, 'W');
    let Mode::Prompt(p) = &mut a.mode else {
        panic!("prompt expected")
    };
    p.set_text(&file.display().to_string());
    code(&mut a, KeyCode::Enter);
    match &a.mode {
        Mode::Prompt(p) => assert_eq!(p.asked, Some(Ask::Overwrite), "asks first"),
        m => panic!("prompt should ask, got {m:?}"),
    }
    code(&mut a, KeyCode::Enter);
    assert_eq!(a.mode, Mode::Normal);
    let backup = dir.path().join("presets/sub/p.ron.~1~");
    assert!(
        a.message().unwrap_or("").contains("p.ron.~1~"),
        "{:?}",
        a.message()
    );
    assert_eq!(
        crate::experiment::Preset::load(&backup).expect("the backup loads"),
        saved,
        "the previous version is kept"
    );
}
