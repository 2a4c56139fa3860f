//! # pipedyn-report
//!
//! Reports built from the analyses' output structs (never from the model's internals): a
//! readable text report in the model's unit system, CSV tables at full precision in SI, and
//! SVG drawings (isometric of the model, mode shapes).

// Dense element and small-matrix kernels index several arrays in one loop.
#![allow(clippy::needless_range_loop)]

mod code;
mod csv;
mod dynamics;
mod frf_plot;
pub mod svg;
mod text;

pub use code::{code_csv, code_text};
pub use csv::{modal_csv, mode_shapes_csv, nodes_csv, static_csv, write_mode_shapes_csv};
pub use dynamics::{
    end_force_summary, harmonic_csv, harmonic_text, spectrum_csv, spectrum_text, time_history_csv,
    time_history_text,
};
pub use frf_plot::harmonic_svg;
pub use svg::{mode_svg, model_svg};
pub use text::{modal_text, static_text};
