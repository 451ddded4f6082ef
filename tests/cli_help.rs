//! The command line's help, usage errors and completions, through the binary: every
//! subcommand in the top-level help on one line, the help without arguments (exit 1),
//! clap's suggestion for a mistyped subcommand while a path is still a spec, the spec-key
//! reference of `--help`, a design file given as a spec (and a spec given to `verify`,
//! `report`, `compare`) named as such, and completion scripts for every shell.

use dtg_synth::spec::Requirement;
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_dtg-synth");
const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// Every subcommand (the expectation, written out by hand).
const SUBCOMMANDS: [&str; 16] = [
    "verify",
    "catalog",
    "index",
    "sweep",
    "min-rate",
    "report",
    "compare",
    "bench",
    "export",
    "bench-sim",
    "bench-record",
    "calibrate",
    "calibration-study",
    "paper",
    "init",
    "completions",
];

fn bin(args: &[&str]) -> Output {
    Command::new(BIN)
        .args(args)
        .current_dir(ROOT)
        .output()
        .unwrap()
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// The lines of the `Commands:` section of a help text.
fn command_lines(help: &str) -> Vec<String> {
    help.lines()
        .skip_while(|l| *l != "Commands:")
        .skip(1)
        .take_while(|l| !l.is_empty())
        .map(str::to_string)
        .collect()
}

#[test]
fn top_level_help_lists_every_subcommand_on_one_line() {
    for flag in ["-h", "--help"] {
        let o = bin(&[flag]);
        assert_eq!(o.status.code(), Some(0));
        let lines = command_lines(&text(&o.stdout));
        // One line per subcommand (and clap's `help`), each "  name  summary".
        assert_eq!(lines.len(), SUBCOMMANDS.len() + 1, "{flag}: {lines:#?}");
        for (line, name) in lines.iter().zip(SUBCOMMANDS.iter().chain(["help"].iter())) {
            let words: Vec<&str> = line.split_whitespace().collect();
            assert_eq!(words[0], *name, "{flag}: {line}");
            assert!(words.len() > 3, "{flag}: no summary: {line}");
        }
    }
}

#[test]
fn no_arguments_print_the_help_on_stderr_and_exit_1() {
    let o = bin(&[]);
    assert_eq!(o.status.code(), Some(1));
    let e = text(&o.stderr);
    let lines = command_lines(&e);
    for name in SUBCOMMANDS {
        assert!(
            lines
                .iter()
                .any(|l| l.split_whitespace().next() == Some(name)),
            "{name}: {e}"
        );
    }
}

#[test]
fn a_mistyped_subcommand_gets_a_suggestion_and_a_path_is_a_spec() {
    for (typo, meant) in [("verfy", "verify"), ("compar", "compare"), ("int", "init")] {
        let o = bin(&[typo, "x.yaml"]);
        assert_eq!(o.status.code(), Some(1), "{typo}");
        let e = text(&o.stderr);
        assert!(
            e.contains(&format!("unrecognized subcommand '{typo}'")),
            "{e}"
        );
        assert!(
            e.contains(&format!("similar subcommand exists: '{meant}'")),
            "{e}"
        );
    }
    // A word far from every subcommand: unrecognized, no suggestion, exit 1.
    let o = bin(&["frobnicate"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains("unrecognized subcommand 'frobnicate'"));
    // A path that does not exist is a spec, and the synthesis says the file is missing.
    let o = bin(&["no/such/spec.yaml"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains("no/such/spec.yaml: file not found"));
    // A real spec still synthesizes (into a temporary folder).
    let dir = tempfile::tempdir().unwrap();
    let o = bin(&[
        "specs/mg4_classic.yaml",
        "--out",
        dir.path().to_str().unwrap(),
    ]);
    assert!(
        matches!(o.status.code(), Some(0 | 2)),
        "{}",
        text(&o.stderr)
    );
    assert!(dir.path().join("design.yaml").is_file());
    // Usage errors exit 1 (clap's own code, 2, means "not met" here).
    let o = bin(&["verify"]);
    assert_eq!(o.status.code(), Some(1));
}

#[test]
fn long_help_documents_every_spec_key_with_its_unit() {
    let h = text(&bin(&["--help"]).stdout);
    let reference = h
        .split("Spec keys")
        .nth(1)
        .unwrap_or_else(|| panic!("no key reference:\n{h}"));
    for r in Requirement::STATED {
        let line = reference
            .lines()
            .find(|l| l.split_whitespace().next() == Some(r.key()))
            .unwrap_or_else(|| panic!("{r} not documented"));
        let unit = if r.unit().is_empty() {
            "no unit"
        } else {
            r.unit()
        };
        assert!(line.contains(&format!(", {unit}, in [")), "{line}");
        assert!(line.contains(r.kind().as_str()), "{line}");
    }
    for key in [
        "cross_error_at_hz",
        "cross_error_band_hz",
        "search.K",
        "objective",
        "compensator",
        "tolerances",
        "dtg-synth init",
    ] {
        assert!(reference.contains(key), "{key}");
    }
    // The defaults the parser applies (hand values).
    assert!(reference.contains("frequency of cross_error_pct (default 20)"));
    assert!(reference.contains("(default min_cross_error)"));
}

#[test]
fn a_design_given_as_a_spec_and_a_spec_given_as_a_design_name_the_command() {
    let design = "results/mg4/design.yaml";
    let o = bin(&[design]);
    assert_eq!(o.status.code(), Some(1));
    let e = text(&o.stderr);
    assert!(e.contains("this is a design file"), "{e}");
    assert!(
        e.contains(&format!("use `dtg-synth verify {design}`")),
        "{e}"
    );
    for args in [
        vec!["verify", "specs/mg4.yaml"],
        vec!["report", "specs/mg4.yaml"],
        vec!["compare", design, "specs/mg4.yaml"],
    ] {
        let o = bin(&args);
        assert_eq!(o.status.code(), Some(1), "{args:?}");
        let e = text(&o.stderr);
        assert!(
            e.contains("specs/mg4.yaml: not a design file (no top-level `loop:`)")
                && e.contains("run `dtg-synth specs/mg4.yaml`"),
            "{args:?}: {e}"
        );
    }
}

#[test]
fn completions_for_every_shell_name_every_subcommand() {
    for shell in ["bash", "zsh", "fish", "powershell", "elvish"] {
        let o = bin(&["completions", shell]);
        assert_eq!(o.status.code(), Some(0), "{shell}");
        let s = text(&o.stdout);
        for name in SUBCOMMANDS {
            assert!(s.contains(name), "{shell}: {name}");
        }
        // The options too (fish writes them as `-l gyro`).
        assert!(s.contains("json") && s.contains("gyro"), "{shell}");
    }
    let o = bin(&["completions", "tcsh"]);
    assert_eq!(o.status.code(), Some(1));
}

#[test]
fn a_spec_or_a_design_given_to_sweep_names_the_command() {
    for (file, says) in [
        ("specs/mg4.yaml", "run `dtg-synth specs/mg4.yaml`"),
        (
            "results/mg4/design.yaml",
            "use `dtg-synth verify results/mg4/design.yaml`",
        ),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let o = bin(&["sweep", file, "--out", dir.path().to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(1), "{file}");
        let e = text(&o.stderr);
        assert!(e.contains("unknown key") && e.contains(says), "{file}: {e}");
    }
}
