//! The fast training path: the learner update and acting over flat `f32`
//! buffers, with hand-written forward and backward passes, instead of
//! candle's tensor graph.
//!
//! Why: an update is ~0.2 GFLOP of small, skinny products plus dozens of
//! element-wise steps; through candle each step allocates a tensor and
//! walks it once more, and its GEMM uses AVX2 only, so the update ran at a
//! fifth of the core's speed. Here every buffer is allocated once, the
//! products use [`fast_kernels`] (AVX-512 where the CPU has it), the online
//! and target agents read `next_obs` in one pass, and Adam with the global
//! norm clip is one loop over one contiguous parameter buffer.
//!
//! The candle networks stay: they draw the initial weights, name the
//! tensors of checkpoints, and are the reference this path is tested
//! against (`tests/fast_path.rs`: values and gradients of every parameter,
//! every agent network × mixer). [`Layout`] maps each named candle
//! variable into the flat buffer, so a checkpoint written by either path
//! loads into the other.

mod kan;
mod layout;
mod mixer;
mod mlp;
mod par;
#[cfg(test)]
mod tests;

use candle_core::Tensor;
use candle_nn::VarMap;
use env_grid::N_ACTIONS;
use fast_kernels::{AdamStep, adam_step, sum_of_squares};

use crate::LearnerError;
use crate::acting::masked_argmax;
use crate::agent::{agent_widths, kan_config};
use crate::config::{AgentKind, LearnerConfig};
use crate::profile::{Laps, Phase, Profile};
use crate::replay::Sample;
use crate::shapes::NetworkShapes;
use crate::stats::UpdateStats;
use kan::{KanActs, KanBuffers, KanFused, KanNet};
pub(crate) use layout::Layout;
use mixer::{FastMixer, MixerActs, MixerBuffers};
use mlp::{Mlp, MlpActs};

/// The agent network on flat parameters.
// The KAN variant is the larger (its first layer's split and config held
// inline); a learner holds two agents, online and target, so boxing would
// save a few hundred bytes and add an indirection to every pass.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
pub(crate) enum FastAgent {
    Mlp(Mlp),
    Kan(KanNet),
}

/// Buffers of the agent passes.
#[derive(Debug, Default)]
pub(crate) struct AgentBuffers {
    mlp_hidden: [Vec<f32>; 2],
    mlp_backward: [Vec<f32>; 3],
    mlp_acts: MlpActs,
    kan: KanBuffers,
    kan_acts: KanActs,
    /// The KAN's fused weights of the online and target parameters.
    kan_fused: KanFused,
    kan_fused_target: KanFused,
    /// Which online parameters `kan_fused` was built from (`None`: stale).
    kan_fused_version: Option<u64>,
    /// Whether `kan_fused_target` was built from the current target parameters.
    kan_fused_target_fresh: bool,
}

/// The agent network of `config` for observations of `obs_len`, with its
/// variables (named as the candle network names them under `prefix`)
/// appended to `layout`; a KAN's knots come from the tensors `get` finds.
pub(crate) fn fast_agent(
    config: &LearnerConfig,
    obs_len: usize,
    prefix: &str,
    layout: &mut Layout,
    get: &dyn Fn(&str) -> Option<Tensor>,
) -> Result<FastAgent, LearnerError> {
    let widths = agent_widths(config.agent_kind(), &config.agent, obs_len);
    Ok(match config.agent_kind() {
        AgentKind::Mlp => FastAgent::Mlp(Mlp::new(&widths, prefix, layout)),
        AgentKind::Kan => {
            FastAgent::Kan(KanNet::new(&kan_config(&config.agent), &widths, prefix, layout, get)?)
        }
    })
}

impl FastAgent {
    /// Lets the agent compute what depends only on observation columns
    /// `shared` once per group of `group` consecutive rows that agree there,
    /// and look up what the `discrete` columns add (a KAN's first layer; an
    /// MLP's first product does not split, so it ignores this).
    pub fn split_columns(
        &mut self,
        shared: std::ops::Range<usize>,
        discrete: &[std::ops::Range<usize>],
        group: usize,
    ) -> Result<(), LearnerError> {
        match self {
            FastAgent::Mlp(_) => Ok(()),
            FastAgent::Kan(kan) => kan.split_first_layer(shared, discrete, group),
        }
    }

    /// Rows per transition from now on (the KAN's first layer computes the
    /// columns a transition's agents share once per group).
    pub fn set_group(&mut self, n_agents: usize) {
        if let FastAgent::Kan(kan) = self {
            kan.set_group(n_agents);
        }
    }

    /// Action values (`rows × 9`) of `rows` observations with parameters
    /// `params` at `version` (fused KAN weights are rebuilt only when the
    /// version changes).
    pub fn infer(
        &self,
        params: &[f32],
        version: u64,
        x: &[f32],
        rows: usize,
        buffers: &mut AgentBuffers,
        q: &mut Vec<f32>,
    ) {
        match self {
            FastAgent::Mlp(mlp) => mlp.infer(params, x, rows, &mut buffers.mlp_hidden, q),
            FastAgent::Kan(kan) => {
                if buffers.kan_fused_version != Some(version) {
                    kan.fuse(params, &mut buffers.kan_fused);
                    buffers.kan_fused_version = Some(version);
                }
                kan.infer(&buffers.kan_fused, x, rows, &mut buffers.kan, q);
            }
        }
    }
}

/// Buffers of one update, kept between updates.
#[derive(Debug, Default)]
struct UpdateBuffers {
    agent: AgentBuffers,
    next: NextSide,
    /// The online side's share of the double-Q targets on two threads.
    next_tail: NextSide,
    lead: Lead,
    mixer_acts: MixerActs,
    mixer: MixerBuffers,
    q_taken: Vec<f32>,
    q_tot: Vec<f32>,
    dq_tot: Vec<f32>,
    d_qs: Vec<f32>,
    /// Each transition's mean absolute TD error of the last loss.
    td_errors: Vec<f32>,
}

/// The double-Q targets' buffers: the next observations through the
/// online and target agents, the target mixer's pass, the mixed values.
#[derive(Debug, Default)]
struct NextSide {
    mlp_pair: [Vec<f32>; 3],
    mlp_fused: Vec<f32>,
    kan: KanBuffers,
    online: Vec<f32>,
    target: Vec<f32>,
    best: Vec<u32>,
    target_qs: Vec<f32>,
    mixer_acts: MixerActs,
    mixer: MixerBuffers,
    tot: Vec<f32>,
}

/// The share of a batch's double-Q targets the next side computes when the
/// forward sides run side by side, moved after every update towards equal
/// times (the sides' results do not depend on it).
#[derive(Debug)]
struct Lead {
    share: f64,
}

impl Default for Lead {
    fn default() -> Self {
        Lead { share: 0.8 }
    }
}

impl Lead {
    fn transitions(&self, batch: usize) -> usize {
        ((batch as f64 * self.share).round() as usize).clamp(1, batch)
    }

    /// Moves the share a step towards the side that finished first.
    fn adjust(&mut self, next_s: f64, online_s: f64) {
        let step = if next_s > online_s { -0.01 } else { 0.01 };
        self.share = (self.share + step).clamp(0.3, 1.0);
    }
}

/// Rows (agents × transitions) from which the two forward sides of an
/// update run on two threads: below it a hand-over costs more than it saves.
const PARALLEL_ROWS: usize = 256;

/// The networks, their targets and Adam's moments as flat buffers.
#[derive(Debug)]
pub(crate) struct FastEngine {
    layout: Layout,
    agent: FastAgent,
    /// Where the agent's parameters end and the mixer's begin.
    agent_len: usize,
    mixer: FastMixer,
    params: Vec<f32>,
    target: Vec<f32>,
    grads: Vec<f32>,
    first_moment: Vec<f32>,
    second_moment: Vec<f32>,
    /// Adam steps taken; also the version of `params`.
    steps: u64,
    n_agents: usize,
    buffers: UpdateBuffers,
}

impl FastEngine {
    /// The fast twin of the networks in `online` and `target` (the candle
    /// networks the trainer built, named `agent.*` and `mixer.*`).
    pub fn new(
        config: &LearnerConfig,
        shapes: NetworkShapes,
        online: &VarMap,
        target: &VarMap,
    ) -> Result<FastEngine, LearnerError> {
        let NetworkShapes { obs_len, state_len, n_agents, shared_obs, discrete_obs, own_obs } = shapes;
        let mut layout = Layout::default();
        let get = var_getter(online);
        let mut agent = fast_agent(config, obs_len, crate::checkpoint::AGENT, &mut layout, &get)?;
        // Decisions and updates see the agents of a transition as consecutive rows.
        let discrete = discrete_obs.map(|(start, end)| start..end);
        agent.split_columns(shared_obs.0..shared_obs.1, &discrete, n_agents)?;
        let agent_len = layout.len();
        let mixer = FastMixer::new(
            config.mixer_kind(),
            &config.mixer,
            n_agents,
            state_len,
            obs_len,
            &own_obs,
            crate::checkpoint::MIXER,
            &mut layout,
        );
        let len = layout.len();
        let mut engine = FastEngine {
            layout,
            agent,
            agent_len,
            mixer,
            params: vec![0.0; len],
            target: vec![0.0; len],
            grads: vec![0.0; len],
            first_moment: vec![0.0; len],
            second_moment: vec![0.0; len],
            steps: 0,
            n_agents,
            buffers: UpdateBuffers::default(),
        };
        engine.import(online, target)?;
        Ok(engine)
    }

    /// Takes the weights of the candle networks (after a checkpoint was loaded into them).
    pub fn import(&mut self, online: &VarMap, target: &VarMap) -> Result<(), LearnerError> {
        self.layout.import(&var_getter(online), &mut self.params)?;
        self.layout.import(&var_getter(target), &mut self.target)?;
        self.invalidate();
        Ok(())
    }

    /// Writes the current weights into the candle networks' variables.
    pub fn export(&self, online: &VarMap, target: &VarMap) -> Result<(), LearnerError> {
        for (flat, vars) in [(&self.params, online), (&self.target, target)] {
            let data =
                vars.data().lock().map_err(|_| LearnerError::Config("var map lock poisoned".into()))?;
            for (name, tensor) in self.layout.export(flat)? {
                let var = data.get(&name).ok_or_else(|| {
                    LearnerError::Config(format!("the candle network has no variable {name}"))
                })?;
                var.set(&tensor)?;
            }
        }
        Ok(())
    }

    /// Adam's moments, named as the reference optimiser names them (`{prefix}.m.{name}`, `{prefix}.v.{name}`).
    pub fn moment_tensors(&self, prefix: &str) -> Result<Vec<(String, Tensor)>, LearnerError> {
        let mut out = Vec::new();
        for (which, flat) in [("m", &self.first_moment), ("v", &self.second_moment)] {
            for (name, tensor) in self.layout.export(flat)? {
                out.push((format!("{prefix}.{which}.{name}"), tensor));
            }
        }
        Ok(out)
    }

    /// Restores Adam's moments and step count from checkpoint tensors.
    pub fn restore_moments(
        &mut self,
        tensors: &std::collections::HashMap<String, Tensor>,
        prefix: &str,
        steps: u64,
    ) -> Result<(), LearnerError> {
        for (which, flat) in [("m", &mut self.first_moment), ("v", &mut self.second_moment)] {
            let get = |name: &str| tensors.get(&format!("{prefix}.{which}.{name}")).cloned();
            self.layout.import(&get, flat)?;
        }
        self.steps = steps;
        self.invalidate();
        Ok(())
    }

    pub fn steps_taken(&self) -> u64 {
        self.steps
    }

    fn invalidate(&mut self) {
        self.buffers.agent.kan_fused_version = None;
        self.buffers.agent.kan_fused_target_fresh = false;
    }

    /// Copies the online parameters into the target.
    pub fn update_target(&mut self) {
        self.target.copy_from_slice(&self.params);
        self.buffers.agent.kan_fused_target_fresh = false;
    }

    /// target ← online·τ + target·keep (keep = 1 − τ), each product
    /// rounded in f32 as candle's affine rounds it, so both paths move the
    /// targets to the same bits.
    pub fn soft_update_target(&mut self, tau: f32, keep: f32) {
        self.buffers.agent.kan_fused_target_fresh = false;
        for (target, &online) in self.target.iter_mut().zip(&self.params) {
            *target = online * tau + *target * keep;
        }
    }

    /// Greedy-able action values of `rows` observations with the online agent.
    pub fn q_values(&mut self, obs: &[f32], rows: usize, n_agents: usize, q: &mut Vec<f32>) {
        self.set_team(n_agents);
        let params = &self.params[..self.agent_len];
        // The update's buffers: its fused online weights serve decisions at
        // the same version, so each weight change is fused once.
        self.agent.infer(params, self.steps, obs, rows, &mut self.buffers.agent, q);
    }

    /// Takes `n_agents` per transition from now on (a training whose team
    /// sizes vary changes it between batches).
    fn set_team(&mut self, n_agents: usize) {
        if n_agents != self.n_agents {
            self.agent.set_group(n_agents);
            self.n_agents = n_agents;
        }
    }

    /// Each transition's mean absolute TD error (over the mixer's outputs)
    /// in the last loss computed.
    pub fn td_errors(&self) -> &[f32] {
        &self.buffers.td_errors
    }

    /// One TD update on `sample`: double-Q targets through the target
    /// mixer, the TD loss through the online mixer, gradients, the global
    /// norm clip and Adam. Returns the statistics, or the non-finite value
    /// that stopped it (nothing changes then).
    /// With `profile`, each phase's time is added to it.
    pub fn update(
        &mut self,
        sample: &Sample,
        lr: f64,
        max_norm: f64,
        profile: Option<&mut Profile>,
    ) -> Result<UpdateStats, Diverged> {
        let mut laps = Laps::new(profile);
        let stats = self.gradients_timed(sample, &mut laps)?;
        if !stats.grad_norm.is_finite() {
            return Err(Diverged { what: "gradient norm", value: stats.grad_norm });
        }
        self.adam_step(stats.grad_norm, lr, max_norm);
        laps.lap(Phase::Adam);
        Ok(stats)
    }

    /// The loss of `sample` and its gradient (into `self.grads`), without a step.
    #[cfg(test)]
    pub fn gradients(&mut self, sample: &Sample) -> Result<UpdateStats, Diverged> {
        self.gradients_timed(sample, &mut Laps::new(None))
    }

    fn gradients_timed(&mut self, sample: &Sample, laps: &mut Laps<'_>) -> Result<UpdateStats, Diverged> {
        let batch = sample.discounts.len();
        self.set_team(sample.actions.len() / batch.max(1));
        let n = self.n_agents;
        let rows = batch * n;
        let n_out = self.mixer.n_outputs(n);
        let agent_len = self.agent_len;
        let FastEngine { agent, mixer, params, target, grads, buffers: b, steps, .. } = self;
        // The agent's variables come first; the mixer's offsets are absolute.
        let (online_agent, target_agent) = (&params[..agent_len], &target[..agent_len]);
        let (online_mixer, target_mixer) = (&params[..], &target[..]);
        if let FastAgent::Kan(kan) = agent {
            // The targets change only when copied, the online weights after every step.
            if b.agent.kan_fused_version != Some(*steps) {
                kan.fuse(online_agent, &mut b.agent.kan_fused);
                b.agent.kan_fused_version = Some(*steps);
            }
            if !b.agent.kan_fused_target_fresh {
                kan.fuse(target_agent, &mut b.agent.kan_fused_target);
                b.agent.kan_fused_target_fresh = true;
            }
        }
        let (agent, mixer) = (&*agent, &*mixer);
        let AgentBuffers { kan_fused, kan_fused_target, kan, kan_acts, mlp_acts, .. } = &mut b.agent;
        let (kan_fused, kan_fused_target) = (&*kan_fused, &*kan_fused_target);
        let next = &mut b.next;
        // The double-Q targets and the online pass read disjoint inputs and
        // write disjoint buffers: with a second thread they run side by
        // side, each computed exactly as alone (the same bits).
        let (obs_width, state_width) =
            (sample.next_obs.len() / batch.max(1), sample.next_state.len() / batch.max(1));
        // The double-Q targets of transitions `from..to`: every row's (and
        // every transition's) computed as in the whole batch, so any cut
        // gives the same bits.
        let next_side = |next: &mut NextSide, from: usize, to: usize, laps: Option<&mut Laps<'_>>| {
            let (rows, batch) = ((to - from) * n, to - from);
            let next_obs = &sample.next_obs[from * obs_width..to * obs_width];
            let next_avail = &sample.next_avail[from * n * N_ACTIONS..to * n * N_ACTIONS];
            let next_state = &sample.next_state[from * state_width..to * state_width];
            // Double Q: the online agent picks each next action among the
            // available ones, the target agent values it.
            match agent {
                FastAgent::Mlp(mlp) => mlp.infer_pair(
                    online_agent,
                    target_agent,
                    next_obs,
                    rows,
                    &mut next.mlp_fused,
                    &mut next.mlp_pair,
                    &mut next.online,
                    &mut next.target,
                ),
                FastAgent::Kan(net) => net.infer_pair(
                    kan_fused,
                    kan_fused_target,
                    next_obs,
                    rows,
                    &mut next.kan,
                    &mut next.online,
                    &mut next.target,
                ),
            }
            let mut laps = laps;
            if let Some(laps) = laps.as_deref_mut() {
                laps.lap(Phase::NextPass);
            }
            next.best.resize(rows, 0);
            masked_argmax(&next.online, next_avail, &mut next.best);
            next.target_qs.clear();
            next.target_qs.extend(
                next.best.iter().enumerate().map(|(row, &a)| next.target[row * N_ACTIONS + a as usize]),
            );
            mixer.forward(
                target_mixer,
                &next.target_qs,
                next_obs,
                next_state,
                batch,
                &mut next.mixer_acts,
                &mut next.mixer,
                &mut next.tot,
            );
            if let Some(laps) = laps {
                laps.lap(Phase::TargetMixer);
            }
        };
        let mut online_side = |laps: Option<&mut Laps<'_>>| {
            // The online pass, keeping what the backward pass needs.
            let q = match agent {
                FastAgent::Mlp(mlp) => {
                    mlp.forward(online_agent, &sample.obs, rows, mlp_acts);
                    mlp_acts.outputs.last()
                }
                FastAgent::Kan(net) => {
                    net.forward(kan_fused, &sample.obs, rows, kan_acts, kan);
                    kan_acts.outputs.last()
                }
            };
            let q = q.map_or(&[][..], Vec::as_slice);
            let mut laps = laps;
            if let Some(laps) = laps.as_deref_mut() {
                laps.lap(Phase::Forward);
            }
            b.q_taken.clear();
            b.q_taken
                .extend(sample.actions.iter().enumerate().map(|(row, &a)| q[row * N_ACTIONS + a as usize]));
            mixer.forward(
                online_mixer,
                &b.q_taken,
                &sample.obs,
                &sample.state,
                batch,
                &mut b.mixer_acts,
                &mut b.mixer,
                &mut b.q_tot,
            );
            if let Some(laps) = laps {
                laps.lap(Phase::Mixer);
            }
        };
        if rows >= PARALLEL_ROWS && par::threads() > 1 {
            // The next observations are two networks' work, the observations
            // one's: the online side also takes the last transitions' targets,
            // as many as evened the two sides' times so far (the cut changes
            // no bit, so it may follow the clock).
            let lead = b.lead.transitions(batch);
            let tail = &mut b.next_tail;
            let (next_s, online_s) = rayon::join(
                || {
                    let started = std::time::Instant::now();
                    next_side(next, 0, lead, None);
                    started.elapsed().as_secs_f64()
                },
                || {
                    let started = std::time::Instant::now();
                    online_side(None);
                    if lead < batch {
                        next_side(tail, lead, batch, None);
                    }
                    started.elapsed().as_secs_f64()
                },
            );
            if lead < batch {
                next.tot.extend_from_slice(&tail.tot);
            }
            b.lead.adjust(next_s, online_s);
            // Phases that overlap are not timed apart: the pair is one phase.
            laps.lap(Phase::ForwardPasses);
        } else {
            next_side(next, 0, batch, Some(&mut *laps));
            online_side(Some(&mut *laps));
        }

        // Episodes end only at the time limit, so every target bootstraps.
        let count = (batch * n_out) as f64;
        let (mut loss, mut td_abs) = (0f64, 0f64);
        b.dq_tot.clear();
        b.td_errors.clear();
        b.td_errors.resize(batch, 0.0);
        // One reward per mixer output (IQL's agents with their own rewards) or one per transition.
        let per_output = sample.rewards.len() == b.q_tot.len();
        for (j, &q_tot) in b.q_tot.iter().enumerate() {
            let reward = sample.rewards[if per_output { j } else { j / n_out }];
            let target = reward + sample.discounts[j / n_out] * b.next.tot[j];
            let td = q_tot - target;
            b.td_errors[j / n_out] += td.abs();
            // Prioritised replay's importance weight scales the transition's
            // squared error; a uniform draw's 1 leaves every bit as it was.
            let weight = sample.weights.get(j / n_out).copied().unwrap_or(1.0);
            loss += f64::from(weight) * f64::from(td) * f64::from(td);
            b.dq_tot.push(2.0 * weight * td / count as f32);
            td_abs += f64::from(td.abs());
        }
        for td in &mut b.td_errors {
            *td /= n_out as f32;
        }
        let loss = loss / count;
        if !loss.is_finite() {
            return Err(Diverged { what: "TD loss", value: loss });
        }

        grads.fill(0.0);
        laps.lap(Phase::Loss);
        mixer.backward_agents(&b.q_taken, batch, &b.mixer_acts, &b.dq_tot, &mut b.mixer, &mut b.d_qs);
        laps.lap(Phase::MixerBackward);
        // The agent's gradient and the mixer's weights' read disjoint
        // buffers and write disjoint parts of `grads`.
        let (agent_grads, mixer_grads) = grads.split_at_mut(agent_len);
        let AgentBuffers { kan_fused, kan_acts, kan, mlp_acts, mlp_backward, .. } = &mut b.agent;
        let (mixer_acts, mixer_buffers, d_qs) = (&b.mixer_acts, &mut b.mixer, &b.d_qs);
        let mut agent_side = || match agent {
            FastAgent::Mlp(mlp) => mlp.backward(
                online_agent,
                &sample.obs,
                rows,
                mlp_acts,
                &sample.actions,
                d_qs,
                agent_grads,
                mlp_backward,
            ),
            FastAgent::Kan(net) => net.backward(
                online_agent,
                kan_fused,
                &sample.obs,
                rows,
                kan_acts,
                &sample.actions,
                d_qs,
                agent_grads,
                kan,
            ),
        };
        let mut mixer_side = || {
            mixer.backward_weights(
                online_mixer,
                &sample.obs,
                &sample.state,
                batch,
                mixer_acts,
                mixer_grads,
                agent_len,
                mixer_buffers,
            )
        };
        if rows >= PARALLEL_ROWS && par::threads() > 1 {
            rayon::join(agent_side, mixer_side);
            laps.lap(Phase::BackwardPasses);
        } else {
            mixer_side();
            laps.lap(Phase::MixerBackward);
            agent_side();
            laps.lap(Phase::AgentBackward);
        }
        let grad_norm = sum_of_squares(grads).sqrt();
        let q_taken_mean = b.q_taken.iter().map(|&q| f64::from(q)).sum::<f64>() / rows as f64;
        Ok(UpdateStats { loss, grad_norm, td_error_abs: td_abs / count, q_taken_mean })
    }

    /// Adam (PyTorch's, as the reference) with the gradient scaled so its
    /// global norm is at most `max_norm`.
    fn adam_step(&mut self, norm: f64, lr: f64, max_norm: f64) {
        let scale = if norm > max_norm { (max_norm / (norm + 1e-6)) as f32 } else { 1.0 };
        self.steps += 1;
        let step = AdamStep::pytorch(lr, self.steps, scale);
        adam_step(&mut self.params, &self.grads, &mut self.first_moment, &mut self.second_moment, &step);
    }

    /// The last update's gradient of every variable, named (for the
    /// reference tests).
    #[cfg(test)]
    pub fn gradient_tensors(&self) -> Result<Vec<(String, Tensor)>, LearnerError> {
        self.layout.export(&self.grads)
    }
}

/// A non-finite loss or gradient norm.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Diverged {
    pub what: &'static str,
    pub value: f64,
}

/// Looks variables of `vars` up by name.
pub(crate) fn var_getter(vars: &VarMap) -> impl Fn(&str) -> Option<Tensor> + '_ {
    move |name: &str| vars.data().lock().ok().and_then(|data| data.get(name).map(|v| v.as_tensor().clone()))
}
