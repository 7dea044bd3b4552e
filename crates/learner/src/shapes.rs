//! The shapes networks are built for: a leaf both learner paths and the
//! fast engine read, so neither depends on the other for them.

/// What the networks' shapes depend on.
#[derive(Debug, Clone, Copy)]
pub(crate) struct NetworkShapes {
    pub obs_len: usize,
    pub state_len: usize,
    pub n_agents: usize,
    /// The observation columns [start, end) every agent of a transition
    /// sees alike (the pooled global λ map), which the fast KAN computes
    /// once per transition.
    pub shared_obs: (usize, usize),
    /// Observation columns [start, end) that hold 0, ½ or 1 (the window's
    /// cell states, the last action and the agent id), which the fast KAN
    /// looks up.
    pub discrete_obs: [(usize, usize); 3],
    /// Each agent's own observation columns (all but `shared_obs`), before
    /// and after the shared block: what the agents form of QMIX's mixer reads.
    pub own_obs: [(usize, usize); 2],
}

impl NetworkShapes {
    /// The shapes of observations laid out as `layout` says.
    pub fn of(
        layout: &env_grid::ObsLayout,
        obs_len: usize,
        state_len: usize,
        n_agents: usize,
    ) -> NetworkShapes {
        let ends = |r: &std::ops::Range<usize>| (r.start, r.end);
        NetworkShapes {
            obs_len,
            state_len,
            n_agents,
            shared_obs: ends(&layout.shared()),
            discrete_obs: [ends(&layout.window_coverage), ends(&layout.last_action), ends(&layout.agent_id)],
            own_obs: layout.own().map(|r| ends(&r)),
        }
    }

    /// Floats of each agent's own features (the mixer's agent input).
    pub fn own_len(&self) -> usize {
        self.own_obs.iter().map(|(start, end)| end - start).sum()
    }

    /// The shape the mixer is built for.
    pub fn mixer(&self) -> qmix_mixer::MixerShape {
        qmix_mixer::MixerShape {
            n_agents: self.n_agents,
            state_len: self.state_len,
            agent_input: self.own_len(),
        }
    }
}
