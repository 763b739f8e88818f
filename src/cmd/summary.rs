//! The Table III summary `eval` and `merge` print: a table, or JSON with `--json`. With a
//! parameter sweep the table has a column per swept field (the preset column keeps the base
//! preset's name) and each JSON row names its base and values.

use std::collections::HashMap;

use anfis_osl::experiment::Summary;
use anfis_osl::experiment::cluster::shard_file::SweepId;
use serde::ser::{Serialize, SerializeMap, Serializer};

/// What a parameter sweep swept, to group the summary by.
#[derive(Default)]
pub struct Swept {
    /// The swept fields.
    pub fields: Vec<String>,
    /// Preset name -> (base name, values).
    pub by_name: HashMap<String, (String, Vec<String>)>,
}

impl Swept {
    /// From a sweep's preset names and their labels.
    pub fn new(
        fields: Vec<String>,
        names: impl IntoIterator<Item = String>,
        labels: Option<&[(String, Vec<String>)]>,
    ) -> Self {
        let by_name = match labels {
            Some(l) => names.into_iter().zip(l.iter().cloned()).collect(),
            None => HashMap::new(),
        };
        Self { fields, by_name }
    }

    /// From a shard file's identity.
    pub fn of(id: &SweepId) -> Self {
        Self {
            fields: id.swept.clone(),
            by_name: id
                .presets
                .iter()
                .map(|p| (p.name.clone(), (p.base.clone(), p.values.clone())))
                .collect(),
        }
    }

    fn label<'a>(&'a self, preset: &'a str) -> (&'a str, &'a [String]) {
        match self.by_name.get(preset) {
            Some((base, values)) => (base, values),
            None => (preset, &[]),
        }
    }
}

/// Prints `rows` as the table (a start column when `with_start`) or as JSON.
pub fn print_summary(
    rows: &[Summary],
    json: bool,
    with_start: bool,
    swept: &Swept,
) -> anyhow::Result<()> {
    if json {
        if swept.fields.is_empty() {
            outln!("{}", serde_json::to_string_pretty(rows)?)?;
        } else {
            let rows: Vec<JsonRow<'_>> = rows
                .iter()
                .map(|r| {
                    let (base, values) = swept.label(&r.preset);
                    JsonRow {
                        summary: r,
                        base,
                        set: Set(&swept.fields, values),
                    }
                })
                .collect();
            outln!("{}", serde_json::to_string_pretty(&rows)?)?;
        }
    } else {
        print_table(rows, with_start, swept)?;
    }
    Ok(())
}

/// A summary row of a parameter sweep: the summary, its base preset and its values.
#[derive(serde::Serialize)]
struct JsonRow<'a> {
    #[serde(flatten)]
    summary: &'a Summary,
    base: &'a str,
    set: Set<'a>,
}

/// Swept fields and their values, as a JSON object in the fields' order.
struct Set<'a>(&'a [String], &'a [String]);

impl Serialize for Set<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(self.0.len()))?;
        for (f, v) in self.0.iter().zip(self.1) {
            m.serialize_entry(f, v)?;
        }
        m.end()
    }
}

fn opt(v: Option<f64>) -> String {
    v.map_or("-".to_string(), |t| format!("{t:.1}"))
}

fn print_table(rows: &[Summary], with_start: bool, swept: &Swept) -> anyhow::Result<()> {
    let start_col = if with_start {
        format!("{:>14}", "start (m)")
    } else {
        String::new()
    };
    // The preset column fits the longest name (at least 14 wide, as before); each swept field
    // gets a column as wide as its name or its widest value.
    let w = rows
        .iter()
        .map(|r| swept.label(&r.preset).0.len())
        .max()
        .unwrap_or(0)
        .max(14);
    let widths: Vec<usize> = swept
        .fields
        .iter()
        .enumerate()
        .map(|(i, f)| {
            rows.iter()
                .filter_map(|r| swept.label(&r.preset).1.get(i).map(String::len))
                .chain([f.len()])
                .max()
                .unwrap_or(0)
        })
        .collect();
    let cells = |values: &[String]| -> String {
        widths
            .iter()
            .enumerate()
            .map(|(i, &cw)| format!("{:<cw$} ", values.get(i).map_or("", String::as_str)))
            .collect()
    };
    outln!(
        "{:<w$} {}{:<9}{} {:>9} {:>8} {:>15} {:>8} {:>8} {:>8} {:>6}",
        "preset",
        cells(&swept.fields),
        "navigator",
        start_col,
        "episodes",
        "success",
        "95% interval",
        "mean s",
        "median s",
        "std s",
        "wrong"
    )?;
    for r in rows {
        let (base, values) = swept.label(&r.preset);
        let start = if with_start {
            format!("{:>14}", format!("({}, {})", r.start_x, r.start_y))
        } else {
            String::new()
        };
        outln!(
            "{:<w$} {}{:<9}{} {:>9} {:>7.0}% {:>15} {:>8} {:>8} {:>8} {:>6}",
            base,
            cells(values),
            r.navigator,
            start,
            r.episodes,
            100.0 * r.success_rate,
            format!(
                "{:.0}-{:.0}%",
                100.0 * r.success_ci_low,
                100.0 * r.success_ci_high
            ),
            opt(r.mean_time_s),
            opt(r.median_time_s),
            opt(r.std_time_s),
            r.wrong_declarations
        )?;
    }
    Ok(())
}
