//! Running the built examples from a test: each is built once in the test binary's own profile
//! and target folder, and each run is killed after [`TIME_LIMIT`] (a failure).

#![allow(dead_code)] // Each test binary uses part of this.

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::sync::OnceLock;
use std::time::Duration;

/// Longest a single run may take. The slowest run here simulates under a second of the circle
/// in the dev profile; the limit only turns a hang into a failure.
pub const TIME_LIMIT: Duration = Duration::from_secs(30);

/// How often a running example is checked for having finished.
const POLL: Duration = Duration::from_millis(10);

/// The folder holding the built examples: `<target>/<profile>/examples`, next to the `deps`
/// folder this test runs from.
pub fn examples_folder() -> &'static Path {
    static FOLDER: OnceLock<PathBuf> = OnceLock::new();
    FOLDER.get_or_init(|| {
        let exe = std::env::current_exe().expect("the test's own path");
        let profile_folder = exe.parent().and_then(Path::parent).expect("<target>/<profile>/deps");
        let target = profile_folder.parent().expect("<target>/<profile>");
        let profile = match profile_folder.file_name().and_then(|n| n.to_str()) {
            Some("debug") | None => "dev",
            Some(other) => other,
        };
        let status = Command::new(env!("CARGO"))
            .args(["build", "--quiet", "--examples", "--profile", profile, "--target-dir"])
            .arg(target)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .status()
            .expect("cargo runs");
        assert!(status.success(), "building the examples failed");
        profile_folder.join("examples")
    })
}

/// What one run did.
pub struct Outcome {
    /// Its exit status.
    pub status: ExitStatus,
    /// Everything it wrote to stdout.
    pub stdout: String,
    /// Everything it wrote to stderr.
    pub stderr: String,
}

/// Runs `example` with `args`, killing it after [`TIME_LIMIT`] (a failure). With
/// `close_stdout`, its stdout is a pipe that is closed at once (like `| head` that is done).
pub fn run_with(example: &str, args: &[&str], close_stdout: bool) -> Outcome {
    run_limited(example, args, close_stdout, TIME_LIMIT)
}

/// [`run_with`] killing the run after `limit` instead of [`TIME_LIMIT`].
pub fn run_limited(example: &str, args: &[&str], close_stdout: bool, limit: Duration) -> Outcome {
    let mut child = Command::new(examples_folder().join(example))
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("{example} starts: {e}"));
    let stdout = child.stdout.take().expect("piped");
    let stdout = if close_stdout {
        drop(stdout);
        None
    } else {
        Some(reader(stdout))
    };
    let stderr = reader(child.stderr.take().expect("piped"));
    let status = wait(&mut child, example, args, limit);
    Outcome {
        status,
        stdout: stdout.map(|r| r.join().expect("reader")).unwrap_or_default(),
        stderr: stderr.join().expect("reader"),
    }
}

/// Runs `example` with `args` (see [`run_with`]).
pub fn run(example: &str, args: &[&str]) -> Outcome {
    run_with(example, args, false)
}

/// Reads a pipe to its end on a thread, so that a full pipe cannot block the child.
fn reader(mut pipe: impl Read + Send + 'static) -> std::thread::JoinHandle<String> {
    std::thread::spawn(move || {
        let mut text = String::new();
        let _ = pipe.read_to_string(&mut text);
        text
    })
}

/// Waits for `child`, polling every [`POLL`]; kills it and fails once `limit` has passed in
/// polls (no clock is read: the limit only turns a hang into a failure).
fn wait(child: &mut Child, example: &str, args: &[&str], limit: Duration) -> ExitStatus {
    let polls = limit.as_millis() / POLL.as_millis();
    for _ in 0..polls {
        if let Some(status) = child.try_wait().expect("wait") {
            return status;
        }
        std::thread::sleep(POLL);
    }
    let _ = child.kill();
    let _ = child.wait();
    panic!("{example} {args:?} did not finish within {limit:?}");
}

/// A scratch folder for `name`, unique to this test process: `<temp>/stiction-tests-<pid>/name`,
/// created if missing. The first call of a process removes the folders of earlier test processes
/// that are no longer running (their runs wrote tens of megabytes of figures and logs), so the
/// temporary folder holds at most the runs in progress.
pub fn scratch(name: &str) -> PathBuf {
    static ROOT: OnceLock<PathBuf> = OnceLock::new();
    let root = ROOT.get_or_init(|| {
        remove_stale_scratch();
        std::env::temp_dir().join(format!("{SCRATCH_PREFIX}{}", std::process::id()))
    });
    let folder = root.join(name);
    std::fs::create_dir_all(&folder).expect("scratch folder");
    folder
}

const SCRATCH_PREFIX: &str = "stiction-tests-";

/// Removes the scratch folders of test processes that have ended (Linux: no `/proc/<pid>`;
/// elsewhere nothing is known to have ended, so nothing is removed).
fn remove_stale_scratch() {
    let Ok(entries) = std::fs::read_dir(std::env::temp_dir()) else { return };
    for entry in entries.flatten() {
        let name = entry.file_name();
        let Some(pid) = name.to_str().and_then(|n| n.strip_prefix(SCRATCH_PREFIX)) else {
            continue;
        };
        let ended = Path::new("/proc/self").exists() && !Path::new("/proc").join(pid).exists();
        if ended {
            let _ = std::fs::remove_dir_all(entry.path());
        }
    }
}
