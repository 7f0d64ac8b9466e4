imutk_add_test(allan_test
  SOURCES phase_test.cpp estimators_test.cpp oadev_sweep_test.cpp deviation_test.cpp taus_test.cpp confidence_test.cpp batch_test.cpp
          curve_text_test.cpp curve_file_test.cpp segmented_test.cpp wavelet_variance_test.cpp
  DEPENDS imutk::allan imutk::synth)
# Issue 21's study of the bounds across gaps on flicker FM (about 10 s in Release; a short variant under the
# sanitizers).
imutk_add_test(allan_segmented_coverage_test SOURCES segmented_coverage_test.cpp DEPENDS imutk::allan imutk::synth)
