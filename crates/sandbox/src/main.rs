//! The `kinetica-sandbox` binary: parses the command line, then runs a command or opens the app.

use std::io::Write;
use std::process::ExitCode;

fn main() -> ExitCode {
    let mut stdout = std::io::stdout().lock();
    let result =
        kinetica_sandbox::run(std::env::args_os(), &mut stdout).and_then(|action| match action {
            kinetica_sandbox::Action::Done => Ok(()),
            kinetica_sandbox::Action::OpenApp(options) => {
                drop(stdout);
                kinetica_sandbox::app::open(options)
            }
        });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            // `eprintln!` panics (exit 101) when stderr is closed or a full pipe; the exit
            // code still tells the caller what happened, so a lost message is ignored.
            let _ = writeln!(std::io::stderr(), "kinetica-sandbox: {e}");
            ExitCode::from(e.code)
        }
    }
}
