//! The public API as an outside project uses it: every way of putting weights
//! and grids in place gives the same function, `update_grid` works in place,
//! bad input is refused with a `KanError`, and errors convert both ways.

use std::collections::HashMap;
use std::path::PathBuf;

use kan_layer::candle_core::{DType, Device, Module, Tensor, Var};
use kan_layer::candle_nn::{AdamW, Optimizer, ParamsAdamW, VarBuilder, VarMap};
use kan_layer::{BaseActivation, Kan, KanConfig, KanError, KanLinear, META_TENSOR};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

const WIDTHS: [usize; 3] = [3, 6, 2];

fn config() -> KanConfig {
    KanConfig::new()
}

fn to_vec(t: &Tensor) -> Vec<f32> {
    t.flatten_all().unwrap().to_vec1().unwrap()
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kan-api-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A network trained a little, with its grids moved to wide data, so that
/// its grids are no longer the uniform ones any fresh network starts with.
fn trained(varmap: &VarMap) -> Kan {
    let vb = VarBuilder::from_varmap(varmap, DType::F32, &Device::Cpu);
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let kan = Kan::init(&config(), &WIDTHS, vb.pp("kan"), &mut rng).unwrap();
    let x = (Tensor::rand(-1f32, 1f32, (200, 3), &Device::Cpu).unwrap() * 2.5).unwrap();
    let mut opt =
        AdamW::new(kan.trainable_vars(), ParamsAdamW { lr: 1e-2, weight_decay: 0.0, ..Default::default() })
            .unwrap();
    for step in 0..40 {
        if step == 20 {
            kan.update_grid(&x, 0.01).unwrap();
        }
        let loss = kan.forward(&x).unwrap().sin().unwrap().sqr().unwrap().mean_all().unwrap();
        opt.backward_step(&loss).unwrap();
    }
    kan
}

fn probe() -> Tensor {
    (Tensor::rand(-1f32, 1f32, (17, 3), &Device::Cpu).unwrap() * 3.0).unwrap()
}

#[test]
fn every_loading_route_gives_the_trained_function() {
    let varmap = VarMap::new();
    let kan = trained(&varmap);
    let x = probe();
    let expected = to_vec(&kan.forward(&x).unwrap());
    let dir = scratch("routes");
    let path = dir.join("varmap.safetensors");
    varmap.save(&path).unwrap();

    // Kan::init into a fresh VarMap, then candle's varmap.load.
    let mut fresh = VarMap::new();
    let vb = VarBuilder::from_varmap(&fresh, DType::F32, &Device::Cpu);
    let mut rng = ChaCha8Rng::seed_from_u64(99);
    let from_init = Kan::init(&config(), &WIDTHS, vb.pp("kan"), &mut rng).unwrap();
    let before_load = to_vec(&from_init.forward(&x).unwrap());
    assert_ne!(before_load, expected);
    fresh.load(&path).unwrap();
    assert_eq!(to_vec(&from_init.forward(&x).unwrap()), expected, "Kan::init + VarMap::load");

    // Kan::new over an empty VarMap (candle's own initial values), then load.
    let mut empty = VarMap::new();
    let from_new =
        Kan::new(&config(), &WIDTHS, VarBuilder::from_varmap(&empty, DType::F32, &Device::Cpu).pp("kan"))
            .unwrap();
    empty.load(&path).unwrap();
    assert_eq!(to_vec(&from_new.forward(&x).unwrap()), expected, "Kan::new + VarMap::load");

    // VarBuilder::from_tensors over the file's tensors.
    let tensors = kan_layer::candle_core::safetensors::load(&path, &Device::Cpu).unwrap();
    let from_tensors =
        Kan::new(&config(), &WIDTHS, VarBuilder::from_tensors(tensors, DType::F32, &Device::Cpu).pp("kan"))
            .unwrap();
    assert_eq!(to_vec(&from_tensors.forward(&x).unwrap()), expected, "VarBuilder::from_tensors");

    // Kan::save / Kan::load: config and widths from the file.
    let own = dir.join("kan.safetensors");
    kan.save(&own).unwrap();
    let loaded = Kan::load(&own, &Device::Cpu).unwrap();
    assert_eq!(loaded.widths(), &WIDTHS);
    assert_eq!(loaded.config(), &config());
    assert_eq!(to_vec(&loaded.forward(&x).unwrap()), expected, "Kan::save + Kan::load");

    // The snapshot of a loaded network uses the loaded grid too.
    let snapshot = from_init.snapshot().unwrap();
    let got = to_vec(&snapshot.forward(&x).unwrap());
    for (a, b) in got.iter().zip(&expected) {
        assert!((a - b).abs() <= 1e-5, "snapshot {a} vs {b}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_grid_set_through_the_var_map_is_used_at_once() {
    let varmap = VarMap::new();
    let vb = VarBuilder::from_varmap(&varmap, DType::F32, &Device::Cpu);
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let layer = KanLinear::init(&config(), 2, 1, vb.pp("l"), &mut rng).unwrap();
    let mut varmap = varmap;
    let x = Tensor::new(&[[0.3f32, -0.7]], &Device::Cpu).unwrap();
    let before = to_vec(&layer.forward(&x).unwrap());
    // Shift every knot by +1: the same spline, moved right.
    let grid = (layer.grid() + 1.0).unwrap();
    varmap.set_one("l.grid", &grid).unwrap();
    let after = to_vec(&layer.forward(&x).unwrap());
    let reference = to_vec(&layer.forward_reference(&x).unwrap());
    assert_ne!(before, after);
    for (a, b) in after.iter().zip(&reference) {
        assert!((a - b).abs() < 1e-5, "fused {a} vs reference {b} after the grid changed");
    }
}

#[test]
fn update_grid_sets_the_var_maps_variables_in_place() {
    let varmap = VarMap::new();
    let vb = VarBuilder::from_varmap(&varmap, DType::F32, &Device::Cpu);
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let layer = KanLinear::init(&config().with_standalone_scaler(false), 3, 2, vb.pp("l"), &mut rng).unwrap();
    let trainable_before: Vec<_> = layer.trainable_vars().iter().map(|v| v.id()).collect();
    let x = (Tensor::rand(-1f32, 1f32, (64, 3), &Device::Cpu).unwrap() * 2.0).unwrap();
    layer.update_grid(&x, 0.01).unwrap();
    let trainable_after: Vec<_> = layer.trainable_vars().iter().map(|v| v.id()).collect();
    assert_eq!(trainable_before, trainable_after, "the optimiser's variables stay the layer's");
    let data = varmap.data().lock().unwrap();
    assert_eq!(to_vec(&data["l.grid"]), to_vec(layer.grid()), "the VarMap holds the new grid");
    let spline = data["l.spline_weight"].clone();
    drop(data);
    // Zeroing the VarMap's spline weight now changes the layer's output.
    let before = to_vec(&layer.forward(&x).unwrap());
    spline.set(&spline.zeros_like().unwrap()).unwrap();
    assert_ne!(before, to_vec(&layer.forward(&x).unwrap()));
}

#[test]
fn update_grid_refuses_non_finite_samples_and_changes_nothing() {
    let varmap = VarMap::new();
    let vb = VarBuilder::from_varmap(&varmap, DType::F32, &Device::Cpu);
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let kan = Kan::init(&config(), &[2, 3], vb, &mut rng).unwrap();
    let grid = to_vec(kan.layers()[0].grid());
    for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        let x = Tensor::new(&[[0.1f32, 0.2], [0.3, bad]], &Device::Cpu).unwrap();
        let err = kan.update_grid(&x, 0.01).unwrap_err();
        assert!(matches!(err, KanError::NonFinite { sample: 1, input: 1, .. }), "{bad}: {err}");
        assert_eq!(to_vec(kan.layers()[0].grid()), grid);
    }
    let x = Tensor::new(&[[0.1f32, 0.2]], &Device::Cpu).unwrap();
    assert!(
        kan.forward(&x)
            .unwrap()
            .flatten_all()
            .unwrap()
            .to_vec1::<f32>()
            .unwrap()
            .iter()
            .all(|v| v.is_finite())
    );
}

#[test]
fn bad_widths_and_dtypes_are_errors_not_panics() {
    let varmap = VarMap::new();
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    for widths in [&[0, 3][..], &[3, 0], &[4], &[], &[2, 0, 2]] {
        let vb = VarBuilder::from_varmap(&varmap, DType::F32, &Device::Cpu);
        let err = Kan::init(&config(), widths, vb, &mut rng).unwrap_err();
        assert!(matches!(err, KanError::Widths { .. }), "{widths:?}: {err}");
    }
    for dtype in [DType::F16, DType::BF16, DType::U8] {
        let vb = VarBuilder::from_varmap(&varmap, dtype, &Device::Cpu);
        let err = Kan::init(&config(), &[2, 2], vb, &mut rng).unwrap_err();
        assert!(matches!(err, KanError::UnsupportedDtype(d) if d == dtype), "{dtype:?}: {err}");
        assert!(err.to_string().contains("f32 or f64"));
    }
    let err = Kan::init(
        &config().with_grid_size(0),
        &[2, 2],
        VarBuilder::zeros(DType::F32, &Device::Cpu),
        &mut rng,
    )
    .unwrap_err();
    assert!(err.to_string().contains("grid_size"), "{err}");
    // A wrong input width is an error of the forward pass, with the shape.
    let kan = Kan::init(&config(), &[2, 2], VarBuilder::zeros(DType::F32, &Device::Cpu), &mut rng).unwrap();
    let err = kan.forward(&Tensor::zeros((1, 5), DType::F32, &Device::Cpu).unwrap()).unwrap_err();
    assert!(err.to_string().contains("expected input of 2 features"), "{err}");
}

#[test]
fn trainable_vars_hold_exactly_the_parameters() {
    let varmap = VarMap::new();
    let vb = VarBuilder::from_varmap(&varmap, DType::F32, &Device::Cpu);
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    let kan = Kan::init(&config(), &[5, 3, 2], vb, &mut rng).unwrap();
    let trained: usize = kan.trainable_vars().iter().map(|v| v.elem_count()).sum();
    assert_eq!(trained, kan.n_params());
    let all: usize = varmap.all_vars().iter().map(|v| v.elem_count()).sum();
    let grids: usize = kan.layers().iter().map(|l| l.grid().elem_count()).sum();
    assert_eq!(all, trained + grids, "the VarMap holds the grids besides");
    // Over a non-VarMap builder the layer still owns trainable variables.
    let own =
        Kan::init(&config(), &[5, 3, 2], VarBuilder::zeros(DType::F32, &Device::Cpu), &mut rng).unwrap();
    assert_eq!(own.trainable_vars().iter().map(|v| v.elem_count()).sum::<usize>(), own.n_params());
}

#[test]
fn the_config_round_trips_through_serde_and_the_builders() {
    let config = KanConfig::new()
        .with_grid_size(7)
        .with_spline_order(2)
        .with_grid_range(-2.0, 3.0)
        .with_scale_noise(0.2)
        .with_scale_base(0.5)
        .with_scale_spline(2.0)
        .with_standalone_scaler(false)
        .with_base_activation(BaseActivation::Identity)
        .with_grid_eps(0.5);
    let json = serde_json::to_string(&config).unwrap();
    assert!(json.contains("\"base_activation\":\"identity\""), "{json}");
    let back: KanConfig = serde_json::from_str(&json).unwrap();
    assert_eq!(back, config);
    // Absent fields take the defaults; unknown ones are refused by name.
    let partial: KanConfig = serde_json::from_str(r#"{"grid_size": 9}"#).unwrap();
    assert_eq!(partial, KanConfig::new().with_grid_size(9));
    let err = serde_json::from_str::<KanConfig>(r#"{"grid_sise": 9}"#).unwrap_err();
    assert!(err.to_string().contains("grid_sise"));
}

#[test]
fn a_file_without_the_meta_tensor_is_refused_by_kan_load() {
    let dir = scratch("meta");
    let path = dir.join("plain.safetensors");
    let tensors: HashMap<String, Tensor> =
        [("x".to_string(), Tensor::zeros(3, DType::F32, &Device::Cpu).unwrap())].into();
    kan_layer::candle_core::safetensors::save(&tensors, &path).unwrap();
    let err = Kan::load(&path, &Device::Cpu).unwrap_err();
    assert!(err.to_string().contains(META_TENSOR) && err.to_string().contains("plain.safetensors"), "{err}");
    let err = Kan::load(dir.join("missing.safetensors"), &Device::Cpu).unwrap_err();
    assert!(err.to_string().contains("missing.safetensors"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `?` on a `KanError` inside a function returning candle's result, and on
/// a candle error inside one returning `KanError`.
#[test]
fn errors_convert_both_ways() {
    fn candle_side() -> kan_layer::candle_core::Result<usize> {
        let mut rng = ChaCha8Rng::seed_from_u64(0);
        let kan =
            Kan::init(&KanConfig::new(), &[0, 1], VarBuilder::zeros(DType::F32, &Device::Cpu), &mut rng)?;
        Ok(kan.n_params())
    }
    fn kan_side() -> Result<Tensor, KanError> {
        Ok(Tensor::zeros((2, 2), DType::F32, &Device::Cpu)?.matmul(&Tensor::zeros(
            (3, 3),
            DType::F32,
            &Device::Cpu,
        )?)?)
    }
    assert!(candle_side().unwrap_err().to_string().contains("widths"));
    assert!(matches!(kan_side().unwrap_err(), KanError::Candle(_)));
    let var = Var::zeros(1, DType::F32, &Device::Cpu).unwrap();
    assert_eq!(var.elem_count(), 1);
}

#[cfg(unix)]
#[test]
fn a_saved_network_gets_the_mode_of_any_new_file() {
    use std::os::unix::fs::PermissionsExt;
    let dir = scratch("mode");
    let varmap = VarMap::new();
    let vb = VarBuilder::from_varmap(&varmap, DType::F32, &Device::Cpu);
    let kan = Kan::init(&config(), &WIDTHS, vb.pp("kan"), &mut ChaCha8Rng::seed_from_u64(1)).unwrap();
    let (saved, plain) = (dir.join("kan.safetensors"), dir.join("plain.txt"));
    kan.save(&saved).unwrap();
    std::fs::write(&plain, b"x").unwrap();
    let mode = |p: &PathBuf| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode(&saved), mode(&plain), "safetensors' private temporary mode leaked");
    // A file the user chose a mode for keeps it.
    std::fs::set_permissions(&saved, std::fs::Permissions::from_mode(0o640)).unwrap();
    kan.save(&saved).unwrap();
    assert_eq!(mode(&saved), 0o640);
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn grids_past_the_bound_are_refused_and_large_ones_initialise_quickly() {
    let err = KanConfig::new().with_grid_size(10_000).validate().unwrap_err();
    assert!(err.to_string().contains("grid_size must be in 1..=1000"), "{err}");
    // The largest grid initialises without the dense least squares' cubic
    // cost (which took minutes at this size).
    let varmap = VarMap::new();
    let vb = VarBuilder::from_varmap(&varmap, DType::F32, &Device::Cpu);
    let big = KanConfig::new().with_grid_size(KanConfig::MAX_GRID_SIZE);
    let kan = Kan::init(&big, &[16, 4], vb.pp("kan"), &mut ChaCha8Rng::seed_from_u64(2)).unwrap();
    let x = Tensor::rand(-1f32, 1f32, (5, 16), &Device::Cpu).unwrap();
    assert!(to_vec(&kan.forward(&x).unwrap()).iter().all(|v| v.is_finite()));
}
