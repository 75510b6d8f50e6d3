// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_ENHANCEMENT_SOLVER_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_ENHANCEMENT_SOLVER_H

// Sparse linear least squares through a model of SparseLinearAlgebraWithFactorTraits_d: rows
// sqrt(w) (a . u - b) are accumulated into the normal equations (A^T W A) u = A^T W b, which are
// symmetric positive definite as soon as every unknown has a position (or regularisation) row,
// and solved by the traits' linear_solver().

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

class Enh_least_squares
{
  std::size_t m_n = 0;
  std::vector<std::vector<std::pair<std::size_t, double> > > m_rows;  // per column: (column, value), unmerged
  std::vector<double> m_rhs;
  std::size_t m_row_count = 0;

public:
  explicit Enh_least_squares(std::size_t n) : m_n(n), m_rows(n), m_rhs(n, 0.) {}

  std::size_t size() const { return m_n; }
  std::size_t row_count() const { return m_row_count; }

  /// adds the row w (sum_k a_k u_{c_k} - b)^2; `count` entries
  void add_row(const std::size_t* cols, const double* a, std::size_t count, double b, double w)
  {
    ++m_row_count;
    for (std::size_t k = 0; k < count; ++k) {
      m_rhs[cols[k]] += w * a[k] * b;
      for (std::size_t l = 0; l < count; ++l)
        m_rows[cols[k]].push_back(std::make_pair(cols[l], w * a[k] * a[l]));
    }
  }

  /// solves; `x` receives the solution. Returns false when the solver fails or the result is not finite.
  template <typename SolverTraits>
  bool solve(SolverTraits& solver, std::vector<double>& x)
  {
    typedef typename SolverTraits::Matrix Matrix;
    typedef typename SolverTraits::Vector Vector;
    typedef typename SolverTraits::NT NT;
    x.assign(m_n, 0.);
    if (m_n == 0) return true;
    Matrix A(m_n);
    Vector B(m_n), X(m_n);
    for (std::size_t i = 0; i < m_n; ++i) {
      std::vector<std::pair<std::size_t, double> >& r = m_rows[i];
      std::sort(r.begin(), r.end(),
                [](const std::pair<std::size_t, double>& p, const std::pair<std::size_t, double>& q) {
                  return p.first < q.first;
                });
      for (std::size_t k = 0; k < r.size();) {
        std::size_t l = k;
        double v = 0.;
        while (l < r.size() && r[l].first == r[k].first) v += r[l++].second;
        A.set_coef(i, r[k].first, NT(v), true);
        k = l;
      }
      std::vector<std::pair<std::size_t, double> >().swap(r);  // free as we go
      B[i] = NT(m_rhs[i]);
    }
    NT D = NT(1);
    if (!solver.linear_solver(A, B, X, D)) return false;
    if (!(std::abs(double(D)) > 0.)) return false;
    for (std::size_t i = 0; i < m_n; ++i) {
      x[i] = double(X[i]) / double(D);
      if (!std::isfinite(x[i])) return false;
    }
    return true;
  }
};

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_ENHANCEMENT_SOLVER_H
