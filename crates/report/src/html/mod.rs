//! `report.html`: the whole run as one self-contained page (no network access: inline CSS,
//! inline scripts, inline SVG, a Content-Security-Policy that forbids every fetch). The
//! title block, the verdict, the checks and the drawings are written here as HTML; the
//! tables, plots and the WebGL view are rendered by the page's script from one embedded
//! JSON document ([`data::page_data`]: the results.json serialisation with its large tables
//! packed), so a 10,000-node model is not 10,000 HTML rows.

mod data;
mod describe;
pub mod escape;
mod pack;
pub(crate) mod packer;
mod sections;
mod when;

pub use when::report_date;

use escape::html;
use pipedyn_engine::Outcome;
use pipedyn_model::Model;

const STYLE: &str = include_str!("style.css");
const APP_JS: &str = include_str!("app.js");
const PLOTS_JS: &str = include_str!("plots.js");
const VIEW_JS: &str = include_str!("view3d.js");

/// Forbids every network fetch and every script or style not in the page itself.
const CSP: &str =
    "default-src 'none'; style-src 'unsafe-inline'; script-src 'unsafe-inline'; img-src data:";

/// Captures script errors, unhandled rejections and `console.error` calls into
/// `<body data-errors>` (read by the browser test) before any other script runs.
const ERROR_HOOK: &str = r#"(function(){function add(m){var b=document.body;var p=b.getAttribute('data-errors')||'';b.setAttribute('data-errors',p+(p?'\n':'')+m);var e=document.getElementById('pd-errors');if(e){e.hidden=false;e.textContent=b.getAttribute('data-errors');}}
window.onerror=function(msg,src,line,col){add(msg+' at '+line+':'+col);};
window.addEventListener('unhandledrejection',function(ev){add('unhandled rejection: '+ev.reason);});
var ce=console.error;console.error=function(){add('console.error: '+Array.prototype.join.call(arguments,' '));if(ce)ce.apply(console,arguments);};
window.pdError=add;})();"#;

/// Runs the page's scripts once all are loaded; `data-ready` tells a test the page is done.
const START_JS: &str = "<script>try{PD.run();VIEW.start();}catch(e){window.pdError('start: '+e);}document.body.setAttribute('data-ready','1');document.body.setAttribute('data-ready-ms',String(Math.round(performance.now())));</script>\n";

/// The page of a run. `source`: the model file as given; `date`: the report date as
/// printed (see [`report_date`]).
pub fn report_html(model: &Model, source: &str, outcome: &Outcome, date: &str) -> String {
    page(model, source, outcome, date, None)
}

/// The page of a run embedding `results` (a results.json document of this run, read back:
/// `pipedyn report RESULTS_DIR`) instead of serialising `outcome` again.
pub fn report_html_with_results(
    model: &Model,
    source: &str,
    outcome: &Outcome,
    date: &str,
    results: serde_json::Value,
) -> String {
    page(model, source, outcome, date, Some(results))
}

fn page(
    model: &Model,
    source: &str,
    outcome: &Outcome,
    date: &str,
    results: Option<serde_json::Value>,
) -> String {
    let data = data::page_data(model, source, outcome, date, results);
    let mut out = String::with_capacity(4_000_000);
    out.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
    out.push_str(&format!(
        "<meta http-equiv=\"Content-Security-Policy\" content=\"{CSP}\">\n"
    ));
    out.push_str("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n");
    out.push_str(&format!(
        "<title>{} — pipedyn report</title>\n<style>\n{STYLE}</style>\n</head>\n",
        html(&model.title)
    ));
    out.push_str("<body data-errors=\"\" data-ready=\"0\">\n");
    out.push_str(&format!("<script>{ERROR_HOOK}</script>\n"));
    out.push_str("<pre id=\"pd-errors\" class=\"errors\" hidden></pre>\n");
    out.push_str(&sections::title_block(model, source, outcome, date));
    out.push_str(&sections::nav(outcome));
    out.push_str(&sections::verdict(model, outcome));
    out.push_str(sections::VIEW3D);
    out.push_str(&sections::input(model));
    out.push_str(&sections::results(model, outcome));
    out.push_str(sections::TAIL_SECTIONS);
    out.push_str("<script type=\"application/json\" id=\"pd-data\">");
    // the data straight into the page, made safe inside the element as it is written
    let mut bytes = std::mem::take(&mut out).into_bytes();
    let at = bytes.len();
    let mut ser = serde_json::Serializer::with_formatter(&mut bytes, escape::ScriptFormatter);
    if serde::Serialize::serialize(&data, &mut ser).is_err() {
        bytes.truncate(at);
        bytes.extend_from_slice(b"{}");
    }
    drop(data);
    out = String::from_utf8(bytes)
        .unwrap_or_else(|e| String::from_utf8_lossy(e.as_bytes()).into_owned());
    out.push_str("</script>\n");
    for js in [APP_JS, PLOTS_JS, VIEW_JS] {
        out.push_str("<script>\n");
        out.push_str(js);
        out.push_str("</script>\n");
    }
    out.push_str(START_JS);
    out.push_str("</body>\n</html>\n");
    out
}

/// Write `report.html` of a run into `dir` (created if missing); returns its path.
/// `results`: the run's results.json document read back, embedded as it is (see
/// [`report_html_with_results`]); `None`: serialised from `outcome`.
pub fn write_report_html(
    dir: &std::path::Path,
    model: &Model,
    source: &str,
    outcome: &Outcome,
    results: Option<serde_json::Value>,
) -> std::io::Result<std::path::PathBuf> {
    std::fs::create_dir_all(dir)?;
    let p = dir.join("report.html");
    let html = page(model, source, outcome, &report_date(), results);
    // no NaN or ±∞ leaves the program (crate::finite)
    let user = crate::finite::user_words(model, source);
    crate::finite::check_html("report.html", &html, &user).map_err(std::io::Error::other)?;
    std::fs::write(&p, html)?;
    Ok(p)
}

#[cfg(test)]
mod tests;
