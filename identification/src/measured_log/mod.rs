//! A measured log of one axis: what a drive recorded (time, sensed position, coil current, and
//! where known velocity and friction force), read from and written to CSV.
//!
//! # The format
//!
//! A header row, then one row per sample, comma-separated:
//!
//! | column | unit | |
//! | --- | --- | --- |
//! | `time_s` | s | required; strictly increasing, each step within [`MAX_SPACING_DEVIATION`] of the median step |
//! | `position_m` | m | required: the sensed position |
//! | `current_a` | A | required: the coil current applied |
//! | `velocity_m_s` | m/s | optional: a velocity the drive measured |
//! | `force_n` | N | optional: the friction force on the axis, where known (a simulation's truth; a real axis rarely has it) |
//!
//! The columns may come in any order. Columns with other names are ignored, so that a drive's
//! log with more channels reads as it is (a misspelled optional column is therefore ignored
//! too: [`MeasuredLog::velocity`] and [`MeasuredLog::force`] say whether one was read). Cells
//! may be padded with spaces. Every fault is a [`LogError`] naming the line and the column.
//!
//! [`MeasuredLog::write_csv`] writes the same format with the log's columns in the order above
//! and every number in the shortest form that reads back to the same `f64`, so a log
//! round-trips exactly.
//!
//! ```
//! use stiction_identification::{LogError, MeasuredLog};
//! let csv = "time_s,position_m,current_a\n0,0,0.1\n0.001,1e-6,0.2\n0.002,3e-6,0.2\n";
//! let log = MeasuredLog::read(csv.as_bytes(), 3)?;
//! assert_eq!(log.position(), [0.0, 1e-6, 3e-6]);
//! // A dropped sample is a gap, named by its line and column.
//! let gap = "time_s,position_m,current_a\n0,0,0\n0.001,0,0\n0.002,0,0\n0.004,0,0\n";
//! let error = MeasuredLog::read(gap.as_bytes(), 3).unwrap_err();
//! assert!(matches!(error, LogError::IrregularSpacing { line: 5, .. }));
//! assert!(error.to_string().starts_with("line 5, column `time_s`"));
//! # Ok::<(), LogError>(())
//! ```

mod error;

use std::fs::File;
use std::io::{self, BufReader, BufWriter, Read, Write};
use std::path::Path;

pub use error::LogError;

use stiction_core::Period;

use stiction_simulation::CsvTable;

pub use crate::log::MAX_SPACING_DEVIATION;
use crate::log::{Log, irregular_step, median_step};

/// The columns of a log, as given to [`MeasuredLog::new`]: one value per row in each, the
/// optional ones `None` when not measured.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct LogColumns {
    /// `time_s`: time, s.
    pub time: Vec<f64>,
    /// `position_m`: sensed position, m.
    pub position: Vec<f64>,
    /// `current_a`: coil current, A.
    pub current: Vec<f64>,
    /// `velocity_m_s`: measured velocity, m/s.
    pub velocity: Option<Vec<f64>>,
    /// `force_n`: friction force on the axis, N.
    pub force: Option<Vec<f64>>,
}

impl LogColumns {
    /// Each column that is present, under its CSV name, in the format's order.
    fn present(&self) -> impl Iterator<Item = (&'static str, &[f64])> {
        let required = [(TIME, &self.time), (POSITION, &self.position), (CURRENT, &self.current)];
        let optional = [(VELOCITY, &self.velocity), (FORCE, &self.force)];
        required
            .into_iter()
            .map(|(name, column)| (name, column.as_slice()))
            .chain(optional.into_iter().filter_map(|(name, c)| Some((name, c.as_deref()?))))
    }

    /// Each column of the format, in its order, for filling while reading (`None`: absent).
    fn slots(&mut self) -> [Option<&mut Vec<f64>>; 5] {
        [
            Some(&mut self.time),
            Some(&mut self.position),
            Some(&mut self.current),
            self.velocity.as_mut(),
            self.force.as_mut(),
        ]
    }
}

const TIME: &str = "time_s";
const POSITION: &str = "position_m";
const CURRENT: &str = "current_a";
const VELOCITY: &str = "velocity_m_s";
const FORCE: &str = "force_n";
/// The format's columns, in its order, and whether each is required.
const COLUMNS: [(&str, bool); 5] =
    [(TIME, true), (POSITION, true), (CURRENT, true), (VELOCITY, false), (FORCE, false)];

/// A validated log of one axis: at least two rows, every value finite, times strictly
/// increasing and evenly spaced within [`MAX_SPACING_DEVIATION`], the median step a valid
/// [`Period`] (finite, with a finite rate). See the [module](self) for the CSV format.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredLog {
    columns: LogColumns,
    median_period: f64,
}

impl MeasuredLog {
    /// A log from columns in memory (a simulated recording), validated as a file would be.
    ///
    /// # Errors
    /// A column whose length is not that of `time` ([`LogError::ColumnLength`]), and every
    /// fault of [`read`](Self::read) after parsing, naming the line the row would have in the
    /// written file.
    pub fn new(columns: LogColumns, minimum_rows: usize) -> Result<Self, LogError> {
        let rows = columns.time.len();
        for (column, values) in columns.present() {
            if values.len() != rows {
                return Err(LogError::ColumnLength {
                    column,
                    length: values.len(),
                    expected: rows,
                });
            }
        }
        Self::validated(columns, minimum_rows, |row| row as u64 + 2)
    }

    /// Reads a log in the CSV format of the [module](self) with at least `minimum_rows` data
    /// rows (and never fewer than two).
    ///
    /// # Errors
    /// The first fault, as a [`LogError`] naming its line and column: an unreadable input, an
    /// empty one, a missing or doubled column, a row with another number of cells than the
    /// header, a cell that is not a number or not finite, a time not later than the one before,
    /// too few rows, a median step that is no valid [`Period`], a step more than
    /// [`MAX_SPACING_DEVIATION`] off the median.
    pub fn read(reader: impl Read, minimum_rows: usize) -> Result<Self, LogError> {
        let mut csv = csv::ReaderBuilder::new()
            .trim(csv::Trim::All)
            .flexible(true) // ragged rows are reported here, naming the line
            .from_reader(reader);
        let header = csv.byte_headers().map_err(read_error)?.clone();
        if header.is_empty() {
            return Err(LogError::Empty);
        }
        let indices = column_indices(&header)?;
        let mut columns = LogColumns {
            velocity: indices[3].map(|_| Vec::new()),
            force: indices[4].map(|_| Vec::new()),
            ..LogColumns::default()
        };
        let mut lines = Vec::new();
        for record in csv.byte_records() {
            let record = record.map_err(read_error)?;
            let line = record.position().map_or(0, csv::Position::line);
            if record.len() != header.len() {
                let (expected, found) = (header.len(), record.len());
                return Err(LogError::Ragged { line, expected, found });
            }
            for ((slot, index), (column, _)) in
                columns.slots().into_iter().zip(indices).zip(COLUMNS)
            {
                if let (Some(values), Some(index)) = (slot, index) {
                    values.push(parse(&record[index], line, column)?);
                }
            }
            lines.push(line);
        }
        Self::validated(columns, minimum_rows, |row| lines[row])
    }

    /// Reads the log in the file at `path`; see [`read`](Self::read).
    ///
    /// # Errors
    /// As [`read`](Self::read); a file that cannot be opened is a [`LogError::Io`] naming the
    /// path.
    pub fn from_path(path: impl AsRef<Path>, minimum_rows: usize) -> Result<Self, LogError> {
        let path = path.as_ref();
        let file = File::open(path).map_err(|e| LogError::Io {
            kind: e.kind(),
            message: format!("{}: {e}", path.display()),
        })?;
        Self::read(BufReader::new(file), minimum_rows)
    }

    /// Writes the log in the CSV format of the [module](self): the header, then one row per
    /// sample, with the optional columns only when present.
    ///
    /// # Errors
    /// A failed write.
    pub fn write_csv(&self, out: impl Write) -> io::Result<()> {
        let mut table = CsvTable::new(out, self.columns.present().map(|(name, _)| name))?;
        for row in 0..self.rows() {
            table.numbers(self.columns.present().map(|(_, values)| values[row]))?;
            table.end_row()?;
        }
        table.finish()
    }

    /// Writes the log to the file at `path` (created or truncated); see
    /// [`write_csv`](Self::write_csv).
    ///
    /// # Errors
    /// The file cannot be created or written.
    pub fn write_path(&self, path: impl AsRef<Path>) -> io::Result<()> {
        let mut out = BufWriter::new(File::create(path)?);
        self.write_csv(&mut out)?;
        out.flush()
    }

    /// The number of rows (at least two).
    #[must_use]
    pub fn rows(&self) -> usize {
        self.columns.time.len()
    }

    /// The median time step, s.
    #[must_use]
    pub fn median_period(&self) -> f64 {
        self.median_period
    }

    /// `time_s`, s.
    #[must_use]
    pub fn time(&self) -> &[f64] {
        &self.columns.time
    }

    /// `position_m`, m.
    #[must_use]
    pub fn position(&self) -> &[f64] {
        &self.columns.position
    }

    /// `current_a`, A.
    #[must_use]
    pub fn current(&self) -> &[f64] {
        &self.columns.current
    }

    /// `velocity_m_s`, m/s, if the log has it.
    #[must_use]
    pub fn velocity(&self) -> Option<&[f64]> {
        self.columns.velocity.as_deref()
    }

    /// `force_n`, N, if the log has it.
    #[must_use]
    pub fn force(&self) -> Option<&[f64]> {
        self.columns.force.as_deref()
    }

    /// The log as [`identify`](crate::identify) reads it: time, position, current and the
    /// velocity column if present (a simulated log's velocity is the plant's truth: set it to
    /// `None` to identify from the positions alone, as from a real axis).
    #[must_use]
    pub fn view(&self) -> Log<'_> {
        Log {
            time: &self.columns.time,
            position: &self.columns.position,
            current: &self.columns.current,
            velocity: self.velocity(),
        }
    }

    /// All columns.
    #[must_use]
    pub fn columns(&self) -> &LogColumns {
        &self.columns
    }

    /// The columns, giving the log up.
    #[must_use]
    pub fn into_columns(self) -> LogColumns {
        self.columns
    }

    /// Checks the parsed columns; `line(row)` is the line of row `row` (from 0), for messages.
    fn validated(
        columns: LogColumns,
        minimum_rows: usize,
        line: impl Fn(usize) -> u64,
    ) -> Result<Self, LogError> {
        for (column, values) in columns.present() {
            if let Some(row) = values.iter().position(|v| !v.is_finite()) {
                return Err(LogError::NotFinite { line: line(row), column });
            }
        }
        let time = &columns.time;
        if let Some(row) = (1..time.len()).find(|&k| time[k] <= time[k - 1]) {
            let (time, previous) = (time[row], time[row - 1]);
            return Err(LogError::NotIncreasing { line: line(row), time, previous });
        }
        let minimum = minimum_rows.max(2);
        if time.len() < minimum {
            return Err(LogError::TooFewRows { rows: time.len(), minimum });
        }
        let median = median_step(time);
        // The period everything downstream steps or differentiates by: what `Period` accepts
        // (a log from -1.7e308 s to 1.7e308 s has infinite steps, one of 5e-324 s steps an
        // infinite rate).
        Period::new(median).map_err(|e| LogError::InvalidPeriod { median, kind: e.kind })?;
        if let Some(row) = irregular_step(time, median) {
            let spacing = time[row] - time[row - 1];
            return Err(LogError::IrregularSpacing { line: line(row), spacing, median });
        }
        Ok(Self { columns, median_period: median })
    }
}

/// Where each column of the format is in `header`.
///
/// # Errors
/// A required column missing, or any column of the format named twice.
fn column_indices(header: &csv::ByteRecord) -> Result<[Option<usize>; 5], LogError> {
    let mut indices = [None; 5];
    for (index, name) in header.iter().enumerate() {
        if let Some(k) = COLUMNS.iter().position(|(column, _)| column.as_bytes() == name) {
            if indices[k].replace(index).is_some() {
                return Err(LogError::DuplicateColumn { column: COLUMNS[k].0 });
            }
        }
    }
    for ((column, required), index) in COLUMNS.into_iter().zip(indices) {
        if required && index.is_none() {
            return Err(LogError::MissingColumn { column });
        }
    }
    Ok(indices)
}

/// The finite number in `cell`.
fn parse(cell: &[u8], line: u64, column: &'static str) -> Result<f64, LogError> {
    let not_numeric =
        || LogError::NotNumeric { line, column, cell: String::from_utf8_lossy(cell).into_owned() };
    let value: f64 =
        std::str::from_utf8(cell).ok().and_then(|s| s.parse().ok()).ok_or_else(not_numeric)?;
    if value.is_finite() { Ok(value) } else { Err(LogError::NotFinite { line, column }) }
}

/// A reading failure of the CSV parser: only input errors can occur on byte records read
/// flexibly, so this is an I/O error.
fn read_error(e: csv::Error) -> LogError {
    let line = e.position().map(csv::Position::line);
    let message = match line {
        Some(line) => format!("line {line}: {e}"),
        None => e.to_string(),
    };
    let kind = match e.into_kind() {
        csv::ErrorKind::Io(io) => io.kind(),
        _ => io::ErrorKind::InvalidData,
    };
    LogError::Io { kind, message }
}
