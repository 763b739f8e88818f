//! The Python package, as a user gets it: `pip install .[test]` from this checkout into a
//! fresh virtual environment, then its pytest suite (python/tests/), which compares the
//! package with this build's `anfis-osl` binary. Needs CPython 3.9+ with venv and pip, and
//! PyPI or pip's cache for the package's dependencies; it never skips.

use std::path::PathBuf;
use std::process::Command;

fn python() -> String {
    std::env::var("PYTHON").unwrap_or_else(|_| "python3".into())
}

fn run(cmd: &mut Command, what: &str) {
    let status = cmd
        .status()
        .unwrap_or_else(|e| panic!("{what}: cannot start: {e}"));
    assert!(status.success(), "{what} failed: {status}");
}

#[test]
fn the_python_package_installs_in_a_fresh_venv_and_its_tests_pass() {
    let repo = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let dir = tempfile::tempdir().unwrap();
    let venv = dir.path().join("venv");
    run(
        Command::new(python()).args(["-m", "venv"]).arg(&venv),
        "python3 -m venv",
    );
    let bin = |name: &str| venv.join("bin").join(name);
    // The package builds with this checkout's target folder (cargo's lock orders the builds),
    // in release, so the crates built for the tests are reused.
    run(
        Command::new(bin("pip"))
            .args(["install", "--quiet", "--disable-pip-version-check"])
            .arg(format!("{}[test]", repo.display()))
            .env("CARGO_TARGET_DIR", repo.join("target"))
            .current_dir(dir.path()),
        "pip install .[test]",
    );
    // From a folder outside the repository, so `import anfis_osl` is the installed package.
    let tests = repo.join("python").join("tests");
    let out = Command::new(bin("python"))
        .args(["-m", "pytest", "-q", "-p", "no:cacheprovider", "-rs"])
        .arg(&tests)
        .env("ANFIS_OSL_CLI", env!("CARGO_BIN_EXE_anfis-osl"))
        .env("ANFIS_OSL_REPO", &repo)
        .current_dir(dir.path())
        .output()
        .expect("pytest starts");
    let text = String::from_utf8_lossy(&out.stdout);
    eprintln!("{text}{}", String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "pytest failed");
    // Counted, not skipped: the summary names passes and no skip.
    let summary = text.lines().last().unwrap_or_default();
    assert!(summary.contains("passed"), "{summary}");
    assert!(!summary.contains("skipped"), "{summary}");
}
