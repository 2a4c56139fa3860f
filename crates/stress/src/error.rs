//! Errors of the model code check: each names the element end, node or combination.

use pipedyn_codes::CodeError;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StressError {
    /// The model has no `[code]` section.
    #[error("the model has no [code] section: nothing to check")]
    NoCodeSection,
    /// A combination names a source that produced no element forces.
    #[error("combination {combination}: source '{source_name}' has no element forces (it is not a solved static case, a combination or a dynamic envelope)")]
    MissingSource {
        combination: String,
        source_name: String,
    },
    /// The element's material has neither a built-in table nor user allowables.
    #[error("element {from}-{to}: material '{material}' has no allowable stresses; add [[code.allowable]] for it")]
    NoAllowables {
        from: u32,
        to: u32,
        material: String,
    },
    /// A tee's legs cannot be identified.
    #[error("tee at node {node}: {reason}")]
    BadTee { node: u32, reason: String },
    /// A category the chosen code family does not define in pipedyn.
    #[error("combination {combination}: {reason}")]
    Unsupported { combination: String, reason: String },
    /// A code-library error at a point.
    #[error("{place}: {source}")]
    Code {
        place: String,
        #[source]
        source: CodeError,
    },
}

/// Wraps a [`CodeError`] with the place it happened.
pub(crate) fn at(place: impl Into<String>) -> impl FnOnce(CodeError) -> StressError {
    let place = place.into();
    move |source| StressError::Code { place, source }
}

/// [`at`] with the place written only when there is an error (the checks ask for it at
/// every stress point of every combination: formatting it each time was 7 % of a design
/// advisor's run).
pub(crate) fn at_with(place: impl FnOnce() -> String) -> impl FnOnce(CodeError) -> StressError {
    move |source| StressError::Code {
        place: place(),
        source,
    }
}
