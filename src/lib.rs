//! litgl: the OpenGL 1.x fixed-function pipeline in software, behind a C ABI.
//!
//! The crate is a safe Rust core plus one thin `ffi` layer. The core owns all GL
//! behaviour and is usable from Rust directly:
//!
//! - [`Context`] holds one context's state, framebuffer and error flag, with one method
//!   per GL call;
//! - [`state`] is what glGet returns, grouped as the GL 1.5 state tables group it;
//! - [`pipeline`] draws batches of vertices: transform, clipping, rasterization and
//!   fragment operations, matching Mesa 22.3 llvmpipe's pixels;
//! - [`framebuffer`] stores colour and depth and writes PNG files.
//!
//! `ffi` (the only module with `unsafe`) exports the GL and OSMesa entry points, keeps
//! the current context per thread, and stops panics at the C boundary.

#![deny(unsafe_code)]
#![warn(missing_docs)]

pub mod compare;
pub mod consts;
pub mod context;
pub mod enums;
pub mod error;
pub mod framebuffer;
pub mod geometry;
pub mod get;
pub mod glu;
pub mod glut;
pub mod matrix;
pub mod pipeline;
pub mod query;
pub mod readpixels;
pub mod state;
pub mod types;

#[allow(unsafe_code)]
pub mod ffi;

pub use context::{Context, ContextConfig};
pub use error::GlError;
