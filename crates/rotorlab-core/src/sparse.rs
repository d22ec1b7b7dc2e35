//! A fixed sparsity pattern shared by the M, C, G, K matrices of an assembled model.
//!
//! Rotor matrices are banded (shaft nodes numbered along the axis couple only to neighbours)
//! with a few off-band entries for support nodes. All matrices of one model share one
//! compressed-sparse-column pattern (the union of every element's entries), so that linear
//! combinations such as `K + s C + s² M` are element-wise on the value arrays and one symbolic
//! factorisation serves every speed of a sweep.

use faer::Mat;
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat, SymbolicSparseColMatRef};

/// A square CSC sparsity pattern with sorted, unique row indices per column.
#[derive(Debug, Clone)]
pub struct Pattern {
    n: usize,
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    symbolic: SymbolicSparseColMat<usize>,
}

impl Pattern {
    /// Build the pattern of an `n × n` matrix holding the given (row, col) entries (duplicates
    /// allowed). The diagonal is always included so that shifted matrices keep their pivots.
    pub fn new(n: usize, entries: impl IntoIterator<Item = (usize, usize)>) -> Self {
        let mut cols: Vec<Vec<usize>> = vec![Vec::new(); n];
        for (i, c) in cols.iter_mut().enumerate() {
            c.push(i);
        }
        for (r, c) in entries {
            assert!(r < n && c < n, "pattern entry ({r}, {c}) outside {n}x{n}");
            cols[c].push(r);
        }
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut row_idx = Vec::new();
        col_ptr.push(0);
        for mut c in cols {
            c.sort_unstable();
            c.dedup();
            row_idx.extend_from_slice(&c);
            col_ptr.push(row_idx.len());
        }
        let symbolic =
            SymbolicSparseColMat::new_checked(n, n, col_ptr.clone(), None, row_idx.clone());
        Pattern {
            n,
            col_ptr,
            row_idx,
            symbolic,
        }
    }

    /// Matrix dimension.
    pub fn n(&self) -> usize {
        self.n
    }

    /// Number of stored entries.
    pub fn nnz(&self) -> usize {
        self.row_idx.len()
    }

    /// Value slot of entry (row, col), if it is in the pattern.
    pub fn slot(&self, row: usize, col: usize) -> Option<usize> {
        let (a, b) = (self.col_ptr[col], self.col_ptr[col + 1]);
        self.row_idx[a..b].binary_search(&row).ok().map(|k| a + k)
    }

    /// All stored entries as (row, col, slot), column by column.
    pub fn entries(&self) -> impl Iterator<Item = (usize, usize, usize)> + '_ {
        (0..self.n).flat_map(move |j| {
            (self.col_ptr[j]..self.col_ptr[j + 1]).map(move |k| (self.row_idx[k], j, k))
        })
    }

    /// A zero value array for this pattern.
    pub fn zeros(&self) -> Vec<f64> {
        vec![0.0; self.nnz()]
    }

    /// faer view of a matrix with this pattern (real or complex values).
    pub fn view<'a, T>(&'a self, values: &'a [T]) -> SparseColMatRef<'a, usize, T> {
        SparseColMatRef::new(self.symbolic.as_ref(), values)
    }

    /// The symbolic structure (for symbolic factorisations).
    pub fn symbolic(&self) -> SymbolicSparseColMatRef<'_, usize> {
        self.symbolic.as_ref()
    }

    /// `y += alpha * A x` for a matrix with this pattern.
    pub fn mul_add(&self, values: &[f64], alpha: f64, x: &[f64], y: &mut [f64]) {
        for j in 0..self.n {
            let xj = alpha * x[j];
            if xj == 0.0 {
                continue;
            }
            let (lo, hi) = (self.col_ptr[j], self.col_ptr[j + 1]);
            for (&r, &v) in self.row_idx[lo..hi].iter().zip(&values[lo..hi]) {
                y[r] += v * xj;
            }
        }
    }

    /// `y += A x + B z` for two matrices with this pattern, in one pass over the pattern.
    pub fn mul_add2(&self, a: &[f64], x: &[f64], b: &[f64], z: &[f64], y: &mut [f64]) {
        for j in 0..self.n {
            let (xj, zj) = (x[j], z[j]);
            // (column slices zipped: one bounds check per entry instead of three)
            let (lo, hi) = (self.col_ptr[j], self.col_ptr[j + 1]);
            for ((&r, &av), &bv) in self.row_idx[lo..hi].iter().zip(&a[lo..hi]).zip(&b[lo..hi]) {
                y[r] += av * xj + bv * zj;
            }
        }
    }

    /// Dense copy of a matrix with this pattern.
    pub fn to_dense(&self, values: &[f64]) -> Mat<f64> {
        let mut m = Mat::zeros(self.n, self.n);
        for j in 0..self.n {
            for k in self.col_ptr[j]..self.col_ptr[j + 1] {
                m[(self.row_idx[k], j)] += values[k];
            }
        }
        m
    }

    /// Largest |row − col| over the stored entries (half-bandwidth).
    pub fn half_bandwidth(&self) -> usize {
        let mut b = 0;
        for j in 0..self.n {
            for k in self.col_ptr[j]..self.col_ptr[j + 1] {
                b = b.max(self.row_idx[k].abs_diff(j));
            }
        }
        b
    }

    /// Half-bandwidth of the leading `m × m` block (the shaft nodes of a rotor, whose DOFs come
    /// first).
    pub fn leading_half_bandwidth(&self, m: usize) -> usize {
        let mut b = 0;
        for j in 0..m.min(self.n) {
            for k in self.col_ptr[j]..self.col_ptr[j + 1] {
                let r = self.row_idx[k];
                if r < m {
                    b = b.max(r.abs_diff(j));
                }
            }
        }
        b
    }
}

/// Adds element contributions into value arrays of a [`Pattern`].
///
/// Build once per model: [`Stamp`]s record the value slots of an element's entries so that
/// re-assembly at a new speed touches only the changed values.
#[derive(Debug, Clone, PartialEq)]
pub struct Stamp {
    /// value slots, row-major over the element's local `dofs × dofs` block
    pub slots: Vec<Option<usize>>,
    /// local block size
    pub size: usize,
}

impl Stamp {
    /// Stamp for the square block over global `dofs` (entries outside the pattern are `None`).
    pub fn new(pattern: &Pattern, dofs: &[usize]) -> Self {
        let size = dofs.len();
        let mut slots = Vec::with_capacity(size * size);
        for &r in dofs {
            for &c in dofs {
                slots.push(pattern.slot(r, c));
            }
        }
        Stamp { slots, size }
    }

    /// Add `scale * block` (row-major `size × size`) into `values`.
    pub fn add(&self, values: &mut [f64], block: &[f64], scale: f64) {
        debug_assert_eq!(block.len(), self.size * self.size);
        for (s, b) in self.slots.iter().zip(block) {
            if *b != 0.0 {
                let s = s.expect("stamp entry outside the pattern");
                values[s] += scale * b;
            }
        }
    }
}

/// Sparse LU factorisation on a [`Pattern`], real or complex, with the symbolic analysis done
/// once and reused for every numeric factorisation (one per speed or frequency of a sweep) and
/// preallocated workspaces. Cloning gives a solver with its own workspaces (one per thread of a
/// parallel sweep) sharing nothing mutable.
pub struct LuSolver<T: faer::traits::ComplexField> {
    pattern: Pattern,
    symbolic: faer::sparse::linalg::lu::SymbolicLu<usize>,
    numeric: faer::sparse::linalg::lu::NumericLu<usize, T>,
    factor_mem: faer::dyn_stack::MemBuffer,
    solve_mem: faer::dyn_stack::MemBuffer,
    factored: bool,
}

impl<T: faer::traits::ComplexField> std::fmt::Debug for LuSolver<T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LuSolver")
            .field("n", &self.pattern.n())
            .field("nnz", &self.pattern.nnz())
            .field("factored", &self.factored)
            .finish()
    }
}

impl<T: faer::traits::ComplexField> Clone for LuSolver<T> {
    fn clone(&self) -> Self {
        Self::with_symbolic(self.pattern.clone(), self.symbolic.clone())
    }
}

impl<T: faer::traits::ComplexField> LuSolver<T> {
    /// Symbolic analysis of the pattern.
    pub fn new(pattern: Pattern) -> crate::Result<Self> {
        use faer::sparse::linalg::lu::factorize_symbolic_lu;
        let symbolic = factorize_symbolic_lu(pattern.symbolic(), Default::default())
            .map_err(|e| crate::CoreError::Eigen(format!("symbolic LU: {e:?}")))?;
        Ok(Self::with_symbolic(pattern, symbolic))
    }

    fn with_symbolic(
        pattern: Pattern,
        symbolic: faer::sparse::linalg::lu::SymbolicLu<usize>,
    ) -> Self {
        use faer::sparse::linalg::lu::NumericLu;
        let factor_mem = faer::dyn_stack::MemBuffer::new(
            symbolic.factorize_numeric_lu_scratch::<T>(faer::Par::Seq, Default::default()),
        );
        let solve_mem = faer::dyn_stack::MemBuffer::new(
            symbolic.solve_in_place_scratch::<T>(1, faer::Par::Seq),
        );
        LuSolver {
            pattern,
            symbolic,
            numeric: NumericLu::new(),
            factor_mem,
            solve_mem,
            factored: false,
        }
    }

    /// Factorise the matrix with these values (in pattern order).
    pub fn factor(&mut self, values: &[T]) -> crate::Result<()> {
        self.factored = false;
        self.symbolic
            .factorize_numeric_lu(
                &mut self.numeric,
                self.pattern.view(values),
                faer::Par::Seq,
                faer::dyn_stack::MemStack::new(&mut self.factor_mem),
                Default::default(),
            )
            .map_err(|e| crate::CoreError::Singular {
                what: "dynamic stiffness".into(),
                hint: format!("sparse LU failed ({e:?})"),
            })?;
        self.factored = true;
        Ok(())
    }

    /// Solve in place with the last factorisation (one right-hand side).
    pub fn solve(&mut self, rhs: &mut [T]) {
        assert!(self.factored, "LuSolver::solve before factor");
        let n = self.pattern.n();
        faer::sparse::linalg::lu::LuRef::new_unchecked(&self.symbolic, &self.numeric)
            .solve_in_place_with_conj(
                faer::Conj::No,
                faer::MatMut::from_column_major_slice_mut(rhs, n, 1),
                faer::Par::Seq,
                faer::dyn_stack::MemStack::new(&mut self.solve_mem),
            );
    }

    /// The pattern.
    pub fn pattern(&self) -> &Pattern {
        &self.pattern
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pattern_matvec_and_dense() {
        let p = Pattern::new(3, [(0, 1), (1, 0), (2, 1), (1, 2)]);
        let st = Stamp::new(&p, &[0, 1]);
        let mut v = p.zeros();
        st.add(&mut v, &[2.0, -1.0, -1.0, 2.0], 1.0);
        let st2 = Stamp::new(&p, &[1, 2]);
        st2.add(&mut v, &[1.0, -1.0, -1.0, 1.0], 3.0);
        let d = p.to_dense(&v);
        assert_eq!(d[(1, 1)], 5.0);
        assert_eq!(d[(2, 1)], -3.0);
        let mut y = vec![0.0; 3];
        p.mul_add(&v, 1.0, &[1.0, 1.0, 1.0], &mut y);
        // rows sum: [1, 0+... ] = [2-1, -1+5-3, -3+3]
        assert_eq!(y, vec![1.0, 1.0, 0.0]);
        assert_eq!(p.half_bandwidth(), 1);
    }
}
