//! The command line: errors are one line on stderr and a non-zero exit.

use std::process::Command;

fn pack(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_pack"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap()
}

#[test]
fn unknown_selection_fails_with_one_line() {
    let out = pack(&[
        "--skip-build",
        "--only",
        "NoSuchFmu",
        "--dist",
        "target/pack-cli-test",
    ]);
    assert!(!out.status.success());
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(err.starts_with("pack: error: --only NoSuchFmu"), "{err}");
    assert!(out.stdout.is_empty());
}

#[test]
fn unknown_option_is_refused() {
    let out = pack(&["--no-such-option"]);
    assert!(!out.status.success());
}
