//! The evaluation harness of the paper's experiments B1 and B2 (section V), pure: episode
//! files, structured judging, aggregation per unit over runs, Cohen's kappa, and the prompts
//! and answer reading of the model as judge and the naive baseline. The backend's
//! `reconcile eval` runs the episodes and does the I/O.

pub mod episode;
pub mod judge;
pub mod prompt;
pub mod report;

#[cfg(test)]
mod tests;

pub use episode::{
    EPISODES_FORMAT, Episode, EpisodeError, EpisodeFile, Expected, ExpectedRecovery, Outcome, parse_episode_file,
};
pub use judge::{Answer, Difference, RecoveryAnswer, Verdict, judge, normalise, outcome_of};
pub use prompt::{ChatPrompt, UnreadableAnswer, judge_prompt, naive_prompt, parse_judge, parse_naive};
pub use report::{
    EvalReport, Failure, JudgeAgreement, RunRecord, RunSetup, UnitScore, aggregate, cohen_kappa, units_csv,
};
