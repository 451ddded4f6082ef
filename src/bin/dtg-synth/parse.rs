//! Parsing of the command line: the clap definition of `args.rs`, with the library's
//! spec-key reference as the epilogue of `--help`, and a mistyped subcommand told apart
//! from a spec path (the top level takes a positional SPEC, so clap alone would read
//! `dtg-synth verfy x.yaml` as the spec `verfy` followed by a stray word).
use crate::args::{Cli, TOP_LEVEL_VALUE_OPTIONS};
use clap::{CommandFactory, FromArgMatches};
use std::ffi::OsString;

/// The whole command, as `--help`, the completions and the parser see it.
pub(crate) fn command() -> clap::Command {
    Cli::command().after_long_help(dtg_synth::spec::template::keys_help())
}

/// The first top-level word that is neither an option nor an option's value: the SPEC or
/// a subcommand name.
fn first_word(args: &[OsString]) -> Option<&OsString> {
    let mut it = args.iter().skip(1);
    while let Some(a) = it.next() {
        let s = a.to_string_lossy();
        if s == "--" {
            return it.next();
        }
        if TOP_LEVEL_VALUE_OPTIONS.contains(&s.as_ref()) {
            it.next();
        } else if !(s.starts_with('-') && s.len() > 1) {
            return Some(a);
        }
    }
    None
}

/// Whether `word` can only have been meant as a subcommand: not one of their names, not
/// an existing path, and without what paths of YAML files have ('.', '/', '\').
fn meant_as_subcommand(cmd: &clap::Command, word: &OsString) -> bool {
    let s = word.to_string_lossy();
    let known = s == "help"
        || cmd
            .get_subcommands()
            .any(|c| c.get_name() == s || c.get_all_aliases().any(|a| a == s));
    !known && !s.is_empty() && !s.contains(['.', '/', '\\']) && !std::path::Path::new(word).exists()
}

/// Parse the process's arguments. A first word that can only be a mistyped subcommand is
/// parsed against the subcommands alone, so that clap reports it as an unrecognized
/// subcommand with its own suggestion of the nearest name ("tip: a similar subcommand
/// exists: 'verify'"); `dtg-synth specs/mg4.yaml` is a spec as before.
pub(crate) fn parse() -> Result<Cli, clap::Error> {
    parse_from(std::env::args_os().collect())
}

fn parse_from(args: Vec<OsString>) -> Result<Cli, clap::Error> {
    let mut cmd = command();
    if let Some(word) = first_word(&args) {
        if meant_as_subcommand(&cmd, word) {
            // The top-level options stay, so that `--out DIR verfy` is the same error.
            let subcommands_only = clap::Command::new("dtg-synth")
                .args(
                    cmd.get_arguments()
                        .filter(|a| a.get_id() != "spec" && a.get_long().is_some())
                        .cloned(),
                )
                .subcommands(cmd.get_subcommands().cloned())
                .subcommand_required(true);
            subcommands_only.try_get_matches_from(&args)?;
        }
    }
    let m = cmd.try_get_matches_from_mut(&args)?;
    Cli::from_arg_matches(&m).map_err(|e| e.format(&mut cmd))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(s: &[&str]) -> Vec<OsString> {
        std::iter::once("dtg-synth")
            .chain(s.iter().copied())
            .map(OsString::from)
            .collect()
    }

    #[test]
    fn first_word_skips_options_and_their_values() {
        assert_eq!(
            first_word(&args(&["--out", "d", "verfy"])),
            Some(&"verfy".into())
        );
        assert_eq!(
            first_word(&args(&["--json", "x.yaml"])),
            Some(&"x.yaml".into())
        );
        assert_eq!(first_word(&args(&["--", "-odd"])), Some(&"-odd".into()));
        assert_eq!(first_word(&args(&["--json"])), None);
    }

    #[test]
    fn a_typo_is_an_unknown_subcommand_with_a_suggestion() {
        let e = parse_from(args(&["verfy", "x.yaml"])).unwrap_err();
        assert_eq!(e.kind(), clap::error::ErrorKind::InvalidSubcommand);
        assert!(e.to_string().contains("'verify'"), "{e}");
        // A path is a spec, even when it does not exist (the synthesis says so).
        let c = parse_from(args(&["no/such.yaml"])).unwrap();
        assert_eq!(c.spec, Some("no/such.yaml".into()));
        assert!(c.command.is_none());
        let e = parse_from(args(&["--out", "d", "verfy"])).unwrap_err();
        assert!(e.to_string().contains("'verify'"), "{e}");
        let c = parse_from(args(&["init", "--gyro", "GVK-3"])).unwrap();
        assert!(c.command.is_some());
    }
}
