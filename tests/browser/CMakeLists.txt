# The viewer's pages in Debian's headless Chromium (scripts/install-deps installs chromium and
# nodejs), driven over the DevTools protocol by a client of our own (cdp.mjs, no npm package).
find_program(SWARMPLAN_NODE node)
if(SWARMPLAN_NODE)
  add_test(NAME browser.view_pages
           COMMAND ${SWARMPLAN_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/view_pages.mjs
                   $<TARGET_FILE:swarmplan> ${CMAKE_CURRENT_BINARY_DIR}/view_pages)
else()
  # Not skipped: without Node.js the pages go untested, which is a failure.
  add_test(NAME browser.view_pages
           COMMAND sh -c "echo 'browser.view_pages: node not found; run scripts/install-deps'; exit 1")
endif()
set_tests_properties(browser.view_pages PROPERTIES LABELS "integration;browser" TIMEOUT 300)
