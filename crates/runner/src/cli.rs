//! The command line: `runner JOB.toml [--threads N] [--out DIR] [--quiet]
//! [--no-plots]` runs a job, `runner check JOB.toml` validates it and prints it
//! resolved. Exit codes: 0 all branches completed, 1 a branch failed (the others
//! still ran) or the files could not be written, 2 a bad job or bad usage
//! (nothing written).

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

use crate::progress::Mode;
use crate::run::{self, Options};
use crate::tasks;
use crate::{compare, golden, job};

/// Batch bifurcation continuation of the Ravve-Gottlieb-Yarnitzky traveling
/// joint: equilibrium and periodic branches, regions I-VI, stability maps.
#[derive(Debug, Parser)]
#[command(
    name = "runner",
    version,
    args_conflicts_with_subcommands = true,
    after_help = "Exit codes: 0 every branch completed; 1 a branch failed (the others \
                  still ran, see manifest.json) or files could not be written; 2 a bad job \
                  or bad usage (nothing written)."
)]
pub struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    /// The job file (TOML; see jobs/README.md).
    job: Option<PathBuf>,
    /// Worker threads (default: one per core).
    #[arg(long, value_parser = clap::value_parser!(u16).range(1..))]
    threads: Option<u16>,
    /// Output folder (default: results/<job name>).
    #[arg(long)]
    out: Option<PathBuf>,
    /// No progress output.
    #[arg(long)]
    quiet: bool,
    /// No figures (PNG, SVG), only the tables.
    #[arg(long)]
    no_plots: bool,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Validate a job file and print the job with every default filled in.
    Check {
        /// The job file.
        job: PathBuf,
    },
    /// Print the golden quantities of a result folder (Hopf points, folds, regions,
    /// map cell counts, kinds of forced motion) as a golden file for `compare`.
    Golden {
        /// The result folder.
        dir: PathBuf,
        /// Write the golden file here instead of standard output.
        #[arg(short = 'o', long = "output")]
        output: Option<PathBuf>,
    },
    /// Compare a result folder with a golden file or another result folder; exit 0
    /// when every quantity agrees, 1 when one moved, appeared or vanished, 2 on bad input.
    Compare {
        /// The new result folder.
        dir: PathBuf,
        /// The golden file (from `runner golden`) or a result folder.
        golden: PathBuf,
        /// Tolerance: X for every quantity, or NAME=X for one (e.g. fold=1e-3);
        /// repeatable. Default: the golden file's, from the job's own accuracy.
        #[arg(long)]
        tolerance: Vec<String>,
    },
}

const BAD_JOB: u8 = 2;

/// Parses the arguments and runs; returns the exit code.
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    match (cli.command, cli.job) {
        (Some(Command::Check { job }), _) => check(&job),
        (Some(Command::Golden { dir, output }), _) => golden::main(&dir, output.as_deref()),
        (
            Some(Command::Compare {
                dir,
                golden,
                tolerance,
            }),
            _,
        ) => compare::main(&dir, &golden, &tolerance),
        (None, Some(path)) => {
            let options = Options {
                threads: cli.threads.map(usize::from),
                out: cli.out,
                progress: if cli.quiet { Mode::Quiet } else { Mode::Auto },
                plots: !cli.no_plots,
            };
            execute(&path, &options)
        }
        (None, None) => {
            eprintln!("error: no job file given (try `runner --help`)");
            ExitCode::from(BAD_JOB)
        }
    }
}

fn check(path: &std::path::Path) -> ExitCode {
    let job = match job::load(path) {
        Ok(job) => job,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(BAD_JOB);
        }
    };
    match toml::to_string(&job) {
        Ok(text) => {
            print!("{text}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: cannot print the resolved job: {e}");
            ExitCode::FAILURE
        }
    }
}

fn execute(path: &std::path::Path, options: &Options) -> ExitCode {
    let job = match job::load(path) {
        Ok(job) => job,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(BAD_JOB);
        }
    };
    if let Err(why) = tasks::preflight(&job, &tasks::tasks(&job)) {
        eprintln!("error: {}: {why}", path.display());
        return ExitCode::from(BAD_JOB);
    }
    match run::run(&job, path, options) {
        Ok(summary) if summary.failures.is_empty() => {
            if options.progress != Mode::Quiet {
                eprintln!("wrote {}", summary.out.display());
            }
            ExitCode::SUCCESS
        }
        Ok(summary) => {
            for (task, f) in &summary.failures {
                eprintln!("failed: task {task}, {}: {}", f.stage, f.message);
            }
            eprintln!(
                "wrote {} ({} failure(s); see manifest.json)",
                summary.out.display(),
                summary.failures.len()
            );
            ExitCode::FAILURE
        }
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
