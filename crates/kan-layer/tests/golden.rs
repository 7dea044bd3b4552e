//! The layer against efficient-kan's formula, on a fixture made by an
//! independent numpy implementation (`fixtures/make_golden.py`).

use std::collections::HashMap;

use candle_core::{DType, Device, Module, Tensor};
use candle_nn::VarBuilder;
use kan_layer::{KanConfig, KanLinear};
use serde_json::Value;

fn floats(fixture: &Value, key: &str) -> Vec<f32> {
    fixture[key].as_array().unwrap().iter().map(|v| v.as_f64().unwrap() as f32).collect()
}

#[test]
fn matches_efficient_kan_to_1e_5() {
    let text = include_str!("fixtures/golden.json");
    let fixture: Value = serde_json::from_str(text).unwrap();
    let n = |key: &str| fixture[key].as_u64().unwrap() as usize;
    let (n_in, n_out, g, k) = (n("n_in"), n("n_out"), n("grid_size"), n("spline_order"));
    let device = Device::Cpu;
    let tensor =
        |key: &str, shape: &[usize]| Tensor::from_vec(floats(&fixture, key), shape, &device).unwrap();
    let tensors = HashMap::from([
        ("grid".to_string(), tensor("grid", &[n_in, g + 2 * k + 1])),
        ("base_weight".to_string(), tensor("base_weight", &[n_out, n_in])),
        ("spline_weight".to_string(), tensor("spline_weight", &[n_out, n_in, g + k])),
        ("spline_scaler".to_string(), tensor("spline_scaler", &[n_out, n_in])),
    ]);
    let config = KanConfig { grid_size: g, spline_order: k, ..KanConfig::default() };
    let layer =
        KanLinear::new(&config, n_in, n_out, VarBuilder::from_tensors(tensors, DType::F32, &device)).unwrap();
    let input = tensor("input", &[floats(&fixture, "input").len() / n_in, n_in]);
    let expected = floats(&fixture, "output");
    for output in [layer.forward(&input).unwrap(), layer.forward_reference(&input).unwrap()] {
        let got: Vec<f32> = output.flatten_all().unwrap().to_vec1().unwrap();
        assert_eq!(got.len(), expected.len());
        for (i, (a, b)) in got.iter().zip(&expected).enumerate() {
            assert!((a - b).abs() <= 1e-5, "output {i}: {a} vs {b}");
        }
    }
}
