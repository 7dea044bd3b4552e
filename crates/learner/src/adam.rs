//! Adam (AdamW with zero weight decay) with global gradient-norm clipping.
//!
//! candle-nn's `AdamW` keeps its moments private, so a checkpoint could not
//! hold them and a resumed run would not continue the same trajectory; this
//! one exposes them. The update is PyTorch's `Adam`:
//! θ ← θ − lr · m̂ / (√v̂ + ε).

use std::collections::HashMap;

use candle_core::backprop::GradStore;
use candle_core::{Tensor, Var};

use crate::LearnerError;
use crate::checkpoint::lookup;

#[derive(Debug)]
/// Adam over named candle variables with global gradient-norm clipping; its moments go into checkpoints.
pub struct Adam {
    /// Parameters sorted by name, so sums over them are taken in a fixed order.
    params: Vec<(String, Var)>,
    first_moment: Vec<Tensor>,
    second_moment: Vec<Tensor>,
    step: u64,
    lr: f64,
    beta1: f64,
    beta2: f64,
    eps: f64,
}

impl Adam {
    /// An optimiser over `params` (name, variable) with learning rate `lr`.
    pub fn new(mut params: Vec<(String, Var)>, lr: f64) -> candle_core::Result<Adam> {
        params.sort_by(|a, b| a.0.cmp(&b.0));
        let zeros = |v: &Var| v.as_tensor().zeros_like();
        let first_moment = params.iter().map(|(_, v)| zeros(v)).collect::<Result<_, _>>()?;
        let second_moment = params.iter().map(|(_, v)| zeros(v)).collect::<Result<_, _>>()?;
        Ok(Adam { params, first_moment, second_moment, step: 0, lr, beta1: 0.9, beta2: 0.999, eps: 1e-8 })
    }

    /// The variables it trains, with their names.
    pub fn params(&self) -> &[(String, Var)] {
        &self.params
    }

    /// Steps taken (its bias correction depends on it).
    pub fn steps_taken(&self) -> u64 {
        self.step
    }

    /// √Σ‖g‖² over every parameter that has a gradient.
    pub fn grad_norm(&self, grads: &GradStore) -> candle_core::Result<f64> {
        let mut total = 0f64;
        for (_, var) in &self.params {
            if let Some(g) = grads.get(var.as_tensor()) {
                total += f64::from(g.detach().sqr()?.sum_all()?.to_scalar::<f32>()?);
            }
        }
        Ok(total.sqrt())
    }

    /// Sets the learning rate of the steps that follow (a schedule's).
    pub fn set_lr(&mut self, lr: f64) {
        self.lr = lr;
    }

    /// One step with gradients scaled so their global norm is at most
    /// `max_norm`; returns the norm before clipping.
    pub fn clipped_step(&mut self, grads: &GradStore, max_norm: f64) -> candle_core::Result<f64> {
        let norm = self.grad_norm(grads)?;
        self.step_with_norm(grads, norm, max_norm)?;
        Ok(norm)
    }

    /// [`clipped_step`](Self::clipped_step) given the norm already measured
    /// by [`grad_norm`](Self::grad_norm) (so a caller can refuse a
    /// non-finite one before anything changes).
    pub fn step_with_norm(&mut self, grads: &GradStore, norm: f64, max_norm: f64) -> candle_core::Result<()> {
        let scale = if norm > max_norm { max_norm / (norm + 1e-6) } else { 1.0 };
        self.step += 1;
        let step = i32::try_from(self.step).unwrap_or(i32::MAX);
        let bias1 = 1.0 - self.beta1.powi(step);
        let bias2 = 1.0 - self.beta2.powi(step);
        for (k, (_, var)) in self.params.iter().enumerate() {
            let Some(g) = grads.get(var.as_tensor()) else { continue };
            // A gradient can still carry its graph (candle detaches only
            // accumulated ones); the moments must not, or each step would
            // keep every earlier step's graph alive.
            let g = (g.detach() * scale)?;
            let m = ((&self.first_moment[k] * self.beta1)? + (&g * (1.0 - self.beta1))?)?;
            let v = ((&self.second_moment[k] * self.beta2)? + (g.sqr()? * (1.0 - self.beta2))?)?;
            let update = ((&m / bias1)? / ((&v / bias2)?.sqrt()? + self.eps)?)?;
            var.set(&(var.as_tensor().detach() - (update * self.lr)?)?)?;
            self.first_moment[k] = m.detach();
            self.second_moment[k] = v.detach();
        }
        Ok(())
    }

    /// The moments as named tensors, for a checkpoint.
    pub fn state_tensors(&self, prefix: &str) -> HashMap<String, Tensor> {
        let mut out = HashMap::new();
        for (k, (name, _)) in self.params.iter().enumerate() {
            out.insert(format!("{prefix}.m.{name}"), self.first_moment[k].clone());
            out.insert(format!("{prefix}.v.{name}"), self.second_moment[k].clone());
        }
        out
    }

    /// Restores the moments and step count of [`Adam::state_tensors`].
    pub fn restore(
        &mut self,
        tensors: &HashMap<String, Tensor>,
        prefix: &str,
        step: u64,
    ) -> Result<(), LearnerError> {
        for (k, (name, var)) in self.params.iter().enumerate() {
            for (moment, which) in [(&mut self.first_moment[k], "m"), (&mut self.second_moment[k], "v")] {
                *moment = lookup(tensors, &format!("{prefix}.{which}.{name}"), var.dims())?.clone();
            }
        }
        self.step = step;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use candle_core::Device;

    #[test]
    fn first_step_moves_by_lr_against_the_gradient_sign() {
        let var = Var::new(&[1.0f32, -2.0], &Device::Cpu).unwrap();
        let mut adam = Adam::new(vec![("w".into(), var.clone())], 0.1).unwrap();
        // loss = 3·w0 − w1 → gradient (3, −1).
        let loss = (var.as_tensor() * &Tensor::new(&[3.0f32, -1.0], &Device::Cpu).unwrap())
            .unwrap()
            .sum_all()
            .unwrap();
        let norm = adam.clipped_step(&loss.backward().unwrap(), 100.0).unwrap();
        assert!((norm - 10f64.sqrt()).abs() < 1e-6);
        let w = var.as_tensor().to_vec1::<f32>().unwrap();
        assert!((w[0] - 0.9).abs() < 1e-5 && (w[1] + 1.9).abs() < 1e-5, "{w:?}");
    }

    #[test]
    fn moments_never_hold_a_graph() {
        // The gradient of `w` through a broadcast product with another
        // variable carries its graph; keeping it in the moments leaked every
        // step's graph (about 1 MB per KAN update).
        let w = Var::new(&[[1.0f32, 2.0, 3.0], [4.0, 5.0, 6.0]], &Device::Cpu).unwrap();
        let s = Var::new(&[[0.5f32], [2.0]], &Device::Cpu).unwrap();
        let mut adam = Adam::new(vec![("s".into(), s.clone()), ("w".into(), w.clone())], 0.01).unwrap();
        for _ in 0..3 {
            let loss = w.as_tensor().broadcast_mul(s.as_tensor()).unwrap().sqr().unwrap().sum_all().unwrap();
            adam.clipped_step(&loss.backward().unwrap(), 10.0).unwrap();
        }
        for (name, t) in adam.state_tensors("adam") {
            assert!(!t.track_op(), "{name} keeps a graph");
        }
    }

    #[test]
    fn clipping_bounds_the_gradient_seen_by_the_moments() {
        let var = Var::new(&[0.0f32], &Device::Cpu).unwrap();
        let mut adam = Adam::new(vec![("w".into(), var.clone())], 0.1).unwrap();
        let loss = (var.as_tensor() * 1000.0).unwrap().sum_all().unwrap();
        let norm = adam.clipped_step(&loss.backward().unwrap(), 10.0).unwrap();
        assert!((norm - 1000.0).abs() < 1e-3);
        let m = adam.state_tensors("adam")["adam.m.w"].to_vec1::<f32>().unwrap()[0];
        assert!((m - 0.1 * 10.0).abs() < 1e-4, "first moment {m}");
    }
}
