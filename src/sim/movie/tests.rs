//! The readers against files made here: a Zarr dataset written by [`ZarrWriter`] and read
//! back at pixel centres, `.npy` movies written by npyz, and each malformed case refused
//! with the file and what is wrong.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use nalgebra::Point2;
use npyz::WriterBuilder;

use super::*;
use crate::base::Allow;
use crate::sim::Area;

const NO: Allow = Allow::flag(false);

fn grid(frames: usize) -> MovieGrid {
    MovieGrid {
        frames,
        ny: 3,
        nx: 4,
        fps: 2.0,
        pixel_to_grid: (0.5, 0.25),
        origin: (-0.75, 0.0),
    }
}

/// Value of frame t at (row i, column j); zeros included.
fn value(t: usize, i: usize, j: usize) -> f32 {
    if (t + i + j).is_multiple_of(3) {
        0.0
    } else {
        (t * 100 + i * 10 + j) as f32 + 0.25
    }
}

fn frame(g: &MovieGrid, t: usize) -> Vec<f32> {
    (0..g.ny)
        .flat_map(|i| (0..g.nx).map(move |j| value(t, i, j)))
        .collect()
}

fn write(dir: &Path, frames: usize, wind: WindLayout) -> PathBuf {
    let path = dir.join("m.zarr");
    let g = grid(frames);
    let mut w =
        ZarrWriter::create(&path, g.clone(), [2, 3, 4], wind, "uint8", &["test".into()]).unwrap();
    for t in 0..frames {
        let (u, v) = match wind {
            WindLayout::Uniform => (vec![t as f32], vec![-1.0]),
            _ => (vec![t as f32; 12], vec![-1.0; 12]),
        };
        let w_ = (wind != WindLayout::None).then_some((u.as_slice(), v.as_slice()));
        w.push(&frame(&g, t), w_).unwrap();
    }
    w.finish().unwrap()
}

fn cfg(path: &Path, end: EndPolicy) -> MovieConfig {
    MovieConfig {
        path: path.to_path_buf(),
        m_per_unit: 2.0,
        scale: 1.0,
        end,
        time_offset_s: 0.0,
    }
}

#[test]
fn a_written_dataset_reads_back_exactly_at_pixel_centres_in_every_frame() {
    let dir = tempfile::tempdir().unwrap();
    let path = write(dir.path(), 5, WindLayout::Uniform);
    let movie = Movie::open(&path, NO).unwrap();
    assert_eq!(movie.grid(), &grid(5));
    assert_eq!(movie.wind(), WindLayout::Uniform);
    let mut f = MovieField::new(movie.clone(), cfg(&path, EndPolicy::Hold));
    for t in 0..5 {
        assert_eq!(f.frames(), Some(((t, (t + 1).min(4)), 0.0)));
        for i in 0..3 {
            for j in 0..4 {
                let (x, y) = movie.grid().centre(i, j);
                let p = Point2::new(x * 2.0, y * 2.0);
                assert_eq!(
                    f.concentration_at(&p),
                    f64::from(value(t, i, j)),
                    "t {t} ({i}, {j})"
                );
            }
        }
        assert_eq!(
            f.wind_at(&Point2::new(1.0, 0.0)),
            Some(nalgebra::Vector2::new(t as f64, -1.0))
        );
        f.advance(0.5);
    }
}

#[test]
fn between_frames_is_linear_and_the_end_policies_hold_loop_or_end() {
    let dir = tempfile::tempdir().unwrap();
    let path = write(dir.path(), 3, WindLayout::None);
    let movie = Movie::open(&path, NO).unwrap();
    let (x, y) = movie.grid().centre(1, 1);
    let p = Point2::new(x * 2.0, y * 2.0);
    let mut f = MovieField::new(movie.clone(), cfg(&path, EndPolicy::Hold));
    f.advance(0.25); // half way from frame 0 to frame 1 at 2 fps
    let want = 0.5 * f64::from(value(0, 1, 1) + value(1, 1, 1));
    assert!((f.concentration_at(&p) - want).abs() < 1e-9);
    assert!(
        f.wind_at(&p).is_none(),
        "no wind arrays: the preset's wind blows"
    );
    f.advance(10.0);
    assert_eq!(f.concentration_at(&p), f64::from(value(2, 1, 1)));
    assert!(!f.ended());
    let mut l = MovieField::new(movie.clone(), cfg(&path, EndPolicy::Loop));
    l.advance(1.5 + 0.5); // 4 frames on: frame 1 of the loop
    assert_eq!(l.frames(), Some(((1, 2), 0.0)));
    l.advance(0.5);
    assert_eq!(
        l.frames(),
        Some(((2, 0), 0.0)),
        "the last frame blends into the first"
    );
    let mut e = MovieField::new(movie, cfg(&path, EndPolicy::End));
    e.advance(1.0);
    assert!(!e.ended());
    e.advance(0.1);
    assert!(e.ended());
    assert_eq!(
        f.concentration_at(&Point2::new(-0.1, 0.0)),
        0.0,
        "outside the movie"
    );
}

fn edit_json(file: &Path, edit: impl FnOnce(&mut serde_json::Value)) {
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(file).unwrap()).unwrap();
    edit(&mut v);
    std::fs::write(file, v.to_string()).unwrap();
}

fn refusal(path: &Path) -> String {
    Movie::open(path, NO).map(|_| ()).unwrap_err().to_string()
}

#[test]
fn malformed_datasets_are_refused_with_the_file_and_the_fault() {
    type Edit = Box<dyn Fn(&Path)>;
    let attr = |k: &'static str, v: serde_json::Value| -> Edit {
        Box::new(move |p: &Path| edit_json(&p.join(".zattrs"), |a| a[k] = v.clone()))
    };
    let cases: Vec<(Edit, &str)> = vec![
        (
            attr("schema_version", "2.0".into()),
            "attrs.schema_version: must be \"1.0.0\", got \"2.0\"",
        ),
        (
            Box::new(|p| {
                edit_json(&p.join(".zattrs"), |a| {
                    a.as_object_mut().unwrap().remove("fps");
                })
            }),
            "attrs.fps: missing",
        ),
        (attr("fps", "fast".into()), "attrs.fps: must be a number"),
        (
            attr("pixel_to_grid", serde_json::json!([0.5])),
            "attrs.pixel_to_grid: must be two numbers",
        ),
        (
            attr("extent", serde_json::json!([1.5, 2.0])),
            "attrs.extent: [1.5, 2] contradicts the shape [4, 3, 4]",
        ),
        (
            attr("dims", serde_json::json!(["y", "x", "t"])),
            "attrs.dims",
        ),
        (
            Box::new(|p| {
                edit_json(&p.join("concentration/.zattrs"), |a| {
                    a["_ARRAY_DIMENSIONS"] = serde_json::json!(["t", "x", "y"])
                })
            }),
            "concentration._ARRAY_DIMENSIONS",
        ),
        (
            Box::new(|p| {
                edit_json(&p.join("concentration/.zarray"), |a| {
                    a["dtype"] = "<f8".into()
                })
            }),
            "concentration.dtype: <f8: must be <f4 or >f4",
        ),
        (
            Box::new(|p| std::fs::remove_file(p.join("manifest.json")).unwrap()),
            "manifest.json: cannot read the dataset's manifest",
        ),
        (
            Box::new(|p| {
                edit_json(&p.join("manifest.json"), |m| {
                    m["source_dtype"] = "float64".into()
                })
            }),
            "source_dtype: \"float64\" contradicts",
        ),
        (
            Box::new(|p| {
                let c = p.join("concentration/1.0.0");
                let n = std::fs::metadata(&c).unwrap().len();
                std::fs::OpenOptions::new()
                    .write(true)
                    .open(&c)
                    .unwrap()
                    .set_len(n / 2)
                    .unwrap();
            }),
            "concentration[t=2..4]: a chunk cannot be read",
        ),
        (
            Box::new(|p| std::fs::remove_dir_all(p.join("wind_v")).unwrap()),
            "wind_v: missing beside wind_u",
        ),
    ];
    for (i, (edit, want)) in cases.into_iter().enumerate() {
        let dir = tempfile::tempdir().unwrap();
        let path = write(dir.path(), 4, WindLayout::Uniform);
        edit(&path);
        let e = refusal(&path);
        assert!(
            e.contains(&*crate::base::text::path(&path)) || e.contains("manifest.json"),
            "case {i}: {e}"
        );
        assert!(e.contains(want), "case {i}: want {want:?}, got {e}");
    }
}

#[test]
fn nan_frames_and_a_movie_smaller_than_the_area_are_refused_before_a_search() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("nan.zarr");
    let g = grid(3);
    let mut w = ZarrWriter::create(
        &path,
        g.clone(),
        [2, 3, 4],
        WindLayout::None,
        "float32",
        &[],
    )
    .unwrap();
    let mut bad = frame(&g, 2);
    bad[5] = f32::NAN;
    for f in [frame(&g, 0), frame(&g, 1), bad] {
        w.push(&f, None).unwrap();
    }
    w.finish().unwrap();
    let e = refusal(&path);
    assert!(
        e.contains("concentration[t=2, y=1, x=1]: NaN in frame 2"),
        "{e}"
    );
    let ok = write(dir.path(), 2, WindLayout::None);
    let m = Movie::open(&ok, NO).unwrap();
    // Grid x 0..1, y -0.75..0.75 at 2 m per unit: x 0..2 m, y -1.5..1.5 m.
    let inside = Area {
        x_min: 0.0,
        x_max: 2.0,
        y_min: -1.5,
        y_max: 1.0,
    };
    assert!(m.check_covers(&inside, 2.0).is_ok());
    let e = m
        .check_covers(
            &Area {
                x_max: 3.0,
                ..inside
            },
            2.0,
        )
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("extent: the movie covers x 0..2 m, y -1.5..1.5 m")
            && e.contains("search area x 0..3 m"),
        "{e}"
    );
}

fn npy(path: &Path, shape: &[u64], data: &[f32]) {
    let file = std::io::BufWriter::new(std::fs::File::create(path).unwrap());
    let mut w = npyz::WriteOptions::new()
        .default_dtype()
        .shape(shape)
        .writer(file)
        .begin_nd()
        .unwrap();
    w.extend(data.iter().copied()).unwrap();
    w.finish().unwrap();
}

#[test]
fn npy_movies_read_with_their_sidecar_and_malformed_ones_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("m.npy");
    let g = grid(3);
    let data: Vec<f32> = (0..3).flat_map(|t| frame(&g, t)).collect();
    npy(&path, &[3, 3, 4], &data);
    let side = dir.path().join("m.npy.plume-movie.yaml");
    let e = refusal(&path);
    assert!(
        e.contains("m.npy.plume-movie.yaml: cannot read the movie's sidecar"),
        "{e}"
    );
    std::fs::write(
        &side,
        "version: 1\nfps: 2.0\nspatial_unit: mm\npixels_per_unit: [2.0, 4.0]\n",
    )
    .unwrap();
    let movie: Arc<Movie> = Movie::open(&path, NO).unwrap();
    assert_eq!(
        movie.grid(),
        &MovieGrid {
            origin: (0.0, 0.0),
            ..g.clone()
        }
    );
    for t in 0..3 {
        assert_eq!(
            &*movie.frame(Var::Concentration, t).unwrap(),
            frame(&g, t).as_slice()
        );
    }
    npy(&path, &[36], &data);
    assert!(refusal(&path).contains("header.shape: [36] is not (t, y, x)"));
    npy(&path, &[3, 3, 4], &data);
    let n = std::fs::metadata(&path).unwrap().len();
    std::fs::OpenOptions::new()
        .write(true)
        .open(&path)
        .unwrap()
        .set_len(n - 4)
        .unwrap();
    assert!(
        refusal(&path).contains("data: truncated"),
        "{}",
        refusal(&path)
    );
    let mut nan = data.clone();
    nan[13] = f32::NAN;
    npy(&path, &[3, 3, 4], &nan);
    assert!(
        refusal(&path).contains("concentration[t=1, y=0, x=1]: NaN"),
        "{}",
        refusal(&path)
    );
    std::fs::write(&side, "fps: 2.0\nspatial_unit: pixel\nh5_dataset: /data\n").unwrap();
    assert!(refusal(&path).contains("h5_dataset: must not be set"));
    let e = refusal(&dir.path().join("m.txt"));
    assert!(e.contains("m.txt: cannot read the movie"), "{e}");
}

#[test]
fn reading_a_movie_is_bounded_by_the_cost_ceilings() {
    let dir = tempfile::tempdir().unwrap();
    let path = write(dir.path(), 2, WindLayout::None);
    // The scan's estimate grows with the values; a movie of 10^12 values is over an hour.
    let e = Movie::scan_estimate(1e12, crate::sim::cost::MOVIE_VALUE_S);
    assert!(e.over_ceiling(), "{e:?}");
    assert!(Movie::open(&path, NO).is_ok());
}
