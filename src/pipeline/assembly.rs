//! glBegin/glEnd bookkeeping: the batch of vertices waiting to be drawn, and how each
//! primitive mode is decomposed into triangles and lines.
//!
//! A batch collects the vertices of successive glBegin/glEnd pairs until some state change
//! makes the context draw it (Mesa's FLUSH_VERTICES). Like Mesa's vbo module
//! (`vbo_exec.c`, `vbo_merge_draws`), a pair of the same mode as the previous one is merged
//! into the previous draw when that draw holds whole primitives and the mode is one of
//! POINTS, LINES, TRIANGLES or QUADS. The merge matters because the decision to clip is
//! made per draw, and it changes how quads are split (see `Path`).

use glam::{Vec3A, Vec4};

use crate::enums::PrimitiveMode;
use crate::state::lighting::{Material, MaterialFace, MaterialParam};

/// One vertex as glVertex captured it, with the current attributes of that moment.
#[derive(Clone, Copy, Debug)]
pub struct BatchVertex {
    /// Object-space position (x, y, z, w).
    pub position: Vec4,
    /// The current colour, unclamped.
    pub color: Vec4,
    /// The current normal.
    pub normal: Vec3A,
}

/// A glMaterial call made between glBegin and glEnd: it applies from the next vertex on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaterialChange {
    /// The index in the batch of the first vertex it applies to.
    pub vertex: usize,
    /// The faces it changes.
    pub face: MaterialFace,
    /// The parameter.
    pub param: MaterialParam,
    /// The value (shininess in x).
    pub value: Vec4,
}

/// A run of vertices drawn with one primitive mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Draw {
    /// The primitive mode (GL_LINE_LOOP is stored as a strip closed by a copy of its
    /// first vertex, as Mesa's vbo module does).
    pub mode: PrimitiveMode,
    /// Index of the first vertex in the batch.
    pub start: usize,
    /// Number of vertices.
    pub count: usize,
}

/// The vertices of a batch sealed at a time: a run this long is taken out of the batch
/// being recorded and shaded by the drawing pool meanwhile (`Batch::seal`). (With the
/// runs' vectors given back once shaded, 8192 vertices, 384 KiB, a run: sphere_tris_1
/// took 0.91 of the time of 16384, sphere_tris_8 0.97, api_offscreen 0.95, with the
/// same instructions; 4096 took 1.02-1.06 of 8192. The repeated-vertex table, which
/// the shading thread keeps across the runs of a batch, has as many slots as a run has
/// vertices, `VertexCache::BITS`.)
pub const SEALED_RUN: usize = 1 << 13;

/// Which emptied vector the next sealed run is recorded into (`RunBuffers`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Reuse {
    /// The one given back last: its lines are still in the caches, the shading thread's
    /// mostly (it read them last).
    Recent,
    /// The one given back longest ago: its lines are mostly in no cache any more.
    Oldest,
}

impl Reuse {
    /// The other kind.
    fn other(self) -> Reuse {
        match self {
            Reuse::Recent => Reuse::Oldest,
            Reuse::Oldest => Reuse::Recent,
        }
    }
}

/// The emptied vectors of a batch's sealed runs, and which of them each next run is
/// recorded into.
///
/// Writing a line that the shading thread has just read takes it back from that
/// thread's cache. On this VM the cost of that changes with where the host runs the two
/// vCPUs: a line's round trip between two threads took ~135 ns most of the time, and
/// ~500 ns in spells lasting seconds (`bench/round_trip.c`). In those spells, recording
/// into the vector given back last made glVertex3f about three times slower
/// (api_offscreen 14.3 against 5.1 ns a call); into one given back a batch earlier,
/// whose lines the caches had let go, 7.0 ns, but outside the spells that one is the
/// slower (6.27 against 5.15 ns). So each run's time from its first vertex to its seal
/// is kept, per vertex, for the kind of vector it was recorded into; the next run takes
/// the kind with the lower time (`Oldest` only by MARGIN), and one run in EXPLORE the
/// other kind, so that a change of spell is seen. Against always the last vector, in
/// 500 interleaved pairs: in the spells (23 pairs) api_offscreen took 0.44 of the time,
/// api_degenerate 0.51, sphere_tris_1 0.91; outside them 1.006, 1.010, 1.023.
///
/// The price: `Oldest` needs as many vectors kept as the last batch sealed runs (at most
/// HOLD: 36 MiB for the API scenes' 122 runs a batch, where there were three), and the
/// new ones' page faults fall in a program's first batch (the API scenes' first frame
/// took 38-47 ms, against 28-35 ms with `Recent` alone). Trying `Oldest` only once
/// `Recent` had slowed took that away, but a program that runs inside one spell (the
/// benchmark's last a tenth of a second each) then never tried it; trying it from the
/// second batch on moved the cost to the second frame. Which vector a run is recorded
/// into changes nothing drawn, so a time measured never changes a pixel.
#[derive(Clone, Debug, Default)]
struct RunBuffers {
    /// The emptied vectors, in the order they were given back.
    spare: std::collections::VecDeque<Vec<BatchVertex>>,
    /// Per kind (`Reuse` as an index), the recent time a vertex took to record, in ns (a
    /// moving average; None before one was measured).
    cost: [Option<f64>; 2],
    /// Runs started, for `EXPLORE`.
    runs: u64,
    /// The run being recorded: when it started and the kind of vector it went to (None
    /// for a vector new to the batch, whose first writes take page faults, and before
    /// a batch's first run: not measured).
    current: Option<(std::time::Instant, Option<Reuse>)>,
    /// How many runs the last batch sealed: `Oldest` takes a vector only once that many
    /// (at most HOLD) are kept, so that a small batch does not make many.
    last_runs: usize,
}

impl RunBuffers {
    /// One run in this many takes the kind of vector its times do not prefer.
    const EXPLORE: u64 = 32;

    /// `Oldest` is preferred only below this much of `Recent`'s time: outside the slow
    /// spells (see above) the two differ by less than the runs' own spread for some
    /// scenes, and `Oldest` is never the faster there by much.
    const MARGIN: f64 = 0.8;

    /// At most this many vectors are kept given back for `Oldest` to take the first of:
    /// 96 runs of 384 KiB, 36 MiB, more than this VM's last-level cache (32 MiB).
    const HOLD: usize = 96;

    /// The weight of a new time in the moving average.
    const WEIGHT: f64 = 1.0 / 8.0;

    /// Keeps an emptied run's vector.
    fn give_back(&mut self, mut v: Vec<BatchVertex>) {
        v.clear();
        self.spare.push_back(v);
    }

    /// The vector for the run recorded after the batch's `k`-th seal, taken at that
    /// seal: the run recorded since the last call (none at a batch's first seal) is
    /// timed first.
    fn take(&mut self, k: usize) -> Vec<BatchVertex> {
        let now = std::time::Instant::now();
        if let Some((start, Some(kind))) = self.current {
            let ns = now.duration_since(start).as_nanos() as f64 / SEALED_RUN as f64;
            self.note(kind, ns);
        }
        let kind = self.choose();
        let taken = self.take_kind(kind, k);
        self.current = Some((now, taken.as_ref().map(|_| kind)));
        taken.unwrap_or_else(|| Vec::with_capacity(SEALED_RUN))
    }

    /// The vector of `kind` for the run after the batch's `k`-th seal, if one is kept:
    /// for `Oldest`, only once as many are kept as the last batch's runs or k (at most
    /// HOLD), so that it is one given back that many runs ago (a new one is made
    /// meanwhile).
    fn take_kind(&mut self, kind: Reuse, k: usize) -> Option<Vec<BatchVertex>> {
        match kind {
            Reuse::Recent => self.spare.pop_back(),
            Reuse::Oldest if self.spare.len() >= Self::HOLD.min(self.last_runs.max(k)) => {
                self.spare.pop_front()
            }
            Reuse::Oldest => None,
        }
    }

    /// Records that a run recorded into `kind` took `ns` a vertex.
    fn note(&mut self, kind: Reuse, ns: f64) {
        let c = &mut self.cost[kind as usize];
        *c = Some(c.map_or(ns, |c| c + (ns - c) * Self::WEIGHT));
    }

    /// The kind of vector for the next run.
    fn choose(&mut self) -> Reuse {
        self.runs += 1;
        let preferred = match self.cost {
            // Each kind until it is measured (`Oldest` is measured once enough vectors
            // are in use, `take`).
            [_, None] => return Reuse::Oldest,
            [None, _] => return Reuse::Recent,
            [Some(recent), Some(oldest)] if oldest < recent * Self::MARGIN => Reuse::Oldest,
            _ => Reuse::Recent,
        };
        if self.runs.is_multiple_of(Self::EXPLORE) {
            preferred.other()
        } else {
            preferred
        }
    }

    /// The batch was drawn, having sealed `runs` runs: the next run's time starts at the
    /// next batch's first seal.
    fn batch_done(&mut self, runs: usize) {
        self.current = None;
        if runs > 0 {
            self.last_runs = runs;
        }
    }
}

/// Vertices and draws waiting to be drawn.
#[derive(Clone, Debug, Default)]
pub struct Batch {
    /// The vertices after the sealed runs (all of them when none is sealed).
    vertices: Vec<BatchVertex>,
    /// Runs of SEALED_RUN vertices each, from the batch's first vertex on, handed out to
    /// be shaded while the batch is recorded; `vertices` continues after them. A run
    /// whose shading is done may be given back before the draw (`recycle_next_run`): it is
    /// then empty.
    sealed: Vec<std::sync::Arc<Vec<BatchVertex>>>,
    /// The first vertex of the batch, kept when the first run is sealed (`first_vertex`).
    first: Option<BatchVertex>,
    /// How many of the sealed runs from the first on were offered back
    /// (`recycle_next_run`).
    recycled: usize,
    /// Emptied vectors of sealed runs, kept for the next runs.
    buffers: RunBuffers,
    /// How many vertices `vertices` may hold before `push_within_capacity` refuses: its
    /// capacity, but first SEALED_RUN, so that a run can be sealed when it is full, and
    /// none while no primitive is open (so that glVertex3f's common case tests the room
    /// alone: a vertex outside glBegin/glEnd takes the general path, which ignores it),
    /// nor while `slow`.
    room: usize,
    /// Whether every vertex is refused by `push_within_capacity`, for the caller's general
    /// path to take (`Context::vertex`): while a display list is compiled, whose commands
    /// that path records.
    slow: bool,
    /// With an indexed draw (`push_indexed`), the vertex of each draw position: the
    /// draws then count positions in here. Empty otherwise.
    elements: Vec<u32>,
    draws: Vec<Draw>,
    open: Option<(PrimitiveMode, usize)>,
    /// The front and back materials as they were before the first change in the batch.
    materials_at_start: Option<[Material; 2]>,
    material_changes: Vec<MaterialChange>,
    /// Whether glColor was called between glBegin and glEnd in this batch (Mesa's vbo
    /// then makes the colour a per-vertex attribute).
    color_varying: bool,
}

impl Batch {
    /// glColor between glBegin and glEnd: the colour becomes a per-vertex attribute of
    /// this batch.
    pub fn mark_color_varying(&mut self) {
        self.color_varying = true;
    }

    /// Whether the colour is a per-vertex attribute of this batch. When it is not, every
    /// vertex has the same colour, and Mesa's fixed-function fragment program reads it as
    /// a constant instead of interpolating it (`ff_fragment_shader.cpp`).
    pub fn color_varying(&self) -> bool {
        self.color_varying
    }

    /// Whether nothing is waiting to be drawn.
    pub fn is_empty(&self) -> bool {
        self.draws.is_empty()
    }

    /// The vertices of every draw, when none is sealed (the vertices after the sealed runs
    /// otherwise).
    pub fn vertices(&self) -> &[BatchVertex] {
        &self.vertices
    }

    /// How many vertices the batch holds, sealed ones included.
    #[inline]
    pub fn len(&self) -> usize {
        self.sealed.len() * SEALED_RUN + self.vertices.len()
    }

    /// Vertex `i` of the batch (sealed or not).
    pub fn vertex(&self, i: usize) -> Option<&BatchVertex> {
        match self.sealed.get(i / SEALED_RUN) {
            Some(run) => run.get(i % SEALED_RUN),
            None => self.vertices.get(i - self.sealed.len() * SEALED_RUN),
        }
    }

    /// The sealed runs, in order (a run given back by `recycle_next_run` is empty).
    pub fn sealed(&self) -> &[std::sync::Arc<Vec<BatchVertex>>] {
        &self.sealed
    }

    /// The batch's first vertex, if any (kept when its run is given back).
    pub fn first_vertex(&self) -> Option<BatchVertex> {
        self.first.or_else(|| self.vertex(0).copied())
    }

    /// How many sealed runs `recycle_next_run` offered back.
    pub fn recycled(&self) -> usize {
        self.recycled
    }

    /// Offers the next sealed run not offered yet (`recycled`) back: its vertices are
    /// kept for the next runs to be recorded into once no one else holds them (its
    /// shading is done, and its vertices let go), else it is left as it is. The run's
    /// vertices can no longer be read then (`vertex` finds none, `unsealed` gives
    /// nothing); its shading stands for them.
    pub fn recycle_next_run(&mut self) -> bool {
        let k = self.recycled;
        let Some(run) = self.sealed.get_mut(k) else {
            return false;
        };
        self.recycled += 1;
        if run.is_empty() {
            return false;
        }
        let taken = std::mem::take(run);
        match std::sync::Arc::try_unwrap(taken) {
            Ok(v) => {
                self.buffers.give_back(v);
                true
            }
            Err(shared) => {
                *run = shared;
                false
            }
        }
    }

    /// Puts the sealed runs from the one holding vertex `start` on back in place (their
    /// vertices before `vertices`): false, with nothing changed, if one of them was given
    /// back (`recycle_next_run`). Their shadings must be let go (`EarlyShading::truncate`).
    pub fn unseal_from(&mut self, start: usize) -> bool {
        let k = start / SEALED_RUN;
        if k >= self.sealed.len() {
            return true;
        }
        if self.sealed[k..].iter().any(|r| r.is_empty()) {
            return false;
        }
        let mut vertices = Vec::with_capacity(self.len() - k * SEALED_RUN);
        for run in self.sealed.drain(k..) {
            vertices.extend_from_slice(&run);
        }
        vertices.extend_from_slice(&self.vertices);
        self.vertices = vertices;
        if self.sealed.is_empty() {
            self.first = None;
        }
        self.recycled = self.recycled.min(self.sealed.len());
        self.set_room();
        true
    }

    /// Puts the sealed runs back in place: every vertex in one vector again (the runs'
    /// shadings must be let go: `EarlyShading::reset`); false, with nothing changed, if
    /// one was given back (`recycle_next_run`).
    pub fn unseal(&mut self) -> bool {
        self.unseal_from(0)
    }

    /// A copy of the batch with its sealed runs put back in place (`unseal`), if none
    /// was given back.
    pub fn unsealed(&self) -> Option<Batch> {
        let mut b = self.clone();
        b.buffers = RunBuffers::default();
        b.unseal().then_some(b)
    }

    /// Whether a run sealed so far holds a vertex of the open primitive (begun at
    /// `start`).
    pub fn open_primitive_sealed(&self) -> bool {
        self.open
            .is_some_and(|(_, start)| start < self.sealed.len() * SEALED_RUN)
    }

    /// Whether the vertices after the sealed runs make a whole run, ready to be sealed.
    #[inline]
    pub fn run_full(&self) -> bool {
        self.vertices.len() == SEALED_RUN
    }

    /// Takes the full run after the sealed ones out of the batch, to be shaded while the
    /// batch is recorded: its first vertex's index and the run (None unless `run_full`).
    /// The batch keeps a share of it and goes on as before (indices count sealed
    /// vertices too).
    pub fn seal(&mut self) -> Option<(usize, std::sync::Arc<Vec<BatchVertex>>)> {
        if !self.run_full() {
            return None;
        }
        let first = self.len() - SEALED_RUN;
        if self.sealed.is_empty() {
            self.first = self.vertices.first().copied();
        }
        let next = self.buffers.take(self.sealed.len() + 1);
        let run = std::sync::Arc::new(std::mem::replace(&mut self.vertices, next));
        self.sealed.push(run.clone());
        self.set_room();
        Some((first, run))
    }

    /// The vertices after the sealed runs may take room up to a full run first (where
    /// `push_within_capacity` refuses once, so that the run can be sealed), then up to
    /// their capacity; none while no primitive is open or while `slow`.
    fn set_room(&mut self) {
        let cap = self.vertices.capacity();
        self.room = if self.open.is_none() || self.slow {
            0
        } else if self.vertices.len() <= SEALED_RUN {
            cap.min(SEALED_RUN)
        } else {
            cap
        };
    }

    /// Makes `push_within_capacity` refuse every vertex (`slow`), or take them again.
    pub fn set_slow(&mut self, slow: bool) {
        self.slow = slow;
        self.set_room();
    }

    /// The draws, in call order.
    pub fn draws(&self) -> &[Draw] {
        &self.draws
    }

    /// The mode of the open glBegin and the index of its first vertex, if any.
    pub fn open(&self) -> Option<(PrimitiveMode, usize)> {
        self.open
    }

    /// The mode of the open glBegin, if any.
    pub fn open_mode(&self) -> Option<PrimitiveMode> {
        self.open.map(|(m, _)| m)
    }

    /// glBegin: starts collecting vertices for `mode`.
    pub fn begin(&mut self, mode: PrimitiveMode) {
        self.open = Some((mode, self.len()));
        self.set_room();
    }

    /// glMaterial between glBegin and glEnd: `materials` are the materials before the
    /// change; the change applies from the next vertex on.
    pub fn change_material(
        &mut self,
        materials: [Material; 2],
        face: MaterialFace,
        param: MaterialParam,
        value: Vec4,
    ) {
        self.materials_at_start.get_or_insert(materials);
        self.material_changes.push(MaterialChange {
            vertex: self.len(),
            face,
            param,
            value,
        });
    }

    /// The materials the batch starts with (None: the context's current ones) and the
    /// changes made between its vertices.
    pub fn material_changes(&self) -> (Option<&[Material; 2]>, &[MaterialChange]) {
        (self.materials_at_start.as_ref(), &self.material_changes)
    }

    /// glVertex inside glBegin/glEnd.
    #[inline]
    pub fn push(&mut self, v: BatchVertex) {
        self.vertices.push(v);
        if self.vertices.len() >= self.room {
            self.set_room();
        }
    }

    /// Adds a vertex to the open primitive if there is room for it without growing (and
    /// before a full run that may be sealed); false (and nothing added) when there is
    /// not, when no primitive is open, or while `slow`.
    #[inline(always)]
    pub fn push_within_capacity(&mut self, v: BatchVertex) -> bool {
        // (Against the capacity too, which `room` never exceeds: then push has no
        // growing path, whose call made the caller keep its arguments on the stack.)
        let len = self.vertices.len();
        let room = len < self.room && len < self.vertices.capacity();
        if room {
            self.vertices.push(v);
        }
        room
    }

    /// Before glEnd of a GL_QUADS primitive drawn from a display list: rewrites its quads
    /// (a, b, c, d) as the triangles (a, b, d), (b, c, d), as Mesa's display-list vertex
    /// buffers draw them. Left as it is when a glMaterial call falls inside it.
    pub fn split_quads_as_list(&mut self) {
        let Some((PrimitiveMode::Quads, start)) = self.open else {
            return;
        };
        if self.material_changes.iter().any(|c| c.vertex > start) {
            return;
        }
        // The primitive lies after the sealed runs (`Context::end` unseals the batch
        // when a run was sealed during it).
        let Some(start) = start.checked_sub(self.sealed.len() * SEALED_RUN) else {
            return;
        };
        let quads: Vec<BatchVertex> = self.vertices.drain(start..).collect();
        for q in quads.chunks_exact(4) {
            self.vertices.extend([q[0], q[1], q[3], q[1], q[2], q[3]]);
        }
        self.open = Some((
            PrimitiveMode::Triangles,
            start + self.sealed.len() * SEALED_RUN,
        ));
        self.set_room();
    }

    /// glEnd: closes the open primitive and records (or merges) its draw.
    pub fn end(&mut self) {
        let Some((mut mode, start)) = self.open.take() else {
            return;
        };
        self.set_room();
        let mut count = self.len() - start;
        if mode == PrimitiveMode::LineLoop {
            if count >= 2
                && let Some(&first) = self.vertex(start)
            {
                self.push(first);
                count += 1;
            }
            mode = PrimitiveMode::LineStrip;
        }
        if count == 0 {
            return;
        }
        if let Some(last) = self.draws.last_mut() {
            let whole = match mode {
                PrimitiveMode::Points => Some(1),
                PrimitiveMode::Lines => Some(2),
                PrimitiveMode::Triangles => Some(3),
                PrimitiveMode::Quads => Some(4),
                _ => None,
            };
            if let Some(n) = whole
                && last.mode == mode
                && last.start + last.count == start
                && last.count % n == 0
            {
                last.count += count;
                return;
            }
        }
        self.draws.push(Draw { mode, start, count });
    }

    /// An indexed draw of `mode` into an empty batch: the vertices `vertices` appends to
    /// the vector it is given, once each, and the draw's sequence of them as positions
    /// in those vertices, taken from `elements` (which is left empty). Its quads are
    /// split as a display list splits them (Mesa draws glDrawElements' quads so), a line
    /// loop is closed by its first element.
    pub fn push_indexed(
        &mut self,
        mode: PrimitiveMode,
        vertices: impl FnOnce(&mut Vec<BatchVertex>),
        elements: &mut Vec<u32>,
    ) {
        debug_assert!(self.vertices.is_empty() && self.sealed.is_empty() && self.draws.is_empty());
        vertices(&mut self.vertices);
        self.set_room();
        self.elements.clear();
        let mode = match mode {
            PrimitiveMode::Quads => {
                for q in elements.chunks_exact(4) {
                    self.elements.extend([q[0], q[1], q[3], q[1], q[2], q[3]]);
                }
                elements.clear();
                PrimitiveMode::Triangles
            }
            PrimitiveMode::LineLoop => {
                self.elements.extend_from_slice(elements);
                if elements.len() >= 2 {
                    self.elements.push(elements[0]);
                }
                elements.clear();
                PrimitiveMode::LineStrip
            }
            m => {
                // Taken as they are, the caller's buffer given this one's (empty) in
                // return: a copy of the sphere benchmark's 1.2M positions took 0.15 ms.
                std::mem::swap(&mut self.elements, elements);
                m
            }
        };
        if self.elements.is_empty() {
            // Nothing to draw (fewer than four elements of quads): no vertex may stay
            // behind in the batch either (the next draw's constant colour is its first
            // vertex's).
            self.vertices.clear();
            self.set_room();
        } else {
            self.draws.push(Draw {
                mode,
                start: 0,
                count: self.elements.len(),
            });
        }
    }

    /// The vertex of each draw position, when the batch holds an indexed draw.
    pub fn elements(&self) -> Option<&[u32]> {
        (!self.elements.is_empty()).then_some(&self.elements[..])
    }

    /// Forgets everything drawn (the batch has been drawn).
    pub fn clear(&mut self) {
        self.elements.clear();
        self.vertices.clear();
        let runs = self.sealed.len();
        for run in self.sealed.drain(..) {
            // (Shared still only if its shading was abandoned: then it is let go. One
            // given back already is an empty vector, kept by no one.)
            if let Ok(v) = std::sync::Arc::try_unwrap(run)
                && v.capacity() >= SEALED_RUN
            {
                self.buffers.give_back(v);
            }
        }
        self.buffers.batch_done(runs);
        self.first = None;
        self.recycled = 0;
        self.open = None;
        self.set_room();
        self.draws.clear();
        self.materials_at_start = None;
        self.material_changes.clear();
        self.color_varying = false;
    }
}

/// Which decomposition a draw of polygons gets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Path {
    /// Every vertex passed the clip test: llvmpipe's own decomposition (`lp_setup_vbuf.c`).
    Direct,
    /// Some vertex needs clipping: the draw module's decomposition (`draw_decompose_tmp.h`).
    Pipeline,
}

impl Path {
    /// The path of a draw of `mode`: Mesa's draw module takes the whole draw through its
    /// pipeline (and so its decomposition) as soon as one vertex needs clipping
    /// (`outside()`, asked only when it matters) or it is not filled
    /// (draw_pt_fetch_shade_pipeline_llvm.c). Only quads and quad strips are split
    /// differently on the two paths, so the others are taken as direct.
    pub fn of_draw(mode: PrimitiveMode, filled: bool, outside: impl FnOnce() -> bool) -> Path {
        let splits = matches!(mode, PrimitiveMode::Quads | PrimitiveMode::QuadStrip);
        if splits && (!filled || outside()) {
            Path::Pipeline
        } else {
            Path::Direct
        }
    }
}

/// Calls `emit(a, b)` for each line segment of a lines mode, with b the provoking vertex.
pub fn for_each_line(mode: PrimitiveMode, count: usize, mut emit: impl FnMut(usize, usize)) {
    match mode {
        PrimitiveMode::Lines => {
            for i in (0..count / 2).map(|k| 2 * k) {
                emit(i, i + 1);
            }
        }
        PrimitiveMode::LineStrip | PrimitiveMode::LineLoop => {
            for i in 1..count {
                emit(i - 1, i);
            }
        }
        _ => {}
    }
}

/// Edge flags of a decomposed triangle [a, b, c]: bit 0 for a→b, bit 1 for b→c, bit 2
/// for c→a. Only edges of the original polygon are set (polygon mode GL_LINE draws those).
pub type EdgeFlags = u8;

/// All three edges.
pub const ALL_EDGES: EdgeFlags = 0b111;

/// Calls `emit([a, b, c], provoking, edges)` for each triangle of a polygon mode, in
/// Mesa's order and vertex order: `triangle` for each of `triangle_count`.
pub fn for_each_triangle(
    mode: PrimitiveMode,
    count: usize,
    path: Path,
    flat: bool,
    mut emit: impl FnMut([usize; 3], usize, EdgeFlags),
) {
    for i in 0..triangle_count(mode, count) {
        let (t, provoking, edges) = triangle(mode, count, path, flat, i);
        emit(t, provoking, edges);
    }
}

/// How many triangles `count` vertices of a polygon mode make (none for the other modes).
pub fn triangle_count(mode: PrimitiveMode, count: usize) -> usize {
    match mode {
        PrimitiveMode::Triangles => count / 3,
        PrimitiveMode::TriangleStrip | PrimitiveMode::TriangleFan | PrimitiveMode::Polygon => {
            count.saturating_sub(2)
        }
        PrimitiveMode::Quads => count / 4 * 2,
        PrimitiveMode::QuadStrip => count.saturating_sub(2) / 2 * 2,
        PrimitiveMode::Points
        | PrimitiveMode::Lines
        | PrimitiveMode::LineLoop
        | PrimitiveMode::LineStrip => 0,
    }
}

/// Triangle `i` (below `triangle_count`) of `count` vertices of a polygon mode, in Mesa's
/// order and vertex order: its vertices [a, b, c], its provoking vertex (the one whose
/// colour flat shading uses: GL 1.5 table 2.7; the polygon's is its first vertex), and
/// its edge flags. Random access, so that the sift (`pipeline::sift`) can take any share
/// of a draw's triangles.
#[inline(always)]
pub fn triangle(
    mode: PrimitiveMode,
    count: usize,
    path: Path,
    flat: bool,
    i: usize,
) -> ([usize; 3], usize, EdgeFlags) {
    match mode {
        PrimitiveMode::Triangles => ([3 * i, 3 * i + 1, 3 * i + 2], 3 * i + 2, ALL_EDGES),
        // Odd triangles swap their first two vertices so that every triangle of the
        // strip has the winding of the first.
        PrimitiveMode::TriangleStrip if i % 2 == 1 => ([i + 1, i, i + 2], i + 2, ALL_EDGES),
        PrimitiveMode::TriangleStrip => ([i, i + 1, i + 2], i + 2, ALL_EDGES),
        PrimitiveMode::TriangleFan => ([0, i + 1, i + 2], i + 2, ALL_EDGES),
        PrimitiveMode::Polygon => {
            // (v[k-1], v[k], v0) for k = i + 2: v[k-1]→v[k] is always an outer edge;
            // v[k]→v0 only for the last triangle, v0→v[k-1] only for the first.
            let k = i + 2;
            let edges =
                0b001 | if k + 1 == count { 0b010 } else { 0 } | if k == 2 { 0b100 } else { 0 };
            ([k - 1, k, 0], 0, edges)
        }
        PrimitiveMode::Quads => {
            let q = 4 * (i / 2);
            let [v0, v1, v2, v3] = [q, q + 1, q + 2, q + 3];
            let second = i % 2 == 1;
            if path == Path::Direct && !flat {
                // lp_setup_vbuf.c splits smooth quads on the v0-v2 diagonal.
                if second {
                    ([v0, v2, v3], v3, 0b110)
                } else {
                    ([v0, v1, v2], v3, 0b011)
                }
            } else if second {
                // Flat quads, and every quad on the draw pipeline, on v1-v3.
                ([v1, v2, v3], v3, 0b011)
            } else {
                ([v0, v1, v3], v3, 0b101)
            }
        }
        PrimitiveMode::QuadStrip => {
            let q = 2 * (i / 2);
            let [a, b, c, d] = [q, q + 1, q + 2, q + 3];
            // Direct: [a, b, d] then [c, a, d]; the pipeline's the other way round.
            if i.is_multiple_of(2) == (path == Path::Direct) {
                ([a, b, d], d, 0b011)
            } else {
                ([c, a, d], d, 0b101)
            }
        }
        PrimitiveMode::Points
        | PrimitiveMode::Lines
        | PrimitiveMode::LineLoop
        | PrimitiveMode::LineStrip => ([0; 3], 0, 0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tris(mode: PrimitiveMode, n: usize, path: Path, flat: bool) -> Vec<([usize; 3], usize)> {
        let mut out = Vec::new();
        for_each_triangle(mode, n, path, flat, |t, p, _| out.push((t, p)));
        out
    }

    fn vertex() -> BatchVertex {
        BatchVertex {
            position: Vec4::W,
            color: Vec4::ONE,
            normal: Vec3A::Z,
        }
    }

    #[test]
    fn smooth_quads_split_on_v0_v2_directly_and_on_v1_v3_when_clipped() {
        assert_eq!(
            tris(PrimitiveMode::Quads, 4, Path::Direct, false),
            vec![([0, 1, 2], 3), ([0, 2, 3], 3)]
        );
        assert_eq!(
            tris(PrimitiveMode::Quads, 4, Path::Pipeline, false),
            vec![([0, 1, 3], 3), ([1, 2, 3], 3)]
        );
        assert_eq!(
            tris(PrimitiveMode::Quads, 4, Path::Direct, true),
            vec![([0, 1, 3], 3), ([1, 2, 3], 3)]
        );
    }

    /// A quad strip's quad [a, b, c, d] is [a, b, d] then [c, a, d] directly
    /// (`lp_setup_vbuf.c`) and the other way round on the draw pipeline, its provoking
    /// vertex d either way; `triangle` gives the same one by one as `for_each_triangle`.
    #[test]
    fn quad_strips_split_in_the_order_of_their_path() {
        assert_eq!(
            tris(PrimitiveMode::QuadStrip, 6, Path::Direct, false),
            vec![
                ([0, 1, 3], 3),
                ([2, 0, 3], 3),
                ([2, 3, 5], 5),
                ([4, 2, 5], 5)
            ]
        );
        assert_eq!(
            tris(PrimitiveMode::QuadStrip, 6, Path::Pipeline, false),
            vec![
                ([2, 0, 3], 3),
                ([0, 1, 3], 3),
                ([4, 2, 5], 5),
                ([2, 3, 5], 5)
            ]
        );
        assert_eq!(triangle_count(PrimitiveMode::QuadStrip, 7), 4);
        assert_eq!(triangle_count(PrimitiveMode::Quads, 7), 2);
        assert_eq!(triangle_count(PrimitiveMode::Lines, 7), 0);
    }

    #[test]
    fn provoking_vertex_follows_the_last_vertex_convention() {
        assert_eq!(
            tris(PrimitiveMode::Triangles, 6, Path::Direct, true)[1].1,
            5
        );
        assert_eq!(
            tris(PrimitiveMode::TriangleStrip, 4, Path::Direct, true),
            vec![([0, 1, 2], 2), ([2, 1, 3], 3)]
        );
        assert_eq!(
            tris(PrimitiveMode::TriangleFan, 4, Path::Direct, true),
            vec![([0, 1, 2], 2), ([0, 2, 3], 3)]
        );
        // The polygon's provoking vertex is its first (GL 1.5 table 2.7).
        assert_eq!(
            tris(PrimitiveMode::Polygon, 5, Path::Direct, true),
            vec![([1, 2, 0], 0), ([2, 3, 0], 0), ([3, 4, 0], 0)]
        );
        assert_eq!(
            tris(PrimitiveMode::QuadStrip, 6, Path::Direct, true),
            vec![
                ([0, 1, 3], 3),
                ([2, 0, 3], 3),
                ([2, 3, 5], 5),
                ([4, 2, 5], 5)
            ]
        );
    }

    #[test]
    fn edge_flags_mark_only_the_outline() {
        let mut edges = Vec::new();
        for_each_triangle(
            PrimitiveMode::Polygon,
            5,
            Path::Pipeline,
            false,
            |t, _, e| edges.push((t, e)),
        );
        // A pentagon as a fan about v0: the outline is 0-1, 1-2, 2-3, 3-4, 4-0.
        let mut outline = Vec::new();
        for (t, e) in edges {
            for k in 0..3 {
                if e & (1 << k) != 0 {
                    outline.push((t[k], t[(k + 1) % 3]));
                }
            }
        }
        outline.sort();
        assert_eq!(outline, vec![(0, 1), (1, 2), (2, 3), (3, 4), (4, 0)]);
        let mut quad = Vec::new();
        for_each_triangle(PrimitiveMode::Quads, 4, Path::Pipeline, false, |t, _, e| {
            quad.push((t, e))
        });
        assert_eq!(quad, vec![([0, 1, 3], 0b101), ([1, 2, 3], 0b011)]);
    }

    #[test]
    fn incomplete_primitives_are_dropped() {
        assert!(tris(PrimitiveMode::Triangles, 2, Path::Direct, false).is_empty());
        assert_eq!(tris(PrimitiveMode::Quads, 7, Path::Direct, false).len(), 2);
        assert!(tris(PrimitiveMode::QuadStrip, 3, Path::Direct, false).is_empty());
    }

    #[test]
    fn same_mode_pairs_merge_only_when_whole() {
        let mut b = Batch::default();
        for n in [3, 3] {
            b.begin(PrimitiveMode::Triangles);
            for _ in 0..n {
                b.push(vertex());
            }
            b.end();
        }
        assert_eq!(b.draws().len(), 1);
        assert_eq!(b.draws()[0].count, 6);
        b.clear();
        for n in [2, 3] {
            b.begin(PrimitiveMode::Triangles);
            for _ in 0..n {
                b.push(vertex());
            }
            b.end();
        }
        assert_eq!(b.draws().len(), 2);
    }

    #[test]
    fn line_loop_becomes_a_closed_strip() {
        let mut b = Batch::default();
        b.begin(PrimitiveMode::LineLoop);
        for _ in 0..3 {
            b.push(vertex());
        }
        b.end();
        assert_eq!(
            b.draws(),
            &[Draw {
                mode: PrimitiveMode::LineStrip,
                start: 0,
                count: 4
            }]
        );
    }

    /// The vertices of each draw of `b` written out, in draw order, by their x.
    fn written_out(b: &Batch) -> Vec<(PrimitiveMode, Vec<f32>)> {
        b.draws()
            .iter()
            .map(|d| {
                let at = |k: usize| match b.elements() {
                    Some(e) => b.vertices()[e[k] as usize].position.x,
                    None => b.vertices()[k].position.x,
                };
                (d.mode, (d.start..d.start + d.count).map(at).collect())
            })
            .collect()
    }

    #[test]
    fn an_indexed_draw_draws_what_its_elements_written_out_draw() {
        let v = |x: f32| BatchVertex {
            position: Vec4::new(x, 0.0, 0.0, 1.0),
            ..vertex()
        };
        let distinct = [10.0, 11.0, 12.0, 13.0, 14.0];
        let elements = [0, 1, 2, 3, 2, 1, 4, 0, 3];
        for mode in [
            PrimitiveMode::Quads,
            PrimitiveMode::LineLoop,
            PrimitiveMode::TriangleStrip,
            PrimitiveMode::Points,
        ] {
            let mut indexed = Batch::default();
            let mut given = elements.to_vec();
            indexed.push_indexed(mode, |out| out.extend(distinct.map(v)), &mut given);
            assert!(given.is_empty(), "{mode:?}");
            // The same draw as glDrawElements expanded it: every element pushed, quads
            // split as display lists do.
            let mut expanded = Batch::default();
            expanded.begin(mode);
            for &e in &elements {
                expanded.push(v(distinct[e as usize]));
            }
            expanded.split_quads_as_list();
            expanded.end();
            assert_eq!(written_out(&indexed), written_out(&expanded), "{mode:?}");
            assert_eq!(indexed.vertices().len(), distinct.len());
        }
        let mut empty = Batch::default();
        empty.push_indexed(
            PrimitiveMode::Triangles,
            |out| out.extend(distinct.map(v)),
            &mut Vec::new(),
        );
        assert!(empty.is_empty() && empty.vertices().is_empty());
        // Three elements of quads make no quad, and leave no vertex behind.
        let mut none = Batch::default();
        none.push_indexed(
            PrimitiveMode::Quads,
            |out| out.extend(distinct.map(v)),
            &mut vec![0, 1, 2],
        );
        assert!(none.is_empty() && none.vertices().is_empty());
    }

    #[test]
    fn a_run_given_back_is_reused_and_no_longer_read() {
        let v = |i: usize| BatchVertex {
            position: glam::Vec4::new(i as f32, 0.0, 0.0, 1.0),
            color: glam::Vec4::ONE,
            normal: glam::Vec3A::Z,
        };
        let x = |v: Option<&BatchVertex>| v.map(|v| v.position.x);
        let mut b = Batch::default();
        b.begin(PrimitiveMode::Points);
        let mut sealed = Vec::new();
        for i in 0..3 * SEALED_RUN + 5 {
            if b.run_full() {
                sealed.push(b.seal().expect("a full run").1);
            }
            b.push(v(i));
        }
        assert_eq!((b.sealed().len(), b.len()), (3, 3 * SEALED_RUN + 5));
        // Shared still (its shading holds it): kept, and offered only once.
        assert!(!b.recycle_next_run());
        assert_eq!(x(b.vertex(0)), Some(0.0));
        // Let go: given back, and then neither read nor unsealed; the first vertex stays.
        drop(sealed.drain(..2));
        assert!(b.recycle_next_run());
        assert_eq!(b.recycled(), 2);
        // Its vector is the next run's to be recorded into.
        assert_eq!(b.buffers.spare.len(), 1);
        assert!(b.buffers.spare[0].is_empty() && b.buffers.spare[0].capacity() >= SEALED_RUN);
        assert_eq!(x(b.vertex(SEALED_RUN)), None);
        assert_eq!(x(b.vertex(2 * SEALED_RUN)), Some(2.0 * SEALED_RUN as f32));
        assert_eq!(x(b.first_vertex().as_ref()), Some(0.0));
        assert!(b.unsealed().is_none());
        assert!(!b.unseal_from(SEALED_RUN + 1));
        // The runs from one still whole on can be taken back.
        drop(sealed);
        assert!(b.unseal_from(2 * SEALED_RUN + 7));
        assert_eq!((b.sealed().len(), b.vertices().len()), (2, SEALED_RUN + 5));
        assert_eq!(
            x(b.vertex(2 * SEALED_RUN + 3)),
            Some((2 * SEALED_RUN + 3) as f32)
        );
        // Cleared, the batch keeps the run still whole for the next, not the emptied one.
        b.end();
        b.clear();
        assert_eq!(b.buffers.spare.len(), 2);
        assert!(b.buffers.spare.iter().all(|s| s.capacity() >= SEALED_RUN));
    }

    #[test]
    fn run_buffers_take_the_kind_recorded_faster_and_try_the_other_now_and_then() {
        let mut b = RunBuffers::default();
        // Each kind first, until it is measured.
        assert_eq!(b.choose(), Reuse::Oldest);
        b.note(Reuse::Oldest, 7.0);
        assert_eq!(b.choose(), Reuse::Recent);
        b.note(Reuse::Recent, 5.0);
        let kinds = |b: &mut RunBuffers| -> Vec<Reuse> {
            (0..2 * RunBuffers::EXPLORE).map(|_| b.choose()).collect()
        };
        let count = |k: &[Reuse]| {
            let recent = k.iter().filter(|&&x| x == Reuse::Recent).count();
            (recent, k.len() - recent)
        };
        let most = 2 * RunBuffers::EXPLORE as usize - 2;
        // The faster kind, the other one run in EXPLORE.
        assert_eq!(count(&kinds(&mut b)), (most, 2));
        // `Oldest` a little faster than `Recent` (6.4 against 7): not taken for that.
        for _ in 0..64 {
            b.note(Reuse::Recent, 7.0);
        }
        b.cost[Reuse::Oldest as usize] = Some(6.4);
        assert_eq!(count(&kinds(&mut b)), (most, 2));
        // A spell in which recording into the last vector given back is slow: once its
        // average passes the other's by the margin, the other is taken.
        b.cost = [Some(5.0), Some(7.0)];
        for _ in 0..8 {
            b.note(Reuse::Recent, 14.0);
        }
        assert_eq!(count(&kinds(&mut b)), (2, most));
        // One slow run moves the average an eighth of the way only.
        b.note(Reuse::Oldest, 100.0);
        assert!(b.cost[Reuse::Oldest as usize].is_some_and(|c| (c - 18.625).abs() < 1e-9));
    }

    #[test]
    fn run_buffers_give_the_last_back_or_the_first_once_enough_are_kept() {
        let mut b = RunBuffers {
            last_runs: 3,
            ..RunBuffers::default()
        };
        let given: Vec<*const BatchVertex> = (0..3)
            .map(|_| {
                let v: Vec<BatchVertex> = vec![vertex(); SEALED_RUN];
                let p = v.as_ptr();
                b.give_back(v);
                p
            })
            .collect();
        assert!(b.spare.iter().all(|v| v.is_empty()));
        let ptr = |v: Option<Vec<BatchVertex>>| v.map(|v| v.as_ptr());
        assert_eq!(ptr(b.take_kind(Reuse::Recent, 1)), Some(given[2]));
        // Two kept, fewer than the last batch's runs: none for `Oldest`...
        assert_eq!(ptr(b.take_kind(Reuse::Oldest, 1)), None);
        // ... and the first given back once three are.
        b.give_back(Vec::with_capacity(SEALED_RUN));
        assert_eq!(ptr(b.take_kind(Reuse::Oldest, 1)), Some(given[0]));
        // A run of the batch past the last batch's runs asks for as many.
        assert_eq!(ptr(b.take_kind(Reuse::Oldest, 3)), None);
        // Each run taken is timed for its kind, at the next one's start; a new vector's
        // is not (its first writes take page faults).
        let mut b = RunBuffers::default();
        assert!(b.take(1).capacity() >= SEALED_RUN);
        assert_eq!(b.current.map(|(_, kind)| kind), Some(None));
        let second = b.take(2);
        b.give_back(second);
        assert_eq!(b.cost, [None, None]);
        b.batch_done(2);
        assert_eq!((b.current.is_none(), b.last_runs), (true, 2));
        let mut b = RunBuffers {
            last_runs: 1,
            ..RunBuffers::default()
        };
        b.give_back(Vec::with_capacity(SEALED_RUN));
        let _ = b.take(1);
        assert_eq!(b.current.map(|(_, kind)| kind), Some(Some(Reuse::Oldest)));
        let _ = b.take(2);
        assert!(
            b.cost[Reuse::Oldest as usize].is_some() && b.cost[Reuse::Recent as usize].is_none()
        );
    }
}
