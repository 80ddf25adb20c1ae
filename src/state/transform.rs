//! Transformation state (GL 1.5 §2.11, table 6.7): the three matrix stacks, the viewport and
//! the depth range.

use glam::Mat4;

use crate::enums::MatrixMode;
use crate::error::{GlError, GlResult};

/// The depth of the modelview and projection stacks (GL_MAX_MODELVIEW_STACK_DEPTH and
/// GL_MAX_PROJECTION_STACK_DEPTH): 32, as in Mesa, so the 32nd push overflows.
pub const MAX_MATRIX_STACK_DEPTH: usize = 32;
/// The depth of the texture matrix stack (GL_MAX_TEXTURE_STACK_DEPTH), as in Mesa.
pub const MAX_TEXTURE_STACK_DEPTH: usize = 10;

/// A matrix stack: the top is the current matrix.
#[derive(Clone, Debug)]
pub struct MatrixStack {
    stack: Vec<Mat4>,
    max_depth: usize,
}

impl MatrixStack {
    /// A stack of one identity matrix that can grow to `max_depth` entries.
    pub fn new(max_depth: usize) -> Self {
        let mut stack = Vec::with_capacity(max_depth);
        stack.push(Mat4::IDENTITY);
        MatrixStack { stack, max_depth }
    }

    /// The current (top) matrix.
    pub fn top(&self) -> &Mat4 {
        self.stack.last().expect("a matrix stack is never empty")
    }

    /// The current matrix, to be changed in place.
    pub fn top_mut(&mut self) -> &mut Mat4 {
        self.stack
            .last_mut()
            .expect("a matrix stack is never empty")
    }

    /// The number of matrices on the stack (GL_*_STACK_DEPTH).
    pub fn depth(&self) -> usize {
        self.stack.len()
    }

    /// The largest depth the stack may reach.
    pub fn max_depth(&self) -> usize {
        self.max_depth
    }

    /// glPushMatrix: duplicates the top; GL_STACK_OVERFLOW when full.
    pub fn push(&mut self) -> GlResult {
        if self.stack.len() >= self.max_depth {
            return Err(GlError::StackOverflow);
        }
        let top = *self.top();
        self.stack.push(top);
        Ok(())
    }

    /// glPopMatrix: removes the top; GL_STACK_UNDERFLOW with only one entry.
    pub fn pop(&mut self) -> GlResult {
        if self.stack.len() <= 1 {
            return Err(GlError::StackUnderflow);
        }
        self.stack.pop();
        Ok(())
    }
}

/// The viewport rectangle in window coordinates (GL 1.5 §2.11.1).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Viewport {
    /// Lower-left corner x.
    pub x: i32,
    /// Lower-left corner y.
    pub y: i32,
    /// Width, clamped to GL_MAX_VIEWPORT_DIMS.
    pub width: i32,
    /// Height, clamped to GL_MAX_VIEWPORT_DIMS.
    pub height: i32,
}

/// glDepthRange's values, clamped to [0, 1]. Default: 0 and 1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DepthRange {
    /// Window z of the near plane.
    pub near: f64,
    /// Window z of the far plane.
    pub far: f64,
}

impl Default for DepthRange {
    fn default() -> Self {
        DepthRange {
            near: 0.0,
            far: 1.0,
        }
    }
}

/// The transformation state of a context.
#[derive(Clone, Debug)]
pub struct TransformState {
    /// GL_MATRIX_MODE. Default: GL_MODELVIEW.
    pub matrix_mode: MatrixMode,
    /// The modelview stack.
    pub modelview: MatrixStack,
    /// The projection stack.
    pub projection: MatrixStack,
    /// The texture stack (kept for glMatrixMode(GL_TEXTURE) and queries).
    pub texture: MatrixStack,
    /// GL_VIEWPORT. Default: the window, set at the first make-current.
    pub viewport: Viewport,
    /// GL_DEPTH_RANGE.
    pub depth_range: DepthRange,
    /// GL_CLIP_PLANE0..5 equations in eye space. Default: all zero.
    pub clip_planes: [[f32; 4]; 6],
    /// GL_CLIP_PLANE0..5 enables. Default: off.
    pub clip_enabled: [bool; 6],
}

impl Default for TransformState {
    fn default() -> Self {
        TransformState {
            matrix_mode: MatrixMode::Modelview,
            modelview: MatrixStack::new(MAX_MATRIX_STACK_DEPTH),
            projection: MatrixStack::new(MAX_MATRIX_STACK_DEPTH),
            texture: MatrixStack::new(MAX_TEXTURE_STACK_DEPTH),
            viewport: Viewport::default(),
            depth_range: DepthRange::default(),
            clip_planes: [[0.0; 4]; 6],
            clip_enabled: [false; 6],
        }
    }
}

impl TransformState {
    /// The stack glMatrixMode selects.
    pub fn current_stack(&self) -> &MatrixStack {
        match self.matrix_mode {
            MatrixMode::Modelview => &self.modelview,
            MatrixMode::Projection => &self.projection,
            MatrixMode::Texture => &self.texture,
        }
    }

    /// The stack glMatrixMode selects, to be changed.
    pub fn current_stack_mut(&mut self) -> &mut MatrixStack {
        match self.matrix_mode {
            MatrixMode::Modelview => &mut self.modelview,
            MatrixMode::Projection => &mut self.projection,
            MatrixMode::Texture => &mut self.texture,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stack_overflows_on_the_32nd_push() {
        let mut s = MatrixStack::new(MAX_MATRIX_STACK_DEPTH);
        for _ in 0..31 {
            s.push().unwrap();
        }
        assert_eq!(s.depth(), 32);
        assert_eq!(s.push(), Err(GlError::StackOverflow));
        assert_eq!(s.depth(), 32);
    }

    #[test]
    fn pop_at_depth_one_underflows_and_keeps_the_matrix() {
        let mut s = MatrixStack::new(MAX_MATRIX_STACK_DEPTH);
        *s.top_mut() = Mat4::from_scale(glam::Vec3::splat(2.0));
        assert_eq!(s.pop(), Err(GlError::StackUnderflow));
        assert_eq!(*s.top(), Mat4::from_scale(glam::Vec3::splat(2.0)));
    }

    #[test]
    fn push_duplicates_and_pop_restores() {
        let mut s = MatrixStack::new(MAX_MATRIX_STACK_DEPTH);
        s.push().unwrap();
        *s.top_mut() = Mat4::from_translation(glam::Vec3::X);
        s.pop().unwrap();
        assert_eq!(*s.top(), Mat4::IDENTITY);
    }
}
