//! Movies chunked in y and x: read back exactly, a search reading only the tiles around its
//! points, and a bad value located in its tile.

use std::path::{Path, PathBuf};

use nalgebra::{Point2, Vector2};

use super::*;
use crate::base::Allow;

const NO: Allow = Allow::flag(false);

fn grid(frames: usize) -> MovieGrid {
    MovieGrid {
        frames,
        ny: 6,
        nx: 7,
        fps: 2.0,
        pixel_to_grid: (0.5, 0.25),
        origin: (-0.75, 0.0),
    }
}

fn value(t: usize, i: usize, j: usize) -> f32 {
    if (t + 2 * i + j).is_multiple_of(4) {
        0.0
    } else {
        (t * 100 + i * 10 + j) as f32 + 0.25
    }
}

fn frame(g: &MovieGrid, t: usize, f: impl Fn(usize, usize, usize) -> f32) -> Vec<f32> {
    (0..g.ny)
        .flat_map(|i| (0..g.nx).map(move |j| (i, j)))
        .map(|(i, j)| f(t, i, j))
        .collect()
}

/// The same movie, with a wind field, in chunks of `chunk` (t, y, x).
fn write(dir: &Path, name: &str, frames: usize, chunk: [usize; 3]) -> PathBuf {
    let path = dir.join(name);
    let g = grid(frames);
    let mut w =
        ZarrWriter::create(&path, g.clone(), chunk, WindLayout::Field, "float32", &[]).unwrap();
    for t in 0..frames {
        let u = frame(&g, t, |t, i, j| (t + i) as f32 - j as f32 * 0.5);
        let v = frame(&g, t, |t, i, j| -((t * j + i) as f32));
        w.push(&frame(&g, t, value), Some((&u, &v))).unwrap();
    }
    w.finish().unwrap()
}

fn cfg(path: &Path) -> MovieConfig {
    MovieConfig {
        path: path.to_path_buf(),
        m_per_unit: 2.0,
        scale: 1.0,
        end: EndPolicy::Hold,
        time_offset_s: 0.0,
    }
}

#[test]
fn a_tiled_movie_reads_the_same_values_as_one_in_whole_frames_everywhere() {
    let dir = tempfile::tempdir().unwrap();
    let tiled = write(dir.path(), "tiled.zarr", 5, [2, 4, 3]);
    let whole = write(dir.path(), "whole.zarr", 5, [2, 6, 7]);
    let (mt, mw) = (
        Movie::open(&tiled, NO).unwrap(),
        Movie::open(&whole, NO).unwrap(),
    );
    assert_eq!(
        mt.tiling(Var::Concentration).count(),
        6,
        "rows 4 + 2, columns 3 + 3 + 1"
    );
    assert_eq!(mw.tiling(Var::Concentration).count(), 1);
    let g = grid(5);
    for t in 0..5 {
        assert_eq!(
            &*mt.frame(Var::Concentration, t).unwrap(),
            &frame(&g, t, value)[..]
        );
        for var in [Var::WindU, Var::WindV] {
            assert_eq!(
                mt.frame(var, t).unwrap(),
                mw.frame(var, t).unwrap(),
                "{var:?} {t}"
            );
        }
    }
    let (mut ft, mut fw) = (
        MovieField::new(mt.clone(), cfg(&tiled)),
        MovieField::new(mw, cfg(&whole)),
    );
    // Every pixel centre, and points between them across every tile border, over steps
    // that fall between frames.
    for step in 0..12 {
        for i in 0..g.ny {
            for j in 0..g.nx {
                let (x, y) = g.centre(i, j);
                let p = Point2::new(x * 2.0, y * 2.0);
                if step % 2 == 0 {
                    assert_eq!(
                        ft.concentration_at(&p),
                        f64::from(value((step / 2).min(4), i, j))
                    );
                }
                for d in [(0.0, 0.0), (0.23, 0.41), (-0.37, 0.13), (0.5, -0.5)] {
                    let q = p + Vector2::new(d.0, d.1);
                    assert_eq!(
                        ft.concentration_at(&q),
                        fw.concentration_at(&q),
                        "{step} {q}"
                    );
                    assert_eq!(ft.wind_at(&q), fw.wind_at(&q), "{step} {q}");
                }
            }
        }
        ft.advance(0.25);
        fw.advance(0.25);
    }
    assert!(ft.failure().is_none());
}

#[test]
fn a_search_reads_only_the_tiles_around_the_points_it_samples() {
    let dir = tempfile::tempdir().unwrap();
    let path = write(dir.path(), "tiled.zarr", 4, [2, 4, 3]);
    let m = Movie::open(&path, NO).unwrap();
    assert_eq!(m.cached_bytes(), 0, "the scan keeps nothing");
    let f = MovieField::new(m.clone(), cfg(&path));
    // Pixel (1, 1)'s centre lies inside the first tile, away from its borders.
    let (x, y) = m.grid().centre(1, 1);
    let _ = f.concentration_at(&Point2::new(x * 2.0, y * 2.0));
    // One tile (4 x 3 pixels) of the slab of 2 frames, f32.
    assert_eq!(m.cached_bytes(), 2 * 4 * 3 * 4);
    let _ = f.wind_at(&Point2::new(x * 2.0, y * 2.0));
    assert_eq!(
        m.cached_bytes(),
        3 * 2 * 4 * 3 * 4,
        "and the same tile of each wind"
    );
}

#[test]
fn a_nan_in_a_tile_is_located_in_the_frame() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("nan.zarr");
    let g = grid(3);
    let mut w = ZarrWriter::create(
        &path,
        g.clone(),
        [2, 4, 3],
        WindLayout::None,
        "float32",
        &[],
    )
    .unwrap();
    for t in 0..3 {
        let mut f = frame(&g, t, value);
        if t == 2 {
            f[5 * 7 + 4] = f32::INFINITY;
        }
        w.push(&f, None).unwrap();
    }
    w.finish().unwrap();
    let e = Movie::open(&path, NO).unwrap_err().to_string();
    assert!(
        e.contains("concentration[t=2, y=5, x=4]: inf in frame 2"),
        "{e}"
    );
}

#[test]
fn a_zarr_movie_in_small_chunks_costs_its_chunks_on_opening() {
    use super::source::FrameSource;
    use crate::sim::cost::{MOVIE_VALUE_S, MOVIE_ZARR_CHUNK_S};
    let dir = tempfile::tempdir().unwrap();
    let small = write(dir.path(), "small.zarr", 2, [1, 2, 2]);
    let whole = write(dir.path(), "whole.zarr", 2, [2, 6, 7]);
    let value_s = |p: &Path| super::zarr::ZarrSource::open(p).unwrap().value_s();
    assert_eq!(value_s(&small), MOVIE_VALUE_S + MOVIE_ZARR_CHUNK_S / 4.0);
    assert_eq!(value_s(&whole), MOVIE_VALUE_S + MOVIE_ZARR_CHUNK_S / 84.0);
}
