//! A layer used from many rayon tasks at once, as a learner splitting its
//! work over threads uses it: a task never finds another task's scratch
//! in use (a kernel that waits on rayon lets its thread run other tasks),
//! and every task's gradient has the bits of the same pass run alone on
//! the same threads (the candle op's rows are split by the thread count,
//! which its result depends on; what runs beside it must not matter).

use kan_layer::candle_core::{DType, Device, Module, Tensor};
use kan_layer::candle_nn::{VarBuilder, VarMap};
use kan_layer::{KanConfig, KanLinear};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

fn gradient_bits(layer: &KanLinear, x: &Tensor) -> Vec<u32> {
    let loss = layer.forward(x).unwrap().sqr().unwrap().mean_all().unwrap();
    let grads = loss.backward().unwrap();
    layer
        .trainable_vars()
        .iter()
        .flat_map(|v| grads.get(v.as_tensor()).unwrap().flatten_all().unwrap().to_vec1::<f32>().unwrap())
        .map(f32::to_bits)
        .collect()
}

#[test]
fn many_tasks_share_the_threads_and_each_gets_the_bits_it_gets_alone() {
    let varmap = VarMap::new();
    let vb = VarBuilder::from_varmap(&varmap, DType::F32, &Device::Cpu);
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    // 120 inputs and 7 outputs: the row-wise weight gradient splits its inputs.
    let layer = KanLinear::init(&KanConfig::new(), 120, 7, vb.pp("layer"), &mut rng).unwrap();
    let xs: Vec<Tensor> =
        (0..48).map(|_| Tensor::rand(-1f32, 1f32, (640, 120), &Device::Cpu).unwrap()).collect();
    let pool = |n| rayon::ThreadPoolBuilder::new().num_threads(n).build().unwrap();
    let two = pool(2);
    let alone: Vec<Vec<u32>> = two.install(|| xs.iter().map(|x| gradient_bits(&layer, x)).collect());
    let together: Vec<Vec<u32>> = two.install(|| xs.par_iter().map(|x| gradient_bits(&layer, x)).collect());
    assert!(alone == together, "a task's gradient depends on what ran beside it");
    // Three callers outside the pool at once (as tests run side by side).
    std::thread::scope(|scope| {
        for caller in 0..3 {
            let (two, layer, xs, alone) = (&two, &layer, &xs, &alone);
            scope.spawn(move || {
                for (i, x) in xs.iter().enumerate().skip(caller).step_by(3) {
                    assert!(
                        two.install(|| gradient_bits(layer, x)) == alone[i],
                        "caller {caller}, input {i}"
                    );
                }
            });
        }
    });
}

/// A snapshot splits a batch's rows over the threads; each row's output is
/// the one the caller's thread computes alone.
#[test]
fn a_snapshot_on_several_threads_gives_the_bits_of_one() {
    let varmap = VarMap::new();
    let vb = VarBuilder::from_varmap(&varmap, DType::F32, &Device::Cpu);
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    let layer = KanLinear::init(&KanConfig::new(), 50, 24, vb.pp("layer"), &mut rng).unwrap();
    let snapshot = layer.snapshot().unwrap();
    let x = Tensor::rand(-1f32, 1f32, (700, 50), &Device::Cpu).unwrap();
    let mut alone = vec![0f32; 700 * 24];
    snapshot.forward_slice(&x.flatten_all().unwrap().to_vec1::<f32>().unwrap(), &mut alone).unwrap();
    let three = rayon::ThreadPoolBuilder::new().num_threads(3).build().unwrap();
    let split: Vec<f32> =
        three.install(|| snapshot.forward(&x).unwrap().flatten_all().unwrap().to_vec1().unwrap());
    let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert!(bits(&split) == bits(&alone));
}
