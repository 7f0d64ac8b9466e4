imutk_add_module(sim
  SOURCES recording_gyro_noise.cpp plant_parameters.cpp plant.cpp drive_response.cpp integrator.cpp sensors.cpp lever_arm.cpp lqr.cpp controller.cpp loop_analysis.cpp
          closed_loop.cpp monte_carlo.cpp prediction_report.cpp controller_choice.cpp balance_recommendation.cpp balance_score.cpp
          vibration_field.cpp placement_map.cpp gyro_noise_choice.cpp placement_positions.cpp
  DEPENDS imutk::core imutk::noise imutk::kalman imutk::stats imutk::figure Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE_DEPENDS SUNDIALS::cvode_static Boost::headers)
