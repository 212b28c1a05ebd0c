//! Readers for section tables: a CSV table and the `DISTRIBUTED BLADE
//! PROPERTIES` table of an OpenFAST ElastoDyn blade file.

use super::Section;
use crate::ExactError;

fn format_error(line: usize, reason: impl Into<String>) -> ExactError {
    ExactError::SectionFormat { line, reason: reason.into() }
}

/// The four columns a table needs, found by their header names
/// (case-insensitive; a name matches when it starts with one of these).
const COLUMNS: [(&str, [&str; 2]); 4] = [
    ("station", ["station", "blfract"]),
    ("mass", ["mass", "bmassden"]),
    ("flap", ["flap", "flpstff"]),
    ("edge", ["edge", "edgstff"]),
];

/// Index of each of [`COLUMNS`] in a header row: exactly one column must
/// match each (a second match, e.g. `mass` and `mass_moment_of_inertia`,
/// is an error naming both, never a silent first pick).
fn locate(names: &[&str], line: usize) -> Result<[usize; 4], ExactError> {
    let mut at = [0; 4];
    for (slot, (what, prefixes)) in at.iter_mut().zip(COLUMNS) {
        let matches = |n: &&str| {
            let n = n.trim().to_ascii_lowercase();
            prefixes.iter().any(|p| n.starts_with(p))
        };
        let mut found = names.iter().enumerate().filter(|(_, n)| matches(n));
        let (first, name) = found.next().ok_or_else(|| {
            format_error(line, format!("no `{what}` column (expected one of {prefixes:?})"))
        })?;
        if let Some((_, other)) = found.next() {
            return Err(format_error(
                line,
                format!(
                    "columns `{}` and `{}` both match `{what}` (names starting with {prefixes:?}): \
                     rename the one that is not the {what}",
                    name.trim(),
                    other.trim()
                ),
            ));
        }
        *slot = first;
    }
    Ok(at)
}

/// Collects the rows `fields` (already split, each with its 1-based line)
/// into a validated table; a bad value's error carries its line.
fn collect<'a>(
    rows: impl Iterator<Item = (usize, Vec<&'a str>)>,
    at: [usize; 4],
) -> Result<Section, ExactError> {
    let mut cols: [Vec<f64>; 4] = Default::default();
    let mut lines = Vec::new();
    for (line, fields) in rows {
        for (col, &i) in cols.iter_mut().zip(&at) {
            let text =
                fields.get(i).ok_or_else(|| format_error(line, format!("missing column {}", i + 1)))?;
            let v: f64 = text
                .trim()
                .parse()
                .map_err(|_| format_error(line, format!("`{}` is not a number", text.trim())))?;
            col.push(v);
        }
        lines.push(line);
    }
    let [station, mass, flap, edge] = cols;
    Section::new(station, mass, flap, edge).map_err(|e| with_line(e, |row| lines.get(row).copied()))
}

/// `e` with the text line of its station (`line_of(row)`), if it names one.
pub(super) fn with_line(e: ExactError, line_of: impl Fn(usize) -> Option<usize>) -> ExactError {
    match e {
        ExactError::InvalidSection { row, column, value, reason, .. } => {
            ExactError::InvalidSection { row, line: line_of(row).unwrap_or(0), column, value, reason }
        }
        other => other,
    }
}

impl Section {
    /// Reads a CSV table: a header row naming the columns (`station` or
    /// `BlFract`, `mass` or `BMassDen...`, `flap` or `FlpStff...`, `edge`
    /// or `EdgStff...`; others, e.g. the structural twist, are ignored),
    /// then one row per station. Blank lines and lines starting with `#`
    /// are skipped.
    ///
    /// ```
    /// let csv = "# a tapered link\nstation,mass,flap,edge\n0,2,8,8\n1,1,1,1\n";
    /// let s = flexhub_exact::Section::from_csv_str(csv)?;
    /// assert_eq!(s.stations(), &[0.0, 1.0]);
    /// # Ok::<(), flexhub_exact::ExactError>(())
    /// ```
    ///
    /// # Errors
    /// [`ExactError::SectionFormat`] for a missing column, two columns
    /// matching one name, or a field that is not a number;
    /// [`ExactError::InvalidSection`] for bad values (with the value's
    /// line); [`ExactError::SectionShape`] for fewer than two rows.
    pub fn from_csv_str(text: &str) -> Result<Self, ExactError> {
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.trim()))
            .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
        let (line, header) = lines.next().ok_or_else(|| format_error(0, "empty table"))?;
        let names: Vec<&str> = header.split(',').collect();
        let at = locate(&names, line)?;
        collect(lines.map(|(i, l)| (i, l.split(',').collect())), at)
    }

    /// Reads the `DISTRIBUTED BLADE PROPERTIES` table of an OpenFAST
    /// ElastoDyn blade file (columns `BlFract`, `PitchAxis`, `StrcTwst`,
    /// `BMassDen`, `FlpStff`, `EdgStff`, found by name; a units row below
    /// the names). The blade length and hub radius are not in this file
    /// (they come from the scene). `StrcTwst` and `PitchAxis` are ignored
    /// (flap and edge uncoupled), and so are the file's adjustment factors
    /// `AdjBlMs`, `AdjFlSt`, `AdjEdSt`: the table is taken as printed. If
    /// the file gives `NBlInpSt`, the row count must match it.
    ///
    /// # Errors
    /// [`ExactError::SectionFormat`] when the table is missing or
    /// malformed; [`ExactError::InvalidSection`] for bad values (with the
    /// value's line); [`ExactError::SectionShape`] for fewer than two rows.
    pub fn from_elastodyn_str(text: &str) -> Result<Self, ExactError> {
        let lines: Vec<&str> = text.lines().collect();
        let declared = lines.iter().find_map(|l| {
            let mut words = l.split_whitespace();
            let value = words.next()?;
            (words.next()? == "NBlInpSt").then(|| value.parse::<usize>().ok())?
        });
        let start = lines
            .iter()
            .position(|l| l.to_ascii_uppercase().contains("DISTRIBUTED BLADE PROPERTIES"))
            .ok_or_else(|| format_error(0, "no `DISTRIBUTED BLADE PROPERTIES` section"))?;
        let header = start + 1;
        let names: Vec<&str> = lines.get(header).map(|l| l.split_whitespace().collect()).unwrap_or_default();
        let at = locate(&names, header + 1)?;
        let first = header + 2; // below the units row
        let rows = lines
            .iter()
            .enumerate()
            .skip(first)
            .take_while(|(_, l)| l.split_whitespace().next().is_some_and(|w| w.parse::<f64>().is_ok()))
            .map(|(i, l)| (i + 1, l.split_whitespace().collect::<Vec<_>>()));
        let rows: Vec<_> = rows.collect();
        if let Some(n) = declared {
            if n != rows.len() {
                return Err(format_error(
                    first + 1,
                    format!("NBlInpSt = {n} but the table has {} rows", rows.len()),
                ));
            }
        }
        collect(rows.into_iter(), at)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ELASTODYN: &str = "------- ELASTODYN INDIVIDUAL BLADE INPUT FILE ------\n\
        test blade\n\
        ---------------------- BLADE PARAMETERS ----------------------------------------\n\
        \x20         3   NBlInpSt    - Number of blade input stations (-)\n\
        ---------------------- DISTRIBUTED BLADE PROPERTIES ----------------------------\n\
        \x20   BlFract      PitchAxis      StrcTwst       BMassDen        FlpStff        EdgStff\n\
        \x20     (-)           (-)          (deg)          (kg/m)         (Nm^2)         (Nm^2)\n\
        \x20  0.0000000E+00  2.5000000E-01  1.3308000E+01  6.7893500E+02  1.8110000E+10  1.8113600E+10\n\
        \x20  5.0000000E-01  2.5000000E-01  1.3308000E+01  3.0000000E+02  1.0000000E+09  2.0000000E+09\n\
        \x20  1.0000000E+00  2.5000000E-01  0.0000000E+00  1.0319000E+01  1.7000000E+05  5.0100000E+06\n\
        ---------------------- BLADE MODE SHAPES ---------------------------------------\n\
        \x20   0.0622   BldFl1Sh(2) - Flap mode 1, coeff of x^2\n";

    #[test]
    fn reads_the_elastodyn_table_by_column_name() {
        let s = Section::from_elastodyn_str(ELASTODYN).unwrap();
        assert_eq!(s.stations(), &[0.0, 0.5, 1.0]);
        assert_eq!(s.mass(), &[678.935, 300.0, 10.319]);
        assert_eq!(s.stiffness(crate::Plane::OutOfPlane), &[1.811e10, 1e9, 1.7e5]);
        assert_eq!(s.stiffness(crate::Plane::InPlane), &[1.81136e10, 2e9, 5.01e6]);
    }

    #[test]
    fn a_wrong_row_count_is_a_format_error() {
        let text = ELASTODYN.replace("  3   NBlInpSt", "  4   NBlInpSt");
        assert!(matches!(Section::from_elastodyn_str(&text), Err(ExactError::SectionFormat { .. })));
    }

    #[test]
    fn csv_errors_are_typed() {
        assert!(matches!(
            Section::from_csv_str("station,mass,flap\n0,1,1\n"),
            Err(ExactError::SectionFormat { .. })
        ));
        assert!(matches!(
            Section::from_csv_str("station,mass,flap,edge\n0,1,1,x\n1,1,1,1\n"),
            Err(ExactError::SectionFormat { line: 2, .. })
        ));
        assert!(matches!(
            Section::from_csv_str("station,mass,flap,edge\n0,1,1,1\n1,-1,1,1\n"),
            Err(ExactError::InvalidSection { row: 1, line: 3, column: "mass", .. })
        ));
        let err = Section::from_csv_str("# c\nstation,mass,flap,edge\n0,1,1,1\n\n1,-1,1,1\n").unwrap_err();
        assert_eq!(
            err.to_string(),
            "invalid section table, station 2 (line 5), column `mass` = -1: must be positive"
        );
    }

    /// Two columns starting with one role's name (a trap found by a new
    /// user: `flap_inertia` was read as the flap stiffness) are refused,
    /// naming both; one match per role reads as before.
    #[test]
    fn two_columns_matching_one_name_are_refused() {
        let trap = "station,mass_moment_of_inertia,mass,flap_inertia,flap,edge\n0,9,1,9,1,1\n1,9,1,9,1,1\n";
        match Section::from_csv_str(trap) {
            Err(ExactError::SectionFormat { line: 1, reason }) => {
                assert!(reason.contains("mass_moment_of_inertia") && reason.contains("`mass`"), "{reason}");
            }
            other => panic!("expected an ambiguity error, got {other:?}"),
        }
        let plain = Section::from_csv_str(
            "BlFract,StrcTwst_deg,BMassDen_kg_per_m,FlpStff,EdgStff\n0,1,2,3,4\n1,1,2,3,4\n",
        );
        assert_eq!(plain.unwrap().mass(), &[2.0, 2.0]);
    }
}
