# Makes the package's man pages and changelog at build time (cmake -P), from their sources
# here and the build's version (tvm_version.cmake, written by cmake/git_version.cmake).
#
# In: VERSION_FILE, SOURCE_DIR (packaging/), OUTPUT_DIR, MAINTAINER ("Name <address>").
# Out, in OUTPUT_DIR: tvm.1.gz, tvm-studio.1.gz, changelog.gz (gzip -9n: no name, no time).
#
# The man pages' sources carry @TVM_VERSION@ and @TVM_DATE@ (YYYY-MM-DD); the changelog is
# the hand-kept one, with an entry for this snapshot on top when the version names a commit
# (its date is the commit's, so the bytes depend on the commit alone). Without git the date
# is that of the changelog's newest entry.
foreach(input VERSION_FILE SOURCE_DIR OUTPUT_DIR MAINTAINER)
  if(NOT DEFINED ${input})
    message(FATAL_ERROR "package_docs.cmake: ${input} is not set (expected -D${input}=...)")
  endif()
endforeach()
include("${VERSION_FILE}")
find_program(GZIP_EXECUTABLE gzip REQUIRED)
file(MAKE_DIRECTORY "${OUTPUT_DIR}")

file(READ "${SOURCE_DIR}/changelog" released)
set(changelog "${released}")
if(TVM_GIT_HASH)
  # One quoted string each: a changelog line holds ';', which a CMake list would split on.
  set(changelog "tvm-studio (${TVM_VERSION}) UNRELEASED; urgency=medium\n\n")
  string(APPEND changelog "  * Snapshot of commit ${TVM_GIT_HASH}.\n\n")
  string(APPEND changelog " -- ${MAINTAINER}  ${TVM_VERSION_DATE}\n\n")
  string(APPEND changelog "${released}")
  set(date "${TVM_VERSION_DATE}")
else()
  # The trailer line of the newest entry: " -- Name <address>  Day, DD Mon YYYY HH:MM:SS +ZZZZ".
  string(REGEX MATCH "\n -- [^\n]*>  ([^\n]+)" trailer "${released}")
  if(NOT trailer)
    message(FATAL_ERROR "${SOURCE_DIR}/changelog: no trailer line (expected ' -- Name <address>  date')")
  endif()
  set(date "${CMAKE_MATCH_1}")
endif()

# RFC 2822 ("Mon, 21 Dec 2026 15:55:42 +0000") to the man pages' YYYY-MM-DD.
set(months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
if(NOT date MATCHES "^[A-Za-z]+, +([0-9]+) ([A-Za-z]+) ([0-9]+) ")
  message(FATAL_ERROR "package_docs.cmake: date '${date}' is not RFC 2822 (expected 'Mon, 21 Dec 2026 ...')")
endif()
set(day "${CMAKE_MATCH_1}")
set(year "${CMAKE_MATCH_3}")
list(FIND months "${CMAKE_MATCH_2}" month)
math(EXPR month "${month} + 1")
if(day LESS 10)
  string(PREPEND day 0)
endif()
if(month LESS 10)
  string(PREPEND month 0)
endif()
set(TVM_DATE "${year}-${month}-${day}")

function(write_gzipped name content)
  file(WRITE "${OUTPUT_DIR}/${name}" "${content}")
  execute_process(COMMAND "${GZIP_EXECUTABLE}" -9nf "${OUTPUT_DIR}/${name}" RESULT_VARIABLE result)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "${OUTPUT_DIR}/${name}: gzip failed (${result})")
  endif()
endfunction()

foreach(page tvm.1 tvm-studio.1)
  file(READ "${SOURCE_DIR}/man/${page}" source)
  string(CONFIGURE "${source}" source @ONLY)
  write_gzipped(${page} "${source}")
endforeach()
write_gzipped(changelog "${changelog}")
