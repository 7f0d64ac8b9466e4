// One closed-loop run: sensor rates that are not whole multiples of the loop rate, and the driver re-enabling
// after an over-current trip, both through the held-on CVODE path.
#include "imutk/sim/closed_loop.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "imutk/core/error.hpp"
#include "imutk/sim/loop_analysis.hpp"
#include "imutk/sim/monte_carlo.hpp"

namespace imutk::sim {
namespace {

TEST(ClosedLoop, SensorRatesThatDoNotDivideTheLoopPeriodExactly) {
  // 1/3000 s steps land a few ulps short of the 1 ms control instants; the interval must still end at CVODE's
  // stop time.
  const Plant plant{PlantParameters{}};
  struct Case {
    double loop_hz, sensor_hz;
  };
  for (const Case c : {Case{1000.0, 3000.0}, Case{1000.0, 1500.0}, Case{50.0, 3000.0}, Case{250.0, 750.0},
                       Case{1000.0, 333.0}}) {
    SCOPED_TRACE(std::to_string(c.loop_hz) + " Hz loop, " + std::to_string(c.sensor_hz) + " Hz sensors");
    const ControllerSpec controller = c.loop_hz >= 250.0 ? lqr_controller(plant, c.loop_hz) : thesis_controller();
    SensorNoise sensors = thesis_table_4_1_scenarios()[4].sensors;
    sensors.rate_hz = c.sensor_hz;
    RunOptions o;
    o.duration = 1.0;
    o.initial_angle = 0.01;
    RunResult r;
    ASSERT_NO_THROW(r = simulate_run(plant, controller, sensors, o));
    EXPECT_GT(r.time_to_fall, 0.5);
    EXPECT_EQ(r.solver.restarts, 1);
  }
}

TEST(ClosedLoop, DriverReEnablesAfterATripThroughARestart) {
  // A PD law that trips the 5 A shutdown, with the bridge re-enabled 20 ms later: opening and closing the bridge
  // changes the winding equation, so each is a CVODE restart; at tight tolerances a held-on path fails there.
  PlantParameters p;
  p.driver.shutdown_recovery = 0.02;
  const Plant plant(p);
  const ControllerSpec pid = tune_pid(plant, 1000.0, kalman::FilterConstants<double>{});
  SolverOptions tight;
  tight.max_steps = 1000000;
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    RunOptions o;
    o.duration = 2.0;
    o.initial_angle = 0.02;
    o.seed = seed;
    o.solver = tight;
    RunResult r;
    ASSERT_NO_THROW(r = simulate_run(plant, pid, thesis_table_4_1_scenarios()[4].sensors, o)) << "seed " << seed;
    EXPECT_TRUE(r.shutdown) << "seed " << seed;
    EXPECT_GE(r.solver.restarts, 3) << "seed " << seed;  // start, trip, re-enable
  }
}


// Findings 4 and 11 of issue 13: --duration 1e300 converted to zero control steps ("100 % success"), and
// --sensor-rate 1e12 ran for ever; both are refused naming the limit.
TEST(ClosedLoop, RunsBeyondTheLimitsAreRefusedNamingThem) {
  const Plant plant{PlantParameters{}};
  const ControllerSpec controller = thesis_controller();
  SensorNoise sensors;
  RunOptions o;
  const auto problem = [&]() -> std::string {
    try {
      (void)simulate_run(plant, controller, sensors, o);
    } catch (const UsageError& error) {
      return error.what();
    }
    return "";
  };
  o.duration = 1e300;
  EXPECT_NE(problem().find("more than the 1e+08 one run simulates"), std::string::npos) << problem();
  o.duration = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(problem().find("run duration must be positive"), std::string::npos) << problem();
  o.duration = 1.0;
  sensors.rate_hz = 1e12;
  EXPECT_NE(problem().find("the sensor rate 1e+12 Hz is outside (0, 100000] Hz"), std::string::npos) << problem();
  sensors.rate_hz = std::numeric_limits<double>::infinity();
  EXPECT_NE(problem().find("the sensor rate inf Hz"), std::string::npos) << problem();
  // The Monte Carlo refuses before starting any run.
  sensors.rate_hz = 1e12;
  MonteCarloOptions mc;
  mc.runs = 1;
  EXPECT_THROW((void)predict_balance(plant, controller, {PlacementScenario{{"A", "", {}}, sensors, {}}}, mc),
               UsageError);
  // So does a request beyond the total budget (here 2^31 runs), naming the limit and the option that lifts it.
  sensors.rate_hz = 1000.0;
  mc.runs = 2147483647;
  try {
    (void)predict_balance(plant, controller, {PlacementScenario{{"A", "", {}}, sensors, {}}}, mc);
    ADD_FAILURE() << "no error";
  } catch (const UsageError& error) {
    EXPECT_NE(std::string(error.what()).find("more than the limit of 2000000000; use fewer runs"), std::string::npos)
        << error.what();
    EXPECT_NE(std::string(error.what()).find("--max-steps"), std::string::npos);
  }
}

}  // namespace
}  // namespace imutk::sim
