//! Where in a TOML scene an error sits: 1-based line and column, and the
//! dotted field name (`beam.length`), for every scene and table parser of
//! the workspace (flexhub-exact's section scenes, flexhub-beam's and
//! flexhub-advisor's scenes; re-exported as `flexhub_beam::toml_location`).

/// Location of a scene error.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Location {
    /// 1-based line (0 if unknown).
    pub line: usize,
    /// 1-based column (0 if unknown).
    pub column: usize,
    /// Dotted field name, when known.
    pub field: Option<String>,
}

/// 1-based (line, column) of a byte offset.
#[must_use]
pub fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..floor_boundary(text, offset)];
    let line = before.matches('\n').count() + 1;
    let col = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
    (line, col)
}

/// The largest char boundary of `text` at or below `offset`.
fn floor_boundary(text: &str, offset: usize) -> usize {
    let mut o = offset.min(text.len());
    while !text.is_char_boundary(o) {
        o -= 1;
    }
    o
}

/// The table header (`[motion]`, or `[[body]]` for an array of tables)
/// in force at `offset`, a header on the offset's own line included.
#[must_use]
pub fn table_at(text: &str, offset: usize) -> Option<String> {
    let offset = floor_boundary(text, offset);
    let end = text[offset..].find('\n').map_or(text.len(), |i| offset + i);
    text[..end].lines().rev().map(str::trim).find(|l| l.starts_with('[') && l.contains(']')).map(|l| {
        let name = l.trim_start_matches('[');
        name[..name.find(']').unwrap_or(name.len())].trim().to_string()
    })
}

/// The dotted key (`table.key`) written on the line holding `offset`, or
/// the table alone on a header line.
#[must_use]
pub fn key_at(text: &str, offset: usize) -> Option<String> {
    let offset = floor_boundary(text, offset);
    let start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let end = text[offset..].find('\n').map_or(text.len(), |i| offset + i);
    let key = text[start..end]
        .split_once('=')
        .map(|(k, _)| k.trim().to_string())
        .filter(|k| !k.is_empty() && !k.starts_with('['));
    match (table_at(text, offset), key) {
        (Some(t), Some(k)) => Some(format!("{t}.{k}")),
        (None, Some(k)) => Some(k),
        (t, None) => t,
    }
}

/// Location of a `toml` deserialisation error in `text`: the span's line
/// and column; for a missing or unknown field the field serde names (in
/// backticks) qualified by its table, else the key at the span.
#[must_use]
pub fn locate(text: &str, e: &toml::de::Error) -> Location {
    let Some(span) = e.span() else { return Location::default() };
    let message = e.message();
    let (line, column) = line_col(text, span.start);
    let field = if message.contains("missing field") || message.contains("unknown field") {
        let named = message.split('`').nth(1).map(str::to_string);
        let table = table_at(text, span.start);
        named.map(|f| match table {
            Some(t) if !t.is_empty() && t != f => format!("{t}.{f}"),
            _ => f,
        })
    } else {
        key_at(text, span.start)
    };
    Location { line, column, field }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_and_tables() {
        let text = "[beam]\nlength = 1\n\n[spinup] # c\nt_s = x\n";
        assert_eq!(line_col(text, 0), (1, 1));
        assert_eq!(line_col(text, 9), (2, 3));
        assert_eq!(key_at(text, 9).as_deref(), Some("beam.length"));
        assert_eq!(key_at(text, 20).as_deref(), Some("spinup"));
        assert_eq!(key_at(text, text.find("x").unwrap()).as_deref(), Some("spinup.t_s"));
        assert_eq!(table_at(text, 0).as_deref(), Some("beam"));
        assert_eq!(line_col("é", 1), (1, 1));
        let array = "[[body]]\nradius = 1\n";
        assert_eq!(key_at(array, array.find("radius").unwrap()).as_deref(), Some("body.radius"));
    }
}
