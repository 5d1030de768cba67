# Repository hygiene: the tracked files stand on their own (no pointers to notes outside the
# repository, no tracker numbers) and the user docs carry no work diaries.
add_test(NAME repo_self_contained
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_self_contained.cmake)
set_tests_properties(repo_self_contained PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
