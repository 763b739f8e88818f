//! `anfis_osl::plot`: each figure kind is well-formed SVG with the expected elements, and the
//! same inputs give the same bytes.

#[allow(dead_code)]
mod plot_common;

use anfis_osl::experiment::Preset;
use anfis_osl::plot::{epoch_chart, eval_chart, mfs, rmse, trajectory};
use anfis_osl::sim::{Picture, PictureGrid};
use plot_common::{check_xml, count, texts};

const TRACE: &str = "t,x,y,psi,rho,u_x,u_y,phase,psi_c,est_x,est_y
0.0,60,-40,1.57,0,1,0,zigzag,0,,
0.1,60,-39,1.57,0,1,0,zigzag,0,,
0.2,60,-38,1.57,0.5,1,0,surge,0,,
0.3,59,-38,3.14,0.5,1,0,surge,0,,
0.4,58,-38,3.14,0,1,0,cast,0,,
0.5,58,-37,1.57,0,1,0,cast,0,,
0.6,57,-37,3.14,0.4,1,0,surge,0,,
0.7,56,-37,3.14,0.4,1,0,declared,0,56,-37
";

fn small_preset() -> Preset {
    let mut p = Preset::default();
    p.episode.warmup_s = 5.0;
    p
}

fn picture(p: &Preset) -> Picture {
    let a = &p.area;
    let grid = PictureGrid {
        x_min: a.x_min,
        x_max: a.x_max,
        y_min: a.y_min,
        y_max: a.y_max,
        nx: 20,
        ny: 20,
    };
    let mut pic = Picture::new(grid);
    for (k, v) in pic.values.iter_mut().enumerate() {
        *v = if k % 7 == 0 { (k % 13) as f64 } else { 0.0 };
    }
    pic
}

#[test]
fn quoted_trace_fields_parse() {
    let quoted = TRACE
        .lines()
        .map(|l| {
            l.split(',')
                .map(|f| format!("\"{f}\""))
                .collect::<Vec<_>>()
                .join(",")
        })
        .collect::<Vec<_>>()
        .join("\n");
    assert_eq!(
        trajectory::parse_trace(&quoted, "q.csv").unwrap(),
        trajectory::parse_trace(TRACE, "t.csv").unwrap()
    );
    // A quoted comma is part of its field: `est_x` stays one column of eleven, so the row is
    // refused for its value (every numeric column must be a number), not for its field count.
    let comma = TRACE.replace("declared,0,56,-37", "declared,0,\"56,1\",-37");
    assert_ne!(comma, TRACE);
    let err = trajectory::parse_trace(&comma, "c.csv")
        .unwrap_err()
        .to_string();
    assert!(
        err.starts_with("c.csv:9:") && err.contains("`est_x` is not a finite number: `56,1`"),
        "{err}"
    );
}

#[test]
fn trajectory_figure_is_well_formed_with_legend() {
    let p = small_preset();
    let pts = trajectory::parse_trace(TRACE, "t.csv").unwrap();
    let traces = vec![
        trajectory::Trace {
            label: "moth & co".into(),
            points: pts.clone(),
        },
        trajectory::Trace {
            label: "second".into(),
            points: pts,
        },
    ];
    let doc = trajectory::draw(&p, &picture(&p), &traces, Some("Fig <4>")).finish();
    let names = check_xml(&doc);
    // Five phase runs per trace, one polyline each.
    assert_eq!(count(&names, "polyline"), 10);
    let t = texts(&doc);
    for want in [
        "zigzag",
        "surge",
        "cast",
        "declared",
        "source",
        "start",
        "x (m)",
        "y (m)",
        "second",
        "moth &amp; co",
        "Fig &lt;4&gt;",
    ] {
        assert!(t.iter().any(|s| s == want), "no text `{want}` in {t:?}");
    }
    assert!(doc.contains("class=\"plume\""));
    assert!(count(&names, "rect") > 2, "background cells drawn");
    let again = trajectory::draw(&p, &picture(&p), &traces, Some("Fig <4>")).finish();
    assert_eq!(doc, again);
}

#[test]
fn mean_picture_is_deterministic_and_nonzero() {
    let p = small_preset();
    let a = trajectory::mean_picture(&p, 3, 2.0, 0.5, 30, 30).unwrap();
    let b = trajectory::mean_picture(&p, 3, 2.0, 0.5, 30, 30).unwrap();
    assert_eq!(a, b);
    assert!(a.max() > 0.0, "the plume shows after a warm-up");
}

#[test]
fn rmse_figure_has_one_line_per_series() {
    let log = "epoch,rmse_train,rmse_check,step\n1,0.9,1.0,0.01\n2,0.8,0.95,0.011\n3,0.7,,0.012\n";
    let a = rmse::parse_log(log, "a.csv", "A").unwrap();
    assert_eq!(a.train.len(), 3);
    assert_eq!(a.check.len(), 2);
    let no_check = "epoch,rmse_train,rmse_check,step\n1,0.5,,0.01\n2,0.4,,0.01\n";
    let b = rmse::parse_log(no_check, "b.csv", "B").unwrap();
    let doc = rmse::draw(&[a.clone(), b.clone()], None, "RMSE (rad)", false).finish();
    let names = check_xml(&doc);
    assert_eq!(count(&names, "polyline"), 3);
    let t = texts(&doc);
    for want in [
        "A (training)",
        "A (checking)",
        "B (training)",
        "epoch",
        "RMSE (rad)",
    ] {
        assert!(t.iter().any(|s| s == want), "no text `{want}` in {t:?}");
    }
    assert_eq!(doc, rmse::draw(&[a, b], None, "RMSE (rad)", false).finish());
}

#[test]
fn rmse_from_a_shipped_model() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models/fu-anfis.ron");
    let s = rmse::read_model_history(&path, "FU").unwrap();
    assert_eq!(s.train.len(), 500);
    check_xml(&rmse::draw(&[s], Some("Fig. 7"), "RMSE (rad)", true).finish());
}

#[test]
fn mfs_figure_has_a_panel_per_input() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models/fu-anfis.ron");
    let model = anfis_osl::anfis::load_model(&path).unwrap();
    let doc = mfs::draw(&model, Some("FU-ANFIS")).finish();
    let names = check_xml(&doc);
    let n_mfs: usize = model.inputs.iter().map(|i| i.mfs.len()).sum();
    assert_eq!(count(&names, "polyline"), n_mfs);
    assert_eq!(doc.matches("class=\"input\"").count(), model.inputs.len());
    let t = texts(&doc);
    for input in &model.inputs {
        assert!(t.contains(&input.name), "no axis label {}", input.name);
        for l in &input.labels {
            assert!(t.contains(l), "no MF label {l}");
        }
    }
    assert_eq!(doc, mfs::draw(&model, Some("FU-ANFIS")).finish());
}

const EVAL: &str = r#"[
{"preset":"paper-test1","navigator":"moth","start_x":60.0,"start_y":-40.0,"episodes":20,"successes":19,"success_rate":0.95,"success_ci_low":0.76,"success_ci_high":0.99,"mean_time_s":64.0,"median_time_s":63.0,"std_time_s":6.0,"wrong_declarations":1},
{"preset":"paper-test1","navigator":"bayes","start_x":60.0,"start_y":-40.0,"episodes":20,"successes":0,"success_rate":0.0,"success_ci_low":0.0,"success_ci_high":0.16,"mean_time_s":null,"median_time_s":null,"std_time_s":null,"wrong_declarations":0},
{"preset":"paper-test2","navigator":"moth","start_x":60.0,"start_y":-40.0,"episodes":20,"successes":20,"success_rate":1.0,"success_ci_low":0.84,"success_ci_high":1.0,"mean_time_s":70.0,"median_time_s":66.0,"std_time_s":17.0,"wrong_declarations":0}
]"#;

#[test]
fn eval_chart_has_bars_and_legend() {
    let rows = eval_chart::parse_eval(EVAL, "e.json").unwrap();
    assert_eq!(rows.len(), 3);
    let doc = eval_chart::draw(&rows, Some("eval")).finish();
    let names = check_xml(&doc);
    // Three success bars, two time bars (one navigator had no success), a legend of two
    // navigators, plus the background.
    let bars = doc
        .split("class=\"bars\"")
        .skip(1)
        .map(|s| {
            s.split("</g>")
                .next()
                .unwrap_or("")
                .matches("<rect")
                .count()
        })
        .collect::<Vec<_>>();
    assert_eq!(bars, [3, 2]);
    assert!(count(&names, "rect") >= 5);
    let t = texts(&doc);
    for want in [
        "moth",
        "bayes",
        "paper-test1",
        "paper-test2",
        "success rate (%)",
        "mean search time (s)",
        "n/a",
    ] {
        assert!(t.iter().any(|s| s == want), "no text `{want}` in {t:?}");
    }
    assert_eq!(doc, eval_chart::draw(&rows, Some("eval")).finish());
}

#[test]
fn png_is_a_deterministic_raster_of_the_drawing() {
    let rows = eval_chart::parse_eval(EVAL, "e.json").unwrap();
    let fig = eval_chart::draw(&rows, Some("eval"));
    let png = anfis_osl::plot::encode(&fig, anfis_osl::plot::Format::Png).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    // IHDR: width and height at twice the SVG's pixel size.
    let w = u32::from_be_bytes([png[16], png[17], png[18], png[19]]);
    let h = u32::from_be_bytes([png[20], png[21], png[22], png[23]]);
    assert_eq!(w, (fig.width() * 2.0).ceil() as u32);
    assert_eq!(h, (fig.height() * 2.0).ceil() as u32);
    let again = anfis_osl::plot::encode(
        &eval_chart::draw(&rows, Some("eval")),
        anfis_osl::plot::Format::Png,
    )
    .unwrap();
    assert_eq!(png, again);
}

/// `bench anfis --json` output of two rule counts, one file an array, one a single object.
#[test]
fn epoch_chart_draws_epochs_beside_their_bounds() {
    let one = |rows: usize, rules: usize, epoch: f64, bound: f64| {
        format!(
            "{{\"rows\": {rows}, \"rules\": {rules}, \"mfs\": 2, \"seconds_per_epoch\": {epoch}, \"bound_seconds\": {bound}}}"
        )
    };
    let many = format!(
        "[{}, {}]",
        one(16823, 64, 0.0665, 0.00774),
        one(2000, 64, 0.0117, 0.00067)
    );
    let mut rows = epoch_chart::parse_epochs(&many, "a.json").unwrap();
    rows.extend(epoch_chart::parse_epochs(&one(2000, 729, 0.407, 0.0891), "b.json").unwrap());
    assert_eq!(rows.len(), 3);
    let doc = epoch_chart::draw(&rows, Some("epochs")).finish();
    let names = check_xml(&doc);
    // An epoch and a bound line for 64 rules (729 has one measurement: no line); a dot and
    // a ring per measurement.
    assert_eq!(count(&names, "polyline"), 2);
    assert!(count(&names, "circle") >= 6);
    let t = texts(&doc);
    for want in [
        "64 rules: epoch",
        "64 rules: bound",
        "729 rules: epoch",
        "8.6x",
        "17.5x",
        "4.6x",
        "1000",
        "100000",
        "rows of data",
    ] {
        assert!(t.iter().any(|s| s == want), "no text `{want}` in {t:?}");
    }
    // The 64-rule epoch line runs from 2000 rows up to 16823 rows, whatever the file order.
    let series = doc.split("data-label=\"64 rules\"").nth(1).unwrap_or("");
    let line = series.split("points=\"").nth(1).unwrap_or("");
    let xs: Vec<f64> = line
        .split('"')
        .next()
        .unwrap_or("")
        .split_whitespace()
        .filter_map(|p| p.split(',').next()?.parse().ok())
        .collect();
    assert_eq!(xs.len(), 2);
    assert!(xs[0] < xs[1], "{xs:?}");
}
