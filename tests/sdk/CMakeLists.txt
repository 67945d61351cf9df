# The plugin SDK end to end, driven by test_sdk.py: `cmake --install` of this build into a
# temporary prefix (sdk_install, the fixture of the others), examples/plugins built against it as
# a separate CMake project and run by the INSTALLED opspace, by path, by OPSPACE_PLUGIN_PATH and
# in a bench (sdk_examples), `opspace new-plugin` skeletons built and tested the same way
# (sdk_new_plugin), docs/writing-plugins.md's code blocks as a new user follows them (sdk_doc),
# its helper declarations against the installed headers and docs/robot-description.md against
# the robot loader's keys (sdk_doc_reference), and the package's compiler / Eigen / flag checks
# (sdk_mismatch).
# The refusal at load of a plugin built against other SDK headers: sdk_fingerprint (edited
# installed headers); of another interface version, ABI tag or fingerprint: test_host's
# (tests/host: Host.OtherInterfaceVersionNamesBoth, Host.OtherAbiTagNamesBoth,
# Host.OtherFingerprintNamesPluginFoundAndExpected).
# ctest runs after the whole build (scripts/test), which the install needs.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  set(SDKTEST_PYTHON ${Python3_EXECUTABLE})
else()
  set(SDKTEST_PYTHON /usr/bin/python3)
endif()

set(SDKTEST_ROOT ${CMAKE_CURRENT_BINARY_DIR})
set(SDKTEST_ENV
  "SDKTEST_CMAKE=${CMAKE_COMMAND}"
  "SDKTEST_CTEST=${CMAKE_CTEST_COMMAND}"
  "SDKTEST_CXX=${CMAKE_CXX_COMPILER}"
  "SDKTEST_BUILD_DIR=${CMAKE_BINARY_DIR}"
  "SDKTEST_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "SDKTEST_ROOT=${SDKTEST_ROOT}")

foreach(pair IN ITEMS install:Install examples:Examples new_plugin:NewPlugin doc:DocWalkthrough
                      doc_reference:DocReference fingerprint:Fingerprint mismatch:Mismatch)
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 name)
  list(GET pair 1 class)
  add_test(NAME sdk_${name}
           COMMAND ${SDKTEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_sdk.py -v ${class})
  set_tests_properties(sdk_${name} PROPERTIES TIMEOUT 300 ENVIRONMENT "${SDKTEST_ENV}")
  if(name STREQUAL "install")
    set_tests_properties(sdk_${name} PROPERTIES FIXTURES_SETUP sdk_prefix)
  else()
    set_tests_properties(sdk_${name} PROPERTIES FIXTURES_REQUIRED sdk_prefix)
  endif()
endforeach()
