//! `anfis-osl plot`: bad inputs give errors that name the file and line; only .svg and .png are
//! written.

use std::path::Path;
use std::process::Command;

use anfis_osl::plot::{Format, epoch_chart, eval_chart, rmse, trajectory};

fn msg<T: std::fmt::Debug>(r: anfis_osl::plot::Result<T>) -> String {
    r.expect_err("expected an error").to_string()
}

#[test]
fn malformed_trace_lines_are_located() {
    let head = "t,x,y,psi,rho,u_x,u_y,phase,psi_c,est_x,est_y\n";
    let ok = "0.0,1,2,0,0,1,0,zigzag,0,,\n";
    let short = format!("{head}{ok}0.1,1,2\n");
    assert!(
        msg(trajectory::parse_trace(&short, "a.csv")).starts_with("a.csv:3: expected 11 fields")
    );
    let bad_num = format!("{head}{ok}0.1,x1,2,0,0,1,0,zigzag,0,,\n");
    let m = msg(trajectory::parse_trace(&bad_num, "a.csv"));
    assert!(m.starts_with("a.csv:3: `x` is not a finite number"), "{m}");
    let bad_phase = format!("{head}{ok}0.1,1,2,0,0,1,0,wander,0,,\n");
    let m = msg(trajectory::parse_trace(&bad_phase, "a.csv"));
    assert!(m.starts_with("a.csv:3: unknown phase `wander`"), "{m}");
    let m = msg(trajectory::parse_trace("a,b\n1,2\n", "a.csv"));
    assert!(m.starts_with("a.csv:1: no `t` column"), "{m}");
    assert!(msg(trajectory::parse_trace(head, "a.csv")).contains("no rows"));
    let m = msg(trajectory::read_trace(Path::new("/nonexistent/t.csv")));
    assert!(m.starts_with("/nonexistent/t.csv: cannot read"), "{m}");
}

#[test]
fn malformed_logs_and_eval_json_are_located() {
    let m = msg(rmse::parse_log(
        "epoch,rmse_train,rmse_check,step\n1,0.5,,0.01\n2,nan,,0.01\n",
        "l.csv",
        "L",
    ));
    assert!(
        m.starts_with("l.csv:3: `rmse_train` is not a finite number"),
        "{m}"
    );
    let m = msg(eval_chart::parse_eval("[\n{\"preset\": 1}\n]", "e.json"));
    assert!(m.starts_with("e.json:2:"), "{m}");
    let m = msg(eval_chart::parse_eval("[]", "e.json"));
    assert!(m.contains("empty"), "{m}");
}

#[test]
fn only_svg_and_png_are_accepted() {
    assert_eq!(
        Format::from_path(Path::new("a/b.SVG")).unwrap(),
        Format::Svg
    );
    assert_eq!(Format::from_path(Path::new("f.png")).unwrap(), Format::Png);
    assert!(msg(Format::from_path(Path::new("f.pdf"))).contains("unknown figure format `.pdf`"));
    assert!(msg(Format::from_path(Path::new("f"))).contains("no extension"));
}

fn plot(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_anfis-osl"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .arg("plot")
        .args(args)
        .output()
        .expect("run anfis-osl")
}

#[test]
fn cli_writes_svg_and_png_and_refuses_other_formats() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("mfs.svg");
    let o = plot(&[
        "mfs",
        "--model",
        "models/fu-anfis.ron",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let doc = std::fs::read_to_string(&out).unwrap();
    assert!(doc.ends_with("</svg>\n"));

    let png = dir.path().join("mfs.png");
    let o = plot(&[
        "mfs",
        "--model",
        "models/fu-anfis.ron",
        "--out",
        png.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(std::fs::read(&png).unwrap().starts_with(b"\x89PNG"));

    let gif = dir.path().join("mfs.gif");
    let o = plot(&[
        "mfs",
        "--model",
        "models/fu-anfis.ron",
        "--out",
        gif.to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("unknown figure format `.gif`"));
    assert!(!gif.exists());

    let missing = dir.path().join("none.csv");
    let o = plot(&[
        "rmse",
        "--log",
        missing.to_str().unwrap(),
        "--out",
        dir.path().join("r.svg").to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("none.csv: cannot read"), "{err}");
}

#[test]
fn non_finite_numbers_anywhere_in_a_trace_or_log_are_refused() {
    let head = "t,x,y,psi,rho,u_x,u_y,phase,psi_c,est_x,est_y\n";
    let ok = "0.0,1,2,0,0,1,0,zigzag,0,,\n";
    for (bad, column) in [
        ("0.1,1,2,NaN,0,1,0,zigzag,0,,\n", "psi"),
        ("0.1,1,2,0,inf,1,0,zigzag,0,,\n", "rho"),
        ("0.1,1,2,0,0,1,0,zigzag,-inf,,\n", "psi_c"),
        ("0.1,1,2,0,0,1,0,declared,0,NaN,3\n", "est_x"),
    ] {
        let m = msg(trajectory::parse_trace(
            &format!("{head}{ok}{bad}"),
            "a.csv",
        ));
        assert!(
            m.starts_with(&format!("a.csv:3: `{column}` is not a finite number")),
            "{m}"
        );
    }
    let m = msg(rmse::parse_log(
        "epoch,rmse_train,rmse_check,step\n1,0.5,,0.01\n2,0.4,,inf\n",
        "l.csv",
        "L",
    ));
    assert!(
        m.starts_with("l.csv:3: `step` is not a finite number"),
        "{m}"
    );
    let m = msg(rmse::parse_log(
        "epoch,rmse_train,rmse_check,step,epochs\n1,0.5,,0.01,2\n3,0.4,,0.01,2\n",
        "l.csv",
        "L",
    ));
    assert!(
        m.starts_with("l.csv:3: `epochs` is not a count of epochs no less than the epoch: `2`"),
        "{m}"
    );
}

#[test]
fn malformed_bench_output_is_located() {
    let m = |t: &str| msg(epoch_chart::parse_epochs(t, "b.json"));
    let e = m("{\n\"rows\": 5,\n");
    assert!(e.starts_with("b.json:3:"), "{e}");
    let e = m("{\"rows\": 5, \"rules\": 2, \"seconds_per_epoch\": 0.1}");
    assert!(
        e.contains("b.json") && e.contains("missing field `bound_seconds`"),
        "{e}"
    );
    let e = m("[]");
    assert!(e.contains("b.json") && e.contains("empty"), "{e}");
    let ok = "{\"rows\": 5, \"rules\": 2, \"seconds_per_epoch\": 0.1, \"bound_seconds\": 0.01}";
    let e = m(&format!("[{ok}, {}]", ok.replace("0.01}", "0}")));
    assert!(
        e.contains("measurement 2") && e.contains("bound_seconds 0"),
        "{e}"
    );
    let e = m(&ok.replace("\"rows\": 5", "\"rows\": 0"));
    assert!(e.contains("measurement 1") && e.contains("positive"), "{e}");
}
