//! Readers for section tables: a CSV table and the `DISTRIBUTED BLADE
//! PROPERTIES` table of an OpenFAST ElastoDyn blade file.

use super::Section;
use crate::ExactError;

fn format_error(line: usize, reason: impl Into<String>) -> ExactError {
    ExactError::SectionFormat { line, reason: reason.into() }
}

/// The four columns a table needs, found by their header names: one of
/// the names here (case-insensitive), alone or followed by the SI unit
/// the table is read in (written any of `_kg_per_m`, `(kg/m)`, `[kg/m]`
/// for the mass per length; `_N_m2`, `(Nm^2)`, `[N m^2]` for the
/// stiffnesses; `(-)` for the station). A name with another suffix, e.g.
/// `mass_lb_per_ft` or `mass_moment_of_inertia`, is not the column (until
/// session 14 a name *starting* with one of these matched, so
/// `Mass_lb_per_ft` was read as kg/m); if no column is found, the error
/// names such near misses.
const COLUMNS: [(&str, [&str; 2], &[&str]); 4] = [
    ("station", ["station", "blfract"], &["-"]),
    ("mass", ["mass", "bmassden"], &["kgperm", "kg/m"]),
    ("flap", ["flap", "flpstff"], &["nm2"]),
    ("edge", ["edge", "edgstff"], &["nm2"]),
];

/// A header name in lower case without spaces: `(name, suffix after the alias)`
/// for the first alias it starts with.
fn split_name<'a>(name: &str, aliases: &[&'a str]) -> Option<(&'a str, String)> {
    let n: String = name.trim().to_ascii_lowercase().chars().filter(|c| !c.is_whitespace()).collect();
    let alias = aliases.iter().find(|a| n.starts_with(**a))?;
    Some((alias, n[alias.len()..].to_string()))
}

/// Whether `suffix` (after an alias) is empty or one of `units`, written
/// with any of the separators `_ ( ) [ ] ^ * .`.
fn is_unit(suffix: &str, units: &[&str]) -> bool {
    let bare: String = suffix.chars().filter(|c| !"_()[]^*.".contains(*c)).collect();
    bare.is_empty() || units.iter().any(|u| bare == *u)
}

/// Index of each of [`COLUMNS`] in a header row: exactly one column must
/// match each (a second match, e.g. `mass` and `Mass_kg_per_m`, is an
/// error naming both, never a silent first pick).
fn locate(names: &[&str], line: usize) -> Result<[usize; 4], ExactError> {
    let mut at = [0; 4];
    for (slot, (what, aliases, units)) in at.iter_mut().zip(COLUMNS) {
        let matches = |n: &&str| split_name(n, &aliases).is_some_and(|(_, suffix)| is_unit(&suffix, units));
        let mut found = names.iter().enumerate().filter(|(_, n)| matches(n));
        let Some((first, name)) = found.next() else {
            let near: Vec<String> = names
                .iter()
                .filter(|n| split_name(n, &aliases).is_some())
                .map(|n| format!("`{}`", n.trim()))
                .collect();
            let unit = match what {
                "station" => "a fraction of the length, 0 to 1",
                "mass" => "kg/m",
                _ => "N m^2",
            };
            let hint = if near.is_empty() {
                String::new()
            } else {
                format!(
                    "; {} start(s) with that name but the rest is not the unit flexhub reads ({unit}): \
                     convert the values and name the column `{what}`",
                    near.join(", ")
                )
            };
            return Err(format_error(
                line,
                format!("no `{what}` column (expected one of {aliases:?}, optionally with its unit, {unit}){hint}"),
            ));
        };
        if let Some((_, other)) = found.next() {
            return Err(format_error(
                line,
                format!(
                    "columns `{}` and `{}` both match `{what}` (names {aliases:?}): \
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
    /// `BlFract`, `mass` or `BMassDen`, `flap` or `FlpStff`, `edge` or
    /// `EdgStff`, each optionally with its SI unit, e.g. `BMassDen_kg_per_m`
    /// or `flap (N m^2)`; others, e.g. the structural twist, are ignored),
    /// then one row per station, comma-separated with `.` decimals. Blank
    /// lines and lines starting with `#` are skipped, and so is a leading
    /// UTF-8 byte-order mark (a spreadsheet's "CSV UTF-8").
    ///
    /// ```
    /// let csv = "# a tapered link\nstation,mass,flap,edge\n0,2,8,8\n1,1,1,1\n";
    /// let s = flexhub_exact::Section::from_csv_str(csv)?;
    /// assert_eq!(s.stations(), &[0.0, 1.0]);
    /// # Ok::<(), flexhub_exact::ExactError>(())
    /// ```
    ///
    /// # Errors
    /// [`ExactError::SectionFormat`] for a missing column (naming a column
    /// with another unit), two columns matching one name, a table
    /// separated by semicolons or tabs, a row with more fields than the
    /// header (decimal commas), or a field that is not a number;
    /// [`ExactError::InvalidSection`] for bad values (with the value's
    /// line); [`ExactError::SectionShape`] for fewer than two rows.
    pub fn from_csv_str(text: &str) -> Result<Self, ExactError> {
        // A spreadsheet's "CSV UTF-8" starts with a byte-order mark.
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.trim()))
            .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
        let (line, header) = lines.next().ok_or_else(|| format_error(0, "empty table"))?;
        for (delimiter, name) in [(';', "semicolons"), ('\t', "tabs")] {
            if header.contains(delimiter) {
                return Err(format_error(
                    line,
                    format!("the header is separated by {name}: the table must be comma-separated"),
                ));
            }
        }
        let names: Vec<&str> = header.split(',').collect();
        let at = locate(&names, line)?;
        let rows: Vec<(usize, Vec<&str>)> = lines.map(|(i, l)| (i, l.split(',').collect())).collect();
        for (i, fields) in &rows {
            if fields.len() > names.len() {
                let semi = if fields.iter().any(|f| f.contains(';')) { " or semicolons" } else { "" };
                return Err(format_error(
                    *i,
                    format!(
                        "{} fields but the header names {}: decimal commas (write 0.02, not 0,02){semi} \
                         in a comma-separated table?",
                        fields.len(),
                        names.len()
                    ),
                ));
            }
            if let Some(f) = fields.iter().find(|f| f.contains(';') || f.contains('\t')) {
                let name = if f.contains(';') { "semicolons" } else { "tabs" };
                return Err(format_error(
                    *i,
                    format!("`{}` holds {name}: the rows must be comma-separated, as the header", f.trim()),
                ));
            }
        }
        collect(rows.into_iter(), at)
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

/// The adjustment factors of an OpenFAST ElastoDyn blade file that are
/// not 1 (`AdjBlMs`, `AdjFlSt`, `AdjEdSt`, or any other `Adj*` key: a
/// line `value Name - description`), in file order.
/// [`Section::from_elastodyn_str`] does not apply them (the table is taken
/// as printed), so a caller can say so.
#[must_use]
pub fn elastodyn_adjustments(text: &str) -> Vec<(String, f64)> {
    text.lines()
        .filter_map(|l| {
            let mut words = l.split_whitespace();
            let value = words.next()?.parse::<f64>().ok()?;
            let name = words.next()?;
            (name.starts_with("Adj") && value != 1.0).then(|| (name.to_string(), value))
        })
        .collect()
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
    fn lists_the_adjustment_factors_that_are_not_one() {
        let text = format!(
            "{ELASTODYN}\n  1.04536   AdjBlMs     - Factor to adjust blade mass density (-)\n\
             \x20 1.0   AdjFlSt     - Factor to adjust blade flap stiffness (-)\n\
             \x20 0.9   AdjEdSt     - Factor to adjust blade edge stiffness (-)\n"
        );
        assert_eq!(
            elastodyn_adjustments(&text),
            [("AdjBlMs".to_string(), 1.04536), ("AdjEdSt".to_string(), 0.9)]
        );
        assert!(elastodyn_adjustments(ELASTODYN).is_empty());
    }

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

    /// Column names are the roles' names, alone or with their SI unit (a
    /// trap found by a new user: `flap_inertia` was read as the flap
    /// stiffness; another: `Mass_lb_per_ft` as kg/m). Two columns of one
    /// role are refused, naming both; a near miss is named.
    #[test]
    fn columns_match_by_name_and_unit() {
        let trap = "station,mass_moment_of_inertia,mass,flap_inertia,flap,edge\n0,9,1,9,2,3\n1,9,1,9,2,3\n";
        let s = Section::from_csv_str(trap).unwrap();
        assert_eq!((s.mass(), s.stiffness(crate::Plane::OutOfPlane)), (&[1.0, 1.0][..], &[2.0, 2.0][..]));
        match Section::from_csv_str("station,mass,Mass_kg_per_m,flap,edge\n0,1,1,1,1\n1,1,1,1,1\n") {
            Err(ExactError::SectionFormat { line: 1, reason }) => {
                assert!(reason.contains("Mass_kg_per_m") && reason.contains("`mass`"), "{reason}");
            }
            other => panic!("expected an ambiguity error, got {other:?}"),
        }
        match Section::from_csv_str("station,Mass_lb_per_ft,flap,edge\n0,1,1,1\n1,1,1,1\n") {
            Err(ExactError::SectionFormat { line: 1, reason }) => {
                assert!(
                    reason.contains("`Mass_lb_per_ft`") && reason.contains("reads (kg/m): convert"),
                    "{reason}"
                );
            }
            other => panic!("expected a unit error, got {other:?}"),
        }
        for header in [
            "BlFract,StrcTwst_deg,BMassDen_kg_per_m,FlpStff_N_m2,EdgStff_N_m2",
            "station (-),twist,mass (kg/m),flap [N m^2],edge (Nm^2)",
        ] {
            let plain = Section::from_csv_str(&format!("{header}\n0,1,2,3,4\n1,1,2,3,4\n"));
            assert_eq!(plain.unwrap().mass(), &[2.0, 2.0], "{header}");
        }
    }

    /// Spreadsheet dialects: a byte-order mark is accepted; semicolons, tabs
    /// and decimal commas are named.
    #[test]
    fn csv_dialects() {
        let s = Section::from_csv_str("\u{feff}station,mass,flap,edge\n0,1,1,1\n1,1,1,1\n").unwrap();
        assert_eq!(s.stations(), &[0.0, 1.0]);
        for (text, word) in [
            ("station;mass;flap;edge\n0;1;1;1\n1;1;1;1\n", "semicolons"),
            ("station\tmass\tflap\tedge\n0\t1\t1\t1\n1\t1\t1\t1\n", "tabs"),
            ("station,mass,flap,edge\n0;1;1;1\n1;1;1;1\n", "semicolons"),
            ("station,mass,flap,edge\n0,0,1,1,1\n0,5,1,1,1\n1,1,1,1\n", "decimal commas"),
        ] {
            match Section::from_csv_str(text) {
                Err(ExactError::SectionFormat { reason, .. }) => assert!(reason.contains(word), "{reason}"),
                other => panic!("{text:?}: expected a format error, got {other:?}"),
            }
        }
    }
}
