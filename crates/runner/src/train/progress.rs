//! Progress of a training run: a bar on a terminal, a line per batch of
//! episodes otherwise.

use std::io::IsTerminal;

use learner::EpisodeRow;

/// A progress bar on a terminal, a log line per batch of episodes otherwise.
pub struct Progress {
    bar: Option<indicatif::ProgressBar>,
    label: String,
    budget: u64,
}

impl Progress {
    pub fn new(budget: u64, done: u64, label: String) -> Progress {
        let bar = std::io::stderr().is_terminal().then(|| {
            let bar = indicatif::ProgressBar::new(budget);
            bar.set_style(
                indicatif::ProgressStyle::with_template(
                    "{prefix} [{bar:30}] {pos}/{len} steps {msg} ({eta})",
                )
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
                .progress_chars("=> "),
            );
            bar.set_prefix(label.clone());
            bar.set_position(done);
            bar
        });
        Progress { bar, label, budget }
    }

    pub fn update(&self, env_steps: u64, last: Option<&EpisodeRow>) {
        let message = last.map_or_else(String::new, |row| {
            let eval = row.eval.map_or_else(String::new, |e| {
                format!(" eval return {:.0} coverage {:.3}", e.total_reward, e.coverage_rate)
            });
            format!(
                "return {:.0} coverage {:.3} eps {:.2}{eval}",
                row.episode_return, row.coverage, row.epsilon
            )
        });
        match &self.bar {
            Some(bar) => {
                bar.set_position(env_steps);
                bar.set_message(message);
            }
            None => crate::note!("{} {env_steps}/{} steps {message}", self.label, self.budget),
        }
    }

    pub fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish();
        }
    }
}
