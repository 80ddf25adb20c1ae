//! Vertex arrays (GL 1.5 §2.8): the client array state (glVertexPointer,
//! glNormalPointer, glColorPointer, glTexCoordPointer, glEnableClientState,
//! glInterleavedArrays, glGetPointerv) and the draws (glArrayElement, glDrawArrays,
//! glDrawElements, glDrawRangeElements).
//!
//! The arrays live in the caller's memory, which only the `ffi` layer reads: it gathers
//! the elements a draw uses into [`ArrayVertex`] values (with the spec's conversions) and
//! hands them to [`Context::draw_array_vertices`]. Here the pointers are plain
//! addresses.
//!
//! Following Mesa: an array draw is a draw of its own (what is pending is drawn first,
//! and it is not merged with the next glBegin/glEnd); attributes whose array is disabled
//! take the current values, and the draw leaves the current colour and normal as they
//! were. A disabled colour array makes the colour a constant of the draw, as in
//! immediate mode (see `Batch::color_varying`).

use glam::{Vec3, Vec4};

use super::Context;
use super::lists::{Command, record};
use crate::consts::*;
use crate::enums::PrimitiveMode;
use crate::error::{GlError, GlResult};
use crate::pipeline::BatchVertex;
use crate::query::QueryValue;
use crate::types::GLenum;

/// The array elements an indexed draw reads, each once, and each index's position among
/// them (`find`), in buffers kept from draw to draw: a large draw then costs no fresh
/// pages (and their faults) every frame.
#[derive(Debug, Default)]
pub struct DistinctElements {
    /// The elements to read, each once, every one of them named by an index (the C
    /// caller promises that those, and no others, lie in its arrays): the whole range
    /// of the indices, from the least to the greatest, where every element of it is
    /// named (a mesh's indices name every element of their range); else the distinct
    /// indices in the order of their first use.
    pub distinct: Vec<u32>,
    /// For each index, its position in `distinct`: `distinct[elements[k]]` is the k-th
    /// index as read.
    pub elements: Vec<u32>,
    /// The table over the index range.
    slot: Vec<u32>,
    /// Which elements of the range are named (1) and which not (0).
    named: Vec<std::sync::atomic::AtomicU8>,
    /// The draw's indices as read (the ffi layer's buffer, kept with the others).
    pub indices: Vec<u32>,
}

impl DistinctElements {
    /// Fills `distinct` and `elements` for the draw's `indices`.
    /// With the range, `indices` may be left empty (its buffer taken for `elements`).
    pub fn find(&mut self) {
        let (distinct, elements, indices) =
            (&mut self.distinct, &mut self.elements, &mut self.indices);
        distinct.clear();
        elements.clear();
        let (min, max) = index_range(indices);
        if !indices.is_empty()
            && ((max - min) as usize) < indices.len()
            && every_element_named(&mut self.named, indices, min, max)
        {
            // The range: no table of first uses and no test per index, and the elements
            // read in order (the benchmark's sphere, 100k elements named by 1.2M
            // indices: the search for first uses took 0.6 ms on the calling thread
            // alone, the marks of named elements 0.3 ms).
            distinct.extend(min..=max);
            if min == 0 {
                // The positions are the indices.
                std::mem::swap(elements, indices);
            } else {
                elements.extend(indices.iter().map(|&i| i - min));
            }
            return;
        }
        let max = max as usize;
        // A table over the index range when it is not much larger than the draw (at most
        // 16 bytes per index), else a hash map.
        if max <= 4 * indices.len() + 1024 {
            let slot = &mut self.slot;
            slot.clear();
            slot.resize(max + 1, u32::MAX);
            elements.extend(indices.iter().map(|&i| {
                let s = &mut slot[i as usize];
                if *s == u32::MAX {
                    *s = distinct.len() as u32;
                    distinct.push(i);
                }
                *s
            }));
        } else {
            let mut slot = std::collections::HashMap::new();
            elements.extend(indices.iter().map(|&i| {
                *slot.entry(i).or_insert_with(|| {
                    distinct.push(i);
                    distinct.len() as u32 - 1
                })
            }));
        }
    }

    /// Drops buffers grown past `KEPT_ARRAY_ELEMENTS` (`kept`).
    fn trim(&mut self) {
        if self.named.capacity() > KEPT_ARRAY_ELEMENTS {
            self.named = Vec::new();
        }
        for v in [
            &mut self.distinct,
            &mut self.elements,
            &mut self.slot,
            &mut self.indices,
        ] {
            *v = kept(std::mem::take(v));
        }
    }
}

/// Whether `indices`, all in `min..=max`, name every element of that range (`named`
/// holds the marks, a buffer kept between draws). Elements between two named ones
/// need not lie in the caller's memory (a stride can step over pages that are not
/// mapped), so the range is read only when none is left out.
///
/// A large draw's indices are marked in parts on the drawing threads (on the calling
/// thread alone, the sphere benchmark's 1.2M took ~4% of its frame, the pool idle):
/// the marks are atomic bytes, each only ever set to 1, so the parts may mark the same
/// element (a relaxed store is a plain byte store).
fn every_element_named(
    named: &mut Vec<std::sync::atomic::AtomicU8>,
    indices: &[u32],
    min: u32,
    max: u32,
) -> bool {
    use std::sync::atomic::{AtomicU8, Ordering};
    named.clear();
    named.resize_with((max - min) as usize + 1, AtomicU8::default);
    let named = &named[..];
    let mark = |part: &[u32]| {
        for &i in part {
            if let Some(n) = named.get((i - min) as usize) {
                n.store(1, Ordering::Relaxed);
            }
        }
    };
    let part = crate::pipeline::parallel_part(indices.len());
    crate::pipeline::run_parallel(indices.chunks(part), mark);
    named.iter().all(|n| n.load(Ordering::Relaxed) == 1)
}

/// The least and the greatest of `indices` ((0, 0) for none).
fn index_range(indices: &[u32]) -> (u32, u32) {
    match NATIVE_RANGE.get() {
        Some(native) => native(indices),
        None => index_range_with(indices),
    }
}

#[inline(always)]
fn index_range_with(indices: &[u32]) -> (u32, u32) {
    // Two passes, each a vector loop where the instructions exist (a u32 minimum is not
    // in the x86-64 baseline: its scalar loops took 0.6 ms for the benchmark's 1.2M
    // indices, AVX2's 0.1 ms).
    let min = indices.iter().copied().min().unwrap_or(0);
    let max = indices.iter().copied().max().unwrap_or(0);
    (min, max)
}

/// `index_range` compiled for AVX2.
///
/// # Safety
/// Only on a CPU with AVX2: `install_native_range`'s caller checks.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
pub fn index_range_avx2(indices: &[u32]) -> (u32, u32) {
    index_range_with(indices)
}

/// The signature of `index_range`.
pub type IndexRangeFn = fn(&[u32]) -> (u32, u32);

/// The index range `index_range` uses instead of its portable one, once installed.
static NATIVE_RANGE: std::sync::OnceLock<IndexRangeFn> = std::sync::OnceLock::new();

/// Makes `index_range` use `f`, which computes what it does (the C boundary installs
/// `index_range_avx2` where the CPU has AVX2). The first installation stays.
pub fn install_native_range(f: IndexRangeFn) {
    let _ = NATIVE_RANGE.set(f);
}

/// One client array: where it is and how its elements are laid out.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ArrayPointer {
    /// Whether glEnableClientState enabled it.
    pub enabled: bool,
    /// Components per element.
    pub size: i32,
    /// The component type.
    pub ty: GLenum,
    /// Bytes between elements as given (0: tightly packed).
    pub stride: i32,
    /// The address of element 0 (0 for NULL).
    pub address: usize,
}

impl ArrayPointer {
    fn new(size: i32) -> ArrayPointer {
        ArrayPointer {
            enabled: false,
            size,
            ty: GL_FLOAT,
            stride: 0,
            address: 0,
        }
    }

    /// The size in bytes of one component.
    pub fn component_bytes(&self) -> usize {
        match self.ty {
            GL_BYTE | GL_UNSIGNED_BYTE => 1,
            GL_SHORT | GL_UNSIGNED_SHORT => 2,
            GL_DOUBLE => 8,
            _ => 4,
        }
    }

    /// The distance in bytes from one element to the next.
    pub fn step(&self) -> usize {
        if self.stride > 0 {
            self.stride as usize
        } else {
            self.size.max(0) as usize * self.component_bytes()
        }
    }

    /// Whether a draw reads this array (enabled, and not NULL).
    pub fn used(&self) -> bool {
        self.enabled && self.address != 0
    }
}

/// The client vertex-array state (GL 1.5 table 6.6).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ClientArrays {
    /// GL_VERTEX_ARRAY.
    pub vertex: ArrayPointer,
    /// GL_NORMAL_ARRAY.
    pub normal: ArrayPointer,
    /// GL_COLOR_ARRAY.
    pub color: ArrayPointer,
    /// GL_TEXTURE_COORD_ARRAY (accepted; litgl has no texturing).
    pub tex_coord: ArrayPointer,
    /// GL_INDEX_ARRAY and GL_EDGE_FLAG_ARRAY enables (accepted, not drawn from).
    pub other_enabled: [bool; 2],
}

impl Default for ClientArrays {
    fn default() -> Self {
        ClientArrays {
            vertex: ArrayPointer::new(4),
            normal: ArrayPointer::new(3),
            color: ArrayPointer::new(4),
            tex_coord: ArrayPointer::new(4),
            other_enabled: [false; 2],
        }
    }
}

/// The most elements a buffer the context keeps between array draws may hold (2^21:
/// about 100 MB of array vertices).
const KEPT_ARRAY_ELEMENTS: usize = 1 << 21;

/// A draw's buffer as the context keeps it for the next draw: whole, or empty when a huge
/// draw grew it past KEPT_ARRAY_ELEMENTS (not held for the context's life).
fn kept<T>(v: Vec<T>) -> Vec<T> {
    if v.capacity() <= KEPT_ARRAY_ELEMENTS {
        v
    } else {
        Vec::new()
    }
}

/// One element of the arrays as a draw uses it: the attributes of the enabled arrays,
/// converted to float as glVertex, glNormal and glColor convert them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArrayVertex {
    /// The position (from the vertex array; (0, 0, 0, 1) filled in).
    pub position: Vec4,
    /// The normal, when the normal array is used.
    pub normal: Option<Vec3>,
    /// The colour, when the colour array is used.
    pub color: Option<Vec4>,
}

impl ArrayVertex {
    /// The batch vertex: the current colour and normal where no array gives them.
    #[inline(always)]
    pub fn with_current(&self, color: Vec4, normal: glam::Vec3A) -> BatchVertex {
        BatchVertex {
            position: self.position,
            color: self.color.unwrap_or(color),
            normal: self.normal.map_or(normal, glam::Vec3A::from),
        }
    }
}

/// The offsets, in bytes from the start of an interleaved element, of glInterleavedArrays'
/// formats (GL 1.5 table 2.5): (colour size and type, colour offset), normal offset,
/// vertex size, vertex offset, texture size, element size.
struct Interleaved {
    color: Option<(i32, GLenum, usize)>,
    normal: Option<usize>,
    vertex: (i32, usize),
    tex: Option<i32>,
    size: usize,
}

fn interleaved(format: GLenum) -> Option<Interleaved> {
    const F: usize = 4;
    let c4ub = (4, GL_UNSIGNED_BYTE);
    let i = |color: Option<(i32, GLenum, usize)>, normal, vertex, tex, size| Interleaved {
        color,
        normal,
        vertex,
        tex,
        size,
    };
    Some(match format {
        GL_V2F => i(None, None, (2, 0), None, 2 * F),
        GL_V3F => i(None, None, (3, 0), None, 3 * F),
        GL_C4UB_V2F => i(Some((c4ub.0, c4ub.1, 0)), None, (2, F), None, 3 * F),
        GL_C4UB_V3F => i(Some((c4ub.0, c4ub.1, 0)), None, (3, F), None, 4 * F),
        GL_C3F_V3F => i(Some((3, GL_FLOAT, 0)), None, (3, 3 * F), None, 6 * F),
        GL_N3F_V3F => i(None, Some(0), (3, 3 * F), None, 6 * F),
        GL_C4F_N3F_V3F => i(
            Some((4, GL_FLOAT, 0)),
            Some(4 * F),
            (3, 7 * F),
            None,
            10 * F,
        ),
        GL_T2F_V3F => i(None, None, (3, 2 * F), Some(2), 5 * F),
        GL_T4F_V4F => i(None, None, (4, 4 * F), Some(4), 8 * F),
        GL_T2F_C4UB_V3F => i(
            Some((c4ub.0, c4ub.1, 2 * F)),
            None,
            (3, 3 * F),
            Some(2),
            6 * F,
        ),
        GL_T2F_C3F_V3F => i(Some((3, GL_FLOAT, 2 * F)), None, (3, 5 * F), Some(2), 8 * F),
        GL_T2F_N3F_V3F => i(None, Some(2 * F), (3, 5 * F), Some(2), 8 * F),
        GL_T2F_C4F_N3F_V3F => i(
            Some((4, GL_FLOAT, 2 * F)),
            Some(6 * F),
            (3, 9 * F),
            Some(2),
            12 * F,
        ),
        GL_T4F_C4F_N3F_V4F => i(
            Some((4, GL_FLOAT, 4 * F)),
            Some(8 * F),
            (4, 11 * F),
            Some(4),
            15 * F,
        ),
        _ => return None,
    })
}

impl Context {
    /// The client vertex-array state.
    pub fn client_arrays(&self) -> &ClientArrays {
        &self.arrays
    }

    pub(crate) fn set_client_arrays(&mut self, arrays: ClientArrays) {
        self.arrays = arrays;
    }

    /// glEnableClientState / glDisableClientState.
    pub fn client_state(&mut self, array: GLenum, on: bool) {
        // §2.6.3 lets an implementation skip this error; litgl gives it, so a call
        // between glBegin and glEnd changes nothing.
        if let Err(e) = self.outside_begin_end() {
            self.error(e);
            return;
        }
        let a = &mut self.arrays;
        match array {
            GL_VERTEX_ARRAY => a.vertex.enabled = on,
            GL_NORMAL_ARRAY => a.normal.enabled = on,
            GL_COLOR_ARRAY => a.color.enabled = on,
            GL_TEXTURE_COORD_ARRAY => a.tex_coord.enabled = on,
            GL_INDEX_ARRAY => a.other_enabled[0] = on,
            GL_EDGE_FLAG_ARRAY => a.other_enabled[1] = on,
            _ => self.error(GlError::InvalidEnum),
        }
    }

    /// Whether a client array is enabled (glIsEnabled), or None for another name.
    pub(crate) fn client_state_enabled(&self, array: GLenum) -> Option<bool> {
        let a = &self.arrays;
        Some(match array {
            GL_VERTEX_ARRAY => a.vertex.enabled,
            GL_NORMAL_ARRAY => a.normal.enabled,
            GL_COLOR_ARRAY => a.color.enabled,
            GL_TEXTURE_COORD_ARRAY => a.tex_coord.enabled,
            GL_INDEX_ARRAY => a.other_enabled[0],
            GL_EDGE_FLAG_ARRAY => a.other_enabled[1],
            _ => return None,
        })
    }

    fn set_pointer(
        &mut self,
        which: GLenum,
        size: i32,
        ty: GLenum,
        stride: i32,
        address: usize,
    ) -> GlResult {
        self.outside_begin_end()?;
        let (sizes, types): (&[i32], &[GLenum]) = match which {
            GL_VERTEX_ARRAY => (&[2, 3, 4], &[GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
            GL_NORMAL_ARRAY => (&[3], &[GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
            GL_COLOR_ARRAY => (
                &[3, 4],
                &[
                    GL_BYTE,
                    GL_UNSIGNED_BYTE,
                    GL_SHORT,
                    GL_UNSIGNED_SHORT,
                    GL_INT,
                    GL_UNSIGNED_INT,
                    GL_FLOAT,
                    GL_DOUBLE,
                ],
            ),
            _ => (&[1, 2, 3, 4], &[GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
        };
        if !sizes.contains(&size) || stride < 0 {
            return Err(GlError::InvalidValue);
        }
        if !types.contains(&ty) {
            return Err(GlError::InvalidEnum);
        }
        let a = match which {
            GL_VERTEX_ARRAY => &mut self.arrays.vertex,
            GL_NORMAL_ARRAY => &mut self.arrays.normal,
            GL_COLOR_ARRAY => &mut self.arrays.color,
            _ => &mut self.arrays.tex_coord,
        };
        a.size = size;
        a.ty = ty;
        a.stride = stride;
        a.address = address;
        Ok(())
    }

    /// glVertexPointer.
    pub fn vertex_pointer(&mut self, size: i32, ty: GLenum, stride: i32, address: usize) {
        let r = self.set_pointer(GL_VERTEX_ARRAY, size, ty, stride, address);
        self.check(r);
    }

    /// glNormalPointer.
    pub fn normal_pointer(&mut self, ty: GLenum, stride: i32, address: usize) {
        let r = self.set_pointer(GL_NORMAL_ARRAY, 3, ty, stride, address);
        self.check(r);
    }

    /// glColorPointer.
    pub fn color_pointer(&mut self, size: i32, ty: GLenum, stride: i32, address: usize) {
        let r = self.set_pointer(GL_COLOR_ARRAY, size, ty, stride, address);
        self.check(r);
    }

    /// glTexCoordPointer (accepted; texture coordinates are not used).
    pub fn tex_coord_pointer(&mut self, size: i32, ty: GLenum, stride: i32, address: usize) {
        let r = self.set_pointer(GL_TEXTURE_COORD_ARRAY, size, ty, stride, address);
        self.check(r);
    }

    /// glInterleavedArrays: sets up and enables the arrays of `format` at `address`
    /// (stride 0: the format's own element size), and disables the others.
    pub fn interleaved_arrays(&mut self, format: GLenum, stride: i32, address: usize) {
        if let Err(e) = self.outside_begin_end() {
            self.error(e);
            return;
        }
        let Some(f) = interleaved(format) else {
            self.error(GlError::InvalidEnum);
            return;
        };
        if stride < 0 {
            self.error(GlError::InvalidValue);
            return;
        }
        let stride = if stride == 0 { f.size as i32 } else { stride };
        let at = |offset: usize| address.wrapping_add(offset);
        let a = &mut self.arrays;
        a.other_enabled = [false; 2];
        let set = |p: &mut ArrayPointer, on: bool, size: i32, ty: GLenum, addr: usize| {
            p.enabled = on;
            if on {
                *p = ArrayPointer {
                    enabled: true,
                    size,
                    ty,
                    stride,
                    address: addr,
                };
            }
        };
        match f.tex {
            Some(n) => set(&mut a.tex_coord, true, n, GL_FLOAT, at(0)),
            None => a.tex_coord.enabled = false,
        }
        match f.color {
            Some((n, ty, off)) => set(&mut a.color, true, n, ty, at(off)),
            None => a.color.enabled = false,
        }
        match f.normal {
            Some(off) => set(&mut a.normal, true, 3, GL_FLOAT, at(off)),
            None => a.normal.enabled = false,
        }
        set(&mut a.vertex, true, f.vertex.0, GL_FLOAT, at(f.vertex.1));
    }

    /// The checks of glDrawArrays / glDrawElements before any array is read: the mode,
    /// a non-negative count, and not between glBegin and glEnd.
    pub fn check_array_draw(&mut self, mode: GLenum, count: i32) -> bool {
        let r = (|| {
            PrimitiveMode::try_from(mode)?;
            if count < 0 {
                return Err(GlError::InvalidValue);
            }
            self.outside_begin_end()
        })();
        match r {
            Ok(()) => true,
            Err(e) => {
                self.error(e);
                false
            }
        }
    }

    /// The primitive mode of an array draw, or None with its error recorded.
    fn array_draw_mode(&mut self, mode: GLenum) -> Option<PrimitiveMode> {
        let r = (|| {
            let m = PrimitiveMode::try_from(mode)?;
            self.outside_begin_end()?;
            Ok(m)
        })();
        r.map_err(|e| self.error(e)).ok()
    }

    /// The draw of glDrawArrays (`indexed` false) or glDrawElements (true): `vertices`
    /// are the array elements in the order the draw uses them.
    ///
    /// Following Mesa: an indexed GL_QUADS draw splits each quad (a, b, c, d) into
    /// (a, b, d) and (b, c, d), as display lists do, where glDrawArrays splits it as
    /// immediate mode does.
    pub fn draw_array_vertices(&mut self, mode: GLenum, vertices: &[ArrayVertex], indexed: bool) {
        record!(self, Command::ArrayDraw(mode, vertices.to_vec()));
        let Some(mode) = self.array_draw_mode(mode) else {
            return;
        };
        if vertices.is_empty() {
            return;
        }
        self.flush_vertices();
        let (color, normal) = (self.state.current.color, self.state.current.normal);
        if vertices[0].color.is_some() {
            self.batch.mark_color_varying();
        }
        self.batch.begin(mode);
        for v in vertices {
            self.batch.push(v.with_current(color, normal));
        }
        if indexed || self.lists.list_semantics() {
            self.batch.split_quads_as_list();
        }
        self.batch.end();
        self.flush_vertices();
    }

    /// The draw of glDrawElements with its repeated indices read once: `vertices` are
    /// the array elements the draw reads (see `DistinctElements`), `elements`
    /// the draw's sequence of positions in `vertices`. Each distinct element is then
    /// transformed and lit once; the pixels are those of `draw_array_vertices` with the
    /// elements written out (vertex processing is a pure function of the vertex).
    pub fn draw_indexed_vertices(
        &mut self,
        mode: GLenum,
        vertices: &[ArrayVertex],
        elements: &[u32],
    ) {
        // A display list keeps the draw written out, as glDrawElements always recorded it.
        record!(
            self,
            Command::ArrayDraw(
                mode,
                elements
                    .iter()
                    .filter_map(|&e| vertices.get(e as usize).copied())
                    .collect()
            )
        );
        let Some(mode) = self.array_draw_mode(mode) else {
            return;
        };
        if vertices.is_empty() || elements.iter().any(|&e| e as usize >= vertices.len()) {
            return;
        }
        self.flush_vertices();
        let (color, normal) = (self.state.current.color, self.state.current.normal);
        if vertices[0].color.is_some() {
            self.batch.mark_color_varying();
        }
        let batch_vertices = vertices.iter().map(|v| v.with_current(color, normal));
        // As `draw_array_vertices` with `indexed`: quads split as display lists do.
        let fill = |out: &mut Vec<BatchVertex>| out.extend(batch_vertices);
        self.batch.push_indexed(mode, fill, &mut elements.to_vec());
        self.flush_vertices();
    }

    /// Whether a display list is being compiled (array draws are then recorded written
    /// out: `draw_indexed_vertices`).
    pub fn compiling_list(&self) -> bool {
        self.lists.recording()
    }

    /// The draw of glDrawElements of `d.indices` outside display lists: the array
    /// elements `d.find` names are read once each, by `fill` (the `ffi` layer's reader
    /// of the caller's arrays), which appends to the vector it is given, for each of the
    /// elements it is given in order, its vertex with the current colour and normal it
    /// is given where no array (`color_array`: the colour array is used) gives them
    /// (`ArrayVertex::with_current`); each is then transformed and lit once, and the
    /// pixels are those of `draw_indexed_vertices`. The vertices go straight into the
    /// batch, and the draw's positions are handed over, not copied
    /// (`Batch::push_indexed`): through a buffer of `ArrayVertex` and a copy of the
    /// positions, the sphere benchmark's 100k elements and 1.2M positions took about
    /// 1.2 ms of the calling thread's time, a fifth of its frame.
    pub fn draw_elements(
        &mut self,
        mode: GLenum,
        d: &mut DistinctElements,
        color_array: bool,
        fill: impl FnOnce(&[u32], Vec4, glam::Vec3A, &mut Vec<BatchVertex>),
    ) {
        let Some(mode) = self.array_draw_mode(mode) else {
            return;
        };
        d.find();
        if d.distinct.is_empty() {
            return;
        }
        self.flush_vertices();
        let (color, normal) = (self.state.current.color, self.state.current.normal);
        if color_array {
            self.batch.mark_color_varying();
        }
        let distinct = &d.distinct;
        let mut pushed = 0;
        let fill = |out: &mut Vec<BatchVertex>| {
            fill(distinct, color, normal, out);
            pushed = out.len();
        };
        self.batch.push_indexed(mode, fill, &mut d.elements);
        if pushed != distinct.len() {
            // A reader that did not give one vertex per element (never the ffi layer's):
            // the positions could name vertices that are not there, so nothing is drawn.
            self.batch.clear();
            return;
        }
        self.flush_vertices();
    }

    /// An empty buffer for the elements of an array draw (the one the last draw used,
    /// keeping its capacity).
    pub fn take_array_buffer(&mut self) -> Vec<ArrayVertex> {
        let mut v = std::mem::take(&mut self.array_buffer);
        v.clear();
        v
    }

    /// The buffers of the distinct elements of an indexed draw (`DistinctElements`), those
    /// the last draw used.
    pub fn take_distinct_elements(&mut self) -> DistinctElements {
        std::mem::take(&mut self.distinct_elements)
    }

    /// Gives the buffers of `take_distinct_elements` back for the next draw.
    pub fn return_distinct_elements(&mut self, mut d: DistinctElements) {
        d.trim();
        self.distinct_elements = d;
    }

    /// Gives the buffer of `take_array_buffer` back for the next draw (`kept`).
    pub fn return_array_buffer(&mut self, v: Vec<ArrayVertex>) {
        self.array_buffer = kept(v);
    }

    /// Records GL_INVALID_ENUM (for checks the `ffi` layer makes, such as an index type).
    pub fn report_invalid_enum(&mut self) {
        self.error(GlError::InvalidEnum);
    }

    /// Records GL_INVALID_VALUE (for checks the `ffi` layer makes).
    pub fn report_invalid_value(&mut self) {
        self.error(GlError::InvalidValue);
    }

    /// The vertex-array queries, or None for another name.
    pub(crate) fn query_arrays(&self, pname: GLenum) -> Option<QueryValue> {
        let a = &self.arrays;
        let int = |v: i64| QueryValue::ints(&[v]);
        if let Some(on) = self.client_state_enabled(pname) {
            return Some(QueryValue::bools(&[on]));
        }
        Some(match pname {
            GL_VERTEX_ARRAY_SIZE => int(a.vertex.size as i64),
            GL_VERTEX_ARRAY_TYPE => int(a.vertex.ty as i64),
            GL_VERTEX_ARRAY_STRIDE => int(a.vertex.stride as i64),
            GL_NORMAL_ARRAY_TYPE => int(a.normal.ty as i64),
            GL_NORMAL_ARRAY_STRIDE => int(a.normal.stride as i64),
            GL_COLOR_ARRAY_SIZE => int(a.color.size as i64),
            GL_COLOR_ARRAY_TYPE => int(a.color.ty as i64),
            GL_COLOR_ARRAY_STRIDE => int(a.color.stride as i64),
            GL_TEXTURE_COORD_ARRAY_SIZE => int(a.tex_coord.size as i64),
            GL_TEXTURE_COORD_ARRAY_TYPE => int(a.tex_coord.ty as i64),
            GL_TEXTURE_COORD_ARRAY_STRIDE => int(a.tex_coord.stride as i64),
            _ => return None,
        })
    }

    /// glGetPointerv: the address of an array, or None (GL_INVALID_ENUM) for another name.
    pub fn get_pointer(&mut self, pname: GLenum) -> Option<usize> {
        if let Err(e) = self.outside_begin_end() {
            self.error(e);
            return None;
        }
        let a = &self.arrays;
        let v = match pname {
            GL_VERTEX_ARRAY_POINTER => a.vertex.address,
            GL_NORMAL_ARRAY_POINTER => a.normal.address,
            GL_COLOR_ARRAY_POINTER => a.color.address,
            GL_TEXTURE_COORD_ARRAY_POINTER => a.tex_coord.address,
            GL_INDEX_ARRAY_POINTER | GL_EDGE_FLAG_ARRAY_POINTER => 0,
            _ => {
                self.error(GlError::InvalidEnum);
                return None;
            }
        };
        Some(v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distinct_elements_name_each_index_once_in_order_of_first_use() {
        // A small range (the table) and one far beyond the draw's length (the map).
        for indices in [
            vec![3, 1, 3, 0, 1, 7, 3],
            vec![4_000_000_000, 5, 4_000_000_000, 9],
        ] {
            let mut d = DistinctElements {
                indices: indices.clone(),
                ..Default::default()
            };
            d.find();
            let (distinct, elements) = (&d.distinct, &d.elements);
            let mut seen = Vec::new();
            for &i in &indices {
                if !seen.contains(&i) {
                    seen.push(i);
                }
            }
            assert_eq!(*distinct, seen);
            let back: Vec<u32> = elements.iter().map(|&e| distinct[e as usize]).collect();
            assert_eq!(back, indices);
        }
        // Buffers reused from a larger draw hold only the new draw's values.
        let mut d = DistinctElements::default();
        let find = |d: &mut DistinctElements, indices: &[u32]| {
            d.indices = indices.to_vec();
            d.find();
        };
        find(&mut d, &[5, 6, 5, 7]);
        find(&mut d, &[2, 2]);
        assert_eq!((&d.distinct[..], &d.elements[..]), (&[2][..], &[0, 0][..]));
        find(&mut d, &[]);
        assert!(d.distinct.is_empty() && d.elements.is_empty());
    }

    /// Indices whose range is no longer than the draw and who name every element of it
    /// give the whole range, in order (from 0 the positions are the indices
    /// themselves); otherwise only the indices used, in the order of first use: an
    /// element that no index names is never read.
    #[test]
    fn distinct_elements_are_the_range_where_it_is_no_longer_than_the_draw() {
        let mut d = DistinctElements::default();
        for (indices, range) in [
            (vec![5, 6, 5, 7, 6], Some(5..=7)),
            (vec![0, 2, 1, 2, 0, 1], Some(0..=2)),
            (vec![9], Some(9..=9)),
            (vec![4, 4], Some(4..=4)),
            (vec![0, 2], None),
            (vec![0, 3, 1], None),
            // A range shorter than the draw with an element no index names: only the
            // named ones are read.
            (vec![0, 2, 0, 2, 0, 2], None),
            (vec![7, 9, 7, 9, 9, 7, 9], None),
            (vec![u32::MAX, 0], None),
        ] {
            d.indices = indices.clone();
            d.find();
            match range {
                Some(r) => assert_eq!(d.distinct, r.collect::<Vec<u32>>(), "{indices:?}"),
                None => {
                    let mut seen = Vec::new();
                    for &i in &indices {
                        if !seen.contains(&i) {
                            seen.push(i);
                        }
                    }
                    assert_eq!(d.distinct, seen);
                }
            }
            let back: Vec<u32> = d.elements.iter().map(|&e| d.distinct[e as usize]).collect();
            assert_eq!(back, indices);
        }
    }

    /// `Context::draw_elements` draws nothing, and does not panic, when its reader gives
    /// fewer vertices than the draw names; with every vertex it draws.
    #[test]
    fn a_reader_short_of_vertices_draws_nothing() {
        let draw = |short: bool| {
            let mut c = Context::new(super::super::ContextConfig {
                depth_bits: 24,
                stencil_bits: 0,
                accum_bits: 0,
            });
            c.bind_framebuffer(8, 8).unwrap();
            let corners = [(-1.0, -1.0), (1.0, -1.0), (0.0, 1.0)];
            let mut d = DistinctElements {
                indices: vec![0, 1, 2],
                ..Default::default()
            };
            c.draw_elements(
                GL_TRIANGLES,
                &mut d,
                false,
                |distinct, color, normal, out| {
                    for &i in &distinct[usize::from(short)..] {
                        let (x, y) = corners[i as usize];
                        out.push(BatchVertex {
                            position: Vec4::new(x, y, 0.0, 1.0),
                            color,
                            normal,
                        });
                    }
                },
            );
            c.finish();
            c.framebuffer()
                .color()
                .iter()
                .filter(|p| p[..3] != [0, 0, 0])
                .count()
        };
        assert!(draw(false) > 10);
        assert_eq!(draw(true), 0);
    }
}
