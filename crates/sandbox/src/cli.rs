//! The command line: `kinetica-sandbox [--demo ID]` opens the app, `list` prints the
//! catalog, `render` runs a demo headlessly. [`run`] does the work and returns errors as
//! values, so tests drive it in-process.

use crate::error::CliError;
use crate::headless::{self, RenderJob};
use clap::builder::TypedValueParser;
use clap::{Args, Parser, Subcommand};
use kinetica_render::Backend;
use std::ffi::OsString;
use std::io::Write;
use std::path::PathBuf;

/// Browse and play the demos of *Making Things Move!*, or render them headlessly.
#[derive(Debug, Parser)]
#[command(name = "kinetica-sandbox", version, about)]
pub struct Cli {
    /// What to do; without a command the app opens.
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Open the app on this demo.
    #[arg(long, value_name = "ID")]
    pub demo: Option<String>,
    /// The seed the app starts demos with.
    #[arg(long, value_name = "S", default_value_t = 1)]
    pub seed: u64,
    /// Close the app after this many demo frames (for scripted runs).
    #[arg(long, value_name = "N")]
    pub quit_after_frames: Option<u64>,
    /// Write the stage's window rectangle and input counts to this file (for the smoke test).
    #[arg(long, value_name = "FILE", hide = true)]
    pub smoke_log: Option<PathBuf>,
    /// What draws the stage in the app: `auto` (the GPU backend on a hardware GPU, the CPU
    /// backend on a software rasteriser such as llvmpipe, where it is faster), `gpu` or `cpu`.
    #[arg(long, value_name = "BACKEND", default_value = "auto", value_parser = ["auto", "gpu", "cpu"])]
    pub stage: String,
    /// Start in presentation mode (the stage alone; F11 toggles it).
    #[arg(long)]
    pub presentation: bool,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Print the demos, one per line: id, chapter, name, input kind.
    List {
        /// One tab-separated line per demo: id, chapter, name, input, description, input
        /// hint and, for a variant, the id of its base demo (for scripts such as the
        /// gallery).
        #[arg(long)]
        long: bool,
    },
    /// Run a demo for N frames without a window and write PNG and/or GIF files.
    Render(RenderArgs),
}

/// Options of `render`.
#[derive(Debug, Args)]
pub struct RenderArgs {
    /// The demo id (see `list`).
    pub id: String,
    /// Frames to advance before the image; 0 renders the initial state.
    #[arg(long, value_name = "N", default_value_t = 0)]
    pub frames: u64,
    /// The PNG to write.
    #[arg(long, value_name = "FILE.png")]
    pub out: Option<PathBuf>,
    /// Seed for the demo's random numbers.
    #[arg(long, value_name = "S", default_value_t = 1)]
    pub seed: u64,
    /// An input script replayed into the stage (one `FRAME EVENT ARGS…` per line).
    #[arg(long, value_name = "SCRIPT")]
    pub input: Option<PathBuf>,
    /// The renderer: cpu (tiny-skia) or gpu (wgpu on this machine's adapter; an error when
    /// there is none).
    #[arg(
        long,
        default_value_t = Backend::Cpu,
        value_parser = clap::builder::PossibleValuesParser::new(Backend::ALL.map(Backend::name))
            .try_map(|s| s.parse::<Backend>())
    )]
    pub backend: Backend,
    /// Output pixels per stage pixel.
    #[arg(long, value_name = "K", default_value_t = 1.0)]
    pub scale: f64,
    /// Also write an animated GIF of the run.
    #[arg(long, value_name = "FILE.gif")]
    pub gif: Option<PathBuf>,
    /// Put every K-th frame into the GIF.
    #[arg(long, value_name = "K", default_value_t = 1, requires = "gif")]
    pub every: u64,
    /// Also write the run's sound track (every `Sound.play()` at its time) as a WAV file.
    #[arg(long, value_name = "FILE.wav")]
    pub audio: Option<PathBuf>,
    /// Print the lines the demo traced, before the summary.
    #[arg(long)]
    pub trace: bool,
    /// Set a parameter before the run (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE", value_parser = parse_setting)]
    pub set: Vec<(String, f64)>,
}

/// Parses `NAME=VALUE` with a finite number.
fn parse_setting(s: &str) -> Result<(String, f64), String> {
    let (name, value) =
        s.split_once('=').ok_or_else(|| format!("expected NAME=VALUE, got '{s}'"))?;
    let name = name.trim();
    if name.is_empty() {
        return Err(format!("expected NAME=VALUE, got '{s}'"));
    }
    let v: f64 = value.trim().parse().map_err(|_| format!("'{value}' is not a number"))?;
    if !v.is_finite() {
        return Err(format!("'{value}' is not a finite number"));
    }
    Ok((name.to_string(), v))
}

/// What [`run`] decided the process should do once parsing and headless work are done.
#[derive(Debug)]
pub enum Action {
    /// Nothing left: the command finished (its output already written).
    Done,
    /// Open the app with these settings.
    OpenApp(crate::app::AppOptions),
}

/// Parses `args` (program name first) and runs `list` or `render`, writing normal output to
/// `out`. Opening the app is left to the caller, which gets [`Action::OpenApp`].
///
/// # Errors
/// A [`CliError`] with a one-line message for a bad command line, an unknown demo, an
/// unreadable script or a file that cannot be written.
pub fn run<I, T>(args: I, out: &mut dyn Write) -> Result<Action, CliError>
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => return help_or_error(e, out),
    };
    match cli.command {
        None => {
            if let Some(id) = &cli.demo {
                headless::find_demo(id)?;
            }
            Ok(Action::OpenApp(crate::app::AppOptions {
                demo: cli.demo,
                seed: cli.seed,
                quit_after_frames: cli.quit_after_frames,
                smoke_log: cli.smoke_log,
                settings: crate::app::settings::default_path(),
                presentation: cli.presentation,
                stage: match cli.stage.as_str() {
                    "gpu" => crate::app::StageChoice::Gpu,
                    "cpu" => crate::app::StageChoice::Cpu,
                    _ => crate::app::StageChoice::Auto,
                },
            }))
        }
        Some(Command::List { long }) => {
            list(out, long)?;
            Ok(Action::Done)
        }
        Some(Command::Render(args)) => {
            let print_trace = args.trace;
            let report = headless::render(&job(args)?)?;
            let mut lines = Vec::new();
            if print_trace {
                lines.extend(report.trace.iter().cloned());
            }
            // A listener's error is a demo bug: always shown, whatever --trace says.
            lines.extend(report.errors.iter().map(|e| format!("listener error at {e}")));
            if let Some((path, w, h)) = &report.png {
                lines.push(format!("wrote {} ({w}x{h}, frame {})", path.display(), report.frame));
            }
            if let Some((path, n)) = &report.gif {
                lines.push(format!("wrote {} ({n} frames)", path.display()));
            }
            if let Some((path, n)) = &report.audio {
                lines.push(format!("wrote {} ({n} sound plays)", path.display()));
            }
            for l in lines {
                writeln!(out, "{l}").map_err(|e| CliError::failure(format!("stdout: {e}")))?;
            }
            Ok(Action::Done)
        }
    }
}

/// `--help` and `--version` print and succeed; anything else is a one-line usage error.
fn help_or_error(e: clap::Error, out: &mut dyn Write) -> Result<Action, CliError> {
    use clap::error::ErrorKind;
    match e.kind() {
        ErrorKind::DisplayHelp
        | ErrorKind::DisplayVersion
        | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            write!(out, "{}", e.render()).map_err(|e| CliError::failure(format!("stdout: {e}")))?;
            Ok(Action::Done)
        }
        _ => {
            let text = e.render().to_string();
            // clap's message runs until the usage block; tips inside it are worth keeping.
            let body: Vec<&str> = text
                .lines()
                .take_while(|l| !l.starts_with("Usage:"))
                .map(str::trim)
                .filter(|l| !l.is_empty())
                .collect();
            let body = body.join(" ").replace(" tip: ", "; tip: ");
            let first = body.strip_prefix("error: ").unwrap_or(&body);
            let first = if first.is_empty() { "invalid arguments" } else { first };
            Err(CliError::usage(format!("{first} (see --help)")))
        }
    }
}

/// Builds the render job, reading the input script.
fn job(args: RenderArgs) -> Result<RenderJob, CliError> {
    let mut job = RenderJob {
        id: args.id,
        frames: args.frames,
        out: args.out,
        seed: args.seed,
        input: None,
        backend: args.backend,
        scale: args.scale,
        gif: args.gif,
        every: args.every,
        audio: args.audio,
        params: args.set,
    };
    // Before the script is read, so `--gif script.txt` is refused with the script intact.
    let inputs: Vec<(&str, &std::path::Path)> =
        args.input.iter().map(|p| ("--input", p.as_path())).collect();
    headless::check_outputs(&job, &inputs)?;
    job.input = args.input.as_deref().map(headless::read_script).transpose()?;
    Ok(job)
}

/// Prints the catalog: `id  chapter  name  input`.
fn list(out: &mut dyn Write, long: bool) -> Result<(), CliError> {
    for entry in kinetica_demos::catalog() {
        let i = entry.info;
        let line = if long {
            let base = entry.variant_of.map_or("", |b| b.id);
            let fields = [i.id, &i.chapter.to_string(), i.name, i.input.as_str(), i.description];
            format!("{}\t{}\t{base}", fields.join("\t"), i.input_hint)
        } else {
            format!("{:<28} {:>2}  {:<24} {}", i.id, i.chapter, i.name, i.input)
        };
        writeln!(out, "{line}").map_err(|e| CliError::failure(format!("stdout: {e}")))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn settings_parse() {
        assert_eq!(parse_setting("spring=0.1"), Ok(("spring".to_string(), 0.1)));
        assert_eq!(parse_setting(" k = -2 "), Ok(("k".to_string(), -2.0)));
        assert!(parse_setting("spring").is_err());
        assert!(parse_setting("=3").is_err());
        assert!(parse_setting("k=abc").is_err());
        assert!(parse_setting("k=NaN").is_err());
        assert!(parse_setting("k=inf").is_err());
    }

    #[test]
    fn clap_definition_is_consistent() {
        use clap::CommandFactory;
        Cli::command().debug_assert();
    }
}
