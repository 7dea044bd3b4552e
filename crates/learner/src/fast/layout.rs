//! Where each named candle variable lives in the fast path's one flat
//! parameter buffer, and the copies between the two.

use candle_core::{Device, Tensor};

use crate::LearnerError;

/// How a variable's elements map into the flat buffer.
#[derive(Debug, Clone, Copy)]
enum Map {
    /// Element `k` of the row-major tensor at `at + k`.
    Copied,
    /// A `[out, in]` weight stored transposed: element `(o, p)` at
    /// `at + p·ld + o` (so a product `x · Wᵀ` reads it row-major).
    Transposed { ld: usize },
}

#[derive(Debug, Clone)]
struct Slot {
    name: String,
    shape: Vec<usize>,
    at: usize,
    map: Map,
}

/// The flat layout of a network's trained variables: every variable of the
/// candle networks (the reference path, and what checkpoints hold) has one
/// slot, so parameters, gradients and both Adam moments are each one
/// `Vec<f32>` that one loop can walk.
#[derive(Debug, Clone, Default)]
pub(crate) struct Layout {
    len: usize,
    slots: Vec<Slot>,
}

impl Layout {
    /// Reserves `n` elements; returns where they start.
    pub fn reserve(&mut self, n: usize) -> usize {
        let at = self.len;
        self.len += n;
        at
    }

    /// Elements in the buffer.
    pub fn len(&self) -> usize {
        self.len
    }

    /// `name` (of `shape`) stored as is at `at`.
    pub fn copied(&mut self, name: String, shape: Vec<usize>, at: usize) {
        self.slots.push(Slot { name, shape, at, map: Map::Copied });
    }

    /// The `[n_out, n_in]` weight `name` stored transposed from `at`, its
    /// rows `ld` apart.
    pub fn transposed(&mut self, name: String, n_out: usize, n_in: usize, at: usize, ld: usize) {
        self.slots.push(Slot { name, shape: vec![n_out, n_in], at, map: Map::Transposed { ld } });
    }

    /// Fills `flat` from the tensors `get` finds by name.
    pub fn import(&self, get: &dyn Fn(&str) -> Option<Tensor>, flat: &mut [f32]) -> Result<(), LearnerError> {
        for slot in &self.slots {
            let tensor = get(&slot.name).ok_or_else(|| {
                LearnerError::Checkpoint(format!("no tensor {} for the fast path", slot.name))
            })?;
            if tensor.dims() != slot.shape.as_slice() {
                return Err(LearnerError::Checkpoint(format!(
                    "{} has shape {:?}, the network needs {:?}",
                    slot.name,
                    tensor.dims(),
                    slot.shape
                )));
            }
            let values = tensor.flatten_all()?.to_dtype(candle_core::DType::F32)?.to_vec1::<f32>()?;
            match slot.map {
                Map::Copied => flat[slot.at..slot.at + values.len()].copy_from_slice(&values),
                Map::Transposed { ld } => {
                    let (n_out, n_in) = (slot.shape[0], slot.shape[1]);
                    for o in 0..n_out {
                        for p in 0..n_in {
                            flat[slot.at + p * ld + o] = values[o * n_in + p];
                        }
                    }
                }
            }
        }
        Ok(())
    }

    /// Every variable of `flat` as a named tensor, shaped as the candle
    /// networks shape it.
    pub fn export(&self, flat: &[f32]) -> Result<Vec<(String, Tensor)>, LearnerError> {
        let mut out = Vec::with_capacity(self.slots.len());
        for slot in &self.slots {
            let n: usize = slot.shape.iter().product();
            let values: Vec<f32> = match slot.map {
                Map::Copied => flat[slot.at..slot.at + n].to_vec(),
                Map::Transposed { ld } => {
                    let (n_out, n_in) = (slot.shape[0], slot.shape[1]);
                    let mut v = vec![0f32; n];
                    for o in 0..n_out {
                        for p in 0..n_in {
                            v[o * n_in + p] = flat[slot.at + p * ld + o];
                        }
                    }
                    v
                }
            };
            out.push((slot.name.clone(), Tensor::from_vec(values, slot.shape.as_slice(), &Device::Cpu)?));
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn import_then_export_is_the_identity() {
        let mut layout = Layout::default();
        let w = layout.reserve(6);
        layout.transposed("w".into(), 2, 3, w, 2);
        let b = layout.reserve(2);
        layout.copied("b".into(), vec![2], b);
        let wt = Tensor::new(&[[1f32, 2., 3.], [4., 5., 6.]], &Device::Cpu).unwrap();
        let bt = Tensor::new(&[7f32, 8.], &Device::Cpu).unwrap();
        let mut flat = vec![0f32; layout.len()];
        let get = |name: &str| match name {
            "w" => Some(wt.clone()),
            "b" => Some(bt.clone()),
            _ => None,
        };
        layout.import(&get, &mut flat).unwrap();
        assert_eq!(flat, [1., 4., 2., 5., 3., 6., 7., 8.]);
        let back = layout.export(&flat).unwrap();
        assert_eq!(back[0].1.to_vec2::<f32>().unwrap(), wt.to_vec2::<f32>().unwrap());
        assert_eq!(back[1].1.to_vec1::<f32>().unwrap(), [7., 8.]);
    }
}
