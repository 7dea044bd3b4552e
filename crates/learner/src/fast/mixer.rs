//! The three mixers on flat parameters, forward and backward by hand.
//!
//! QMIX's four hypernetwork first layers all read the state, so they are
//! one product `state · [W_w1 | W_b1 | W_wf | W_v]` (stored side by side,
//! transposed); the second layers follow pymarl's `QMixer`. In the agents
//! form (`mixer.form = "agents"`) the `W_w1` block of that product is each
//! transition's shared half of a per-agent first layer: every agent adds
//! its own features' product before the ReLU, so the per-agent weights
//! `[rows × E]` lie exactly where the slots form's `[batch × N·E]` do and
//! the mixing layer's code is one for both.

use fast_kernels::Mat;

use super::layout::Layout;
use super::mlp::{relu, relu_backward, relu_value, transpose};
use super::par::gemm;
use qmix_mixer::{MixerForm, MixerKind};

/// The agents form's per-agent half of the first layer.
#[derive(Debug, Clone)]
struct AgentPart {
    /// Floats of one agent's observation (the rows' stride).
    obs_len: usize,
    /// The observation's own columns, [start, end), in the order the
    /// weight's rows take them.
    own: Vec<(usize, usize)>,
    /// `hyper_w1.agents` transposed [k × He].
    w: usize,
}

/// Where QMIX's variables lie.
#[derive(Debug, Clone)]
pub(crate) struct Qmix {
    /// The slots form's team size (the agents form takes any).
    n_agents: usize,
    agents: Option<AgentPart>,
    state_len: usize,
    embed: usize,
    hyper: usize,
    /// [S × F] with F = He + E + He + E (hyper_w1.0, hyper_b1, hyper_w_final.0, value.0).
    first_w: usize,
    first_b: usize,
    /// hyper_w1.2 transposed [He × N·E] and its bias.
    w1_w: usize,
    w1_b: usize,
    /// hyper_w_final.2 transposed [He × E] and its bias.
    wf_w: usize,
    wf_b: usize,
    /// value.2 transposed [E × 1] and its bias.
    v_w: usize,
    v_b: usize,
}

/// A mixer kind with its parameters' places.
#[derive(Debug, Clone)]
pub(crate) enum FastMixer {
    None,
    Vdn,
    Qmix(Qmix),
}

/// What QMIX's training forward keeps for the backward pass.
#[derive(Debug, Default)]
pub(crate) struct MixerActs {
    /// [B × F] after the first layers (ReLU on the three hidden parts).
    first: Vec<f32>,
    /// Pre-abs hypernetwork outputs: [B × N·E] and [B × E].
    pre_w1: Vec<f32>,
    pre_wf: Vec<f32>,
    /// Pre-ELU mixing layer [B × E] and its output.
    pre_hidden: Vec<f32>,
    hidden: Vec<f32>,
    /// The agents form's per-agent hidden layer [rows × He], after the ReLU.
    agent_hidden: Vec<f32>,
}

/// Buffers of the backward pass.
#[derive(Debug, Default)]
pub(crate) struct MixerBuffers {
    d_first: Vec<f32>,
    d_pre_w1: Vec<f32>,
    d_pre_wf: Vec<f32>,
    dv: Vec<f32>,
    transposed: Vec<f32>,
    value: Vec<f32>,
    d_agent_hidden: Vec<f32>,
}

impl FastMixer {
    /// Appends the variables of the candle mixer named `prefix.*` to `layout`.
    /// `own_obs` are the observation's own columns (of `obs_len`), which the
    /// agents form reads.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        kind: MixerKind,
        config: &qmix_mixer::MixerConfig,
        n_agents: usize,
        state_len: usize,
        obs_len: usize,
        own_obs: &[(usize, usize)],
        prefix: &str,
        layout: &mut Layout,
    ) -> FastMixer {
        match kind {
            MixerKind::None => FastMixer::None,
            MixerKind::Vdn => FastMixer::Vdn,
            MixerKind::Qmix => {
                let (e, he, s) = (config.embed, config.hypernet_embed, state_len);
                // The agents form's hypernetwork gives one agent's E weights.
                let n = if config.form == MixerForm::Agents { 1 } else { n_agents };
                let name = |part: &str| format!("{prefix}.{part}");
                let f = he + e + he + e;
                let first_w = layout.reserve(s * f);
                let first_b = layout.reserve(f);
                let mut column = 0;
                for (part, width) in
                    [("hyper_w1.0", he), ("hyper_b1", e), ("hyper_w_final.0", he), ("value.0", e)]
                {
                    layout.transposed(name(&format!("{part}.weight")), width, s, first_w + column, f);
                    layout.copied(name(&format!("{part}.bias")), vec![width], first_b + column);
                    column += width;
                }
                let mut second = |part: &str, n_out: usize, n_in: usize| {
                    let w = layout.reserve(n_in * n_out);
                    layout.transposed(name(&format!("{part}.weight")), n_out, n_in, w, n_out);
                    let b = layout.reserve(n_out);
                    layout.copied(name(&format!("{part}.bias")), vec![n_out], b);
                    (w, b)
                };
                let (w1_w, w1_b) = second("hyper_w1.2", n * e, he);
                let (wf_w, wf_b) = second("hyper_w_final.2", e, he);
                let (v_w, v_b) = second("value.2", 1, e);
                let agents = (config.form == MixerForm::Agents).then(|| {
                    let own: Vec<(usize, usize)> = own_obs.iter().copied().filter(|(a, b)| b > a).collect();
                    let k: usize = own.iter().map(|(a, b)| b - a).sum();
                    let w = layout.reserve(k * he);
                    layout.transposed(name("hyper_w1.agents.weight"), he, k, w, he);
                    AgentPart { obs_len, own, w }
                });
                FastMixer::Qmix(Qmix {
                    n_agents,
                    agents,
                    state_len,
                    embed: e,
                    hyper: he,
                    first_w,
                    first_b,
                    w1_w,
                    w1_b,
                    wf_w,
                    wf_b,
                    v_w,
                    v_b,
                })
            }
        }
    }

    /// Columns of the mixed value for teams of `n_agents`.
    pub fn n_outputs(&self, n_agents: usize) -> usize {
        match self {
            FastMixer::None => n_agents,
            _ => 1,
        }
    }

    /// `q_tot` (`batch × n_outputs`) of the agents' values `qs` (`batch × n_agents`),
    /// their observations `obs` (`batch·n_agents × obs_len`) and the states.
    #[allow(clippy::too_many_arguments)]
    pub fn forward(
        &self,
        params: &[f32],
        qs: &[f32],
        obs: &[f32],
        state: &[f32],
        batch: usize,
        acts: &mut MixerActs,
        buffers: &mut MixerBuffers,
        q_tot: &mut Vec<f32>,
    ) {
        match self {
            FastMixer::None => {
                q_tot.clear();
                q_tot.extend_from_slice(qs);
            }
            FastMixer::Vdn => {
                let n = qs.len() / batch.max(1);
                q_tot.clear();
                q_tot.extend(qs.chunks_exact(n.max(1)).map(|row| row.iter().sum::<f32>()));
            }
            FastMixer::Qmix(m) => m.forward(params, qs, obs, state, batch, acts, buffers, q_tot),
        }
    }

    /// From `dq_tot` (`batch × n_outputs`): writes d loss / d qs into
    /// `d_qs`, and keeps in `buffers` what
    /// [`backward_weights`](Self::backward_weights) needs. The agents'
    /// backward needs only `d_qs`, so it can run beside the weights'.
    #[allow(clippy::too_many_arguments)]
    pub fn backward_agents(
        &self,
        qs: &[f32],
        batch: usize,
        acts: &MixerActs,
        dq_tot: &[f32],
        buffers: &mut MixerBuffers,
        d_qs: &mut Vec<f32>,
    ) {
        match self {
            FastMixer::None => {
                d_qs.clear();
                d_qs.extend_from_slice(dq_tot);
            }
            FastMixer::Vdn => {
                let n = qs.len() / batch.max(1);
                d_qs.clear();
                d_qs.extend(dq_tot.iter().flat_map(|&d| std::iter::repeat_n(d, n)));
            }
            FastMixer::Qmix(m) => m.backward_agents(qs, batch, acts, dq_tot, buffers, d_qs),
        }
    }

    /// Adds the mixer's parameter gradients to `grads`, which holds the
    /// variables from `base` on (the mixer's, after the agent's).
    #[allow(clippy::too_many_arguments)]
    pub fn backward_weights(
        &self,
        params: &[f32],
        obs: &[f32],
        state: &[f32],
        batch: usize,
        acts: &MixerActs,
        grads: &mut [f32],
        base: usize,
        buffers: &mut MixerBuffers,
    ) {
        if let FastMixer::Qmix(m) = self {
            m.backward_weights(params, obs, state, batch, acts, grads, base, buffers);
        }
    }
}

fn add_bias(out: &mut [f32], width: usize, stride: usize, rows: usize, bias: &[f32]) {
    for r in 0..rows {
        for (o, &b) in out[r * stride..r * stride + width].iter_mut().zip(bias) {
            *o += b;
        }
    }
}

/// A stored `Wᵀ` (`n_in × n_out`, row-major) transposed back into `out`
/// (`n_out × n_in`): the weight a layer's input gradient is taken through.
fn transpose_back(stored: &[f32], n_in: usize, n_out: usize, out: &mut Vec<f32>) {
    out.resize(n_out * n_in, 0.0);
    transpose(stored, n_in, n_out, out);
}

/// Σ over rows of a `rows × width` block (rows `stride` apart), added to `out`.
fn add_column_sums(block: &[f32], rows: usize, width: usize, stride: usize, out: &mut [f32]) {
    for r in 0..rows {
        for (o, &v) in out[..width].iter_mut().zip(&block[r * stride..r * stride + width]) {
            *o += v;
        }
    }
}

impl Qmix {
    fn width(&self) -> usize {
        2 * (self.hyper + self.embed)
    }

    /// Agents per transition: the slots form's, or as many as `qs` holds.
    fn team(&self, qs: &[f32], batch: usize) -> usize {
        match self.agents {
            None => self.n_agents,
            Some(_) => qs.len() / batch.max(1),
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn forward(
        &self,
        params: &[f32],
        qs: &[f32],
        obs: &[f32],
        state: &[f32],
        batch: usize,
        acts: &mut MixerActs,
        buffers: &mut MixerBuffers,
        q_tot: &mut Vec<f32>,
    ) {
        let (e, he, s, f) = (self.embed, self.hyper, self.state_len, self.width());
        let n = self.team(qs, batch);
        let (b1_at, wf_at, v_at) = (he, he + e, he + e + he);
        let MixerActs { first, pre_w1, pre_wf, pre_hidden, hidden, agent_hidden } = acts;
        first.resize(batch * f, 0.0);
        gemm(
            Mat::rows(state, batch, s, s),
            Mat::rows(&params[self.first_w..self.first_w + s * f], s, f, f),
            0.0,
            first,
            f,
        );
        add_bias(first, f, f, batch, &params[self.first_b..self.first_b + f]);
        // The agents form's W_w1 block stays before its ReLU: each agent adds its own half first.
        let relu_from = if self.agents.is_some() { he } else { 0 };
        // ReLU on the hidden layers of the three two-layer hypernetworks
        // (every column but the b1 block's), slice by slice so it vectorises.
        for row in first.chunks_exact_mut(f) {
            relu(&mut row[relu_from.min(b1_at)..b1_at]);
            relu(&mut row[wf_at..]);
        }
        pre_w1.resize(batch * n * e, 0.0);
        match &self.agents {
            None => {
                gemm(
                    Mat::rows(first, batch, he, f),
                    Mat::rows(&params[self.w1_w..self.w1_w + he * n * e], he, n * e, n * e),
                    0.0,
                    pre_w1,
                    n * e,
                );
                add_bias(pre_w1, n * e, n * e, batch, &params[self.w1_b..self.w1_b + n * e]);
            }
            Some(part) => {
                let rows = batch * n;
                agent_hidden.resize(rows * he, 0.0);
                let mut w_row = part.w;
                for (i, &(start, end)) in part.own.iter().enumerate() {
                    let len = end - start;
                    gemm(
                        Mat::rows(&obs[start..], rows, len, part.obs_len),
                        Mat::rows(&params[w_row..w_row + len * he], len, he, he),
                        if i == 0 { 0.0 } else { 1.0 },
                        agent_hidden,
                        he,
                    );
                    w_row += len * he;
                }
                for (r, row) in agent_hidden.chunks_exact_mut(he).enumerate() {
                    let shared = &first[(r / n) * f..(r / n) * f + he];
                    for (h, &s) in row.iter_mut().zip(shared) {
                        *h = relu_value(*h + s);
                    }
                }
                gemm(
                    Mat::rows(agent_hidden, rows, he, he),
                    Mat::rows(&params[self.w1_w..self.w1_w + he * e], he, e, e),
                    0.0,
                    pre_w1,
                    e,
                );
                add_bias(pre_w1, e, e, rows, &params[self.w1_b..self.w1_b + e]);
            }
        }
        pre_wf.resize(batch * e, 0.0);
        gemm(
            Mat::rows(&first[wf_at..], batch, he, f),
            Mat::rows(&params[self.wf_w..self.wf_w + he * e], he, e, e),
            0.0,
            pre_wf,
            e,
        );
        add_bias(pre_wf, e, e, batch, &params[self.wf_b..self.wf_b + e]);
        let value = &mut buffers.value;
        value.resize(batch, 0.0);
        gemm(
            Mat::rows(&first[v_at..], batch, e, f),
            Mat::rows(&params[self.v_w..self.v_w + e], e, 1, 1),
            0.0,
            value,
            1,
        );
        let v_bias = params[self.v_b];
        pre_hidden.resize(batch * e, 0.0);
        hidden.resize(batch * e, 0.0);
        q_tot.clear();
        for b in 0..batch {
            let (q, w1) = (&qs[b * n..(b + 1) * n], &pre_w1[b * n * e..(b + 1) * n * e]);
            let pre = &mut pre_hidden[b * e..(b + 1) * e];
            pre.copy_from_slice(&first[b * f + b1_at..b * f + b1_at + e]);
            for (agent, &qa) in q.iter().enumerate() {
                for (p, &w) in pre.iter_mut().zip(&w1[agent * e..(agent + 1) * e]) {
                    *p += qa * w.abs();
                }
            }
            let h = &mut hidden[b * e..(b + 1) * e];
            let mut total = value[b] + v_bias;
            for ((h, &p), &wf) in h.iter_mut().zip(pre.iter()).zip(&pre_wf[b * e..(b + 1) * e]) {
                *h = if p > 0.0 { p } else { p.exp() - 1.0 };
                total += *h * wf.abs();
            }
            q_tot.push(total);
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn backward_agents(
        &self,
        qs: &[f32],
        batch: usize,
        acts: &MixerActs,
        dq_tot: &[f32],
        buffers: &mut MixerBuffers,
        d_qs: &mut Vec<f32>,
    ) {
        let (e, he, f) = (self.embed, self.hyper, self.width());
        let n = self.team(qs, batch);
        let b1_at = he;
        let MixerActs { pre_w1, pre_wf, pre_hidden, hidden, .. } = acts;
        let MixerBuffers { d_first, d_pre_w1, d_pre_wf, dv, .. } = buffers;
        d_first.clear();
        d_first.resize(batch * f, 0.0);
        d_pre_w1.resize(batch * n * e, 0.0);
        d_pre_wf.resize(batch * e, 0.0);
        dv.resize(batch, 0.0);
        d_qs.clear();
        d_qs.resize(batch * n, 0.0);
        // |x|' as candle's reference takes it: +1 at 0 too.
        let sign = |x: f32| if x >= 0.0 { 1.0 } else { -1.0 };
        for b in 0..batch {
            let dq = dq_tot[b];
            dv[b] = dq;
            let (pre, h) = (&pre_hidden[b * e..(b + 1) * e], &hidden[b * e..(b + 1) * e]);
            let pwf = &pre_wf[b * e..(b + 1) * e];
            let d_b1 = &mut d_first[b * f + b1_at..b * f + b1_at + e];
            for j in 0..e {
                d_pre_wf[b * e + j] = dq * h[j] * sign(pwf[j]);
                let d_hidden = dq * pwf[j].abs();
                // ELU'(p) = 1 for p > 0, else e^p.
                d_b1[j] = d_hidden * if pre[j] > 0.0 { 1.0 } else { pre[j].exp() };
            }
            let w1 = &pre_w1[b * n * e..(b + 1) * n * e];
            for agent in 0..n {
                let qa = qs[b * n + agent];
                for j in 0..e {
                    let w = w1[agent * e + j];
                    d_pre_w1[b * n * e + agent * e + j] = qa * d_b1[j] * sign(w);
                }
            }
            // Each agent's sum over j, in order of j, four agents' chains
            // side by side: one chain alone waited on each add's latency.
            let d_q = &mut d_qs[b * n..(b + 1) * n];
            for (group, d_q) in d_q.chunks_mut(4).enumerate() {
                let mut sums = [0f32; 4];
                for (j, &d) in d_b1.iter().enumerate() {
                    for (k, sum) in sums.iter_mut().enumerate().take(d_q.len()) {
                        *sum += d * w1[(4 * group + k) * e + j].abs();
                    }
                }
                d_q.copy_from_slice(&sums[..d_q.len()]);
            }
        }
    }

    #[allow(clippy::too_many_arguments)]
    #[allow(clippy::too_many_arguments)]
    fn backward_weights(
        &self,
        params: &[f32],
        obs: &[f32],
        state: &[f32],
        batch: usize,
        acts: &MixerActs,
        grads: &mut [f32],
        base: usize,
        buffers: &mut MixerBuffers,
    ) {
        let (e, he, s, f) = (self.embed, self.hyper, self.state_len, self.width());
        let (wf_at, v_at) = (he + e, he + e + he);
        let first = &acts.first;
        let MixerBuffers { d_first, d_pre_w1, d_pre_wf, dv, transposed, d_agent_hidden, .. } = buffers;
        let n = d_pre_w1.len() / (batch * e).max(1);
        if let Some(part) = &self.agents {
            self.backward_agent_part(
                part,
                params,
                obs,
                batch,
                n,
                acts,
                grads,
                base,
                d_first,
                d_pre_w1,
                transposed,
                d_agent_hidden,
            );
        }
        // Second layers: weights (A = hidden activations, transposed), biases, and their inputs' gradients.
        let slots = self.agents.is_none().then_some((0, he, self.w1_w, self.w1_b, n * e, &d_pre_w1[..]));
        let parts =
            [(wf_at, he, self.wf_w, self.wf_b, e, &d_pre_wf[..]), (v_at, e, self.v_w, self.v_b, 1, &dv[..])];
        for (column, n_in, w, bias, n_out, delta) in slots.into_iter().chain(parts) {
            gemm(
                Mat::transposed(&first[column..], batch, n_in, f),
                Mat::rows(delta, batch, n_out, n_out),
                1.0,
                &mut grads[w - base..w - base + n_in * n_out],
                n_out,
            );
            add_column_sums(delta, batch, n_out, n_out, &mut grads[bias - base..bias - base + n_out]);
            // d input = delta · W, W = the stored Wᵀ transposed back ([n_out × n_in]).
            transpose_back(&params[w..w + n_in * n_out], n_in, n_out, transposed);
            gemm(
                Mat::rows(delta, batch, n_out, n_out),
                Mat::rows(transposed, n_out, n_in, n_in),
                0.0,
                &mut d_first[column..],
                f,
            );
            // Through the ReLU (its output is `first`).
            for b in 0..batch {
                let at = b * f + column..b * f + column + n_in;
                relu_backward(&mut d_first[at.clone()], &first[at]);
            }
        }
        // The fused first layer.
        gemm(
            Mat::transposed(state, batch, s, s),
            Mat::rows(d_first, batch, f, f),
            1.0,
            &mut grads[self.first_w - base..self.first_w - base + s * f],
            f,
        );
        add_column_sums(d_first, batch, f, f, &mut grads[self.first_b - base..self.first_b - base + f]);
    }

    /// The agents form's per-agent first layer: the gradients of
    /// `hyper_w1.2`, of `hyper_w1.agents`, and of the shared half's
    /// pre-activation (each transition's agents summed) into `d_first`.
    #[allow(clippy::too_many_arguments)]
    fn backward_agent_part(
        &self,
        part: &AgentPart,
        params: &[f32],
        obs: &[f32],
        batch: usize,
        n: usize,
        acts: &MixerActs,
        grads: &mut [f32],
        base: usize,
        d_first: &mut [f32],
        d_pre_w1: &[f32],
        transposed: &mut Vec<f32>,
        d_agent_hidden: &mut Vec<f32>,
    ) {
        let (e, he, f) = (self.embed, self.hyper, self.width());
        let rows = batch * n;
        let hidden = &acts.agent_hidden;
        gemm(
            Mat::transposed(hidden, rows, he, he),
            Mat::rows(d_pre_w1, rows, e, e),
            1.0,
            &mut grads[self.w1_w - base..self.w1_w - base + he * e],
            e,
        );
        add_column_sums(d_pre_w1, rows, e, e, &mut grads[self.w1_b - base..self.w1_b - base + e]);
        transpose_back(&params[self.w1_w..self.w1_w + he * e], he, e, transposed);
        d_agent_hidden.resize(rows * he, 0.0);
        gemm(Mat::rows(d_pre_w1, rows, e, e), Mat::rows(transposed, e, he, he), 0.0, d_agent_hidden, he);
        relu_backward(d_agent_hidden, hidden);
        let mut w_row = part.w;
        for &(start, end) in &part.own {
            let len = end - start;
            gemm(
                Mat::transposed(&obs[start..], rows, len, part.obs_len),
                Mat::rows(d_agent_hidden, rows, he, he),
                1.0,
                &mut grads[w_row - base..w_row - base + len * he],
                he,
            );
            w_row += len * he;
        }
        for (r, d) in d_agent_hidden.chunks_exact(he).enumerate() {
            for (out, &v) in d_first[(r / n) * f..(r / n) * f + he].iter_mut().zip(d) {
                *out += v;
            }
        }
    }
}
