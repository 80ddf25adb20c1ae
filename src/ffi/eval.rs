//! The evaluator entry points (see `context::eval`). (Being written.)
