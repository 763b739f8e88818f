//! Placeholder until the ANFIS engine lands (issue 2).

/// Arguments (to be defined with the ANFIS engine).
#[derive(clap::Args)]
pub struct Args {}

pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("not implemented yet: the simulator is being built")
}

pub fn default_episode() -> anyhow::Result<()> {
    anyhow::bail!("not implemented yet")
}
