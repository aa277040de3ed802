//! Gradient-based NLP scaling (Ipopt's `nlp_scaling_method = gradient-based`):
//! σ_f = min(1, g_max/‖∇f(x₀)‖∞), σ_j = min(1, g_max/‖∇g_j(x₀)‖∞), each at least
//! `nlp_scaling_min_value`.

use super::Solver;
use crate::problem::{EvalError, NlpProblem};
use crate::settings::NlpScalingMethod;

impl<'a, P: NlpProblem> Solver<'a, P> {
    /// Sets `nlp.obj_scale` and `nlp.con_scale` from the derivatives at `x`.
    pub(crate) fn compute_scaling(&mut self, x: &[f64]) -> Result<(), EvalError> {
        let s = &self.settings;
        self.nlp.obj_scale = 1.0;
        self.nlp.con_scale.iter_mut().for_each(|v| *v = 1.0);
        if s.nlp_scaling_method == NlpScalingMethod::GradientBased {
            let gmax = s.nlp_scaling_max_gradient;
            let vmin = s.nlp_scaling_min_value;
            self.nlp.grad(x, &mut self.cur.grad)?;
            let gnorm = self.cur.grad.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let obj = if gnorm > gmax {
                (gmax / gnorm).max(vmin)
            } else {
                1.0
            };
            self.nlp.jac(x, &self.st.jac_rows, &mut self.cur.jac)?;
            let mut row_max = vec![0.0f64; self.st.m];
            for (k, &r) in self.st.jac_rows.iter().enumerate() {
                row_max[r] = row_max[r].max(self.cur.jac[k].abs());
            }
            for (j, rm) in row_max.iter().enumerate() {
                self.nlp.con_scale[j] = if *rm > gmax {
                    (gmax / rm).max(vmin)
                } else {
                    1.0
                };
            }
            self.nlp.obj_scale = obj;
        }
        self.nlp.obj_scale *= self.settings.obj_scaling_factor;
        Ok(())
    }
}
