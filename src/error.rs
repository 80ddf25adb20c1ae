//! GL errors (GL 1.5 §2.5): the six codes a command can raise, and the single sticky flag.
//!
//! Inside the core a failing step returns `Err(GlError)`; only the `Context` entry methods
//! turn that into the recorded flag, and a command that fails has no other effect.

use crate::consts::*;
use crate::types::GLenum;

/// One of the errors of GL 1.5 table 2.3.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GlError {
    /// GL_INVALID_ENUM: an enum argument is out of range.
    InvalidEnum,
    /// GL_INVALID_VALUE: a numeric argument is out of range.
    InvalidValue,
    /// GL_INVALID_OPERATION: the command is not allowed in the current state.
    InvalidOperation,
    /// GL_STACK_OVERFLOW: a push would exceed the stack's depth.
    StackOverflow,
    /// GL_STACK_UNDERFLOW: a pop would empty the stack.
    StackUnderflow,
    /// GL_OUT_OF_MEMORY: memory for the command could not be had.
    OutOfMemory,
}

impl GlError {
    /// The error's GL code, as glGetError returns it.
    pub fn code(self) -> GLenum {
        match self {
            GlError::InvalidEnum => GL_INVALID_ENUM,
            GlError::InvalidValue => GL_INVALID_VALUE,
            GlError::InvalidOperation => GL_INVALID_OPERATION,
            GlError::StackOverflow => GL_STACK_OVERFLOW,
            GlError::StackUnderflow => GL_STACK_UNDERFLOW,
            GlError::OutOfMemory => GL_OUT_OF_MEMORY,
        }
    }
}

/// The result of a fallible core step.
pub type GlResult<T = ()> = Result<T, GlError>;

/// The error flag of a context: the first error is kept until glGetError reads it
/// (GL 1.5 §2.5; a second error before that read is lost, as in Mesa).
#[derive(Clone, Copy, Debug, Default)]
pub struct ErrorFlag {
    pending: Option<GlError>,
}

impl ErrorFlag {
    /// Records `error` unless an earlier one is still unread.
    pub fn record(&mut self, error: GlError) {
        static DEBUG: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
        if *DEBUG.get_or_init(|| std::env::var_os("LITGL_DEBUG").is_some()) {
            eprintln!("litgl: GL error {:?}", error);
        }
        if self.pending.is_none() {
            self.pending = Some(error);
        }
    }

    /// Returns the pending error code (GL_NO_ERROR if none) and clears it.
    pub fn take(&mut self) -> GLenum {
        self.pending.take().map_or(GL_NO_ERROR, GlError::code)
    }

    /// The pending error, without clearing it.
    pub fn peek(&self) -> Option<GlError> {
        self.pending
    }
}
