//! Invariants of the B-spline bases and the KAN layer.

use candle_core::{DType, Device, Module, Tensor, Var};
use candle_nn::{VarBuilder, VarMap};
use kan_layer::{BaseActivation, Kan, KanConfig, KanLinear, features, reference_features};
use proptest::prelude::*;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn config(grid_size: usize, spline_order: usize) -> KanConfig {
    KanConfig { grid_size, spline_order, ..KanConfig::default() }
}

fn grid_tensor(config: &KanConfig, n_in: usize) -> Tensor {
    let one = config.uniform_knots();
    let all: Vec<f64> = (0..n_in).flat_map(|_| one.iter().copied()).collect();
    Tensor::from_vec(all, (n_in, config.n_knots()), &Device::Cpu).unwrap()
}

fn bases_of(x: f64, config: &KanConfig) -> Vec<f64> {
    let xt = Tensor::new(&[[x]], &Device::Cpu).unwrap();
    let f = features(&xt, &grid_tensor(config, 1), config.spline_order, BaseActivation::Silu).unwrap();
    let v: Vec<f64> = f.flatten_all().unwrap().to_vec1().unwrap();
    v[1..].to_vec()
}

fn layer(config: KanConfig, n_in: usize, n_out: usize, seed: u64) -> (KanLinear, VarMap) {
    let varmap = VarMap::new();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let vb = VarBuilder::from_varmap(&varmap, DType::F64, &Device::Cpu);
    let layer = KanLinear::init(&config, n_in, n_out, vb.pp("l"), &mut rng).unwrap();
    (layer, varmap)
}

fn to_vec(t: &Tensor) -> Vec<f64> {
    t.to_dtype(DType::F64).unwrap().flatten_all().unwrap().to_vec1().unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn bases_partition_unity_inside_the_range(x in -1.0f64..1.0, g in 1usize..8, k in 0usize..5) {
        let config = config(g, k);
        let bases = bases_of(x, &config);
        prop_assert!((bases.iter().sum::<f64>() - 1.0).abs() < 1e-9);
        prop_assert!(bases.iter().all(|&b| b >= -1e-15));
        prop_assert!(bases.iter().filter(|&&b| b != 0.0).count() <= k + 1);
    }

    #[test]
    fn spline_branch_is_zero_beyond_the_extended_grid(x in 1.0f64..100.0, g in 1usize..8, k in 0usize..5, below in any::<bool>()) {
        let config = config(g, k);
        let knots = config.uniform_knots();
        let x = if below { knots[0] - x } else { knots[knots.len() - 1] + x - 1.0 };
        prop_assert!(bases_of(x, &config).iter().all(|&b| b == 0.0));
    }

    #[test]
    fn fused_equals_reference_in_values_and_gradients(
        xs in prop::collection::vec(-2.5f64..2.5, 12),
        g in 1usize..7,
        k in 1usize..4,
    ) {
        let config = config(g, k);
        let x = Var::from_tensor(&Tensor::from_vec(xs, (4, 3), &Device::Cpu).unwrap()).unwrap();
        let grid = grid_tensor(&config, 3);
        let fused = features(x.as_tensor(), &grid, k, BaseActivation::Silu).unwrap();
        let reference = reference_features(x.as_tensor(), &grid, k, BaseActivation::Silu).unwrap();
        for (a, b) in to_vec(&fused).iter().zip(to_vec(&reference)) {
            prop_assert!((a - b).abs() < 1e-12, "{} vs {}", a, b);
        }
        let weights = Tensor::rand(-1.0, 1.0, fused.dims(), &Device::Cpu).unwrap();
        let grad_fused = (fused * &weights).unwrap().sum_all().unwrap().backward().unwrap();
        let grad_reference = (reference * &weights).unwrap().sum_all().unwrap().backward().unwrap();
        let (a, b) = (to_vec(grad_fused.get(&x).unwrap()), to_vec(grad_reference.get(&x).unwrap()));
        for (a, b) in a.iter().zip(&b) {
            prop_assert!((a - b).abs() < 1e-9, "{} vs {}", a, b);
        }
    }

    #[test]
    fn gradients_equal_central_differences(seed in any::<u64>(), xs in prop::collection::vec(-1.3f64..1.3, 6)) {
        let (layer, varmap) = layer(config(5, 3), 3, 2, seed);
        let x = Var::from_tensor(&Tensor::from_vec(xs.clone(), (2, 3), &Device::Cpu).unwrap()).unwrap();
        let loss = |x: &Tensor| layer.forward(x).unwrap().sqr().unwrap().sum_all().unwrap();
        let grads = loss(x.as_tensor()).backward().unwrap();
        let grad_x = to_vec(grads.get(&x).unwrap());
        let h = 1e-6;
        for j in 0..xs.len() {
            let shifted = |d: f64| {
                let mut v = xs.clone();
                v[j] += d;
                loss(&Tensor::from_vec(v, (2, 3), &Device::Cpu).unwrap()).to_scalar::<f64>().unwrap()
            };
            let numeric = (shifted(h) - shifted(-h)) / (2.0 * h);
            prop_assert!((numeric - grad_x[j]).abs() < 1e-5 * (1.0 + numeric.abs()), "x[{}]: {} vs {}", j, numeric, grad_x[j]);
        }
        // And with respect to a weight: the scaler of edge (0, 0).
        let data = varmap.data().lock().unwrap();
        let scaler = data.get("l.spline_scaler").unwrap().clone();
        drop(data);
        let grads = loss(x.as_tensor()).backward().unwrap();
        let analytic = to_vec(grads.get(&scaler).unwrap())[0];
        let original = scaler.as_tensor().copy().unwrap();
        let at = |d: f64| {
            let mut v = to_vec(&original);
            v[0] += d;
            scaler.set(&Tensor::from_vec(v, original.dims(), &Device::Cpu).unwrap()).unwrap();
            loss(x.as_tensor()).to_scalar::<f64>().unwrap()
        };
        let numeric = (at(h) - at(-h)) / (2.0 * h);
        prop_assert!((numeric - analytic).abs() < 1e-5 * (1.0 + numeric.abs()));
    }

    /// The f32 layer runs on the slice kernels (dense feature blocks of 48
    /// rows, the GEMM, rows split over threads); it must compute what the
    /// dense tensor-op reference computes, in value and in the gradient of
    /// every variable and of the input, on uniform grids (the closed-form
    /// cubic path among them) and on grids moved by `update_grid` (the
    /// general recursion), for batches across block edges.
    #[test]
    fn f32_kernels_equal_the_reference_in_values_and_gradients(
        seed in any::<u64>(),
        rows in 1usize..130,
        n_in in 1usize..6,
        n_out in 1usize..40,
        g in 1usize..7,
        k in 1usize..4,
        moved in any::<bool>(),
    ) {
        let config = config(g, k);
        let varmap = VarMap::new();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let vb = VarBuilder::from_varmap(&varmap, DType::F32, &Device::Cpu);
        let layer = KanLinear::init(&config, n_in, n_out, vb.pp("l"), &mut rng).unwrap();
        let draw = |n: usize, rng: &mut ChaCha8Rng| -> Vec<f32> { (0..n).map(|_| rand::Rng::random_range(rng, -1.6f32..1.6)).collect() };
        if moved {
            let sample = Tensor::from_vec(draw(64 * n_in, &mut rng), (64, n_in), &Device::Cpu).unwrap();
            layer.update_grid(&sample, 0.01).unwrap();
        }
        let x = Var::from_tensor(&Tensor::from_vec(draw(rows * n_in, &mut rng), (rows, n_in), &Device::Cpu).unwrap()).unwrap();
        let weight_values = draw(rows * n_out, &mut rng);
        let mean_abs_weight = weight_values.iter().map(|w| f64::from(w.abs())).sum::<f64>() / weight_values.len() as f64;
        let weights = Tensor::from_vec(weight_values, (rows, n_out), &Device::Cpu).unwrap();
        let fast = layer.forward(x.as_tensor()).unwrap();
        let reference = layer.forward_reference(x.as_tensor()).unwrap();
        let close = |a: &[f64], b: &[f64], floor: f64, what: &str| -> Result<(), TestCaseError> {
            let scale = b.iter().fold(floor, |m, v| m.max(v.abs()));
            for (i, (a, b)) in a.iter().zip(b).enumerate() {
                prop_assert!((a - b).abs() <= 1e-5 * scale, "{}[{}]: {} vs {} (scale {})", what, i, a, b, scale);
            }
            Ok(())
        };
        close(&to_vec(&fast), &to_vec(&reference), 1e-6, "y")?;
        let grads_fast = (fast * &weights).unwrap().sum_all().unwrap().backward().unwrap();
        let grads_reference = (reference * &weights).unwrap().sum_all().unwrap().backward().unwrap();
        let mut vars = layer.trainable_vars();
        vars.push(x.clone());
        // A gradient is a sum over rows of a weight times a derivative of
        // order one. Where that sum cancels (one edge over ~100 rows can give
        // a scaler's gradient orders of magnitude below its summands), both
        // f32 paths round the summands, not the sum, so the scale is never
        // below the summands' typical size; a wrong kernel is off by whole
        // summands.
        for (i, var) in vars.iter().enumerate() {
            close(&to_vec(grads_fast.get(var).unwrap()), &to_vec(grads_reference.get(var).unwrap()), mean_abs_weight, &format!("grad {i}"))?;
        }
    }

    #[test]
    fn update_grid_keeps_outputs_within_five_percent(seed in any::<u64>(), spread in 0.5f64..3.0) {
        let (layer, _varmap) = layer(config(5, 3), 4, 3, seed);
        let x = (Tensor::rand(-1.0, 1.0, (256, 4), &Device::Cpu).unwrap() * spread).unwrap();
        let before = to_vec(&layer.forward(&x).unwrap());
        layer.update_grid(&x, 0.01).unwrap();
        let after = to_vec(&layer.forward(&x).unwrap());
        let err: f64 = before.iter().zip(&after).map(|(a, b)| (a - b).powi(2)).sum::<f64>().sqrt();
        let norm: f64 = before.iter().map(|a| a * a).sum::<f64>().sqrt();
        prop_assert!(err <= 0.05 * norm, "relative change {}", err / norm);
    }
}

#[test]
fn snapshot_computes_the_same_function() {
    let varmap = VarMap::new();
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let vb = VarBuilder::from_varmap(&varmap, DType::F32, &Device::Cpu);
    let kan = Kan::init(&KanConfig::default(), &[6, 5, 3], vb.pp("k"), &mut rng).unwrap();
    let x = Tensor::rand(-1.5f32, 1.5f32, (4, 6), &Device::Cpu).unwrap();
    let (a, b) = (to_vec(&kan.forward(&x).unwrap()), to_vec(&kan.snapshot().unwrap().forward(&x).unwrap()));
    for (a, b) in a.iter().zip(&b) {
        assert!((a - b).abs() < 1e-6, "{a} vs {b}");
    }
}

#[test]
fn same_seed_same_network() {
    let make = |seed| {
        let varmap = VarMap::new();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let vb = VarBuilder::from_varmap(&varmap, DType::F32, &Device::Cpu);
        let kan = Kan::init(&KanConfig::default(), &[3, 4, 2], vb, &mut rng).unwrap();
        let x = Tensor::new(&[[0.1f32, -0.5, 0.9]], &Device::Cpu).unwrap();
        to_vec(&kan.forward(&x).unwrap())
    };
    assert_eq!(make(1), make(1));
    assert_ne!(make(1), make(2));
}

#[test]
fn regularization_loss_is_never_nan() {
    let (layer, varmap) = layer(config(5, 3), 3, 2, 0);
    let loss = layer.regularization_loss(1.0, 1.0).unwrap().to_scalar::<f64>().unwrap();
    assert!(loss.is_finite() && loss > 0.0);
    let zeros = Tensor::zeros((2, 3, 8), DType::F64, &Device::Cpu).unwrap();
    varmap.clone().set_one("l.spline_weight", &zeros).unwrap();
    let loss = layer.regularization_loss(1.0, 1.0).unwrap();
    assert_eq!(loss.to_scalar::<f64>().unwrap(), 0.0);
}

#[test]
fn config_errors_name_the_field() {
    let bad = KanConfig { grid_size: 0, ..KanConfig::default() };
    assert!(bad.validate().unwrap_err().to_string().contains("grid_size"));
    let bad = KanConfig { grid_range: (1.0, -1.0), ..KanConfig::default() };
    assert!(bad.validate().unwrap_err().to_string().contains("grid_range"));
}
