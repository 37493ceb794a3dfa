//! Names: FMI structured names and the Rust constant identifiers derived from them.

/// `true` for a C identifier (what `modelIdentifier` must be: it prefixes the binary's name).
#[must_use]
pub fn is_c_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// `true` for identifiers joined by `.` (the subset of FMI's "structured" convention the project
/// uses: no array subscripts, no quoted names), e.g. `rotor.radius`.
#[must_use]
pub fn is_structured_name(s: &str) -> bool {
    !s.is_empty() && s.split('.').all(is_c_identifier)
}

/// `true` for a Rust place expression the generated accessors can use: snake-case identifiers
/// joined by `.`, each optionally indexed by a literal (`settings.wind[2]`, `inputs.trim.u_m_per_s`).
#[must_use]
pub fn is_field_path(s: &str) -> bool {
    !s.is_empty()
        && s.split('.').all(|part| {
            let (ident, rest) = part.split_once('[').unwrap_or((part, ""));
            let index_ok = rest.is_empty()
                || rest
                    .strip_suffix(']')
                    .is_some_and(|n| !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()));
            let lower = ident
                .chars()
                .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_');
            is_c_identifier(ident) && lower && index_ok
        })
}

/// Rust constant identifier of a structured name: `.` -> `_`, camelCase -> SNAKE_CASE.
/// `profile.initialRadius` -> `PROFILE_INITIAL_RADIUS`, `rotor.beta1c` -> `ROTOR_BETA1C`.
#[must_use]
pub fn const_ident(name: &str) -> String {
    let mut out = String::with_capacity(name.len() + 8);
    for (i, part) in name.split('.').enumerate() {
        if i > 0 {
            out.push('_');
        }
        let mut prev_lower_or_digit = false;
        for c in part.chars() {
            if c.is_ascii_uppercase() && prev_lower_or_digit {
                out.push('_');
            }
            prev_lower_or_digit = c.is_ascii_lowercase() || c.is_ascii_digit();
            out.push(c.to_ascii_uppercase());
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_names_follow_the_convention() {
        assert_eq!(
            const_ident("profile.initialRadius"),
            "PROFILE_INITIAL_RADIUS"
        );
        assert_eq!(const_ident("command.useExternal"), "COMMAND_USE_EXTERNAL");
        assert_eq!(const_ident("rotor.beta1c"), "ROTOR_BETA1C");
        assert_eq!(const_ident("pedal"), "PEDAL");
        assert_eq!(const_ident("rotor.power.induced"), "ROTOR_POWER_INDUCED");
    }

    #[test]
    fn structured_names() {
        assert!(is_structured_name("rotor.radius"));
        assert!(is_structured_name("pedal"));
        assert!(!is_structured_name("rotor..radius"));
        assert!(!is_structured_name("1rotor"));
        assert!(!is_structured_name("rotor radius"));
        assert!(!is_structured_name(""));
        assert!(is_c_identifier("SpanActuator"));
        assert!(!is_c_identifier("Span-Actuator"));
    }
}
