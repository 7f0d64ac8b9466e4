imutk_add_test(report_test SOURCES report_test.cpp results_json_test.cpp one_line_text_test.cpp writer_test.cpp DEPENDS imutk::report)

# The HTML report in a real browser: generate the demo report with its balance prediction, then check it in
# headless Chromium (scripts/check_report_browser.sh exits 77, a skip, when Chromium is absent outside CI).
add_test(NAME report_browser_generate
         COMMAND placement-compare --demo --simulate -q -o ${PROJECT_BINARY_DIR}/report-browser-check
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(report_browser_generate PROPERTIES FIXTURES_SETUP report_browser)
add_test(NAME report_browser_check
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_report_browser.sh
                 ${PROJECT_BINARY_DIR}/report-browser-check/report.html
                 ${PROJECT_BINARY_DIR}/report-browser-check/screenshot.png
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(report_browser_check PROPERTIES FIXTURES_REQUIRED report_browser SKIP_RETURN_CODE 77
                     TIMEOUT 300)
