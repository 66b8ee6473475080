//! The FMU's `resources/` folder, as fmi2Instantiate receives it: a `file:` URI.
//!
//! Masters write it in several forms: `file:///path`, `file:/path`, `file://localhost/path`,
//! with or without a trailing slash, and percent-encoded (fmpy encodes spaces as `%20`).

use std::path::PathBuf;

use crate::scene::{Scene, SceneError};

/// The file of a scene inside the resources folder.
pub const SCENE_FILE: &str = "scene.toml";

/// The local folder named by `uri`, or why it names none.
pub fn folder(uri: &str) -> Result<PathBuf, String> {
    local_path(uri, cfg!(windows)).map(PathBuf::from)
}

/// The path named by `uri` as this platform writes it (`windows`: as Windows does), or why it
/// names none (a phrase that follows the URI in the caller's message). A pure function of its
/// arguments, so that both forms are tested on any host.
///
/// On Windows the path after the authority carries a drive (`file:///C:/dir` is `C:\dir`;
/// the old `C|` form too), and a host other than localhost is a network share
/// (`file://server/share/dir` and `file:////server/share/dir` are `\\server\share\dir`).
/// Elsewhere a host other than localhost is refused: it is not this machine.
fn local_path(uri: &str, windows: bool) -> Result<String, String> {
    let rest = uri
        .get(..5)
        .filter(|scheme| scheme.eq_ignore_ascii_case("file:"))
        .map(|_| &uri[5..])
        .ok_or_else(|| "not a file: URI".to_string())?;
    let bad_escape = || "a bad %-escape".to_string();
    // file://host/path: only an empty host or localhost is this machine (or, on Windows, a share).
    let (host, path) = match rest.strip_prefix("//") {
        Some(authority_and_path) => {
            let slash = authority_and_path.find(['/', '\\']).unwrap_or(authority_and_path.len());
            let (host, path) = authority_and_path.split_at(slash);
            let local = host.is_empty() || host.eq_ignore_ascii_case("localhost");
            if !local && !windows {
                return Err(format!("names host \"{host}\", not this machine"));
            }
            (if local { None } else { Some(host) }, path)
        }
        None => (None, rest),
    };
    let path = percent_decode(path).ok_or_else(bad_escape)?;
    if !windows {
        if !path.starts_with('/') {
            return Err("not an absolute path".into());
        }
        return Ok(path);
    }
    let path = path.replace('/', "\\");
    if let Some(host) = host {
        return Ok(format!("\\\\{host}{path}"));
    }
    // file:////server/share: a share written as a path.
    if path.starts_with("\\\\") {
        return Ok(path);
    }
    // \C:\dir or \C|\dir (the leading slash of the URI's path) or C:\dir (file:C:/dir).
    let drive = path.strip_prefix('\\').unwrap_or(&path);
    match drive.as_bytes() {
        [letter, b':' | b'|', rest @ ..]
            if letter.is_ascii_alphabetic() && matches!(rest.first(), None | Some(b'\\')) =>
        {
            Ok(format!("{}:{}", letter.to_ascii_uppercase() as char, &drive[2..]))
        }
        _ => Err("names no drive (file:///C:/dir/resources)".into()),
    }
}

/// `text` with every `%XX` replaced by its byte, if the escapes are well formed and the result
/// is UTF-8.
fn percent_decode(text: &str) -> Option<String> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = text.get(i + 1..i + 3)?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// Why a scene could not be read from the resources.
#[derive(Debug)]
pub enum ResourceError {
    /// The URI names no readable folder or file.
    Unreadable(String),
    /// The scene file is there but is not a valid scene.
    Scene(SceneError),
}

impl std::fmt::Display for ResourceError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ResourceError::Unreadable(why) => f.write_str(why),
            ResourceError::Scene(e) => write!(f, "the FMU's scene is invalid: {e}"),
        }
    }
}

/// The scene in `resources/scene.toml` of the FMU whose resources are at `uri`.
pub fn read_scene(uri: &str) -> Result<Scene, ResourceError> {
    let file = folder(uri).map_err(ResourceError::Unreadable)?.join(SCENE_FILE);
    let text = std::fs::read_to_string(&file).map_err(|e| {
        ResourceError::Unreadable(format!(
            "cannot read {} ({e}): this binary serves scene FMUs, whose scene travels as resources/{SCENE_FILE}",
            file.display()
        ))
    })?;
    Scene::parse(&format!("resources/{SCENE_FILE}"), &text).map_err(ResourceError::Scene)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_every_form_of_file_uri_masters_write() {
        for uri in [
            "file:///tmp/My%20FMU/resources/",
            "file:/tmp/My%20FMU/resources/",
            "file://localhost/tmp/My%20FMU/resources/",
            "FILE:///tmp/My FMU/resources/",
        ] {
            assert_eq!(folder(uri).unwrap(), PathBuf::from("/tmp/My FMU/resources/"), "{uri}");
        }
        assert!(folder("http://example.org/r").unwrap_err().contains("not a file: URI"));
        assert!(folder("file://server/share/r").unwrap_err().contains("server"));
        assert!(folder("file:relative/r").unwrap_err().contains("absolute"));
        assert!(folder("file:///bad%zz").unwrap_err().contains("%-escape"));
        assert!(folder("file:///cut%2").unwrap_err().contains("%-escape"));
    }

    #[test]
    fn reads_every_form_of_file_uri_masters_write_on_windows() {
        let windows = |uri| local_path(uri, true);
        for uri in [
            "file:///C:/My%20FMU/resources/",
            "file:/C:/My%20FMU/resources/",
            "file://localhost/C:/My%20FMU/resources/",
            "FILE:///c:/My FMU/resources/",
            "file:///C|/My%20FMU/resources/",
            "file:///C%3A/My%20FMU/resources/",
            "file:///C:\\My FMU\\resources\\",
            "file:C:/My%20FMU/resources/",
        ] {
            assert_eq!(windows(uri).unwrap(), "C:\\My FMU\\resources\\", "{uri}");
        }
        assert_eq!(windows("file:///Z:/tmp/r").unwrap(), "Z:\\tmp\\r");
        assert_eq!(windows("file:///D:").unwrap(), "D:");
        assert_eq!(windows("file://server/share/My%20FMU/r").unwrap(), "\\\\server\\share\\My FMU\\r");
        assert_eq!(windows("file:////server/share/r").unwrap(), "\\\\server\\share\\r");
        assert!(windows("file:///tmp/r").unwrap_err().contains("names no drive"));
        assert!(windows("file:///CD:/r").unwrap_err().contains("names no drive"));
        assert!(windows("file:relative/r").unwrap_err().contains("names no drive"));
        assert!(windows("http://example.org/r").unwrap_err().contains("not a file: URI"));
        assert!(windows("file:///C:/bad%zz").unwrap_err().contains("%-escape"));
        // The POSIX reading of a Windows URI: an absolute path that starts with the drive.
        assert_eq!(local_path("file:///C:/r", false).unwrap(), "/C:/r");
    }

    #[test]
    fn a_missing_or_invalid_scene_says_which_and_why() {
        let dir = std::env::temp_dir().join(format!("pdfmu-resources-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let uri = format!("file://{}/", dir.display());
        let missing = read_scene(&uri).unwrap_err().to_string();
        assert!(missing.contains("scene.toml") && missing.contains("cannot read"), "{missing}");
        std::fs::write(dir.join(SCENE_FILE), "[model]\nname = \"A\"\nradius = 1\n").unwrap();
        let invalid = read_scene(&uri).unwrap_err().to_string();
        assert!(invalid.contains("resources/scene.toml:3: model.radius"), "{invalid}");
        std::fs::write(dir.join(SCENE_FILE), "[model]\nname = \"Fine\"\n").unwrap();
        assert_eq!(read_scene(&uri).unwrap().name, "Fine");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
