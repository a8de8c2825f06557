# Project-wide compile settings and helpers.

add_library(dfb_warnings INTERFACE)
target_compile_options(dfb_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual)

if(DFB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# dfb_add_gtest(NAME SOURCES... [LIBS libs...] [LABELS labels...] [TIMEOUT s])
# One executable per call, its tests discovered by ctest. Labels: unit, verification,
# integration, regression (the tiers of STYLE.md).
function(dfb_add_gtest name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} dfb_warnings GTest::gtest GTest::gtest_main
                                        GTest::gmock)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT}
                       DISCOVERY_TIMEOUT 60)
endfunction()

include(GoogleTest)
