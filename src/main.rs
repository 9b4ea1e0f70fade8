//! `coresim`: command-line entry point. Parses arguments and hands over to `coresim::cli`.

use clap::Parser;

fn main() -> std::process::ExitCode {
    coresim::cli::process::prepare();
    let cli = coresim::cli::Cli::parse();
    match coresim::cli::run(cli) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("error: {}", coresim::cli::error_chain(&err));
            match err.downcast_ref::<coresim::runtime::Interrupted>() {
                Some(i) => std::process::ExitCode::from(i.exit_status()),
                None => std::process::ExitCode::FAILURE,
            }
        }
    }
}
