#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>

#include <crashsweep/planar/planar_system.hpp>

namespace crashsweep::planar {
namespace {

constexpr double kGravity_mps2 = 9.80665;

Eigen::Matrix2d rotation(double angle) {
  Eigen::Matrix2d turn;
  turn << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return turn;
}

// dA/dθ
Eigen::Matrix2d rotation_derivative(double angle) {
  Eigen::Matrix2d turn;
  turn << -std::sin(angle), -std::cos(angle), std::cos(angle), -std::sin(angle);
  return turn;
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

Eigen::Vector2d position(const Eigen::VectorXd& q, std::size_t body) {
  return q.segment<2>(static_cast<Eigen::Index>(3 * body));
}

double angle(const Eigen::VectorXd& q, std::size_t body) {
  return q[static_cast<Eigen::Index>(3 * body + 2)];
}

Eigen::Index column(std::size_t body) { return static_cast<Eigen::Index>(3 * body); }

// a point fixed in a body: where it is and how fast it moves
struct BodyPoint {
  Eigen::Vector2d world;     ///< R + A u
  Eigen::Vector2d rotated;   ///< A u
  Eigen::Vector2d tangent;   ///< A_θ u
  Eigen::Vector2d velocity;  ///< Ṙ + A_θ u θ̇
};

BodyPoint point_of(const Eigen::VectorXd& q, const Eigen::VectorXd& v, std::size_t body,
                   const Eigen::Vector2d& local) {
  const double theta = angle(q, body);
  BodyPoint p;
  p.rotated = rotation(theta) * local;
  p.tangent = rotation_derivative(theta) * local;
  p.world = position(q, body) + p.rotated;
  p.velocity = v.segment<2>(column(body)) + p.tangent * v[column(body) + 2];
  return p;
}

// adds a force (N) applied at a world point to body `body`'s generalized forces
void add_point_force(Eigen::VectorXd& forces, const Eigen::VectorXd& q, std::size_t body,
                     const Eigen::Vector2d& world_point, const Eigen::Vector2d& force) {
  const Eigen::Index c = column(body);
  forces.segment<2>(c) += force;
  forces[c + 2] += cross(world_point - position(q, body), force);
}

}  // namespace

PlanarSystem::PlanarSystem(const RideModel& model, const Manoeuvre& manoeuvre)
    : model_(model), manoeuvre_(manoeuvre) {
  const Eigen::VectorXd q0 = model_.initial_coordinates();
  const Eigen::VectorXd v0 = Eigen::VectorXd::Zero(q0.size());
  rest_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model_.joints.size()));
  rest_angle_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model_.joints.size()));
  for (std::size_t k = 0; k < model_.joints.size(); ++k) {
    const PlanarJoint& joint = model_.joints[k];
    constraint_row_.push_back(constraint_count_);
    constraint_count_ += 2;
    if (joint.type == PlanarJoint::Type::kRevolute) {
      rest_[static_cast<Eigen::Index>(k)] = angle(q0, joint.j) - angle(q0, joint.i);
    } else {
      // the spring's rest length: where point j sits along body i's axis at the start
      const BodyPoint pi = point_of(q0, v0, joint.i, joint.point_i_m);
      const BodyPoint pj = point_of(q0, v0, joint.j, joint.point_j_m);
      const Eigen::Vector2d axis = rotation(angle(q0, joint.i)) * Eigen::Vector2d::UnitX();
      rest_[static_cast<Eigen::Index>(k)] = (pj.world - pi.world).dot(axis);
      rest_angle_[static_cast<Eigen::Index>(k)] = angle(q0, joint.i) - angle(q0, joint.j);
    }
  }
  inverse_mass_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(coordinates()));
  for (std::size_t b = 0; b < model_.bodies.size(); ++b) {
    inverse_mass_[column(b)] = 1.0 / model_.bodies[b].mass_kg;
    inverse_mass_[column(b) + 1] = 1.0 / model_.bodies[b].mass_kg;
    inverse_mass_[column(b) + 2] = 1.0 / model_.bodies[b].inertia_kgm2;
  }
}

void PlanarSystem::constraints_and_jacobian(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                            Eigen::VectorXd& c, Eigen::MatrixXd& jacobian,
                                            Eigen::VectorXd& quadratic) const {
  const auto rows = static_cast<Eigen::Index>(constraint_count_);
  c.setZero(rows);
  jacobian.setZero(rows, static_cast<Eigen::Index>(coordinates()));
  quadratic.setZero(rows);
  for (std::size_t k = 0; k < model_.joints.size(); ++k) {
    const PlanarJoint& joint = model_.joints[k];
    const auto row = static_cast<Eigen::Index>(constraint_row_[k]);
    const BodyPoint pi = point_of(q, v, joint.i, joint.point_i_m);
    const BodyPoint pj = point_of(q, v, joint.j, joint.point_j_m);
    const double wi = v[column(joint.i) + 2];
    const double wj = v[column(joint.j) + 2];
    if (joint.type == PlanarJoint::Type::kRevolute) {
      // eq. 5-122: R_i + A_i u_i - R_j - A_j u_j = 0
      c.segment<2>(row) = pi.world - pj.world;
      jacobian.block<2, 2>(row, column(joint.i)) = Eigen::Matrix2d::Identity();
      jacobian.block<2, 1>(row, column(joint.i) + 2) = pi.tangent;
      jacobian.block<2, 2>(row, column(joint.j)) = -Eigen::Matrix2d::Identity();
      jacobian.block<2, 1>(row, column(joint.j) + 2) = -pj.tangent;
      // -(Cq q̇)_q q̇: A u θ̇² terms (A_θθ = -A)
      quadratic.segment<2>(row) = pi.rotated * wi * wi - pj.rotated * wj * wj;
      continue;
    }
    // prismatic (eq. 5-124/5-125): no relative turn, and point j on body i's axis through
    // point i: θ_i - θ_j - c0 = 0, (p_j - p_i) × a = 0 with a = A_i e_x
    const double theta_i = angle(q, joint.i);
    c[row] = theta_i - angle(q, joint.j) - rest_angle_[static_cast<Eigen::Index>(k)];
    jacobian(row, column(joint.i) + 2) = 1.0;
    jacobian(row, column(joint.j) + 2) = -1.0;
    const Eigen::Vector2d a = rotation(theta_i) * Eigen::Vector2d::UnitX();
    const Eigen::Vector2d a_theta = rotation_derivative(theta_i) * Eigen::Vector2d::UnitX();
    const Eigen::Vector2d d = pj.world - pi.world;
    const Eigen::Vector2d d_dot = pj.velocity - pi.velocity;
    const Eigen::Vector2d a_dot = a_theta * wi;
    c[row + 1] = cross(d, a);
    // ∂(d × a)/∂d = (a_y, -a_x)
    const Eigen::Vector2d by_d(a.y(), -a.x());
    jacobian.block<1, 2>(row + 1, column(joint.j)) = by_d.transpose();
    jacobian(row + 1, column(joint.j) + 2) = cross(pj.tangent, a);
    jacobian.block<1, 2>(row + 1, column(joint.i)) = -by_d.transpose();
    jacobian(row + 1, column(joint.i) + 2) = -cross(pi.tangent, a) + cross(d, a_theta);
    // the velocity-squared part of the second derivative, negated
    const Eigen::Vector2d d_quadratic = -pj.rotated * wj * wj + pi.rotated * wi * wi;
    const Eigen::Vector2d a_quadratic = -a * wi * wi;
    quadratic[row + 1] =
        -(cross(d_quadratic, a) + 2.0 * cross(d_dot, a_dot) + cross(d, a_quadratic));
  }
}

void PlanarSystem::applied_forces(double t_s, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                  Eigen::VectorXd& forces) const {
  forces.setZero(static_cast<Eigen::Index>(coordinates()));
  const ManoeuvrePhase input = manoeuvre_.at(t_s);
  // gravity, and the reference frame's acceleration felt by every body
  for (std::size_t b = 0; b < model_.bodies.size(); ++b) {
    forces[column(b)] -= model_.bodies[b].mass_kg * input.acceleration_mps2;
    forces[column(b) + 1] -= model_.bodies[b].mass_kg * kGravity_mps2;
  }
  // the joints' springs and dampers
  for (std::size_t k = 0; k < model_.joints.size(); ++k) {
    const PlanarJoint& joint = model_.joints[k];
    const double rest = rest_[static_cast<Eigen::Index>(k)];
    if (joint.type == PlanarJoint::Type::kRevolute) {
      // eq. 5-127 with a restoring damper: on j, -K (Δθ - Δθ0) - B Δθ̇; on i the opposite
      const double relative = angle(q, joint.j) - angle(q, joint.i);
      const double rate = v[column(joint.j) + 2] - v[column(joint.i) + 2];
      const double moment = -joint.stiffness * (relative - rest) - joint.damping * rate;
      forces[column(joint.j) + 2] += moment;
      forces[column(joint.i) + 2] -= moment;
      continue;
    }
    // the suspension spring along the slider: on j at its point, the opposite on i there
    const BodyPoint pi = point_of(q, v, joint.i, joint.point_i_m);
    const BodyPoint pj = point_of(q, v, joint.j, joint.point_j_m);
    const Eigen::Vector2d axis = rotation(angle(q, joint.i)) * Eigen::Vector2d::UnitX();
    const double extension = (pj.world - pi.world).dot(axis) - rest;
    // the rate along the axis of point j against body i's material point under it
    const Eigen::Vector2d under_j_velocity =
        v.segment<2>(column(joint.i)) +
        v[column(joint.i) + 2] * Eigen::Vector2d(-(pj.world - position(q, joint.i)).y(),
                                                 (pj.world - position(q, joint.i)).x());
    const double rate = (pj.velocity - under_j_velocity).dot(axis);
    const double force = -joint.stiffness * extension - joint.damping * rate;
    add_point_force(forces, q, joint.j, pj.world, force * axis);
    add_point_force(forces, q, joint.i, pj.world, -force * axis);
  }
  // tyres: vertical spring-dampers on the road, and the road's drive or braking force
  const double total_force = model_.total_mass_kg() * input.acceleration_mps2;
  for (std::size_t k = 0; k < model_.tyres.size(); ++k) {
    const PlanarTyre& tyre = model_.tyres[k];
    const double height = q[column(tyre.wheel) + 1];
    const double compression = tyre.radius_m - height;
    if (compression > 0.0) {
      const double push =
          tyre.stiffness_n_per_m * compression - tyre.damping_ns_per_m * v[column(tyre.wheel) + 1];
      forces[column(tyre.wheel) + 1] += std::max(0.0, push);
    }
    // traction on the rear tyre (the first), braking split by the front share (front: second)
    double share = 0.0;
    if (input.acceleration_mps2 > 0.0) {
      share = k == 0 ? 1.0 : 0.0;
    } else if (input.acceleration_mps2 < 0.0) {
      share = k == 0 ? 1.0 - input.front_share : input.front_share;
    }
    const double longitudinal = share * total_force;
    forces[column(tyre.wheel)] += longitudinal;
    // applied at the contact patch: its moment about the axle goes to the carrier
    forces[column(tyre.carrier) + 2] += tyre.radius_m * longitudinal;
  }
}

void PlanarSystem::accelerations(double t_s, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                 Eigen::VectorXd& acceleration,
                                 Eigen::VectorXd& multipliers) const {
  Workspace& w = work_;
  constraints_and_jacobian(q, v, w.c, w.jacobian, w.quadratic);
  applied_forces(t_s, q, v, w.forces);
  // Baumgarte (eq. 5-126): Qd = -(Cq q̇)_q q̇ - 2 α Cq q̇ - β² C
  const double alpha = model_.baumgarte_alpha;
  const double beta = model_.baumgarte_beta;
  w.qd.noalias() = w.quadratic - 2.0 * alpha * (w.jacobian * v) - beta * beta * w.c;
  // Schur complement: (Cq M⁻¹ Cqᵀ) λ = Cq M⁻¹ Qe - Qd, then M q̈ = Qe - Cqᵀ λ
  w.scaled.noalias() = w.jacobian * inverse_mass_.asDiagonal();
  // each row touches two bodies: only rows sharing a body couple (the product is sparse)
  const auto rows = static_cast<Eigen::Index>(constraint_count_);
  w.schur.setZero(rows, rows);
  for (Eigen::Index r = 0; r < rows; ++r) {
    const PlanarJoint& a = model_.joints[static_cast<std::size_t>(r / 2)];
    for (Eigen::Index k = 0; k <= r; ++k) {
      const PlanarJoint& b = model_.joints[static_cast<std::size_t>(k / 2)];
      double sum = 0.0;
      for (const std::size_t body : {a.i, a.j}) {
        if (body != b.i && body != b.j) continue;
        sum += w.scaled.block<1, 3>(r, column(body)).dot(w.jacobian.block<1, 3>(k, column(body)));
      }
      w.schur(r, k) = sum;
      w.schur(k, r) = sum;
    }
  }
  w.ldlt.compute(w.schur);
  w.qd = w.scaled * w.forces - w.qd;
  multipliers = w.ldlt.solve(w.qd);
  acceleration = inverse_mass_.cwiseProduct(w.forces - w.jacobian.transpose() * multipliers);
}

double PlanarSystem::assemble(Eigen::VectorXd& q) const {
  const Eigen::VectorXd start = q;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
  for (int iteration = 0; iteration < 20; ++iteration) {
    Eigen::VectorXd c;
    Eigen::MatrixXd jacobian;
    Eigen::VectorXd quadratic;
    constraints_and_jacobian(q, zero, c, jacobian, quadratic);
    if (c.lpNorm<Eigen::Infinity>() < 1e-13) return (q - start).lpNorm<Eigen::Infinity>();
    // the minimum-norm step: Jᵀ (J Jᵀ)⁻¹ C
    q -= jacobian.transpose() * (jacobian * jacobian.transpose()).ldlt().solve(c);
  }
  throw std::runtime_error("the planar model's joints cannot be closed from its coordinates");
}

Eigen::VectorXd PlanarSystem::constraint_violation(const Eigen::VectorXd& q) const {
  Eigen::VectorXd c;
  Eigen::MatrixXd jacobian;
  Eigen::VectorXd quadratic;
  constraints_and_jacobian(q, Eigen::VectorXd::Zero(q.size()), c, jacobian, quadratic);
  return c;
}

double PlanarSystem::energy_j(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
  double energy = 0.0;
  for (std::size_t b = 0; b < model_.bodies.size(); ++b) {
    const PlanarBody& body = model_.bodies[b];
    energy += 0.5 * body.mass_kg * v.segment<2>(column(b)).squaredNorm() +
              0.5 * body.inertia_kgm2 * v[column(b) + 2] * v[column(b) + 2] +
              body.mass_kg * kGravity_mps2 * q[column(b) + 1];
  }
  for (std::size_t k = 0; k < model_.joints.size(); ++k) {
    const PlanarJoint& joint = model_.joints[k];
    const double rest = rest_[static_cast<Eigen::Index>(k)];
    double stretch = 0.0;
    if (joint.type == PlanarJoint::Type::kRevolute) {
      stretch = angle(q, joint.j) - angle(q, joint.i) - rest;
    } else {
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(v.size());
      const BodyPoint pi = point_of(q, zero, joint.i, joint.point_i_m);
      const BodyPoint pj = point_of(q, zero, joint.j, joint.point_j_m);
      const Eigen::Vector2d axis = rotation(angle(q, joint.i)) * Eigen::Vector2d::UnitX();
      stretch = (pj.world - pi.world).dot(axis) - rest;
    }
    energy += 0.5 * joint.stiffness * stretch * stretch;
  }
  for (const PlanarTyre& tyre : model_.tyres) {
    const double compression = tyre.radius_m - q[column(tyre.wheel) + 1];
    if (compression > 0.0) energy += 0.5 * tyre.stiffness_n_per_m * compression * compression;
  }
  return energy;
}

Eigen::Vector2d PlanarSystem::joint_reaction_on_j(std::size_t joint,
                                                  const Eigen::VectorXd& multipliers) const {
  // the constraint force on body j is -Cq_jᵀ λ; for a revolute joint Cq_j = [-I, ...]
  const auto row = static_cast<Eigen::Index>(constraint_row_.at(joint));
  if (model_.joints[joint].type == PlanarJoint::Type::kRevolute) return multipliers.segment<2>(row);
  return {multipliers[row + 1], 0.0};
}

}  // namespace crashsweep::planar
