//! Helpers shared by the subcommands: loading presets and parameter sweeps, checking what a
//! sweep costs, reporting field errors.

use std::path::{Path, PathBuf};

use anfis_osl::base::{Checked, FieldErrors};
use anfis_osl::experiment::cluster::grid::{Axis, Grid, MAX_GRID_PRESETS};
use anfis_osl::experiment::cluster::sweep_file::load_sweep_file;
use anfis_osl::experiment::{MAX_RUN_EPISODES, checked_product};
use anfis_osl::experiment::{Preset, Shard};
use anfis_osl::sim::Point2;

/// The preset used when none is named.
pub const DEFAULT_PRESET: &str = "presets/default.ron";

/// Reads and checks a preset file.
pub fn load_preset(path: &Path) -> anyhow::Result<Checked<Preset>> {
    Ok(Preset::load(path)?)
}

/// Checks every output before any work: its folder takes a file, and it is none of the
/// inputs nor another output (`train --out d.csv --data d.csv`, `--log` over the model).
pub fn check_outputs(outputs: &[&Path], inputs: &[&Path]) -> anyhow::Result<()> {
    for (k, out) in outputs.iter().enumerate() {
        let others: Vec<&Path> = inputs.iter().chain(outputs[..k].iter()).copied().collect();
        anfis_osl::base::check_output(out, &others)?;
    }
    Ok(())
}

/// `preset` with `--plume-movie PATH` applied, if given.
pub fn with_plume_movie(
    preset: Checked<Preset>,
    movie: Option<&Path>,
) -> anyhow::Result<Checked<Preset>> {
    match movie {
        None => Ok(preset),
        Some(path) => preset
            .with_plume_movie(path)
            .map_err(|e| field_errors("--plume-movie", e)),
    }
}

/// Turns field errors into one error; `context` says whose fields they are.
pub fn field_errors(context: &str, errs: FieldErrors) -> anyhow::Error {
    anyhow::anyhow!(errs.with_context(context))
}

/// Parses `X,Y` (m), for clap: [`anfis_osl::sim::geom::parse_point`].
pub fn parse_point(s: &str) -> Result<Point2<f64>, String> {
    anfis_osl::sim::geom::parse_point(s).map_err(|e| e.to_string())
}

/// The presets with `--source` applied (each preset crossed with every source) and, with
/// `--random-layout`, the default random layout on every preset that has none.
pub fn place_sources(
    presets: Vec<(String, Checked<Preset>)>,
    sources: &[Point2<f64>],
    random_layout: bool,
) -> anyhow::Result<Vec<(String, Checked<Preset>)>> {
    use anfis_osl::experiment::{with_random_layouts, with_sources};
    anyhow::ensure!(
        sources.is_empty() || !random_layout,
        "--source and --random-layout exclude each other: a random layout draws the source"
    );
    let placed = if random_layout {
        with_random_layouts(presets)
    } else {
        with_sources(presets, sources)
    };
    placed.map_err(|(name, e)| field_errors(&name, e))
}

/// Loads `--model` if given, shared so every command reports a bad model the same way: a
/// model whose inputs the ANFIS navigator cannot build is refused, the file and the input
/// named.
pub fn load_model_arg(
    path: Option<&Path>,
) -> anyhow::Result<Option<std::sync::Arc<anfis_osl::anfis::Model>>> {
    let Some(p) = path else { return Ok(None) };
    let model = anfis_osl::anfis::load_model(p)?;
    anfis_osl::nav::check_model(&model)
        .map_err(|e| anyhow::anyhow!("{}: cannot drive the robot: {e}", p.display()))?;
    Ok(Some(std::sync::Arc::new(model)))
}

/// Parses `--inputs NAME,NAME,...`: a model input row by names (docs/navigators.md).
pub fn parse_inputs(s: &str) -> Result<anfis_osl::nav::InputRow, String> {
    let names: Vec<&str> = s.split(',').map(str::trim).collect();
    anfis_osl::nav::InputRow::from_names(&names).map_err(|e| e.to_string())
}

/// Presets named by their file stems for reports, or by their paths as given where two
/// stems are the same (`a/x.ron` and `b/x.ron` are two presets, not one `x`); the same file
/// given twice is refused (its searches would be counted twice).
pub fn load_named_presets(paths: &[PathBuf]) -> anyhow::Result<Vec<(String, Checked<Preset>)>> {
    use std::collections::HashMap;
    use std::os::unix::fs::MetadataExt;
    let stem = |p: &PathBuf| {
        p.file_stem().map_or_else(
            || p.display().to_string(),
            |s| s.to_string_lossy().into_owned(),
        )
    };
    let mut stems: HashMap<String, usize> = HashMap::new();
    let mut files: HashMap<(u64, u64), &PathBuf> = HashMap::new();
    for p in paths {
        *stems.entry(stem(p)).or_default() += 1;
        // A file that cannot be read is reported by its load below.
        if let Ok(m) = std::fs::metadata(p)
            && let Some(first) = files.insert((m.dev(), m.ino()), p)
        {
            anyhow::bail!(
                "{} and {}: the same preset given twice (its searches would be counted twice)",
                first.display(),
                p.display()
            );
        }
    }
    paths
        .iter()
        .map(|path| {
            let name = if stems.get(&stem(path)).is_some_and(|&n| n > 1) {
                path.display().to_string()
            } else {
                stem(path)
            };
            Ok((name, load_preset(path)?))
        })
        .collect()
}

/// Runs `job` on a pool of `threads` workers (all cores when `None`) with a progress bar of
/// `total` `unit`s on stderr; `job` gets the tick to call per finished unit.
pub fn with_progress<T>(
    total: usize,
    unit: &str,
    threads: Option<usize>,
    job: impl FnOnce(&(dyn Fn() + Sync)) -> T + Send,
) -> anyhow::Result<T>
where
    T: Send,
{
    use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
    let bar = ProgressBar::with_draw_target(Some(total as u64), ProgressDrawTarget::stderr());
    bar.set_style(ProgressStyle::with_template(&format!(
        "{{bar:40}} {{pos}}/{{len}} {unit}, {{elapsed}} elapsed, eta {{eta}}"
    ))?);
    let threads =
        anfis_osl::base::check_threads(threads).map_err(|e| anyhow::anyhow!("--threads {e}"))?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()?;
    let out = pool.install(|| job(&|| bar.inc(1)));
    bar.finish_and_clear();
    Ok(out)
}

/// The presets of a sweep: files, and a grid of swept fields over them.
#[derive(clap::Args)]
pub struct PresetArgs {
    /// Scenario preset (RON); repeat for several.
    #[arg(long = "preset", value_name = "FILE.ron")]
    pub presets: Vec<PathBuf>,
    /// Sweep a preset field over values: every combination of every --set over every preset
    /// runs, named by its values (`--set noise.zeta=1,3,5 --set wind.u0.0=0.5,1`; values are
    /// RON; docs/cluster.md).
    #[arg(long = "set", value_name = "FIELD=V1,V2,...")]
    pub set: Vec<String>,
    /// A sweep file (RON): base presets and fields to sweep, added to --preset and --set.
    #[arg(long = "sweep", value_name = "SWEEP.ron")]
    pub sweep: Option<PathBuf>,
    /// Source position X,Y (m) instead of the preset's; repeat for several (each preset is
    /// run with each source, named `PRESET source (X, Y)`).
    #[arg(long = "source", value_parser = parse_point, allow_hyphen_values = true)]
    pub sources: Vec<Point2<f64>>,
    /// Draw source and start per seed from the default random layout region
    /// (docs/navigators.md, "Source placement") on presets without a `layout` section.
    #[arg(long)]
    pub random_layout: bool,
    /// A recorded plume (a Zarr dataset or a .npy movie with its sidecar) the sensor reads
    /// instead of the simulator's, in every preset (docs/recorded-plumes.md).
    #[arg(long, value_name = "MOVIE")]
    pub plume_movie: Option<PathBuf>,
}

/// Presets ready for a sweep, with the names a parameter sweep gives them.
pub struct SweptPresets {
    /// (name, preset) in the sweep's order.
    pub presets: Vec<(String, Checked<Preset>)>,
    /// The swept fields (empty without a parameter sweep).
    pub fields: Vec<String>,
    /// Each preset's base name and swept values (`None` without a parameter sweep).
    pub labels: Option<Vec<(String, Vec<String>)>>,
}

impl PresetArgs {
    /// The files given (presets, the sweep file and the presets it lists): what an output
    /// must not overwrite. A sweep file that cannot be read lists none here; loading it says
    /// why.
    pub fn files(&self) -> Vec<PathBuf> {
        let listed = self
            .sweep
            .as_deref()
            .and_then(|f| load_sweep_file(f).ok())
            .map(|(listed, _)| listed.into_iter().map(|(path, _)| path));
        self.presets
            .iter()
            .chain(self.sweep.as_ref())
            .cloned()
            .chain(listed.into_iter().flatten())
            .collect()
    }

    /// Loads the presets and expands the grid (its size checked first).
    pub fn load(&self) -> anyhow::Result<SweptPresets> {
        let mut paths = Vec::new();
        let mut grid = Grid::default();
        if let Some(file) = &self.sweep {
            let (from_file, file_grid) = load_sweep_file(file)?;
            // A preset the sweep file lists that cannot be read is named with its line.
            for (path, line) in &from_file {
                anfis_osl::base::read::check_readable(
                    path,
                    Some(anfis_osl::base::read::MAX_SMALL_FILE),
                )
                .map_err(|e| {
                    anyhow::anyhow!(
                        "{}:{line}: preset {}: {e}",
                        anfis_osl::base::text::path(file),
                        anfis_osl::base::text::path(path)
                    )
                })?;
            }
            paths.extend(from_file.into_iter().map(|(path, _)| path));
            grid = file_grid;
        }
        paths.extend(self.presets.iter().cloned());
        anyhow::ensure!(
            !paths.is_empty(),
            "no preset: give --preset FILE.ron or --sweep"
        );
        for arg in &self.set {
            grid.push(Axis::parse(arg)?)?;
        }
        // Counted before any preset is placed or expanded: 2,000 presets x 2,000 sources
        // would build gigabytes before the grid's own count refused them.
        let mut factors = vec![
            (paths.len(), "presets (--preset, --sweep)".to_string()),
            (self.sources.len().max(1), "--source".to_string()),
        ];
        factors.extend(
            grid.axes
                .iter()
                .map(|a| (a.values.len(), format!("values of {} (--set)", a.field))),
        );
        let named: Vec<(usize, &str)> = factors.iter().map(|(n, w)| (*n, w.as_str())).collect();
        checked_product(&named, MAX_GRID_PRESETS)?;
        let loaded = load_named_presets(&paths)?
            .into_iter()
            .map(|(n, p)| Ok((n, with_plume_movie(p, self.plume_movie.as_deref())?)))
            .collect::<anyhow::Result<Vec<_>>>()?;
        let bases = place_sources(loaded, &self.sources, self.random_layout)?;
        let fields = grid.fields();
        let expanded = grid.expand(&bases)?;
        let labels = (!fields.is_empty()).then(|| {
            expanded
                .iter()
                .map(|p| (p.base.clone(), p.values.clone()))
                .collect()
        });
        Ok(SweptPresets {
            presets: expanded.into_iter().map(|p| (p.name, p.preset)).collect(),
            fields,
            labels,
        })
    }
}

/// The seeds `first ..= first + count - 1`, refused when they overflow or exceed what a run
/// holds; `flags` names the two options. Nothing is allocated yet.
pub fn seed_range(
    first: u64,
    count: u64,
    flags: (&str, &str),
) -> anyhow::Result<std::ops::RangeInclusive<u64>> {
    let (first_flag, count_flag) = flags;
    anyhow::ensure!(count >= 1, "{count_flag} must be at least 1");
    anyhow::ensure!(
        count <= MAX_RUN_EPISODES as u64,
        "{count_flag} {count}: at most {MAX_RUN_EPISODES} seeds in a sweep"
    );
    let last = first.checked_add(count - 1).ok_or_else(|| {
        anyhow::anyhow!("{first_flag} {first} with {count_flag} {count} runs past the largest seed")
    })?;
    Ok(first..=last)
}

/// The counts of a sweep's lists, each with the flags that gave it.
pub struct SweepCounts<'a> {
    pub presets: (usize, &'a str),
    pub navigators: (usize, &'a str),
    pub starts: (usize, &'a str),
    pub seeds: (usize, &'a str),
}

/// Checks a sweep's size before it is built: the product of the counts must fit in a count,
/// and the episodes `shard` runs in what one run can hold. Errors name the flags.
pub fn check_sweep_size(c: &SweepCounts<'_>, shard: Shard) -> anyhow::Result<()> {
    let counts = [c.presets, c.navigators, c.starts, c.seeds];
    let total = checked_product(&counts, usize::MAX)?;
    let pairs = c.presets.0 * c.seeds.0;
    let mine = shard.pairs_of(pairs) * c.navigators.0 * c.starts.0;
    if mine > MAX_RUN_EPISODES {
        let named: Vec<String> = counts.iter().map(|(n, f)| format!("{n} {f}")).collect();
        let share = if shard.is_whole() {
            String::new()
        } else {
            format!(", {mine} of them in shard {shard}")
        };
        anyhow::bail!(
            "{} = {total} episodes{share}: more than one run holds ({MAX_RUN_EPISODES}); split \
             the sweep with --shard K/N (N at least {})",
            named.join(" x "),
            total.div_ceil(MAX_RUN_EPISODES)
        );
    }
    Ok(())
}
