// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RIDGE_VALLEY_3_INTERNAL_HEIGHT_QUADRIC_H
#define CGAL_RIDGE_VALLEY_3_INTERNAL_HEIGHT_QUADRIC_H

#include <Eigen/Dense>

namespace CGAL {
namespace Ridge_valley_3 {
namespace internal {

/*
  The least-squares height quadric
    z = c0 x^2 + c1 y^2 + c2 xy + c3 x + c4 y + c5
  over tangent coordinates (x, y): the local surface of the noise estimate, the smoothing and the
  settling of noisy clouds (Detection_smoothing.h), the layer of the stray-point test
  (Stray_points.h) and the EPD fits (Epd_fit.h). The callers choose the frame, the unit of length,
  the weights and what the coefficients mean to them; this header gives them the monomials in one
  order, the weighted normal equations and one rule that decides whether a fit can be trusted.
*/
typedef Eigen::Matrix<double, 6, 1> Height_quadric_monomials;
typedef Eigen::Matrix<double, 6, 6> Height_quadric_matrix;

/// x^2, y^2, xy, x, y, 1: coefficient k of every height quadric multiplies monomial k
inline Height_quadric_monomials height_quadric_monomials(double x, double y)
{
  Height_quadric_monomials m;
  m << x * x, y * y, x * y, x, y, 1.;
  return m;
}

/// the quadric of coefficients `c` at (x, y)
inline double height_quadric_value(const Eigen::Matrix<double, 6, 1>& c, double x, double y)
{
  return height_quadric_monomials(x, y).dot(c);
}

/*
  The largest ratio sigma_max / sigma_min of the (weighted) design matrix A for which a fit is
  solved. Solving the normal equations costs up to cond(A^T W A) eps = cond(W^1/2 A)^2 eps of
  relative precision: at this bound 1e12 x 1.1e-16, about 1e-4, so the coefficients and their
  standard errors still agree with those of an SVD of A to about four digits. One bound for every
  fit: they all take their coordinates in a unit of the neighbourhood's size (rho, or its extent),
  so that the bound judges how the points spread over the tangent plane, not the unit of the input.
*/
constexpr double height_quadric_max_condition = 1e6;

/*
  The inverse of the symmetric normal matrix A^T W A when its condition number is below
  `max_condition`^2 (`max_condition`: that of the design matrix). Fast path: a Cholesky
  factorization and the bound cond <= trace(A^T W A) ||(A^T W A)^-1||_F, which overestimates by at
  most 6 sqrt(6) and so decides almost every fit; only when it cannot, an eigen-decomposition gives
  the exact condition number (the decomposition took 8 % of a detection run when it served every fit).
*/
inline bool invert_well_conditioned(const Height_quadric_matrix& normal, double max_condition,
                                    Height_quadric_matrix& inverse)
{
  const double max_normal_condition = max_condition * max_condition;
  const Eigen::LLT<Height_quadric_matrix> llt(normal);
  if (llt.info() == Eigen::Success) {
    inverse = llt.solve(Height_quadric_matrix::Identity());
    const double bound = normal.trace() * inverse.norm();
    if (inverse.allFinite() && bound < max_normal_condition) return true;
  }
  const Eigen::SelfAdjointEigenSolver<Height_quadric_matrix> eig(normal);
  if (eig.info() != Eigen::Success) return false;
  const Eigen::Matrix<double, 6, 1>& ev = eig.eigenvalues();  // increasing
  if (!(ev(0) > 0.) || !(ev(5) < max_normal_condition * ev(0))) return false;
  inverse = eig.eigenvectors() * ev.cwiseInverse().asDiagonal() * eig.eigenvectors().transpose();
  return true;
}

/*
  The weighted normal equations A^T W A c = A^T W b of a height quadric, with `Columns`
  right-hand sides that share the design matrix (the EPD fits the neighbours' curvature and their
  height with one solve). The samples are added one by one, so no n x 6 design matrix is needed;
  only the upper triangle of the symmetric A^T W A is accumulated.
*/
template <int Columns = 1>
class Height_quadric_system
{
public:
  typedef Eigen::Matrix<double, 1, Columns> Values;
  typedef Eigen::Matrix<double, 6, Columns> Coefficients;

  Height_quadric_system() : upper_(Height_quadric_matrix::Zero()), rhs_(Coefficients::Zero()) {}

  /// a sample of monomials `m` (height_quadric_monomials()) and values `b`, of weight `weight`
  void add(const Height_quadric_monomials& m, const Values& b, double weight = 1.)
  {
    for (int c = 0; c < 6; ++c) {
      const double wm = weight * m(c);
      for (int e = c; e < 6; ++e) upper_(c, e) += wm * m(e);
      rhs_.row(c) += wm * b;
    }
  }

  /// a sample of height `z` at (x, y), of weight `weight` (one right-hand side)
  void add(double x, double y, double z, double weight = 1.)
  {
    static_assert(Columns == 1, "one value per sample needs one right-hand side");
    add(height_quadric_monomials(x, y), Values::Constant(z), weight);
  }

  /// A^T W A, both triangles
  Height_quadric_matrix normal_matrix() const
  {
    Height_quadric_matrix normal = upper_;
    for (int c = 0; c < 6; ++c)
      for (int e = c + 1; e < 6; ++e) normal(e, c) = upper_(c, e);
    return normal;
  }

  /*
    The coefficients, when the system is well-conditioned (invert_well_conditioned()) and they are
    finite; `inverse`, if given, receives (A^T W A)^-1, whose diagonal gives the callers their
    standard errors. Returns false otherwise (too few or too degenerate samples).
  */
  bool solve(Coefficients& coefficients, Height_quadric_matrix* inverse = nullptr,
             double max_condition = height_quadric_max_condition) const
  {
    Height_quadric_matrix inv;
    if (!invert_well_conditioned(normal_matrix(), max_condition, inv)) return false;
    coefficients = inv * rhs_;
    if (!coefficients.allFinite()) return false;
    if (inverse) *inverse = inv;
    return true;
  }

private:
  Height_quadric_matrix upper_;  // the upper triangle of A^T W A
  Coefficients rhs_;             // A^T W b
};

} // namespace internal
} // namespace Ridge_valley_3
} // namespace CGAL

#endif // CGAL_RIDGE_VALLEY_3_INTERNAL_HEIGHT_QUADRIC_H
