# Every C++ source follows .clang-format (deploy/check-format.sh; fix with its --fix).
add_test(NAME FormatCheck.EverySourceFollowsClangFormat COMMAND bash ${CMAKE_SOURCE_DIR}/deploy/check-format.sh)
set_tests_properties(FormatCheck.EverySourceFollowsClangFormat PROPERTIES LABELS "unit;format" TIMEOUT 1800)
