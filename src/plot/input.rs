//! Reading the figures' inputs: whole text files, and CSV tables (trace and training-log files)
//! read with the `csv` crate, whose fields are looked up by column name and whose errors name
//! the file and its physical line.

use std::path::Path;

use csv::{Position, ReaderBuilder, StringRecord, Trim};

use super::{PlotError, Result};

/// Reads a whole text file, naming it in the error.
pub(crate) fn read_text(path: &Path) -> Result<String> {
    crate::base::read_text(path, crate::base::read::MAX_DATA_FILE).map_err(|source| {
        PlotError::Read {
            path: path.to_path_buf(),
            source,
        }
    })
}

/// A CSV file with a header row: standard quoting (a quoted field may hold commas), fields
/// trimmed, blank lines skipped, every row as long as the header.
#[derive(Debug)]
pub(crate) struct Table {
    file: String,
    header: StringRecord,
    header_line: u64,
    /// (physical line, fields).
    rows: Vec<(u64, StringRecord)>,
}

/// A column of a [`Table`], found by name.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Column(usize);

impl Table {
    /// Parses `text`; `file` names it in errors.
    pub(crate) fn parse(text: &str, file: &str) -> Result<Table> {
        // Flexible, so a short row gets this module's located message, not the crate's.
        let mut reader = ReaderBuilder::new()
            .has_headers(false)
            .flexible(true)
            .trim(Trim::All)
            .from_reader(text.as_bytes());
        let mut records = reader.records().filter(|r| !r.as_ref().is_ok_and(blank));
        let Some(header) = records.next() else {
            return Err(PlotError::Invalid {
                file: file.to_string(),
                message: "empty file, expected a CSV header".to_string(),
            });
        };
        let line_of = |r: &StringRecord| r.position().map_or(0, |p| physical_line(text, p));
        let header = header.map_err(|e| csv_error(text, file, e))?;
        let mut table = Table {
            file: file.to_string(),
            header_line: line_of(&header),
            header,
            rows: Vec::new(),
        };
        for record in records {
            let record = record.map_err(|e| csv_error(text, file, e))?;
            let line = line_of(&record);
            if record.len() != table.header.len() {
                return Err(table.error(
                    line,
                    format!(
                        "expected {} fields ({}), got {}",
                        table.header.len(),
                        table.header_text(),
                        record.len()
                    ),
                ));
            }
            table.rows.push((line, record));
        }
        Ok(table)
    }

    /// The column named `name`, or an error naming the file and its header.
    pub(crate) fn column(&self, name: &str) -> Result<Column> {
        match self.header.iter().position(|h| h == name) {
            Some(k) => Ok(Column(k)),
            None => Err(self.error(
                self.header_line,
                format!("no `{name}` column in the header `{}`", self.header_text()),
            )),
        }
    }

    /// The column named `name`, if the header has it.
    pub(crate) fn optional_column(&self, name: &str) -> Option<Column> {
        self.header.iter().position(|h| h == name).map(Column)
    }

    /// The data rows in file order.
    pub(crate) fn rows(&self) -> impl ExactSizeIterator<Item = Row<'_>> {
        self.rows.iter().map(move |(line, record)| Row {
            table: self,
            line: *line,
            record,
        })
    }

    fn header_text(&self) -> String {
        self.header.iter().collect::<Vec<_>>().join(",")
    }

    fn error(&self, line: u64, message: String) -> PlotError {
        PlotError::Parse {
            file: self.file.clone(),
            line,
            message,
        }
    }
}

/// One data row of a [`Table`].
pub(crate) struct Row<'a> {
    table: &'a Table,
    line: u64,
    record: &'a StringRecord,
}

impl Row<'_> {
    /// The row's physical line in the file, 1-based.
    pub(crate) fn line(&self) -> u64 {
        self.line
    }

    /// The field in column `c` (trimmed, unquoted).
    pub(crate) fn text(&self, c: Column) -> &str {
        // Rows are as long as the header and columns come from it, so this is always present.
        self.record.get(c.0).unwrap_or_default()
    }

    /// The field in column `c` as a finite number.
    pub(crate) fn number(&self, c: Column) -> Result<f64> {
        let s = self.text(c);
        match s.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(self.error(format!(
                "`{}` is not a finite number: `{s}`",
                self.table.header.get(c.0).unwrap_or_default()
            ))),
        }
    }

    /// An error located at this row.
    pub(crate) fn error(&self, message: String) -> PlotError {
        self.table.error(self.line(), message)
    }
}

/// A whitespace-only line: one empty field once trimmed (the reader skips truly empty lines
/// itself).
fn blank(r: &StringRecord) -> bool {
    r.len() == 1 && r.get(0).is_some_and(str::is_empty)
}

/// The physical line of the record at `pos`. The reader's position is where it started to
/// look for the record: before the empty lines it skipped, so those are counted here.
fn physical_line(text: &str, pos: &Position) -> u64 {
    let rest = text
        .as_bytes()
        .get(pos.byte() as usize..)
        .unwrap_or_default();
    let skipped = rest
        .iter()
        .take_while(|b| matches!(b, b'\r' | b'\n'))
        .filter(|&&b| b == b'\n')
        .count();
    pos.line() + skipped as u64
}

/// The reader's own errors; with flexible rows from a `&str` there are none in practice.
fn csv_error(text: &str, file: &str, e: csv::Error) -> PlotError {
    PlotError::Parse {
        file: file.to_string(),
        line: e.position().map_or(0, |p| physical_line(text, p)),
        message: e.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fields(t: &Table) -> Vec<(u64, Vec<&str>)> {
        t.rows()
            .map(|r| (r.line(), r.record.iter().collect()))
            .collect()
    }

    #[test]
    fn lines_are_physical_with_blank_lines_and_crlf() {
        let text = "\n a , b \r\n\r\n1,2\r\n   \n\"3\",\"x,y\"\n\n\n4, 5\n";
        let t = Table::parse(text, "f.csv").expect("parses");
        assert_eq!(t.header_line, 2);
        assert_eq!(t.header_text(), "a,b");
        assert_eq!(
            fields(&t),
            [
                (4, vec!["1", "2"]),
                (6, vec!["3", "x,y"]),
                (9, vec!["4", "5"])
            ]
        );
        let m = Table::parse("a,b\n\n1,2\n\n\r\n3\n", "f.csv")
            .expect_err("short row")
            .to_string();
        assert_eq!(m, "f.csv:6: expected 2 fields (a,b), got 1");
        let m = Table::parse("\n\na,b\n1,2\n", "f.csv")
            .and_then(|t| t.column("c"))
            .expect_err("no column")
            .to_string();
        assert_eq!(m, "f.csv:3: no `c` column in the header `a,b`");
    }

    #[test]
    fn a_quoted_field_may_span_lines_and_the_next_row_keeps_its_line() {
        let t = Table::parse("a,b\n\"1\n2\",3\n4,5\n", "f.csv").expect("parses");
        assert_eq!(fields(&t), [(2, vec!["1\n2", "3"]), (4, vec!["4", "5"])]);
    }

    #[test]
    fn empty_files_are_refused() {
        for text in ["", "\n\n", "  \n"] {
            let m = Table::parse(text, "e.csv").expect_err("empty").to_string();
            assert_eq!(m, "e.csv: empty file, expected a CSV header");
        }
    }
}
