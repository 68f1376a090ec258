//! `fmuResourceLocation` (FMI 2.0.4 section 2.1.5): a URI of the FMU's unzipped `resources` folder.
//! Parsed as RFC 8089 file URIs, never by chopping a fixed prefix: importers send `file:///dir`,
//! `file:/dir`, `file:////dir` (ecos) and `file://localhost/dir`, with or without a trailing slash,
//! with percent escapes (`%20`). A plain absolute path is accepted too (some importers send one).
//!
//! `?` and `#` are kept as part of the path: an importer that does not escape them would otherwise
//! lose the end of a real folder name, and an escaped one decodes to the same path.

use std::ffi::OsString;
use std::os::unix::ffi::OsStringExt;
use std::path::PathBuf;

/// The folder a resource location names, or why it names none.
pub fn resource_dir(location: &str) -> Result<PathBuf, String> {
    let rest = match location.split_once(':') {
        Some((scheme, rest)) if scheme.eq_ignore_ascii_case("file") => rest,
        Some((scheme, _)) if scheme.len() > 1 && !scheme.contains('/') => {
            return Err(format!(
                "resource location \"{location}\": scheme \"{scheme}:\" is not supported (only file: URIs)"
            ));
        }
        _ if location.starts_with('/') => location,
        _ => return Err(format!("resource location \"{location}\" is neither a file: URI nor an absolute path")),
    };
    // `//authority/path`: empty or localhost authority names this machine; `////dir` is an empty
    // authority followed by `//dir`, which POSIX resolves like `/dir`.
    let path = if let Some(after) = rest.strip_prefix("//") {
        let (authority, path) = match after.find('/') {
            Some(i) => after.split_at(i),
            None => (after, ""),
        };
        if !(authority.is_empty() || authority.eq_ignore_ascii_case("localhost")) {
            return Err(format!(
                "resource location \"{location}\" names host \"{authority}\": only local files can be read"
            ));
        }
        path
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(format!("resource location \"{location}\" does not hold an absolute path"));
    }
    let bytes = percent_decode(path).map_err(|e| format!("resource location \"{location}\": {e}"))?;
    Ok(PathBuf::from(OsString::from_vec(bytes)))
}

fn percent_decode(s: &str) -> Result<Vec<u8>, String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = b.get(i + 1..i + 3).ok_or_else(|| format!("truncated percent escape at byte {i}"))?;
            let text = std::str::from_utf8(hex).map_err(|_| format!("bad percent escape at byte {i}"))?;
            let v = u8::from_str_radix(text, 16).map_err(|_| format!("bad percent escape \"%{text}\" at byte {i}"))?;
            if v == 0 {
                return Err("percent escape %00 (NUL) in a path".into());
            }
            out.push(v);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_local_file_uri_form_names_the_same_folder() {
        let want = PathBuf::from("/tmp/my fmu/resources");
        for uri in [
            "file:///tmp/my%20fmu/resources",
            "file:///tmp/my%20fmu/resources/",
            "file:/tmp/my%20fmu/resources",
            "file://localhost/tmp/my%20fmu/resources",
            "FILE:///tmp/my%20fmu/resources",
            "/tmp/my fmu/resources",
        ] {
            let got = resource_dir(uri).unwrap();
            assert_eq!(got.components().collect::<Vec<_>>(), want.components().collect::<Vec<_>>(), "{uri}");
        }
        // ecos: four slashes, an empty authority and a path that starts with //
        let ecos = resource_dir("file:////tmp/my%20fmu/resources").unwrap();
        assert_eq!(ecos.join("sh2f.toml").canonicalize().ok(), want.join("sh2f.toml").canonicalize().ok());
        assert!(ecos.to_string_lossy().ends_with("/tmp/my fmu/resources"));
    }

    #[test]
    fn non_local_or_broken_locations_are_refused_with_the_reason() {
        assert!(resource_dir("http://example.org/r").unwrap_err().contains("scheme"));
        assert!(resource_dir("file://server/share/r").unwrap_err().contains("host"));
        assert!(resource_dir("file:///tmp/a%2").unwrap_err().contains("percent"));
        assert!(resource_dir("file:///tmp/a%zz").unwrap_err().contains("percent"));
        assert!(resource_dir("relative/dir").is_err());
        assert!(resource_dir("").is_err());
    }
}
