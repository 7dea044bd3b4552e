//! QMIX's defining property: the team value never decreases when one agent's
//! value increases (∂Q_tot/∂Q_i ≥ 0), for any state and weights.

use candle_core::{Device, Tensor};
use candle_nn::VarMap;
use proptest::prelude::*;
use qmix_mixer::{Mixer, MixerConfig, MixerForm, MixerKind, MixerShape, QmixMixer, VdnMixer};
use rand::SeedableRng;

fn mixer(seed: u64, n_agents: usize, state_len: usize) -> QmixMixer {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    QmixMixer::init(n_agents, state_len, 8, 16, &VarMap::new(), "", &Device::Cpu, &mut rng).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn qmix_gradient_is_non_negative(
        seed in any::<u64>(),
        qs in prop::collection::vec(-50f32..50.0, 4),
        state in prop::collection::vec(-1f32..1.0, 6),
    ) {
        let mixer = mixer(seed, 4, 6);
        let q = candle_core::Var::from_tensor(&Tensor::from_vec(qs, (1, 4), &Device::Cpu).unwrap()).unwrap();
        let s = Tensor::from_vec(state, (1, 6), &Device::Cpu).unwrap();
        let total = mixer.mix(q.as_tensor(), &s, None).unwrap().sum_all().unwrap();
        let grads = total.backward().unwrap();
        let dq = grads.get(q.as_tensor()).unwrap().flatten_all().unwrap().to_vec1::<f32>().unwrap();
        for g in dq {
            prop_assert!(g >= 0.0, "dQ_tot/dQ_i = {g}");
        }
    }

    #[test]
    fn qmix_is_monotone_in_each_agent(
        seed in any::<u64>(),
        qs in prop::collection::vec(-20f32..20.0, 3),
        agent_idx in 0usize..3,
        bump in 0f32..10.0,
    ) {
        let mixer = mixer(seed, 3, 5);
        let s = Tensor::from_vec(vec![0.3f32, -0.2, 0.9, 0.0, 0.5], (1, 5), &Device::Cpu).unwrap();
        let mut bumped = qs.clone();
        bumped[agent_idx] += bump;
        let value = |q: Vec<f32>| {
            let q = Tensor::from_vec(q, (1, 3), &Device::Cpu).unwrap();
            mixer.mix(&q, &s, None).unwrap().flatten_all().unwrap().to_vec1::<f32>().unwrap()[0]
        };
        prop_assert!(value(bumped) >= value(qs) - 1e-4);
    }

    #[test]
    fn vdn_equals_the_sum(qs in prop::collection::vec(-100f32..100.0, 12)) {
        let q = Tensor::from_vec(qs.clone(), (3, 4), &Device::Cpu).unwrap();
        let s = Tensor::zeros((3, 2), candle_core::DType::F32, &Device::Cpu).unwrap();
        let mixed = VdnMixer.mix(&q, &s, None).unwrap().flatten_all().unwrap().to_vec1::<f32>().unwrap();
        for (row, m) in mixed.iter().enumerate() {
            let sum: f32 = qs[row * 4..row * 4 + 4].iter().sum();
            prop_assert!((m - sum).abs() < 1e-3);
        }
    }

    #[test]
    fn the_agents_form_is_monotone_for_any_team_size(
        seed in any::<u64>(),
        n in 1usize..9,
        values in prop::collection::vec(-20f32..20.0, 8 * 4 + 8),
        state in prop::collection::vec(-1f32..1.0, 5),
    ) {
        let config = MixerConfig { embed: 8, hypernet_embed: 16, form: MixerForm::Agents };
        let shape = MixerShape { n_agents: n, state_len: 5, agent_input: 4 };
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let mixer = qmix_mixer::build(MixerKind::Qmix, &config, shape, &VarMap::new(), "", &Device::Cpu, &mut rng).unwrap();
        let (qs, features) = values.split_at(8);
        let q = candle_core::Var::from_tensor(&Tensor::from_vec(qs[..n].to_vec(), (1, n), &Device::Cpu).unwrap()).unwrap();
        let agents = Tensor::from_vec(features[..n * 4].to_vec(), (1, n, 4), &Device::Cpu).unwrap();
        let s = Tensor::from_vec(state, (1, 5), &Device::Cpu).unwrap();
        let total = mixer.mix(q.as_tensor(), &s, Some(&agents)).unwrap().sum_all().unwrap();
        let grads = total.backward().unwrap();
        let dq = grads.get(q.as_tensor()).unwrap().flatten_all().unwrap().to_vec1::<f32>().unwrap();
        for g in dq {
            prop_assert!(g >= 0.0, "dQ_tot/dQ_i = {g}");
        }
    }
}
