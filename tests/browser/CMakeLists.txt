# The browser test of the report's index.html (label browser): `crosscheck run` writes a whole report, then
# report.test.mjs opens its index.html in Debian's headless Chromium (/usr/bin/chromium) through playwright-core
# from node_modules here; scripts/setup installs both. In every preset: under the sanitizers the report is written
# by the instrumented crosscheck.

set(PBA_BROWSER_REPORT ${CMAKE_CURRENT_BINARY_DIR}/report)

# The report to look at. Exit 0 or 1 is a written report (1: some suite check failed, which is the suite's
# business); 2 (interrupted), 3 (internal error) or 4 (bad input) fails the fixture, and so the test below.
add_test(NAME browser.report_written
         COMMAND sh -c [=[
rm -rf "$2" && "$1" run --out "$2" >"$2.log" 2>&1
rc=$?
if [ "$rc" -gt 1 ]; then tail -n 20 "$2.log"; echo "browser.report_written: crosscheck run exited $rc"; exit 1; fi
[ -f "$2/index.html" ] || { echo "browser.report_written: crosscheck run (exit $rc) wrote no $2/index.html"; exit 1; }
echo "browser.report_written: $2/index.html (crosscheck run exited $rc)"
]=] sh $<TARGET_FILE:crosscheck> ${PBA_BROWSER_REPORT})
set_tests_properties(browser.report_written PROPERTIES FIXTURES_SETUP browser_report LABELS browser TIMEOUT 900)

# playwright-core is found by Node next to the script (tests/browser/node_modules), so no NODE_PATH.
find_program(PBA_NODE node)
if(PBA_NODE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/playwright-core/package.json)
  add_test(NAME browser.report
           COMMAND ${PBA_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/report.test.mjs
                   --report ${PBA_BROWSER_REPORT}/index.html --scenes ${PBA_SCENES_DIR}
                   --shots ${CMAKE_CURRENT_BINARY_DIR}/shots
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
else()
  # Never a silent skip: the test is there and fails, saying what to do.
  if(NOT PBA_NODE)
    set(PBA_BROWSER_MISSING "node was not found")
  else()
    set(PBA_BROWSER_MISSING "tests/browser/node_modules has no playwright-core")
  endif()
  message(WARNING "browser.report will fail: ${PBA_BROWSER_MISSING}; run scripts/setup, then configure again")
  add_test(NAME browser.report
           COMMAND sh -c "echo 'browser.report: ${PBA_BROWSER_MISSING} when this build was configured; run scripts/setup, then configure again (cmake --preset dev)'; exit 1")
endif()
set_tests_properties(browser.report PROPERTIES FIXTURES_REQUIRED browser_report LABELS browser TIMEOUT 900)
