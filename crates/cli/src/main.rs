//! `smclab`: run the paper's scenarios from the command line, reproduce Table 2, export traces.
//!
//! Exit codes: 0 success, 2 bad input (unknown key, bad value, invalid scenario, missing,
//! oversized or malformed file, bad arguments), 1 failure to write output.

mod args;
mod fail;
mod lesson;
mod lists;
mod output;
mod pool;
mod read;
mod run;
mod scenario;
mod sweep;
mod table;
mod table2;
mod theory;
mod tune;

use args::{Cli, Command, LessonCommand};
use clap::{CommandFactory, Parser};
use fail::{escape_controls, Fail};
use std::process::ExitCode;

/// Where `scripts/serve.sh` serves the tuner.
pub(crate) const BASE_URL: &str = "http://127.0.0.1:8080/";

fn main() -> ExitCode {
    let result = output::check_stdout_open()
        .and_then(|()| parse())
        .and_then(dispatch)
        .and_then(|text| output::write_stdout(&text));
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            eprint!("{}", f.report());
            ExitCode::from(f.code)
        }
    }
}

/// The command line, or what `--help`/`--version` print, or a clap usage error (exit 2, the
/// argument named, control characters escaped).
fn parse() -> Result<Cli, Fail> {
    Cli::try_parse().or_else(|e| {
        use clap::error::ErrorKind::*;
        match e.kind() {
            DisplayHelp | DisplayVersion | DisplayHelpOnMissingArgumentOrSubcommand => {
                output::write_stdout(&e.to_string())?;
                std::process::exit(0)
            }
            _ => {
                eprint!("{}", escape_controls_keep_lines(&e.to_string()));
                std::process::exit(2)
            }
        }
    })
}

fn escape_controls_keep_lines(s: &str) -> String {
    s.split_inclusive('\n')
        .map(|l| {
            let (body, nl) = l.strip_suffix('\n').map_or((l, ""), |b| (b, "\n"));
            escape_controls(body) + nl
        })
        .collect()
}

fn dispatch(cli: Cli) -> Result<String, Fail> {
    match cli.command {
        None => Ok(Cli::command().render_help().to_string()),
        Some(Command::Run(a)) => run::cmd_run(&a),
        Some(Command::Link(a)) => {
            let scn = scenario::scenario(&a)?;
            Ok(format!("{}\n", smclab_core::share::link(BASE_URL, &scn)))
        }
        Some(Command::Table2 { json }) => table2::cmd_table2(json),
        Some(Command::Presets) => Ok(lists::cmd_presets()),
        Some(Command::Params) => Ok(lists::cmd_params()),
        Some(Command::Sweep(a)) => sweep::cmd_sweep(&a),
        Some(Command::Tune(a)) => tune::cmd_tune(&a),
        Some(Command::Lesson(LessonCommand::List)) => Ok(lesson::cmd_list()),
        Some(Command::Lesson(LessonCommand::Check { name })) => lesson::cmd_check(name.as_deref()),
        Some(Command::Theory(a)) => theory::cmd_theory(&a),
    }
}
