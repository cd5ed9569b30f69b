# Builds the DEB with CPack and checks what a user would install (dpkg-deb), plus the desktop
# entry and AppStream metadata with their validators.
add_test(NAME package_contents
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_package.sh ${PROJECT_BINARY_DIR}
          ${PLASTICFIT_TEST_OUTPUT}/package ${PROJECT_SOURCE_DIR})
set_tests_properties(package_contents PROPERTIES LABELS packaging TIMEOUT 600)
