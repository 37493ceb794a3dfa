//! Matrices are written as a list of rows (row-major), which reads naturally in JSON and in
//! Python (`numpy.array(model["a"])`).

use nalgebra::DMatrix;
use serde::{de::Error, Deserialize, Deserializer, Serialize, Serializer};

pub fn serialize<S: Serializer>(m: &DMatrix<f64>, s: S) -> Result<S::Ok, S::Error> {
    let rows: Vec<Vec<f64>> = m.row_iter().map(|r| r.iter().copied().collect()).collect();
    // An empty matrix still needs its column count to come back with the right shape.
    if m.nrows() == 0 {
        return (Vec::<Vec<f64>>::new(), m.ncols()).serialize(s);
    }
    rows.serialize(s)
}

#[derive(Deserialize)]
#[serde(untagged)]
enum Repr {
    Rows(Vec<Vec<f64>>),
    Empty(serde::de::IgnoredAny, usize),
}

pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<DMatrix<f64>, D::Error> {
    match Repr::deserialize(d)? {
        Repr::Empty(_, ncols) => Ok(DMatrix::zeros(0, ncols)),
        Repr::Rows(rows) => {
            let nrows = rows.len();
            let ncols = rows.first().map_or(0, Vec::len);
            if rows.iter().any(|r| r.len() != ncols) {
                return Err(D::Error::custom("matrix rows have different lengths"));
            }
            Ok(DMatrix::from_fn(nrows, ncols, |i, j| rows[i][j]))
        }
    }
}
