# Writes OUTPUT: INPUT (file_write.c) with fsync's failure ignored, for the
# test that shows the fsync check bites.  Fails when the line is not found,
# so a rewrite of the writer cannot turn the test into one that passes
# against an unchanged copy.
file(READ ${INPUT} text)
set(check "if (sl_os_sync(f) != 0 && errno != EINVAL) {")
string(FIND "${text}" "${check}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${INPUT}: the fsync check '${check}' is not there: update ${CMAKE_CURRENT_LIST_FILE}")
endif()
string(REPLACE "${check}" "if (sl_os_sync(f) != 0 && 0) {" text "${text}")
file(WRITE ${OUTPUT} "${text}")
