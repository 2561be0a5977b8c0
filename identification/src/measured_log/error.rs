//! Everything that can be wrong with a measured log, each naming where.

use core::fmt;

/// A fault in a measured log: each names the line of the CSV file (line 1 is the header, the
/// first data row line 2) and the column where there is one. A log built in memory
/// ([`MeasuredLog::new`](super::MeasuredLog::new)) names the line its row would have in the file
/// [`write_csv`](super::MeasuredLog::write_csv) writes: row `k` (from 0) is line `k + 2`.
#[derive(Debug, Clone, PartialEq)]
pub enum LogError {
    /// The file could not be opened or read.
    Io {
        /// What kind of failure.
        kind: std::io::ErrorKind,
        /// The reader's message (with the path, for a file).
        message: String,
    },
    /// The file has no header line: it is empty.
    Empty,
    /// A required column is not in the header (line 1).
    MissingColumn {
        /// The column's name.
        column: &'static str,
    },
    /// A column of the log is named twice in the header (line 1), so which one holds it is
    /// ambiguous.
    DuplicateColumn {
        /// The column's name.
        column: &'static str,
    },
    /// A row with another number of cells than the header.
    Ragged {
        /// The row's line.
        line: u64,
        /// The header's number of cells.
        expected: usize,
        /// The row's.
        found: usize,
    },
    /// A cell that is not a number (an empty cell included).
    NotNumeric {
        /// The cell's line.
        line: u64,
        /// The cell's column.
        column: &'static str,
        /// The cell as written (lossily decoded if it is not UTF-8).
        cell: String,
    },
    /// A cell that is NaN or infinite.
    NotFinite {
        /// The cell's line.
        line: u64,
        /// The cell's column.
        column: &'static str,
    },
    /// A time (column `time_s`) not later than the row before.
    NotIncreasing {
        /// The row's line.
        line: u64,
        /// The row's time, s.
        time: f64,
        /// The previous row's, s.
        previous: f64,
    },
    /// A time step (column `time_s`, from the row before to this one) more than
    /// [`MAX_SPACING_DEVIATION`](super::MAX_SPACING_DEVIATION) off the median step: a gap
    /// (dropped samples) when longer, a doubled or jittered sample when shorter.
    IrregularSpacing {
        /// The row's line.
        line: u64,
        /// Its step from the row before, s.
        spacing: f64,
        /// The median step of the log, s.
        median: f64,
    },
    /// The median time step (column `time_s`) is no valid sample period, as
    /// [`Period`](stiction_core::Period) checks one: infinite (times spanning more than the
    /// float range), or so short that its rate `1 / step` overflows (`5e-324` s).
    InvalidPeriod {
        /// The median step, s.
        median: f64,
        /// What is wrong with it.
        kind: stiction_core::ErrorKind,
    },
    /// Fewer data rows than the caller needs (or than the two that give a sample period).
    TooFewRows {
        /// The rows in the log.
        rows: usize,
        /// The rows needed.
        minimum: usize,
    },
    /// A column of a log built in memory with another length than `time_s`.
    ColumnLength {
        /// The column's name.
        column: &'static str,
        /// Its length.
        length: usize,
        /// The length of `time_s`.
        expected: usize,
    },
}

impl fmt::Display for LogError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Io { message, .. } => write!(f, "cannot read the log: {message}"),
            Self::Empty => f.write_str("the log is empty: no header line"),
            Self::MissingColumn { column } => {
                write!(f, "line 1: the header has no column `{column}`")
            }
            Self::DuplicateColumn { column } => {
                write!(f, "line 1: the header names column `{column}` twice")
            }
            Self::Ragged { line, expected, found } => {
                write!(f, "line {line}: {found} cells, the header has {expected}")
            }
            Self::NotNumeric { line, column, cell } => {
                write!(f, "line {line}, column `{column}`: `{cell}` is not a number")
            }
            Self::NotFinite { line, column } => {
                write!(f, "line {line}, column `{column}`: not finite")
            }
            Self::NotIncreasing { line, time, previous } => write!(
                f,
                "line {line}, column `time_s`: {time} s is not later than the row before ({previous} s)"
            ),
            Self::IrregularSpacing { line, spacing, median } => write!(
                f,
                "line {line}, column `time_s`: a step of {spacing} s from the row before is more \
                 than {} % off the median step {median} s (a gap or an irregular sample)",
                super::MAX_SPACING_DEVIATION * 100.0
            ),
            Self::InvalidPeriod { median, kind } => write!(
                f,
                "column `time_s`: the median step of {median:e} s is no sample period: it {kind}"
            ),
            Self::TooFewRows { rows, minimum } => {
                write!(f, "the log has {rows} data rows, fewer than the {minimum} needed")
            }
            Self::ColumnLength { column, length, expected } => {
                write!(f, "column `{column}` has {length} rows, column `time_s` has {expected}")
            }
        }
    }
}

impl std::error::Error for LogError {}

impl From<std::io::Error> for LogError {
    fn from(e: std::io::Error) -> Self {
        Self::Io { kind: e.kind(), message: e.to_string() }
    }
}
