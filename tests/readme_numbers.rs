//! The README's tables of results are what the examples print: every block the README marks with
//! `<!-- output of: cargo run --release --example NAME [ARGS] -->` must appear, line for line and
//! in order, in the output of that example run with those arguments (here in the test profile:
//! the simulations are IEEE arithmetic without fast-math, so the numbers are the release build's).
//!
//! When a change moves a number, this fails and names the block; refresh the README by running the
//! command it names.

mod common;

const MARKER: &str = "<!-- output of: cargo run --release --example ";

/// One marked block: the example, its arguments, and the lines it must print.
struct Block {
    example: String,
    args: Vec<String>,
    lines: Vec<String>,
}

/// Every marked block of the README: the fenced block after the marker, or the Markdown table
/// (the run of lines starting with `|`).
fn marked_blocks(readme: &str) -> Vec<Block> {
    let lines: Vec<&str> = readme.lines().collect();
    let mut blocks = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        let Some(command) = line.strip_prefix(MARKER).and_then(|r| r.strip_suffix(" -->")) else {
            continue;
        };
        let mut words = command.split_whitespace().map(str::to_owned);
        let example = words.next().expect("the marker names an example");
        let args: Vec<String> = words.filter(|w| w != "--").collect();
        let rest = &lines[i + 1..];
        let body: Vec<String> = if rest.first().is_some_and(|l| l.starts_with("```")) {
            rest[1..].iter().take_while(|l| !l.starts_with("```")).map(|l| l.to_string()).collect()
        } else {
            rest.iter().take_while(|l| l.starts_with('|')).map(|l| l.to_string()).collect()
        };
        assert!(!body.is_empty(), "the block after `{line}` is empty");
        blocks.push(Block { example, args, lines: body });
    }
    blocks
}

#[test]
fn every_table_of_results_in_the_readme_is_what_its_example_prints() {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md"))
        .expect("the README");
    let blocks = marked_blocks(&readme);
    // The circle's table, the sensitivity study, the comparison's design line and its table.
    assert!(blocks.len() >= 4, "only {} marked blocks", blocks.len());
    for block in blocks {
        let out = common::scratch(&format!("readme-{}", block.example));
        let mut args: Vec<&str> = block.args.iter().map(String::as_str).collect();
        let out_arg = out.to_string_lossy().into_owned();
        args.extend(["--out", &out_arg]);
        let run = common::run(&block.example, &args);
        assert!(run.status.success(), "{} {args:?} failed: {}", block.example, run.stderr);
        let printed: Vec<&str> = run.stdout.lines().collect();
        let found = printed.windows(block.lines.len()).any(|w| w == block.lines.as_slice());
        assert!(
            found,
            "the README's block for `{} {}` is stale: run it and paste what it prints.\n\
             README:\n{}\nprinted:\n{}",
            block.example,
            block.args.join(" "),
            block.lines.join("\n"),
            run.stdout
        );
        let _ = std::fs::remove_dir_all(out);
    }
}
