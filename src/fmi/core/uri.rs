//! `fmuResourceLocation` (FMI 2.0.4 section 2.1.5): a URI of the FMU's unzipped `resources` folder.
//! Parsed as RFC 8089 file URIs, never by chopping a fixed prefix: importers send `file:///dir`,
//! `file:/dir`, `file:////dir` (ecos) and `file://localhost/dir`, with or without a trailing slash,
//! with percent escapes (`%20`, and UTF-8 bytes such as `%C3%B6` for `ö`). A plain absolute path is
//! accepted too (some importers send one) and taken literally (no percent decoding).
//!
//! On Windows (the win64 binary) the same text names a Windows path: `file:///C:/dir` (and the legacy
//! `file:///C|/dir`, and `file://C:/dir` as some tools write it) is `C:\dir`; a host names a UNC share,
//! `file://server/share/dir` (or `file:////server/share/dir`) is `\\server\share\dir`; a plain `C:\dir`,
//! `C:/dir` or `\\server\share\dir` is accepted. Elsewhere a drive letter is just a folder name
//! (`/C:/dir`) and a host other than `localhost` is refused (only local files can be read).
//!
//! `?` and `#` are kept as part of the path: an importer that does not escape them would otherwise
//! lose the end of a real folder name, and an escaped one decodes to the same path.
//!
//! FMI 3.0 (section 2.3.1, `resourcePath`) passes the folder's absolute native path instead, with a
//! trailing separator: [`path_uri`] turns it into the file URI that names it, so a model reads its
//! resources one way whatever the face.

use std::path::PathBuf;

/// How a platform spells a local path: the parsing is the same, the result differs. Both are built on
/// every platform, so that the unit tests check both; the other platform's is used by them only.
#[cfg_attr(windows, allow(dead_code))]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Style {
    /// Unix: a path is bytes, `/`-separated; no hosts.
    Posix,
    /// Windows: a path is Unicode text, drive letters and UNC shares, `\`-separated.
    Windows,
}

#[cfg(windows)]
const NATIVE: Style = Style::Windows;
#[cfg(not(windows))]
const NATIVE: Style = Style::Posix;

/// The folder a resource location names, or why it names none.
pub fn resource_dir(location: &str) -> Result<PathBuf, String> {
    let bytes = local_path(location, NATIVE)?;
    #[cfg(unix)]
    {
        use std::os::unix::ffi::OsStringExt;
        Ok(PathBuf::from(std::ffi::OsString::from_vec(bytes)))
    }
    #[cfg(not(unix))]
    {
        // local_path checked that a Windows-style path is UTF-8
        String::from_utf8(bytes)
            .map(PathBuf::from)
            .map_err(|_| format!("resource location \"{location}\" does not decode to UTF-8 text"))
    }
}

/// The file URI of an absolute native path (FMI 3.0's `resourcePath`: `/dir/resources/`, `C:\dir\resources\`,
/// `\\server\share\resources\`), every byte but unreserved characters and separators percent-escaped, so
/// that [`resource_dir`] of it is the path again; a `file:` URI (as FMI 2.0 passes) is taken as it is.
pub fn path_uri(path: &str) -> Result<String, String> {
    path_uri_in(path, NATIVE)
}

fn path_uri_in(path: &str, style: Style) -> Result<String, String> {
    let b = path.as_bytes();
    if b.len() >= 5 && b[..5].eq_ignore_ascii_case(b"file:") {
        return Ok(path.to_string());
    }
    let windows = style == Style::Windows;
    let separator = |c: Option<&u8>| c == Some(&b'/') || (windows && c == Some(&b'\\'));
    let (mut uri, rest) =
        if windows && b.len() >= 3 && b[0].is_ascii_alphabetic() && b[1] == b':' && separator(b.get(2)) {
            // C:\dir -> file:///C:/dir
            (format!("file:///{}:", b[0] as char), &path[2..])
        } else if windows && separator(b.first()) && separator(b.get(1)) {
            // a UNC share \\server\share\dir -> file://server/share/dir
            ("file:".to_string(), path)
        } else if separator(b.first()) {
            // /dir -> file:///dir (//dir -> file:////dir, an empty authority, as ecos writes it)
            ("file://".to_string(), path)
        } else {
            return Err(format!(
                "resource path \"{path}\" is not an absolute path (FMI 3.0 passes the resources folder's absolute path)"
            ));
        };
    for &c in rest.as_bytes() {
        match c {
            b'\\' if windows => uri.push('/'),
            c if c.is_ascii_alphanumeric() || b"/-._~".contains(&c) => uri.push(c as char),
            c => uri.push_str(&format!("%{c:02X}")),
        }
    }
    Ok(uri)
}

/// The path `location` names, in `style`'s spelling, as bytes (UTF-8 for [`Style::Windows`]).
fn local_path(location: &str, style: Style) -> Result<Vec<u8>, String> {
    let windows = style == Style::Windows;
    let rest = match location.split_once(':') {
        Some((scheme, rest)) if scheme.eq_ignore_ascii_case("file") => rest,
        _ if location.starts_with('/') || (windows && is_windows_absolute(location)) => {
            return Ok(if windows { location.replace('/', "\\").into_bytes() } else { location.as_bytes().to_vec() });
        }
        Some((scheme, _)) if scheme.len() > 1 && !scheme.contains(['/', '\\']) => {
            return Err(format!(
                "resource location \"{location}\": scheme \"{scheme}:\" is not supported (only file: URIs)"
            ));
        }
        _ => return Err(format!("resource location \"{location}\" is neither a file: URI nor an absolute path")),
    };
    // `//authority/path`: an empty or localhost authority names this machine; `////dir` is an empty
    // authority followed by `//dir`, which POSIX resolves like `/dir` and Windows reads as a UNC share.
    let (authority, path) = match rest.strip_prefix("//") {
        Some(after) => after.split_at(after.find('/').unwrap_or(after.len())),
        None => ("", rest),
    };
    let local = authority.is_empty() || authority.eq_ignore_ascii_case("localhost");
    // `file://C:/dir`: not RFC 8089, but written by some Windows tools for `file:///C:/dir`
    let drive_authority = windows && is_drive(authority.as_bytes());
    if !local && !windows {
        return Err(format!(
            "resource location \"{location}\" names host \"{authority}\": only local files can be read \
             (a UNC share is a Windows location)"
        ));
    }
    if !(path.starts_with('/') || (drive_authority && path.is_empty())) {
        return Err(format!("resource location \"{location}\" does not hold an absolute path"));
    }
    let bytes = percent_decode(path).map_err(|e| format!("resource location \"{location}\": {e}"))?;
    if !windows {
        return Ok(bytes);
    }
    let text = String::from_utf8(bytes).map_err(|_| {
        format!("resource location \"{location}\": its percent escapes are not UTF-8, so it names no Windows path")
    })?;
    let text = text.replace('/', "\\");
    if drive_authority {
        // C: + \dir
        let drive = &authority[..1];
        return Ok(format!("{drive}:{}", if text.is_empty() { "\\" } else { &text }).into_bytes());
    }
    if !local {
        return Ok(format!("\\\\{authority}{text}").into_bytes());
    }
    // \C:\dir (or \C|\dir) -> C:\dir; \C: alone -> C:\ ; \\server\share stays a UNC path; \dir is rooted
    // on the current drive
    let b = text.as_bytes();
    if b.len() >= 3 && is_drive(&b[1..3]) && (b.len() == 3 || b[3] == b'\\') {
        let tail = if b.len() == 3 { "\\" } else { &text[3..] };
        return Ok(format!("{}:{tail}", &text[1..2]).into_bytes());
    }
    Ok(text.into_bytes())
}

/// `C:` or `C|` (RFC 8089 appendix E.2.2).
fn is_drive(b: &[u8]) -> bool {
    b.len() == 2 && b[0].is_ascii_alphabetic() && (b[1] == b':' || b[1] == b'|')
}

/// A plain Windows absolute path: `C:\dir`, `C:/dir` or `\\server\share` (and `\dir`, rooted).
fn is_windows_absolute(s: &str) -> bool {
    let b = s.as_bytes();
    b.first() == Some(&b'\\')
        || (b.len() >= 3 && b[0].is_ascii_alphabetic() && b[1] == b':' && matches!(b[2], b'\\' | b'/'))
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

    fn posix(uri: &str) -> Result<String, String> {
        local_path(uri, Style::Posix).map(|b| String::from_utf8_lossy(&b).into_owned())
    }
    fn windows(uri: &str) -> Result<String, String> {
        local_path(uri, Style::Windows).map(|b| String::from_utf8(b).unwrap())
    }

    #[test]
    fn every_local_unix_file_uri_form_names_the_same_folder() {
        for uri in [
            "file:///tmp/my%20fmu/resources",
            "file:///tmp/my%20fmu/resources/",
            "file:/tmp/my%20fmu/resources",
            "file://localhost/tmp/my%20fmu/resources",
            "FILE:///tmp/my%20fmu/resources",
            "/tmp/my fmu/resources",
        ] {
            assert_eq!(posix(uri).unwrap().trim_end_matches('/'), "/tmp/my fmu/resources", "{uri}");
            // the same URI read on Windows: a folder on the current drive
            assert_eq!(windows(uri).unwrap().trim_end_matches('\\'), r"\tmp\my fmu\resources", "{uri}");
        }
        // ecos: four slashes, an empty authority and a path that starts with //
        assert_eq!(posix("file:////tmp/my%20fmu/resources").unwrap(), "//tmp/my fmu/resources");
    }

    #[test]
    fn windows_drive_letter_uris_name_the_drive_path_on_windows_only() {
        let want = r"C:\Program Files\helideck fmu\resources";
        for uri in [
            "file:///C:/Program%20Files/helideck%20fmu/resources",
            "file:///C:/Program%20Files/helideck%20fmu/resources/",
            "file:/C:/Program%20Files/helideck%20fmu/resources",
            "file://localhost/C:/Program%20Files/helideck%20fmu/resources",
            "file:///C|/Program%20Files/helideck%20fmu/resources",
            "file:///C%3A/Program%20Files/helideck%20fmu/resources",
            "file://C:/Program%20Files/helideck%20fmu/resources",
            r"C:\Program Files\helideck fmu\resources",
            "C:/Program Files/helideck fmu/resources",
        ] {
            assert_eq!(windows(uri).unwrap().trim_end_matches('\\'), want, "{uri}");
        }
        assert_eq!(windows("file:///Z:/").unwrap(), r"Z:\");
        assert_eq!(windows("file:///Z:").unwrap(), r"Z:\");
        // on Unix a drive letter is a folder name, and a plain C:\ path is relative
        assert_eq!(posix("file:///C:/fmu/resources").unwrap(), "/C:/fmu/resources");
        assert!(posix(r"C:\fmu\resources").unwrap_err().contains("neither a file: URI nor an absolute path"));
    }

    #[test]
    fn percent_escapes_decode_as_utf8_bytes() {
        assert_eq!(windows("file:///C:/Users/J%C3%B6rg/%E8%88%B9/resources").unwrap(), r"C:\Users\Jörg\船\resources");
        assert_eq!(posix("file:///home/j%C3%B6rg/%E8%88%B9/resources").unwrap(), "/home/jörg/船/resources");
        // unescaped UTF-8 passes through as it is
        assert_eq!(windows("file:///C:/Users/Jörg").unwrap(), r"C:\Users\Jörg");
        // a Unix path is bytes: a non-UTF-8 escape is a real file name there, and none on Windows
        assert_eq!(local_path("file:///tmp/%FF", Style::Posix).unwrap(), b"/tmp/\xff");
        assert!(windows("file:///C:/tmp/%FF").unwrap_err().contains("UTF-8"));
        // plain paths are taken literally
        assert_eq!(posix("/tmp/100%25").unwrap(), "/tmp/100%25");
        assert_eq!(windows(r"C:\tmp\100%25").unwrap(), r"C:\tmp\100%25");
    }

    #[test]
    fn unc_shares_are_windows_locations() {
        let want = r"\\server\share\helideck fmu\resources";
        for uri in [
            "file://server/share/helideck%20fmu/resources",
            "file:////server/share/helideck%20fmu/resources",
            r"\\server\share\helideck fmu\resources",
        ] {
            assert_eq!(windows(uri).unwrap(), want, "{uri}");
        }
        let e = posix("file://server/share/helideck%20fmu/resources").unwrap_err();
        assert!(e.contains("host \"server\"") && e.contains("only local files"), "{e}");
    }

    #[test]
    fn resource_dir_speaks_this_platforms_paths() {
        #[cfg(windows)]
        {
            assert_eq!(
                resource_dir("file:///Z:/tmp/my%20fmu/resources").unwrap(),
                PathBuf::from(r"Z:\tmp\my fmu\resources")
            );
            assert_eq!(resource_dir("file://server/share/r").unwrap(), PathBuf::from(r"\\server\share\r"));
        }
        #[cfg(unix)]
        {
            assert_eq!(resource_dir("file:///tmp/my%20fmu/resources").unwrap(), PathBuf::from("/tmp/my fmu/resources"));
            assert_eq!(resource_dir("file:///Z:/tmp/r").unwrap(), PathBuf::from("/Z:/tmp/r"));
            assert!(resource_dir("file://server/share/r").unwrap_err().contains("host"));
            // ecos's four slashes open the same folder
            let ecos = resource_dir("file:////tmp").unwrap();
            assert_eq!(ecos.canonicalize().unwrap(), PathBuf::from("/tmp").canonicalize().unwrap());
        }
    }

    #[test]
    fn a_native_path_becomes_the_file_uri_that_names_it_again() {
        for path in ["/tmp/my fmu/resources/", "/tmp/100%25 ?#/ö/船/", "/", "//tmp/x/"] {
            let uri = path_uri_in(path, Style::Posix).unwrap();
            assert!(uri.starts_with("file:///") || uri.starts_with("file:////"), "{uri}");
            assert_eq!(posix(&uri).unwrap(), path, "{uri}");
        }
        for path in [r"C:\Program Files\helideck fmu 100%\resources\", r"\\server\share\fmu\resources\", r"\dir\r"] {
            let uri = path_uri_in(path, Style::Windows).unwrap();
            assert_eq!(windows(&uri).unwrap(), path, "{uri}");
        }
        assert_eq!(path_uri_in("C:/fmu/resources/", Style::Windows).unwrap(), "file:///C:/fmu/resources/");
        assert_eq!(path_uri_in(r"\\server\share\r", Style::Windows).unwrap(), "file://server/share/r");
        // a URI is taken as it is; a relative path is refused
        assert_eq!(path_uri_in("file:///tmp/r", Style::Posix).unwrap(), "file:///tmp/r");
        for style in [Style::Posix, Style::Windows] {
            assert!(path_uri_in("resources/", style).unwrap_err().contains("not an absolute path"));
            assert!(path_uri_in("", style).unwrap_err().contains("not an absolute path"));
        }
        assert!(path_uri_in(r"C:\fmu", Style::Posix).unwrap_err().contains("not an absolute path"));
    }

    #[test]
    fn non_local_or_broken_locations_are_refused_with_the_reason() {
        for style in [Style::Posix, Style::Windows] {
            let err = |uri: &str| local_path(uri, style).unwrap_err();
            assert!(err("http://example.org/r").contains("scheme \"http:\""));
            assert!(err("file:///tmp/a%2").contains("truncated percent"));
            assert!(err("file:///tmp/a%zz").contains("bad percent escape \"%zz\""));
            assert!(err("file:///tmp/a%00").contains("NUL"));
            assert!(err("file:relative/dir").contains("absolute path"));
            assert!(err("relative/dir").contains("neither"));
            assert!(err("").contains("neither"));
        }
    }
}
