#include "bounded_solve.hpp"

#include "imutk/core/number_format.hpp"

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

std::vector<RangeLimit> limits_reached(const double* theta, int parameters, const detail::Bounds& bounds) {
  constexpr double tolerance = 1e-3;
  std::vector<RangeLimit> limits(static_cast<std::size_t>(parameters), RangeLimit::none);
  for (std::size_t k = 0; k < limits.size(); ++k) {
    if (theta[k] <= bounds.lower[k] + tolerance)
      limits[k] = RangeLimit::lower;
    else if (theta[k] >= bounds.upper[k] - tolerance)
      limits[k] = RangeLimit::upper;
  }
  return limits;
}

std::vector<std::string> limit_warnings(const NoiseModel& model) {
  std::vector<std::string> out;
  for (const auto& [term, parameters] : model.terms)
    for (std::size_t p = 0; p < parameters.size(); ++p)
      if (parameters[p].limit != RangeLimit::none) {
        const TermInfo& entry = info(term);
        std::string name(entry.name);
        if (entry.parameters.size() > 1) name.append(" ").append(entry.parameters[p].text);
        out.push_back(name + " ended on the " + to_string(parameters[p].limit) + " limit of the fit's range (" +
                      format_number(parameters[p].value, digits::measured) + " " + parameters[p].units +
                      "): the data do not place it inside the range; reported as that limit, without sigma");
      }
  return out;
}

}  // namespace imutk::noise
