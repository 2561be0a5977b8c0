//! The README's fit of the paper's four circle numbers is what the code gives: the fit itself
//! takes minutes, so its block (marked `<!-- the fit's output: cargo run --release --example
//! paper_fit ... -->`) is not re-run; instead every best set it reports is run again with
//! `paper_fit --evaluate` and must print the README's two rows of that model, line for line (the
//! fit prints its sets rounded and run again at the rounded values, so they reproduce exactly).
//!
//! The second block (marked `<!-- the fit's output on drives: ...`) is the fit on the real drive
//! and on each of its elements alone (`--drive`): its rows, with their drive column, are run
//! again the same way, on their drive.
//!
//! When a change moves a number, this fails and names the model; refresh the README by running
//! the command the marker names.

mod common;

const MARKER: &str = "<!-- the fit's output: cargo run --release --example paper_fit";

/// The second block's marker: the fit on drives.
const DRIVES_MARKER: &str = "<!-- the fit's output on drives: cargo run --release --example";

/// The options of the parameter table's columns after the model, in order.
const COLUMNS: [&str; 7] = [
    "--bandwidth-hz",
    "--coulomb",
    "--stiction-ratio",
    "--stribeck-velocity-mm-s",
    "--viscous",
    "--velocity-filter-ms",
    "--resolution-um",
];

/// The fenced block after `marker`.
fn fit_block(readme: &str, marker: &str) -> Vec<String> {
    let lines: Vec<&str> = readme.lines().collect();
    let start = lines.iter().position(|l| l.starts_with(marker)).expect("the README's fit block");
    assert!(lines[start + 1].starts_with("```"), "a fenced block after the marker");
    lines[start + 2..].iter().take_while(|l| !l.starts_with("```")).map(|l| l.to_string()).collect()
}

/// The rows of the table whose header starts with `header`: the lines after it up to a blank.
fn rows<'a>(block: &'a [String], header: &str) -> Vec<&'a str> {
    let start = block.iter().position(|l| l.starts_with(header)).expect("the table's header");
    block[start + 1..].iter().take_while(|l| !l.trim().is_empty()).map(String::as_str).collect()
}

fn readme() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).expect("the README")
}

/// Runs each set of `block` again with `paper_fit --evaluate` and checks it prints the set's
/// two rows; `drive`: the rows start with a drive column. Returns how many sets it checked.
fn check_block(block: &[String], drive: bool) -> usize {
    let column = if drive { format!("{:<20} ", "drive") } else { String::new() };
    let sets = rows(block, &format!("{column}model      f_bw Hz"));
    let results = rows(block, &format!("{column}model            PID max mm"));
    assert_eq!(results.len(), sets.len(), "{block:?}");
    for (set, result) in sets.iter().zip(&results) {
        let mut cells: Vec<&str> = set.split_whitespace().collect();
        let mut args = vec!["--evaluate"];
        if drive {
            args.extend(["--drive", cells.remove(0)]);
        }
        let (model, values) = cells.split_first().expect("a model");
        assert_eq!(values.len(), COLUMNS.len(), "{set}");
        args.extend(["--friction", model]);
        for (option, value) in COLUMNS.iter().zip(values).filter(|(_, v)| **v != "-") {
            args.extend([*option, *value]);
        }
        let run = common::run("paper_fit", &args);
        assert!(run.status.success(), "{args:?} failed: {}", run.stderr);
        let printed: Vec<&str> = run.stdout.lines().collect();
        for row in [set, result] {
            assert!(
                printed.contains(row),
                "the README's fit of {model} is stale: run the marker's command and paste what \
                 it prints.\nREADME: {row}\nprinted:\n{}",
                run.stdout
            );
        }
    }
    sets.len()
}

#[test]
fn every_best_set_in_the_readme_gives_its_printed_residuals() {
    // Every friction model the plants crate has.
    assert_eq!(check_block(&fit_block(&readme(), MARKER), false), 6);
}

#[test]
fn every_best_set_on_a_drive_gives_its_printed_residuals() {
    // Stribeck and LuGre friction on the real drive and on each of its three elements alone.
    assert_eq!(check_block(&fit_block(&readme(), DRIVES_MARKER), true), 8);
}
