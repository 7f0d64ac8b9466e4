imutk_add_test(noise_test SOURCES terms_test.cpp fit_average_test.cpp model_test.cpp fit_test.cpp slope_test.cpp output_test.cpp fit_file_test.cpp curve_noise_test.cpp
               DEPENDS imutk::noise)
# Issue 24: the noise fit file read strictly, on files the commands write (EPFL log, generated logs).
imutk_add_test(noise_fit_file_strict_test SOURCES fit_file_strict_test.cpp DEPENDS imutk::noise)
add_dependencies(noise_fit_file_strict_test allan-variance imu-synth)
imutk_add_test(noise_synthetic_test SOURCES synthetic_test.cpp real_sensor_test.cpp spectrum_test.cpp line_fit_test.cpp DEPENDS imutk::noise imutk::synth imutk::allan)
# Issue 19's coverage study (about a minute in Release; a short variant under the sanitizers).
imutk_add_test(noise_coverage_study_test SOURCES coverage_study_test.cpp DEPENDS imutk::noise imutk::synth imutk::allan)
# Issue 20: the GMWM (wavelet-variance processes, estimator, WVIC selection).
imutk_add_test(noise_gmwm_test SOURCES gmwm_test.cpp DEPENDS imutk::noise imutk::synth imutk::allan)
# Issue 20's GMWM study beside the Allan fit (about 30 s in Release; a short variant under the sanitizers).
imutk_add_test(noise_gmwm_study_test SOURCES gmwm_study_test.cpp DEPENDS imutk::noise imutk::allan)
# Issue 20's coverage study of the GMWM's asymptotic and bootstrap sigmas on short logs (Release; a short variant
# under the sanitizers).
imutk_add_test(noise_gmwm_bootstrap_study_test SOURCES gmwm_bootstrap_study_test.cpp DEPENDS imutk::noise imutk::allan)
# Issue 20's study of the low-pass near and above Nyquist and of flicker in the data (Release; short variants under
# the sanitizers).
imutk_add_test(noise_gmwm_lowpass_study_test SOURCES gmwm_lowpass_study_test.cpp DEPENDS imutk::noise imutk::allan)
imutk_add_test(noise_gmwm_flicker_study_test SOURCES gmwm_flicker_study_test.cpp DEPENDS imutk::noise imutk::allan imutk::synth)
