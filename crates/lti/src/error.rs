/// What can go wrong when building, reducing or analysing a [`crate::LinearModel`].
#[derive(Debug, thiserror::Error)]
pub enum LtiError {
    /// A matrix or trim vector does not fit the model's state, input and output counts (checked
    /// when a model is built, read or has an input group added).
    #[error("matrix {matrix} is {rows}x{cols}, expected {expected_rows}x{expected_cols}")]
    Dimension {
        /// Which one: `A`, `C`, `B[group]`, `D[group]`, `trim[group]`, `state_trim`, `output_trim`.
        matrix: String,
        /// Rows it has.
        rows: usize,
        /// Columns it has.
        cols: usize,
        /// Rows it must have.
        expected_rows: usize,
        /// Columns it must have.
        expected_cols: usize,
    },
    /// A state, input, output or input group asked for by name is not in the model.
    #[error("unknown {kind} name '{name}'")]
    UnknownName {
        /// What was looked for: `state`, `input`, `output` or `input group`.
        kind: &'static str,
        /// The name that was not found.
        name: String,
    },
    /// A reduction names the same state in two of its lists (kept, residualised, truncated).
    #[error("state '{0}' is listed more than once in the reduction")]
    DuplicateState(String),
    /// A reduction leaves a state of the model in none of its lists.
    #[error("state '{0}' is neither kept, residualised nor truncated")]
    UnassignedState(String),
    /// Residualisation needs A_ff (the block of the residualised states) invertible; its smallest LU
    /// pivot is below 1e-12 of its largest entry.
    #[error("the residualised block A_ff is singular (a residualised state has no stable quasi-steady value)")]
    SingularResidualBlock,
    /// The eigen-decomposition did not converge (the Schur iteration's limit was reached).
    #[error("eigen-analysis failed: {0}")]
    Eigen(String),
    /// The JSON text is malformed or does not have the model's layout.
    #[error("JSON: {0}")]
    Json(#[from] serde_json::Error),
    /// The file was written in a layout version this library does not read.
    #[error("unsupported format version {found} (this library reads {supported})")]
    FormatVersion {
        /// The file's `format_version`.
        found: u32,
        /// [`crate::FORMAT_VERSION`].
        supported: u32,
    },
}
