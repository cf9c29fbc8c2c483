/*
 * linalg.h — the few small dense operations the core needs beyond the 3-vectors of
 * shipsim/vector3.h: 6x6 products and LU. Internal to server/core; row-major, no allocation.
 */
#ifndef SHIPSIM_CORE_LINALG_H
#define SHIPSIM_CORE_LINALG_H

/* out = M x for a row-major 6x6 M */
static inline void shipsim__mat6_vec(const double m[36], const double x[6], double out[6])
{
  for (int i = 0; i < 6; i++) {
    double s = 0.0;
    for (int j = 0; j < 6; j++)
      s += m[6 * i + j] * x[j];
    out[i] = s;
  }
}

/*
 * LU factorisation with partial pivoting of a row-major n x n matrix in place.
 * Returns 0, or -1 if the matrix is singular to working precision.
 */
int shipsim__lu_factor(double *a, int n, int *pivots);
/* Solve A x = b in place (b becomes x) with the factors from shipsim__lu_factor. */
void shipsim__lu_solve(const double *lu, int n, const int *pivots, double *b);

#endif
