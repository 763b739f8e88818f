//! Clustering for initial rule bases: fuzzy c-means against GNU Octave's `fcm`
//! (fuzzy-logic-toolkit; a real part of this test, `.ci/run` installs it) on three data
//! sets with separated clusters, up to the order of the clusters; subtractive clustering
//! on data whose clusters are known; every bad option reported.

use anfis_osl::anfis::cluster::{FcmOptions, SubclustOptions, fcm, subclust};
use std::process::Command;

/// `per` points around each centre on a fixed, deterministic pattern (offsets up to
/// `spread` in every column).
fn blobs(centres: &[&[f64]], per: usize, spread: f64) -> Vec<f64> {
    let mut out = Vec::new();
    for (ci, c) in centres.iter().enumerate() {
        for p in 0..per {
            for (k, v) in c.iter().enumerate() {
                let t = ((p * (2 * k + 3) + ci * 7) % per) as f64 / per as f64;
                out.push(v + spread * (2.0 * t - 1.0) * ((k + p) as f64 * 0.7).cos());
            }
        }
    }
    out
}

fn octave_fcm(data: &[f64], dims: usize, clusters: usize) -> Vec<f64> {
    let rows: Vec<String> = data
        .chunks_exact(dims)
        .map(|r| {
            r.iter()
                .map(|v| format!("{v:?}"))
                .collect::<Vec<_>>()
                .join(" ")
        })
        .collect();
    let script = format!(
        "pkg load fuzzy-logic-toolkit\nX = [{}];\n[c, u, o] = fcm(X, {clusters}, [2 100 1e-5 0]);\nprintf('%.17g\\n', c');\n",
        rows.join("; ")
    );
    let out = Command::new("octave")
        .args(["--no-gui", "--no-window-system", "-q", "--eval", &script])
        .output()
        .expect("GNU Octave runs (apt-get install octave-fuzzy-logic-toolkit)");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| l.trim().parse().ok())
        .collect()
}

/// The largest distance between matched centres, each of ours matched to its nearest.
fn match_centres(ours: &[f64], theirs: &[f64], dims: usize) -> f64 {
    let mut used = vec![false; theirs.len() / dims];
    let mut worst = 0.0f64;
    for a in ours.chunks_exact(dims) {
        let (j, d) = theirs
            .chunks_exact(dims)
            .enumerate()
            .filter(|(j, _)| !used[*j])
            .map(|(j, b)| {
                (
                    j,
                    a.iter()
                        .zip(b)
                        .map(|(x, y)| (x - y).abs())
                        .fold(0.0, f64::max),
                )
            })
            .fold((usize::MAX, f64::INFINITY), |acc, x| {
                if x.1 < acc.1 { x } else { acc }
            });
        assert!(j != usize::MAX, "more centres than Octave's");
        used[j] = true;
        worst = worst.max(d);
    }
    worst
}

#[test]
fn fcm_centres_match_octave_on_three_data_sets() {
    let sets: Vec<(Vec<f64>, usize, usize)> = vec![
        (
            blobs(&[&[0.0, 0.0], &[5.0, 5.0], &[0.0, 6.0]], 30, 0.8),
            2,
            3,
        ),
        (
            blobs(
                &[
                    &[1.0, 2.0, 3.0],
                    &[-4.0, 0.0, 1.0],
                    &[2.0, -5.0, -2.0],
                    &[6.0, 6.0, 6.0],
                ],
                25,
                1.0,
            ),
            3,
            4,
        ),
        (blobs(&[&[-3.0], &[0.5], &[4.0]], 40, 0.6), 1, 3),
    ];
    for (s, (data, dims, k)) in sets.iter().enumerate() {
        let ours = fcm(data, *dims, &FcmOptions::new(*k)).expect("fcm");
        let theirs = octave_fcm(data, *dims, *k);
        assert_eq!(theirs.len(), k * dims, "octave printed {theirs:?}");
        let worst = match_centres(&ours.centres, &theirs, *dims);
        eprintln!(
            "set {}: {k} centres, largest difference from Octave's fcm {worst:e}",
            s + 1
        );
        assert!(
            worst <= 1e-4,
            "set {}: ours {:?} vs Octave {theirs:?}",
            s + 1,
            ours.centres
        );
        // Memberships of every row sum to 1; the objective never rises.
        let rows = data.len() / dims;
        for r in 0..rows {
            let sum: f64 = (0..*k).map(|i| ours.memberships[i * rows + r]).sum();
            assert!((sum - 1.0).abs() < 1e-12);
        }
        assert!(ours.objective.windows(2).all(|w| w[1] <= w[0] + 1e-12));
    }
}

#[test]
fn fcm_is_deterministic_by_seed_and_reports_every_bad_option() {
    let data = blobs(&[&[0.0, 0.0], &[5.0, 5.0]], 20, 0.5);
    let a = fcm(&data, 2, &FcmOptions::new(2)).unwrap();
    let b = fcm(&data, 2, &FcmOptions::new(2)).unwrap();
    assert_eq!(a, b, "same seed, same result");
    let c = fcm(
        &data,
        2,
        &FcmOptions {
            seed: 7,
            ..FcmOptions::new(2)
        },
    )
    .unwrap();
    assert_ne!(a.memberships, c.memberships, "another seed, another start");
    let bad = FcmOptions {
        clusters: 41,
        exponent: 1.0,
        max_iterations: 0,
        ..FcmOptions::new(2)
    };
    let e = fcm(&data, 2, &bad).unwrap_err().to_string();
    for f in [
        "clusters",
        "41 clusters for 40 rows",
        "exponent",
        "max_iterations",
    ] {
        assert!(e.contains(f), "{f}: {e}");
    }
    let e = fcm(&[1.0, f64::NAN, 2.0, 3.0], 2, &FcmOptions::new(2))
        .unwrap_err()
        .to_string();
    assert!(e.contains("row 1, column 2"), "{e}");
}

#[test]
fn subclust_finds_known_clusters() {
    // Three tight, well separated blobs in 2-D: three centres, one in each.
    let centres: [&[f64]; 3] = [&[0.0, 0.0], &[10.0, 2.0], &[4.0, 9.0]];
    let data = blobs(&centres, 30, 0.3);
    let found = subclust(&data, 2, &SubclustOptions::default()).expect("subclust");
    assert_eq!(found.centres.len(), 6, "{:?}", found.centres);
    for c in &centres {
        let near = found
            .centres
            .chunks_exact(2)
            .filter(|f| {
                f.iter()
                    .zip(c.iter())
                    .all(|(a, b)| (a - b).abs() <= 0.3 + 1e-12)
            })
            .count();
        assert_eq!(
            near, 1,
            "one centre within the blob at {c:?}: {:?}",
            found.centres
        );
    }
    // The centres are data rows, the first the row of highest potential.
    assert!(
        found
            .centres
            .chunks_exact(2)
            .all(|f| data.chunks_exact(2).any(|r| r == f))
    );
    // sigma = radius (max - min) / sqrt(8) per column.
    let (lo, hi) = data
        .chunks_exact(2)
        .fold((f64::MAX, f64::MIN), |(l, h), r| (l.min(r[0]), h.max(r[0])));
    assert!((found.sigmas[0] - 0.5 * (hi - lo) / 8f64.sqrt()).abs() < 1e-12);
    // A radius smaller than the blobs (0.01 of the range against their 0.03) splits them;
    // the largest radius finds no more than the default.
    let with = |r: f64| {
        let o = SubclustOptions {
            radii: vec![r],
            ..Default::default()
        };
        subclust(&data, 2, &o).unwrap().centres.len() / 2
    };
    let (fine, coarse) = (with(0.01), with(1.0));
    assert!(fine > 3 && coarse <= 3, "{fine} {coarse}");
}

#[test]
fn subclust_reports_every_bad_option() {
    let data = blobs(&[&[0.0, 0.0], &[5.0, 5.0]], 10, 0.5);
    let bad = SubclustOptions {
        radii: vec![0.0, 1.5],
        squash: -1.0,
        accept: 0.3,
        reject: 0.6,
    };
    let e = subclust(&data, 2, &bad).unwrap_err().to_string();
    for f in [
        "radius[0]",
        "radius[1]",
        "1.5 is outside (0, 1]",
        "squash",
        "reject",
    ] {
        assert!(e.contains(f), "{f}: {e}");
    }
    let e = subclust(
        &data,
        2,
        &SubclustOptions {
            radii: vec![0.5; 3],
            ..Default::default()
        },
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("3 radii for 2 columns"), "{e}");
}
