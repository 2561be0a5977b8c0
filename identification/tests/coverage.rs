//! The coverage of the reported standard errors (`tests/coverage_suite/mod.rs`): a fast subset here,
//! the full suite of 200 logs against the table in the crate's README (about a minute).

#[path = "coverage_suite/mod.rs"]
mod coverage;

/// The first eight logs of the suite give the table recorded here: a change in what the
/// identification reports on them (an estimate, a standard error, a warning) moves a count.
/// Their own figures are too few to judge coverage; the full suite is for that.
#[test]
fn the_first_logs_of_the_suite_give_their_recorded_table() {
    let (rows, failed) = coverage::table(0..8);
    let logs = rows[0].logs;
    assert_eq!(logs + failed, 8);
    for (name, row) in coverage::PARAMETERS.iter().zip(&rows) {
        assert_eq!(row.logs, logs, "{name}");
        assert!(row.within_2 <= row.within_3 && row.within_3 <= row.unflagged(), "{name}");
    }
    let table: Vec<String> = coverage::render(&rows, failed);
    let expected = EXPECTED.lines().map(str::to_owned).collect::<Vec<_>>();
    assert_eq!(table, expected, "the subset's table moved:\n{}", table.join("\n"));
}

/// The subset's table (seeds 0 to 7).
const EXPECTED: &str = "\
| parameter | logs | flagged | within 2 se | within 3 se |
| --- | ---: | ---: | ---: | ---: |
| `mass` | 7 | 0 | 71.4 % | 85.7 % |
| `coulomb_positive` | 7 | 0 | 71.4 % | 100.0 % |
| `coulomb_negative` | 7 | 0 | 71.4 % | 100.0 % |
| `viscous_positive` | 7 | 2 | 80.0 % | 100.0 % |
| `viscous_negative` | 7 | 1 | 83.3 % | 100.0 % |
| `breakaway_positive` | 7 | 7 | - | - |
| `breakaway_negative` | 7 | 7 | - | - |
| `stribeck_velocity` | 7 | 5 | 0.0 % | 0.0 % |
| `exponent` | 7 | 7 | - | - |

Logs refused (too little fast sliding, or a recording error): 1.";

/// The full suite is the table in the README (the block marked with the example's command).
/// About a minute of the test run on two cores: the README's numbers are worth it.
#[test]
fn the_readme_table_is_the_full_suite() {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md"))
        .expect("the README");
    let marker =
        "<!-- output of: cargo run --release -p stiction-identification --example coverage -->";
    assert!(readme.contains(marker), "no block marked `{marker}`");
    let (rows, failed) = coverage::table(0..200);
    let table = coverage::render(&rows, failed);
    let block: Vec<String> = readme
        .lines()
        .skip_while(|l| *l != marker)
        .skip(1)
        .take(table.len())
        .map(str::to_owned)
        .collect();
    assert_eq!(block, table, "refresh the README:\n{}", table.join("\n"));
}
