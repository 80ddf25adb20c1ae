//! Evaluators (GL 1.5 §5.1): glMap1/glMap2, glMapGrid, glEvalCoord, glEvalPoint,
//! glEvalMesh, with GL_MAP1/MAP2 vertex, normal and colour targets and GL_AUTO_NORMAL.
//! (Being written.)

use super::Context;

/// An evaluator command recorded in a display list.
#[derive(Clone, Debug, PartialEq)]
pub enum EvalCommand {}

impl Context {
    /// Runs a recorded evaluator command.
    pub(crate) fn execute_eval(&mut self, cmd: &EvalCommand) {
        let _ = self;
        match *cmd {}
    }
}
