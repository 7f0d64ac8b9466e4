imutk_add_module(allan
  SOURCES phase.cpp estimators.cpp oadev_sweep.cpp deviation.cpp taus.cpp confidence.cpp noise_id.cpp batch.cpp curve_text.cpp curve_file.cpp segmented.cpp wavelet_variance.cpp
  DEPENDS imutk::core imutk::io
  PRIVATE_DEPENDS Boost::headers)
# Lets the marked reduction loops be vectorised (reordered sums); no other fast-math licence.
target_compile_options(imutk_allan PRIVATE -fopenmp-simd)
