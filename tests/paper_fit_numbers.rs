//! The README's fit of the paper's four circle numbers is what the code gives: the fit itself
//! takes minutes, so its block (marked `<!-- the fit's output: cargo run --release --example
//! paper_fit ... -->`) is not re-run; instead every best set it reports is run again with
//! `paper_fit --evaluate` and must print the README's two rows of that model, line for line (the
//! fit prints its sets rounded and run again at the rounded values, so they reproduce exactly).
//!
//! When a change moves a number, this fails and names the model; refresh the README by running
//! the command the marker names.

mod common;

const MARKER: &str = "<!-- the fit's output: cargo run --release --example paper_fit";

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

/// The fenced block after the marker.
fn fit_block(readme: &str) -> Vec<String> {
    let lines: Vec<&str> = readme.lines().collect();
    let start = lines.iter().position(|l| l.starts_with(MARKER)).expect("the README's fit block");
    assert!(lines[start + 1].starts_with("```"), "a fenced block after the marker");
    lines[start + 2..].iter().take_while(|l| !l.starts_with("```")).map(|l| l.to_string()).collect()
}

/// The rows of the table whose header starts with `header`: the lines after it up to a blank.
fn rows<'a>(block: &'a [String], header: &str) -> Vec<&'a str> {
    let start = block.iter().position(|l| l.starts_with(header)).expect("the table's header");
    block[start + 1..].iter().take_while(|l| !l.trim().is_empty()).map(String::as_str).collect()
}

#[test]
fn every_best_set_in_the_readme_gives_its_printed_residuals() {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md"))
        .expect("the README");
    let block = fit_block(&readme);
    let sets = rows(&block, "model      f_bw Hz");
    let results = rows(&block, "model            PID max mm");
    // Every friction model the plants crate has.
    assert_eq!(sets.len(), 6, "{block:?}");
    assert_eq!(results.len(), sets.len(), "{block:?}");
    for (set, result) in sets.iter().zip(&results) {
        let cells: Vec<&str> = set.split_whitespace().collect();
        let (model, values) = cells.split_first().expect("a model");
        assert_eq!(values.len(), COLUMNS.len(), "{set}");
        let mut args = vec!["--evaluate", "--friction", model];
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
}
