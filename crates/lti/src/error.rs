/// What can go wrong when building, reducing or analysing a [`crate::LinearModel`].
#[derive(Debug, thiserror::Error)]
pub enum LtiError {
    #[error("matrix {matrix} is {rows}x{cols}, expected {expected_rows}x{expected_cols}")]
    Dimension {
        matrix: String,
        rows: usize,
        cols: usize,
        expected_rows: usize,
        expected_cols: usize,
    },
    #[error("unknown {kind} name '{name}'")]
    UnknownName { kind: &'static str, name: String },
    #[error("state '{0}' is listed more than once in the reduction")]
    DuplicateState(String),
    #[error("state '{0}' is neither kept, residualised nor truncated")]
    UnassignedState(String),
    #[error("the residualised block A_ff is singular (a residualised state has no stable quasi-steady value)")]
    SingularResidualBlock,
    #[error("eigen-analysis failed: {0}")]
    Eigen(String),
    #[error("JSON: {0}")]
    Json(#[from] serde_json::Error),
    #[error("unsupported format version {found} (this library reads {supported})")]
    FormatVersion { found: u32, supported: u32 },
}
