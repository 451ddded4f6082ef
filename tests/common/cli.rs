//! Running the binary from integration tests: the program, its output, paths as text.

use std::path::Path;
use std::process::{Command, Output};

/// The dtg-synth binary of this build.
pub const BIN: &str = env!("CARGO_BIN_EXE_dtg-synth");

/// The MG-4 catalog loop (the paper's Table 1) as the smallest design file.
pub const MG4_DESIGN: &str = "\
name: d
gyro: MG-4
loop: {K: 0.312, T1: 0.015, T2: 0.001}
";

/// `dtg-synth ARGS` in the test's working directory.
pub fn run(args: &[&str]) -> Output {
    Command::new(BIN)
        .args(args)
        .output()
        .expect("run dtg-synth")
}

/// A path as an argument (the tests' temporary paths are UTF-8).
pub fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// `dtg-synth export DESIGN --to FORMAT --out OUT`.
pub fn export_to(design: &Path, format: &str, out: &Path) -> Output {
    run(&["export", s(design), "--to", format, "--out", s(out)])
}
