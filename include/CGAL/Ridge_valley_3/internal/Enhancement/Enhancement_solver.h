// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_ENHANCEMENT_SOLVER_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_ENHANCEMENT_SOLVER_H

// Sparse linear least squares through a model of SparseLinearAlgebraWithFactorTraits_d: rows
// sqrt(w) (a . u - b) are accumulated into the normal equations (A^T W A) u = A^T W b, which are
// symmetric positive definite as soon as every unknown has a position (or regularisation) row,
// and solved by the traits' linear_solver(). Only their lower triangle is accumulated.

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Eigen_sparse_matrix.h>

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/// true for the solvers that read the lower triangle of the matrix only (Eigen's Cholesky
/// factorisations with `Eigen::Lower`, the package's default): the system is then handed over as
/// that triangle, in compressed columns, with no list of triplets in between
template <typename SolverTraits>
struct Enh_reads_lower_triangle : std::false_type {};
template <typename Matrix, typename Ordering>
struct Enh_reads_lower_triangle<CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Matrix, Eigen::Lower, Ordering> > >
  : std::is_same<Matrix, CGAL::Eigen_sparse_matrix<double>::EigenType> {};
template <typename Matrix, typename Ordering>
struct Enh_reads_lower_triangle<CGAL::Eigen_solver_traits<Eigen::SimplicialLLT<Matrix, Eigen::Lower, Ordering> > >
  : std::is_same<Matrix, CGAL::Eigen_sparse_matrix<double>::EigenType> {};

class Enh_least_squares
{
  typedef std::pair<std::uint32_t, double> Entry;  // (row, value)
  std::size_t m_n = 0;
  // per column c: the entries (l, value) with l >= c (the lower triangle; the matrix is symmetric),
  // merged whenever the column's array is full, so that it holds about one entry per distinct l
  std::vector<std::vector<Entry> > m_columns;
  std::vector<double> m_rhs;
  std::size_t m_row_count = 0;

  /// sums the entries of each row of one column, in the order they came
  static void merge(std::vector<Entry>& r)
  {
    std::stable_sort(r.begin(), r.end(), [](const Entry& p, const Entry& q) { return p.first < q.first; });
    std::size_t out = 0;
    for (std::size_t k = 0; k < r.size();) {
      Entry e = r[k++];
      while (k < r.size() && r[k].first == e.first) e.second += r[k++].second;
      r[out++] = e;
    }
    r.resize(out);
  }

  void add(std::size_t c, std::size_t l, double v)
  {
    std::vector<Entry>& r = m_columns[c];
    if (r.size() == r.capacity() && r.size() >= 8) {
      merge(r);
      if (4 * r.size() > 3 * r.capacity()) r.reserve(2 * r.capacity());  // mostly distinct: grow
    }
    r.emplace_back(std::uint32_t(l), v);
  }

public:
  explicit Enh_least_squares(std::size_t n) : m_n(n), m_columns(n), m_rhs(n, 0.)
  {
    if (n > (std::numeric_limits<std::uint32_t>::max)())
      throw std::length_error("enhance_features(): more than 2^32 unknowns");
  }

  std::size_t size() const { return m_n; }
  std::size_t row_count() const { return m_row_count; }

  /// adds the row w (sum_k a_k u_{c_k} - b)^2; `count` entries
  void add_row(const std::size_t* cols, const double* a, std::size_t count, double b, double w)
  {
    ++m_row_count;
    for (std::size_t k = 0; k < count; ++k) {
      m_rhs[cols[k]] += w * a[k] * b;
      for (std::size_t l = 0; l < count; ++l)
        if (cols[l] >= cols[k]) add(cols[k], cols[l], w * a[k] * a[l]);
    }
  }

  /// solves; `x` receives the solution. Returns false when the solver fails or the result is not finite.
  /// The accumulated entries are freed as the matrix is built.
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
    if constexpr (Enh_reads_lower_triangle<SolverTraits>::value) {
      typename CGAL::Eigen_sparse_matrix<double>::EigenType& M = A.eigen_object();
      Eigen::VectorXi sizes(Eigen::Index(m_n), 1);
      for (std::size_t c = 0; c < m_n; ++c) {
        merge(m_columns[c]);
        sizes[Eigen::Index(c)] = int(m_columns[c].size());
      }
      M.reserve(sizes);
      for (std::size_t c = 0; c < m_n; ++c) {
        for (const Entry& e : m_columns[c]) M.insert(Eigen::Index(e.first), Eigen::Index(c)) = e.second;
        std::vector<Entry>().swap(m_columns[c]);
      }
      M.makeCompressed();
    } else {
      for (std::size_t c = 0; c < m_n; ++c) {
        merge(m_columns[c]);
        for (const Entry& e : m_columns[c]) {
          A.set_coef(e.first, c, NT(e.second), true);
          if (e.first != c) A.set_coef(c, e.first, NT(e.second), true);
        }
        std::vector<Entry>().swap(m_columns[c]);
      }
    }
    std::vector<std::vector<Entry> >().swap(m_columns);
    for (std::size_t i = 0; i < m_n; ++i) B[i] = NT(m_rhs[i]);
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
