//! One self-contained HTML page: our stylesheet and script, the embedded charting library (plotly.js 4.1.1,
//! its cartesian bundle, pinned by `assets/vendor/package-lock.json`) and the page's data as JSON. Nothing is
//! fetched when it opens, so it works offline from disk.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;

const TEMPLATE: &str = include_str!("../assets/page.html");
const STYLE: &str = include_str!("../assets/report.css");
/// Our script, one file a view; `start.js` last, since it runs the page.
const SCRIPT: &str = concat!(
    include_str!("../assets/js/common.js"),
    include_str!("../assets/js/matrix.js"),
    include_str!("../assets/js/heatmaps.js"),
    include_str!("../assets/js/scatter.js"),
    include_str!("../assets/js/cases.js"),
    include_str!("../assets/js/detail.js"),
    include_str!("../assets/js/tune.js"),
    include_str!("../assets/js/calibration.js"),
    include_str!("../assets/js/start.js"),
);
const PLOTLY: &str = include_str!("../assets/vendor/plotly-cartesian.min.js");

/// What a page shows; its script picks the view by it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A matrix's report: summary, heatmaps, the case table and details, a scatter.
    Matrix,
    /// `agv tune`'s report: convergence and the gains against the paper's.
    Tune,
    /// `agv calibrate`'s report: UMBmark's return positions before and after.
    Calibration,
}

impl Kind {
    fn as_str(self) -> &'static str {
        match self {
            Kind::Matrix => "matrix",
            Kind::Tune => "tune",
            Kind::Calibration => "calibration",
        }
    }
}

/// Escapes `<` in JSON text (as `\u003c`, valid inside a JSON string, the only place it can occur), so that no
/// value can end the script element that holds the data.
struct ScriptSafe<W: Write>(W);

impl<W: Write> Write for ScriptSafe<W> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        for part in buf.split_inclusive(|&b| b == b'<') {
            match part.split_last() {
                Some((b'<', head)) => {
                    self.0.write_all(head)?;
                    self.0.write_all(b"\\u003c")?;
                }
                _ => self.0.write_all(part)?,
            }
        }
        Ok(buf.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.0.flush()
    }
}

/// Writes the page `path` titled `title`: `data` writes the page's JSON object, which the script reads with
/// its `kind`.
pub fn write(
    path: &Path,
    kind: Kind,
    title: &str,
    data: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> std::io::Result<()> {
    let mut out = BufWriter::new(File::create(path)?);
    let mut data = Some(data);
    let mut rest = TEMPLATE;
    while let Some(start) = rest.find("{{") {
        let end = start + rest[start..].find("}}").expect("the template closes every placeholder");
        out.write_all(&rest.as_bytes()[..start])?;
        match &rest[start + 2..end] {
            "title" => out.write_all(escape_html(title).as_bytes())?,
            "kind" => out.write_all(kind.as_str().as_bytes())?,
            "style" => out.write_all(STYLE.as_bytes())?,
            "plotly" => out.write_all(PLOTLY.as_bytes())?,
            "script" => out.write_all(SCRIPT.as_bytes())?,
            "data" => (data.take().expect("the template holds the data once"))(&mut ScriptSafe(&mut out))?,
            other => unreachable!("the template has no placeholder {other}"),
        }
        rest = &rest[end + 2..];
    }
    out.write_all(rest.as_bytes())?;
    out.flush()
}

fn escape_html(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_value_can_close_the_data_script() {
        let mut out = Vec::new();
        ScriptSafe(&mut out).write_all(br#"{"a":"</script><b>"}"#).unwrap();
        let text = String::from_utf8(out).unwrap();
        assert_eq!(text, r#"{"a":"\u003c/script>\u003cb>"}"#);
        let back: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert_eq!(back["a"], "</script><b>");
    }

    #[test]
    fn the_page_holds_the_library_the_script_and_the_data() {
        let dir = std::env::temp_dir().join(format!("agv-page-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("p.html");
        write(&path, Kind::Tune, "a <title>", |w| w.write_all(br#"{"x":1}"#)).unwrap();
        let page = std::fs::read_to_string(&path).unwrap();
        std::fs::remove_dir_all(&dir).unwrap();
        assert!(page.contains("plotly.js (cartesian - minified) v4.1.1"));
        assert!(page.contains(r#"data-kind="tune""#));
        assert!(page.contains(r#"<script type="application/json" id="agv-data">{"x":1}</script>"#));
        assert!(page.contains("<title>a &lt;title&gt;</title>"));
        for name in ["title", "kind", "style", "plotly", "script", "data"] {
            assert!(!page.contains(&format!("{{{{{name}}}}}")), "the placeholder {name} was left");
        }
    }
}
