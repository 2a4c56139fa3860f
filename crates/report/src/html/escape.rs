//! Escaping for the HTML report: text and attribute values (`&`, `<`, `>`, `"`, `'` as
//! character references, HTML Living Standard §13.1.2.6 / §13.2.5.1), and JSON placed
//! inside a `<script>` element, where the HTML parser ends the element at the first
//! `</script` and treats `<!--` specially (HTML Living Standard §4.12.1.3, "Restrictions
//! for contents of script elements") and where U+2028/U+2029 were line terminators in
//! JavaScript before ES2019.

/// `s` as HTML text or a quoted attribute value.
pub fn html(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 8);
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// JSON text made safe as the content of a `<script type="application/json">` element:
/// `<`, `>` and `&` become `\u003c`, `\u003e`, `\u0026` and U+2028/U+2029 `\u2028`/`\u2029`.
/// In JSON these characters can only occur inside strings, where the escapes mean the
/// same characters, so `JSON.parse` returns the same value (RFC 8259 §7).
pub fn script_json(json: &str) -> String {
    let b = json.as_bytes();
    let mut out = String::with_capacity(json.len() + 64);
    // runs without a character to escape copied whole (a page's data is 100 MB of them);
    // U+2028 and U+2029 are E2 80 A8 and E2 80 A9 in UTF-8
    let mut run = 0;
    let mut i = 0;
    while i < b.len() {
        let esc = match b[i] {
            b'<' => Some((1, "\\u003c")),
            b'>' => Some((1, "\\u003e")),
            b'&' => Some((1, "\\u0026")),
            0xE2 if b.get(i + 1) == Some(&0x80) && b.get(i + 2) == Some(&0xA8) => {
                Some((3, "\\u2028"))
            }
            0xE2 if b.get(i + 1) == Some(&0x80) && b.get(i + 2) == Some(&0xA9) => {
                Some((3, "\\u2029"))
            }
            _ => None,
        };
        match esc {
            Some((len, with)) => {
                // run..i ends before an ASCII byte or a character's first byte
                out.push_str(&json[run..i]);
                out.push_str(with);
                i += len;
                run = i;
            }
            None => i += 1,
        }
    }
    out.push_str(&json[run..]);
    out
}

/// serde_json's compact layout with the strings escaped as [`script_json`] escapes them:
/// serialising with it writes `script_json(&serde_json::to_string(v))` without the two
/// copies of a 100 MB page data. Outside strings JSON has none of these characters, and
/// serde_json cuts a string into fragments only at ASCII characters it escapes, so a
/// U+2028 is never split.
pub struct ScriptFormatter;

impl serde_json::ser::Formatter for ScriptFormatter {
    fn write_string_fragment<W: ?Sized + std::io::Write>(
        &mut self,
        w: &mut W,
        fragment: &str,
    ) -> std::io::Result<()> {
        if fragment
            .bytes()
            .any(|b| matches!(b, b'<' | b'>' | b'&' | 0xE2))
        {
            w.write_all(script_json(fragment).as_bytes())
        } else {
            w.write_all(fragment.as_bytes())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_formatter_writes_what_script_json_gives() {
        let v = serde_json::json!({
            "a</script>": ["x & y", "<b>", 1.5, -2, null, true],
            "s": "line\u{2028}sep\u{2029} \"q\" \\ \u{1} é → ∞",
            "n": {"k": [0.1, 1e300, "&amp;"]}
        });
        let mut out = Vec::new();
        let mut ser = serde_json::Serializer::with_formatter(&mut out, ScriptFormatter);
        serde::Serialize::serialize(&v, &mut ser).unwrap();
        let plain = serde_json::to_string(&v).unwrap();
        assert_eq!(String::from_utf8(out).unwrap(), script_json(&plain));
        assert!(script_json(&plain).contains("\\u2028"));
    }

    #[test]
    fn text_has_no_markup_left() {
        let t = html(r#"</script><script>alert(1)</script> & "x" 'y'"#);
        assert_eq!(
            t,
            "&lt;/script&gt;&lt;script&gt;alert(1)&lt;/script&gt; &amp; &quot;x&quot; &#39;y&#39;"
        );
    }

    #[test]
    fn json_in_script_cannot_close_it_and_parses_back() {
        let hostile = "</script><script>alert(1)</script><!-- \u{2028}\u{2029} &amp;";
        let json = serde_json::to_string(&serde_json::json!({ "title": hostile })).unwrap();
        let safe = script_json(&json);
        for bad in ["</", "<!--", "<", ">", "\u{2028}", "\u{2029}", "&"] {
            assert!(!safe.contains(bad), "{bad:?} left in {safe}");
        }
        let back: serde_json::Value = serde_json::from_str(&safe).unwrap();
        assert_eq!(back["title"], hostile);
    }
}
