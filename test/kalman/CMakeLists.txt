imutk_add_test(kalman_test
  SOURCES angle_filter_test.cpp steady_state_test.cpp tuning_test.cpp consistency_test.cpp search_test.cpp
          tuning_io_test.cpp replay_figure_test.cpp placement_tuning_test.cpp
  DEPENDS imutk::kalman imutk::noise)
imutk_add_test(kalman_pipeline_test SOURCES pipeline_test.cpp DEPENDS imutk::kalman imutk::synth imutk::allan imutk::noise)
