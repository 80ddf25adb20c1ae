//! Evaluators (GL 1.5 §5.1): glMap1/glMap2 (the control points of Bézier maps),
//! glMapGrid1/2, glEvalCoord1/2, glEvalPoint1/2, glEvalMesh1/2, glGetMap, the
//! GL_MAP1_*/GL_MAP2_* and GL_AUTO_NORMAL enables, and the grid queries.
//!
//! An evaluation turns a parameter (u, or u and v) into the attributes of one vertex: the
//! enabled colour and normal maps give that vertex its colour and normal, and the enabled
//! vertex map gives its position and emits it, as a glVertex call would. What comes out
//! goes straight into the batch (see `pipeline::Batch`), never through the recording
//! methods `vertex`/`color`/`normal`, so that an evaluator command compiled with
//! GL_COMPILE_AND_EXECUTE is recorded once, as itself.
//!
//! Following Mesa 22.3 rather than only the letter of the specification, since the
//! reference images come from Mesa:
//! - the arithmetic is Mesa's, in single precision and in its order: the Horner schemes
//!   of `math/m_eval.c` for points, its de Casteljau scheme for the partial derivatives
//!   that GL_AUTO_NORMAL crosses, and the parameter mapping `(u - u1) * (1 / (u2 - u1))`
//!   of `vbo/vbo_exec_eval.c`;
//! - evaluated colours and normals apply to the evaluated vertex only: the current
//!   colour and normal are left as they were (`vbo_exec_api.c` saves and restores them);
//! - glEvalMesh steps the grid by adding Δu to u (`main/draw.c`), so the last point need
//!   not land on u2 exactly, and Δu is the one glMapGrid computed: before any glMapGrid
//!   call it is 0, which puts every point of a mesh at u1. glEvalPoint computes Δu
//!   afresh. GL_FILL draws one GL_TRIANGLE_STRIP per row of the grid, GL_LINE the rows'
//!   line strips then the columns', GL_POINT one GL_POINTS primitive;
//! - the errors are checked in Mesa's order (`main/eval.c`): glMap1 with u1 = u2 is
//!   GL_INVALID_VALUE even for a bad target, and a NULL `points` is GL_INVALID_VALUE for
//!   glMap1 but accepted by glMap2, which then sets the orders and domain and leaves the
//!   map without control points (Mesa would read through NULL when evaluating it; here
//!   such a map yields nothing).
//!
//! Where Mesa's behaviour is undefined, litgl picks a safe one: GL_AUTO_NORMAL on a map
//! of order 1 in u or v reads past Mesa's control points; here the derivative along
//! that direction is zero, which makes the normal (0, 0, 0).
//!
//! Mesa 22.3 quirks not reproduced (measured with its OSMesa): under
//! GL_COMPILE_AND_EXECUTE Mesa records an evaluator command twice, as itself and as the
//! glBegin/glVertex/glEnd it expands to, so calling the list draws everything twice
//! (the same pixels without blending); here it is recorded once. A glMap1/2 compiled
//! with a stride below k is copied with that stride and runs without error when the
//! list is called; here the error is reported then, as for any other compiled command.
//! And a plain glVertex that follows a glEvalCoord with an enabled colour map in the
//! same glBegin/glEnd gets a stale alpha in Mesa when the current colour came from
//! glColor3; here it gets the current colour.

use glam::{Vec3, Vec4};

use super::Context;
use super::lists::{Command, record};
use crate::consts::*;
use crate::enums::PrimitiveMode;
use crate::error::{GlError, GlResult};
use crate::pipeline::BatchVertex;
use crate::query::QueryValue;
use crate::types::GLenum;

/// GL_MAX_EVAL_ORDER: the largest order of a map (Mesa's MAX_EVAL_ORDER).
pub const MAX_EVAL_ORDER: usize = 30;

/// How many vertices an evaluator primitive may hold in the batch before what it has so
/// far is drawn and the primitive continues in a new one (as Mesa's vertex buffers
/// wrap), so that a huge glEvalMesh never holds all its vertices at once.
const WRAP_VERTICES: usize = 1 << 16;

/// What a map produces (GL 1.5 table 5.1), in the order of the GL_MAP1_* (and GL_MAP2_*)
/// enum values.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapTarget {
    /// GL_MAP*_COLOR_4: R, G, B, A.
    Color4,
    /// GL_MAP*_INDEX: a colour index (stored; litgl draws in RGBA only).
    Index,
    /// GL_MAP*_NORMAL: x, y, z.
    Normal,
    /// GL_MAP*_TEXTURE_COORD_1 (stored; litgl has no texturing).
    TextureCoord1,
    /// GL_MAP*_TEXTURE_COORD_2 (stored).
    TextureCoord2,
    /// GL_MAP*_TEXTURE_COORD_3 (stored).
    TextureCoord3,
    /// GL_MAP*_TEXTURE_COORD_4 (stored).
    TextureCoord4,
    /// GL_MAP*_VERTEX_3: x, y, z.
    Vertex3,
    /// GL_MAP*_VERTEX_4: x, y, z, w.
    Vertex4,
}

const TARGETS: [MapTarget; 9] = [
    MapTarget::Color4,
    MapTarget::Index,
    MapTarget::Normal,
    MapTarget::TextureCoord1,
    MapTarget::TextureCoord2,
    MapTarget::TextureCoord3,
    MapTarget::TextureCoord4,
    MapTarget::Vertex3,
    MapTarget::Vertex4,
];

/// Whether a map takes one parameter (glMap1) or two (glMap2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Dim {
    One,
    Two,
}

impl MapTarget {
    /// The values per control point (k in GL 1.5 table 5.1).
    pub fn components(self) -> usize {
        match self {
            MapTarget::Index | MapTarget::TextureCoord1 => 1,
            MapTarget::TextureCoord2 => 2,
            MapTarget::Normal | MapTarget::TextureCoord3 | MapTarget::Vertex3 => 3,
            MapTarget::Color4 | MapTarget::TextureCoord4 | MapTarget::Vertex4 => 4,
        }
    }

    fn index(self) -> usize {
        self as usize
    }

    /// A GL_MAP1_* or GL_MAP2_* name.
    fn from_raw(raw: GLenum) -> Option<(Dim, MapTarget)> {
        let (dim, base) = match raw {
            GL_MAP1_COLOR_4..=GL_MAP1_VERTEX_4 => (Dim::One, GL_MAP1_COLOR_4),
            GL_MAP2_COLOR_4..=GL_MAP2_VERTEX_4 => (Dim::Two, GL_MAP2_COLOR_4),
            _ => return None,
        };
        Some((dim, TARGETS[(raw - base) as usize]))
    }

    /// The control point of the initial map (GL 1.5 table 6.28; Mesa's `_mesa_init_eval`).
    fn initial_point(self) -> Vec<f32> {
        let v: &[f32] = match self {
            MapTarget::Color4 => &[1.0, 1.0, 1.0, 1.0],
            MapTarget::Index => &[1.0],
            MapTarget::Normal => &[0.0, 0.0, 1.0],
            _ => &[0.0, 0.0, 0.0, 1.0],
        };
        v[..self.components()].to_vec()
    }
}

/// A one-parameter map (glMap1): a Bézier curve of `order` control points over [u1, u2].
#[derive(Clone, Debug, PartialEq)]
pub struct Map1 {
    /// GL_ORDER. Default: 1.
    pub order: usize,
    /// GL_DOMAIN (u1, u2). Default: (0, 1).
    pub domain: [f32; 2],
    /// 1 / (u2 − u1), as Mesa stores it. Default: 0 (unused by a map of order 1).
    du: f32,
    /// GL_COEFF: `order` points of k values each. Default: the initial point.
    points: Vec<f32>,
}

/// A two-parameter map (glMap2): a tensor-product Bézier patch of `uorder` × `vorder`
/// control points over [u1, u2] × [v1, v2].
#[derive(Clone, Debug, PartialEq)]
pub struct Map2 {
    /// GL_ORDER (u, v). Default: (1, 1).
    pub order: [usize; 2],
    /// GL_DOMAIN (u1, u2, v1, v2). Default: (0, 1, 0, 1).
    pub domain: [f32; 4],
    /// 1 / (u2 − u1) and 1 / (v2 − v1). Default: 0.
    dudv: [f32; 2],
    /// GL_COEFF: the points with u index i and v index j at (i × vorder + j) × k; None
    /// after glMap2 with a NULL pointer.
    points: Option<Vec<f32>>,
}

/// glMapGrid1: `n` steps from u1 to u2.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid1 {
    /// GL_MAP1_GRID_SEGMENTS. Default: 1.
    pub n: i32,
    /// GL_MAP1_GRID_DOMAIN (u1, u2). Default: (0, 1).
    pub domain: [f32; 2],
    /// (u2 − u1) / n, computed by glMapGrid1. Default: 0 (Mesa never initialises it).
    du: f32,
}

/// glMapGrid2: `un` × `vn` steps over [u1, u2] × [v1, v2].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid2 {
    /// GL_MAP2_GRID_SEGMENTS (un, vn). Default: (1, 1).
    pub n: [i32; 2],
    /// GL_MAP2_GRID_DOMAIN (u1, u2, v1, v2). Default: (0, 1, 0, 1).
    pub domain: [f32; 4],
    /// (u2 − u1) / un and (v2 − v1) / vn, computed by glMapGrid2. Default: 0.
    dudv: [f32; 2],
}

/// The evaluator state glPushAttrib saves (GL_EVAL_BIT: all of it; GL_ENABLE_BIT: the
/// enables); the maps themselves are not part of any attribute group.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EvalAttribs {
    /// GL_MAP1_* enables, indexed as `MapTarget`. Default: all off.
    pub map1_enabled: [bool; 9],
    /// GL_MAP2_* enables, indexed as `MapTarget`. Default: all off.
    pub map2_enabled: [bool; 9],
    /// GL_AUTO_NORMAL. Default: off.
    pub auto_normal: bool,
    /// The glMapGrid1 grid.
    pub grid1: Grid1,
    /// The glMapGrid2 grid.
    pub grid2: Grid2,
}

impl Default for EvalAttribs {
    fn default() -> Self {
        EvalAttribs {
            map1_enabled: [false; 9],
            map2_enabled: [false; 9],
            auto_normal: false,
            grid1: Grid1 {
                n: 1,
                domain: [0.0, 1.0],
                du: 0.0,
            },
            grid2: Grid2 {
                n: [1, 1],
                domain: [0.0, 1.0, 0.0, 1.0],
                dudv: [0.0, 0.0],
            },
        }
    }
}

/// A context's evaluators: the eighteen maps, their enables and the grids.
#[derive(Clone, Debug, PartialEq)]
pub struct EvalState {
    /// Enables and grids.
    pub attribs: EvalAttribs,
    map1: [Map1; 9],
    map2: [Map2; 9],
}

impl Default for EvalState {
    fn default() -> Self {
        EvalState {
            attribs: EvalAttribs::default(),
            map1: TARGETS.map(|t| Map1 {
                order: 1,
                domain: [0.0, 1.0],
                du: 0.0,
                points: t.initial_point(),
            }),
            map2: TARGETS.map(|t| Map2 {
                order: [1, 1],
                domain: [0.0, 1.0, 0.0, 1.0],
                dudv: [0.0, 0.0],
                points: Some(t.initial_point()),
            }),
        }
    }
}

/// An evaluator command recorded in a display list. Control points are kept as glMap
/// copied them, k values per point with no gaps (GL 1.5 §5.4: a list holds the data
/// as it was when compiled).
#[derive(Clone, Debug, PartialEq)]
pub enum EvalCommand {
    /// glMap1f/d.
    Map1 {
        /// The target.
        target: GLenum,
        /// u1, u2.
        domain: [f32; 2],
        /// The stride as given (checked when executed).
        stride: i32,
        /// The order as given.
        order: i32,
        /// The control points (None: NULL).
        points: Option<Vec<f32>>,
    },
    /// glMap2f/d.
    Map2 {
        /// The target.
        target: GLenum,
        /// u1, u2, v1, v2.
        domain: [f32; 4],
        /// ustride, vstride as given.
        strides: [i32; 2],
        /// uorder, vorder as given.
        orders: [i32; 2],
        /// The control points (None: NULL).
        points: Option<Vec<f32>>,
    },
    /// glMapGrid1f/d: n, u1, u2.
    MapGrid1(i32, f32, f32),
    /// glMapGrid2f/d: un, u1, u2, vn, v1, v2.
    MapGrid2(i32, f32, f32, i32, f32, f32),
    /// glEvalCoord1f/d.
    Coord1(f32),
    /// glEvalCoord2f/d.
    Coord2(f32, f32),
    /// glEvalPoint1.
    Point1(i32),
    /// glEvalPoint2.
    Point2(i32, i32),
    /// glEvalMesh1: mode, i1, i2.
    Mesh1(GLenum, i32, i32),
    /// glEvalMesh2: mode, i1, i2, j1, j2.
    Mesh2(GLenum, i32, i32, i32, i32),
}

/// One evaluated vertex: the position of the vertex map and whatever the other enabled
/// maps gave.
struct Evaluated {
    position: Option<Vec4>,
    color: Option<Vec4>,
    normal: Option<Vec3>,
}

/// An evaluator capability of glEnable: one map's enable or GL_AUTO_NORMAL.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum EvalFlag {
    Map(Dim, MapTarget),
    AutoNormal,
}

impl EvalFlag {
    fn from_raw(cap: GLenum) -> Option<EvalFlag> {
        if cap == GL_AUTO_NORMAL {
            return Some(EvalFlag::AutoNormal);
        }
        MapTarget::from_raw(cap).map(|(dim, t)| EvalFlag::Map(dim, t))
    }

    /// The flag in `a`.
    fn of(self, a: &mut EvalAttribs) -> &mut bool {
        match self {
            EvalFlag::Map(Dim::One, t) => &mut a.map1_enabled[t.index()],
            EvalFlag::Map(Dim::Two, t) => &mut a.map2_enabled[t.index()],
            EvalFlag::AutoNormal => &mut a.auto_normal,
        }
    }
}

impl Context {
    // ---- Maps (GL 1.5 §5.1) ----------------------------------------------------------

    /// The number of values per control point of glMap1(`target`), when `stride` and
    /// `order` are valid for it: what the `ffi` layer reads from the caller's array
    /// (`order` points, `stride` values apart). None when glMap1 will fail anyway.
    pub fn map1_components(target: GLenum, stride: i32, order: i32) -> Option<usize> {
        let (Dim::One, t) = MapTarget::from_raw(target)? else {
            return None;
        };
        let k = t.components();
        let order_ok = (1..=MAX_EVAL_ORDER as i32).contains(&order);
        (order_ok && stride >= k as i32).then_some(k)
    }

    /// As `map1_components`, for glMap2(`target`): points (i, j) are at
    /// i × ustride + j × vstride.
    pub fn map2_components(target: GLenum, strides: [i32; 2], orders: [i32; 2]) -> Option<usize> {
        let (Dim::Two, t) = MapTarget::from_raw(target)? else {
            return None;
        };
        let k = t.components();
        let order_ok = orders
            .iter()
            .all(|o| (1..=MAX_EVAL_ORDER as i32).contains(o));
        (order_ok && strides.iter().all(|&s| s >= k as i32)).then_some(k)
    }

    /// glMap1f/d. `points` holds the control points read from the caller's array, k
    /// values each with no gaps (`map1_components` tells k); None for a NULL pointer.
    pub fn map1(
        &mut self,
        target: GLenum,
        u1: f32,
        u2: f32,
        stride: i32,
        order: i32,
        points: Option<&[f32]>,
    ) {
        record!(
            self,
            Command::Eval(Box::new(EvalCommand::Map1 {
                target,
                domain: [u1, u2],
                stride,
                order,
                points: points.map(<[f32]>::to_vec),
            }))
        );
        let r = (|| {
            self.outside_begin_end()?;
            // Mesa's order of checks (`map1` in main/eval.c).
            if u1 == u2 {
                return Err(GlError::InvalidValue);
            }
            if !(1..=MAX_EVAL_ORDER as i32).contains(&order) {
                return Err(GlError::InvalidValue);
            }
            let points = points.ok_or(GlError::InvalidValue)?;
            let Some((Dim::One, t)) = MapTarget::from_raw(target) else {
                return Err(GlError::InvalidEnum);
            };
            let k = t.components();
            if stride < k as i32 {
                return Err(GlError::InvalidValue);
            }
            let points = points
                .get(..order as usize * k)
                .ok_or(GlError::InvalidValue)?;
            self.flush_vertices();
            self.eval.map1[t.index()] = Map1 {
                order: order as usize,
                domain: [u1, u2],
                du: 1.0 / (u2 - u1),
                points: points.to_vec(),
            };
            Ok(())
        })();
        self.check(r);
    }

    /// glMap2f/d. `points` holds the control points read from the caller's array, the
    /// points of one u index after another, k values each with no gaps; None for a NULL
    /// pointer.
    #[allow(clippy::too_many_arguments)]
    pub fn map2(
        &mut self,
        target: GLenum,
        u1: f32,
        u2: f32,
        ustride: i32,
        uorder: i32,
        v1: f32,
        v2: f32,
        vstride: i32,
        vorder: i32,
        points: Option<&[f32]>,
    ) {
        record!(
            self,
            Command::Eval(Box::new(EvalCommand::Map2 {
                target,
                domain: [u1, u2, v1, v2],
                strides: [ustride, vstride],
                orders: [uorder, vorder],
                points: points.map(<[f32]>::to_vec),
            }))
        );
        let r = (|| {
            self.outside_begin_end()?;
            // Mesa's order of checks (`map2` in main/eval.c); no check of `points`.
            if u1 == u2 || v1 == v2 {
                return Err(GlError::InvalidValue);
            }
            let order_range = 1..=MAX_EVAL_ORDER as i32;
            if !order_range.contains(&uorder) || !order_range.contains(&vorder) {
                return Err(GlError::InvalidValue);
            }
            let Some((Dim::Two, t)) = MapTarget::from_raw(target) else {
                return Err(GlError::InvalidEnum);
            };
            let k = t.components();
            if ustride < k as i32 || vstride < k as i32 {
                return Err(GlError::InvalidValue);
            }
            let n = uorder as usize * vorder as usize * k;
            let points = match points {
                Some(p) => Some(p.get(..n).ok_or(GlError::InvalidValue)?.to_vec()),
                None => None,
            };
            self.flush_vertices();
            self.eval.map2[t.index()] = Map2 {
                order: [uorder as usize, vorder as usize],
                domain: [u1, u2, v1, v2],
                dudv: [1.0 / (u2 - u1), 1.0 / (v2 - v1)],
                points,
            };
            Ok(())
        })();
        self.check(r);
    }

    /// glMapGrid1f/d: GL_INVALID_VALUE unless n ≥ 1.
    pub fn map_grid1(&mut self, n: i32, u1: f32, u2: f32) {
        record!(
            self,
            Command::Eval(Box::new(EvalCommand::MapGrid1(n, u1, u2)))
        );
        let r = (|| {
            self.outside_begin_end()?;
            if n < 1 {
                return Err(GlError::InvalidValue);
            }
            self.flush_vertices();
            self.eval.attribs.grid1 = Grid1 {
                n,
                domain: [u1, u2],
                du: (u2 - u1) / n as f32,
            };
            Ok(())
        })();
        self.check(r);
    }

    /// glMapGrid2f/d: GL_INVALID_VALUE unless un ≥ 1 and vn ≥ 1.
    pub fn map_grid2(&mut self, un: i32, u1: f32, u2: f32, vn: i32, v1: f32, v2: f32) {
        record!(
            self,
            Command::Eval(Box::new(EvalCommand::MapGrid2(un, u1, u2, vn, v1, v2)))
        );
        let r = (|| {
            self.outside_begin_end()?;
            if un < 1 || vn < 1 {
                return Err(GlError::InvalidValue);
            }
            self.flush_vertices();
            self.eval.attribs.grid2 = Grid2 {
                n: [un, vn],
                domain: [u1, u2, v1, v2],
                dudv: [(u2 - u1) / un as f32, (v2 - v1) / vn as f32],
            };
            Ok(())
        })();
        self.check(r);
    }

    /// glGetMapfv/dv: the control points (GL_COEFF), orders (GL_ORDER) or domain
    /// (GL_DOMAIN) of a map, or None (and the error recorded). GL_COEFF of a map glMap2
    /// was given NULL for is empty.
    pub fn get_map(&mut self, target: GLenum, query: GLenum) -> Option<Vec<f32>> {
        let r = (|| {
            self.outside_begin_end()?;
            let (dim, t) = MapTarget::from_raw(target).ok_or(GlError::InvalidEnum)?;
            let e = &self.eval;
            let i = t.index();
            Ok(match (query, dim) {
                (GL_COEFF, Dim::One) => e.map1[i].points.clone(),
                (GL_COEFF, Dim::Two) => e.map2[i].points.clone().unwrap_or_default(),
                (GL_ORDER, Dim::One) => vec![e.map1[i].order as f32],
                (GL_ORDER, Dim::Two) => e.map2[i].order.map(|o| o as f32).to_vec(),
                (GL_DOMAIN, Dim::One) => e.map1[i].domain.to_vec(),
                (GL_DOMAIN, Dim::Two) => e.map2[i].domain.to_vec(),
                _ => return Err(GlError::InvalidEnum),
            })
        })();
        r.map_err(|e| self.error(e)).ok()
    }

    /// glGetMapiv: `get_map` rounded to the nearest integer, halves away from zero, as
    /// Mesa's `lroundf` then a conversion to GLint gives them (a value beyond the range of
    /// a long, or NaN, gives 0).
    pub fn get_map_ints(&mut self, target: GLenum, query: GLenum) -> Option<Vec<i32>> {
        let round = |v: f32| {
            if v.abs() < 9.223_372e18 {
                v.round() as i64 as i32
            } else {
                0
            }
        };
        self.get_map(target, query)
            .map(|v| v.into_iter().map(round).collect())
    }

    // ---- Enables and queries ---------------------------------------------------------

    /// glEnable/glDisable of GL_MAP1_*, GL_MAP2_* and GL_AUTO_NORMAL: true when `cap` is
    /// one of them (and has been handled), false for any other capability.
    pub(crate) fn eval_capability(&mut self, cap: GLenum, on: bool) -> bool {
        let Some(flag) = EvalFlag::from_raw(cap) else {
            return false;
        };
        if let Err(e) = self.outside_begin_end() {
            self.error(e);
            return true;
        }
        if *flag.of(&mut self.eval.attribs) != on {
            self.flush_vertices();
            *flag.of(&mut self.eval.attribs) = on;
        }
        true
    }

    /// glIsEnabled of GL_MAP1_*, GL_MAP2_* and GL_AUTO_NORMAL, or None for any other
    /// capability. Between glBegin and glEnd it records GL_INVALID_OPERATION and gives
    /// false.
    pub(crate) fn eval_enabled(&mut self, cap: GLenum) -> Option<bool> {
        let flag = EvalFlag::from_raw(cap)?;
        if let Err(e) = self.outside_begin_end() {
            self.error(e);
            return Some(false);
        }
        Some(*flag.of(&mut self.eval.attribs))
    }

    /// The evaluator queries of glGet, or None for another name.
    pub(crate) fn query_eval(&self, pname: GLenum) -> Option<QueryValue> {
        if let Some(flag) = EvalFlag::from_raw(pname) {
            let mut a = self.eval.attribs;
            return Some(QueryValue::bools(&[*flag.of(&mut a)]));
        }
        let a = &self.eval.attribs;
        Some(match pname {
            GL_MAP1_GRID_DOMAIN => QueryValue::floats(&a.grid1.domain),
            GL_MAP1_GRID_SEGMENTS => QueryValue::ints(&[a.grid1.n as i64]),
            GL_MAP2_GRID_DOMAIN => QueryValue::floats(&a.grid2.domain),
            GL_MAP2_GRID_SEGMENTS => QueryValue::ints(&a.grid2.n.map(|n| n as i64)),
            GL_MAX_EVAL_ORDER => QueryValue::ints(&[MAX_EVAL_ORDER as i64]),
            _ => return None,
        })
    }

    // ---- Evaluation (GL 1.5 §5.1) ----------------------------------------------------

    /// glEvalCoord1f/d: evaluates the enabled one-parameter maps at u. Allowed between
    /// glBegin and glEnd; the vertex is emitted only there, as glVertex would be.
    pub fn eval_coord1(&mut self, u: f32) {
        record!(self, Command::Eval(Box::new(EvalCommand::Coord1(u))));
        self.emit_coord1(u);
    }

    /// glEvalCoord2f/d: evaluates the enabled two-parameter maps at (u, v).
    pub fn eval_coord2(&mut self, u: f32, v: f32) {
        record!(self, Command::Eval(Box::new(EvalCommand::Coord2(u, v))));
        self.emit_coord2(u, v);
    }

    /// glEvalPoint1: glEvalCoord1 at grid point i, u = i × (u2 − u1) / n + u1.
    pub fn eval_point1(&mut self, i: i32) {
        record!(self, Command::Eval(Box::new(EvalCommand::Point1(i))));
        let g = self.eval.attribs.grid1;
        // Mesa computes Δu here rather than using glMapGrid's (`_mesa_EvalPoint1`).
        let du = (g.domain[1] - g.domain[0]) / g.n as f32;
        self.emit_coord1(i as f32 * du + g.domain[0]);
    }

    /// glEvalPoint2: glEvalCoord2 at grid point (i, j).
    pub fn eval_point2(&mut self, i: i32, j: i32) {
        record!(self, Command::Eval(Box::new(EvalCommand::Point2(i, j))));
        let g = self.eval.attribs.grid2;
        let du = (g.domain[1] - g.domain[0]) / g.n[0] as f32;
        let dv = (g.domain[3] - g.domain[2]) / g.n[1] as f32;
        let u = i as f32 * du + g.domain[0];
        let v = j as f32 * dv + g.domain[2];
        self.emit_coord2(u, v);
    }

    /// glEvalMesh1: GL_POINT or GL_LINE over grid points i1..=i2; nothing without an
    /// enabled vertex map.
    pub fn eval_mesh1(&mut self, mode: GLenum, i1: i32, i2: i32) {
        record!(
            self,
            Command::Eval(Box::new(EvalCommand::Mesh1(mode, i1, i2)))
        );
        let r = (|| {
            self.outside_begin_end()?;
            match mode {
                GL_POINT => Ok(PrimitiveMode::Points),
                GL_LINE => Ok(PrimitiveMode::LineStrip),
                _ => Err(GlError::InvalidEnum),
            }
        })();
        let prim = match r {
            Ok(p) => p,
            Err(e) => {
                self.error(e);
                return;
            }
        };
        if self.vertex_map(Dim::One).is_none() || i2 < i1 {
            return;
        }
        let g = self.eval.attribs.grid1;
        let mut u = g.domain[0] + i1 as f32 * g.du;
        self.batch.begin(prim);
        for _ in i1..=i2 {
            self.emit_coord1(u);
            self.wrap_long_primitive(prim);
            u += g.du;
        }
        self.batch.end();
    }

    /// glEvalMesh2: GL_POINT, GL_LINE or GL_FILL over grid points (i1..=i2) ×
    /// (j1..=j2); nothing without an enabled vertex map.
    pub fn eval_mesh2(&mut self, mode: GLenum, i1: i32, i2: i32, j1: i32, j2: i32) {
        record!(
            self,
            Command::Eval(Box::new(EvalCommand::Mesh2(mode, i1, i2, j1, j2)))
        );
        let r = (|| -> GlResult {
            self.outside_begin_end()?;
            if matches!(mode, GL_POINT | GL_LINE | GL_FILL) {
                Ok(())
            } else {
                Err(GlError::InvalidEnum)
            }
        })();
        if let Err(e) = r {
            self.error(e);
            return;
        }
        // Without control points (glMap2 given NULL) the vertex map yields nothing.
        let drawable = self
            .vertex_map(Dim::Two)
            .is_some_and(|t| self.eval.map2[t.index()].points.is_some());
        // An empty range in either direction draws nothing (only empty glBegin/glEnd
        // pairs, which could be billions).
        if !drawable || i2 < i1 || j2 < j1 {
            return;
        }
        let g = self.eval.attribs.grid2;
        let [du, dv] = g.dudv;
        let u1 = g.domain[0] + i1 as f32 * du;
        let v1 = g.domain[2] + j1 as f32 * dv;
        // The loops of Mesa's `_mesa_EvalMesh2` (main/draw.c): u and v are stepped by
        // adding Δu and Δv.
        match mode {
            GL_POINT => {
                let prim = PrimitiveMode::Points;
                self.batch.begin(prim);
                let mut v = v1;
                for _ in j1..=j2 {
                    let mut u = u1;
                    for _ in i1..=i2 {
                        self.emit_coord2(u, v);
                        self.wrap_long_primitive(prim);
                        u += du;
                    }
                    v += dv;
                }
                self.batch.end();
            }
            GL_LINE => {
                let prim = PrimitiveMode::LineStrip;
                let mut v = v1;
                for _ in j1..=j2 {
                    self.batch.begin(prim);
                    let mut u = u1;
                    for _ in i1..=i2 {
                        self.emit_coord2(u, v);
                        self.wrap_long_primitive(prim);
                        u += du;
                    }
                    self.batch.end();
                    v += dv;
                }
                let mut u = u1;
                for _ in i1..=i2 {
                    self.batch.begin(prim);
                    let mut v = v1;
                    for _ in j1..=j2 {
                        self.emit_coord2(u, v);
                        self.wrap_long_primitive(prim);
                        v += dv;
                    }
                    self.batch.end();
                    u += du;
                }
            }
            _ => {
                let prim = PrimitiveMode::TriangleStrip;
                let mut v = v1;
                for _ in j1..j2 {
                    self.batch.begin(prim);
                    let mut u = u1;
                    for _ in i1..=i2 {
                        self.emit_coord2(u, v);
                        self.emit_coord2(u, v + dv);
                        self.wrap_long_primitive(prim);
                        u += du;
                    }
                    self.batch.end();
                    v += dv;
                }
            }
        }
    }

    /// Runs a recorded command.
    pub(crate) fn execute_eval(&mut self, cmd: &EvalCommand) {
        use EvalCommand as E;
        match cmd {
            E::Map1 {
                target,
                domain: [u1, u2],
                stride,
                order,
                points,
            } => self.map1(*target, *u1, *u2, *stride, *order, points.as_deref()),
            E::Map2 {
                target,
                domain: [u1, u2, v1, v2],
                strides: [us, vs],
                orders: [uo, vo],
                points,
            } => self.map2(
                *target,
                *u1,
                *u2,
                *us,
                *uo,
                *v1,
                *v2,
                *vs,
                *vo,
                points.as_deref(),
            ),
            E::MapGrid1(n, u1, u2) => self.map_grid1(*n, *u1, *u2),
            E::MapGrid2(un, u1, u2, vn, v1, v2) => self.map_grid2(*un, *u1, *u2, *vn, *v1, *v2),
            E::Coord1(u) => self.eval_coord1(*u),
            E::Coord2(u, v) => self.eval_coord2(*u, *v),
            E::Point1(i) => self.eval_point1(*i),
            E::Point2(i, j) => self.eval_point2(*i, *j),
            E::Mesh1(m, i1, i2) => self.eval_mesh1(*m, *i1, *i2),
            E::Mesh2(m, i1, i2, j1, j2) => self.eval_mesh2(*m, *i1, *i2, *j1, *j2),
        }
    }

    // ---- Emission --------------------------------------------------------------------

    /// The enabled vertex map of a dimension: GL_MAP*_VERTEX_4 over _VERTEX_3.
    fn vertex_map(&self, dim: Dim) -> Option<MapTarget> {
        let on = match dim {
            Dim::One => &self.eval.attribs.map1_enabled,
            Dim::Two => &self.eval.attribs.map2_enabled,
        };
        [MapTarget::Vertex4, MapTarget::Vertex3]
            .into_iter()
            .find(|t| on[t.index()])
    }

    /// Evaluates the one-parameter maps at u and emits the vertex.
    fn emit_coord1(&mut self, u: f32) {
        let e = &self.eval;
        let on = |t: MapTarget| e.attribs.map1_enabled[t.index()];
        let eval = |t: MapTarget| {
            let m = &e.map1[t.index()];
            let mut out = [0.0, 0.0, 0.0, 1.0];
            horner_curve(
                &m.points,
                &mut out,
                (u - m.domain[0]) * m.du,
                t.components(),
                m.order,
            );
            out
        };
        let vertex = Evaluated {
            color: on(MapTarget::Color4).then(|| Vec4::from_array(eval(MapTarget::Color4))),
            normal: on(MapTarget::Normal)
                .then(|| Vec4::from_array(eval(MapTarget::Normal)).truncate()),
            position: self.vertex_map(Dim::One).map(|t| Vec4::from_array(eval(t))),
        };
        self.emit(vertex);
    }

    /// Evaluates the two-parameter maps at (u, v) and emits the vertex.
    fn emit_coord2(&mut self, u: f32, v: f32) {
        let e = &self.eval;
        let on = |t: MapTarget| e.attribs.map2_enabled[t.index()];
        let params = |m: &Map2| [(u - m.domain[0]) * m.dudv[0], (v - m.domain[2]) * m.dudv[1]];
        let eval = |t: MapTarget| {
            let m = &e.map2[t.index()];
            let points = m.points.as_deref()?;
            let [uu, vv] = params(m);
            let mut out = [0.0, 0.0, 0.0, 1.0];
            let [uo, vo] = m.order;
            horner_surf(points, &mut out, uu, vv, t.components(), uo, vo);
            Some(Vec4::from_array(out))
        };
        let mut vertex = Evaluated {
            color: on(MapTarget::Color4)
                .then(|| eval(MapTarget::Color4))
                .flatten(),
            normal: on(MapTarget::Normal)
                .then(|| eval(MapTarget::Normal))
                .flatten()
                .map(Vec4::truncate),
            position: None,
        };
        if let Some(t) = self.vertex_map(Dim::Two) {
            let m = &e.map2[t.index()];
            if let Some(points) = m.points.as_deref() {
                let [uu, vv] = params(m);
                let [uo, vo] = m.order;
                let k = t.components();
                if e.attribs.auto_normal {
                    // GL_AUTO_NORMAL replaces the normal map's value (vbo_exec_eval.c).
                    let (p, n) = point_and_normal(points, uu, vv, k, uo, vo);
                    vertex.position = Some(Vec4::from_array(p));
                    vertex.normal = Some(Vec3::from_array(n));
                } else {
                    let mut out = [0.0, 0.0, 0.0, 1.0];
                    horner_surf(points, &mut out, uu, vv, k, uo, vo);
                    vertex.position = Some(Vec4::from_array(out));
                }
            }
        }
        self.emit(vertex);
    }

    /// Emits an evaluated vertex between glBegin and glEnd, with the evaluated colour and
    /// normal in place of the current ones (which stay as they were). Outside glBegin and
    /// glEnd nothing happens, as with glVertex.
    fn emit(&mut self, v: Evaluated) {
        if self.batch.open_mode().is_none() {
            return;
        }
        if v.color.is_some() {
            // The colour map makes the colour a per-vertex attribute, as glColor between
            // glBegin and glEnd does (Mesa's vbo_exec_fixup_vertex).
            self.batch.mark_color_varying();
        }
        let Some(position) = v.position else {
            return;
        };
        self.batch.push(BatchVertex {
            position,
            color: v.color.unwrap_or(self.state.current.color),
            normal: v
                .normal
                .map_or(self.state.current.normal, glam::Vec3A::from),
        });
    }

    /// Once a glEvalMesh primitive holds `WRAP_VERTICES` vertices in the batch, draws
    /// what is there and continues the primitive in a new one, starting again from the
    /// vertices the next ones connect to (the last one of a line strip, the last two of
    /// a triangle strip, whose length is even here so the facing is kept).
    fn wrap_long_primitive(&mut self, mode: PrimitiveMode) {
        let len = self.batch.len();
        if len < WRAP_VERTICES {
            return;
        }
        let carry = match mode {
            PrimitiveMode::LineStrip => 1,
            PrimitiveMode::TriangleStrip => 2,
            _ => 0,
        };
        let tail: Vec<BatchVertex> = (len - carry..len)
            .filter_map(|i| self.batch.vertex(i).copied())
            .collect();
        let varying = self.batch.color_varying();
        self.batch.end();
        self.flush_vertices();
        if varying {
            self.batch.mark_color_varying();
        }
        self.batch.begin(mode);
        for v in tail {
            self.batch.push(v);
        }
    }
}

// ---- Mesa's evaluation arithmetic (math/m_eval.c) -------------------------------------
//
// Single precision throughout, each expression in Mesa's order, so that the points are
// Mesa's to the last bit.

/// 1 / i, as Mesa's `inv_tab` holds it.
fn inv(i: usize) -> f32 {
    1.0 / i as f32
}

/// A point on a Bézier curve of `order` control points of `dim` values at parameter t,
/// by Horner's scheme (`_math_horner_bezier_curve`): with s = 1 − t and the binomial
/// coefficients C(n, i) built up as C(n, i − 1) × (n − i + 1) / i,
/// c(t) = ((C(n,0)·s·b0 + C(n,1)·t·b1)·s + C(n,2)·t²·b2)·s + … Writes `dim` values.
fn horner_curve(cp: &[f32], out: &mut [f32], t: f32, dim: usize, order: usize) {
    if order >= 2 {
        let mut bincoeff = (order - 1) as f32;
        let s = 1.0 - t;
        for k in 0..dim {
            out[k] = s * cp[k] + bincoeff * t * cp[dim + k];
        }
        let mut powert = t * t;
        for i in 2..order {
            bincoeff *= (order - i) as f32;
            bincoeff *= inv(i);
            let p = &cp[i * dim..];
            for k in 0..dim {
                out[k] = s * out[k] + bincoeff * powert * p[k];
            }
            powert *= t;
        }
    } else {
        out[..dim].copy_from_slice(&cp[..dim]);
    }
}

/// A point on a tensor-product Bézier patch at (u, v) (`_math_horner_bezier_surf`): the
/// control polygon of the curve in the direction of the larger order is computed first,
/// then the point on it. `cn` holds point (i, j) at (i × vorder + j) × dim.
fn horner_surf(
    cn: &[f32],
    out: &mut [f32],
    u: f32,
    v: f32,
    dim: usize,
    uorder: usize,
    vorder: usize,
) {
    let mut cp = [0.0f32; MAX_EVAL_ORDER * 4];
    let uinc = vorder * dim;
    if vorder > uorder {
        if uorder >= 2 {
            // The control polygon of the curve in v: each point is the point at u of the
            // curve through one column of the net.
            for j in 0..vorder {
                let ucp = &cn[j * dim..];
                let mut bincoeff = (uorder - 1) as f32;
                let s = 1.0 - u;
                for k in 0..dim {
                    cp[j * dim + k] = s * ucp[k] + bincoeff * u * ucp[uinc + k];
                }
                let mut poweru = u * u;
                for i in 2..uorder {
                    bincoeff *= (uorder - i) as f32;
                    bincoeff *= inv(i);
                    for k in 0..dim {
                        cp[j * dim + k] =
                            s * cp[j * dim + k] + bincoeff * poweru * ucp[i * uinc + k];
                    }
                    poweru *= u;
                }
            }
            horner_curve(&cp, out, v, dim, vorder);
        } else {
            horner_curve(cn, out, v, dim, vorder);
        }
    } else if vorder > 1 {
        // The rows of the net are consecutive: each gives one control point in u.
        for i in 0..uorder {
            horner_curve(&cn[i * uinc..], &mut cp[i * dim..], v, dim, vorder);
        }
        horner_curve(&cp, out, u, dim, uorder);
    } else {
        horner_curve(cn, out, u, dim, uorder);
    }
}

/// A point on a patch and its partial derivative directions, by the de Casteljau scheme
/// (`_math_de_casteljau_surf`), one component at a time. The derivatives are not scaled
/// by the orders or the domain: only their directions are used. Orders below 2 are not
/// handled here (Mesa reads past its control points for them).
#[allow(clippy::too_many_arguments)]
fn de_casteljau_surf(
    cn: &[f32],
    out: &mut [f32; 4],
    du: &mut [f32; 4],
    dv: &mut [f32; 4],
    u: f32,
    v: f32,
    dim: usize,
    uorder: usize,
    vorder: usize,
) {
    debug_assert!(uorder >= 2 && vorder >= 2);
    let us = 1.0 - u;
    let vs = 1.0 - v;
    let minorder = uorder.min(vorder);
    let uinc = vorder * dim;
    let cn_at = |i: usize, j: usize, k: usize| cn[i * uinc + j * dim + k];
    let mut dcn = [0.0f32; MAX_EVAL_ORDER * MAX_EVAL_ORDER];
    let at = |i: usize, j: usize| i * vorder + j;

    if minorder < 3 {
        if uorder == vorder {
            for k in 0..dim {
                du[k] =
                    vs * (cn_at(1, 0, k) - cn_at(0, 0, k)) + v * (cn_at(1, 1, k) - cn_at(0, 1, k));
                dv[k] =
                    us * (cn_at(0, 1, k) - cn_at(0, 0, k)) + u * (cn_at(1, 1, k) - cn_at(1, 0, k));
                out[k] = us * (vs * cn_at(0, 0, k) + v * cn_at(0, 1, k))
                    + u * (vs * cn_at(1, 0, k) + v * cn_at(1, 1, k));
            }
        } else if minorder == uorder {
            for k in 0..dim {
                dcn[at(1, 0)] = cn_at(1, 0, k) - cn_at(0, 0, k);
                dcn[at(0, 0)] = us * cn_at(0, 0, k) + u * cn_at(1, 0, k);
                for j in 0..vorder - 1 {
                    // For the derivative in u.
                    dcn[at(1, j + 1)] = cn_at(1, j + 1, k) - cn_at(0, j + 1, k);
                    dcn[at(1, j)] = vs * dcn[at(1, j)] + v * dcn[at(1, j + 1)];
                    // For the point.
                    dcn[at(0, j + 1)] = us * cn_at(0, j + 1, k) + u * cn_at(1, j + 1, k);
                    dcn[at(0, j)] = vs * dcn[at(0, j)] + v * dcn[at(0, j + 1)];
                }
                for h in minorder..vorder - 1 {
                    for j in 0..vorder - h {
                        dcn[at(1, j)] = vs * dcn[at(1, j)] + v * dcn[at(1, j + 1)];
                        dcn[at(0, j)] = vs * dcn[at(0, j)] + v * dcn[at(0, j + 1)];
                    }
                }
                dv[k] = dcn[at(0, 1)] - dcn[at(0, 0)];
                du[k] = vs * dcn[at(1, 0)] + v * dcn[at(1, 1)];
                out[k] = vs * dcn[at(0, 0)] + v * dcn[at(0, 1)];
            }
        } else {
            for k in 0..dim {
                dcn[at(0, 1)] = cn_at(0, 1, k) - cn_at(0, 0, k);
                dcn[at(0, 0)] = vs * cn_at(0, 0, k) + v * cn_at(0, 1, k);
                for i in 0..uorder - 1 {
                    // For the derivative in v.
                    dcn[at(i + 1, 1)] = cn_at(i + 1, 1, k) - cn_at(i + 1, 0, k);
                    dcn[at(i, 1)] = us * dcn[at(i, 1)] + u * dcn[at(i + 1, 1)];
                    // For the point.
                    dcn[at(i + 1, 0)] = vs * cn_at(i + 1, 0, k) + v * cn_at(i + 1, 1, k);
                    dcn[at(i, 0)] = us * dcn[at(i, 0)] + u * dcn[at(i + 1, 0)];
                }
                for h in minorder..uorder - 1 {
                    for i in 0..uorder - h {
                        dcn[at(i, 1)] = us * dcn[at(i, 1)] + u * dcn[at(i + 1, 1)];
                        dcn[at(i, 0)] = us * dcn[at(i, 0)] + u * dcn[at(i + 1, 0)];
                    }
                }
                du[k] = dcn[at(1, 0)] - dcn[at(0, 0)];
                dv[k] = us * dcn[at(0, 1)] + u * dcn[at(1, 1)];
                out[k] = us * dcn[at(0, 0)] + u * dcn[at(1, 0)];
            }
        }
        return;
    }

    for k in 0..dim {
        // The first bilinear de Casteljau step.
        for i in 0..uorder - 1 {
            dcn[at(i, 0)] = us * cn_at(i, 0, k) + u * cn_at(i + 1, 0, k);
            for j in 0..vorder - 1 {
                dcn[at(i, j + 1)] = us * cn_at(i, j + 1, k) + u * cn_at(i + 1, j + 1, k);
                dcn[at(i, j)] = vs * dcn[at(i, j)] + v * dcn[at(i, j + 1)];
            }
        }
        // The remaining bilinear steps until the second last.
        for h in 2..minorder - 1 {
            for i in 0..uorder - h {
                dcn[at(i, 0)] = us * dcn[at(i, 0)] + u * dcn[at(i + 1, 0)];
                for j in 0..vorder - h {
                    dcn[at(i, j + 1)] = us * dcn[at(i, j + 1)] + u * dcn[at(i + 1, j + 1)];
                    dcn[at(i, j)] = vs * dcn[at(i, j)] + v * dcn[at(i, j + 1)];
                }
            }
        }
        if uorder == vorder {
            du[k] = vs * (dcn[at(1, 0)] - dcn[at(0, 0)]) + v * (dcn[at(1, 1)] - dcn[at(0, 1)]);
            dv[k] = us * (dcn[at(0, 1)] - dcn[at(0, 0)]) + u * (dcn[at(1, 1)] - dcn[at(1, 0)]);
            out[k] = us * (vs * dcn[at(0, 0)] + v * dcn[at(0, 1)])
                + u * (vs * dcn[at(1, 0)] + v * dcn[at(1, 1)]);
        } else if minorder == uorder {
            // The last bilinear step, then linear steps in v.
            dcn[at(2, 0)] = dcn[at(1, 0)] - dcn[at(0, 0)];
            dcn[at(0, 0)] = us * dcn[at(0, 0)] + u * dcn[at(1, 0)];
            for j in 0..vorder - 1 {
                dcn[at(2, j + 1)] = dcn[at(1, j + 1)] - dcn[at(0, j + 1)];
                dcn[at(2, j)] = vs * dcn[at(2, j)] + v * dcn[at(2, j + 1)];
                dcn[at(0, j + 1)] = us * dcn[at(0, j + 1)] + u * dcn[at(1, j + 1)];
                dcn[at(0, j)] = vs * dcn[at(0, j)] + v * dcn[at(0, j + 1)];
            }
            for h in minorder..vorder - 1 {
                for j in 0..vorder - h {
                    dcn[at(2, j)] = vs * dcn[at(2, j)] + v * dcn[at(2, j + 1)];
                    dcn[at(0, j)] = vs * dcn[at(0, j)] + v * dcn[at(0, j + 1)];
                }
            }
            dv[k] = dcn[at(0, 1)] - dcn[at(0, 0)];
            du[k] = vs * dcn[at(2, 0)] + v * dcn[at(2, 1)];
            out[k] = vs * dcn[at(0, 0)] + v * dcn[at(0, 1)];
        } else {
            // The last bilinear step, then linear steps in u.
            dcn[at(0, 2)] = dcn[at(0, 1)] - dcn[at(0, 0)];
            dcn[at(0, 0)] = vs * dcn[at(0, 0)] + v * dcn[at(0, 1)];
            for i in 0..uorder - 1 {
                dcn[at(i + 1, 2)] = dcn[at(i + 1, 1)] - dcn[at(i + 1, 0)];
                dcn[at(i, 2)] = us * dcn[at(i, 2)] + u * dcn[at(i + 1, 2)];
                dcn[at(i + 1, 0)] = vs * dcn[at(i + 1, 0)] + v * dcn[at(i + 1, 1)];
                dcn[at(i, 0)] = us * dcn[at(i, 0)] + u * dcn[at(i + 1, 0)];
            }
            for h in minorder..uorder - 1 {
                for i in 0..uorder - h {
                    dcn[at(i, 2)] = us * dcn[at(i, 2)] + u * dcn[at(i + 1, 2)];
                    dcn[at(i, 0)] = us * dcn[at(i, 0)] + u * dcn[at(i + 1, 0)];
                }
            }
            du[k] = dcn[at(1, 0)] - dcn[at(0, 0)];
            dv[k] = us * dcn[at(0, 2)] + u * dcn[at(1, 2)];
            out[k] = us * dcn[at(0, 0)] + u * dcn[at(1, 0)];
        }
    }
}

/// The point of a vertex patch at (u, v) and its GL_AUTO_NORMAL normal: the cross
/// product of the partial derivatives (of the projected surface for GL_MAP2_VERTEX_4,
/// whose derivatives are taken as dP·w − P·dw), scaled to unit length unless it is zero
/// (`vbo_exec_do_EvalCoord2f`, Mesa's NORMALIZE_3FV).
fn point_and_normal(
    points: &[f32],
    u: f32,
    v: f32,
    dim: usize,
    uorder: usize,
    vorder: usize,
) -> ([f32; 4], [f32; 3]) {
    let mut p = [0.0, 0.0, 0.0, 1.0];
    if uorder < 2 || vorder < 2 {
        // Constant along one direction: a zero derivative there makes the normal zero.
        horner_surf(points, &mut p, u, v, dim, uorder, vorder);
        return (p, [0.0; 3]);
    }
    let (mut du, mut dv) = ([0.0f32; 4], [0.0f32; 4]);
    de_casteljau_surf(points, &mut p, &mut du, &mut dv, u, v, dim, uorder, vorder);
    if dim == 4 {
        for d in [&mut du, &mut dv] {
            d[0] = d[0] * p[3] - d[3] * p[0];
            d[1] = d[1] * p[3] - d[3] * p[1];
            d[2] = d[2] * p[3] - d[3] * p[2];
        }
    }
    let mut n = [
        du[1] * dv[2] - du[2] * dv[1],
        du[2] * dv[0] - du[0] * dv[2],
        du[0] * dv[1] - du[1] * dv[0],
    ];
    let len = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    if len != 0.0 {
        let inv_len = 1.0 / len.sqrt();
        for c in &mut n {
            *c *= inv_len;
        }
    }
    (p, n)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn curve(cp: &[f32], t: f32, dim: usize) -> Vec<f32> {
        let mut out = [0.0; 4];
        horner_curve(cp, &mut out, t, dim, cp.len() / dim);
        out[..dim].to_vec()
    }

    #[test]
    fn cubic_curve_by_hand() {
        // b0..b3 = 0, 1, 2, 4 at t = 1/2: (1·0 + 3·1 + 3·2 + 1·4) / 8 = 13/8.
        assert_eq!(curve(&[0.0, 1.0, 2.0, 4.0], 0.5, 1), vec![1.625]);
        // The ends of the curve are the end control points.
        assert_eq!(curve(&[3.0, 1.0, 2.0, 4.0], 0.0, 1), vec![3.0]);
        assert_eq!(curve(&[3.0, 1.0, 2.0, 4.0], 1.0, 1), vec![4.0]);
        // Order 1 is a constant; order 2 is a line.
        assert_eq!(curve(&[7.0, 8.0], 0.3, 2), vec![7.0, 8.0]);
        assert_eq!(curve(&[0.0, 10.0], 0.25, 1), vec![2.5]);
    }

    #[test]
    fn horner_keeps_mesas_operation_order() {
        // Quadratic (0, 0, 1) at t = 0.1: s·(s·0 + 2·t·0) + (2·1/2)·t²·1 with
        // s = 0.9 in floats, which is 0.010000001 rather than 0.01.
        let t = 0.1f32;
        let s = 1.0 - t;
        let expected = s * (s * 0.0 + 2.0 * t * 0.0) + (2.0 * 1.0 * inv(2)) * (t * t) * 1.0;
        assert_eq!(curve(&[0.0, 0.0, 1.0], t, 1), vec![expected]);
    }

    fn patch(order: [usize; 2], f: impl Fn(usize, usize) -> [f32; 3]) -> Vec<f32> {
        let mut v = Vec::new();
        for i in 0..order[0] {
            for j in 0..order[1] {
                v.extend(f(i, j));
            }
        }
        v
    }

    #[test]
    fn surfaces_agree_both_ways_round() {
        // A bicubic patch z = x·y over [0, 3]²: the point at (1/3, 2/3) is (1, 2, 2),
        // whichever direction Horner's scheme takes first, and de Casteljau agrees.
        for order in [[4, 4], [4, 3], [3, 4], [2, 5], [5, 2]] {
            let cn = patch(order, |i, j| {
                let x = 3.0 * i as f32 / (order[0] - 1) as f32;
                let y = 3.0 * j as f32 / (order[1] - 1) as f32;
                [x, y, 0.0]
            });
            let mut h = [0.0; 4];
            horner_surf(&cn, &mut h, 1.0 / 3.0, 2.0 / 3.0, 3, order[0], order[1]);
            let (p, n) = point_and_normal(&cn, 1.0 / 3.0, 2.0 / 3.0, 3, order[0], order[1]);
            for c in 0..3 {
                assert!((h[c] - [1.0, 2.0, 0.0][c]).abs() < 1e-5, "{order:?} {h:?}");
                assert!((p[c] - h[c]).abs() < 1e-5, "{order:?} {p:?}");
            }
            // The plane z = 0 spanned by +x and +y has the normal +z.
            assert!(
                (n[2] - 1.0).abs() < 1e-6 && n[0].abs() < 1e-6,
                "{order:?} {n:?}"
            );
        }
    }

    #[test]
    fn auto_normal_of_a_tilted_plane_is_unit() {
        // The bilinear patch z = x over [0,1]²: du = (1, 0, 1), dv = (0, 1, 0), so the
        // normal is du × dv = (-1, 0, 1) / √2.
        let cn = patch([2, 2], |i, j| [i as f32, j as f32, i as f32]);
        let (_, n) = point_and_normal(&cn, 0.5, 0.5, 3, 2, 2);
        let r = 1.0 / 2.0f32.sqrt();
        assert!((n[0] + r).abs() < 1e-6 && n[1].abs() < 1e-6 && (n[2] - r).abs() < 1e-6);
    }

    #[test]
    fn rational_patch_normal_uses_projected_derivatives() {
        // The same plane with every control point weighted 2 (x, y, z, w) = 2·(p, 1):
        // the projected surface is unchanged, so is the normal's direction.
        let mut cn = Vec::new();
        for i in 0..2 {
            for j in 0..2 {
                cn.extend([2.0 * i as f32, 2.0 * j as f32, 2.0 * i as f32, 2.0]);
            }
        }
        let (p, n) = point_and_normal(&cn, 0.25, 0.5, 4, 2, 2);
        assert_eq!(p, [0.5, 1.0, 0.5, 2.0]);
        let r = 1.0 / 2.0f32.sqrt();
        assert!((n[0] + r).abs() < 1e-6 && (n[2] - r).abs() < 1e-6);
    }

    #[test]
    fn order_one_patches_have_a_zero_auto_normal() {
        let cn = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let (p, n) = point_and_normal(&cn, 0.5, 0.5, 3, 1, 2);
        assert_eq!(n, [0.0; 3]);
        assert_eq!(&p[..3], &[2.5, 3.5, 4.5]);
    }

    #[test]
    fn targets_decode_in_enum_order() {
        assert_eq!(
            MapTarget::from_raw(GL_MAP1_VERTEX_3),
            Some((Dim::One, MapTarget::Vertex3))
        );
        assert_eq!(
            MapTarget::from_raw(GL_MAP2_COLOR_4),
            Some((Dim::Two, MapTarget::Color4))
        );
        assert_eq!(
            MapTarget::from_raw(GL_MAP2_TEXTURE_COORD_2),
            Some((Dim::Two, MapTarget::TextureCoord2))
        );
        assert_eq!(MapTarget::from_raw(GL_MAP1_GRID_DOMAIN), None);
        assert_eq!(MapTarget::from_raw(GL_AUTO_NORMAL), None);
        let k: Vec<usize> = TARGETS.iter().map(|t| t.components()).collect();
        assert_eq!(k, vec![4, 1, 3, 1, 2, 3, 4, 3, 4]);
    }
}
