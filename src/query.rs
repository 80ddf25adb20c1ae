//! Values returned by glGet{Boolean,Integer,Float,Double}v, and the conversions between
//! their types (GL 1.5 §6.1.2).

/// How a queried value converts to the other query types.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ValueKind {
    /// GL_TRUE/GL_FALSE.
    Bool,
    /// An integer or enum; floats of it are exact.
    Int,
    /// A float; as an integer it is rounded to nearest.
    Float,
    /// A colour or depth in [-1, 1] (or [0, 1]); as an integer it maps linearly onto the
    /// integer range, the way Mesa's FLOAT_TO_INT does.
    Normalized,
}

/// Up to 16 values of one kind (a matrix is the largest state item).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QueryValue {
    /// The kind of every value.
    pub kind: ValueKind,
    len: usize,
    data: [f64; 16],
}

impl QueryValue {
    /// Values of `kind` from a slice of at most 16.
    pub fn new(kind: ValueKind, values: &[f64]) -> QueryValue {
        let mut data = [0.0; 16];
        let len = values.len().min(16);
        data[..len].copy_from_slice(&values[..len]);
        QueryValue { kind, len, data }
    }

    /// Booleans.
    pub fn bools(values: &[bool]) -> QueryValue {
        let v: Vec<f64> = values.iter().map(|&b| b as u8 as f64).collect();
        QueryValue::new(ValueKind::Bool, &v)
    }

    /// Integers (or enums).
    pub fn ints(values: &[i64]) -> QueryValue {
        let v: Vec<f64> = values.iter().map(|&i| i as f64).collect();
        QueryValue::new(ValueKind::Int, &v)
    }

    /// Floats.
    pub fn floats(values: &[f32]) -> QueryValue {
        let v: Vec<f64> = values.iter().map(|&f| f as f64).collect();
        QueryValue::new(ValueKind::Float, &v)
    }

    /// Normalized colour or depth values.
    pub fn normalized(values: &[f32]) -> QueryValue {
        let v: Vec<f64> = values.iter().map(|&f| f as f64).collect();
        QueryValue::new(ValueKind::Normalized, &v)
    }

    /// The number of values.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether there are no values.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// As doubles (glGetDoublev) or floats.
    pub fn as_f64(&self) -> &[f64] {
        &self.data[..self.len]
    }

    /// As booleans: zero is false, anything else true.
    pub fn as_bools(&self) -> impl Iterator<Item = bool> + '_ {
        self.as_f64().iter().map(|&v| v != 0.0)
    }

    /// As integers, with the spec's rounding and normalization.
    pub fn as_ints(&self) -> impl Iterator<Item = i32> + '_ {
        let kind = self.kind;
        self.as_f64().iter().map(move |&v| match kind {
            ValueKind::Bool | ValueKind::Int => v as i32,
            ValueKind::Float => v.round() as i32,
            ValueKind::Normalized => (v * 2147483647.0) as i32,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_follow_the_spec() {
        let f = QueryValue::floats(&[1.6, -2.5, 0.0]);
        assert_eq!(f.as_ints().collect::<Vec<_>>(), vec![2, -3, 0]);
        assert_eq!(f.as_bools().collect::<Vec<_>>(), vec![true, true, false]);
        let c = QueryValue::normalized(&[1.0, 0.0]);
        assert_eq!(c.as_ints().collect::<Vec<_>>(), vec![i32::MAX, 0]);
    }
}
