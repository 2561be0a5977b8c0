//! The workspace's one CSV writer (time series, axis records, measured logs, experiments): a
//! header, then rows of numbers and labels, every number in the shortest text that reads back to
//! the same `f64`.

use std::fmt::Write as _;
use std::io::{self, Write};

/// A CSV table being written: [`new`](Self::new) writes the header, each row is cells
/// ([`number`](Self::number), [`label`](Self::label)) closed by [`end_row`](Self::end_row), and
/// [`finish`](Self::finish) flushes. Numbers are written in plain notation for ordinary
/// magnitudes and in scientific notation below 1e-4 and from 1e15 (plain notation would spell
/// 1e-300 with 300 zeros), in both cases the shortest digits that round-trip, so reading the file
/// back gives the same values bit for bit. No allocation per cell after the first.
///
/// ```
/// use stiction_simulation::CsvTable;
///
/// let mut out = Vec::new();
/// let mut table = CsvTable::new(&mut out, ["time_s", "segment", "position_m"])?;
/// table.number(0.001)?;
/// table.label("ramp")?;
/// table.number(2.5e-6)?;
/// table.end_row()?;
/// table.finish()?;
/// assert_eq!(String::from_utf8(out).unwrap(), "time_s,segment,position_m\n0.001,ramp,2.5e-6\n");
/// # Ok::<(), std::io::Error>(())
/// ```
#[derive(Debug)]
pub struct CsvTable<W: Write> {
    csv: csv::Writer<W>,
    text: String,
}

impl<W: Write> CsvTable<W> {
    /// A table on `out` whose first line is `header`.
    ///
    /// # Errors
    /// A failed write.
    pub fn new<H: AsRef<[u8]>>(out: W, header: impl IntoIterator<Item = H>) -> io::Result<Self> {
        let mut csv = csv::Writer::from_writer(out);
        csv.write_record(header)?;
        Ok(Self { csv, text: String::new() })
    }

    /// The next cell: `x` in its shortest round-trip form.
    ///
    /// # Errors
    /// A failed write.
    pub fn number(&mut self, x: f64) -> io::Result<()> {
        self.text.clear();
        // Both notations print the shortest digits that round-trip (the standard library's
        // `Display` and `LowerExp` of `f64`); writing into a `String` cannot fail.
        let _ = if x != 0.0 && !(1e-4..1e15).contains(&x.abs()) {
            write!(self.text, "{x:e}")
        } else {
            write!(self.text, "{x}")
        };
        Ok(self.csv.write_field(&self.text)?)
    }

    /// The next cell: `text`, quoted as CSV needs.
    ///
    /// # Errors
    /// A failed write.
    pub fn label(&mut self, text: &str) -> io::Result<()> {
        Ok(self.csv.write_field(text)?)
    }

    /// The next cells: each of `values` as [`number`](Self::number) writes it.
    ///
    /// # Errors
    /// A failed write.
    pub fn numbers(&mut self, values: impl IntoIterator<Item = f64>) -> io::Result<()> {
        values.into_iter().try_for_each(|x| self.number(x))
    }

    /// Ends the current row.
    ///
    /// # Errors
    /// A failed write.
    pub fn end_row(&mut self) -> io::Result<()> {
        Ok(self.csv.write_record(None::<&[u8]>)?)
    }

    /// Flushes the table to its writer.
    ///
    /// # Errors
    /// A failed write.
    pub fn finish(mut self) -> io::Result<()> {
        self.csv.flush()
    }
}

#[cfg(test)]
mod tests {
    use super::CsvTable;

    fn cell(x: f64) -> String {
        let mut out = Vec::new();
        let mut table = CsvTable::new(&mut out, ["x"]).unwrap();
        table.number(x).unwrap();
        table.end_row().unwrap();
        table.finish().unwrap();
        String::from_utf8(out).unwrap().lines().nth(1).unwrap().to_owned()
    }

    #[test]
    fn every_cell_reads_back_to_the_same_number() {
        for x in
            [0.0, -0.0, 1e-3, 0.1 + 0.2, -2.5e-6, 1e-300, 5e-324, 1.7976931348623157e308, 123.456]
        {
            let cell = cell(x);
            assert_eq!(cell.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{cell}");
        }
        assert_eq!(cell(1e-3), "0.001");
        assert_eq!(cell(2.5e-6), "2.5e-6");
    }

    #[test]
    fn labels_are_quoted_as_csv_needs() {
        let mut out = Vec::new();
        let mut table = CsvTable::new(&mut out, ["method"]).unwrap();
        table.label("a, b").unwrap();
        table.end_row().unwrap();
        table.finish().unwrap();
        assert_eq!(String::from_utf8(out).unwrap(), "method\n\"a, b\"\n");
    }
}
