imutk_add_module(stats
  SOURCES manifest.cpp placement_set.cpp descriptive.cpp drift.cpp recording_stats.cpp pooled.cpp bootstrap.cpp
          anova.cpp welch.cpp holm.cpp published.cpp group_stats.cpp placement.cpp demo_set.cpp quality.cpp
          recommendation.cpp placement_results_file.cpp
  DEPENDS imutk::core imutk::io imutk::allan imutk::synth
  PRIVATE_DEPENDS Boost::headers)
