//! SpanActuator FMU (adapter).
