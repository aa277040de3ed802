//! Where a key is in a scene text: the 1-based line of a dotted key path
//! (`planner.knots`, `obstacle[2].size`) in TOML or JSON, for the error messages.
//! It knows nothing of the scene's rules; [`super::checker`] builds on it.

use std::path::Path;

/// The syntax of a scene text.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SceneSource {
    /// TOML (the primary format).
    Toml,
    /// JSON with the same keys.
    Json,
}

impl SceneSource {
    /// JSON for a `.json` extension, TOML otherwise.
    pub fn from_path(path: &Path) -> Self {
        match path.extension().and_then(|e| e.to_str()) {
            Some(ext) if ext.eq_ignore_ascii_case("json") => SceneSource::Json,
            _ => SceneSource::Toml,
        }
    }
}

/// 1-based line of a byte offset.
pub(crate) fn line_of(text: &str, offset: usize) -> usize {
    let end = offset.min(text.len());
    text.as_bytes()[..end]
        .iter()
        .filter(|&&c| c == b'\n')
        .count()
        + 1
}

/// Finds the line of a key path in a TOML or JSON text.
pub(crate) struct Locator<'a> {
    text: &'a str,
    table: Option<toml::de::DeTable<'a>>,
    /// Key path → byte offset, JSON only.
    json: Option<std::collections::HashMap<String, usize>>,
}

/// One step of a key path.
enum Step<'k> {
    Key(&'k str),
    Index(usize),
}

fn parse_key_path(key: &str) -> Vec<Step<'_>> {
    let mut steps = Vec::new();
    for part in key.split('.') {
        let (name, mut rest) = match part.find('[') {
            Some(i) => (&part[..i], &part[i..]),
            None => (part, ""),
        };
        if !name.is_empty() {
            steps.push(Step::Key(name));
        }
        while let Some(stripped) = rest.strip_prefix('[') {
            let Some(close) = stripped.find(']') else {
                break;
            };
            if let Ok(i) = stripped[..close].parse() {
                steps.push(Step::Index(i));
            }
            rest = &stripped[close + 1..];
        }
    }
    steps
}

impl<'a> Locator<'a> {
    /// Indexes `text` (read as `source`) for [`Locator::line`] and [`Locator::key_at`].
    pub(crate) fn new(text: &'a str, source: SceneSource) -> Self {
        let (table, json) = match source {
            SceneSource::Toml => (
                toml::de::DeTable::parse(text).ok().map(|t| t.into_inner()),
                None,
            ),
            SceneSource::Json => (None, Some(super::json_lines::json_key_offsets(text))),
        };
        Locator { text, table, json }
    }

    /// Line of the value at `key` (or of the deepest existing parent).
    pub(crate) fn line(&self, key: &str) -> Option<usize> {
        if let Some(offsets) = &self.json {
            // The key itself, else its deepest parent that exists.
            let mut k = key;
            loop {
                if let Some(&at) = offsets.get(k) {
                    return Some(line_of(self.text, at));
                }
                let cut = k.rfind(['.', '['])?;
                k = &k[..cut];
            }
        }
        let table = self.table.as_ref()?;
        let steps = parse_key_path(key);
        let mut span: Option<std::ops::Range<usize>> = None;
        let mut current: Option<&toml::de::DeValue<'_>> = None;
        for step in &steps {
            let next = match (step, current) {
                (Step::Key(k), None) => table.get(*k),
                (Step::Key(k), Some(v)) => v.as_table().and_then(|t| t.get(*k)),
                (Step::Index(i), Some(v)) => v.as_array().and_then(|a| a.get(*i)),
                (Step::Index(_), None) => None,
            };
            match next {
                Some(v) => {
                    span = Some(v.span());
                    current = Some(v.get_ref());
                }
                None => break,
            }
        }
        span.map(|s| line_of(self.text, s.start))
    }

    /// The dotted key path at a byte offset: the key whose name spans it, else the
    /// innermost value that spans it.
    pub(crate) fn key_at(&self, offset: usize) -> Option<String> {
        type Span = std::ops::Range<usize>;
        fn walk(
            v: &toml::de::DeValue<'_>,
            path: &str,
            offset: usize,
            by_key: &mut Option<String>,
            by_value: &mut Option<(usize, String)>,
        ) {
            let inside = |s: &Span| s.start <= offset && offset < s.end;
            let mut visit =
                |child: String,
                 key_span: Option<Span>,
                 val: &toml::Spanned<toml::de::DeValue<'_>>| {
                    if key_span.as_ref().is_some_and(inside) {
                        *by_key = Some(child.clone());
                    }
                    let s = val.span();
                    if inside(&s) && by_value.as_ref().is_none_or(|(w, _)| s.end - s.start <= *w) {
                        *by_value = Some((s.end - s.start, child.clone()));
                    }
                    walk(val.get_ref(), &child, offset, by_key, by_value);
                };
            if let Some(t) = v.as_table() {
                for (k, val) in t.iter() {
                    let child = if path.is_empty() {
                        k.get_ref().to_string()
                    } else {
                        format!("{path}.{}", k.get_ref())
                    };
                    visit(child, Some(k.span()), val);
                }
            } else if let Some(a) = v.as_array() {
                for (i, val) in a.iter().enumerate() {
                    visit(format!("{path}[{i}]"), None, val);
                }
            }
        }
        let table = self.table.as_ref()?;
        let (mut by_key, mut by_value) = (None, None);
        walk(
            &toml::de::DeValue::Table(table.clone()),
            "",
            offset,
            &mut by_key,
            &mut by_value,
        );
        by_key.or(by_value.map(|(_, k)| k))
    }
}
