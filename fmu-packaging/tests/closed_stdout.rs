//! `fmu-packaging --help | head`: a reader that goes away is not an error of the tool.

use std::process::{Command, Stdio};

#[test]
fn help_into_a_closed_pipe_exits_cleanly() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_fmu-packaging"))
        .arg("--help")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the tool starts");
    // Close the read end before the tool has written: its write then fails with EPIPE.
    drop(child.stdout.take());
    let output = child.wait_with_output().expect("the tool ends");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        output.status.success(),
        "exit {:?}, stderr: {stderr}",
        output.status
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
}
