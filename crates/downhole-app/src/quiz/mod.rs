//! The dysfunction quiz for crew training: scenarios drawn by a seeded generator
//! ([`pool`]), shown only through the driller's view; the trainee names the dysfunction and
//! picks a corrective action from the playbook ([`mod@playbook`]); the simulation runs it from a
//! fixed simulated time and the model's classifier scores both ([`run`]). `?quiz=SEED` gives
//! a class the same questions.

pub mod playbook;
pub mod pool;
pub mod run;

pub use playbook::{CrewAction, RESTART_PAUSE_S, playbook};
pub use pool::{POOL, Question, Scenario, draw};
pub use run::{DECISION_S, OUTCOME_S, QUESTIONS, QuizRun, QuizStatus, Stage};
