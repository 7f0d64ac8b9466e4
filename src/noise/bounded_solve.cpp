#include "bounded_solve.hpp"

namespace imutk::noise {

void solve_bounded(ceres::Problem& problem, double* theta, int parameters, const detail::Bounds& bounds,
                   int max_iterations, ceres::Solver::Summary& summary) {
  for (int k = 0; k < parameters; ++k) {
    problem.SetParameterLowerBound(theta, k, bounds.lower[static_cast<std::size_t>(k)]);
    problem.SetParameterUpperBound(theta, k, bounds.upper[static_cast<std::size_t>(k)]);
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = max_iterations;
  options.function_tolerance = 1e-12;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-12;
  options.logging_type = ceres::SILENT;
  options.num_threads = 1;
  ceres::Solve(options, &problem, &summary);
}

}  // namespace imutk::noise
