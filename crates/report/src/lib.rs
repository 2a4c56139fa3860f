//! # pipedyn-report
//!
//! Reports built from the analyses' output structs (never from the model's internals): a
//! readable text report in the model's unit system, CSV tables at full precision in SI, and
//! SVG drawings (isometric of the model, mode shapes); and the writers of a whole run from
//! the engine's `Outcome` ([`files::write_all`], [`report_text`], [`write_results_json`]).

// Dense element and small-matrix kernels index several arrays in one loop.
#![allow(clippy::needless_range_loop)]

mod code;
mod cold_spring;
mod csv;
mod dynamics;
pub mod equipment;
pub mod files;
pub mod finite;
mod frf_plot;
mod hangers;
pub mod html;
mod jobs;
mod json_format;
mod nonlinear;
mod num;
pub mod om3;
pub mod outcome;
pub mod results_json;
pub mod screening;
pub mod svg;
mod text;

pub use code::{code_csv, code_text};
pub use csv::{modal_csv, mode_shapes_csv, nodes_csv, static_csv, write_mode_shapes_csv};
pub use dynamics::{
    end_force_summary, harmonic_csv, harmonic_supports_csv, harmonic_text, spectrum_csv,
    spectrum_text, time_history_csv, time_history_text,
};
pub use files::{slug, write_all, Written};
pub use frf_plot::harmonic_svg;
pub use html::{report_html, report_html_with_results, write_report_html};
pub use outcome::report_text;
pub use results_json::{results_json_string, results_value, write_results_json, SCHEMA};
pub use screening::screening_text;
pub use svg::{mode_svg, model_svg};
pub use text::{modal_text, static_text};
