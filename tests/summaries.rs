//! `batch::Summaries`, the running Table III statistics the dashboard keeps, against the
//! summary as first written (each group filtered from every record, its sorted times summed):
//! the same rows, in the same order, to the bit.

use anfis_osl::experiment::{EpisodeRecord, Summary, summarize, wilson};
use anfis_osl::experiment::{EpisodeResult, Outcome};

fn mean(v: &[f64]) -> Option<f64> {
    (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
}

fn median(v: &[f64]) -> Option<f64> {
    let n = v.len();
    (n > 0).then(|| {
        if n % 2 == 1 {
            v[n / 2]
        } else {
            0.5 * (v[n / 2 - 1] + v[n / 2])
        }
    })
}

fn std_dev(v: &[f64]) -> Option<f64> {
    let m = mean(v)?;
    if v.len() < 2 {
        return Some(0.0);
    }
    Some((v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt())
}

/// The summary as first written: each group filtered from all records.
fn by_filtering(records: &[EpisodeRecord]) -> Vec<Summary> {
    let mut keys: Vec<(&str, &str, f64, f64)> = Vec::new();
    for r in records {
        let k = (&*r.preset, &*r.navigator, r.start_x, r.start_y);
        if !keys.contains(&k) {
            keys.push(k);
        }
    }
    let same = |r: &EpisodeRecord, k: &(&str, &str, f64, f64)| {
        (&*r.preset, &*r.navigator, r.start_x, r.start_y) == *k
    };
    let rows = keys.iter().map(|k| {
        let group: Vec<&EpisodeRecord> = records.iter().filter(|r| same(r, k)).collect();
        let mut times: Vec<f64> = group
            .iter()
            .filter(|r| r.result.success)
            .map(|r| r.result.time_s)
            .collect();
        times.sort_by(f64::total_cmp);
        let (n, s) = (group.len(), times.len());
        let (lo, hi) = wilson(s, n);
        let wrong = group
            .iter()
            .filter(|r| r.result.outcome == Outcome::WrongDeclaration);
        Summary {
            preset: k.0.to_string(),
            navigator: k.1.to_string(),
            start_x: k.2,
            start_y: k.3,
            episodes: n,
            successes: s,
            success_rate: if n > 0 { s as f64 / n as f64 } else { 0.0 },
            success_ci_low: lo,
            success_ci_high: hi,
            mean_time_s: mean(&times),
            median_time_s: median(&times),
            std_time_s: std_dev(&times),
            wrong_declarations: wrong.count(),
        }
    });
    rows.collect()
}

#[test]
fn the_running_table_equals_the_filtered_one_to_the_bit() {
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = |m: u64| {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state % m
    };
    let records: Vec<EpisodeRecord> = (0..3000)
        .map(|i| {
            let outcome = Outcome::ALL[next(3) as usize];
            let start_x = [60.0, 0.0, -0.0][next(3) as usize];
            EpisodeRecord {
                preset: ["a.ron", "b.ron"][next(2) as usize].to_string(),
                navigator: ["moth", "bayes"][next(2) as usize].to_string(),
                start_x,
                start_y: -40.0,
                result: EpisodeResult {
                    navigator: String::new(),
                    seed: i,
                    success: outcome == Outcome::Found,
                    outcome,
                    time_s: next(3000) as f64 * 0.1 + 1e-3 * next(3) as f64,
                    first_detection_s: None,
                    path_length_m: 0.0,
                    final_x: 0.0,
                    final_y: 0.0,
                    steps: 0,
                    trace: Vec::new(),
                },
            }
        })
        .collect();
    for n in [0, 1, 2, 7, 100, 3000] {
        let (a, b) = (summarize(&records[..n]), by_filtering(&records[..n]));
        assert_eq!(format!("{a:?}"), format!("{b:?}"), "{n} records");
        for (x, y) in a.iter().zip(&b) {
            let bits = |s: &Summary| {
                [
                    s.mean_time_s,
                    s.median_time_s,
                    s.std_time_s,
                    Some(s.start_x),
                ]
                .map(|v| v.map(f64::to_bits))
            };
            assert_eq!(bits(x), bits(y));
        }
    }
    assert_eq!(summarize(&records).len(), 8, "-0 and 0 start one group");
}
