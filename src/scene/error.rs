//! What is wrong with a scene file, and where: the file, the line and the key.

use std::fmt;
use std::ops::Range;

/// A scene file that cannot be built, with the place to fix it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SceneError {
    /// The file as the user named it (or `resources/scene.toml` inside an FMU).
    pub file: String,
    /// 1-based line of the offending key or value, when the error has a place.
    pub line: Option<usize>,
    /// Dotted key of the offending entry, e.g. `particle.radius` or `effects.buoyancy`.
    pub key: String,
    /// What is wrong, and what would be right.
    pub message: String,
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(line) => write!(f, "{}:{line}: {}: {}", self.file, self.key, self.message),
            None => write!(f, "{}: {}: {}", self.file, self.key, self.message),
        }
    }
}

impl std::error::Error for SceneError {}

/// The source text of one scene file, for turning byte spans into lines and keys.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Source<'a> {
    /// File name for messages.
    pub file: &'a str,
    /// The TOML text.
    pub text: &'a str,
}

impl Source<'_> {
    /// 1-based line of byte offset `at`.
    pub fn line(&self, at: usize) -> usize {
        self.text[..at.min(self.text.len())].bytes().filter(|&b| b == b'\n').count() + 1
    }

    /// An error at byte span `span` (or nowhere) about `key`.
    pub fn error(&self, span: Option<Range<usize>>, key: &str, message: impl Into<String>) -> SceneError {
        SceneError {
            file: self.file.to_string(),
            line: span.map(|s| self.line(s.start)),
            key: key.to_string(),
            message: message.into(),
        }
    }

    /// The dotted key written at byte offset `at`: the table header above it plus the key on
    /// its line, so that a parse error that points at a value still names its key.
    pub fn key_at(&self, at: usize) -> String {
        let at = at.min(self.text.len());
        let line_start = self.text[..at].rfind('\n').map_or(0, |i| i + 1);
        let line_end = self.text[at..].find('\n').map_or(self.text.len(), |i| at + i);
        let line = self.text[line_start..line_end].trim();
        if let Some(header) = table_header(line) {
            return header.to_string();
        }
        if line.starts_with('[') {
            // A header that does not close: its name as far as it goes, not a key of the table above.
            return line.trim_matches(|c| c == '[' || c == ']' || c == ' ').to_string();
        }
        let key = line.split('=').next().unwrap_or("").trim();
        let table = self.text[..line_start].lines().rev().find_map(|l| table_header(l.trim()));
        match table {
            Some(t) if !key.is_empty() => format!("{t}.{key}"),
            Some(t) => t.to_string(),
            None => key.to_string(),
        }
    }

    /// A TOML syntax or schema error (unknown key, wrong type, missing key) as a [`SceneError`].
    pub fn toml_error(&self, e: &toml::de::Error) -> SceneError {
        let span = e.span();
        let mut key = span.clone().map_or_else(String::new, |s| self.key_at(s.start));
        // A missing key has no place of its own: the span is its table's header, or empty at
        // the start of the file for a top-level key, so name the key itself.
        if let Some(missing) = e.message().strip_prefix("missing field `").and_then(|m| m.split('`').next()) {
            let top_level = span.as_ref().is_none_or(|s| s.is_empty());
            key = if top_level || key.is_empty() { missing.to_string() } else { format!("{key}.{missing}") };
            if key == "model" {
                // The one table a scene cannot go without: say what it needs, not serde's words.
                return self.error(
                    span,
                    "model.name",
                    "a scene needs [model] with name = \"…\" (the FMU's model name, a C identifier)",
                );
            }
        }
        self.error(span, if key.is_empty() { "(file)" } else { &key }, e.message().trim().to_string())
    }
}

/// The table name of a `[table]` header line.
fn table_header(line: &str) -> Option<&str> {
    let inner = line.strip_prefix('[')?;
    let end = inner.find(']')?;
    Some(inner[..end].trim_matches(|c| c == '[' || c == ' '))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_the_key_of_a_value_and_of_a_table() {
        let text = "[model]\nname = \"A\"\n\n[effects.gravity]\nacceleration = [0, 0, -9.8]\n";
        let source = Source { file: "s.toml", text };
        let at = text.find("[0,").unwrap();
        assert_eq!(source.key_at(at), "effects.gravity.acceleration");
        assert_eq!(source.line(at), 5);
        assert_eq!(source.key_at(text.find("[effects").unwrap()), "effects.gravity");
        assert_eq!(source.key_at(text.find("name").unwrap()), "model.name");
        let e = source.error(Some(at..at + 1), "effects.gravity.acceleration", "bad");
        assert_eq!(e.to_string(), "s.toml:5: effects.gravity.acceleration: bad");
    }
}
