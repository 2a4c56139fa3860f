//! Every result file of a run, written into one folder from the [`Outcome`]: `report.txt`,
//! `report.html`, `results.json`, `model.svg`, `nodes.csv`, and per analysis its CSV tables and drawings,
//! named `<analysis>_<table>.<ext>` with the analysis name made a file name ([`slug`]).

use crate::jobs::Job;
use crate::outcome::report_text;
use crate::results_json::write_results_json;
use pipedyn_engine::{AnalysisResult, CodeOutcome, Outcome};
use pipedyn_model::Model;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// An analysis name as a file-name stem: ASCII letters, digits, `-` and `.` kept, every
/// other run of characters one `_` (`"Natural frequencies"` → `Natural_frequencies`,
/// `"SSE (X+Y)"` → `SSE_X_Y`).
pub fn slug(name: &str) -> String {
    let mut s = String::with_capacity(name.len());
    for c in name.chars() {
        if c.is_ascii_alphanumeric() || c == '-' || c == '.' {
            s.push(c);
        } else if !s.ends_with('_') {
            s.push('_');
        }
    }
    let t = s.trim_matches('_');
    if t.is_empty() || t.chars().all(|c| c == '.') {
        "analysis".to_string()
    } else {
        t.to_string()
    }
}

/// The file stems of the analyses, unique: a second analysis whose slug collides gets
/// `_2`, `_3`, ... (compared without case, for case-insensitive file systems).
pub fn stems(outcome: &Outcome) -> Vec<String> {
    let mut used: Vec<String> = vec!["model".into(), "nodes".into(), "report".into()];
    outcome
        .analyses
        .iter()
        .map(|a| {
            let base = slug(&a.name);
            let mut s = base.clone();
            let mut k = 2;
            while used.iter().any(|u| u.eq_ignore_ascii_case(&s)) {
                s = format!("{base}_{k}");
                k += 1;
            }
            used.push(s.clone());
            s
        })
        .collect()
}

/// What [`write_all`] wrote.
#[derive(Debug, Default)]
pub struct Written {
    pub files: Vec<PathBuf>,
    /// The text report, as written to `report.txt`.
    pub report: String,
}

/// Write every result file of `outcome` into `dir` (created if missing). `source` is the
/// model file as given (echoed in results.json). Each file is one job ([`crate::jobs`]),
/// run on the machine's cores, the longest first (results.json, the mode-shape CSVs and
/// report.html: a 100,000-node model's 50 mode shapes are 30 million numbers in each); the
/// files and the error reported (the first in the list's order) do not depend on the
/// threads.
pub fn write_all(
    dir: &Path,
    model: &Model,
    source: &str,
    outcome: &Outcome,
) -> std::io::Result<Written> {
    std::fs::create_dir_all(dir)?;
    let user = crate::finite::user_words(model, source);
    let mut jobs = file_jobs(dir, model, source, outcome, &user);
    // the longest first; ties in the list's order
    jobs.sort_by_key(|j| j.0);
    let (pos, jobs): (Vec<usize>, Vec<Job<'_, std::io::Result<Out>>>) =
        jobs.into_iter().map(|j| (j.1, j.2)).unzip();
    let results = crate::jobs::run(jobs, crate::jobs::threads(), || {
        Err(std::io::Error::other("a result-file writer panicked"))
    });
    let mut results: Vec<(usize, std::io::Result<Out>)> = pos.into_iter().zip(results).collect();
    results.sort_by_key(|r| r.0);
    let mut w = Written::default();
    for (_, r) in results {
        let out = r?;
        w.files.extend(out.files);
        if let Some(report) = out.report {
            w.report = report;
        }
    }
    Ok(w)
}

/// What one job wrote.
#[derive(Default)]
struct Out {
    files: Vec<PathBuf>,
    report: Option<String>,
}

/// (rank: 0 longest, position in the list of files, job).
type Ranked<'a> = (u8, usize, Job<'a, std::io::Result<Out>>);

/// Write a text file after the last check that no NaN or ±∞ leaves the program
/// ([`crate::finite`]).
fn put(dir: &Path, user: &[String], name: String, text: &str) -> std::io::Result<PathBuf> {
    if name.ends_with(".html") {
        crate::finite::check_html(&name, text, user)
    } else {
        crate::finite::check_text_masked(&name, text, user)
    }
    .map_err(std::io::Error::other)?;
    let p = dir.join(name);
    std::fs::write(&p, text)?;
    Ok(p)
}

/// An analysis' tables as `<stem>_<table>.csv`, each through [`put`], in the given order.
fn put_tables<const N: usize>(
    dir: &Path,
    user: &[String],
    stem: &str,
    tables: [(&str, String); N],
) -> std::io::Result<Out> {
    let files = tables
        .into_iter()
        .map(|(t, text)| put(dir, user, format!("{stem}_{t}.csv"), &text))
        .collect::<std::io::Result<_>>()?;
    Ok(Out {
        files,
        report: None,
    })
}

/// Every file as a job, in the order of [`Written::files`]: the drawings and tables, the
/// text report, report.html, the mode-shape CSVs, results.json.
fn file_jobs<'a>(
    dir: &'a Path,
    model: &'a Model,
    source: &'a str,
    outcome: &'a Outcome,
    user: &'a [String],
) -> Vec<Ranked<'a>> {
    let mut jobs: Vec<Ranked<'a>> = Vec::new();
    let mut add = |rank: u8, job: Job<'a, std::io::Result<Out>>| {
        let k = jobs.len();
        jobs.push((rank, k, job));
    };
    // files of text built whole, then checked and written
    let text = |name: String, f: Box<dyn FnOnce() -> std::io::Result<String> + Send + 'a>| {
        Box::new(move || {
            Ok(Out {
                files: vec![put(dir, user, name, &f()?)?],
                report: None,
            })
        }) as Job<'a, std::io::Result<Out>>
    };
    let s = &model.structure;
    add(
        3,
        text(
            "model.svg".into(),
            Box::new(|| {
                Ok(crate::model_svg(
                    s,
                    &model.piping,
                    &model.title,
                    model.units,
                ))
            }),
        ),
    );
    add(
        3,
        text(
            "nodes.csv".into(),
            Box::new(|| Ok(crate::nodes_csv(s, &model.piping))),
        ),
    );
    let mut streamed: Vec<Job<'a, std::io::Result<Out>>> = Vec::new();
    for (a, stem) in outcome.analyses.iter().zip(stems(outcome)) {
        let Ok(r) = &a.result else { continue };
        match r {
            AnalysisResult::Static(r) => add(
                3,
                Box::new(move || {
                    let (d, rc, ef) = crate::static_csv(s, r);
                    put_tables(
                        dir,
                        user,
                        &stem,
                        [
                            ("displacements", d),
                            ("reactions", rc),
                            ("element_forces", ef),
                        ],
                    )
                }),
            ),
            AnalysisResult::Modal(r) => {
                let name = format!("{stem}_modes.csv");
                add(3, text(name, Box::new(|| Ok(crate::modal_csv(r)))));
                let p = dir.join(format!("{stem}_mode_shapes.csv"));
                streamed.push(Box::new(move || {
                    let mut f = BufWriter::new(std::fs::File::create(&p)?);
                    crate::write_mode_shapes_csv(&mut f, s, r)?;
                    f.flush()?;
                    Ok(Out {
                        files: vec![p],
                        report: None,
                    })
                }));
                let name = a.name.as_str();
                for k in 0..r.modes.len().min(10) {
                    let stem = stem.clone();
                    add(
                        3,
                        Box::new(move || {
                            let title = format!("{} ({name})", model.title);
                            let files = match crate::mode_svg(s, &model.piping, &title, r, k) {
                                Some(svg) => {
                                    vec![put(
                                        dir,
                                        user,
                                        format!("{stem}_mode_{}.svg", k + 1),
                                        &svg,
                                    )?]
                                }
                                None => Vec::new(),
                            };
                            Ok(Out {
                                files,
                                report: None,
                            })
                        }),
                    );
                }
            }
            AnalysisResult::Harmonic(h) => {
                let name = format!("{stem}_response.csv");
                add(
                    3,
                    text(name, Box::new(|| Ok(crate::harmonic_csv(&h.result)))),
                );
                if !h.result.supports.is_empty() {
                    let name = format!("{stem}_support_loads.csv");
                    add(
                        3,
                        text(
                            name,
                            Box::new(|| Ok(crate::harmonic_supports_csv(&h.result))),
                        ),
                    );
                }
                if h.result.frequencies_hz.len() > 1 {
                    let title = format!("{}: frequency response", a.name);
                    let name = format!("{stem}_response.svg");
                    add(
                        3,
                        text(
                            name,
                            Box::new(move || {
                                crate::harmonic_svg(&h.result, &h.natural_hz(), &title, model.units)
                                    .map_err(|e| std::io::Error::other(format!("plot: {e}")))
                            }),
                        ),
                    );
                }
            }
            AnalysisResult::TimeHistory(t) => {
                if !t.result.histories.is_empty() {
                    let name = format!("{stem}_histories.csv");
                    add(
                        3,
                        text(name, Box::new(|| Ok(crate::time_history_csv(&t.result)))),
                    );
                }
            }
            AnalysisResult::ResponseSpectrum(r) => add(
                3,
                Box::new(move || {
                    let (dc, ec, rc) = crate::spectrum_csv(s, &r.result);
                    put_tables(
                        dir,
                        user,
                        &stem,
                        [
                            ("displacements", dc),
                            ("element_forces", ec),
                            ("reactions", rc),
                        ],
                    )
                }),
            ),
        }
    }
    if let Some(CodeOutcome::Checked { check, .. }) = &outcome.code_check {
        add(
            3,
            text(
                "code_check.csv".into(),
                Box::new(|| Ok(crate::code_csv(check))),
            ),
        );
    }
    if let Some(Some(Ok(st))) = outcome.om3.as_ref().map(|o| &o.stress) {
        add(
            3,
            text(
                "om3_stress.csv".into(),
                Box::new(|| Ok(crate::om3::om3_stress_csv(st))),
            ),
        );
    }
    add(
        3,
        Box::new(|| {
            let report = report_text(model, outcome);
            Ok(Out {
                files: vec![put(dir, user, "report.txt".into(), &report)?],
                report: Some(report),
            })
        }),
    );
    add(
        2,
        text(
            "report.html".into(),
            Box::new(|| {
                let date = crate::html::report_date();
                Ok(crate::html::report_html(model, source, outcome, &date))
            }),
        ),
    );
    for job in streamed {
        add(1, job);
    }
    add(
        0,
        Box::new(|| {
            let p = dir.join("results.json");
            let mut f = BufWriter::with_capacity(1 << 20, std::fs::File::create(&p)?);
            write_results_json(&mut f, model, source, outcome).map_err(std::io::Error::other)?;
            f.flush()?;
            Ok(Out {
                files: vec![p],
                report: None,
            })
        }),
    );
    jobs
}

#[cfg(test)]
mod tests {
    use super::slug;

    #[test]
    fn slugs_have_no_spaces_or_separators() {
        assert_eq!(slug("Natural frequencies"), "Natural_frequencies");
        assert_eq!(slug("SSE (X+Y)"), "SSE_X_Y");
        assert_eq!(slug("W"), "W");
        assert_eq!(slug("../../etc"), ".._.._etc");
        assert_eq!(slug("  "), "analysis");
        assert_eq!(slug(".."), "analysis");
        assert_eq!(slug("Ø 50 Hz"), "50_Hz");
    }
}
