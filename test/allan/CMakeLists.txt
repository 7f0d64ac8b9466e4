imutk_add_test(allan_test
  SOURCES phase_test.cpp estimators_test.cpp deviation_test.cpp taus_test.cpp confidence_test.cpp batch_test.cpp
          curve_text_test.cpp segmented_test.cpp wavelet_variance_test.cpp
  DEPENDS imutk::allan imutk::synth)
