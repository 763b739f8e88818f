//! A single-node Slurm for tests: the one already running, or one of our own (munged,
//! slurmctld and slurmd with a config and state in a temporary folder, stopped on drop).

use std::io::Read;
use std::os::unix::fs::PermissionsExt;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

const DAEMONS: [&str; 5] = ["sbatch", "scontrol", "slurmctld", "slurmd", "munged"];

fn found(program: &str) -> bool {
    [
        "/usr/bin",
        "/usr/sbin",
        "/usr/local/bin",
        "/usr/local/sbin",
        "/bin",
        "/sbin",
    ]
    .iter()
    .map(|d| Path::new(d).join(program))
    .chain(std::env::var_os("PATH").into_iter().flat_map(|p| {
        std::env::split_paths(&p)
            .map(|d| d.join(program))
            .collect::<Vec<_>>()
    }))
    .any(|p| p.is_file())
}

fn missing() -> Vec<&'static str> {
    DAEMONS.into_iter().filter(|p| !found(p)).collect()
}

/// Ok when Slurm's and munge's programs are installed, installing Debian's slurm-wlm and
/// munge first when they are not and this is root with apt-get; else why not.
pub fn install_if_missing() -> Result<(), String> {
    if missing().is_empty() {
        return Ok(());
    }
    let root = Command::new("id")
        .arg("-u")
        .output()
        .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).trim() == "0");
    if !root || !found("apt-get") {
        return Err(format!(
            "{} not installed, and installing slurm-wlm and munge needs root and apt-get",
            missing().join(", ")
        ));
    }
    let apt = |args: &[&str]| {
        Command::new("apt-get")
            .args(args)
            .env("DEBIAN_FRONTEND", "noninteractive")
            .output()
    };
    let install = [
        "install",
        "-y",
        "-qq",
        "--no-install-recommends",
        "slurm-wlm",
        "munge",
    ];
    let first = apt(&install);
    if first.as_ref().map_or(true, |o| !o.status.success()) {
        let _ = apt(&["update", "-qq"]);
        let second = apt(&install).map_err(|e| format!("apt-get: {e}"))?;
        if !second.status.success() {
            return Err(format!(
                "slurm-wlm and munge could not be installed: {}",
                String::from_utf8_lossy(&second.stderr).trim()
            ));
        }
    }
    match missing().as_slice() {
        [] => Ok(()),
        left => Err(format!(
            "{} still missing after installing",
            left.join(", ")
        )),
    }
}

/// A Slurm to submit to.
pub struct Slurm {
    /// Our own config, or `None` for the system's.
    conf: Option<PathBuf>,
    /// Daemons we started, in start order.
    daemons: Vec<(&'static str, Child)>,
    dir: PathBuf,
}

fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0")
        .and_then(|l| l.local_addr())
        .map(|a| a.port())
        .expect("a free port")
}

fn wait_for(what: &str, secs: u64, mut done: impl FnMut() -> bool) -> Result<(), String> {
    let start = Instant::now();
    while !done() {
        if start.elapsed() > Duration::from_secs(secs) {
            return Err(format!("{what}: not after {secs} s"));
        }
        std::thread::sleep(Duration::from_millis(200));
    }
    Ok(())
}

impl Slurm {
    /// The running Slurm if `scontrol ping` finds one, else our own in `dir`.
    pub fn start_or_use(dir: &Path) -> Result<Self, String> {
        let running = Command::new("scontrol")
            .arg("ping")
            .output()
            .is_ok_and(|o| o.status.success() && String::from_utf8_lossy(&o.stdout).contains("UP"));
        if running {
            eprintln!("cluster_slurm: using the Slurm already running");
            return Ok(Self {
                conf: None,
                daemons: Vec::new(),
                dir: dir.to_path_buf(),
            });
        }
        let mut s = Self {
            conf: Some(dir.join("slurm.conf")),
            daemons: Vec::new(),
            dir: dir.to_path_buf(),
        };
        s.start_own().map_err(|e| format!("{e}\n{}", s.logs()))?;
        Ok(s)
    }

    fn spawn(&mut self, name: &'static str, cmd: &mut Command) -> Result<(), String> {
        let log = std::fs::File::create(self.dir.join(format!("{name}.out")))
            .map_err(|e| e.to_string())?;
        let child = cmd
            .stdout(log.try_clone().map_err(|e| e.to_string())?)
            .stderr(log)
            .spawn()
            .map_err(|e| format!("{name}: {e}"))?;
        self.daemons.push((name, child));
        Ok(())
    }

    fn start_own(&mut self) -> Result<(), String> {
        let d = self.dir.clone();
        let p = |name: &str| d.join(name).display().to_string();
        // munge: our own key and socket.
        let mut key = vec![0u8; 1024];
        std::fs::File::open("/dev/urandom")
            .and_then(|mut f| f.read_exact(&mut key))
            .map_err(|e| format!("/dev/urandom: {e}"))?;
        std::fs::write(d.join("munge.key"), &key).map_err(|e| e.to_string())?;
        std::fs::set_permissions(d.join("munge.key"), std::fs::Permissions::from_mode(0o600))
            .map_err(|e| e.to_string())?;
        let socket = d.join("munge.socket");
        self.spawn(
            "munged",
            Command::new("munged").args([
                "--foreground",
                "--force",
                &format!("--key-file={}", p("munge.key")),
                &format!("--socket={}", socket.display()),
                &format!("--pid-file={}", p("munged.pid")),
                &format!("--log-file={}", p("munged.log")),
                &format!("--seed-file={}", p("munged.seed")),
            ]),
        )?;
        wait_for("munged's socket", 20, || socket.exists())?;
        let host = Command::new("hostname")
            .arg("-s")
            .output()
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
            .map_err(|e| format!("hostname: {e}"))?;
        let cpus = std::thread::available_parallelism().map_or(1, |n| n.get());
        for sub in ["state", "spool"] {
            std::fs::create_dir_all(d.join(sub)).map_err(|e| e.to_string())?;
        }
        let conf = format!(
            "ClusterName=anfistest\n\
             SlurmctldHost={host}(127.0.0.1)\n\
             SlurmctldPort={ctld}\n\
             SlurmdPort={slurmd}\n\
             SlurmUser={user}\n\
             SlurmdUser={user}\n\
             AuthType=auth/munge\n\
             AuthInfo=socket={socket}\n\
             CredType=cred/munge\n\
             StateSaveLocation={state}\n\
             SlurmdSpoolDir={spool}\n\
             SlurmctldPidFile={ctld_pid}\n\
             SlurmdPidFile={slurmd_pid}\n\
             SlurmctldLogFile={ctld_log}\n\
             SlurmdLogFile={slurmd_log}\n\
             ProctrackType=proctrack/linuxproc\n\
             TaskPlugin=task/none\n\
             MpiDefault=none\n\
             JobAcctGatherType=jobacct_gather/none\n\
             AccountingStorageType=accounting_storage/none\n\
             SchedulerType=sched/builtin\n\
             SchedulerParameters=sched_interval=2\n\
             SelectType=select/cons_tres\n\
             SelectTypeParameters=CR_Core\n\
             ReturnToService=2\n\
             MinJobAge=600\n\
             NodeName={host} NodeAddr=127.0.0.1 CPUs={cpus} State=UNKNOWN\n\
             PartitionName=anfistest Nodes={host} Default=YES MaxTime=INFINITE State=UP\n",
            ctld = free_port(),
            slurmd = free_port(),
            user = std::env::var("USER").unwrap_or_else(|_| "root".into()),
            socket = socket.display(),
            state = p("state"),
            spool = p("spool"),
            ctld_pid = p("slurmctld.pid"),
            slurmd_pid = p("slurmd.pid"),
            ctld_log = p("slurmctld.log"),
            slurmd_log = p("slurmd.log"),
        );
        let conf_path = d.join("slurm.conf");
        std::fs::write(&conf_path, conf).map_err(|e| e.to_string())?;
        let conf_arg = conf_path.display().to_string();
        self.spawn(
            "slurmctld",
            Command::new("slurmctld").args(["-D", "-f", &conf_arg]),
        )?;
        wait_for("slurmctld answering scontrol ping", 60, || {
            self.command("scontrol")
                .arg("ping")
                .output()
                .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).contains("UP"))
        })?;
        self.spawn(
            "slurmd",
            Command::new("slurmd").args(["-D", "-f", &conf_arg, "-N", &host]),
        )?;
        wait_for("the node idle in sinfo", 90, || {
            self.command("sinfo")
                .args(["-h", "-o", "%T"])
                .output()
                .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).trim() == "idle")
        })
    }

    /// A Slurm client command for this cluster.
    pub fn command(&self, program: &str) -> Command {
        let mut c = Command::new(program);
        if let Some(conf) = &self.conf {
            c.env("SLURM_CONF", conf);
        }
        c
    }

    /// Submits `sbatch --parsable OPTIONS... ARGS...` from the repository's root, with
    /// ANFIS_OSL naming the binary under test; returns the job id.
    pub fn sbatch(&self, options: &[String], args: &[String]) -> String {
        let out = self
            .command("sbatch")
            .arg("--parsable")
            .args(options)
            .args(args)
            .env("ANFIS_OSL", env!("CARGO_BIN_EXE_anfis-osl"))
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .stdin(Stdio::null())
            .output()
            .expect("sbatch runs");
        assert!(
            out.status.success(),
            "sbatch {options:?}: {}\n{}",
            String::from_utf8_lossy(&out.stderr),
            self.logs()
        );
        let id = String::from_utf8_lossy(&out.stdout).trim().to_string();
        id.split(';').next().unwrap_or_default().to_string()
    }

    /// Waits for `job` to complete; a failure (or its dependency's) shows the logs.
    pub fn wait(&self, job: &str, logs: &Path) {
        let start = Instant::now();
        loop {
            let out = self
                .command("scontrol")
                .args(["show", "job", "-o", job])
                .output()
                .expect("scontrol runs");
            let text = String::from_utf8_lossy(&out.stdout).to_string();
            let field = |name: &str| {
                text.split_whitespace()
                    .find_map(|w| w.strip_prefix(name))
                    .unwrap_or("")
                    .to_string()
            };
            let (state, reason) = (field("JobState="), field("Reason="));
            match state.as_str() {
                "COMPLETED" => return,
                "FAILED" | "CANCELLED" | "TIMEOUT" | "NODE_FAIL" | "OUT_OF_MEMORY" => {}
                _ if reason != "DependencyNeverSatisfied"
                    && start.elapsed() < Duration::from_secs(300) =>
                {
                    std::thread::sleep(Duration::from_millis(500));
                    continue;
                }
                _ => {}
            }
            panic!(
                "job {job}: {state} ({reason})\n{}\n{}",
                job_logs(logs),
                self.logs()
            );
        }
    }

    /// The tails of our daemons' logs.
    fn logs(&self) -> String {
        [
            "munged.log",
            "slurmctld.log",
            "slurmd.log",
            "slurmctld.out",
            "slurmd.out",
        ]
        .iter()
        .filter_map(|f| {
            let text = std::fs::read_to_string(self.dir.join(f)).ok()?;
            let tail: Vec<&str> = text.lines().rev().take(15).collect();
            let tail: Vec<&str> = tail.into_iter().rev().collect();
            Some(format!("--- {f}\n{}", tail.join("\n")))
        })
        .collect::<Vec<_>>()
        .join("\n")
    }
}

/// Every job output file in `dir`.
fn job_logs(dir: &Path) -> String {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return String::new();
    };
    let mut files: Vec<PathBuf> = entries
        .flatten()
        .map(|e| e.path())
        .filter(|p| {
            p.file_name()
                .is_some_and(|n| n.to_string_lossy().starts_with("slurm-"))
        })
        .collect();
    files.sort();
    files
        .iter()
        .map(|f| {
            let text = std::fs::read_to_string(f).unwrap_or_default();
            format!("--- {}\n{text}", f.display())
        })
        .collect::<Vec<_>>()
        .join("\n")
}

impl Drop for Slurm {
    /// Stops our daemons, last started first: SIGTERM, then SIGKILL after 10 s.
    fn drop(&mut self) {
        while let Some((name, mut child)) = self.daemons.pop() {
            let _ = Command::new("kill")
                .args(["-TERM", &child.id().to_string()])
                .status();
            let start = Instant::now();
            while child.try_wait().ok().flatten().is_none() {
                if start.elapsed() > Duration::from_secs(10) {
                    eprintln!("{name} did not stop on SIGTERM: killed");
                    let _ = child.kill();
                    let _ = child.wait();
                    break;
                }
                std::thread::sleep(Duration::from_millis(100));
            }
        }
    }
}
