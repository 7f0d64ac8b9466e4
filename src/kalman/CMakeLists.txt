imutk_add_module(kalman
  SOURCES angle_filter.cpp matrix_filter.cpp steady_state.cpp units.cpp tilt.cpp tuning.cpp replay.cpp
          consistency.cpp search.cpp tuning_io.cpp replay_figure.cpp log_replay.cpp placement_tuning.cpp
  DEPENDS imutk::core imutk::io imutk::noise imutk::figure Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE_DEPENDS Boost::headers)
