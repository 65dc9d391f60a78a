//! Building blocks that know nothing of bearings: banded LU with partial pivoting, the
//! bordered (Schur-complement) block solve, and Newton's method.
