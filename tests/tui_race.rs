//! End to end: a race in the dashboard, in tmux at 80 x 24 from a folder outside the
//! repository: the shipped FU-ANFIS model and the moth instructor in one world, two robots
//! over one plume, and each search ending as `anfis-osl run` of its navigator and seed ends
//! (the same outcome and time, read from the dashboard's message log); `f` writes the view
//! as text and SVG into `figures/` there. Needs tmux (CI
//! installs it): fails without, never skips. Screens are polled, never slept for.

mod tui_common;

use tui_common::{BIN, REPO, Session, braille_count, require_tmux};

/// `anfis-osl run` of `nav` on paper-test2 and `seed`: the log line the dashboard writes
/// for the same search.
fn run_line(nav: &str, label: &str, seed: u64) -> String {
    let out = std::process::Command::new(BIN)
        .args([
            "run",
            "--preset",
            &format!("{REPO}/presets/paper-test2.ron"),
        ])
        .args(["--model", &format!("{REPO}/models/fu-anfis.ron")])
        .args(["--navigator", nav, "--seed", &seed.to_string(), "--json"])
        .output()
        .expect("run");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json = String::from_utf8_lossy(&out.stdout);
    let field = |name: &str| {
        let at = json.find(&format!("\"{name}\":")).expect(name) + name.len() + 3;
        let rest = &json[at..];
        rest[..rest.find([',', '}']).expect("end")]
            .trim_matches('"')
            .to_string()
    };
    let words = match field("outcome").as_str() {
        "found" => "found the source in",
        "time_limit" => "time limit at",
        _ => "declared the wrong place at",
    };
    let t: f64 = field("time_s").parse().expect("time_s");
    format!("{label}, seed {seed}: {words} {t:.1} s")
}

#[test]
fn a_race_of_moth_and_fu_anfis_ends_as_run_does_at_80x24() {
    require_tmux();
    let dir = tempfile::tempdir().expect("tempdir");
    for seed in [2, 7] {
        let expected = [
            run_line("anfis", "anfis:fu-anfis.ron", seed),
            run_line("moth", "moth", seed),
        ];
        let cmd = format!(
            "{BIN} --preset {REPO}/presets/paper-test2.ron --model {REPO}/models/fu-anfis.ron \
             --seed {seed} --race moth --paused"
        );
        let s = Session::start_in(
            &format!("e2e-race{seed}"),
            &dir.path().display().to_string(),
            (80, 24),
            &cmd,
        );
        let first = s.expect(10.0, &format!("race of 2 · seed {seed}"));
        assert!(first.contains("● 2 moth"), "{first}");
        // Auto-next off, then as fast as it goes: the race pauses when both have ended.
        s.keys("a");
        for _ in 0..6 {
            s.keys("+");
        }
        s.keys(" ");
        let end = s
            .wait_for(30.0, |t| t.contains("max paused"))
            .unwrap_or_else(|t| panic!("the race did not end:\n{t}"));
        let field: String = end.lines().skip(1).take(19).collect();
        assert!(braille_count(&field) > 20, "a plume on the field:\n{end}");
        assert!(field.matches('●').count() >= 1, "{end}");
        assert!(end.contains("● 2 moth "), "{end}");
        // One key writes the view as text and SVG into figures/ of the folder it runs in.
        s.keys("f");
        s.expect(5.0, "frame written to");
        let stem = format!("paper-test2-anfis-fu-anfis-vs-moth-seed{seed}");
        let files: Vec<String> = std::fs::read_dir(dir.path().join("figures"))
            .expect("figures/")
            .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
            .filter(|n| n.starts_with(&stem))
            .collect();
        assert_eq!(files.len(), 2, "{files:?}");
        let txt = files.iter().find(|n| n.ends_with(".txt")).expect(".txt");
        let text = std::fs::read_to_string(dir.path().join("figures").join(txt)).expect("text");
        assert!(text.contains(&format!("race of 2 · seed {seed}")), "{text}");
        assert!(files.iter().any(|n| n.ends_with(".svg")), "{files:?}");
        s.keys("L");
        let log = s.expect(5.0, "messages: lines");
        for line in &expected {
            assert!(
                log.contains(line.as_str()),
                "want {line:?} in the log:\n{log}"
            );
        }
        s.keys("q");
        s.keys("q");
    }
}
