imutk_add_test(report_test SOURCES report_test.cpp one_line_text_test.cpp writer_test.cpp DEPENDS imutk::report)

# The HTML report in a real browser: generate the demo report with its balance predictions (two controllers) and a
# small placement map, then check it in headless Chromium at 1400 px (scripts/check_report_browser.sh exits 77, a
# skip, when Chromium is absent outside CI).
add_test(NAME report_browser_generate
         COMMAND placement-compare --demo --simulate -q -o ${PROJECT_BINARY_DIR}/report-browser-check
                 --sim-plant data/plants/thesis-text.json --sim-gyro-noise N=0.00905,B=0.00395,K=0.014
                 --positions data/thesis/positions.json --sim-controller thesis,lqr --sim-rate 50,1000
                 --sim-runs 10 --sim-duration 2 --map --map-grid 6x6 --map-runs 8
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(report_browser_generate PROPERTIES FIXTURES_SETUP report_browser)
add_test(NAME report_browser_check
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_report_browser.sh
                 ${PROJECT_BINARY_DIR}/report-browser-check/report.html
                 ${PROJECT_BINARY_DIR}/report-browser-check/screenshot.png
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(report_browser_check PROPERTIES FIXTURES_REQUIRED report_browser SKIP_RETURN_CODE 77
                     TIMEOUT 300)
