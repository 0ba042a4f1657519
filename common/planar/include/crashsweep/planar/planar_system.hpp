#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <crashsweep/planar/manoeuvre.hpp>
#include <crashsweep/planar/ride_model.hpp>

namespace crashsweep::planar {

/// The equations of motion of the planar model in absolute coordinates (thesis 5.2): the
/// augmented system of eq. 5-117, [M Cqᵀ; Cq 0] [q̈; λ] = [Qe; Qd], with Baumgarte's Qd
/// (eq. 5-126), solved through the Schur complement Cq M⁻¹ Cqᵀ (M is diagonal) with Eigen's LDLᵀ,
/// no explicit inverse. The motorcycle's reference frame moves with the manoeuvre's
/// acceleration: every body feels -m a, the tyres the road's drive or braking force M_total a, so
/// that coordinates are oscillations about the steady motion. Not thread safe: one system per
/// integration (it keeps its working storage).
class PlanarSystem {
 public:
  PlanarSystem(const RideModel& model, const Manoeuvre& manoeuvre);

  [[nodiscard]] std::size_t coordinates() const { return 3 * model_.bodies.size(); }
  [[nodiscard]] std::size_t constraints() const { return constraint_count_; }
  [[nodiscard]] const RideModel& model() const { return model_; }

  /// Accelerations q̈ (and the multipliers λ) at time t for coordinates q and velocities v.
  void accelerations(double t_s, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                     Eigen::VectorXd& acceleration, Eigen::VectorXd& multipliers) const;

  /// Moves `q` the least distance onto the constraints (Gauss-Newton on C(q) = 0 through the
  /// minimum-norm step), as an assembly does: the tables' positions are rounded to 0.01 mm.
  /// Returns the largest coordinate change. Throws std::runtime_error if it does not converge.
  double assemble(Eigen::VectorXd& q) const;

  /// The constraint violations C(q) (m for positions, rad for angles).
  [[nodiscard]] Eigen::VectorXd constraint_violation(const Eigen::VectorXd& q) const;

  /// Kinetic plus potential energy (gravity, joint springs, tyres), J.
  [[nodiscard]] double energy_j(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const;

  /// The force of joint `joint` on its body j in the global frame, N, from multipliers λ (a
  /// revolute joint's reaction; for a prismatic joint the normal force).
  [[nodiscard]] Eigen::Vector2d joint_reaction_on_j(std::size_t joint,
                                                    const Eigen::VectorXd& multipliers) const;

 private:
  void constraints_and_jacobian(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                Eigen::VectorXd& c, Eigen::MatrixXd& jacobian,
                                Eigen::VectorXd& quadratic) const;
  void applied_forces(double t_s, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                      Eigen::VectorXd& forces) const;

  RideModel model_;
  Manoeuvre manoeuvre_;
  std::size_t constraint_count_ = 0;
  std::vector<std::size_t> constraint_row_;  ///< first row of each joint
  Eigen::VectorXd rest_;        ///< rest angle (revolute) or rest length (prismatic) per joint
  Eigen::VectorXd rest_angle_;  ///< a prismatic joint's fixed relative angle
  Eigen::VectorXd inverse_mass_;

  // working storage of accelerations(), reused call after call (no allocation per step)
  struct Workspace {
    Eigen::VectorXd c;
    Eigen::MatrixXd jacobian;
    Eigen::VectorXd quadratic;
    Eigen::VectorXd forces;
    Eigen::VectorXd qd;
    Eigen::MatrixXd scaled;
    Eigen::MatrixXd schur;
    Eigen::LDLT<Eigen::MatrixXd> ldlt;
  };
  mutable Workspace work_;
};

}  // namespace crashsweep::planar
