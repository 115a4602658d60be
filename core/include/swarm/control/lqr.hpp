// Continuous-time LQR: the algebraic Riccati equation A'S + SA - SBR^-1B'S + Q = 0 (thesis eq.
// 3.14) solved through the matrix sign function of its Hamiltonian, and K = R^-1 B' S.
#pragma once

#include <string>

#include <Eigen/Core>

namespace swarm::control {

struct LqrResult {
  Eigen::MatrixXd K;  ///< optimal gain: u = -K x
  Eigen::MatrixXd S;  ///< stabilising solution of the Riccati equation
  bool ok = false;
  double residual = 0.0;  ///< max abs entry of the Riccati residual
  std::string message;
};

/// Solves the continuous algebraic Riccati equation for the stabilising S.
/// Needs (A, B) stabilisable, (A, Q) detectable without unobservable modes on the imaginary
/// axis, Q symmetric positive semi-definite, R symmetric positive definite.
LqrResult LinearQuadraticRegulator(const Eigen::MatrixXd& A,
                                   const Eigen::MatrixXd& B,
                                   const Eigen::MatrixXd& Q,
                                   const Eigen::MatrixXd& R);

/// Largest real part of the eigenvalues of M (negative: Hurwitz).
double SpectralAbscissa(const Eigen::MatrixXd& M);

}  // namespace swarm::control
