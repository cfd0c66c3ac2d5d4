//! The dysfunction quiz for crew training: scenarios drawn by a seeded generator
//! ([`pool`]), shown only through the driller's view; the trainee names the dysfunction and
//! picks a corrective action from the playbook ([`mod@playbook`]), which is carried out as a
//! procedure of timed steps and ramps ([`procedure`]); the quiz's stages run on the lab's
//! stop times ([`run`]), the verdict explains the outcome ([`verdict`]) and [`panel`] keeps
//! the panel's state. `?quiz=SEED`
//! gives a class the same questions.

pub mod panel;
pub mod playbook;
pub mod pool;
pub mod procedure;
pub mod run;
pub mod verdict;

pub use panel::{QuizAction, QuizPanel, QuizPanelStatus};
pub use playbook::{CrewAction, playbook};
pub use pool::{POOL, Question, Scenario, draw};
pub use procedure::{Procedure, Step, StepKind, StepState};
pub use run::{QUESTIONS, QUIZ_SPEED, QuizRun, QuizStatus, Stage, Timing};
