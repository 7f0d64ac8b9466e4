imutk_add_module(noise SOURCES terms.cpp model.cpp fit.cpp fit_points.cpp fit_model.cpp bounded_solve.cpp fit_average.cpp allan_minimum.cpp upper_bound.cpp datasheet.cpp slope.cpp units.cpp kalibr.cpp analysis.cpp curve_noise.cpp fit_file.cpp plot.cpp spectrum.cpp spectrum_plot.cpp term_report.cpp gmwm_process.cpp gmwm.cpp gmwm_selection.cpp gmwm_bootstrap.cpp gmwm_trust.cpp gmwm_report.cpp
                 DEPENDS imutk::core imutk::io imutk::allan imutk::figure nlohmann_json::nlohmann_json
                 PRIVATE_DEPENDS Ceres::ceres Eigen3::Eigen Boost::headers yaml-cpp PkgConfig::FFTW3)
