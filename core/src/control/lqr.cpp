// CARE by the matrix sign function (Roberts 1971; Newton iteration with determinant scaling).
#include "swarm/control/lqr.hpp"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>

namespace swarm::control {

double SpectralAbscissa(const Eigen::MatrixXd& M) {
  return Eigen::EigenSolver<Eigen::MatrixXd>(M, false).eigenvalues().real().maxCoeff();
}

LqrResult LinearQuadraticRegulator(const Eigen::MatrixXd& A,
                                   const Eigen::MatrixXd& B,
                                   const Eigen::MatrixXd& Q,
                                   const Eigen::MatrixXd& R) {
  LqrResult out;
  const Eigen::Index n = A.rows();
  if (A.cols() != n || B.rows() != n || Q.rows() != n || Q.cols() != n || R.rows() != B.cols() ||
      R.cols() != B.cols()) {
    out.message = "matrix sizes do not agree";
    return out;
  }
  Eigen::LLT<Eigen::MatrixXd> r_llt(R);
  if (r_llt.info() != Eigen::Success) {
    out.message = "R is not positive definite";
    return out;
  }
  const Eigen::MatrixXd G = B * r_llt.solve(B.transpose());
  // Hamiltonian [[A, -G], [-Q, -A']]: its stable invariant subspace spans [I; S].
  Eigen::MatrixXd Z(2 * n, 2 * n);
  Z << A, -G, -Q, -A.transpose();
  const double m = static_cast<double>(2 * n);
  for (int iter = 0; iter < 100; ++iter) {
    Eigen::PartialPivLU<Eigen::MatrixXd> lu(Z);
    const double det = std::abs(lu.determinant());
    if (!(det > 0.0) || !std::isfinite(det)) {
      out.message = "Hamiltonian has eigenvalues on the imaginary axis";
      return out;
    }
    const double c = std::pow(det, -1.0 / m);
    const Eigen::MatrixXd next = 0.5 * (c * Z + lu.inverse() / c);
    const double change = (next - Z).lpNorm<1>() / std::max(1.0, Z.lpNorm<1>());
    Z = next;
    if (change < 1e-13) break;
  }
  // sign(H) = W: [W12; W22 + I] S = -[W11 + I; W21].
  const Eigen::MatrixXd W11 = Z.topLeftCorner(n, n), W12 = Z.topRightCorner(n, n);
  const Eigen::MatrixXd W21 = Z.bottomLeftCorner(n, n), W22 = Z.bottomRightCorner(n, n);
  Eigen::MatrixXd lhs(2 * n, n), rhs(2 * n, n);
  lhs << W12, W22 + Eigen::MatrixXd::Identity(n, n);
  rhs << W11 + Eigen::MatrixXd::Identity(n, n), W21;
  Eigen::MatrixXd S = -lhs.colPivHouseholderQr().solve(rhs);
  S = 0.5 * (S + S.transpose());
  const Eigen::MatrixXd residual = A.transpose() * S + S * A - S * G * S + Q;
  out.residual = residual.cwiseAbs().maxCoeff();
  out.S = S;
  out.K = r_llt.solve(B.transpose() * S);
  const double scale = std::max(1.0, S.cwiseAbs().maxCoeff());
  out.ok = std::isfinite(out.residual) && out.residual <= 1e-8 * scale &&
           SpectralAbscissa(A - B * out.K) < 0.0;
  if (!out.ok)
    out.message = "no stabilising solution (residual " + std::to_string(out.residual) + ")";
  return out;
}

}  // namespace swarm::control
