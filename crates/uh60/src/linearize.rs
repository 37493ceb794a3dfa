//! Linearisation of the vehicle about a trim point, revolution-averaged.
//!
//! [`jacobian`] holds the general part: central-difference Jacobians of a periodic system
//! evaluated at azimuth samples of its periodic orbit and averaged. The vehicle-specific part
//! (multi-blade coordinates, the state and output lists, the 8-state reduction) follows.

pub mod jacobian {
    //! Averaged Jacobians of `xdot = f(psi_j, x, u)`, `y = g(psi_j, x, u)` about a periodic orbit.

    use nalgebra::DMatrix;

    /// Jacobians of the state derivative (A, B) and the outputs (C, D).
    #[derive(Debug, Clone, PartialEq)]
    pub struct Jacobians {
        pub a: DMatrix<f64>,
        pub b: DMatrix<f64>,
        pub c: DMatrix<f64>,
        pub d: DMatrix<f64>,
    }

    /// Problem sizes and perturbation steps.
    #[derive(Debug, Clone, PartialEq)]
    pub struct Perturbation<'a> {
        /// Central-difference step of each state.
        pub state_step: &'a [f64],
        /// Central-difference step of each input.
        pub input_step: &'a [f64],
        pub n_outputs: usize,
        /// Number of equally spaced azimuth samples over the period.
        pub samples: usize,
    }

    /// Averages the central-difference Jacobians over `samples` points of the periodic orbit.
    /// `orbit(j, x)` writes the orbit state at sample j; `f(j, x, u, xdot, y)` evaluates the model.
    pub fn averaged<E>(
        p: &Perturbation<'_>,
        u_ref: &[f64],
        mut orbit: impl FnMut(usize, &mut [f64]),
        mut f: impl FnMut(usize, &[f64], &[f64], &mut [f64], &mut [f64]) -> Result<(), E>,
    ) -> Result<Jacobians, E> {
        let (n, m, q) = (p.state_step.len(), p.input_step.len(), p.n_outputs);
        let mut out = Jacobians {
            a: DMatrix::zeros(n, n),
            b: DMatrix::zeros(n, m),
            c: DMatrix::zeros(q, n),
            d: DMatrix::zeros(q, m),
        };
        let mut x0 = vec![0.0; n];
        let mut x = vec![0.0; n];
        let mut u = u_ref.to_vec();
        let (mut fp, mut fm) = (vec![0.0; n], vec![0.0; n]);
        let (mut yp, mut ym) = (vec![0.0; q], vec![0.0; q]);
        let weight = 1.0 / p.samples as f64;
        for j in 0..p.samples {
            orbit(j, &mut x0);
            for k in 0..n {
                let h = p.state_step[k];
                x.copy_from_slice(&x0);
                x[k] = x0[k] + h;
                f(j, &x, &u, &mut fp, &mut yp)?;
                x[k] = x0[k] - h;
                f(j, &x, &u, &mut fm, &mut ym)?;
                for i in 0..n {
                    out.a[(i, k)] += weight * (fp[i] - fm[i]) / (2.0 * h);
                }
                for i in 0..q {
                    out.c[(i, k)] += weight * (yp[i] - ym[i]) / (2.0 * h);
                }
            }
            for k in 0..m {
                let h = p.input_step[k];
                u[k] = u_ref[k] + h;
                f(j, &x0, &u, &mut fp, &mut yp)?;
                u[k] = u_ref[k] - h;
                f(j, &x0, &u, &mut fm, &mut ym)?;
                u[k] = u_ref[k];
                for i in 0..n {
                    out.b[(i, k)] += weight * (fp[i] - fm[i]) / (2.0 * h);
                }
                for i in 0..q {
                    out.d[(i, k)] += weight * (yp[i] - ym[i]) / (2.0 * h);
                }
            }
        }
        Ok(out)
    }
}
