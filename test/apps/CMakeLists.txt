imutk_add_test(qr_tune_test SOURCES qr_tune_test.cpp DEPENDS imutk::core nlohmann_json::nlohmann_json)
add_dependencies(qr_tune_test qr-tune imu-synth allan-variance placement-compare)
imutk_add_test(placement_compare_test SOURCES placement_compare_test.cpp DEPENDS imutk::core nlohmann_json::nlohmann_json)
add_dependencies(placement_compare_test placement-compare)
imutk_add_test(allan_variance_test SOURCES allan_variance_test.cpp DEPENDS imutk::core nlohmann_json::nlohmann_json)
add_dependencies(allan_variance_test allan-variance imu-synth)
imutk_add_test(imu_synth_test SOURCES imu_synth_test.cpp DEPENDS imutk::synth imutk::io)
add_dependencies(imu_synth_test imu-synth)
imutk_add_test(balance_sim_test SOURCES balance_sim_test.cpp DEPENDS imutk::core nlohmann_json::nlohmann_json)
add_dependencies(balance_sim_test balance-sim)
imutk_add_test(allan_variance_fit_test SOURCES allan_variance_fit_test.cpp DEPENDS imutk::synth imutk::core nlohmann_json::nlohmann_json)
add_dependencies(allan_variance_fit_test allan-variance)
add_dependencies(balance_sim_test placement-compare)
imutk_add_test(real_logs_fit_test SOURCES real_logs_fit_test.cpp DEPENDS imutk::core nlohmann_json::nlohmann_json)
add_dependencies(real_logs_fit_test allan-variance)

# Hostile files and option values against every command (issue 13): time, exit code, standard error, no output on
# failure, no user text in generated headers. Several times slower under the sanitizers, hence a longer limit there.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME hostile.commands
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/test/hostile/hostile_commands.py ${PROJECT_BINARY_DIR}/bin)
set(hostile_timeout 10)
set(hostile_sanitized 0)
if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
  set(hostile_timeout 120)
  set(hostile_sanitized 1)
endif()
set_tests_properties(hostile.commands PROPERTIES LABELS hostile TIMEOUT 1800
                     ENVIRONMENT "IMUTK_HOSTILE_TIMEOUT=${hostile_timeout};IMUTK_HOSTILE_SANITIZED=${hostile_sanitized}")

add_executable(recorded_inputs_test recorded_inputs_test.cpp)
target_link_libraries(recorded_inputs_test PRIVATE imutk::core nlohmann_json::nlohmann_json imutk_test_support
                                                   GTest::gtest_main imutk_warnings)
gtest_discover_tests(recorded_inputs_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "IMUTK_BUILD_DIR=${PROJECT_BINARY_DIR}" FIXTURES_REQUIRED recorded_logs)
add_dependencies(recorded_inputs_test allan-variance qr-tune placement-compare)

# Channel names with YAML line breaks and control characters never reach the Kalibr/VINS yaml or the C header raw
# (issue 21): PyYAML reads exactly the keys written.
add_test(NAME noise.yaml_injection
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/test/apps/yaml_injection_check.py ${PROJECT_BINARY_DIR}/bin)
