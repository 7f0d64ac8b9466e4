# Fuzz targets: each is a libFuzzer entry point (LLVMFuzzerTestOneInput) in <name>_fuzz.cpp.
#
#   imutk_add_fuzz_target(NAME SOURCE file.cpp DEPENDS targets... [DICTIONARY file.dict])
#
# always builds replay_<name> (the entry point with replay_main.cpp, any compiler) and registers the ctest
# fuzz.<name>.regressions, which runs it over regressions/<name>/ (inputs the fuzzer found, and the issue's
# reproducers); with -DIMUTK_FUZZ=ON (clang) it also builds the fuzzer fuzz_<name> in bin/fuzz/, run by
# scripts/fuzz.sh with the seeds test/fuzz/make_seeds.sh generates and the dictionary. A new reader gets a target
# with one such call, a <name>_fuzz.cpp, a regressions/<name>/ folder and a seed rule in make_seeds.sh.
function(imutk_add_fuzz_target name)
  cmake_parse_arguments(arg "" "SOURCE;DICTIONARY" "DEPENDS" ${ARGN})
  add_executable(replay_${name} ${arg_SOURCE} replay_main.cpp)
  target_link_libraries(replay_${name} PRIVATE ${arg_DEPENDS} imutk_warnings)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  add_test(NAME fuzz.${name}.regressions COMMAND replay_${name} ${corpus})
  set_tests_properties(fuzz.${name}.regressions PROPERTIES LABELS fuzz TIMEOUT 120)
  if(IMUTK_FUZZ)
    add_executable(fuzz_${name} ${arg_SOURCE})
    target_link_libraries(fuzz_${name} PRIVATE ${arg_DEPENDS} imutk_warnings)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin/fuzz)
    if(arg_DICTIONARY)
      configure_file(${arg_DICTIONARY} ${PROJECT_BINARY_DIR}/bin/fuzz/${name}.dict COPYONLY)
    endif()
  endif()
endfunction()

imutk_add_fuzz_target(text_log SOURCE text_log_fuzz.cpp DEPENDS imutk::io DICTIONARY text_log.dict)
imutk_add_fuzz_target(mat SOURCE mat_fuzz.cpp DEPENDS imutk::io DICTIONARY mat.dict)
imutk_add_fuzz_target(manifest SOURCE manifest_fuzz.cpp DEPENDS imutk::stats DICTIONARY json.dict)
imutk_add_fuzz_target(noise_fit SOURCE noise_fit_fuzz.cpp DEPENDS imutk::noise imutk::sim DICTIONARY json.dict)
imutk_add_fuzz_target(placement_results SOURCE placement_results_fuzz.cpp DEPENDS imutk::report
                      DICTIONARY json.dict)
imutk_add_fuzz_target(plant SOURCE plant_fuzz.cpp DEPENDS imutk::sim DICTIONARY json.dict)
imutk_add_fuzz_target(positions SOURCE positions_fuzz.cpp DEPENDS imutk::sim DICTIONARY json.dict)
imutk_add_fuzz_target(kalman_tuning SOURCE kalman_tuning_fuzz.cpp DEPENDS imutk::kalman imutk::noise DICTIONARY json.dict)
# Recorded-message logs and compressed text (issue 11).
imutk_add_fuzz_target(mcap SOURCE mcap_fuzz.cpp DEPENDS imutk::io)
imutk_add_fuzz_target(ulog SOURCE ulog_fuzz.cpp DEPENDS imutk::io)
imutk_add_fuzz_target(ros2_sqlite SOURCE ros2_sqlite_fuzz.cpp DEPENDS imutk::io)
imutk_add_fuzz_target(ros1_bag SOURCE ros1_bag_fuzz.cpp DEPENDS imutk::io DICTIONARY ros1_bag.dict)
imutk_add_fuzz_target(compressed_text SOURCE compressed_text_fuzz.cpp DEPENDS imutk::io)
