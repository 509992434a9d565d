// Gauss-Legendre quadrature on [-1, 1]: the n-point rule integrates polynomials of degree
// 2n - 1 exactly (Abramowitz & Stegun 1964, 25.4.29). Nodes by Newton iteration on P_n.
#pragma once
#include <vector>

namespace femdem {

struct QuadratureRule {
  std::vector<double> points;   // in (-1, 1), ascending
  std::vector<double> weights;  // sum to 2
};

// n >= 1; throws std::invalid_argument otherwise. Nodes accurate to round-off.
QuadratureRule gauss_legendre(int n);

// Gauss-Lobatto (nodal) rule on [-1, 1] with the end points among its nodes, n in {2, 3}:
// trapezoid (+-1, weights 1, 1) and Simpson (-1, 0, 1; weights 1/3, 4/3, 1/3), exact for
// polynomials of degree 2n - 3 (Abramowitz & Stegun 1964, 25.4.32). Throws otherwise.
QuadratureRule gauss_lobatto(int n);

}  // namespace femdem
