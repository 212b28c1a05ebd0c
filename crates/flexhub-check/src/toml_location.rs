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

/// The dotted key (`table.key`, `table.inline.key` inside an inline
/// table such as `motor = { damping = .. }`) whose value holds `offset`,
/// or the table alone on a header line.
#[must_use]
pub fn key_at(text: &str, offset: usize) -> Option<String> {
    let offset = floor_boundary(text, offset);
    let start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let end = text[offset..].find('\n').map_or(text.len(), |i| offset + i);
    let line = &text[start..end];
    if is_header(line) {
        return table_at(text, offset);
    }
    let (mut inline, key) = inline_path(&text[start..offset]);
    // (an offset before any `=` of its line: the line's own key)
    let key =
        key.or_else(|| line.split_once('=').map(|(k, _)| k.trim().to_string()).filter(|k| !k.is_empty()));
    inline.extend(key);
    join(table_at(text, offset), &inline)
}

/// `table.a.b` of a table (if any) and the keys below it.
fn join(table: Option<String>, keys: &[String]) -> Option<String> {
    let mut parts: Vec<&str> = table.iter().map(String::as_str).filter(|t| !t.is_empty()).collect();
    parts.extend(keys.iter().map(String::as_str));
    (!parts.is_empty()).then(|| parts.join("."))
}

fn is_header(line: &str) -> bool {
    let l = line.trim_start();
    l.starts_with('[') && l.contains(']')
}

/// The keys of the inline tables (and arrays) open at the end of `prefix`,
/// a line's text before an offset, outermost first, and the key whose `=`
/// comes last in the innermost of them (none after a `,`): for
/// `motor = { damping = ` it is (`[motor]`, `damping`). Quoted strings
/// are skipped.
fn inline_path(prefix: &str) -> (Vec<String>, Option<String>) {
    let (mut open, mut key, mut from) = (Vec::<Option<String>>::new(), None::<String>, 0);
    let mut quote = None;
    for (i, c) in prefix.char_indices() {
        match (quote, c) {
            (Some(q), _) if c == q => quote = None,
            (Some(_), _) => {}
            (None, '"' | '\'') => quote = Some(c),
            (None, '#') => break,
            (None, '=') => key = Some(prefix[from..i].trim().trim_matches('"').to_string()),
            (None, '{' | '[') => {
                open.push(key.take());
                from = i + 1;
            }
            (None, '}' | ']') => {
                open.pop();
                key = None;
                from = i + 1;
            }
            (None, ',') => {
                key = None;
                from = i + 1;
            }
            _ => {}
        }
    }
    (open.into_iter().flatten().collect(), key.filter(|k| !k.is_empty()))
}

/// On a header line (`[beam.props]`), the header's keys up to and
/// including the one at `offset` (`beam.props`).
fn header_path_at(text: &str, offset: usize) -> Option<String> {
    let offset = floor_boundary(text, offset);
    let start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let end = text[offset..].find('\n').map_or(text.len(), |i| offset + i);
    if !is_header(&text[start..end]) {
        return None;
    }
    let close = text[offset..end].find(['.', ']']).map_or(end, |i| offset + i);
    let path: Vec<&str> =
        text[start..close].trim_start().trim_start_matches('[').split('.').map(str::trim).collect();
    (!path.iter().any(|k| k.is_empty())).then(|| path.join("."))
}

/// Location of a `toml` deserialisation error in `text`: the span's line
/// and column; for a missing or unknown field the field serde names (in
/// backticks) with the path of the table, and of the inline tables, it
/// belongs to (an unknown table on a header line, `[beam.props]`, is
/// that header's path, `beam.props`), else the key at the span.
#[must_use]
pub fn locate(text: &str, e: &toml::de::Error) -> Location {
    let Some(span) = e.span() else { return Location::default() };
    let message = e.message();
    let (line, column) = line_col(text, span.start);
    let named = message.split('`').nth(1).map(str::to_string);
    let field = match named {
        Some(f) if message.contains("unknown field") => {
            header_path_at(text, span.start).or_else(|| Some(field_path(text, span.start, f)))
        }
        Some(f) if message.contains("missing field") => Some(field_path(text, span.start, f)),
        _ => key_at(text, span.start),
    };
    Location { line, column, field }
}

/// The path of field `f` of the table, or inline table, open at `offset`
/// (an inline table `key = { .. }` starting at `offset` included).
fn field_path(text: &str, offset: usize, f: String) -> String {
    let offset = floor_boundary(text, offset);
    let start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let (mut keys, key) = if is_header(&text[start..offset.max(start)]) {
        (Vec::new(), None)
    } else {
        inline_path(&text[start..offset])
    };
    if text[offset..].starts_with('{') {
        keys.extend(key);
    }
    keys.push(f);
    let table = table_at(text, offset);
    // (a field the table's own header names, `missing field` at `[beam]`)
    match (&table, keys.as_slice()) {
        (Some(t), [k]) if t == k => t.clone(),
        _ => join(table, &keys).unwrap_or_default(),
    }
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
        // inside an inline table, and past one on the same line
        let motor = "[[joint]]\nmotor = { damping = \"x\", max = 1 } # {\nb = 2\n";
        assert_eq!(key_at(motor, motor.find("\"x").unwrap()).as_deref(), Some("joint.motor.damping"));
        assert_eq!(key_at(motor, motor.find("1 }").unwrap()).as_deref(), Some("joint.motor.max"));
        assert_eq!(key_at(motor, motor.find("2").unwrap()).as_deref(), Some("joint.b"));
        assert_eq!(inline_path("a = [{ b = 1 }, { c = "), (vec!["a".to_string()], Some("c".to_string())));
        assert_eq!(inline_path("s = \"{=\", t = "), (vec![], Some("t".to_string())));
    }

    /// U6 (issue 14, L2): an unknown key inside an inline table was named
    /// `joint.target_vel`, an unknown sub-table `beam.props.props`.
    #[test]
    fn unknown_and_missing_fields_name_their_real_path() {
        #[derive(Debug, serde::Deserialize)]
        #[serde(deny_unknown_fields)]
        #[allow(dead_code)]
        struct Motor {
            damping: f64,
            target: Option<f64>,
        }
        #[derive(Debug, serde::Deserialize)]
        #[serde(deny_unknown_fields)]
        #[allow(dead_code)]
        struct Props {
            length: f64,
        }
        #[derive(Debug, serde::Deserialize)]
        #[serde(deny_unknown_fields)]
        #[allow(dead_code)]
        struct Entry {
            name: String,
            motor: Option<Motor>,
            properties: Option<Props>,
        }
        #[derive(Debug, serde::Deserialize)]
        #[serde(deny_unknown_fields)]
        #[allow(dead_code)]
        struct File {
            beam: Vec<Entry>,
        }
        let field = |text: &str| {
            let e = toml::from_str::<File>(text).unwrap_err();
            let at = locate(text, &e);
            (at.line, at.field.unwrap_or_default())
        };
        let head = "[[beam]]\nname = \"a\"\n";
        let cases = [
            ("motor = { damping = 1.0, targt = 2.0 }\n", 3, "beam.motor.targt"),
            ("motor = { target = 2.0 }\n", 3, "beam.motor.damping"),
            ("motor = { damping = \"x\" }\n", 3, "beam.motor.damping"),
            ("[beam.props]\nlength = 1.0\n", 3, "beam.props"),
            ("[beam.properties]\nlenght = 1.0\n", 4, "beam.properties.lenght"),
            ("[beam.properties]\n", 3, "beam.properties.length"),
        ];
        for (tail, line, path) in cases {
            assert_eq!(field(&format!("{head}{tail}")), (line, path.to_string()), "{tail}");
        }
        assert_eq!(field("[[beam]]\nmotor = { damping = 1.0 }\n"), (1, "beam.name".to_string()));
    }
}
