#include <cmath>
#include <memory>
#include <stdexcept>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cvode/cvode.h>
#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <crashsweep/interrupt/case_interrupt.hpp>
#include <crashsweep/planar/planar_system.hpp>
#include <crashsweep/planar/ride_simulation.hpp>

namespace crashsweep::planar {
namespace {

// SUNDIALS objects with their destroy functions, so that every exit frees them
struct ContextDeleter {
  void operator()(SUNContext context) const { SUNContext_Free(&context); }
};
struct VectorDeleter {
  void operator()(N_Vector vector) const { N_VDestroy(vector); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix matrix) const { SUNMatDestroy(matrix); }
};
struct LinearSolverDeleter {
  void operator()(SUNLinearSolver solver) const { SUNLinSolFree(solver); }
};
struct NonlinearSolverDeleter {
  void operator()(SUNNonlinearSolver solver) const { SUNNonlinSolFree(solver); }
};
struct CvodeDeleter {
  void operator()(void* memory) const { CVodeFree(&memory); }
};

void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(fmt::format("CVODE: {} failed (flag {})", what, flag));
}

// CVODE's right-hand side: y = [q; v], ẏ = [v; q̈]
int right_hand_side(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  const auto& system = *static_cast<const PlanarSystem*>(user_data);
  const auto n = static_cast<Eigen::Index>(system.coordinates());
  const Eigen::Map<const Eigen::VectorXd> state(N_VGetArrayPointer(y), 2 * n);
  Eigen::Map<Eigen::VectorXd> rate(N_VGetArrayPointer(ydot), 2 * n);
  Eigen::VectorXd acceleration;
  Eigen::VectorXd multipliers;
  system.accelerations(t, state.head(n), state.tail(n), acceleration, multipliers);
  if (!acceleration.allFinite()) return 1;  // recoverable: CVODE cuts the step
  rate.head(n) = state.tail(n);
  rate.tail(n) = acceleration;
  return 0;
}

}  // namespace

RideResult run_ride(const RideModel& model, const Manoeuvre& manoeuvre,
                    const RideSettings& settings) {
  if (!(settings.relative_tolerance > 0.0 && settings.relative_tolerance < 1.0) ||
      !(settings.absolute_tolerance > 0.0 && settings.absolute_tolerance < 1.0))
    throw std::invalid_argument("CVODE tolerances must be in (0, 1)");
  if (!(settings.max_step_s > 0.0) || !(settings.output_interval_s > 0.0))
    throw std::invalid_argument("max step and output interval must be positive");

  const PlanarSystem system(model, manoeuvre);
  const auto n = static_cast<Eigen::Index>(system.coordinates());

  SUNContext raw_context = nullptr;
  check(SUNContext_Create(nullptr, &raw_context), "SUNContext_Create");
  const std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter> context(raw_context);
  const std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter> y(
      N_VNew_Serial(2 * n, context.get()));
  if (!y) throw std::runtime_error("CVODE: cannot allocate the state");
  Eigen::Map<Eigen::VectorXd> state(N_VGetArrayPointer(y.get()), 2 * n);
  Eigen::VectorXd q0 = model.initial_coordinates();
  const double assembly_m = system.assemble(q0);
  state.head(n) = q0;
  state.tail(n).setZero();

  const bool adams = settings.method == RideSettings::Method::kAdams;
  const std::unique_ptr<void, CvodeDeleter> cvode(
      CVodeCreate(adams ? CV_ADAMS : CV_BDF, context.get()));
  if (!cvode) throw std::runtime_error("CVODE: CVodeCreate failed");
  void* memory = cvode.get();
  check(CVodeInit(memory, right_hand_side, 0.0, y.get()), "CVodeInit");
  check(CVodeSetUserData(memory, const_cast<PlanarSystem*>(&system)), "CVodeSetUserData");
  check(CVodeSStolerances(memory, settings.relative_tolerance, settings.absolute_tolerance),
        "CVodeSStolerances");
  check(CVodeSetMaxStep(memory, settings.max_step_s), "CVodeSetMaxStep");
  check(CVodeSetMaxNumSteps(memory, 1000000), "CVodeSetMaxNumSteps");
  // Adams with functional iteration (no Jacobian, as ode113); BDF with Newton on a dense
  // difference-quotient Jacobian
  std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, NonlinearSolverDeleter> fixed_point;
  std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter> matrix;
  std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverDeleter> linear;
  if (adams) {
    fixed_point.reset(SUNNonlinSol_FixedPoint(y.get(), 0, context.get()));
    check(CVodeSetNonlinearSolver(memory, fixed_point.get()), "CVodeSetNonlinearSolver");
  } else {
    matrix.reset(SUNDenseMatrix(2 * n, 2 * n, context.get()));
    linear.reset(SUNLinSol_Dense(y.get(), matrix.get(), context.get()));
    check(CVodeSetLinearSolver(memory, linear.get(), matrix.get()), "CVodeSetLinearSolver");
  }

  RideResult result;
  result.assembly_correction_m = assembly_m;
  const auto record = [&](double t) {
    RideSample sample;
    sample.time_s = t;
    sample.q = state.head(n);
    sample.v = state.tail(n);
    system.accelerations(t, sample.q, sample.v, sample.a, sample.multipliers);
    // the position rows of the constraints (every revolute pair, the prismatic cross term)
    const Eigen::VectorXd violation = system.constraint_violation(sample.q);
    for (std::size_t k = 0; k < model.joints.size(); ++k) {
      const auto row = static_cast<Eigen::Index>(2 * k);
      const bool revolute = model.joints[k].type == PlanarJoint::Type::kRevolute;
      const double drift =
          revolute ? violation.segment<2>(row).norm() : std::abs(violation[row + 1]);
      result.max_constraint_drift_m = std::max(result.max_constraint_drift_m, drift);
    }
    result.samples.push_back(std::move(sample));
  };
  record(0.0);

  // segments between input changes, each integrated afresh (the inputs jump)
  std::vector<double> boundaries = manoeuvre.switch_times();
  boundaries.push_back(manoeuvre.duration_s);
  double t = 0.0;
  std::size_t next_output = 1;
  for (const double boundary : boundaries) {
    check(CVodeSetStopTime(memory, boundary), "CVodeSetStopTime");
    while (true) {
      const double output = static_cast<double>(next_output) * settings.output_interval_s;
      const double target = std::min(output, boundary);
      if (target <= t) break;
      // a time limit or a stop from outside, between outputs (never inside CVODE's callbacks)
      interrupt::check();
      const int flag = CVode(memory, target, y.get(), &t, CV_NORMAL);
      if (flag < 0) {
        result.status = "failed";
        result.message = fmt::format("CVODE stopped at t = {:.4f} s (flag {})", t, flag);
        break;
      }
      if (std::abs(t - output) < 1e-9) {
        record(output);
        ++next_output;
      }
      if (t >= boundary - 1e-12) break;
    }
    if (result.status != "ok") break;
    if (boundary < manoeuvre.duration_s) check(CVodeReInit(memory, t, y.get()), "CVodeReInit");
  }

  long value = 0;
  CVodeGetNumSteps(memory, &value);
  result.statistics.steps = value;
  CVodeGetNumRhsEvals(memory, &value);
  result.statistics.rhs_evaluations = value;
  CVodeGetNumErrTestFails(memory, &value);
  result.statistics.error_test_failures = value;
  CVodeGetNumNonlinSolvConvFails(memory, &value);
  result.statistics.nonlinear_failures = value;
  result.simulated_s = t;
  return result;
}

}  // namespace crashsweep::planar
