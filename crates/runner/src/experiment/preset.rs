//! The experiment presets and the training budget each gives a learner.

use std::fmt;

use mvpm_policy::LearnerAlgorithm;
use serde::{Deserialize, Serialize};
use strum::{Display, EnumString, IntoStaticStr, VariantNames};

use crate::train::set_key;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[derive(Display, EnumString, IntoStaticStr, VariantNames)]
#[serde(rename_all = "lowercase")]
#[strum(serialize_all = "lowercase")]
pub enum Preset {
    /// The whole pipeline in about a minute (CI): tiny budgets, T = 100.
    Smoke,
    /// map2 with 6 agents in under an hour on two cores; the learners visibly
    /// learn; every run evaluated on 100 episodes.
    Quick,
    /// The paper's Table 1 (25K training episodes, 10K test episodes) with
    /// the paper's recipe as written: one-step double Q, hard target copies,
    /// a constant learning rate (the learners' defaults).
    Paper,
    /// The recipe that learned best in the ablation (docs/ABLATIONS.md),
    /// trained to the plateau the quick curves show, at a cost that keeps
    /// the 18-cell grid at 3 seeds within about 15 hours on two cores.
    Standard,
    /// `standard`'s recipe four times as long, for the cells whose curves
    /// still rise at `standard`'s end (map2 × 6 under both profiles).
    Long,
}

/// The environment semantics an experiment runs under (SPEC §13): the SPEC's
/// sections 3–6, or the paper-fit profile inferred from the paper's tables.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[derive(Display, EnumString, IntoStaticStr, VariantNames)]
#[serde(rename_all = "kebab-case")]
#[strum(serialize_all = "kebab-case")]
pub enum Profile {
    /// SPEC sections 3–6 as written.
    #[default]
    Spec,
    /// `configs/paper-fit.toml`: λ growing by 1/10,000, one iid intruder over
    /// the whole grid, missed when drawn in view, map3 with T = 1000.
    PaperFit,
}

/// The profile's settings, compiled in so the binary works anywhere.
const PAPER_FIT: &str = include_str!("../../../../configs/paper-fit.toml");

impl Profile {
    /// The profile's name.
    pub fn name(self) -> &'static str {
        self.into()
    }

    /// The `[env]` overrides the profile makes on the map named `map`
    /// (its `[env]`, then its `[map.<map>]`).
    pub fn env_overrides(self, map: &std::path::Path) -> anyhow::Result<toml::Table> {
        match self {
            Profile::Spec => Ok(toml::Table::new()),
            Profile::PaperFit => {
                let table: toml::Table = PAPER_FIT
                    .parse()
                    .map_err(|e| anyhow::anyhow!("configs/paper-fit.toml (compiled in): {e}"))?;
                crate::config::env_tables(table, map)
            }
        }
    }
}

/// The `[train]` keys a preset sets for every learner; the rest keep the
/// learner's defaults (configs/<algo>.toml).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Budget {
    /// Training budget in environment steps.
    pub env_steps: u64,
    pub n_envs: Option<usize>,
    pub buffer_transitions: Option<usize>,
    pub learning_starts: Option<usize>,
    pub epsilon_anneal_steps: Option<u64>,
    pub eval_interval: u64,
    pub eval_episodes: u32,
    pub checkpoint_interval: u64,
    /// Recipe keys set beyond the budget, for every learner or for one;
    /// empty: the learners' own defaults (the paper's recipe).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub recipe: Vec<RecipeKey>,
}

/// One recipe key of a preset: `table.key=value` for every learner, or
/// `<learner>:table.key=value` for that learner only (a key such as
/// `train.agent_rewards` that only IQL accepts). Written in
/// `experiment.toml` as that one string, so a record shows what each
/// learner was given.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub struct RecipeKey {
    /// The learner it is for; `None`: every learner.
    pub learner: Option<LearnerAlgorithm>,
    /// The `--set` argument, `table.key=value`.
    pub set: String,
}

impl RecipeKey {
    /// The same key with its value written as TOML writes it, so that
    /// `train.gamma=0.90` and `train.gamma=0.9` compare equal.
    pub fn canonical(&self) -> RecipeKey {
        let value = self.set.split_once('=').map_or("", |(_, v)| v).trim();
        let parsed = format!("v = {value}").parse::<toml::Table>().ok().and_then(|mut t| t.remove("v"));
        let value =
            parsed.map_or_else(|| toml::Value::String(value.to_string()).to_string(), |v| v.to_string());
        RecipeKey { learner: self.learner, set: format!("{}={value}", self.key()) }
    }

    /// Whether `algo` trains with this key.
    pub fn applies_to(&self, algo: LearnerAlgorithm) -> bool {
        self.learner.is_none_or(|learner| learner == algo)
    }

    /// The `table.key` it sets.
    pub fn key(&self) -> &str {
        set_key(&self.set)
    }
}

impl TryFrom<String> for RecipeKey {
    type Error = String;

    fn try_from(text: String) -> Result<Self, String> {
        let (learner, set) = match text.split_once(':') {
            Some((name, set)) => {
                let learner = name.parse::<LearnerAlgorithm>().map_err(|_| {
                    let names = <LearnerAlgorithm as VariantNames>::VARIANTS.join(", ");
                    format!("recipe key `{text}`: `{name}` is not a learner (expected one of: {names})")
                })?;
                (Some(learner), set)
            }
            None => (None, text.as_str()),
        };
        match set.split_once('=') {
            Some((key, _)) if key.contains('.') => Ok(RecipeKey { learner, set: set.to_string() }),
            _ => Err(format!("recipe key `{text}` is not `[learner:]table.key=value`")),
        }
    }
}

impl From<RecipeKey> for String {
    fn from(key: RecipeKey) -> String {
        key.to_string()
    }
}

impl fmt::Display for RecipeKey {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.learner {
            Some(learner) => write!(f, "{}:{}", learner.name(), self.set),
            None => f.write_str(&self.set),
        }
    }
}

impl Budget {
    /// The `--set table.KEY=VALUE` arguments that give a `mvpm train` child
    /// of `algo` this budget and recipe (the command line is the boundary
    /// between the processes). A recipe key replaces an earlier setting of
    /// the same key (`mvpm experiment --set` after the preset's own), since
    /// `mvpm train` refuses a key given twice.
    pub fn train_sets(&self, algo: LearnerAlgorithm) -> Vec<String> {
        let mut sets = vec![("env_steps", self.env_steps.to_string())];
        let optional = [
            ("n_envs", self.n_envs.map(|v| v.to_string())),
            ("buffer_transitions", self.buffer_transitions.map(|v| v.to_string())),
            ("learning_starts", self.learning_starts.map(|v| v.to_string())),
            ("epsilon_anneal_steps", self.epsilon_anneal_steps.map(|v| v.to_string())),
        ];
        sets.extend(optional.into_iter().filter_map(|(key, value)| value.map(|v| (key, v))));
        sets.extend([
            ("eval_interval", self.eval_interval.to_string()),
            ("eval_episodes", self.eval_episodes.to_string()),
            ("checkpoint_interval", self.checkpoint_interval.to_string()),
        ]);
        let mut sets: Vec<String> =
            sets.into_iter().map(|(key, value)| format!("train.{key}={value}")).collect();
        for key in recipe_for(&self.recipe, algo) {
            sets.retain(|set| set_key(set) != key.key());
            sets.push(key.set.clone());
        }
        sets
    }
}

/// The keys of `recipe` that `algo` trains with, each key once: a later
/// key replaces an earlier one of the same key, except that a key for
/// `algo` alone (`qmix:train.gamma=0.9`) is never replaced by one for every
/// learner, in whichever order they were given.
pub fn recipe_for(recipe: &[RecipeKey], algo: LearnerAlgorithm) -> Vec<&RecipeKey> {
    let mut keys: Vec<&RecipeKey> = Vec::new();
    for key in recipe.iter().filter(|key| key.applies_to(algo)) {
        if let Some(at) = keys.iter().position(|earlier| earlier.key() == key.key()) {
            if keys[at].learner.is_some() && key.learner.is_none() {
                continue;
            }
            keys.remove(at);
        }
        keys.push(key);
    }
    keys
}

/// What a preset fixes besides the training budget.
#[derive(Debug, Clone, PartialEq)]
pub struct PresetPlan {
    pub budget: Budget,
    /// Training seeds per learner unless `--seeds` says otherwise.
    pub default_seeds: u64,
    /// Evaluation episodes per run.
    pub eval_episodes: u32,
    /// A shorter horizon than the map's (the smoke preset's).
    pub horizon: Option<u32>,
}

impl Preset {
    /// The preset's name.
    pub fn name(self) -> &'static str {
        self.into()
    }

    /// The plan of this preset on a map of horizon `horizon`.
    pub fn plan(self, horizon: u32) -> PresetPlan {
        match self {
            Preset::Smoke => PresetPlan {
                budget: Budget {
                    env_steps: 800,
                    n_envs: Some(4),
                    buffer_transitions: Some(800),
                    learning_starts: Some(128),
                    epsilon_anneal_steps: Some(400),
                    eval_interval: 0,
                    eval_episodes: 1,
                    checkpoint_interval: 400,
                    recipe: Vec::new(),
                },
                default_seeds: 1,
                eval_episodes: 2,
                horizon: Some(100),
            },
            Preset::Quick => PresetPlan {
                budget: Budget {
                    env_steps: 160_000,
                    n_envs: Some(8),
                    buffer_transitions: Some(40_000),
                    learning_starts: None,
                    epsilon_anneal_steps: Some(60_000),
                    eval_interval: 16_000,
                    eval_episodes: 2,
                    checkpoint_interval: 32_000,
                    recipe: Vec::new(),
                },
                default_seeds: 2,
                // Enough to separate teams whose means differ by a few
                // percent (10 left every CI overlapping); evaluation is
                // greedy decisions only, cheap beside the training.
                eval_episodes: 100,
                horizon: None,
            },
            Preset::Paper => PresetPlan {
                budget: Budget {
                    env_steps: 25_000 * u64::from(horizon),
                    n_envs: None,
                    buffer_transitions: None,
                    learning_starts: None,
                    epsilon_anneal_steps: None,
                    eval_interval: 250 * u64::from(horizon),
                    eval_episodes: 10,
                    checkpoint_interval: 250 * u64::from(horizon),
                    recipe: Vec::new(),
                },
                default_seeds: 3,
                // 10K test episodes over the seeds.
                eval_episodes: 3_334,
                horizon: None,
            },
            Preset::Standard => PresetPlan {
                budget: Budget {
                    env_steps: STANDARD_STEPS,
                    n_envs: Some(8),
                    buffer_transitions: Some(100_000),
                    learning_starts: None,
                    epsilon_anneal_steps: Some(STANDARD_EPSILON_ANNEAL),
                    eval_interval: 25_000,
                    eval_episodes: 4,
                    checkpoint_interval: 50_000,
                    recipe: standard_recipe(),
                },
                default_seeds: 3,
                eval_episodes: 100,
                horizon: None,
            },
            Preset::Long => PresetPlan {
                budget: Budget {
                    env_steps: 4 * STANDARD_STEPS,
                    n_envs: Some(8),
                    buffer_transitions: Some(200_000),
                    learning_starts: None,
                    epsilon_anneal_steps: Some(STANDARD_EPSILON_ANNEAL),
                    eval_interval: 50_000,
                    eval_episodes: 4,
                    checkpoint_interval: 100_000,
                    recipe: standard_recipe(),
                },
                default_seeds: 3,
                eval_episodes: 100,
                horizon: None,
            },
        }
    }
}

/// `standard`'s budget per learner: past every plateau the quick curves
/// showed on map2 × 6 (96K–192K steps) with room, and the whole grid
/// (216 runs) within about 15 hours two at a time.
const STANDARD_STEPS: u64 = 400_000;

/// Steps over which ε falls under `standard` and `long`: the ablation's
/// faster anneal (15K of 100K steps beat 40K on 3 of 3 seeds).
const STANDARD_EPSILON_ANNEAL: u64 = 20_000;

/// The recipe `standard` and `long` train with: the levers that helped in
/// the ablation (docs/ABLATIONS.md, map2 × 6 paper-fit, 3 seeds): the
/// learning rate falling linearly to a tenth over the budget (+111 total
/// reward for QMIX, every seed better), for IQL each agent's own reward
/// (+388, every seed better), and a discount of 0.8 instead of SPEC §9's
/// 0.99 (at this budget KAN-Mix +98.6 on one binary; against the committed
/// γ = 0.99 cell QMIX +272, VDN +82, IQL +53). n-step returns,
/// a doubled update-to-data ratio, Polyak targets, reward scaling and a
/// wider MLP all did worse there.
fn standard_recipe() -> Vec<RecipeKey> {
    STANDARD_RECIPE.iter().map(|s| RecipeKey::try_from(s.to_string()).expect("a recipe key")).collect()
}

/// The learning rate falling linearly to a tenth (+111 for QMIX), IQL's
/// agents each learning from their own share of the reward (+388; the
/// mixers learn from the team's by construction), and the shorter horizon:
/// with γ = 0.99 the learners lost to greedy after the first sweep, with
/// 0.8 they sweep faster and nearly match its patrol. Last, so a `--set train.gamma=0.8`
/// run of the γ = 0.99 recipe trains exactly these keys in this order.
const STANDARD_RECIPE: &[&str] =
    &["train.lr_finish=0.0001", "iql:train.agent_rewards=true", "train.gamma=0.8"];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn profiles_override_the_environment_per_map() {
        use std::path::Path;
        assert!(Profile::Spec.env_overrides(Path::new("maps/map3.txt")).unwrap().is_empty());
        let map3 = Profile::PaperFit.env_overrides(Path::new("maps/map3.txt")).unwrap();
        assert_eq!(map3["horizon"].as_integer(), Some(1000));
        assert_eq!(map3["lambda_horizon"].as_integer(), Some(10_000));
        assert_eq!(map3["intruders"]["model"].as_str(), Some("iid"));
        let map2 = Profile::PaperFit.env_overrides(Path::new("maps/map2.txt")).unwrap();
        assert!(map2.get("horizon").is_none());
    }

    #[test]
    fn budgets_become_train_sets() {
        use LearnerAlgorithm::{Iql, KanMix};
        let sets = Preset::Quick.plan(1000).budget.train_sets(KanMix);
        assert_eq!(sets[0], "train.env_steps=160000");
        assert!(sets.contains(&"train.n_envs=8".to_string()));
        assert!(!sets.iter().any(|s| s.starts_with("train.learning_starts")));
        assert_eq!(Preset::Paper.plan(400).budget.env_steps, 10_000_000);
        assert!(Preset::Paper.plan(400).budget.recipe.is_empty(), "the paper's recipe is the defaults");
        let standard = Preset::Standard.plan(1000).budget;
        let (kan_sets, iql_sets) = (standard.train_sets(KanMix), standard.train_sets(Iql));
        for sets in [&kan_sets, &iql_sets] {
            assert!(sets.contains(&"train.lr_finish=0.0001".to_string()));
        }
        assert!(iql_sets.contains(&"train.agent_rewards=true".to_string()));
        assert!(!kan_sets.iter().any(|s| s.contains("agent_rewards")), "only IQL takes its own reward");
        for sets in [&kan_sets, &iql_sets] {
            assert!(
                sets.contains(&"train.gamma=0.8".to_string()),
                "every learner plans over the shorter horizon"
            );
        }
        assert_eq!(
            Preset::Long.plan(1000).budget.env_steps,
            4 * Preset::Standard.plan(1000).budget.env_steps
        );
    }

    #[test]
    fn a_later_recipe_key_replaces_the_same_key() {
        use LearnerAlgorithm::{KanMix, Qmix};
        let mut budget = Preset::Standard.plan(1000).budget;
        for text in ["train.lr_finish=0.0005", "qmix:train.gamma=0.95", "train.eval_interval=5000"] {
            budget.recipe.push(RecipeKey::try_from(text.to_string()).unwrap());
        }
        let (kan, qmix) = (budget.train_sets(KanMix), budget.train_sets(Qmix));
        for sets in [&kan, &qmix] {
            let lr: Vec<_> = sets.iter().filter(|s| s.starts_with("train.lr_finish=")).collect();
            assert_eq!(lr, ["train.lr_finish=0.0005"]);
            let evals: Vec<_> = sets.iter().filter(|s| s.starts_with("train.eval_interval=")).collect();
            assert_eq!(evals, ["train.eval_interval=5000"], "the budget's own keys too");
        }
        let gammas = |sets: &[String]| {
            sets.iter().filter(|s| s.starts_with("train.gamma=")).cloned().collect::<Vec<_>>()
        };
        assert_eq!(gammas(&qmix), ["train.gamma=0.95"], "one learner's key replaces the preset's for it");
        assert_eq!(gammas(&kan), ["train.gamma=0.8"], "a learner's key is that learner's");
        assert_eq!(kan.len(), Preset::Standard.plan(1000).budget.train_sets(KanMix).len());
    }

    #[test]
    fn recipe_keys_read_back_as_written() {
        for text in STANDARD_RECIPE {
            let key = RecipeKey::try_from(text.to_string()).unwrap();
            assert_eq!(String::from(key), *text);
        }
        let budget = Preset::Standard.plan(1000).budget;
        let written = toml::to_string(&budget).unwrap();
        assert!(written.contains("\"iql:train.agent_rewards=true\""), "{written}");
        assert_eq!(toml::from_str::<Budget>(&written).unwrap(), budget);
        for bad in ["dqn:train.n_step=3", "train.n_step", "n_step=3", "qmix:"] {
            let error = RecipeKey::try_from(bad.to_string()).unwrap_err();
            assert!(error.contains(bad), "{error}");
        }
        let bad = written.replace("iql:", "dqn:");
        let error = toml::from_str::<Budget>(&bad).unwrap_err().to_string();
        assert!(error.contains("`dqn` is not a learner"), "{error}");
    }
}
