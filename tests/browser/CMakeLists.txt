# The conformance report in headless Chromium through Selenium (report.py; Debian's chromium,
# chromium-driver and python3-selenium from scripts/packages.txt). Label browser; it runs in the normal test
# stage and under the sanitizers (pvtc is the instrumented one there, the browser is not).
add_test(NAME browser:report
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report.py $<TARGET_FILE:pvtc>
                 $<TARGET_FILE:pvtc_gl_faults> ${PROJECT_SOURCE_DIR}/data/expectations/softpipe-mesa-22.3.txt)
set_tests_properties(browser:report PROPERTIES LABELS "browser;gl;softpipe;conformance" TIMEOUT 600
                     ENVIRONMENT "DISPLAY=;WAYLAND_DISPLAY=")
