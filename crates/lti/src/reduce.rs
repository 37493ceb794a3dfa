//! Model-order reduction by residualisation (quasi-steady fast states) and truncation.
//!
//! Partition x = [x_s; x_f] (kept, residualised). Setting dx_f/dt = 0 gives
//! x_f = -A_ff^-1 (A_fs x_s + B_f u), hence
//! `A_r = A_ss - A_sf A_ff^-1 A_fs`, `B_r = B_s - A_sf A_ff^-1 B_f`,
//! `C_r = C_s - C_f A_ff^-1 A_fs`, `D_r = D - C_f A_ff^-1 B_f`.
//! Truncated states are simply removed (held at their trim value: dx_t = 0).

use std::collections::HashSet;

use nalgebra::DMatrix;

use crate::model::index_of;
use crate::{LinearModel, LtiError};

impl LinearModel {
    /// Reduces the model: `keep` stays (in that order), `residualise` becomes quasi-steady,
    /// `truncate` is dropped. Every state must appear in exactly one list.
    pub fn reduce(
        &self,
        keep: &[&str],
        residualise: &[&str],
        truncate: &[&str],
    ) -> Result<LinearModel, LtiError> {
        let mut seen = HashSet::new();
        for name in keep.iter().chain(residualise).chain(truncate) {
            index_of(&self.states, name, "state")?;
            if !seen.insert(*name) {
                return Err(LtiError::DuplicateState((*name).into()));
            }
        }
        if let Some(s) = self.states.iter().find(|s| !seen.contains(s.name.as_str())) {
            return Err(LtiError::UnassignedState(s.name.clone()));
        }
        let ks: Vec<usize> = keep
            .iter()
            .map(|n| self.state_index(n))
            .collect::<Result<_, _>>()?;
        let fs: Vec<usize> = residualise
            .iter()
            .map(|n| self.state_index(n))
            .collect::<Result<_, _>>()?;

        let a_ss = self.a.select_rows(ks.iter()).select_columns(ks.iter());
        let a_sf = self.a.select_rows(ks.iter()).select_columns(fs.iter());
        let a_fs = self.a.select_rows(fs.iter()).select_columns(ks.iter());
        let a_ff = self.a.select_rows(fs.iter()).select_columns(fs.iter());
        let c_s = self.c.select_columns(ks.iter());
        let c_f = self.c.select_columns(fs.iter());

        // Q = A_ff^-1 [A_fs | B_f(all groups)], solved once with one LU factorisation.
        let m_total: usize = self.input_groups.iter().map(|g| g.inputs.len()).sum();
        let mut rhs = DMatrix::zeros(fs.len(), ks.len() + m_total);
        rhs.columns_mut(0, ks.len()).copy_from(&a_fs);
        let mut col = ks.len();
        for g in &self.input_groups {
            let b_f = g.b.select_rows(fs.iter());
            rhs.columns_mut(col, b_f.ncols()).copy_from(&b_f);
            col += b_f.ncols();
        }
        let q = if fs.is_empty() {
            rhs
        } else {
            let lu = a_ff.clone().lu();
            // Relative pivot test: an exactly or nearly singular A_ff has no quasi-steady solution.
            let scale = a_ff.amax().max(f64::MIN_POSITIVE);
            let u = lu.u();
            let min_pivot = (0..u.nrows())
                .map(|i| u[(i, i)].abs())
                .fold(f64::INFINITY, f64::min);
            if min_pivot <= 1e-12 * scale {
                return Err(LtiError::SingularResidualBlock);
            }
            lu.solve(&rhs).ok_or(LtiError::SingularResidualBlock)?
        };
        let q_x = q.columns(0, ks.len());

        let mut out = self.clone();
        out.states = ks.iter().map(|&i| self.states[i].clone()).collect();
        out.a = &a_ss - &a_sf * q_x;
        out.c = &c_s - &c_f * q_x;
        let mut col = ks.len();
        for (g_out, g) in out.input_groups.iter_mut().zip(&self.input_groups) {
            let m = g.inputs.len();
            let q_u = q.columns(col, m);
            g_out.b = g.b.select_rows(ks.iter()) - &a_sf * q_u;
            g_out.d = &g.d - &c_f * q_u;
            col += m;
        }
        if !self.operating_point.state_trim.is_empty() {
            out.operating_point.state_trim = ks
                .iter()
                .map(|&i| self.operating_point.state_trim[i])
                .collect();
        }
        out.validate()?;
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{InputGroup, OperatingPoint, Signal};

    fn sig(n: &str) -> Signal {
        Signal::new(n, "-")
    }

    /// x1' = -x1 + x2, x2' = -100 (x2 - 2 x1) + 100 u: the fast state x2 is slaved to
    /// x2 = 2 x1 + u, so the reduced model is x1' = x1 + u exactly; y = x2 -> y = 2 x1 + u.
    #[test]
    fn residualises_an_exactly_slaved_fast_state() {
        let a = DMatrix::from_row_slice(2, 2, &[-1.0, 1.0, 200.0, -100.0]);
        let b = DMatrix::from_row_slice(2, 1, &[0.0, 100.0]);
        let c = DMatrix::from_row_slice(1, 2, &[0.0, 1.0]);
        let d = DMatrix::zeros(1, 1);
        let m = LinearModel::new(
            vec![sig("x1"), sig("x2")],
            vec![sig("y")],
            a,
            c,
            OperatingPoint::default(),
        )
        .unwrap()
        .with_input_group(InputGroup {
            name: "u".into(),
            inputs: vec![sig("u")],
            trim: vec![0.0],
            b,
            d,
        })
        .unwrap();
        let r = m.reduce(&["x1"], &["x2"], &[]).unwrap();
        // Closed form above; 1e-12 is round-off on numbers of order 100.
        assert!((r.a[(0, 0)] - 1.0).abs() < 1e-12);
        assert!((r.input_groups[0].b[(0, 0)] - 1.0).abs() < 1e-12);
        assert!((r.c[(0, 0)] - 2.0).abs() < 1e-12);
        assert!((r.input_groups[0].d[(0, 0)] - 1.0).abs() < 1e-12);
    }

    /// Truncation removes rows and columns without any coupling correction.
    #[test]
    fn truncation_drops_rows_and_columns() {
        let a = DMatrix::from_row_slice(3, 3, &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
        let m = LinearModel::new(
            vec![sig("a"), sig("b"), sig("c")],
            vec![],
            a,
            DMatrix::zeros(0, 3),
            OperatingPoint::default(),
        )
        .unwrap();
        let r = m.reduce(&["c", "a"], &[], &["b"]).unwrap();
        assert_eq!(r.a, DMatrix::from_row_slice(2, 2, &[9.0, 7.0, 3.0, 1.0]));
        assert_eq!(r.states[0].name, "c");
    }

    #[test]
    fn rejects_incomplete_or_duplicate_partitions_and_singular_blocks() {
        let a = DMatrix::from_row_slice(2, 2, &[-1.0, 1.0, 1.0, 0.0]);
        let m = LinearModel::new(
            vec![sig("x1"), sig("x2")],
            vec![],
            a,
            DMatrix::zeros(0, 2),
            OperatingPoint::default(),
        )
        .unwrap();
        assert!(matches!(
            m.reduce(&["x1"], &[], &[]),
            Err(LtiError::UnassignedState(_))
        ));
        assert!(matches!(
            m.reduce(&["x1", "x1"], &["x2"], &[]),
            Err(LtiError::DuplicateState(_))
        ));
        assert!(matches!(
            m.reduce(&["x1"], &["zz"], &[]),
            Err(LtiError::UnknownName { .. })
        ));
        // A_ff = [0]: no quasi-steady value.
        assert!(matches!(
            m.reduce(&["x1"], &["x2"], &[]),
            Err(LtiError::SingularResidualBlock)
        ));
    }
}
