//! The HDF5 reader against files h5py wrote (`tests/data/movies/make_h5.py`): every layout
//! read back exactly, frame by frame, with its wind; each malformed case refused with the
//! file, the dataset and what is wrong; a truncated file refused, never a panic.

use std::path::{Path, PathBuf};

use super::*;
use crate::base::Allow;

const NO: Allow = Allow::flag(false);
const T: usize = 7;
const NY: usize = 5;
const NX: usize = 6;

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/movies")
        .join(name)
}

/// Frame t as make_h5.py writes it: t*36 + y*6 + x.
fn frame(t: usize) -> Vec<f32> {
    (0..NY * NX).map(|k| (t * 36 + k) as f32).collect()
}

/// `name` copied into `dir` with a sidecar naming `dataset` (`extra` appended).
fn movie(dir: &Path, name: &str, dataset: &str, extra: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::copy(fixture(name), &path).unwrap();
    let side =
        format!("version: 1\nfps: 10.0\nspatial_unit: pixel\nh5_dataset: {dataset}\n{extra}");
    std::fs::write(sidecar_path(&path), side).unwrap();
    path
}

fn refusal(path: &Path) -> String {
    Movie::open(path, NO).map(|_| ()).unwrap_err().to_string()
}

#[test]
fn every_layout_h5py_writes_reads_back_exactly_with_its_wind() {
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        ("gzip_f32.h5", "/exchange/data", WindLayout::Uniform),
        ("latest_u8.h5", "data", WindLayout::Field),
        ("contig.h5", "f64", WindLayout::None),
        ("contig.h5", "/u16be", WindLayout::None),
    ];
    for (name, dataset, wind) in cases {
        let path = movie(dir.path(), name, dataset, "");
        let m = Movie::open(&path, NO).unwrap_or_else(|e| panic!("{name} {dataset}: {e}"));
        let g = m.grid();
        assert_eq!((g.frames, g.ny, g.nx, g.fps), (T, NY, NX, 10.0), "{name}");
        assert_eq!(m.wind(), wind, "{name}");
        // Backwards too: frames come a chunk along t at a time, in any order.
        for t in (0..T).rev() {
            let f = m.frame(Var::Concentration, t).unwrap();
            assert_eq!(&f[..], &frame(t)[..], "{name} {dataset} frame {t}");
            let (u, v) = (m.frame(Var::WindU, t), m.frame(Var::WindV, t));
            match wind {
                WindLayout::Uniform => {
                    assert_eq!(&u.unwrap()[..], &[t as f32 * 0.25 + 1.0]);
                    assert_eq!(&v.unwrap()[..], &[-(t as f32) * 0.125]);
                }
                WindLayout::Field => {
                    let want = |d: f64| -> Vec<f32> {
                        frame(t)
                            .iter()
                            .map(|&c| (f64::from(c) / d) as f32)
                            .collect()
                    };
                    assert_eq!(&u.unwrap()[..], &want(100.0)[..]);
                    assert_eq!(&v.unwrap()[..], &want(-200.0)[..]);
                }
                WindLayout::None => assert!(u.is_err() && v.is_err()),
            }
        }
    }
}

#[test]
fn the_sidecar_calibrates_an_hdf5_movie() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("plif.hdf5");
    std::fs::copy(fixture("gzip_f32.h5"), &path).unwrap();
    std::fs::write(
        sidecar_path(&path),
        "version: 1\nfps: 15.0\nspatial_unit: mm\npixels_per_unit: [2.0, 4.0]\nh5_dataset: exchange/data\n",
    )
    .unwrap();
    let m = Movie::open(&path, NO).unwrap();
    assert_eq!(m.grid().fps, 15.0);
    assert_eq!(m.grid().pixel_to_grid, (0.5, 0.25));
}

#[test]
fn malformed_hdf5_movies_are_refused_with_the_file_the_dataset_and_the_fault() {
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        ("flat", "bad.h5: /flat: shape [5, 6] is not (t, y, x)"),
        (
            "int32",
            "bad.h5: /int32: dtype int32 is not read: write float32, float64, uint8 or uint16",
        ),
        (
            "nan/data",
            "bad.h5: concentration[t=3, y=2, x=1]: NaN in frame 3: a movie's values must be finite",
        ),
        (
            "thin",
            "bad.h5: /thin: shape [7, 1, 6]: a movie needs a frame of at least 2 x 2",
        ),
        (
            "lonely/data",
            "bad.h5: /lonely/wind_v: missing beside wind_u",
        ),
        (
            "askew/data",
            "bad.h5: /askew/wind_v: its shape differs from the other wind component's",
        ),
        (
            "short/data",
            "bad.h5: /short/wind_u: shape [4]: a wind must be (t) = [7] or (t, y, x) = [7, 5, 6], as /short/data",
        ),
        ("nope", "bad.h5: /nope: cannot be opened as a dataset"),
        ("askew/nope", "; /askew holds data, wind_u, wind_v"),
        ("no/such", "; there is no group /no"),
    ];
    for (dataset, want) in cases {
        let path = movie(dir.path(), "bad.h5", dataset, "");
        let e = refusal(&path);
        assert!(e.contains(want), "{dataset}: {e}");
    }

    // The sidecar: missing, without the dataset, or not of the schema.
    let path = dir.path().join("m.h5");
    std::fs::copy(fixture("contig.h5"), &path).unwrap();
    let e = refusal(&path);
    assert!(
        e.contains("m.h5.plume-movie.yaml: cannot read the movie's sidecar"),
        "{e}"
    );
    std::fs::write(sidecar_path(&path), "fps: 10.0\nspatial_unit: pixel\n").unwrap();
    assert!(refusal(&path).contains("h5_dataset: must be given for an HDF5 movie"));

    // Not HDF5 at all, or a FIFO where the movie should be.
    std::fs::write(&path, "not a movie\n").unwrap();
    std::fs::write(
        sidecar_path(&path),
        "fps: 10.0\nspatial_unit: pixel\nh5_dataset: d\n",
    )
    .unwrap();
    let e = refusal(&path);
    assert!(e.contains("m.h5: container: not HDF5"), "{e}");
    std::fs::remove_file(&path).unwrap();
    let made = std::process::Command::new("mkfifo").arg(&path).status();
    assert!(made.is_ok_and(|s| s.success()), "mkfifo");
    let e = refusal(&path);
    assert!(e.contains("m.h5: cannot read the movie"), "{e}");
}

#[test]
fn a_truncated_hdf5_movie_is_refused_at_every_cut_never_a_panic() {
    let dir = tempfile::tempdir().unwrap();
    let whole = std::fs::read(fixture("gzip_f32.h5")).unwrap();
    let path = movie(dir.path(), "gzip_f32.h5", "/exchange/data", "");
    let mut refused = 0;
    for cut in (0..whole.len()).step_by(61) {
        std::fs::write(&path, &whole[..cut]).unwrap();
        if let Err(e) = Movie::open(&path, NO) {
            assert!(
                e.to_string().starts_with(&path.display().to_string()),
                "{e}"
            );
            refused += 1;
        }
    }
    // Every cut loses a chunk, the wind's values or the metadata listing the wind (h5py
    // writes the group's index after the data): none may open as a movie without its wind.
    assert_eq!(refused, whole.len().div_ceil(61), "every cut refused");
}

#[test]
fn a_corrupted_hdf5_movie_opens_or_is_refused_never_a_panic() {
    let dir = tempfile::tempdir().unwrap();
    for name in ["gzip_f32.h5", "latest_u8.h5"] {
        let whole = std::fs::read(fixture(name)).unwrap();
        let dataset = if name == "gzip_f32.h5" {
            "/exchange/data"
        } else {
            "/data"
        };
        let path = movie(dir.path(), name, dataset, "");
        let mut refused = 0;
        for at in (0..whole.len()).step_by(5) {
            let mut bad = whole.clone();
            bad[at] ^= 0x5a;
            std::fs::write(&path, &bad).unwrap();
            // Each outcome is a movie or a refusal naming the file (a size bit flipped is
            // refused by the cost check); a panic fails the test.
            if let Err(e) = Movie::open(&path, NO) {
                assert!(e.to_string().contains(&path.display().to_string()), "{e}");
                refused += 1;
            }
        }
        eprintln!(
            "{name}: {refused} of {} corruptions refused",
            whole.len().div_ceil(5)
        );
    }
}

#[test]
fn small_chunks_are_costed_by_their_number() {
    use super::h5::Hdf5Source;
    use super::source::FrameSource;
    use crate::sim::cost::{MOVIE_HDF5_CHUNK_S, MOVIE_HDF5_VALUE_S};
    let dir = tempfile::tempdir().unwrap();
    let cost = |name: &str, dataset: &str| {
        Hdf5Source::open(&movie(dir.path(), name, dataset, ""))
            .unwrap()
            .value_s()
    };
    // Contiguous: one "chunk" of 7 x 5 x 6 values; latest_u8: chunks of 3 x 5 x 6 (its wind's too).
    let contiguous = cost("contig.h5", "f64");
    let chunked = cost("latest_u8.h5", "data");
    assert!((contiguous - (MOVIE_HDF5_VALUE_S + MOVIE_HDF5_CHUNK_S / 210.0)).abs() < 1e-15);
    assert!((chunked - (MOVIE_HDF5_VALUE_S + MOVIE_HDF5_CHUNK_S / 90.0)).abs() < 1e-15);
}

#[test]
fn a_shape_too_large_to_count_is_refused_not_wrapped() {
    use super::grid::checked_values;
    assert_eq!(checked_values(7, 5, 6), Some(210));
    assert_eq!(checked_values(u64::MAX, 2, 2), None);
    assert_eq!(
        checked_values(1 << 21, 1 << 21, 1 << 21),
        None,
        "2^63 values, 2^66 bytes"
    );
    assert!(
        checked_values(1 << 20, 1 << 20, 1 << 20).is_some(),
        "2^63 bytes still count"
    );
}
