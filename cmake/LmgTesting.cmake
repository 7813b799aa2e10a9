# lmg_add_gtest(<name> SOURCES ... LIBS ... [LABELS ...])
# One GoogleTest executable per library, registered with CTest. The repository root is passed
# to the tests as LMG_SOURCE_DIR so they can find tests/golden and scenarios/.
function(lmg_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE LMG_SOURCE_DIR="${LMG_SOURCE_DIR}")
  lmg_set_warnings(${name})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  # Each build tree keeps its tests' files (testing::TempDir()) in its own folder, so that two
  # builds' suites running at once (or a leftover /tmp file of another user) cannot collide.
  set(tmp "${CMAKE_CURRENT_BINARY_DIR}/test-tmp/")
  file(MAKE_DIRECTORY "${tmp}")
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" ENVIRONMENT "TEST_TMPDIR=${tmp}"
                       DISCOVERY_TIMEOUT 60)
endfunction()
